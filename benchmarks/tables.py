"""Markdown tables of the latest benchmark results (benchmarks/results/*.json), for benchmarks/README.md:

    python benchmarks/tables.py
"""
import json
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results"


def _load(name):
    path = RESULTS / f"{name}.json"
    return json.loads(path.read_text()) if path.exists() else None


def elliptical(data):
    lines = ["| nx | particles | code / set-up | steps | wall time (s) | particle-steps/s | error of b |",
             "|---|---|---|---|---|---|---|"]
    for row in data["table"]:
        for name in ("pysph", "matched-support", "default"):
            if name in row:
                r = row[name]
                label = "PySPH 1.0b2, shipped example" if name == "pysph" else f"dropwall, {name}"
                lines.append(f"| {row['nx']} | {r['particles']:,} | {label} | {r['steps']:,} | {r['wall_time_s']:.2f} | "
                             f"{r['particle_steps_per_s']:,.0f} | {100 * r['rel_error']:.2f} % |")
    same = data.get("same_scheme_nx40")
    if same:
        for code in ("pysph", "dropwall"):
            r = same[code]
            lines.append(f"| 40 | {r['particles']:,} | {code}, same scheme (cubic 2h, fixed dt, predictor-corrector) | "
                         f"{r['steps']:,} | {r['wall_time_s']:.2f} | {r['particle_steps_per_s']:,.0f} | "
                         f"{100 * r['rel_error']:.2f} % |")
    cheapest = data["cheapest_dropwall_at_equal_error"]
    lines += ["", f"* `speedup_vs_pysph` (matched support, nx = {data['speedup_at_nx']}): "
                  f"**{data['speedup_vs_pysph']:.2f}x**",
              f"* `time_ratio_at_equal_error`: PySPH reaches {100 * data['pysph_error_at_nx']:.2f} % in "
              f"{data['pysph_wall_time_s_at_nx']:.1f} s; dropwall ({cheapest['setup']}, nx = {cheapest['nx']}) in "
              f"{cheapest['wall_time_s']:.2f} s: **{data['time_ratio_at_equal_error']:.1f}x**"]
    if same:
        lines.append(f"* same scheme, same work per step: dropwall / PySPH = **{same['speed_ratio']:.2f}x**")
    return "\n".join(lines)


def impact(data):
    lines = ["| particles | wall particles | threads | s per step | particle-steps/s | neighbours | "
             "interactions/s per core | peak RSS (MB) | B per particle (all) | B per fluid particle |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in data["rows"]:
        lines.append(f"| {r['particles']:,} | {r['wall_particles']:,} | {r['threads']} | {r['seconds_per_step']:.3f} | "
                     f"{r['particle_steps_per_s']:,.0f} | {r['mean_neighbours']:.1f} | "
                     f"{r['interactions_per_s_per_core']:.3g} | {r['peak_rss_mb']:.0f} | {r['bytes_per_particle']:,.0f} | "
                     f"{r['bytes_per_fluid_particle']:,.0f} |")
    bare = {r["threads"]: r for r in data["pair_loop"]}
    lines += ["", "| threads | bare loop interactions/s per core | dropwall at ~10^5 | fraction | "
                  "scaling 3e5 / 3e4 |", "|---|---|---|---|---|"]
    for key, h in data["by_threads"].items():
        t = int(key.split("_")[1])
        mine = next(r for r in data["rows"] if r["threads"] == t and r["particles"] == h["fraction_at_particles"])
        lines.append(f"| {t} | {bare[t]['interactions_per_s_per_core']:.3g} | "
                     f"{mine['interactions_per_s_per_core']:.3g} | {h['fraction_of_pair_loop']:.2f} | "
                     f"{h['scaling_ratio_largest_vs_second']:.2f} |")
    s = data["startup"]
    lines += ["", "| start-up (default case) | import (s) | scene (s) | first step (s) | process to first step (s) |",
              "|---|---|---|---|---|"]
    for label in ("cold", "warm"):
        r = s[label]
        lines.append(f"| {label} numba cache | {r['import_s']:.2f} | {r['scene_s']:.2f} | {r['first_step_s']:.2f} | "
                     f"{r['process_to_first_step_s']:.2f} |")
    largest = max(data["rows"], key=lambda r: (r["particles"], -r["threads"]))
    lines += ["", f"Phase shares at {largest['particles']:,} particles, {largest['threads']} thread(s): "
              + ", ".join(f"{k} {100 * v:.1f} %" for k, v in largest["phase_fraction"].items())]
    if data.get("default_case"):
        d = data["default_case"]
        lines.append(f"\nDefault case, release to 1 ms after contact ({d['particles']:,} particles, {d['steps']} steps, "
                     f"{d['threads']} threads, {d['neighbour_builds']} neighbour builds): "
                     f"{d['particle_steps_per_s']:,.0f} particle-steps/s; "
                     + ", ".join(f"{k} {100 * v:.1f} %" for k, v in d["phase_fraction"].items()))
    return "\n".join(lines)


def pair_loop(data):
    lines = ["| dim | particles | threads | neighbours | interactions/s per core | pair visits/s per core |",
             "|---|---|---|---|---|---|"]
    for r in data["rows"]:
        lines.append(f"| {r['dim']} | {r['particles']:,} | {r['threads']} | {r['mean_neighbours']:.1f} | "
                     f"{r['interactions_per_s_per_core']:.3g} | {r['pair_visits_per_s_per_core']:.3g} |")
    return "\n".join(lines)


def whole_run(data):
    limit = data["simplest_loop"]
    lines = ["| scheme | particles | steps | wall time (s) | particle-steps/s | fraction of the simplest loop |",
             "|---|---|---|---|---|---|"]
    for r in data["runs"]:
        lines.append(f"| {r['scheme']} | {r['particles']:,} | {r['steps']:,} | {r['wall_time_s']:.1f} | "
                     f"{r['particle_steps_per_s']:,.0f} | {r['fraction_of_simplest_loop']:.2f} |")
    lines.append(f"\nThe simplest loop: {limit['particles']:,} particles, {data['threads']} threads, "
                 f"{limit['particle_steps_per_s']:,.0f} particle-steps/s. Leapfrog against predictor-corrector: "
                 f"{data['speedup_leapfrog_vs_predictor_corrector']:.2f} x.")
    return "\n".join(lines)


if __name__ == "__main__":
    for name, table in (("elliptical-drop", elliptical), ("impact-3d", impact), ("whole-run", whole_run),
                        ("pair-loop", pair_loop)):
        data = _load(name)
        if data:
            print(f"### {name}\n\n{table(data)}\n")
