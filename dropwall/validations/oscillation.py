"""Mode-2 capillary oscillation of a free drop, 2-D and 3-D: the period against Rayleigh / Lamb.

Inviscid linear theory (validation-data/CORRELATIONS.md, Sec. 6; outer fluid neglected, as here):
omega^2 = n (n^2 - 1) sigma / (rho R^3) for a cylinder (2-D, n = 2: 6 sigma / (rho R^3)) and
omega^2 = l (l - 1)(l + 2) sigma / (rho R^3) for a sphere (3-D, l = 2: 8 sigma / (rho R^3)).

The drop (drops.free_drop, R = 1 mm, water-like) starts round, at the Laplace density, with the
mode-2 potential flow u = a (x, -y) (2-D) or u = a (-x/2, -y/2, z) (3-D), a = 0.05 omega, i.e. a
shape amplitude of about 5 % of R (linear regime). The viscosity, 1 mPa s, damps the mode at a
rate gamma ~ 5 nu / R^2 = 0.7 % of omega, which lowers the frequency by a factor sqrt(1 - (gamma/
omega)^2) = 1 - 3e-5: negligible. The sound speed is 20 x the capillary speed so that the
compressibility of the liquid shifts the period by well under 1 %. Measured: the period of a
least-squares fit of a damped sinusoid A exp(-g t) sin(w t + phi) + c to the deformation moment
sum m (x^2 - y^2) (2-D) or sum m (z^2 - (x^2 + y^2)/2) (3-D) over ``PERIODS`` periods. (Zero
crossings after subtracting the record's mean, used before, are biased when the record holds an odd
number of half periods: the mean of 2.5 periods of a sine is 13 % of its amplitude, which moved
alternate crossings by 2 % of a period; at R/dx = 20 the crossings gave 6.5 %, the fit 5.4 %.)
Besides the validated resolution, the result holds a ladder of R/dx (``LADDER``) with the error and
the wall time of each, in 2-D also with numerics.pressure_correction on (sph/gradient_correction.py).
Target (issue 3): error <= 5 %.
"""
import math
from types import SimpleNamespace

import numpy as np
from scipy.optimize import curve_fit

from .common import advance, figure, finish
from .drops import AXI, RADIUS, RHO, SIGMA, free_drop, geometry_label

TOLERANCE = 0.05
VISCOSITY = 1.0e-3
AMPLITUDE = 0.05          # a / omega
PERIODS = 2.5
SOUND_SPEED_FACTOR = 20.0
RESOLUTION = {2: 20, 3: 15, AXI: 20}
QUICK_RESOLUTION = {2: 10, 3: 8, AXI: 10}
LADDER = {2: (10, 20, 30, 40), 3: (8, 15), AXI: (10, 20, 40)}   # R/dx of the convergence table (validated one included)
TOLERANCE_BY_DIM = {2: TOLERANCE, 3: TOLERANCE, AXI: 0.03}      # issue 3 (planar, 3-D); issue 17 (axisymmetric)


def rayleigh_omega(dim):
    """Angular frequency (rad/s) of mode 2 of an inviscid drop of radius RADIUS."""
    factor = 6.0 if dim == 2 else 8.0             # AXI: the sphere
    return math.sqrt(factor * SIGMA / (RHO * RADIUS ** 3))


def deformation(x, m, dim):
    """The mode-2 moment (kg m^2): sum m (x^2 - y^2) in 2-D, sum m (z^2 - (x^2 + y^2) / 2) in 3-D, and
    sum m (z^2 - r^2 / 2) for AXI (x = (r, z), m the ring masses)."""
    c = np.average(x, axis=0, weights=m)
    if dim == AXI:
        return float(np.sum(m * ((x[:, 1] - c[1]) ** 2 - 0.5 * x[:, 0] ** 2)))
    d = x - c
    if dim == 2:
        return float(np.sum(m * (d[:, 0] ** 2 - d[:, 1] ** 2)))
    return float(np.sum(m * (d[:, 2] ** 2 - 0.5 * (d[:, 0] ** 2 + d[:, 1] ** 2))))


def damped_sine(t, amplitude, decay, omega, phase, offset):
    """A exp(-decay t) sin(omega t + phase) + offset."""
    return amplitude * np.exp(-decay * t) * np.sin(omega * t + phase) + offset


def period_from_fit(t, signal, period_guess):
    """Period (s) and decay rate (1/s) of the least-squares damped sinusoid through ``signal``(t)."""
    signal = np.asarray(signal)
    guess = [np.abs(signal).max(), 0.0, 2.0 * math.pi / period_guess, 0.0, 0.0]
    (_, decay, omega, _, _), _ = curve_fit(damped_sine, t, signal, p0=guess, maxfev=20000)
    return 2.0 * math.pi / abs(omega), float(decay)


def oscillate(dim, radius_over_dx, pressure_correction=False):
    omega = rayleigh_omega(dim)
    a = AMPLITUDE * omega
    if dim == 2:
        field = lambda x: np.column_stack([a * x[:, 0], -a * x[:, 1]])
    elif dim == AXI:
        field = lambda x: np.column_stack([-0.5 * a * x[:, 0], a * x[:, 1]])
    else:
        field = lambda x: np.column_stack([-0.5 * a * x[:, 0], -0.5 * a * x[:, 1], a * x[:, 2]])
    state, prm = free_drop(dim, radius_over_dx, VISCOSITY, velocity=field, sound_speed_factor=SOUND_SPEED_FACTOR,
                           pressure_correction=pressure_correction)
    period_ref = 2.0 * math.pi / omega
    t_end = PERIODS * period_ref
    t, moment = [], []

    def sample(s):
        t.append(s.t)
        moment.append(deformation(s.x, s.m, dim))

    _, wall = advance(state, prm, t_end, every=period_ref / 100, callback=sample)
    t, moment = np.array(t), np.array(moment)
    period, decay = period_from_fit(t, moment, period_ref)
    return {"dim": dim, "radius_over_dx": radius_over_dx, "period_s": period, "period_ref_s": period_ref,
            "error": abs(period - period_ref) / period_ref, "signed_error": (period - period_ref) / period_ref,
            "decay_per_period": decay * period_ref, "particles": state.n_fluid, "steps": state.step,
            "wall_time_s": wall, "history": {"t_s": t.tolist(), "moment": moment.tolist()}}


def run_dim(dim, quick=False, out="."):
    resolution = (QUICK_RESOLUTION if quick else RESOLUTION)[dim]
    res = oscillate(dim, resolution)
    if not quick:
        keys = ("radius_over_dx", "signed_error", "particles", "steps", "wall_time_s")
        res["ladder"] = [{k: rung[k] for k in keys}
                         for rung in (res if r == resolution else oscillate(dim, r) for r in LADDER[dim])]
        if dim == 2:
            res["ladder_pressure_correction"] = [{k: rung[k] for k in keys} for rung in
                                                 (oscillate(dim, r, pressure_correction=True) for r in LADDER[dim])]

    def plot(path):
        with figure(path) as ax:
            t = np.array(res["history"]["t_s"])
            mom = np.array(res["history"]["moment"])
            ax.plot(t * 1e3, mom / np.abs(mom).max(), label="SPH")
            ax.plot(t * 1e3, np.sin(2 * np.pi * t / res["period_ref_s"]), "k--", lw=0.8,
                    label="inviscid linear theory (phase)")
            ax.set_xlabel("t (ms)")
            ax.set_ylabel("mode-2 moment (normalised)")
            ax.set_title(f"oscillation {label}, R/dx = {res['radius_over_dx']}: T = {res['period_s'] * 1e3:.3f} ms "
                         f"vs {res['period_ref_s'] * 1e3:.3f} ms ({100 * res['error']:.1f} %)", fontsize=9)
            ax.legend(fontsize=8)

    tolerance = TOLERANCE_BY_DIM[dim]
    label = geometry_label(dim)
    return finish(f"oscillation-{label}", quick, "mode-2 period (s)", res["period_s"], res["period_ref_s"],
                  res["error"], "relative", bool(res["error"] <= tolerance), f"relative error <= {tolerance:g}",
                  res["particles"], res["steps"], res["wall_time_s"],
                  extra={k: v for k, v in res.items() if k not in ("particles", "steps", "wall_time_s", "error",
                                                                  "period_s", "period_ref_s")},
                  plot=plot, out=out)


OSCILLATION_2D = SimpleNamespace(SUMMARY="mode-2 oscillation of a free drop (2-D): period vs Lamb within 5 %",
                                 run=lambda quick=False, out=".": run_dim(2, quick, out=out))
OSCILLATION_AXI = SimpleNamespace(SUMMARY="mode-2 oscillation of a free drop (axisymmetric): period vs Rayleigh "
                                          "within 3 %, ladder R/dx = 10, 20, 40",
                                  run=lambda quick=False, out=".": run_dim(AXI, quick, out=out))
OSCILLATION_3D = SimpleNamespace(SUMMARY="mode-2 oscillation of a free drop (3-D): period vs Rayleigh within 5 %",
                                 run=lambda quick=False, out=".": run_dim(3, quick, out=out))
