"""Per-step checks of a new state, each one pass over the particles (no temporaries): how far particles
moved (for the neighbour skin) and whether the state is admissible (finite, positive density, inside
the walls). The integrator turns a failed check into a SimulationUnstable with its diagnosis."""
import math

import numpy as np
from numba import njit, prange

from .neighbours import minimum_image


@njit(parallel=True, cache=True)
def max_displacement(x, x_ref, box):
    """Largest |x - x_ref| (m), minimum image on the axes with box > 0."""
    n, dim = x.shape
    largest = np.zeros(n)
    for a in prange(n):
        r2 = 0.0
        for d in range(dim):
            r2 += minimum_image(x[a, d] - x_ref[a, d], box[d]) ** 2
        largest[a] = r2
    return math.sqrt(largest.max()) if n else 0.0


@njit(parallel=True, cache=True)
def count_inadmissible(x, v, rho, lower, upper):
    """(particles with non-finite position, velocity, density; with rho <= 0; outside [lower, upper])."""
    n, dim = x.shape
    flags = np.zeros((n, 5), dtype=np.int64)
    for a in prange(n):
        for d in range(dim):
            if not math.isfinite(x[a, d]):
                flags[a, 0] = 1
            if not math.isfinite(v[a, d]):
                flags[a, 1] = 1
            if x[a, d] < lower[d] or x[a, d] > upper[d]:
                flags[a, 4] = 1
        if not math.isfinite(rho[a]):
            flags[a, 2] = 1
        if rho[a] <= 0.0:
            flags[a, 3] = 1
    total = flags.sum(axis=0)
    return total[0], total[1], total[2], total[3], total[4]
