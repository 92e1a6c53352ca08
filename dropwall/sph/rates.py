"""Time derivatives of the fluid particles: continuity and momentum, fused into one pair loop.

Each physical term is its own small function below and cites its source; ``fluid_rates`` only
sums them over the neighbour lists. Notation: x_ab = x_a - x_b, r = |x_ab|, V_b = m_b/rho_b,
``fab`` = (dW/dr)/r so that grad_a W_ab = fab * x_ab, eps = 0.01 h^2.
"""
import math

import numpy as np
from numba import njit, prange

from .kernels import kernel_dwdq
from .neighbours import minimum_image
from .params import LAPLACIAN_EPS


@njit(cache=True, inline="always")
def continuity_term(m_b, vab_dot_xab, fab):
    """Continuity: d rho_a/dt += m_b v_ab . grad_a W_ab (Monaghan 1992, ARA&A 30:543, Eq. (2.21))."""
    return m_b * vab_dot_xab * fab


@njit(cache=True, inline="always")
def density_diffusion_term(delta, h, c0, rho_a, rho_b, rho_hydro_ab, V_b, r2_fab, r2_eps):
    """delta-SPH diffusion of density (Molteni & Colagrossi 2009, CPC 180:861, Eq. (8); Antuono et al.
    2010, CPC 181:532), applied to the non-hydrostatic part of the density difference as in
    Fourtakas et al. 2019 (Comput. Fluids 190:346, Sec. 2.3), which keeps a resting column at rest:

        d rho_a/dt += 2 delta h c0 V_b [(rho_a - rho_b) - rho_hydro_ab] (x_ab . grad_a W_ab) / (r^2 + eps)

    ``rho_hydro_ab`` = rho0 g . x_ab / c0^2 is the hydrostatic density difference (linear in g z / c0^2).
    """
    return 2.0 * delta * h * c0 * V_b * ((rho_a - rho_b) - rho_hydro_ab) * r2_fab / r2_eps


@njit(cache=True, inline="always")
def pressure_term(m_b, p_a, rho_a, p_b, rho_b, fab):
    """Symmetric pressure gradient, -m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab; returns the scalar
    multiplying x_ab (Monaghan 1992, ARA&A 30:543, Eq. (3.3)). Conserves linear momentum pairwise."""
    return -m_b * (p_a / (rho_a * rho_a) + p_b / (rho_b * rho_b)) * fab


@njit(cache=True, inline="always")
def laminar_viscosity_term(m_b, mu_a, mu_b, rho_a, rho_b, r2_fab, r2_eps):
    """Laminar viscosity of Morris, Fox & Zhu 1997 (J. Comput. Phys. 136:214, Eq. (8)) with the harmonic
    mean of Cleary 1998 (Appl. Math. Model. 22:981): scalar multiplying v_ab,

        m_b 4 mu_a mu_b / ((mu_a + mu_b) rho_a rho_b) (x_ab . grad_a W_ab) / (r^2 + eps).
    """
    mu_ab = 4.0 * mu_a * mu_b / (mu_a + mu_b)
    return m_b * mu_ab / (rho_a * rho_b) * r2_fab / r2_eps


@njit(cache=True, inline="always")
def artificial_viscosity_term(m_b, alpha, beta, h, c0, rho_a, rho_b, vab_dot_xab, r2_eps, fab):
    """Monaghan artificial viscosity (Monaghan 1992, ARA&A 30:543, Eq. (4.1)): scalar multiplying x_ab,
    -m_b Pi_ab fab with Pi_ab = (-alpha c mu_ab + beta mu_ab^2)/rho_ab, mu_ab = h v_ab.x_ab/(r^2 + eps),
    for approaching pairs only."""
    if vab_dot_xab >= 0.0:
        return 0.0
    mu_ab = h * vab_dot_xab / r2_eps
    pi_ab = (-alpha * c0 * mu_ab + beta * mu_ab * mu_ab) / (0.5 * (rho_a + rho_b))
    return -m_b * pi_ab * fab


@njit(cache=True, inline="always")
def _gravity(prm, d):
    if d == 0:
        return prm.gx
    if d == 1:
        return prm.gy
    return prm.gz


@njit(parallel=True, cache=True)
def fluid_rates(x, v, rho, p, m, xw, vw, vw_noslip, rhow, pw, mw, ff_start, ff, fw_start, fw, box, prm,
                acc, drho):
    """Fill ``acc`` (m/s^2, shape (N, dim)) and ``drho`` (kg/m^3/s) of the fluid particles.

    Fluid-wall pairs follow Adami, Hu & Adams 2012 (J. Comput. Phys. 231:7057): the wall's extrapolated
    pressure ``pw`` and density ``rhow`` enter the pressure term, its real velocity ``vw`` the continuity
    equation, and the mirrored velocity ``vw_noslip`` the viscous terms (no-slip).
    """
    n = x.shape[0]
    dim = prm.dim
    h = prm.h
    eps = LAPLACIAN_EPS * h * h
    for a in prange(n):
        xab = np.zeros(3)
        vab = np.zeros(3)
        force = np.zeros(3)
        drho_a = 0.0
        for k in range(ff_start[a], ff_start[a + 1] + fw_start[a + 1] - fw_start[a]):
            wall = k >= ff_start[a + 1]
            b = fw[fw_start[a] + k - ff_start[a + 1]] if wall else ff[k]
            r2 = 0.0
            vab_dot_xab = 0.0
            g_dot_xab = 0.0
            for d in range(dim):
                if wall:
                    xab[d] = x[a, d] - xw[b, d]
                    vab[d] = v[a, d] - vw_noslip[b, d]
                    vab_dot_xab += xab[d] * (v[a, d] - vw[b, d])
                else:
                    xab[d] = minimum_image(x[a, d] - x[b, d], box[d])
                    vab[d] = v[a, d] - v[b, d]
                    vab_dot_xab += xab[d] * vab[d]
                r2 += xab[d] * xab[d]
                g_dot_xab += _gravity(prm, d) * xab[d]
            r = math.sqrt(r2)
            q = r / h
            if q >= 2.0 or r2 == 0.0:
                continue
            fab = kernel_dwdq(prm.kernel, q, prm.kernel_norm) / (h * r)
            r2_fab = r2 * fab
            r2_eps = r2 + eps
            m_b = mw[b] if wall else m[b]
            rho_b = rhow[b] if wall else rho[b]
            p_b = pw[b] if wall else p[b]
            drho_a += continuity_term(m_b, vab_dot_xab, fab)
            if prm.delta > 0.0 and not wall:
                drho_a += density_diffusion_term(prm.delta, h, prm.c0, rho[a], rho_b,
                                                 prm.rho0 * g_dot_xab / (prm.c0 * prm.c0),
                                                 m_b / rho_b, r2_fab, r2_eps)
            along_x = pressure_term(m_b, p[a], rho[a], p_b, rho_b, fab)
            if prm.alpha_av > 0.0:
                vdx_visc = 0.0
                for d in range(dim):
                    vdx_visc += vab[d] * xab[d]
                along_x += artificial_viscosity_term(m_b, prm.alpha_av, prm.beta_av, h, prm.c0, rho[a], rho_b,
                                                     vdx_visc, r2_eps, fab)
            along_v = 0.0
            if prm.mu > 0.0:
                along_v = prm.visc_lattice * laminar_viscosity_term(m_b, prm.mu, prm.mu, rho[a], rho_b, r2_fab,
                                                                    r2_eps)
            for d in range(dim):
                force[d] += along_x * xab[d] + along_v * vab[d]
        for d in range(dim):
            acc[a, d] = force[d] + _gravity(prm, d)
        drho[a] = drho_a
