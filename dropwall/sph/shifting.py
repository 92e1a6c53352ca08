"""Particle shifting against clumping and voids.

Shift (Sun, Colagrossi, Marrone & Zhang 2017, CMAME 315:25, Eq. (16), the delta+-SPH form of
Lind et al. 2012):

    delta r_a = -C h |u|_max dt sum_b [1 + R (W_ab / W(dx))^n] V_b grad_a W_ab,   R = 0.2, n = 4,

(C = 4 corresponds to CFL Ma (2h)^2 in Sun et al.). Near a free surface only the tangential part is
applied (Lind et al. 2012, J. Comput. Phys. 231:1499, Sec. 3.3): a particle whose kernel sum
sum_b V_b W_ab (walls included) is below ``NEAR_SURFACE_KERNEL_SUM`` has the component along the local
surface normal removed, so the surface is not pushed outward; a particle on the surface itself is not
shifted (Sun et al. 2017, Sec. 3.2): its kernel sum is below ``SURFACE_KERNEL_SUM``.

Where a surface meets a wall the wall fills the kernel support, and the kernel sum of a surface
particle there reads as near the surface or as interior (0.88-0.93 at the contact line of a sessile drop
at 120 deg). Its shift then moved it into the thin corner between the liquid and the wall: a drift
that spreads the contact line. The 120 deg drop settled 1.5 % wide, and once round-off broke its
symmetry it began to slide to and fro, its base widening to +12 % (the ensemble mean was 5.6 % wide).
So a particle of the surface layer of surface_tension.py (h |sum_b V_b grad_a W_ab| >=
SURFACE_NORMAL_MIN, walls included) with walls in reach is not shifted if that gradient is tilted from
the walls' own share of it by more than acos(``WALL_SURFACE_COS``) = 37 deg, i.e. where its surface
meets the wall at an angle. A film's surface parallel to the wall (the lamella of an impact) keeps
its tangential shift, which moves liquid along the film, not into a corner: with that film left
unshifted too, the n-heptane impact of ``impact-basilisk`` spread to beta_max 4.28 (+5.4 %; +0.7 %
with it). The step is capped at ``MAX_SHIFT_OVER_DX`` dx.

With gas particles (prm.multiphase) each particle is shifted by its own phase and the walls only
(the multi-phase shifting of Mokos, Rogers & Stansby 2017, J. Hydraul. Res. 55:143): the liquid-gas
interface then reads as a free surface to both sides and is not smeared by shifting across it.
"""
import math

import numpy as np
from numba import njit, prange

from .kernels import kernel_dwdq, kernel_value
from .neighbours import separation
from .surface_tension import SURFACE_NORMAL_MIN

NEAR_SURFACE_KERNEL_SUM = 0.9
SURFACE_KERNEL_SUM = 0.75
ANTI_CLUMP_R = 0.2
ANTI_CLUMP_N = 4
MAX_SHIFT_OVER_DX = 0.05
WALL_SURFACE_COS = 0.8   # |cos| of the tilt between a surface particle's colour gradient and the walls' share


@njit(cache=True, inline="always")
def _accumulate(prm, w_dx, vol, d0, d1, d2, grad, ksum):
    """Add one neighbour's share to the anti-clumping gradient grad[0:3], the plain concentration
    gradient grad[3:6]; returns the updated kernel sum."""
    h = prm.h
    r = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
    wab = kernel_value(prm.kernel, r / h, prm.kernel_norm)
    fab = vol * kernel_dwdq(prm.kernel, r / h, prm.kernel_norm) / (h * r)
    clump = 1.0 + ANTI_CLUMP_R * (wab / w_dx) ** ANTI_CLUMP_N
    grad[0] += clump * fab * d0
    grad[1] += clump * fab * d1
    grad[2] += clump * fab * d2
    grad[3] += fab * d0
    grad[4] += fab * d1
    grad[5] += fab * d2
    return ksum + vol * wab


@njit(cache=True, inline="always")
def _surface_meets_wall(prm, grad, w0, w1, w2):
    """True for a surface-layer particle (h |grad[3:6]| >= SURFACE_NORMAL_MIN) whose concentration gradient
    grad[3:6] is tilted by more than acos(WALL_SURFACE_COS) from (w0, w1, w2), the walls' share of it."""
    g2 = grad[3] * grad[3] + grad[4] * grad[4] + grad[5] * grad[5]
    w2_sum = w0 * w0 + w1 * w1 + w2 * w2
    if w2_sum == 0.0 or g2 * prm.h * prm.h < SURFACE_NORMAL_MIN ** 2:
        return False
    return abs(grad[3] * w0 + grad[4] * w1 + grad[5] * w2) < WALL_SURFACE_COS * math.sqrt(g2 * w2_sum)


@njit(parallel=True, cache=True)
def shift_positions(x, m, rho, phase, xw, mw, rhow, ff_start, ff, fw_start, fw, box, prm, speed_max, dt, shift):
    """Move fluid positions ``x`` in place by the shifting displacement (``shift``, (N, dim), is scratch);
    ``phase`` (phases.py) is read only with prm.multiphase."""
    n = x.shape[0]
    dim = prm.dim
    reach2 = (2.0 * prm.h) ** 2
    w_dx = kernel_value(prm.kernel, prm.dx / prm.h, prm.kernel_norm)
    coeff = prm.shift * prm.h * speed_max * dt
    cap = MAX_SHIFT_OVER_DX * prm.dx
    for a in prange(n):
        for d in range(dim):
            shift[a, d] = 0.0
        grad = np.zeros(6)
        xa = np.zeros(3)
        for d in range(dim):
            xa[d] = x[a, d]
        ksum = m[a] / rho[a] * kernel_value(prm.kernel, 0.0, prm.kernel_norm)
        for k in range(ff_start[a], ff_start[a + 1]):
            b = ff[k]
            if prm.multiphase and phase[b] != phase[a]:
                continue
            d0, d1, d2 = separation(xa, x, b, box, dim)
            if 0.0 < d0 * d0 + d1 * d1 + d2 * d2 < reach2:
                ksum = _accumulate(prm, w_dx, m[b] / rho[b], d0, d1, d2, grad, ksum)
        fluid0, fluid1, fluid2 = grad[3], grad[4], grad[5]
        for k in range(fw_start[a], fw_start[a + 1]):
            b = fw[k]
            d0, d1, d2 = separation(xa, xw, b, box, dim)
            if 0.0 < d0 * d0 + d1 * d1 + d2 * d2 < reach2:
                ksum = _accumulate(prm, w_dx, mw[b] / rhow[b], d0, d1, d2, grad, ksum)
        if _surface_meets_wall(prm, grad, grad[3] - fluid0, grad[4] - fluid1, grad[5] - fluid2):
            continue
        if ksum < SURFACE_KERNEL_SUM:
            continue
        if ksum < NEAR_SURFACE_KERNEL_SUM:
            norm2 = grad[3] * grad[3] + grad[4] * grad[4] + grad[5] * grad[5]
            if norm2 > 0.0:
                along = (grad[0] * grad[3] + grad[1] * grad[4] + grad[2] * grad[5]) / norm2
                for d in range(3):
                    grad[d] -= along * grad[3 + d]
        size = coeff * math.sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2])
        scale = -coeff * (cap / size if size > cap else 1.0)
        for d in range(dim):
            shift[a, d] = scale * grad[d]
    for a in prange(n):
        for d in range(dim):
            x[a, d] += shift[a, d]
