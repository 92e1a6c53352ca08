"""Time derivatives of the fluid particles: continuity and momentum, fused into one pair loop.

Each physical term is its own small function below and cites its source; ``fluid_rates`` only
sums them over the neighbour lists. Notation: x_ab = x_a - x_b, r = |x_ab|, V_b = m_b/rho_b,
``fab`` = (dW/dr)/r so that grad_a W_ab = fab * x_ab, eps = 0.01 h^2.
"""
import math

import numpy as np
from numba import njit, prange

from .eos import sound_speed_squared
from .kernels import kernel_dwdq
from .neighbours import minimum_image
from .phases import LIQUID, phase_eos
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

    ``rho_hydro_ab`` = rho_a g . x_ab / c_a^2 is the hydrostatic density difference over x_ab, with the
    local sound speed c_a^2 = dp/drho at rho_a (for Tait c0^2 (rho_a/rho0)^(gamma-1)), so that a resting
    column, whose density gradient is rho g / c^2, feels no diffusion at all.
    """
    return 2.0 * delta * h * c0 * V_b * ((rho_a - rho_b) - rho_hydro_ab) * r2_fab / r2_eps


@njit(cache=True, inline="always")
def pressure_term(m_b, p_rho2_a, p_rho2_b, fab):
    """Symmetric pressure gradient, -m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab; returns the scalar
    multiplying x_ab (Monaghan 1992, ARA&A 30:543, Eq. (3.3)). Conserves linear momentum pairwise."""
    return -m_b * (p_rho2_a + p_rho2_b) * fab


@njit(cache=True, inline="always")
def corrected_pressure_term(m_b, p_rho2_a, p_rho2_b, fab, corr_b, d0, d1, d2):
    """Symmetric pressure force with the corrected kernel gradient (gradient_correction.py),
    -m_b (p_a/rho_a^2 L_a + p_b/rho_b^2 L_b) grad_a W_ab, split as (s, f): s multiplies x_ab and is
    summed before L_a is applied once per particle; f (three components) is the L_b part."""
    s_b = -m_b * p_rho2_b * fab
    f0 = s_b * (corr_b[0, 0] * d0 + corr_b[0, 1] * d1 + corr_b[0, 2] * d2)
    f1 = s_b * (corr_b[1, 0] * d0 + corr_b[1, 1] * d1 + corr_b[1, 2] * d2)
    f2 = s_b * (corr_b[2, 0] * d0 + corr_b[2, 1] * d1 + corr_b[2, 2] * d2)
    return -m_b * p_rho2_a * fab, f0, f1, f2


@njit(cache=True, inline="always")
def laminar_viscosity_term(m_b, mu_a, mu_b, rho_a, rho_b, r2_fab, r2_eps):
    """Laminar viscosity of Morris, Fox & Zhu 1997 (J. Comput. Phys. 136:214, Eq. (8)) with the harmonic
    mean of Cleary 1998 (Appl. Math. Model. 22:981): scalar multiplying v_ab,

        m_b 4 mu_a mu_b / ((mu_a + mu_b) rho_a rho_b) (x_ab . grad_a W_ab) / (r^2 + eps).
    """
    mu_ab = 4.0 * mu_a * mu_b / (mu_a + mu_b)
    return m_b * mu_ab / (rho_a * rho_b) * r2_fab / r2_eps


@njit(cache=True, inline="always")
def artificial_viscosity_term(m_b, alpha, beta, h, c_ab, rho_a, rho_b, vab_dot_xab, r2_eps, fab):
    """Monaghan artificial viscosity (Monaghan 1992, ARA&A 30:543, Eq. (4.1)): scalar multiplying x_ab,
    -m_b Pi_ab fab with Pi_ab = (-alpha c_ab mu_ab + beta mu_ab^2)/rho_ab, mu_ab = h v_ab.x_ab/(r^2 + eps),
    for approaching pairs only; c_ab (m/s) is the mean sound speed of the pair."""
    if vab_dot_xab >= 0.0:
        return 0.0
    mu_ab = h * vab_dot_xab / r2_eps
    pi_ab = (-alpha * c_ab * mu_ab + beta * mu_ab * mu_ab) / (0.5 * (rho_a + rho_b))
    return -m_b * pi_ab * fab


@njit(cache=True, inline="always")
def interphase_pressure_term(m_a, V_a, V_b, p_a, p_b, rho_a, rho_b, fab):
    """Volume-weighted pressure gradient of the liquid-gas form, scalar multiplying x_ab:

        -(V_a^2 + V_b^2) / m_a  p~_ab grad_a W_ab,   p~_ab = (rho_b p_a + rho_a p_b) / (rho_a + rho_b),

    (Hu & Adams 2006, J. Comput. Phys. 213:844, Sec. 2.2, the particle volumes in place of 1/rho so that
    a gas particle next to a liquid one feels V_b, not the liquid's mass; the density-weighted pressure
    of Adami, Hu & Adams 2010, J. Comput. Phys. 229:5011, Sec. 2, continuous across the interface).
    Antisymmetric in a, b: conserves linear momentum pairwise."""
    p_ab = (rho_b * p_a + rho_a * p_b) / (rho_a + rho_b)
    return -(V_a * V_a + V_b * V_b) / m_a * p_ab * fab


@njit(cache=True, inline="always")
def volume_continuity_term(rho_a, V_b, vab_dot_xab, fab):
    """Continuity of the liquid-gas form: d rho_a/dt += rho_a V_b v_ab . grad_a W_ab (Colagrossi &
    Landrini 2003, J. Comput. Phys. 191:448, Sec. 2), which weighs a neighbour by its volume, not its
    mass, so a gas particle's density does not feel the liquid's."""
    return rho_a * V_b * vab_dot_xab * fab


@njit(cache=True, inline="always")
def _pair(prm, fluid_pair, same_phase, a_liquid, a_m, a_rho, a_p, a_p_rho2, a_hydro, a_mu, a_c0, b_m, b_rho, b_p,
          b_p_rho2, b_mu, b_c0, r2, xab_dot_vab, xab_dot_vcont, g_dot_xab):
    """All terms of one pair: (scalar along x_ab, scalar along v_ab, d rho_a/dt contribution, and
    fab = (dW/dr)/r for the colour gradient).
    ``a_hydro`` = rho_a / c_a^2 (s^2/m^2 kg/m^3) turns g . x_ab into the hydrostatic density difference;
    ``xab_dot_vcont`` is x_ab . v_ab for continuity, (L_a x_ab) . v_ab with prm.pressure_correction;
    ``a_c0``, ``b_c0`` are the sound speeds of the two particles' phases (m/s), ``*_p_rho2`` = p / rho^2."""
    h = prm.h
    inv_h = 1.0 / h
    r = math.sqrt(r2)
    fab = kernel_dwdq(prm.kernel, r * inv_h, prm.kernel_norm) * inv_h / r
    r2_fab = r2 * fab
    r2_eps = r2 + LAPLACIAN_EPS * h * h
    grad = fab * prm.grad_lattice        # first-derivative terms use the lattice-calibrated gradient
    if prm.multiphase:
        # a liquid particle reads its gas neighbours as void, as at a free surface: the velocity jump
        # across the interface (the gas slips past at many times the liquid speed) is no divergence of
        # the liquid's velocity
        drho = volume_continuity_term(a_rho, b_m / b_rho, xab_dot_vcont, grad) if same_phase or not a_liquid \
            else 0.0
        along_x = interphase_pressure_term(a_m, a_m / a_rho, b_m / b_rho, a_p, b_p, a_rho, b_rho, grad)
    else:
        # with the correction, xab_dot_vcont already holds (L_a x_ab) . v_ab
        drho = continuity_term(b_m, xab_dot_vcont, fab if prm.pressure_correction else grad)
        # with the corrected gradient fluid_rates adds the pressure force itself
        along_x = 0.0 if prm.pressure_correction else pressure_term(b_m, a_p_rho2, b_p_rho2, grad)
    if prm.delta > 0.0 and fluid_pair and same_phase:
        drho += density_diffusion_term(prm.delta, h, a_c0, a_rho, b_rho, a_hydro * g_dot_xab, b_m / b_rho,
                                       r2_fab, r2_eps)
    if prm.alpha_av > 0.0:
        along_x += artificial_viscosity_term(b_m, prm.alpha_av, prm.beta_av, h, 0.5 * (a_c0 + b_c0), a_rho, b_rho,
                                             xab_dot_vab, r2_eps, grad)
    along_v = 0.0
    if prm.mu > 0.0:
        along_v = prm.visc_lattice * laminar_viscosity_term(b_m, a_mu, b_mu, a_rho, b_rho, r2_fab, r2_eps)
    return along_x, along_v, drho, fab


@njit(cache=True, inline="always")
def _neighbour_share(prm, fluid_pair, a_phase, xa0, xa1, xa2, va0, va1, va2, a_m, a_rho, a_p, a_p_rho2, a_hydro, a_mu,
                     a_c0, a_corr, xs, vs_visc, vs_cont, ms, rhos, ps, p_rho2s, mus, phase, b, box, g, reach2):
    """Acceleration (three components) and d rho/dt that neighbour ``b`` of the source arrays gives particle
    a at (xa0, xa1, xa2) with velocity (va0, va1, va2), then (dW/dr)/r, x_ab and r^2; zeros and r^2 = inf
    beyond the kernel support. ``vs_visc`` is the velocity the viscous terms see, ``vs_cont`` the one
    continuity sees (both the fluid velocity for fluid pairs; Adami's mirrored and real wall velocities for
    wall pairs); ``mus`` the source viscosities (the wall takes mu_a); ``phase`` the fluid phases. With gas
    particles a wall particle takes particle a's density (its mass rho_a V_w), so that the volume-weighted
    pressure term meets the wall as a particle of a's own phase (Adami et al. 2012 derive the wall density
    from the one fluid's EOS; with two phases that density would be the liquid's for both). With
    prm.pressure_correction, continuity takes the corrected gradient L_a grad_a W_ab, ``a_corr`` = L_a.
    """
    d0 = minimum_image(xa0 - xs[b, 0], box[0])
    d1 = minimum_image(xa1 - xs[b, 1], box[1])
    d2 = minimum_image(xa2 - xs[b, 2], box[2]) if prm.dim == 3 else 0.0
    r2 = d0 * d0 + d1 * d1 + d2 * d2
    if r2 >= reach2 or r2 == 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, d0, d1, d2, np.inf
    u0 = va0 - vs_visc[b, 0]
    u1 = va1 - vs_visc[b, 1]
    u2 = va2 - vs_visc[b, 2] if prm.dim == 3 else 0.0
    xab_dot_vab = d0 * u0 + d1 * u1 + d2 * u2
    b_m, b_rho, b_c0, same_phase = ms[b], rhos[b], a_c0, True
    if fluid_pair:
        xab_dot_vcont = xab_dot_vab
        g_dot_x = g[0] * d0 + g[1] * d1 + g[2] * d2 if prm.delta > 0.0 else 0.0
        b_mu = mus[b] if prm.mu > 0.0 else a_mu
        if prm.multiphase:
            same_phase = phase[b] == a_phase
            b_c0 = a_c0 if same_phase else phase_eos(prm, phase[b])[1]
    else:
        c2 = va2 - vs_cont[b, 2] if prm.dim == 3 else 0.0
        xab_dot_vcont = d0 * (va0 - vs_cont[b, 0]) + d1 * (va1 - vs_cont[b, 1]) + d2 * c2
        g_dot_x = 0.0
        b_mu = a_mu
        if prm.multiphase:
            b_m, b_rho = a_rho * b_m / b_rho, a_rho
    if prm.pressure_correction:
        # the counterpart of the corrected pressure force (gradient_correction.py): with both corrected
        # by L_a the pressure's power balances p dV/dt particle by particle, as in the uncorrected pair
        w0 = va0 - vs_cont[b, 0]
        w1 = va1 - vs_cont[b, 1]
        w2 = va2 - vs_cont[b, 2] if prm.dim == 3 else 0.0
        xab_dot_vcont = ((a_corr[0, 0] * d0 + a_corr[0, 1] * d1 + a_corr[0, 2] * d2) * w0
                         + (a_corr[1, 0] * d0 + a_corr[1, 1] * d1 + a_corr[1, 2] * d2) * w1
                         + (a_corr[2, 0] * d0 + a_corr[2, 1] * d1 + a_corr[2, 2] * d2) * w2)
    ax, av, dr, fab = _pair(prm, fluid_pair, same_phase, a_phase == LIQUID, a_m, a_rho, a_p, a_p_rho2, a_hydro,
                            a_mu, a_c0, b_m, b_rho, ps[b], p_rho2s[b], b_mu, b_c0, r2, xab_dot_vab, xab_dot_vcont,
                            g_dot_x)
    return ax * d0 + av * u0, ax * d1 + av * u1, ax * d2 + av * u2, dr, fab, d0, d1, d2, r2


@njit(parallel=True, cache=True)
def fluid_rates(x, v, rho, p, m, mu, phase, xw, vw, vw_noslip, rhow, pw, mw, vw_noslip_gas, pw_gas, wall_unit_normal,
                ff_start, ff, fw_start, fw, box, prm, acc, drho, normal, wall_gap, wall_dir, correction):
    """Fill ``acc`` (m/s^2, shape (N, dim)) and ``drho`` (kg/m^3/s) of the fluid particles; ``mu`` (Pa s)
    is the viscosity of each fluid particle (prm.mu > 0 switches the viscous term on), ``phase`` its
    phase (phases.py; read only with prm.multiphase, when the liquid-gas forms replace the free-surface
    ones and density diffusion acts within each phase only).

    With surface tension on (prm.sigma > 0) the same pass fills the colour gradient of
    surface_tension.py for the liquid particles: ``normal`` (N, 3), 1/m, n_a = sum_b V_b grad_a W_ab over
    liquid and wall neighbours (zero for gas particles), and from the nearest wall particle w in reach
    ``wall_gap`` (m) = (x_a - x_w) . e_w - dx/2, the height above the wall surface (inf with no wall in
    reach), and ``wall_dir`` = e_w, the wall's unit normal ``wall_unit_normal[w]``.

    Fluid-wall pairs follow Adami, Hu & Adams 2012 (J. Comput. Phys. 231:7057): the wall's extrapolated
    pressure ``pw`` and density ``rhow`` enter the pressure term, its real velocity ``vw`` the continuity
    equation, and the mirrored velocity ``vw_noslip`` the viscous terms (no-slip); with gas particles the
    gas takes the wall state extrapolated from the gas alone, ``pw_gas`` and ``vw_noslip_gas`` (walls.py),
    and the liquid the one from the liquid alone (single phase: pass pw and vw_noslip again). Pairs from the
    neighbour skin beyond the kernel support are skipped before any work.

    With prm.pressure_correction the pressure force takes the corrected gradient L_a grad_a W_ab,
    ``correction`` (N, 3, 3) holding L_a (gradient_correction.correction_matrices); a wall particle's
    pressure enters through L_a of its fluid neighbour (the wall's reaction is not integrated).
    """
    n = x.shape[0]
    dim = prm.dim
    reach2 = (2.0 * prm.h) ** 2
    g = np.array([prm.gx, prm.gy, prm.gz])
    p_rho2 = p / (rho * rho)
    pw_rho2 = pw / (rhow * rhow)
    colour = prm.sigma > 0.0
    for a in prange(n):
        xa0, xa1 = x[a, 0], x[a, 1]
        va0, va1 = v[a, 0], v[a, 1]
        xa2 = x[a, 2] if dim == 3 else 0.0
        va2 = v[a, 2] if dim == 3 else 0.0
        f0 = 0.0
        f1 = 0.0
        f2 = 0.0
        drho_a = 0.0
        n0 = 0.0
        n1 = 0.0
        n2 = 0.0
        a_phase = phase[a] if prm.multiphase else LIQUID
        rho0_a, c0_a, gamma_a = phase_eos(prm, a_phase)
        a_hydro = rho[a] / sound_speed_squared(prm.eos, rho[a], rho0_a, c0_a, gamma_a) if prm.delta > 0.0 else 0.0
        a_colour = colour and a_phase == LIQUID
        corrected = prm.pressure_correction
        a_corr = correction[a] if corrected else correction[0]
        q0 = 0.0            # sum of the p_a terms of the corrected pressure force, before L_a
        q1 = 0.0
        q2 = 0.0
        for k in range(ff_start[a], ff_start[a + 1]):
            b = ff[k]
            s0, s1, s2, dr, fab, d0, d1, d2, _ = _neighbour_share(prm, True, a_phase, xa0, xa1, xa2, va0, va1, va2,
                                                                  m[a], rho[a], p[a], p_rho2[a], a_hydro, mu[a], c0_a,
                                                                  a_corr, x, v, v, m, rho, p, p_rho2, mu, phase, b, box,
                                                                  g, reach2)
            f0 += s0
            f1 += s1
            f2 += s2
            drho_a += dr
            if corrected and fab != 0.0:
                sa, c0, c1, c2 = corrected_pressure_term(m[b], p_rho2[a], p_rho2[b], fab, correction[b], d0, d1, d2)
                q0 += sa * d0
                q1 += sa * d1
                q2 += sa * d2
                f0 += c0
                f1 += c1
                f2 += c2
            if a_colour and (not prm.multiphase or phase[b] == LIQUID):
                cg = fab * m[b] / rho[b]
                n0 += cg * d0
                n1 += cg * d1
                n2 += cg * d2
        nearest2 = np.inf
        if colour:
            wall_gap[a] = np.inf
        gas_a = prm.multiphase and a_phase != LIQUID
        wall_v_visc = vw_noslip_gas if gas_a else vw_noslip
        wall_p = pw_gas if gas_a else pw
        for k in range(fw_start[a], fw_start[a + 1]):
            b = fw[k]
            s0, s1, s2, dr, fab, d0, d1, d2, r2 = _neighbour_share(prm, False, a_phase, xa0, xa1, xa2, va0, va1, va2,
                                                                   m[a], rho[a], p[a], p_rho2[a], a_hydro, mu[a],
                                                                   c0_a, a_corr, xw, wall_v_visc, vw, mw, rhow, wall_p,
                                                                   pw_rho2, mu, phase, b, box, g, reach2)
            f0 += s0
            f1 += s1
            f2 += s2
            drho_a += dr
            if corrected and fab != 0.0:
                sa = pressure_term(mw[b], p_rho2[a], pw_rho2[b], fab)     # the wall's share, through L_a
                q0 += sa * d0
                q1 += sa * d1
                q2 += sa * d2
            if not a_colour:
                continue
            cg = fab * mw[b] / rhow[b]
            n0 += cg * d0
            n1 += cg * d1
            n2 += cg * d2
            if r2 < nearest2:
                nearest2 = r2
                e0, e1, e2 = wall_unit_normal[b, 0], wall_unit_normal[b, 1], wall_unit_normal[b, 2]
                wall_gap[a] = d0 * e0 + d1 * e1 + d2 * e2 - 0.5 * prm.dx
                wall_dir[a, 0], wall_dir[a, 1], wall_dir[a, 2] = e0, e1, e2
        if colour:
            normal[a, 0], normal[a, 1], normal[a, 2] = n0, n1, n2
        if corrected:
            f0 += a_corr[0, 0] * q0 + a_corr[0, 1] * q1 + a_corr[0, 2] * q2
            f1 += a_corr[1, 0] * q0 + a_corr[1, 1] * q1 + a_corr[1, 2] * q2
            f2 += a_corr[2, 0] * q0 + a_corr[2, 1] * q1 + a_corr[2, 2] * q2
        acc[a, 0] = f0 + g[0]
        acc[a, 1] = f1 + g[1]
        if dim == 3:
            acc[a, 2] = f2 + g[2]
        drho[a] = drho_a
