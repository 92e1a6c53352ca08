"""Particle lattices for drops, walls and tanks (positions in m; the wall-normal axis is the last one)."""
import math

import numpy as np


def lattice_in_ball(diameter, dx, dim, centre):
    """Points of a square/cubic lattice of spacing ``dx`` inside a ball of ``diameter``, around ``centre``.

    The lattice is offset by dx/2 so that it is symmetric about the centre in every axis.
    """
    n = int(math.ceil(0.5 * diameter / dx)) + 1     # ticks cover the radius and one spacing more
    ticks = (np.arange(-n, n) + 0.5) * dx
    grids = np.meshgrid(*([ticks] * dim), indexing="ij")
    points = np.column_stack([g.ravel() for g in grids])
    inside = np.einsum("ij,ij->i", points, points) <= (0.5 * diameter) ** 2
    return points[inside] + np.asarray(centre, dtype=float)


def box_lattice(lower, upper, dx):
    """Cell-centred lattice filling the box [lower, upper] (arrays of length dim)."""
    lower, upper = np.asarray(lower, float), np.asarray(upper, float)
    counts = np.maximum(np.rint((upper - lower) / dx).astype(int), 1)
    ticks = [lower[d] + (np.arange(counts[d]) + 0.5) * dx for d in range(len(lower))]
    grids = np.meshgrid(*ticks, indexing="ij")
    return np.column_stack([g.ravel() for g in grids])


def wall_layers_needed(h, dx, support=2.0):
    """Layers of dummy particles that fill the kernel support (support * h) behind a wall."""
    return int(math.ceil(support * h / dx - 1e-9))


def flat_wall(half_width, dx, dim, layers):
    """Wall particles below the plane z = 0 (last axis), |x|, |y| <= half_width, ``layers`` deep."""
    n_side = int(math.ceil(half_width / dx))
    lower = [-n_side * dx] * (dim - 1) + [-layers * dx]
    upper = [n_side * dx] * (dim - 1) + [0.0]
    return box_lattice(lower, upper, dx)


def tank_walls(inner_lower, inner_upper, dx, layers, open_top=True):
    """Dummy particles surrounding the box [inner_lower, inner_upper] on every side (top left open)."""
    inner_lower, inner_upper = np.asarray(inner_lower, float), np.asarray(inner_upper, float)
    outer_lower = inner_lower - layers * dx
    outer_upper = inner_upper + layers * dx
    if open_top:
        outer_upper[-1] = inner_upper[-1]
    points = box_lattice(outer_lower, outer_upper, dx)
    inside = np.all((points > inner_lower) & (points < inner_upper), axis=1)
    return points[~inside]
