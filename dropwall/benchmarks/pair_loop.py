"""The bare pair loop: what this machine does for an SPH right-hand side with no physics beyond it.

One step of the bare loop is one complete evaluation of the simplest SPH right-hand side:

1. bin the particles into cells of edge 2h (counting sort, every step, as a cell-list code does);
2. density summation, rho_a = sum_b m_b W_ab (Monaghan 1992, ARA&A 30:543, Eq. (2.7));
3. Tait pressure and the symmetric pressure force -sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad W_ab
   (Eq. (3.3)), both passes scanning the 3^d cells around each particle.

Same kernel (hyperbolic), smoothing length (1.3 dx) and float64 as dropwall's impact. An
*interaction* is one neighbour pair within the support in one evaluation, so the bare loop's pairs
are visited twice per interaction (density, then force); ``pair_visits_per_s`` counts every visit.
dropwall's figures count interactions the same way: one per pair within the support per evaluation
of the right-hand side, whatever number of passes its physics takes.
"""
import math
import time

import numba
import numpy as np
from numba import njit, prange

from dropwall.sph.kernels import KERNEL_IDS, kernel_dwdq, kernel_norm, kernel_value
from dropwall.sph.neighbours import bin_particles

KERNEL = KERNEL_IDS["hyperbolic"]
SMOOTHING_RATIO = 1.3
RHO0, C0, GAMMA = 1000.0, 10.0, 7.0


@njit(cache=True)
def _bin(x, lower, cell, ncell):
    """Counting sort by cell (dropwall's bin_particles): (cell_start, order, cell coordinates)."""
    n, dim = x.shape
    origin, size, box = np.zeros(3), np.ones(3), np.zeros(3)
    origin[:dim], size[:dim] = lower, cell
    start, order = bin_particles(x, dim, origin, size, ncell, box)
    coords = np.zeros((n, 3), dtype=np.int64)
    for i in range(n):
        for d in range(dim):
            coords[i, d] = min(max(int((x[i, d] - lower[d]) / cell), 0), ncell[d] - 1)
    return start, order, coords


@njit(cache=True, inline="always")
def _cell_around(coords, a, ncell, o0, o1, o2):
    """Linear index of the cell at offset (o0, o1, o2) from particle a's, or -1 outside the grid."""
    c0, c1, c2 = coords[a, 0] + o0, coords[a, 1] + o1, coords[a, 2] + o2
    if c0 < 0 or c0 >= ncell[0] or c1 < 0 or c1 >= ncell[1] or c2 < 0 or c2 >= ncell[2]:
        return -1
    return (c0 * ncell[1] + c1) * ncell[2] + c2


@njit(parallel=True, cache=True)
def _density(x, m, start, order, coords, ncell, h, norm, rho, pairs):
    n, dim = x.shape
    reach2 = 4.0 * h * h
    z_reach = 1 if dim == 3 else 0
    for a in prange(n):
        total = m[a] * kernel_value(KERNEL, 0.0, norm)
        count = 0
        for o0 in range(-1, 2):
            for o1 in range(-1, 2):
                for o2 in range(-z_reach, z_reach + 1):
                    c = _cell_around(coords, a, ncell, o0, o1, o2)
                    if c < 0:
                        continue
                    for k in range(start[c], start[c + 1]):
                        b = order[k]
                        r2 = 0.0
                        for d in range(dim):
                            r2 += (x[a, d] - x[b, d]) ** 2
                        if r2 < reach2 and b != a:
                            total += m[b] * kernel_value(KERNEL, math.sqrt(r2) / h, norm)
                            count += 1
        rho[a] = total
        pairs[a] = count


@njit(parallel=True, cache=True)
def _force(x, m, rho, p, start, order, coords, ncell, h, norm, acc):
    n, dim = x.shape
    reach2 = 4.0 * h * h
    z_reach = 1 if dim == 3 else 0
    for a in prange(n):
        f0 = 0.0
        f1 = 0.0
        f2 = 0.0
        pa = p[a] / (rho[a] * rho[a])
        for o0 in range(-1, 2):
            for o1 in range(-1, 2):
                for o2 in range(-z_reach, z_reach + 1):
                    c = _cell_around(coords, a, ncell, o0, o1, o2)
                    if c < 0:
                        continue
                    for k in range(start[c], start[c + 1]):
                        b = order[k]
                        d0 = x[a, 0] - x[b, 0]
                        d1 = x[a, 1] - x[b, 1]
                        d2 = x[a, 2] - x[b, 2] if dim == 3 else 0.0
                        r2 = d0 * d0 + d1 * d1 + d2 * d2
                        if r2 < reach2 and b != a:
                            r = math.sqrt(r2)
                            s = -m[b] * (pa + p[b] / (rho[b] * rho[b])) * kernel_dwdq(KERNEL, r / h, norm) / (h * r)
                            f0 += s * d0
                            f1 += s * d1
                            f2 += s * d2
        acc[a, 0] = f0
        acc[a, 1] = f1
        if dim == 3:
            acc[a, 2] = f2


@njit(parallel=True, cache=True)
def _tait(rho, p):
    for a in prange(rho.shape[0]):
        p[a] = RHO0 * C0 * C0 / GAMMA * ((rho[a] / RHO0) ** GAMMA - 1.0)


def bare_step(x, m, h, rho, p, acc, pairs):
    """One bare evaluation (binning, density, pressure, force) on particles already sorted by cell."""
    dim = x.shape[1]
    lower = x.min(axis=0)
    cell = 2.0 * h
    ncell = np.ones(3, dtype=np.int64)
    ncell[:dim] = np.floor((x.max(axis=0) - lower) / cell).astype(np.int64) + 1
    start, order, coords = _bin(x, lower, cell, ncell)
    norm = kernel_norm(KERNEL, dim, h)
    _density(x, m, start, order, coords, ncell, h, norm, rho, pairs)
    _tait(rho, p)
    _force(x, m, rho, p, start, order, coords, ncell, h, norm, acc)


def jittered_block(n_target, dim, seed=0):
    """About ``n_target`` particles on a cubic lattice (dx = 1e-4 m) jittered by 0.1 dx, sorted by cell
    (as dropwall sorts its fluid), with their masses and h."""
    dx = 1e-4
    side = max(2, round(n_target ** (1.0 / dim)))
    ticks = (np.arange(side) + 0.5) * dx
    x = np.stack(np.meshgrid(*([ticks] * dim), indexing="ij"), axis=-1).reshape(-1, dim)
    x += np.random.default_rng(seed).uniform(-0.1, 0.1, x.shape) * dx
    h = SMOOTHING_RATIO * dx
    lower = x.min(axis=0)
    ncell = np.ones(3, dtype=np.int64)
    ncell[:dim] = np.floor((x.max(axis=0) - lower) / (2 * h)).astype(np.int64) + 1
    _, order, _ = _bin(x, lower, 2 * h, ncell)
    x = np.ascontiguousarray(x[order])
    return x, np.full(len(x), RHO0 * dx ** dim), h


def measure(n_target, dim, threads, steps=10, repeats=5):
    """Median over ``repeats`` of ``steps`` bare steps: time per step, interactions/s (total and per
    core), pair visits/s and mean neighbours."""
    numba.set_num_threads(threads)
    x, m, h = jittered_block(n_target, dim)
    n = len(x)
    rho, p, acc, pairs = np.empty(n), np.empty(n), np.zeros((n, dim)), np.empty(n, dtype=np.int64)
    bare_step(x, m, h, rho, p, acc, pairs)          # compile / load the cache
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        for _ in range(steps):
            bare_step(x, m, h, rho, p, acc, pairs)
        times.append((time.perf_counter() - t) / steps)
    per_step = float(np.median(times))
    interactions = int(pairs.sum())
    return {"dim": dim, "particles": n, "threads": threads, "mean_neighbours": interactions / n,
            "seconds_per_step": per_step, "seconds_per_step_all": times,
            "interactions_per_s": interactions / per_step,
            "interactions_per_s_per_core": interactions / per_step / threads,
            "pair_visits_per_s_per_core": 2 * interactions / per_step / threads,
            "particle_steps_per_s": n / per_step}


def run(threads=(1, 2), quick=False):
    """The bare-loop table in 2-D and 3-D (about 10^5 particles; 2*10^4 with ``quick``) per thread count."""
    n = 20_000 if quick else 100_000
    return {"what": __doc__.split("\n\n")[0], "kernel": "hyperbolic", "smoothing_ratio": SMOOTHING_RATIO,
            "rows": [measure(n, dim, t) for dim in (2, 3) for t in threads]}
