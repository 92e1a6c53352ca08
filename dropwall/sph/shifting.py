"""Particle shifting against clumping and voids.

Shift (Sun, Colagrossi, Marrone & Zhang 2017, CMAME 315:25, Eq. (16), the delta+-SPH form of
Lind et al. 2012):

    delta r_a = -C h |u|_max dt sum_b [1 + R (W_ab / W(dx))^n] V_b grad_a W_ab,   R = 0.2, n = 4,

(C = 4 corresponds to CFL Ma (2h)^2 in Sun et al.). Near a free surface only the tangential part is
applied (Lind et al. 2012, J. Comput. Phys. 231:1499, Sec. 3.3): a particle whose kernel sum
sum_b V_b W_ab (walls included) is below ``SURFACE_KERNEL_SUM`` has the component along the local
surface normal removed, so the surface is not pushed outward. The step is capped at 0.1 dx.
"""
import math

import numpy as np
from numba import njit, prange

from .kernels import kernel_dwdq, kernel_value
from .neighbours import minimum_image

SURFACE_KERNEL_SUM = 0.9
ANTI_CLUMP_R = 0.2
ANTI_CLUMP_N = 4
MAX_SHIFT_OVER_DX = 0.1


@njit(parallel=True, cache=True)
def shift_positions(x, m, rho, xw, mw, rhow, ff_start, ff, fw_start, fw, box, prm, speed_max, dt):
    """Move fluid positions ``x`` in place by the shifting displacement; returns the largest shift (m)."""
    n = x.shape[0]
    dim = prm.dim
    h = prm.h
    w_dx = kernel_value(prm.kernel, prm.dx / h, prm.kernel_norm)
    coeff = prm.shift * h * speed_max * dt
    shift = np.zeros((n, dim))
    for a in prange(n):
        grad = np.zeros(3)
        grad_c = np.zeros(3)
        ksum = 0.0
        for k in range(ff_start[a], ff_start[a + 1] + fw_start[a + 1] - fw_start[a]):
            wall = k >= ff_start[a + 1]
            b = fw[fw_start[a] + k - ff_start[a + 1]] if wall else ff[k]
            vol = mw[b] / rhow[b] if wall else m[b] / rho[b]
            r2 = 0.0
            xab = np.zeros(3)
            for d in range(dim):
                xab[d] = (x[a, d] - xw[b, d]) if wall else minimum_image(x[a, d] - x[b, d], box[d])
                r2 += xab[d] * xab[d]
            r = math.sqrt(r2)
            if r == 0.0 or r >= 2.0 * h:
                continue
            wab = kernel_value(prm.kernel, r / h, prm.kernel_norm)
            fab = kernel_dwdq(prm.kernel, r / h, prm.kernel_norm) / (h * r)
            ksum += vol * wab
            clump = 1.0 + ANTI_CLUMP_R * (wab / w_dx) ** ANTI_CLUMP_N
            for d in range(dim):
                grad[d] += clump * vol * fab * xab[d]
                grad_c[d] += vol * fab * xab[d]
        ksum += m[a] / rho[a] * kernel_value(prm.kernel, 0.0, prm.kernel_norm)
        if ksum < SURFACE_KERNEL_SUM:
            norm2 = 0.0
            for d in range(dim):
                norm2 += grad_c[d] * grad_c[d]
            if norm2 > 0.0:
                along = 0.0
                for d in range(dim):
                    along += grad[d] * grad_c[d]
                for d in range(dim):
                    grad[d] -= along / norm2 * grad_c[d]
        size = 0.0
        for d in range(dim):
            shift[a, d] = -coeff * grad[d]
            size += shift[a, d] * shift[a, d]
        size = math.sqrt(size)
        cap = MAX_SHIFT_OVER_DX * prm.dx
        if size > cap:
            for d in range(dim):
                shift[a, d] *= cap / size
    largest = 0.0
    for a in range(n):
        s2 = 0.0
        for d in range(dim):
            x[a, d] += shift[a, d]
            s2 += shift[a, d] * shift[a, d]
        largest = max(largest, math.sqrt(s2))
    return largest
