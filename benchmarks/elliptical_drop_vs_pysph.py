"""Side-by-side benchmark: the Monaghan (1994) elliptical drop in dropwall and in PySPH, both serial.

Matched: particles (lattice 1/nx in the unit circle), kernel (cubic spline or Wendland C2, support 2h,
h = 1.3 dx), Tait EOS c0 = 1400, alpha = 0.1, fixed dt = 5e-6 s, t_end = 7.6 ms (1520 steps), a
predictor-corrector with two force evaluations per step in both. Not matched: PySPH's scheme also
applies XSPH (eps = 0.5); dropwall has none. Timing excludes compilation in both (dropwall runs a
warm-up step first, PySPH a warm-up application), and each code runs on one thread.

    python benchmarks/elliptical_drop_vs_pysph.py [--pysph-python PATH] [--nx 40 80] [--repeats 3]

PySPH runs in a subprocess with the Python that has it (``pip install -e '.[benchmark]'`` puts it in
the project's environment). Writes benchmarks/results/elliptical-drop.json.
"""
import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numba

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from dropwall.validations.common import advance  # noqa: E402
from dropwall.validations.elliptical_drop import END_TIME, exact_b, initial_state  # noqa: E402

DT = 5e-6
KERNEL_NAMES = {"cubic": "cubic_spline", "wendland": "wendland_c2"}


def dropwall_run(nx, kernel):
    numba.set_num_threads(1)
    warm, prm = initial_state(nx, KERNEL_NAMES[kernel])
    advance(warm, prm, 2 * DT, fixed_dt=DT)
    state, prm = initial_state(nx, KERNEL_NAMES[kernel])
    start = time.perf_counter()
    advance(state, prm, END_TIME, fixed_dt=DT)
    wall = time.perf_counter() - start
    b = float(state.x[:, 1].max())
    return {"code": "dropwall", "particles": state.n_fluid, "steps": state.step, "wall_time_s": wall,
            "particle_steps_per_s": state.n_fluid * state.step / wall, "b": b,
            "rel_error": abs(b - exact_b(END_TIME)) / exact_b(END_TIME)}


def pysph_run(python, nx, kernel):
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "pysph.json"
        subprocess.run([python, str(HERE / "pysph_elliptical_drop.py"), "--nx", str(nx), "--kernel", kernel,
                        "--dt", str(DT), "--tf", str(END_TIME), "--json", str(out)], check=True,
                       capture_output=True, text=True)
        return json.loads(out.read_text())


def median_of(runs, key):
    return statistics.median(r[key] for r in runs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pysph-python", default=sys.executable)
    parser.add_argument("--nx", type=int, nargs="+", default=[40, 80])
    parser.add_argument("--kernel", choices=sorted(KERNEL_NAMES), default="cubic")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    rows = []
    for nx in args.nx:
        ours, theirs = [], []
        for _ in range(args.repeats):          # interleaved, so machine noise hits both alike
            ours.append(dropwall_run(nx, args.kernel))
            theirs.append(pysph_run(args.pysph_python, nx, args.kernel))
        row = {"nx": nx, "kernel": args.kernel, "particles": ours[0]["particles"], "steps": ours[0]["steps"],
               "dropwall": {"wall_time_s_median": median_of(ours, "wall_time_s"),
                            "wall_time_s_all": [r["wall_time_s"] for r in ours],
                            "particle_steps_per_s_median": median_of(ours, "particle_steps_per_s"),
                            "b": ours[0]["b"], "rel_error": ours[0]["rel_error"]},
               "pysph": {"wall_time_s_median": median_of(theirs, "wall_time_s"),
                         "wall_time_s_all": [r["wall_time_s"] for r in theirs],
                         "particle_steps_per_s_median": median_of(theirs, "particle_steps_per_s"),
                         "b": theirs[0]["b"], "rel_error": theirs[0]["rel_error"],
                         "version": theirs[0]["pysph_version"], "particles": theirs[0]["particles"]}}
        row["speed_ratio_dropwall_over_pysph"] = (row["dropwall"]["particle_steps_per_s_median"]
                                                  / row["pysph"]["particle_steps_per_s_median"])
        rows.append(row)
        print(json.dumps(row, indent=2))
    out = HERE / "results" / "elliptical-drop.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps({"benchmark": "elliptical-drop", "threads": 1, "dt_s": DT, "t_end_s": END_TIME,
                               "b_exact": exact_b(END_TIME), "repeats": args.repeats, "runs": rows}, indent=2))


if __name__ == "__main__":
    main()
