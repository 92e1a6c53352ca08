"""Water at rest in a tank, 2-D and 3-D: bottom pressure against rho0 g (H - z), and no drift.

The column (height H = 1 m, width 1 m in 2-D, 0.5 m x 0.5 m in 3-D) starts on a lattice with the
hydrostatic density of the Tait EOS and runs for ``SETTLE_TIMES`` x sqrt(H/g). The pressure of the
bottom fluid layer (z < dx), averaged over the last quarter of the run, is compared with
rho0 g (H - z) at the layer's mean height; drift is the change of that pressure between the second
and the last quarter. Walls: Adami et al. 2012 dummy particles on the bottom and the four sides.
Tolerance 2 % (the issue's). The reference neglects the 0.5 % compression of the column
(g H / c0^2 with c0 = 10 sqrt(2 g H)), a 0.25 % effect. This test found the kernel-gradient lattice
error that sph/params.py:gradient_lattice_factor now calibrates away: before it, the settled pressure
was 2.7 % (2-D) too high at every depth.
"""
import math

import numpy as np

from ..geometry import box_lattice, tank_walls, wall_layers_needed
from ..sph.eos import TAIT, density
from ..sph.kernels import DEFAULT_KERNEL
from ..sph.params import make_params
from ..sph.state import ParticleState
from .common import advance, finish

SUMMARY = "water column at rest, 2-D and 3-D: bottom pressure vs rho g H within 2 %, no drift"
G = 9.80665
RHO0 = 1000.0
MU = 1.0e-3
HEIGHT = 1.0
SETTLE_TIMES = 6.0
SETTLING_ALPHA = 0.1   # artificial viscosity damps the start-up acoustics; only the settled state is measured
TOLERANCE = 0.02
DRIFT_TOLERANCE = 0.005


def tank(dim, layers_per_height):
    """State and parameters of a tank filled to HEIGHT, hydrostatically initialised."""
    dx = HEIGHT / layers_per_height
    width = 1.0 if dim == 2 else 0.5
    lower = np.zeros(dim)
    upper = np.array([width] * (dim - 1) + [HEIGHT])
    x = box_lattice(lower, upper, dx)
    h = 1.3 * dx
    c0 = 10.0 * math.sqrt(2.0 * G * HEIGHT)
    p_hydro = RHO0 * G * (HEIGHT - x[:, -1])
    rho = np.array([density(TAIT, p, RHO0, c0, 7.0, 0.0) for p in p_hydro])
    wall_x = tank_walls(lower, upper + np.eye(dim)[-1] * 0.2 * HEIGHT, dx, wall_layers_needed(h, dx))
    n = x.shape[0]
    state = ParticleState(x=x, v=np.zeros_like(x), rho=rho, m=rho * dx ** dim, ids=np.arange(n), wall_x=wall_x,
                          wall_v=np.zeros_like(wall_x), wall_volume=dx ** dim)
    prm = make_params(dim, DEFAULT_KERNEL, dx, 1.3, RHO0, c0, mu=MU, alpha=SETTLING_ALPHA, delta=0.1,
                      gravity=[0.0] * (dim - 1) + [-G])
    return state, prm, dx


def simulate(dim, layers_per_height):
    """Run one tank; returns a dict of the measured numbers."""
    state, prm, dx = tank(dim, layers_per_height)
    t_end = SETTLE_TIMES * math.sqrt(HEIGHT / G)
    samples = []

    def probe(s):
        bottom = s.x[:, -1] < dx
        p = prm.c0 ** 2 * prm.rho0 / prm.gamma * ((s.rho[bottom] / prm.rho0) ** prm.gamma - 1.0)
        z = float(s.x[bottom, -1].mean())
        samples.append((s.t, float(p.mean()), RHO0 * G * (HEIGHT - z), float(np.abs(s.v).max())))

    lower = np.full(dim, -0.5 * dx)
    upper = np.full(dim, np.inf)
    _, wall = advance(state, prm, t_end, every=t_end / 80, callback=probe, containment=(lower, upper))
    t, p, p_ref, vmax = map(np.array, zip(*samples))
    last = t >= 0.75 * t_end
    second = (t >= 0.25 * t_end) & (t < 0.5 * t_end)
    p_last, ref = p[last].mean(), p_ref[last].mean()
    return {"dim": dim, "particles": state.n_fluid, "steps": state.step, "wall_time_s": wall,
            "layers_per_height": layers_per_height,
            "p_bottom_Pa": p_last, "p_reference_Pa": ref, "rel_error": abs(p_last - ref) / ref,
            "drift_rel": abs(p_last - p[second].mean()) / ref,
            "max_speed_last_quarter_m_s": float(vmax[last].max()),
            "max_speed_over_sqrt_gH": float(vmax[last].max() / math.sqrt(G * HEIGHT)),
            "history": {"t_s": t.tolist(), "p_bottom_Pa": p.tolist(), "p_reference_Pa": p_ref.tolist()}}


def run(quick=False, out="."):
    cases = [simulate(2, 20 if quick else 40), simulate(3, 12 if quick else 30)]
    worst = max(cases, key=lambda c: c["rel_error"])
    passed = all(c["rel_error"] <= TOLERANCE and c["drift_rel"] <= DRIFT_TOLERANCE for c in cases)

    def plot(path):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        for c in cases:
            hist = c["history"]
            ax.plot(hist["t_s"], np.array(hist["p_bottom_Pa"]) / np.array(hist["p_reference_Pa"]),
                    label=f"{c['dim']}-D, {c['particles']} particles")
        ax.axhspan(1 - TOLERANCE, 1 + TOLERANCE, color="g", alpha=0.15, label="+-2 %")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("bottom-layer pressure / rho0 g (H - z)")
        ax.legend()
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)

    return finish("hydrostatic", quick, "bottom-layer pressure after settling (worst of 2-D, 3-D)",
                  worst["p_bottom_Pa"], worst["p_reference_Pa"], worst["rel_error"], "relative", passed,
                  f"relative error <= {TOLERANCE:g} and drift <= {DRIFT_TOLERANCE:g} in 2-D and 3-D",
                  sum(c["particles"] for c in cases), sum(c["steps"] for c in cases),
                  sum(c["wall_time_s"] for c in cases), extra={"cases": cases}, plot=plot, out=out)
