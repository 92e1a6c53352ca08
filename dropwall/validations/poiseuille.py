"""Plane Poiseuille flow, 2-D (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214, Sec. 5.1):
the steady velocity profile from rest against u(y) = F y (L - y) / (2 nu).

L = 1 mm, nu = 1e-6 m^2/s, body force F = 1e-4 m/s^2 (u_max = 1.25e-5 m/s, Re = 0.0125), periodic
along x, no-slip Adami walls at y = 0 and y = L. The slowest transient decays as
exp(-pi^2 nu t / L^2); at t = 1.2 L^2/nu its amplitude is 7e-6 of u_max, far below the 2 % target.
The error is the L2 norm over particles, sqrt(sum (u - u_exact)^2 / sum u_exact^2).
"""
import numpy as np

from ..geometry import box_lattice, wall_layers_needed
from ..sph.kernels import DEFAULT_KERNEL
from ..sph.params import make_params
from ..sph.state import ParticleState
from .common import advance, finish

SUMMARY = "plane Poiseuille flow (2-D): steady profile, L2 relative error <= 2 %"
WIDTH = 1.0e-3
NU = 1.0e-6
RHO0 = 1000.0
FORCE = 1.0e-4
TOLERANCE = 0.02


def exact_u(y):
    return FORCE * y * (WIDTH - y) / (2.0 * NU)


def simulate(layers):
    dx = WIDTH / layers
    length = 12 * dx * max(1, round(layers / 20))
    x = box_lattice([0.0, 0.0], [length, WIDTH], dx)
    h = 1.3 * dx
    nlay = wall_layers_needed(h, dx)
    wall_x = np.vstack([box_lattice([0.0, -nlay * dx], [length, 0.0], dx),
                        box_lattice([0.0, WIDTH], [length, WIDTH + nlay * dx], dx)])
    u_max = FORCE * WIDTH ** 2 / (8.0 * NU)
    c0 = 10.0 * u_max
    n = x.shape[0]
    state = ParticleState(x=x, v=np.zeros_like(x), rho=np.full(n, RHO0), m=np.full(n, RHO0 * dx * dx),
                          ids=np.arange(n), wall_x=wall_x, wall_v=np.zeros_like(wall_x), wall_volume=dx * dx)
    prm = make_params(2, DEFAULT_KERNEL, dx, 1.3, RHO0, c0, eos="linear", mu=NU * RHO0, delta=0.1,
                      gravity=(FORCE, 0.0))
    t_end = 1.2 * WIDTH ** 2 / NU
    _, wall = advance(state, prm, t_end, periodic=(np.zeros(2), np.array([length, 0.0])),
                      containment=(np.array([-np.inf, -0.5 * dx]), np.array([np.inf, WIDTH + 0.5 * dx])))
    u, y = state.v[:, 0], state.x[:, 1]
    ue = exact_u(y)
    err = float(np.sqrt(np.sum((u - ue) ** 2) / np.sum(ue ** 2)))
    return err, state, wall


def run(quick=False, out="."):
    layers = 20 if quick else 40
    err, state, wall = simulate(layers)

    def plot(path):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 4))
        y = np.linspace(0, WIDTH, 200)
        ax.plot(state.v[:, 0] * 1e6, state.x[:, 1] * 1e3, ".", ms=2, label="SPH particles")
        ax.plot(exact_u(y) * 1e6, y * 1e3, "r-", label="exact")
        ax.set_xlabel("u (um/s)")
        ax.set_ylabel("y (mm)")
        ax.set_title(f"Poiseuille, {layers} particles across: L2 error {100 * err:.2f} %", fontsize=9)
        ax.legend()
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)

    return finish("poiseuille", quick, "steady velocity profile, L2 relative error", err, 0.0, err, "relative",
                  err <= TOLERANCE, f"L2 relative error <= {TOLERANCE:g}", state.n_fluid, state.step, wall,
                  extra={"particles_across": layers, "t_end_s": 1.2 * WIDTH ** 2 / NU}, plot=plot, out=out)
