"""Surface tension at a free surface, for liquid particles with no gas particles around them.

The continuum surface force of Brackbill, Kothe & Zemach 1992 (J. Comput. Phys. 100:335, Eq. (13)),
f = sigma kappa n (force per volume, n = grad c), applied to the particles of the surface layer:

    d v_a/dt += sigma kappa_a (|n_a| / C_a) n^_a / rho_a,    C_a the local coverage (below).

* Colour gradient (Morris 2000, Int. J. Numer. Meth. Fluids 33:333, Eq. (17), with c = 1 in the liquid
  and in the wall, 0 where there are no particles): n_a = sum_b V_b grad_a W_ab over fluid and wall
  neighbours. It points into the liquid; a wall fills the kernel support like liquid. A particle is in
  the surface layer when h |n_a| >= ``SURFACE_NORMAL_MIN`` (0.57 on a flat lattice surface, 0.07 one
  layer down, ~0 inside). It is summed in the fused pair loop of rates.fluid_rates, which also finds
  each particle's height above the nearest wall.
* Curvature from the positions of the surface particles, not from the divergence of the normals: in
  the frame of particle a (tangent coordinates tau, height zeta along the inward normal), the
  heights of the surface particles within the kernel support are fitted, weights W_ab, by
  zeta = c + g . tau + tau . H tau / 2, and kappa is the mean-curvature sum of that graph,

      kappa = [tr(H) (1 + |g|^2) - g . H g] / (1 + |g|^2)^(3/2)      (> 0 on a convex drop),

  the height-function idea of VOF codes (Cummins, Francois & Kothe 2005, Comput. Struct. 83:425)
  carried to particles. The unit normal n^_a is that of the fitted graph. The fit passes through the
  centres of the surface layer, half a spacing inside the liquid's edge: kappa is moved to the edge
  as kappa / (1 + kappa (dx/2) / (d - 1)), exact for circles and spheres. Why not -div(n^): a surface
  particle pushed outward lowers its neighbours' kernel overlap, so their colour gradients tilt away
  from it -- the colour signature of a dimple -- and -div(n^) then pulls it further out (a
  particle-scale instability that ejects the surface layer of a resting drop within a viscous time).
  Its position-fitted curvature is positive, and the force restores it.
* Area per particle: the force must integrate to sigma kappa per unit area across the surface, but
  |n| is sampled on the liquid side only and only the surface layer takes the force. So the force of
  particle a is divided by the local coverage sum_b V_b |n_b| W_s(|tau_ab|) over the surface layer,
  W_s a (d-1)-dimensional weight over tangential distances calibrated to sum to one on a flat lattice
  surface (:func:`surface_density_norm`, like the gradient calibration in params.py): |n_a| V_a /
  coverage is the share of the surface particle a stands for. (A constant from the flat lattice
  instead, 0.44 at h = 1.3 dx, left the Laplace pressure 5 % high: a relaxed surface has more partly
  exposed particles than the lattice.) W_s is a Gaussian of standard deviation ``SURFACE_DENSITY_WIDTH``
  h, shifted to zero at the support 2 h (:func:`surface_density_weight`), not the SPH kernel: the
  share must follow the surface as it stretches, and a sum of the Wendland kernel over a row of
  spacing s at h = 1.3 dx changes only as s^-0.86 (s^-1.83 over a square lattice, against s^-1 and
  s^-2), its transform being large at the lattice wavenumber 2 pi / s. That lag is a spurious spring:
  on a relaxed drop strained into mode 2 it added 4 % (2-D) to the capillary restoring force, at every
  resolution. The Gaussian's transform there is exp(-(2 pi 0.7)^2 / 2) = 6e-5 at s = dx, and its sums
  follow s^-0.998 (row) and s^-2.000 (square lattice) (tests/test_surface_tension.py).
* Curvatures sharper than (d - 1)/h are capped at it: below the smoothing length nothing is resolved,
  and the cap bounds the force, so the capillary time-step limit holds for fragments too.
* Wetting (static contact angle theta, through the liquid): a surface particle less than
  ``CONTACT_LINE_HEIGHT`` dx above a wall is on the contact line if the liquid ends there along the
  wall: no fluid particle as close to the wall lies ahead of it, at least ``CONTACT_AHEAD`` dx further
  along its outward direction o and within 45 deg of it (:func:`contact_line_particles`). Its fit,
  and the fits of its surface neighbours, also see ``CONTACT_GHOSTS`` ghost points on the straight
  continuation of the surface into the wall at theta, from the particle along t = cos(theta) o -
  sin(theta) e (e the wall normal, o the outward direction along the wall, from the particle's
  normal). Without the "liquid ends" condition every particle of a film one or two spacings thick is
  within the height and gets ghosts: on the default impact's lamella at 8 ms 1,851 particles did (634
  with it, the rims of the lamella and of its holes), and the lamella kept spreading after Basilisk's
  plateau (beta_max 4.89 against 4.07 at 20 per D0; 3.84 with it, then receding as Basilisk does;
  4.28 since shifting.py leaves a surface meeting the wall unshifted).
* Axisymmetric (prm.axisymmetric, sph/axisymmetric.py): the fit is the meridional section's, and the
  azimuthal principal curvature of the surface of revolution is added (:func:`azimuthal_curvature`);
  the cap is then 2 / h.
  An actual angle
  larger than theta then reads as a concave kink and pulls the contact line outward, a smaller one
  as a convex kink and pulls it back: the contact-angle boundary condition of VOF codes (the normal
  at the wall set by theta, as in Brackbill, Kothe & Zemach 1992) in the height-fit form.

Checks: tests/test_surface_tension.py (flat film: no force; restoring force on a displaced particle;
curvature of circles and spheres) and the validations ``laplace-2d``, ``laplace-3d`` (inside pressure
sigma (d - 1) / R), ``oscillation-2d``, ``oscillation-3d``, ``sessile-30``, ``-90``, ``-120``.
"""
import math

import numpy as np
from numba import njit, prange

from .kernels import SUPPORT_RADIUS, kernel_value
from .neighbours import separation

SURFACE_NORMAL_MIN = 0.2   # h |n| from which a particle belongs to the surface layer
SURFACE_OFFSET = 0.5       # the liquid's surface lies this many dx outside the centres of its surface layer
CONTACT_LINE_HEIGHT = 1.0  # a surface particle less than this many dx above a wall can be on the contact line
CONTACT_AHEAD = 0.5        # ... if no fluid particle as close to the wall is this many dx or more ahead of it
CONTACT_GHOSTS = 2         # ghost points per contact-line particle, one dx apart along the imposed surface
MAX_CURVATURE_H = 1.0     # |kappa| is capped at (d - 1) / h: a radius of curvature below h is not resolved,
#                            and the cap bounds the force, so the capillary time-step limit holds
SURFACE_DENSITY_WIDTH = 0.54  # standard deviation of W_s in h: 0.7 dx at h = 1.3 dx (its lattice sums then follow
#                               a stretch to 0.2 %; at h = 1.1 dx, 0.6 dx, to 2.3 %)
AXIS_BLEND_H = 3.0         # axisymmetric: within this many h of the axis the azimuthal curvature is blended into
#                            the meridional one (azimuthal_curvature)
CONTACT_MIN_TILT = 0.2     # |tangential part of n^| below this (surface within 11.5 deg of parallel to the
#                            wall, e.g. a film one particle thick): no contact line is recognised, no ghosts


@njit(cache=True)
def _solve(a, b, n):
    """Solve the n x n system a y = b in place (Gaussian elimination, partial pivoting); False if singular."""
    for col in range(n):
        piv = col
        for row in range(col + 1, n):
            if abs(a[row, col]) > abs(a[piv, col]):
                piv = row
        if abs(a[piv, col]) < 1e-12 * (abs(a[0, 0]) + 1e-300):
            return False
        if piv != col:
            for k in range(n):
                a[col, k], a[piv, k] = a[piv, k], a[col, k]
            b[col], b[piv] = b[piv], b[col]
        for row in range(col + 1, n):
            f = a[row, col] / a[col, col]
            for k in range(col, n):
                a[row, k] -= f * a[col, k]
            b[row] -= f * b[col]
    for col in range(n - 1, -1, -1):
        s = b[col]
        for k in range(col + 1, n):
            s -= a[col, k] * b[k]
        b[col] = s / a[col, col]
    return True


@njit(cache=True, inline="always")
def _basis(dim, t1, t2, phi):
    """Fill phi with the quadratic basis in tangent coordinates (units of h): 3 terms in 2-D, 6 in 3-D."""
    phi[0] = 1.0
    phi[1] = t1
    if dim == 2:
        phi[2] = 0.5 * t1 * t1
    else:
        phi[2] = t2
        phi[3] = 0.5 * t1 * t1
        phi[4] = t1 * t2
        phi[5] = 0.5 * t2 * t2


@njit(cache=True)
def _tangent_frame(n0, n1, n2, dim):
    """Two unit tangent vectors orthogonal to the unit vector n (the second is zero in 2-D)."""
    if dim == 2:
        return -n1, n0, 0.0, 0.0, 0.0, 0.0
    # the axis least aligned with n, made orthogonal to it
    if abs(n0) <= abs(n1) and abs(n0) <= abs(n2):
        e0, e1, e2 = 1.0, 0.0, 0.0
    elif abs(n1) <= abs(n2):
        e0, e1, e2 = 0.0, 1.0, 0.0
    else:
        e0, e1, e2 = 0.0, 0.0, 1.0
    dot = e0 * n0 + e1 * n1 + e2 * n2
    a0, a1, a2 = e0 - dot * n0, e1 - dot * n1, e2 - dot * n2
    s = math.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
    a0, a1, a2 = a0 / s, a1 / s, a2 / s
    return a0, a1, a2, n1 * a2 - n2 * a1, n2 * a0 - n0 * a2, n0 * a1 - n1 * a0


@njit(cache=True, inline="always")
def _add_point(dim, w, zeta, tau1, tau2, phi, mat, rhs):
    """Add one weighted point (height zeta at tangent coordinates tau, units of h) to the normal equations."""
    nb = phi.shape[0]
    _basis(dim, tau1, tau2, phi)
    for i in range(nb):
        rhs[i] += w * phi[i] * zeta
        for j in range(nb):
            mat[i, j] += w * phi[i] * phi[j]


@njit(cache=True, inline="always")
def _outward_along_wall(n0, n1, n2, e):
    """(o0, o1, o2, tilt): the outward unit direction along the wall of unit normal ``e`` for a particle of
    inward unit normal n (minus n's part along the wall, normalised), and the length of that part."""
    along = n0 * e[0] + n1 * e[1] + n2 * e[2]
    o0, o1, o2 = -(n0 - along * e[0]), -(n1 - along * e[1]), -(n2 - along * e[2])
    omag = math.sqrt(o0 * o0 + o1 * o1 + o2 * o2)
    if omag == 0.0:
        return 0.0, 0.0, 0.0, 0.0
    return o0 / omag, o1 / omag, o2 / omag, omag


@njit(parallel=True, cache=True)
def contact_line_particles(x, normal, wall_gap, wall_dir, ff_start, ff, box, prm, on_line):
    """Set ``on_line[a]`` for the surface particles on a contact line: less than CONTACT_LINE_HEIGHT dx
    above a wall, their normal tilted from the wall's by CONTACT_MIN_TILT or more, and no fluid particle
    that near the wall at least CONTACT_AHEAD dx ahead of them along their outward direction o, within
    45 deg of o (the liquid ends there along the wall)."""
    dim = prm.dim
    near = CONTACT_LINE_HEIGHT * prm.dx
    ahead_min = CONTACT_AHEAD * prm.dx
    for a in prange(x.shape[0]):
        on_line[a] = False
        mag = math.sqrt(normal[a, 0] ** 2 + normal[a, 1] ** 2 + normal[a, 2] ** 2)
        if not prm.wetting or wall_gap[a] >= near or mag * prm.h < SURFACE_NORMAL_MIN:
            continue
        e = wall_dir[a]
        o0, o1, o2, tilt = _outward_along_wall(normal[a, 0] / mag, normal[a, 1] / mag, normal[a, 2] / mag, e)
        if tilt < CONTACT_MIN_TILT:
            continue
        ends = True
        for k in range(ff_start[a], ff_start[a + 1]):
            b = ff[k]
            if wall_gap[b] >= near:
                continue
            d0, d1, d2 = separation(x[b], x, a, box, dim)      # x_b - x_a
            ahead = d0 * o0 + d1 * o1 + d2 * o2
            if ahead < ahead_min:
                continue
            up = d0 * e[0] + d1 * e[1] + d2 * e[2]
            if d0 * d0 + d1 * d1 + d2 * d2 - up * up - ahead * ahead < ahead * ahead:
                ends = False
                break
        on_line[a] = ends


@njit(cache=True, inline="always")
def _contact_ghosts(prm, xa, xb, nb_unit, gap, e, n0, n1, n2, s0, s1, s2, u0, u1, u2, phi, mat, rhs):
    """Add the ghost points of contact-line particle b (position ``xb``, inward unit normal ``nb_unit``,
    height ``gap`` above the wall of unit normal ``e``) to the fit of particle a: points on the straight
    continuation of the surface into the wall at the static contact angle (b is on the contact line,
    :func:`contact_line_particles`, so its normal is tilted from the wall's). Returns the number added
    (a fit needs as many real points as it has unknowns, plus one, ghosts included)."""
    h = prm.h
    dim = prm.dim
    if prm.sin_theta < 1e-6:
        return 0
    o0, o1, o2, _ = _outward_along_wall(nb_unit[0], nb_unit[1], nb_unit[2], e)
    t0 = prm.cos_theta * o0 - prm.sin_theta * e[0]
    t1 = prm.cos_theta * o1 - prm.sin_theta * e[1]
    t2 = prm.cos_theta * o2 - prm.sin_theta * e[2]
    to_wall = max(gap, 0.0) / prm.sin_theta
    reach2 = (SUPPORT_RADIUS * h) ** 2
    added = 0
    for k in range(1, CONTACT_GHOSTS + 1):
        s = to_wall + k * prm.dx
        g0 = xb[0] + s * t0 - xa[0]
        g1 = xb[1] + s * t1 - xa[1]
        g2 = (xb[2] + s * t2 - xa[2]) if dim == 3 else 0.0
        r2 = g0 * g0 + g1 * g1 + g2 * g2
        if r2 >= reach2:
            continue
        w = kernel_value(prm.kernel, math.sqrt(r2) / h, prm.kernel_norm)
        _add_point(dim, w, (g0 * n0 + g1 * n1 + g2 * n2) / h, (g0 * s0 + g1 * s1 + g2 * s2) / h,
                   (g0 * u0 + g1 * u1 + g2 * u2) / h, phi, mat, rhs)
        added += 1
    return added


@njit(parallel=True, cache=True)
def surface_tension_acceleration(x, m, rho, sigma, normal, wall_gap, wall_dir, ff_start, ff, box, prm, acc, curvature,
                                 on_line):
    """Add sigma_a kappa_a (|n_a| / S) n^_a / rho_a to ``acc`` (m/s^2) for the surface layer, sigma_a (N/m)
    the surface tension at particle a (its normal part only: no Marangoni stress); write kappa_a
    (1/m, 0 off the surface layer or where the fit is singular) to ``curvature``. ``on_line`` (bool, N)
    is scratch: it receives :func:`contact_line_particles`."""
    contact_line_particles(x, normal, wall_gap, wall_dir, ff_start, ff, box, prm, on_line)
    n = x.shape[0]
    dim = prm.dim
    h = prm.h
    reach2 = (SUPPORT_RADIUS * h) ** 2
    nb = 3 if dim == 2 else 6
    w0 = kernel_value(prm.kernel, 0.0, prm.kernel_norm)
    w0_surface = surface_density_weight(0.0, prm.surface_density_norm)
    m_over_rho = m / rho
    for a in prange(n):
        curvature[a] = 0.0
        mag = math.sqrt(normal[a, 0] ** 2 + normal[a, 1] ** 2 + normal[a, 2] ** 2)
        if mag * h < SURFACE_NORMAL_MIN:
            continue
        n0, n1, n2 = normal[a, 0] / mag, normal[a, 1] / mag, normal[a, 2] / mag
        s0, s1, s2, u0, u1, u2 = _tangent_frame(n0, n1, n2, dim)
        xa = np.zeros(3)
        for d in range(dim):
            xa[d] = x[a, d]
        mat = np.zeros((nb, nb))
        rhs = np.zeros(nb)
        phi = np.zeros(nb)
        _add_point(dim, w0, 0.0, 0.0, 0.0, phi, mat, rhs)
        count = 1
        ghosts = 0
        coverage = m_over_rho[a] * mag * w0_surface
        unit = np.zeros(3)
        if on_line[a]:
            unit[0], unit[1], unit[2] = n0, n1, n2
            ghosts += _contact_ghosts(prm, xa, xa, unit, wall_gap[a], wall_dir[a], n0, n1, n2, s0, s1, s2, u0, u1, u2,
                            phi, mat, rhs)
        for k in range(ff_start[a], ff_start[a + 1]):
            b = ff[k]
            if (normal[b, 0] ** 2 + normal[b, 1] ** 2 + normal[b, 2] ** 2) * h * h < SURFACE_NORMAL_MIN ** 2:
                continue
            d0, d1, d2 = separation(x[b], x, a, box, dim)      # x_b - x_a
            r2 = d0 * d0 + d1 * d1 + d2 * d2
            if r2 >= reach2:
                continue
            w = kernel_value(prm.kernel, math.sqrt(r2) / h, prm.kernel_norm)
            zeta = (d0 * n0 + d1 * n1 + d2 * n2) / h
            tau1, tau2 = (d0 * s0 + d1 * s1 + d2 * s2) / h, (d0 * u0 + d1 * u1 + d2 * u2) / h
            mag_b = math.sqrt(normal[b, 0] ** 2 + normal[b, 1] ** 2 + normal[b, 2] ** 2)
            coverage += m_over_rho[b] * mag_b * surface_density_weight(math.sqrt(tau1 * tau1 + tau2 * tau2),
                                                                       prm.surface_density_norm)
            _add_point(dim, w, zeta, tau1, tau2, phi, mat, rhs)
            count += 1
            if on_line[b]:
                xb = np.zeros(3)
                for d in range(dim):
                    xb[d] = xa[d] + (d0 if d == 0 else (d1 if d == 1 else d2))
                for d in range(3):
                    unit[d] = normal[b, d] / mag_b
                ghosts += _contact_ghosts(prm, xa, xb, unit, wall_gap[b], wall_dir[b], n0, n1, n2, s0, s1, s2, u0, u1, u2,
                                phi, mat, rhs)
        if count < nb or count + ghosts < nb + 1 or not _solve(mat, rhs, nb):
            continue
        if dim == 2:
            g1, g2 = rhs[1], 0.0
            h11, h12, h22 = rhs[2], 0.0, 0.0
        else:
            g1, g2 = rhs[1], rhs[2]
            h11, h12, h22 = rhs[3], rhs[4], rhs[5]
        slope2 = g1 * g1 + g2 * g2
        kappa_centres = ((h11 + h22) * (1.0 + slope2) - (g1 * g1 * h11 + 2.0 * g1 * g2 * h12 + g2 * g2 * h22)) \
            / (1.0 + slope2) ** 1.5 / h
        kappa = kappa_centres / (1.0 + kappa_centres * SURFACE_OFFSET * prm.dx / (dim - 1))
        kappa = max(-MAX_CURVATURE_H * (dim - 1) / h, min(MAX_CURVATURE_H * (dim - 1) / h, kappa))
        # inward unit normal of the fitted graph: n^ - g . t, normalised
        f0 = n0 - g1 * s0 - g2 * u0
        f1 = n1 - g1 * s1 - g2 * u1
        f2 = n2 - g1 * s2 - g2 * u2
        fn = math.sqrt(f0 * f0 + f1 * f1 + f2 * f2)
        if prm.axisymmetric:
            r_edge = ring_surface_radius(xa[0], f0 / fn, prm)
            kappa += azimuthal_curvature(r_edge, f0 / fn, kappa, prm)
            kappa = max(-2.0 * MAX_CURVATURE_H / h, min(2.0 * MAX_CURVATURE_H / h, kappa))
        curvature[a] = kappa
        scale = sigma[a] * kappa * mag / (coverage * rho[a] * fn)
        if prm.axisymmetric:     # the ring's surface is at r_edge, its mass at r (ring_surface_radius)
            scale *= r_edge / abs(xa[0])
        acc[a, 0] += scale * f0
        acc[a, 1] += scale * f1
        if dim == 3:
            acc[a, 2] += scale * f2


@njit(cache=True, inline="always")
def azimuthal_curvature(r, n_r, kappa_meridional, prm):
    """The second principal curvature (1/m, > 0 on a convex drop) of a surface of revolution about the z
    axis at radius ``r`` (m; ring_surface_radius) where its inward unit normal has the radial component
    ``n_r``: -n_r / r (for a sphere
    of radius R, n_r = -r / R and the curvature is 1 / R; Kralchevsky & Nagayama 2001, Particles at
    Fluid Interfaces and Membranes, Eq. (2.20)).

    Near the axis both n_r and r go to zero and their ratio takes the noise of n_r times 1 / r; within
    w = AXIS_BLEND_H h of it the smooth-surface limit, equal principal curvatures on the axis, is blended
    in linearly: kappa_az = (1 - r/w) kappa_meridional + (r/w)(-n_r / r) = (1 - r/w) kappa_meridional
    - n_r / w, with no 1/r left (exact for spheres at every r). The width is measured: on a resting free
    drop at water's viscosity (R/dx = 20) the largest speed after 1.4 ms was 0.42, 0.11 and 0.10 m/s
    with w = h, 3 h and 4 h (w = 2 h broke down at 1.3 ms; planar 2-D: 0.05 m/s), the pole's particles
    carrying the noise."""
    width = AXIS_BLEND_H * prm.h
    if r >= width:
        return -n_r / r
    return (1.0 - r / width) * kappa_meridional - n_r / width


@njit(cache=True, inline="always")
def ring_surface_radius(r_centre, n_r, prm):
    """Axisymmetric: the radius (m) of the surface a ring at ``r_centre`` stands for, half a spacing outside
    its centre along the outward normal (inward unit normal's radial part ``n_r``): r_edge = r_centre -
    n_r dx / 2. Its area is 2 pi r_edge l while its mass is 2 pi r_centre rho A, so the planar surface
    force per unit mass takes the factor r_edge / r_centre (1 + dx / 2R on the equator of a drop of
    radius R, 1 at its poles)."""
    return max(abs(r_centre) - n_r * SURFACE_OFFSET * prm.dx, 0.0)


@njit(cache=True, inline="always")
def surface_density_weight(q, norm):
    """W_s(q) = norm (exp(-q^2 / 2 w^2) - exp(-2 / w^2)) for q = |tau| / h < 2, w = SURFACE_DENSITY_WIDTH;
    0 beyond."""
    if q >= SUPPORT_RADIUS:
        return 0.0
    inv = 0.5 / (SURFACE_DENSITY_WIDTH * SURFACE_DENSITY_WIDTH)
    return norm * (math.exp(-q * q * inv) - math.exp(-SUPPORT_RADIUS * SUPPORT_RADIUS * inv))


def surface_density_norm(dim, smoothing_ratio, dx):
    """Normalisation (1/m^(dim-1)) of W_s such that it sums to exactly one over a flat lattice surface
    of spacing ``dx`` (the same lattice calibration as params.gradient_lattice_factor)."""
    h = smoothing_ratio
    reach = int(math.ceil(SUPPORT_RADIUS * h))
    ticks = np.arange(-reach, reach + 1, dtype=float)
    pts = np.stack(np.meshgrid(*([ticks] * (dim - 1)), indexing="ij"), axis=-1).reshape(-1, dim - 1)
    q = np.sqrt((pts ** 2).sum(axis=1)) / h
    total = sum(surface_density_weight(float(qi), 1.0) for qi in q)
    return 1.0 / (total * dx ** (dim - 1))
