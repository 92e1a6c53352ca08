"""PySPH reference run of the Monaghan (1994) 2-D elliptical drop, for timing
and accuracy comparison with dropwall.

Run with the Python of a virtual environment that has PySPH installed (not the
dropwall one), e.g.::

    /tmp/pysph-venv/bin/python dropwall/benchmarks/pysph_elliptical_drop.py \
        --nx 40 --json benchmarks/results/pysph_nx40.json

What runs: PySPH's ``WCSPHScheme`` on one fluid array with no boundaries,
the scheme used by PySPH's ``pysph/examples/elliptical_drop.py``:

* Tait equation of state, gamma = 7, rho0 = 1, c0 = ``--c0`` (1400, as the
  example), p = rho0 c0^2/gamma ((rho/rho0)^gamma - 1).
* Continuity equation for density (no summation density), Monaghan momentum
  equation with artificial viscosity alpha = ``--alpha`` (0.1), beta = 0, no
  tensile correction, XSPH position update with eps = 0.5, no delta-SPH, no
  physical viscosity, no gravity -- all the scheme defaults the example uses.
* ``EPECIntegrator`` with ``WCSPHStep`` (predictor-corrector), as the example.
* Particles on a square lattice x = i/nx, y = j/nx, kept where
  sqrt(x^2 + y^2) - 1 <= 1e-10 (the example's test), so (0, 1) is a particle;
  m = rho0/nx^2, h = hdx/nx with hdx = ``--hdx`` (1.3, as the example);
  u = -100 x, v = 100 y.  nx = 40 gives the example's default dx = 0.025 and
  the same 5025 particles.

Deliberate differences from the example, so that both codes do the same
fixed amount of work: the kernel is ``--kernel`` (``cubic`` = CubicSpline,
``wendland`` = WendlandQuintic, PySPH's 2-D Wendland C2 kernel; the example
uses Gaussian), and the time step is fixed at ``--dt`` (5e-6) with no
initial damping (the example uses an adaptive step, cfl = 0.3, n_damp = 50).

Timing: PySPH generates and compiles its Cython code during application
set-up, caching it under ~/.pysph.  A warm-up application (set-up plus
``WARMUP_STEPS`` steps) is run first; its time is ``compile_and_first_run_s``
(about 10 s with a cold cache, a fraction of a second with a warm one).  A
fresh application is then set up (its code differs from the warm-up's only in
group labels, so on a cold cache it compiles again, untimed) and only its
``solver.solve()`` is timed (``wall_time_s``).  OpenMP is off and file output
is disabled, so the run is serial and does no I/O.

The accuracy figure is b, the largest particle y at tf, against the
semi-axis b/R0 of the analytic solution interpolated from
``dropwall/validations/reference/monaghan1994_elliptical_drop_analytic.csv``.
"""
import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np
import pysph
from pysph.base.kernels import CubicSpline, WendlandQuintic
from pysph.base.utils import get_particle_array
from pysph.solver.application import Application
from pysph.sph.integrator import EPECIntegrator
from pysph.sph.scheme import WCSPHScheme

KERNELS = {"cubic": CubicSpline, "wendland": WendlandQuintic}
RHO0 = 1.0
WARMUP_STEPS = 10
REFERENCE = (Path(__file__).resolve().parents[1] / "validations" / "reference"
             / "monaghan1994_elliptical_drop_analytic.csv")


class EllipticalDrop(Application):
    def __init__(self, args, tf, output_dir):
        self.cfg = args
        self.tf = tf
        super().__init__(fname="elliptical_drop", output_dir=output_dir)

    def create_scheme(self):
        dx = 1.0 / self.cfg.nx
        return WCSPHScheme(["fluid"], [], dim=2, rho0=RHO0, c0=self.cfg.c0,
                           h0=self.cfg.hdx * dx, hdx=self.cfg.hdx, gamma=7.0,
                           alpha=self.cfg.alpha, beta=0.0)

    def configure_scheme(self):
        self.scheme.configure_solver(
            kernel=KERNELS[self.cfg.kernel](dim=2),
            integrator_cls=EPECIntegrator, dt=self.cfg.dt, tf=self.tf,
            adaptive_timestep=False, n_damp=0)

    def create_particles(self):
        nx = self.cfg.nx
        i, j = np.mgrid[-nx:nx + 1, -nx:nx + 1]
        x, y = i.ravel() / nx, j.ravel() / nx
        inside = np.sqrt(x * x + y * y) - 1.0 <= 1e-10
        x, y = x[inside], y[inside]
        ones = np.ones_like(x)
        pa = get_particle_array(
            name="fluid", x=x, y=y, u=-100.0 * x, v=100.0 * y,
            m=ones * RHO0 / nx**2, h=ones * self.cfg.hdx / nx, rho=ones * RHO0)
        self.scheme.setup_properties([pa])
        return [pa]


def make_app(args, tf, output_dir):
    app = EllipticalDrop(args, tf, output_dir)
    app.setup(["--no-openmp", "--disable-output", "--quiet",
               "--loglevel", "none", "--directory", output_dir])
    return app


def own_example(nx, tf, output_dir):
    """PySPH's shipped ``examples/elliptical_drop.py`` application, unmodified (Gaussian kernel,
    support 3h, h = 1.3 dx, adaptive step with cfl = 0.3 and 50 damping steps), only told where to
    stop, not to write files, and to run serially."""
    from pysph.examples.elliptical_drop import EllipticalDrop as ShippedExample
    app = ShippedExample(fname="elliptical_drop", output_dir=output_dir)
    app.setup(["--nx", str(nx), "--tf", repr(tf), "--no-openmp", "--disable-output", "--quiet",
               "--loglevel", "none", "--directory", output_dir])
    return app


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--nx", type=int, default=40)
    parser.add_argument("--tf", type=float, default=0.0076)
    parser.add_argument("--kernel", choices=sorted(KERNELS), default="cubic")
    parser.add_argument("--hdx", type=float, default=1.3)
    parser.add_argument("--c0", type=float, default=1400.0)
    parser.add_argument("--alpha", type=float, default=0.1)
    parser.add_argument("--dt", type=float, default=5e-6)
    parser.add_argument("--json", type=Path)
    parser.add_argument("--own-example", action="store_true",
                        help="run PySPH's shipped example as it is (ignores --kernel, --hdx, --c0, --alpha, --dt)")
    args = parser.parse_args()
    build = (lambda tf, d: own_example(args.nx, tf, d)) if args.own_example else (lambda tf, d: make_app(args, tf, d))

    with tempfile.TemporaryDirectory() as output_dir:
        start = time.perf_counter()
        build(WARMUP_STEPS * args.dt, output_dir).solver.solve(False)
        compile_and_first_run_s = time.perf_counter() - start

        app = build(args.tf, output_dir)
        start = time.perf_counter()
        app.solver.solve(False)
        wall_time_s = time.perf_counter() - start

    fluid = app.particles[0]
    particles = fluid.get_number_of_particles()
    steps = app.solver.count
    ref = np.genfromtxt(REFERENCE, delimiter=",", names=True)
    b = float(fluid.y.max())
    b_exact = float(np.interp(args.tf * 1e3, ref["t_ms"],
                              ref["b_semi_axis_y_over_R0"]))
    result = {
        "code": "pysph",
        "pysph_version": pysph.__version__,
        "setup": "shipped example" if args.own_example else "matched scheme",
        "kernel": "Gaussian" if args.own_example else KERNELS[args.kernel].__name__,
        "nx": args.nx,
        "hdx": 1.3 if args.own_example else args.hdx,
        "c0": 1400.0 if args.own_example else args.c0,
        "alpha": 0.1 if args.own_example else args.alpha,
        "particles": particles,
        "steps": steps,
        "tf": args.tf,
        "dt": None if args.own_example else args.dt,
        "wall_time_s": wall_time_s,
        "compile_and_first_run_s": compile_and_first_run_s,
        "particle_steps_per_s": particles * steps / wall_time_s,
        "b": b,
        "b_exact": b_exact,
        "rel_error": abs(b - b_exact) / b_exact,
    }
    text = json.dumps(result, indent=2)
    print(text)
    if args.json:
        args.json.write_text(text + "\n")


if __name__ == "__main__":
    main()
