"""Cell-linked-list neighbour search (Hockney & Eastwood 1988; Monaghan 2005, Rep. Prog. Phys. 68:1703, Sec. 7).

Particles are binned into cubic cells of edge >= half the search radius; a target then only checks the
5^dim cells around its own, so building the lists costs O(N). The result is a compressed pair list
(``start[i]:start[i+1]`` indexes ``neighbours``) used by every pair loop of one time step. It is built
with a skin beyond the kernel support so that positions moved within the step are still covered.

Periodic axes (``box[d] > 0``) wrap cell indices and use the minimum-image displacement.
"""
import math

import numpy as np
from numba import njit, prange


CELLS_PER_RADIUS = 2   # cells of edge radius/2 and a 5^dim stencil: 42 % fewer candidates than radius cells in 3-D


class Grid:
    """Cell geometry for one search radius: origin (m), cell edge (m), cells per axis, periodic box
    lengths (m; 0 = open). Cells are radius / CELLS_PER_RADIUS wide."""

    def __init__(self, lower, upper, radius, box):
        cell_size = radius / CELLS_PER_RADIUS
        dim = len(lower)
        self.box = np.zeros(3)
        self.box[:dim] = box
        self.origin = np.zeros(3)
        self.ncell = np.ones(3, dtype=np.int64)
        self.cell_size = np.zeros(3)
        for d in range(dim):
            if self.box[d] > 0.0:
                n = int(self.box[d] // cell_size)
                if self.box[d] < 3 * radius:
                    raise ValueError(f"periodic length {self.box[d]:.3g} m along axis {d} is shorter than "
                                     f"three search radii ({3 * radius:.3g} m)")
                self.origin[d] = lower[d]
                self.cell_size[d] = self.box[d] / n
            else:
                n = max(1, int(math.ceil((upper[d] - lower[d]) / cell_size + 1e-9)))
                self.origin[d] = lower[d]
                self.cell_size[d] = cell_size
            self.ncell[d] = n
        self.cell_size[dim:] = 1.0
        if int(np.prod(self.ncell)) > 50_000_000:
            raise ValueError(f"neighbour grid would need {int(np.prod(self.ncell))} cells: particles have spread "
                             f"over {np.asarray(upper) - np.asarray(lower)} m")


@njit(cache=True)
def _axis_cell(x, i, d, dim, origin, cell_size, ncell, box):
    """Cell coordinate of particle ``i`` along axis ``d`` (0 for axes beyond ``dim``)."""
    if d >= dim:
        return 0
    k = int(math.floor((x[i, d] - origin[d]) / cell_size[d]))
    if box[d] > 0.0:
        return k % ncell[d]
    return min(max(k, 0), ncell[d] - 1)


@njit(cache=True)
def _cell_of(x, i, dim, origin, cell_size, ncell, box):
    """Linear cell index and the three cell coordinates of particle ``i``."""
    c0 = _axis_cell(x, i, 0, dim, origin, cell_size, ncell, box)
    c1 = _axis_cell(x, i, 1, dim, origin, cell_size, ncell, box)
    c2 = _axis_cell(x, i, 2, dim, origin, cell_size, ncell, box)
    return (c0 * ncell[1] + c1) * ncell[2] + c2, c0, c1, c2


@njit(cache=True)
def bin_particles(x, dim, origin, cell_size, ncell, box):
    """Counting sort of particles by cell: returns (cell_start[ncells + 1], sorted particle indices)."""
    n = x.shape[0]
    ncells = ncell[0] * ncell[1] * ncell[2]
    cell = np.empty(n, dtype=np.int64)
    start = np.zeros(ncells + 1, dtype=np.int64)
    for i in range(n):
        cell[i], _, _, _ = _cell_of(x, i, dim, origin, cell_size, ncell, box)
        start[cell[i] + 1] += 1
    for c in range(ncells):
        start[c + 1] += start[c]
    fill = start[:-1].copy()
    order = np.empty(n, dtype=np.int64)
    for i in range(n):
        order[fill[cell[i]]] = i
        fill[cell[i]] += 1
    return start, order


@njit(cache=True)
def minimum_image(dx, box_d):
    """Displacement component (m) under the periodic wrap of length ``box_d`` (0 = not periodic)."""
    if box_d > 0.0:
        return dx - box_d * np.rint(dx / box_d)
    return dx


@njit(cache=True, inline="always")
def separation(xa, xs, b, box, dim):
    """(x_a - x_b) as three components (m), minimum image on periodic axes; 0 beyond ``dim``.
    ``xa`` holds particle a's coordinates, ``xs[b]`` the neighbour's; a zero ``box`` means no wrap."""
    d0 = minimum_image(xa[0] - xs[b, 0], box[0])
    d1 = minimum_image(xa[1] - xs[b, 1], box[1])
    d2 = minimum_image(xa[2] - xs[b, 2], box[2]) if dim == 3 else 0.0
    return d0, d1, d2


@njit(cache=True)
def _scan_cells(xt, i, xs, start, order, dim, origin, cell_size, ncell, box, radius2, skip_self, out, n_out):
    """Visit the (2 CELLS_PER_RADIUS + 1)^dim cells around target ``i``; write source indices within the
    radius into ``out`` from position ``n_out`` on, as far as it has room. Returns the count of all found
    (written or not)."""
    _, a0, a1, a2 = _cell_of(xt, i, dim, origin, cell_size, ncell, box)
    span = CELLS_PER_RADIUS
    reach2 = span if dim == 3 else 0
    for o0 in range(-span, span + 1):
        c0 = a0 + o0
        if box[0] > 0.0:
            c0 %= ncell[0]
        elif c0 < 0 or c0 >= ncell[0]:
            continue
        for o1 in range(-span, span + 1):
            c1 = a1 + o1
            if box[1] > 0.0:
                c1 %= ncell[1]
            elif c1 < 0 or c1 >= ncell[1]:
                continue
            for o2 in range(-reach2, reach2 + 1):
                c2 = a2 + o2
                if box[2] > 0.0:
                    c2 %= ncell[2]
                elif c2 < 0 or c2 >= ncell[2]:
                    continue
                cell = (c0 * ncell[1] + c1) * ncell[2] + c2
                for k in range(start[cell], start[cell + 1]):
                    j = order[k]
                    if skip_self and j == i:
                        continue
                    r2 = 0.0
                    for d in range(dim):
                        dx = minimum_image(xt[i, d] - xs[j, d], box[d])
                        r2 += dx * dx
                    if r2 < radius2:
                        if n_out < out.shape[0]:
                            out[n_out] = j
                        n_out += 1
    return n_out


@njit(parallel=True, cache=True)
def _count(xt, xs, start_src, order, dim, origin, cell_size, ncell, box, radius2, same_set, counts):
    """First pass: the number of sources within the radius of each target."""
    empty = np.empty(0, dtype=np.int32)
    for i in prange(xt.shape[0]):
        counts[i] = _scan_cells(xt, i, xs, start_src, order, dim, origin, cell_size, ncell, box, radius2,
                                same_set, empty, 0)


@njit(parallel=True, cache=True)
def _fill(xt, xs, start_src, order, dim, origin, cell_size, ncell, box, radius2, same_set, start, nbr):
    """Second pass: write each target's sources into its slice start[i]:start[i+1] of ``nbr``."""
    for i in prange(xt.shape[0]):
        _scan_cells(xt, i, xs, start_src, order, dim, origin, cell_size, ncell, box, radius2, same_set,
                    nbr[start[i]:start[i + 1]], 0)


@njit(cache=True)
def pair_list_binned(xt, xs, start_src, order, dim, origin, cell_size, ncell, box, radius, same_set):
    """Neighbours of every target ``xt[i]`` among sources ``xs``, already binned (``start_src``,
    ``order`` from :func:`bin_particles` on the grid given), within ``radius`` (m).

    ``same_set``: targets and sources are the same array, so a particle is not its own neighbour.
    Two passes, count then fill, so the lists take exactly 4 bytes per pair and no scratch buffer.
    Targets outside the grid are clamped to its edge cells, which holds every source in their reach.
    Returns (start[n_targets + 1] int64, neighbours int32) in compressed-row form.
    """
    radius2 = radius * radius
    nt = xt.shape[0]
    counts = np.empty(nt, dtype=np.int64)
    _count(xt, xs, start_src, order, dim, origin, cell_size, ncell, box, radius2, same_set, counts)
    start = np.zeros(nt + 1, dtype=np.int64)
    for i in range(nt):
        start[i + 1] = start[i] + counts[i]
    nbr = np.empty(start[nt], dtype=np.int32)
    _fill(xt, xs, start_src, order, dim, origin, cell_size, ncell, box, radius2, same_set, start, nbr)
    return start, nbr


@njit(cache=True)
def pair_list(xt, xs, dim, origin, cell_size, ncell, box, radius, same_set):
    """:func:`pair_list_binned` after binning the sources on the grid given."""
    start_src, order = bin_particles(xs, dim, origin, cell_size, ncell, box)
    return pair_list_binned(xt, xs, start_src, order, dim, origin, cell_size, ncell, box, radius, same_set)


@njit(cache=True)
def transpose_pairs(start, nbr, n_sources):
    """The reverse lists: for every source, the targets that have it as a neighbour (same pairs)."""
    count = np.zeros(n_sources + 1, dtype=np.int64)
    for k in range(nbr.shape[0]):
        count[nbr[k] + 1] += 1
    for s in range(n_sources):
        count[s + 1] += count[s]
    fill = count[:-1].copy()
    out = np.empty(nbr.shape[0], dtype=np.int32)
    for t in range(start.shape[0] - 1):
        for k in range(start[t], start[t + 1]):
            s = nbr[k]
            out[fill[s]] = t
            fill[s] += 1
    return count, out
