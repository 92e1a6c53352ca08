"""Laplace pressure of a resting free drop, 2-D and 3-D: the inside pressure against sigma (d - 1) / R.

A lattice drop (drops.free_drop, R = 1 mm, water-like, no gas particles, no gravity) starts at the
Laplace density and relaxes for ``SETTLE_VISCOUS_TIMES`` viscous times rho R^2 / mu. The viscosity is
raised (mu = 0.05 Pa s, 0.1 in 3-D) only to settle the start-up faster: the equilibrium does not
depend on it. Measured: the mean pressure of the particles within R/2 of the centre, averaged over the
second half of the run, against sigma (d - 1) / R with R the radius of the drop's current volume;
and the largest spurious speed over the last quarter as the capillary number mu u_max / sigma.
Target (issue 3): error <= 5 % at R/dx >= 20.

``laplace-2d-gas``: the same drop inside a periodic square of gas particles (side 4R) at density
ratio 1000 and viscosity ratio 50 (the liquid-gas forms of sph/phases.py and rates.py), run for
``GAS_SETTLE_VISCOUS_TIMES`` viscous times (about one capillary time sqrt(rho R^3 / sigma): the gas's
sound speed, 32 x the liquid's, makes every step that much shorter). Measured: the jump between the
inside pressure and the mean gas pressure beyond 1.5 R, against sigma / R; and whether any gas
particle entered the drop (none may be within 0.8 R of its centre).
"""
from types import SimpleNamespace

import numpy as np

from ..sph.integrator import Integrator
from .common import advance, figure, finish
from .drops import AXI, SIGMA, free_drop, geometry_label, free_drop_in_gas, laplace_jump, viscous_time, volume_radius

TOLERANCE = {2: 0.05, 3: 0.05, AXI: 0.02}     # issue 3 (planar, 3-D); issue 17 (axisymmetric)
SETTLE_VISCOUS_TIMES = 1.5
VISCOSITY = {2: 0.05, 3: 0.1, AXI: 0.1}
RESOLUTION = {2: 20, 3: 20, AXI: 20}
QUICK_RESOLUTION = {2: 10, 3: 8, AXI: 10}
LADDER = {AXI: (10, 20, 40)}        # R/dx of the convergence table (the validated one included)
GAS_DENSITY_RATIO = 1000.0
GAS_VISCOSITY_RATIO = 50.0
GAS_SETTLE_VISCOUS_TIMES = 0.2


def settle(dim, radius_over_dx, gas=False):
    """Run the drop (in gas particles if ``gas``); returns a dict of the measured quantities."""
    mu = VISCOSITY[dim]
    integrator_options = {}
    if gas:
        state, prm, properties, periodic = free_drop_in_gas(dim, radius_over_dx, mu, GAS_DENSITY_RATIO,
                                                            GAS_VISCOSITY_RATIO)
        integrator_options = {"properties": properties, "periodic": periodic}
    else:
        state, prm = free_drop(dim, radius_over_dx, mu)
    t_end = (GAS_SETTLE_VISCOUS_TIMES if gas else SETTLE_VISCOUS_TIMES) * viscous_time(mu)
    integ = Integrator(state, prm, **integrator_options)
    samples = []

    def sample(s):
        p = integ.pressure(s)
        liquid = s.liquid()
        centre = np.average(s.x[liquid], axis=0, weights=s.m[liquid])
        if dim == AXI:
            centre[0] = 0.0                        # the rings' centre is on the axis
        radius = volume_radius(dim, float(np.sum(s.m[liquid] / s.rho[liquid])))
        r = np.linalg.norm(s.x - centre, axis=1)
        inner = liquid & (r < 0.5 * radius)
        outside = float(p[~liquid & (r > 1.5 * radius)].mean()) if gas else prm.p_back
        samples.append((s.t, (float(p[inner].mean()) - outside) / laplace_jump(dim, radius),
                        float(np.linalg.norm(s.v[liquid], axis=1).max()), int(np.sum(~liquid & (r < 0.8 * radius)))))

    _, wall = advance(state, prm, t_end, every=t_end / 200, callback=sample, integrator=integ)
    t, ratio, speed, gas_inside = (np.array(c) for c in zip(*samples))
    late = t >= 0.5 * t_end
    result = {"dim": dim, "radius_over_dx": radius_over_dx, "mu_Pa_s": mu, "particles": state.n_fluid,
              "steps": state.step, "wall_time_s": wall, "pressure_over_laplace": float(ratio[late].mean()),
              "pressure_over_laplace_std": float(ratio[late].std()),
              "error": abs(float(ratio[late].mean()) - 1.0),
              "capillary_number": mu * float(speed[t >= 0.75 * t_end].max()) / SIGMA,
              "history": {"t_s": t.tolist(), "pressure_over_laplace": ratio.tolist()}}
    if gas:
        result.update(gas_particles=int(np.sum(~state.liquid())), density_ratio=GAS_DENSITY_RATIO,
                      viscosity_ratio=GAS_VISCOSITY_RATIO, gas_particles_inside_drop_max=int(gas_inside.max()))
    return result


def run_dim(dim, quick=False, gas=False, out="."):
    resolution = (QUICK_RESOLUTION if quick else RESOLUTION)[dim]
    res = settle(dim, resolution, gas)
    if not quick and dim in LADDER:
        keys = ("radius_over_dx", "pressure_over_laplace", "capillary_number", "particles", "steps", "wall_time_s")
        res["ladder"] = [{k: rung[k] for k in keys}
                         for rung in (res if r == resolution else settle(dim, r) for r in LADDER[dim])]
    name = f"laplace-{geometry_label(dim)}" + ("-gas" if gas else "")
    tolerance = TOLERANCE[dim]
    passed = res["error"] <= tolerance and (not gas or res["gas_particles_inside_drop_max"] == 0)

    def plot(path):
        with figure(path) as ax:
            ax.plot(np.array(res["history"]["t_s"]) * 1e3, res["history"]["pressure_over_laplace"])
            ax.axhline(1.0, color="k", lw=0.8)
            ax.axhspan(1 - tolerance, 1 + tolerance, color="g", alpha=0.1, label=f"+-{100 * tolerance:g} %")
            ax.set_xlabel("t (ms)")
            ax.set_ylabel("(p_inside - p_outside) / (sigma (d-1)/R)")
            ax.set_title(f"{name}, R/dx = {res['radius_over_dx']}: {res['pressure_over_laplace']:.3f}, "
                         f"Ca = {res['capillary_number']:.1e}", fontsize=9)
            ax.legend()

    criterion = f"relative error <= {tolerance:g}" + (", no gas particle inside the drop" if gas else "")
    return finish(name, quick, "pressure jump / (sigma (d-1) / R)", res["pressure_over_laplace"], 1.0,
                  res["error"], "relative", passed, criterion,
                  res["particles"], res["steps"], res["wall_time_s"],
                  extra={k: v for k, v in res.items() if k not in ("particles", "steps", "wall_time_s", "error")},
                  plot=plot, out=out)


LAPLACE_2D = SimpleNamespace(SUMMARY="resting free drop (2-D): inside pressure vs sigma/R within 5 %, spurious Ca",
                             run=lambda quick=False, out=".": run_dim(2, quick, out=out))
LAPLACE_3D = SimpleNamespace(SUMMARY="resting free drop (3-D): inside pressure vs 2 sigma/R within 5 %, spurious Ca",
                             run=lambda quick=False, out=".": run_dim(3, quick, out=out))
LAPLACE_AXI = SimpleNamespace(SUMMARY="resting free drop (axisymmetric): inside pressure vs 2 sigma/R within 2 %, "
                                      "spurious Ca, ladder R/dx = 10, 20, 40",
                              run=lambda quick=False, out=".": run_dim(AXI, quick, out=out))
LAPLACE_2D_GAS = SimpleNamespace(SUMMARY="resting drop in gas particles (2-D, density ratio 1000): pressure jump vs "
                                         "sigma/R within 5 %, no gas inside the drop",
                                 run=lambda quick=False, out=".": run_dim(2, quick, gas=True, out=out))
