"""The arrays one time step writes into, allocated once per run (no allocation in the step loop), and
the in-place update out = a + alpha b that fills them in one pass."""
import numpy as np
from numba import njit, prange


@njit(parallel=True, cache=True)
def axpy(out, a, alpha, b):
    """out = a + alpha b, element by element (``out`` may be ``a``); arrays of one shape, 1-D or 2-D."""
    flat_out, flat_a, flat_b = out.reshape(-1), a.reshape(-1), b.reshape(-1)
    for i in prange(flat_out.shape[0]):
        flat_out[i] = flat_a[i] + alpha * flat_b[i]


class Workspace:
    """Scratch of a step for ``n`` particles in ``dim`` dimensions: the pressure, the rates of both
    evaluations (a spent one holds the shifting displacement) and the new state (the predictor-corrector
    writes its midpoint there first); the leapfrog's half-kick velocity and density, and the pressure-gradient
    correction matrices, only when asked.
    The integrator swaps the new-state arrays with the state's after an accepted step, so they are
    reused, not reallocated."""

    def __init__(self, n, dim, half_kick=False, correction=False):
        self.p = np.empty(n)
        self.acc0, self.acc1 = np.empty((n, dim)), np.empty((n, dim))
        self.drho0, self.drho1 = np.empty(n), np.empty(n)
        self.x_new, self.v_new, self.rho_new = np.empty((n, dim)), np.empty((n, dim)), np.empty(n)
        self.v_half = np.empty((n, dim)) if half_kick else None
        self.rho_half = np.empty(n) if half_kick else None
        # L_a of the corrected pressure force (gradient_correction.py), or a placeholder the loops never read
        self.correction = np.empty((n if correction else 1, 3, 3))
