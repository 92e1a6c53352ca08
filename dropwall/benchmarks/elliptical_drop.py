"""Monaghan's (1994) 2-D elliptical drop in dropwall and in PySPH 1.0b2, serial, side by side.

PySPH runs its shipped ``examples/elliptical_drop.py`` unmodified (Gaussian kernel with support 3h,
h = 1.3 dx, EPEC predictor-corrector, adaptive step cfl = 0.3, XSPH), in a subprocess with the Python
that has PySPH (pysph_elliptical_drop.py, beside this module). dropwall runs the same particles (the lattice
of spacing 1/nx in the unit circle), c0 = 1400 m/s, alpha = 0.1 and end time 7.6 ms, in two set-ups:

* ``matched-support``: the hyperbolic kernel with h = 1.95 dx, so its support 2h equals the Gaussian's
  3h = 3.9 dx (the same neighbours), leapfrog time integration, adaptive step cfl = 0.25;
* ``default``: dropwall's own choice, h = 1.3 dx, leapfrog, cfl = 0.25.

``speedup_vs_pysph`` is the particle-steps/s ratio of ``matched-support`` to PySPH at equal N (nx = 40);
``time_ratio_at_equal_error`` is PySPH's wall time at nx = 40 over the wall time of the cheapest dropwall
run (either set-up, any nx) whose error is at most PySPH's. A third comparison, ``same-scheme``, runs
both codes with the same kernel, support, fixed dt = 5e-6 s and predictor-corrector at nx = 40, so
that the per-step cost of the two codes' pair loops can be read on its own.

Times exclude compilation (a warm-up run first, in both codes); medians of ``repeats`` interleaved runs.
"""
import json
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numba

from dropwall.sph.timestep import StepCoefficients
from dropwall.validations.common import advance
from dropwall.validations.elliptical_drop import END_TIME, exact_b, initial_state

HERE = Path(__file__).resolve().parent
SETUPS = {"matched-support": {"hdx": 1.95, "scheme": "leapfrog"},
          "default": {"hdx": 1.3, "scheme": "leapfrog"}}
SAME_SCHEME = {"kernel": "cubic_spline", "hdx": 1.3, "scheme": "predictor-corrector", "dt": 5e-6}


def dropwall_run(nx, hdx, scheme, kernel="hyperbolic", dt=None):
    """One serial dropwall run; returns wall time, steps, particle-steps/s and the error of b."""
    numba.set_num_threads(1)
    warm, prm = initial_state(10, kernel, hdx=hdx)
    advance(warm, prm, 2e-5, scheme=scheme, fixed_dt=dt)
    state, prm = initial_state(nx, kernel, hdx=hdx)
    start = time.perf_counter()
    advance(state, prm, END_TIME, scheme=scheme, fixed_dt=dt, coeffs=StepCoefficients(cfl=0.25))
    wall = time.perf_counter() - start
    b = float(state.x[:, 1].max())
    return {"particles": state.n_fluid, "steps": state.step, "wall_time_s": wall,
            "particle_steps_per_s": state.n_fluid * state.step / wall, "b": b,
            "rel_error": abs(b - exact_b(END_TIME)) / exact_b(END_TIME)}


def pysph_run(python, nx, own_example=True):
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "pysph.json"
        args = [python, str(HERE / "pysph_elliptical_drop.py"), "--nx", str(nx), "--tf", str(END_TIME),
                "--json", str(out)]
        if own_example:
            args.append("--own-example")
        else:
            args += ["--kernel", "cubic", "--hdx", str(SAME_SCHEME["hdx"]), "--dt", str(SAME_SCHEME["dt"])]
        subprocess.run(args, check=True, capture_output=True, text=True, cwd=tmp)
        return json.loads(out.read_text())


def _median_row(runs):
    row = {"particles": runs[0]["particles"], "steps": runs[0]["steps"], "b": runs[0]["b"],
           "rel_error": runs[0]["rel_error"],
           "wall_time_s": statistics.median(r["wall_time_s"] for r in runs),
           "wall_time_s_all": [r["wall_time_s"] for r in runs]}
    row["particle_steps_per_s"] = row["particles"] * row["steps"] / row["wall_time_s"]
    return row


def run(threads=(1,), quick=False, repeats=3, vs="pysph", pysph_python=None, nx_list=None):
    """The work-precision table of both codes; PySPH only when ``vs`` is 'pysph'."""
    nx_list = nx_list or ([20] if quick else [20, 30, 40, 80])
    repeats = 1 if quick else repeats
    table = []
    for nx in nx_list:
        entry = {"nx": nx}
        runs = {name: [] for name in SETUPS}
        theirs = []
        for _ in range(repeats):                     # interleaved, so machine noise hits both codes alike
            for name, setup in SETUPS.items():
                runs[name].append(dropwall_run(nx, setup["hdx"], setup["scheme"]))
            if vs == "pysph" and nx in (20, 40, 80):
                theirs.append(pysph_run(pysph_python, nx))
        for name in SETUPS:
            entry[name] = _median_row(runs[name])
        if theirs:
            entry["pysph"] = _median_row(theirs)
            entry["pysph"]["version"] = theirs[0]["pysph_version"]
            entry["speedup_vs_pysph"] = (entry["matched-support"]["particle_steps_per_s"]
                                         / entry["pysph"]["particle_steps_per_s"])
        table.append(entry)
        print(json.dumps({k: (v if not isinstance(v, dict) else {q: v[q] for q in ("wall_time_s", "rel_error")})
                          for k, v in entry.items()}), flush=True)
    result = {"what": __doc__.split("\n\n")[0], "threads": 1, "t_end_s": END_TIME, "b_exact": exact_b(END_TIME),
              "setups": SETUPS, "repeats": repeats, "table": table}
    if vs != "pysph":
        return result
    ref = next((e for e in table if e["nx"] == 40), table[-1])
    target_error = ref["pysph"]["rel_error"]
    reaching = [(e[name]["wall_time_s"], e["nx"], name) for e in table for name in SETUPS
                if e[name]["rel_error"] <= target_error]
    same = {"dropwall": [], "pysph": []}
    if not quick:
        for _ in range(repeats):
            same["dropwall"].append(dropwall_run(40, SAME_SCHEME["hdx"], SAME_SCHEME["scheme"], SAME_SCHEME["kernel"],
                                                 SAME_SCHEME["dt"]))
            same["pysph"].append(pysph_run(pysph_python, 40, own_example=False))
        same = {code: _median_row(runs) for code, runs in same.items()}
        same["speed_ratio"] = same["dropwall"]["particle_steps_per_s"] / same["pysph"]["particle_steps_per_s"]
    result.update({
        "speedup_vs_pysph": ref["speedup_vs_pysph"], "speedup_at_nx": ref["nx"],
        "pysph_error_at_nx": target_error, "pysph_wall_time_s_at_nx": ref["pysph"]["wall_time_s"],
        "time_ratio_at_equal_error": (ref["pysph"]["wall_time_s"] / min(reaching)[0]) if reaching else None,
        "cheapest_dropwall_at_equal_error": ({"wall_time_s": min(reaching)[0], "nx": min(reaching)[1],
                                              "setup": min(reaching)[2]} if reaching else None),
        "same_scheme_nx40": same or None,
    })
    return result
