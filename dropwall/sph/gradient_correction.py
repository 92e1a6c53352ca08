"""Kernel-gradient correction of the pressure force where a particle's kernel support is full.

The corrected kernel gradient of Randles & Libersky 1996 (CMAME 139:375, Eq. (21)) and Bonet & Lok
1999 (CMAME 180:97):

    grad~_a W_ab = L_a grad_a W_ab,   L_a = M_a^-1,   M_a = -sum_b V_b x_ab (x) grad_a W_ab

(fluid and wall neighbours), which makes the SPH gradient exact for linear fields on any particle
arrangement. rates.py uses it in the symmetric pressure force,

    d v_a/dt = -sum_b m_b (p_a/rho_a^2 L_a + p_b/rho_b^2 L_b) grad_a W_ab,

each pair's force still antisymmetric, so linear momentum stays conserved pairwise.

Why: with the constant lattice calibration alone (params.gradient_lattice_factor) a uniform pressure
p0 does work on an area-preserving strain of the particle arrangement, -p0 sum_a V_a (tr E M_a) != 0
once M_a is anisotropic. In a free drop p0 = sigma kappa, so that work is a spurious spring of the
same order as the capillary one: measured on a relaxed 2-D drop strained into mode 2, it adds 12 %
(R/dx = 20) to 15 % (R/dx = 40) to the capillary restoring force, and the oscillation-2d period came
out 5-8 % short, worse with resolution. With L_a the interior's share vanishes (0.3 %, see
tests/test_gradient_correction.py).

At a free surface M_a is deficient along the normal (about 0.5 on the outer layer of a lattice) and its
inverse would double the pressure's push on the surface layer, whose balance against surface tension
sets the Laplace pressure; a fragment of a few particles has a singular M_a. So L_a blends from the
lattice constant c I (c = prm.grad_lattice, the uncorrected form) to M_a^-1 as the smallest eigenvalue
of c M_a rises from ``FULL_SUPPORT_LOW`` to ``FULL_SUPPORT_HIGH``. Single-phase runs only: the
liquid-gas form (rates.interphase_pressure_term) is left as it is.
"""
import math

import numpy as np
from numba import njit, prange

from .kernels import kernel_dwdq
from .neighbours import separation

FULL_SUPPORT_LOW = 0.6     # smallest eigenvalue of c M_a below which L_a = c I (surface layer, fragments)
FULL_SUPPORT_HIGH = 0.85   # ... above which L_a = M_a^-1 (full support)


@njit(cache=True, inline="always")
def _add_moment(prm, vol, d0, d1, d2, mom):
    """Add -V_b x_ab (x) grad_a W_ab of one neighbour to the symmetric moment ``mom`` (3 x 3)."""
    h = prm.h
    r = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
    fab = kernel_dwdq(prm.kernel, r / h, prm.kernel_norm) / (h * r)
    c = -vol * fab
    mom[0, 0] += c * d0 * d0
    mom[0, 1] += c * d0 * d1
    mom[0, 2] += c * d0 * d2
    mom[1, 1] += c * d1 * d1
    mom[1, 2] += c * d1 * d2
    mom[2, 2] += c * d2 * d2


@njit(cache=True)
def smallest_eigenvalue(mom, dim):
    """Smallest eigenvalue of the symmetric ``mom`` (upper triangle read; its leading dim x dim block):
    closed form in 2-D, the trigonometric form of Smith 1961 (Commun. ACM 4:168) in 3-D."""
    if dim == 2:
        mean = 0.5 * (mom[0, 0] + mom[1, 1])
        half = 0.5 * (mom[0, 0] - mom[1, 1])
        return mean - math.sqrt(half * half + mom[0, 1] * mom[0, 1])
    off = mom[0, 1] ** 2 + mom[0, 2] ** 2 + mom[1, 2] ** 2
    q = (mom[0, 0] + mom[1, 1] + mom[2, 2]) / 3.0
    if off == 0.0:
        return min(mom[0, 0], min(mom[1, 1], mom[2, 2]))
    b00, b11, b22 = mom[0, 0] - q, mom[1, 1] - q, mom[2, 2] - q
    p = math.sqrt((b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * off) / 6.0)
    det = (b00 * (b11 * b22 - mom[1, 2] ** 2) - mom[0, 1] * (mom[0, 1] * b22 - mom[1, 2] * mom[0, 2])
           + mom[0, 2] * (mom[0, 1] * mom[1, 2] - b11 * mom[0, 2]))
    half_det = max(-1.0, min(1.0, det / (2.0 * p ** 3)))
    return q + 2.0 * p * math.cos(math.acos(half_det) / 3.0 + 2.0 * math.pi / 3.0)


@njit(cache=True)
def _blend_inverse(mom, dim, c, out):
    """out = (1 - w) c I + w mom^-1, w rising from 0 to 1 as the smallest eigenvalue of c mom goes from
    FULL_SUPPORT_LOW to FULL_SUPPORT_HIGH (mom symmetric, upper triangle filled)."""
    mom[1, 0], mom[2, 0], mom[2, 1] = mom[0, 1], mom[0, 2], mom[1, 2]
    if dim == 2:
        mom[2, 2] = 1.0 / c          # the unused axis reads as fully supported
    for i in range(3):
        for j in range(3):
            out[i, j] = c if i == j else 0.0
    lam = c * smallest_eigenvalue(mom, dim)
    w = min(1.0, (lam - FULL_SUPPORT_LOW) / (FULL_SUPPORT_HIGH - FULL_SUPPORT_LOW))
    if w <= 0.0:
        return
    a, b, d = mom[0, 0], mom[0, 1], mom[0, 2]
    e, f, g = mom[1, 1], mom[1, 2], mom[2, 2]
    c00, c01, c02 = e * g - f * f, d * f - b * g, b * f - d * e
    c11, c12, c22 = a * g - d * d, b * d - a * f, a * e - b * b
    det = a * c00 + b * c01 + d * c02
    inv = ((c00, c01, c02), (c01, c11, c12), (c02, c12, c22))
    for i in range(3):
        for j in range(3):
            out[i, j] = (1.0 - w) * out[i, j] + w * inv[i][j] / det


@njit(parallel=True, cache=True)
def correction_matrices(x, m, rho, xw, mw, rhow, ff_start, ff, fw_start, fw, box, prm, out):
    """Fill ``out`` (N, 3, 3) with L_a of every fluid particle (module docstring); in 2-D only the
    leading 2 x 2 block is used."""
    n = x.shape[0]
    dim = prm.dim
    reach2 = (2.0 * prm.h) ** 2
    for a in prange(n):
        mom = np.zeros((3, 3))
        xa = np.zeros(3)
        for d in range(dim):
            xa[d] = x[a, d]
        for k in range(ff_start[a], ff_start[a + 1]):
            b = ff[k]
            d0, d1, d2 = separation(xa, x, b, box, dim)
            if 0.0 < d0 * d0 + d1 * d1 + d2 * d2 < reach2:
                _add_moment(prm, m[b] / rho[b], d0, d1, d2, mom)
        for k in range(fw_start[a], fw_start[a + 1]):
            b = fw[k]
            d0, d1, d2 = separation(xa, xw, b, box, dim)
            if 0.0 < d0 * d0 + d1 * d1 + d2 * d2 < reach2:
                _add_moment(prm, mw[b] / rhow[b], d0, d1, d2, mom)
        _blend_inverse(mom, dim, prm.grad_lattice, out[a])
