"""What ambient-gas particles cost: the same impact with and without them, side by side in one run.

    dropwall bench ambient-gas [--threads 2] [--quick]    # writes benchmarks/results/ambient-gas.json

Each row runs the shipped case chandra-24C at the row's dimension, resolution and end time twice, with
``physics.ambient_gas`` false and true (gas box 2.5 D0 either side, lid at 1.5 D0), and reports the
particles, steps, wall time and particle-steps/s of each and their ratios: the steps grow with the gas's
sound speed (sqrt(rho_l / rho_g) = 24 x for n-heptane in air), the particles with the box. beta_max of
both (still spreading at these end times) shows what the gas changed. A short run of each variant
first loads the numba cache, so the timed runs pay no compilation. Rows (full): 2-D at 20 per D0 to 1 ms after contact,
3-D at 10 per D0 to 0.2 ms; quick: 2-D at 12 per D0 to 0.2 ms.
"""
import tempfile

from dropwall.case import load_case
from dropwall.run import run_case

from .impact_3d import CASE

ROWS = ((2, 20, "1 ms"), (3, 10, "0.2 ms"))
QUICK_ROWS = ((2, 12, "0.2 ms"),)
BOX = ("numerics.domain_radius=2.5", "numerics.gas_height=1.5")


def one_run(dim, per_diameter, end_time, gas, threads):
    """Summary figures of one run of the default case."""
    case = load_case(CASE, [f"numerics.dimension={dim}", f"numerics.particles_per_diameter={per_diameter}",
                            f"numerics.end_time={end_time}", f"numerics.output_interval={end_time}",
                            f"numerics.sample_interval={end_time}", f"numerics.threads={threads}",
                            f"physics.ambient_gas={'true' if gas else 'false'}", *BOX])
    with tempfile.TemporaryDirectory() as out:
        s = run_case(case, out, progress=False)
    return {"time_integration": case.numerics.time_integration, "particles": s["particles"],
            "gas_particles": s["gas_particles"], "steps": s["steps"], "wall_time_s": s["wall_time_s"],
            "particle_steps_per_s": s["particle_steps_per_s"], "beta_max": s["beta_max"], "status": s["status"]}


def run(threads=(2,), quick=False):
    table = []
    for dim, per_diameter, end_time in (QUICK_ROWS if quick else ROWS):
        for t in threads:
            for gas in (False, True):
                one_run(dim, 8, "0.01 ms", gas, t)         # warm-up: numba cache, property tables
            free, gas = (one_run(dim, per_diameter, end_time, g, t) for g in (False, True))
            table.append({"dim": dim, "particles_per_diameter": per_diameter, "end_time": end_time, "threads": t,
                          "free_surface": free, "ambient_gas": gas,
                          "steps_ratio": gas["steps"] / free["steps"],
                          "particles_ratio": gas["particles"] / free["particles"],
                          # both runs cover the same physical time: this is the cost per ms of it
                          "cost_ratio_per_physical_time": gas["wall_time_s"] / free["wall_time_s"],
                          "per_particle_step_cost_ratio": free["particle_steps_per_s"] / gas["particle_steps_per_s"]})
    return {"table": table}
