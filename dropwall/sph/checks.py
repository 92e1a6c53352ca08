"""Per-step checks of a new state, each one pass over the particles (no temporaries): how far particles
moved (for the neighbour skin) and whether the state is admissible (finite, positive density, inside
the walls). The integrator turns a failed check into a SimulationUnstable with its diagnosis."""
import math

import numpy as np
from numba import njit, prange

from .neighbours import minimum_image


CHUNKS = 64   # partial maxima per call: a reduction without an array the size of N


@njit(parallel=True, cache=True)
def max_displacement(x, x_ref, box):
    """Largest |x - x_ref| (m), minimum image on the axes with box > 0."""
    n, dim = x.shape
    partial = np.zeros(CHUNKS)
    size = (n + CHUNKS - 1) // CHUNKS
    for c in prange(CHUNKS):
        largest = 0.0
        for a in range(c * size, min(n, (c + 1) * size)):
            r2 = 0.0
            for d in range(dim):
                r2 += minimum_image(x[a, d] - x_ref[a, d], box[d]) ** 2
            largest = max(largest, r2)
        partial[c] = largest
    return math.sqrt(partial.max())


@njit(parallel=True, cache=True)
def count_inadmissible(x, v, rho, lower, upper):
    """(particles with non-finite position, velocity, density; with rho <= 0; outside [lower, upper])."""
    n, dim = x.shape
    bad_x = 0
    bad_v = 0
    bad_rho = 0
    nonpositive = 0
    outside = 0
    for a in prange(n):
        fx = 0
        fv = 0
        fo = 0
        for d in range(dim):
            if not math.isfinite(x[a, d]):
                fx = 1
            if not math.isfinite(v[a, d]):
                fv = 1
            if x[a, d] < lower[d] or x[a, d] > upper[d]:
                fo = 1
        bad_x += fx
        bad_v += fv
        outside += fo
        bad_rho += 0 if math.isfinite(rho[a]) else 1
        nonpositive += 1 if rho[a] <= 0.0 else 0
    return bad_x, bad_v, bad_rho, nonpositive, outside
