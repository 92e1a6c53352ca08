"""Sessile drops, 2-D: a half drop placed on a wall relaxes to the circular cap of the static contact
angle (30, 90 and 120 deg).

The drop (drops.sessile_drop: half of a lattice drop of R = 1 mm, water-like, no gravity, so the
equilibrium is a cap) starts as a 90 deg cap and runs for ``SETTLE_VISCOUS_TIMES`` x rho R^2 / mu
(mu = 0.05 Pa s, raised only to settle faster). The wall is no-slip (Adami et al. 2012); the contact
line moves by the slip of about one particle spacing that the discretisation allows, as in VOF codes.
Measured over the last ``MEASURE_FRACTION`` of the run:
* the contact angle of the circle fitted (least squares) to the surface-layer particles more than
  2 dx above the wall, its radius taken half a spacing outside their centres, the liquid's edge;
* the base radius, half the contact width, where the contact width is read between the two points of
  the first particle layer's height (dx/2 above the wall surface) at which the liquid fills half of the
  kernel support left free by the wall: sum_liquid V_b W / (1 - sum_wall V_w W) = 1/2, the SPH colour
  function's mid contour (Morris 2000) measured above a wall. Unlike the outermost wall-adjacent
  particle (at R/dx = 20 the base spans 14 spacings, so one particle more or less on the wall moves
  that reading by 7 %, more than the target), the contour moves continuously with the particles.
The references are the set angle and the half-width of the circular segment of the drop's area at
that angle, taken at the height where the width is read (dx/2): a segment at 120 deg overhangs its base,
and there it is 0.29 dx wider than at the wall (2 % of the base at R/dx = 20), at 30 deg 0.87 dx
narrower (drops.cap_half_width); the base radius at the wall is reported beside it. Targets (issue 3):
angle within 5 deg, base radius within 5 %.

One run is one sample of a chaotic process: the drop's left-right symmetry breaks from round-off and
its contact line moves in stick-slip steps of about a spacing, so at 120 deg a change of the viscosity
by 1 %, which cannot move the equilibrium, moved one run's base radius error from 3.8 % to 6-7 %. The
full-resolution result is therefore the mean over ``ENSEMBLE`` runs, the first from the lattice, the
others from positions jittered by ``JITTER_OVER_DX`` dx (seeded normal deviates), with the spread
reported; the reduced-resolution run is the first alone.
"""
import math
from types import SimpleNamespace

import numpy as np
from numba import njit

from ..sph.integrator import Integrator
from ..sph.kernels import SUPPORT_RADIUS, kernel_value
from ..sph.surface_tension import SURFACE_NORMAL_MIN
from .common import advance, figure, finish
from .drops import cap_base_radius, cap_half_width, sessile_drop, viscous_time

ANGLE_TOLERANCE_DEG = 5.0
BASE_TOLERANCE = 0.05
VISCOSITY = 0.05
SETTLE_VISCOUS_TIMES = 5.0
MEASURE_FRACTION = 0.1
DIM = 2
RESOLUTION = 20
QUICK_RESOLUTION = 10
ENSEMBLE = 4
JITTER_OVER_DX = 1e-3


def surface_layer(integ, state):
    """Boolean mask of the fluid particles in the surface layer (surface_tension.SURFACE_NORMAL_MIN)."""
    lists = integ._current_neighbours(state)
    integ._rates(state, state.x, state.v, state.rho, lists)      # fills the colour gradient integ.normal
    return np.linalg.norm(integ.normal, axis=1) * integ.prm.h >= SURFACE_NORMAL_MIN


@njit(cache=True)
def _kernel_sums(points, xs, vols, prm):
    """sum_b vols[b] W(points[i] - xs[b]) for every row of ``points`` (-)."""
    out = np.zeros(points.shape[0])
    reach = SUPPORT_RADIUS * prm.h
    for i in range(points.shape[0]):
        for b in range(xs.shape[0]):
            r = math.sqrt(np.sum((points[i] - xs[b]) ** 2))
            if r < reach:
                out[i] += vols[b] * kernel_value(prm.kernel, r / prm.h, prm.kernel_norm)
    return out


def contact_half_width(x, vol, wall_x, wall_vol, prm):
    """Half the contact width (m) of a 2-D drop on the wall z = 0: between the outermost points at
    height dx/2 where the liquid fills half the kernel support the wall leaves free (module docstring)."""
    step = prm.dx / 20.0
    xs = np.arange(x[:, 0].min() - 2.0 * prm.h, x[:, 0].max() + 2.0 * prm.h, step)
    points = np.column_stack([xs, np.full(xs.size, 0.5 * prm.dx)])
    free = 1.0 - _kernel_sums(points, wall_x, np.full(wall_x.shape[0], wall_vol), prm)
    filled = np.flatnonzero(_kernel_sums(points, x, vol, prm) >= 0.5 * free)
    return 0.5 * (xs[filled[-1]] - xs[filled[0]] + step)


def cap_geometry(x, surface, dx):
    """(contact angle in deg, base radius in m) of the cap: the angle from the circle fitted to the surface
    particles more than 2 dx above the wall, the base from the outermost particle on the wall."""
    dim = x.shape[1]
    pts = x[surface & (x[:, -1] > 2.0 * dx)]
    # |p|^2 = 2 c . p + k, linear least squares for the centre c and k = R^2 - |c|^2
    lhs = np.column_stack([2.0 * pts, np.ones(len(pts))])
    sol = np.linalg.lstsq(lhs, (pts ** 2).sum(axis=1), rcond=None)[0]
    centre = sol[:dim]
    radius = math.sqrt(sol[dim] + centre @ centre) + 0.5 * dx
    angle = math.degrees(math.acos(max(-1.0, min(1.0, -centre[-1] / radius))))
    on_wall = x[:, -1] < dx
    lateral = np.linalg.norm(x[on_wall, :-1] - centre[:-1], axis=1)
    return angle, float(lateral.max()) + 0.5 * dx


def relax(angle, radius_over_dx, seed=None):
    """One relaxation run; ``seed`` (None: the lattice as it is) jitters the initial positions."""
    state, prm, normal = sessile_drop(DIM, radius_over_dx, VISCOSITY, angle)
    if seed is not None:
        state.x += np.random.default_rng(seed).normal(0.0, JITTER_OVER_DX * prm.dx, state.x.shape)
    t_end = SETTLE_VISCOUS_TIMES * viscous_time(VISCOSITY)
    probe = Integrator(state, prm, wall_unit_normal=normal)
    samples = []

    def sample(s):
        probe.invalidate_neighbours()
        th, outermost = cap_geometry(s.x, surface_layer(probe, s), prm.dx)
        base = contact_half_width(s.x, s.m / s.rho, s.wall_x, s.wall_volume, prm)
        samples.append((s.t, th, base, outermost))

    _, wall = advance(state, prm, t_end, every=t_end / 60, callback=sample, wall_unit_normal=normal)
    t, th, base, outermost = (np.array(c) for c in zip(*samples))
    late = t >= (1.0 - MEASURE_FRACTION) * t_end
    area = float(np.sum(state.m / state.rho))
    base_ref = cap_half_width(DIM, area, angle, 0.5 * prm.dx)
    return {"contact_angle_set_deg": angle, "contact_angle_deg": float(th[late].mean()),
            "base_radius_m": float(base[late].mean()), "base_radius_ref_m": base_ref,
            "cap_base_radius_at_wall_m": cap_base_radius(DIM, area, angle),
            "base_radius_outermost_m": float(outermost[late].mean()),
            "angle_error_deg": abs(float(th[late].mean()) - angle),
            "base_error": abs(float(base[late].mean()) - base_ref) / base_ref,
            "radius_over_dx": radius_over_dx, "particles": state.n_fluid, "steps": state.step, "wall_time_s": wall,
            "history": {"t_s": t.tolist(), "angle_deg": th.tolist(), "base_m": base.tolist(),
                        "base_outermost_m": outermost.tolist()},
            "final_x": state.x.tolist()}


def run_angle(angle, quick=False, out="."):
    seeds = [None] if quick else [None, *range(1, ENSEMBLE)]
    members = [relax(angle, QUICK_RESOLUTION if quick else RESOLUTION, seed) for seed in seeds]
    res = dict(members[0])
    angles = np.array([r["contact_angle_deg"] for r in members])
    bases = np.array([r["base_radius_m"] for r in members])
    base_ref = res["base_radius_ref_m"]
    res.update(contact_angle_deg=float(angles.mean()), angle_error_deg=abs(float(angles.mean()) - angle),
               base_radius_m=float(bases.mean()), base_error=abs(float(bases.mean()) - base_ref) / base_ref,
               base_radius_outermost_m=float(np.mean([r["base_radius_outermost_m"] for r in members])),
               wall_time_s=float(sum(r["wall_time_s"] for r in members)),
               ensemble=[{"seed": seed, "contact_angle_deg": r["contact_angle_deg"],
                          "base_error_signed": r["base_radius_m"] / base_ref - 1.0, "wall_time_s": r["wall_time_s"]}
                         for seed, r in zip(seeds, members)])

    def plot(path):
        with figure(path, 2, (10, 3.5)) as (ax, ax2):
            x = np.array(res["final_x"])
            ax.plot(x[:, 0] * 1e3, x[:, 1] * 1e3, ".", ms=2)
            ax.set_aspect("equal")
            ax.set_xlabel("x (mm)")
            ax.set_title(f"sessile {angle:g} deg, mean of {len(members)}: {res['contact_angle_deg']:.1f} deg, base "
                         f"{res['base_radius_m'] * 1e3:.3f} mm (cap at dx/2: {res['base_radius_ref_m'] * 1e3:.3f})", fontsize=9)
            for r in members:
                ax2.plot(np.array(r["history"]["t_s"]) * 1e3, r["history"]["angle_deg"], lw=0.8)
            ax2.axhline(angle, color="k", lw=0.8)
            ax2.set_xlabel("t (ms)")
            ax2.set_ylabel("contact angle (deg)")

    passed = res["angle_error_deg"] <= ANGLE_TOLERANCE_DEG and res["base_error"] <= BASE_TOLERANCE
    extra = {k: v for k, v in res.items() if k not in ("particles", "steps", "wall_time_s", "final_x",
                                                      "contact_angle_deg", "contact_angle_set_deg")}
    return finish(f"sessile-{angle:g}", quick, "equilibrium contact angle (deg)", res["contact_angle_deg"], angle,
                  res["angle_error_deg"], "absolute deg", passed,
                  f"angle within {ANGLE_TOLERANCE_DEG:g} deg and base radius within {100 * BASE_TOLERANCE:g} %",
                  res["particles"], res["steps"], res["wall_time_s"], extra={"dimension": DIM, **extra}, plot=plot,
                  out=out)


def _variant(angle):
    return SimpleNamespace(SUMMARY=f"2-D sessile drop at {angle} deg: angle within 5 deg, base radius within 5 %",
                           run=lambda quick=False, out=".": run_angle(float(angle), quick, out=out))


SESSILE = {f"sessile-{a}": _variant(a) for a in (30, 90, 120)}
