"""Monaghan (1994) elliptical drop, 2-D: the semi-axis b at t = 7.6 ms against the exact 1.9445.

Set-up as in PySPH's ``examples/elliptical_drop.py`` so the two codes measure the same number:
particles on a square lattice of spacing 1/nx inside the unit circle (one exactly at (0, 1)),
rho0 = 1, c0 = 1400 m/s, Tait gamma = 7, h = 1.3 dx, artificial viscosity alpha = 0.1, no gravity,
no physical viscosity, u = -100 x, v = 100 y. b = the largest particle y at 7.6 ms. The exact
curve is the RK4 solution of Monaghan's ODEs (reference/monaghan1994_elliptical_drop_analytic.csv).

b alone does not say whether the drop keeps its shape, so the result also holds the other semi-axis,
a = half the particles' x extent (the particles at (+-1, 0) are material points on the surface, as the
one at (0, 1) is), against the exact a, and the number of particles outside the exact ellipse: the exact flow
is affine, so every particle, starting inside the unit circle, stays inside it.
"""
import numpy as np
import pandas as pd

from ..sph.kernels import DEFAULT_KERNEL
from ..sph.params import make_params
from ..sph.state import ParticleState
from .common import REFERENCE, advance, finish

SUMMARY = "Monaghan 1994 elliptical drop (2-D): semi-axis b at 7.6 ms, target <= 1 %"
END_TIME = 0.0076
TOLERANCE = 0.01


def exact_axes(t_s):
    """(a, b)(t) from the tabulated exact solution (linear interpolation of 0.2 ms samples)."""
    table = pd.read_csv(REFERENCE / "monaghan1994_elliptical_drop_analytic.csv")
    return tuple(float(np.interp(t_s * 1e3, table["t_ms"], table[col]))
                 for col in ("a_semi_axis_x_over_R0", "b_semi_axis_y_over_R0"))


def exact_b(t_s):
    """b(t) of the exact solution."""
    return exact_axes(t_s)[1]


def initial_state(nx, kernel=DEFAULT_KERNEL, hdx=1.3, c0=1400.0, alpha=0.1, pressure_correction=False):
    """Particles and parameters of the test at lattice spacing 1/nx (``pressure_correction``: the
    corrected gradient of sph/gradient_correction.py)."""
    dx = 1.0 / nx
    ticks = np.arange(-nx, nx + 1) * dx
    gx, gy = np.meshgrid(ticks, ticks, indexing="ij")
    inside = gx.ravel() ** 2 + gy.ravel() ** 2 <= 1.0 + 1e-10
    x = np.column_stack([gx.ravel()[inside], gy.ravel()[inside]])
    n = x.shape[0]
    state = ParticleState(x=x, v=np.column_stack([-100.0 * x[:, 0], 100.0 * x[:, 1]]), rho=np.ones(n),
                          m=np.full(n, dx * dx), ids=np.arange(n), wall_x=np.zeros((0, 2)),
                          wall_v=np.zeros((0, 2)), wall_volume=dx * dx)
    prm = make_params(2, kernel, dx, hdx, rho0=1.0, c0=c0, alpha=alpha, pressure_correction=pressure_correction)
    return state, prm


def simulate(nx, kernel=DEFAULT_KERNEL, fixed_dt=None, end_time=END_TIME, pressure_correction=False):
    """Run the test; returns (b, exact b, particles, steps, wall seconds, final state)."""
    state, prm = initial_state(nx, kernel, pressure_correction=pressure_correction)
    _, wall = advance(state, prm, end_time, fixed_dt=fixed_dt)
    return float(state.x[:, 1].max()), exact_b(end_time), state.n_fluid, state.step, wall, state


def outside_ellipse(x, a, b):
    """How many of the positions ``x`` lie outside the ellipse of semi-axes a (x) and b (y)."""
    return int(np.sum((x[:, 0] / a) ** 2 + (x[:, 1] / b) ** 2 > 1.0))


def run(quick=False, out="."):
    nx = 40 if quick else 80
    b, b_exact, n, steps, wall, state = simulate(nx)
    err = abs(b - b_exact) / b_exact
    a_exact = exact_axes(END_TIME)[0]
    a = 0.5 * float(state.x[:, 0].max() - state.x[:, 0].min())
    outside = outside_ellipse(state.x, a_exact, b_exact)

    def plot(path):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(4.5, 6))
        ax.plot(state.x[:, 0], state.x[:, 1], ".", ms=1)
        th = np.linspace(0, 2 * np.pi, 400)
        ax.plot(np.cos(th) / b_exact, b_exact * np.sin(th), "r-", lw=1, label="exact ellipse")
        ax.set_aspect("equal")
        ax.set_title(f"elliptical drop, nx = {nx}: b = {b:.4f} (exact {b_exact:.4f}, {100 * err:.2f} %),\n"
                     f"a = {a:.4f} (exact {a_exact:.4f}); {outside} particles outside the exact ellipse", fontsize=9)
        ax.legend(loc="lower right")
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)

    return finish("elliptical-drop", quick, "semi-axis b at t = 7.6 ms (largest particle y)", b, b_exact, err,
                  "relative", err <= TOLERANCE, f"relative error <= {TOLERANCE:g}", n, steps, wall,
                  extra={"nx": nx, "kernel": DEFAULT_KERNEL, "smoothing_ratio": 1.3, "a": a, "a_exact": a_exact,
                         "a_error": (a - a_exact) / a_exact, "particles_outside_exact_ellipse": outside},
                  plot=plot, out=out)
