"""Whole runs against the simplest loop: the default case as ``dropwall run chandra-24C`` has it (3-D,
20 per D0, release to 8 ms after contact, its outputs and checkpoints), once per time-integration
scheme, each in a process of its own; beside them, in the same benchmark run, the bare pair loop
(pair_loop.py: binning, density summation, Tait pressure, pressure force) on a block of the same
number of particles with the same threads.

particle-steps/s is fluid particles x steps / the run's wall time (summary.json ``wall_time_s``: all of
the stepping, diagnostics, outputs and checkpoints; the numba cache is loaded by a warm-up run of the
same case first, so compilation is not in it). The bare loop's step is one evaluation of its
right-hand side, so its particle-steps/s is the limit for a scheme that evaluates once per step, and
twice that of one that evaluates twice. ``fraction_of_simplest_loop`` is the ratio of the two.
"""
import json
import subprocess
import sys
import tempfile

from dropwall.paths import CASES

CASE = CASES / "chandra-24C.yaml"
SCHEMES = ("leapfrog", "predictor-corrector")
WARM_UP_END = "0.02 ms"     # end time after contact of the run that loads the numba cache


def worker(scheme, threads, end_time=None):
    """The default case with ``scheme`` on ``threads`` threads (to ``end_time`` after contact if given):
    its steps, wall time, particle-steps/s, phase shares, step limits and beta figures."""
    from dropwall.case import load_case
    from dropwall.run import run_case
    base = [f"numerics.time_integration={scheme}", f"numerics.threads={threads}"]

    def until(end):        # a shortened run writes its one snapshot at its end
        return [f"numerics.end_time={end}", f"numerics.output_interval={end}", f"numerics.sample_interval={end}"]

    with tempfile.TemporaryDirectory() as out:
        run_case(load_case(CASE, [*base, *until(WARM_UP_END)]), out, progress=False)
    with tempfile.TemporaryDirectory() as out:
        s = run_case(load_case(CASE, [*base, *(until(end_time) if end_time else [])]), out, progress=False)
    seconds = s["phase_seconds"]
    total = sum(seconds.values())
    return {"scheme": scheme, "threads": threads, "particles": s["particles"], "steps": s["steps"],
            "wall_time_s": s["wall_time_s"], "particle_steps_per_s": s["particle_steps_per_s"],
            "dt_limit_counts": s["dt_limit_counts"], "beta_body_mean_max": s["beta_body_mean_max"],
            "beta_max": s["beta_max"],
            "phase_fraction": {k: v / total for k, v in sorted(seconds.items(), key=lambda kv: -kv[1])}}


def _in_subprocess(scheme, threads, end_time):
    args = [sys.executable, "-m", "dropwall.benchmarks.whole_run", scheme, str(threads), end_time or ""]
    out = subprocess.run(args, check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def run(threads=(2,), quick=False):
    """Each scheme's whole run on the last of ``threads``, the bare loop at its particle count, and the
    ratios (``quick``: to 0.2 ms after contact)."""
    t = threads[-1]
    from .pair_loop import measure as bare
    runs = [_in_subprocess(scheme, t, "0.2 ms" if quick else None) for scheme in SCHEMES]
    limit = bare(runs[0]["particles"], 3, t, steps=40, repeats=5)
    for row in runs:
        row["fraction_of_simplest_loop"] = row["particle_steps_per_s"] / limit["particle_steps_per_s"]
    by_scheme = {row["scheme"]: row for row in runs}
    return {"what": __doc__.split("\n\n")[0], "case": CASE.name, "threads": t, "runs": runs, "simplest_loop": limit,
            "speedup_leapfrog_vs_predictor_corrector": (by_scheme["predictor-corrector"]["wall_time_s"]
                                                        / by_scheme["leapfrog"]["wall_time_s"])}


if __name__ == "__main__":
    print(json.dumps(worker(sys.argv[1], int(sys.argv[2]), sys.argv[3] or None)))
