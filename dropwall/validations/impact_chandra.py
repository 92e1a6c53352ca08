"""The default case, 3-D: cold n-heptane drop (1.5 mm, 0.93 m/s) on steel at 24 degC, 1 atm.

This milestone has no surface tension, so beta(t) spreads beyond what capillarity allows; the
result records beta(t) and beta_max and sets them beside the Basilisk VOF reference (which has
surface tension and a 30 deg contact angle) for orientation only: no pass/fail criterion yet.
"""
import tempfile

import pandas as pd

from ..case import load_case
from ..paths import CASES
from ..run import run_case
from .common import REFERENCE, finish

SUMMARY = "default case in 3-D (no surface tension yet): beta(t), beta_max, beside Basilisk for orientation"
BASILISK_BETA_MAX = 4.065   # validation-data/basilisk/README.md, n-heptane, 256 cells/D0, theta = 30 deg


def run(quick=False):
    ppd = 12 if quick else 20
    case = load_case(CASES / "chandra-24C.yaml", [f"numerics.particles_per_diameter={ppd}"])
    with tempfile.TemporaryDirectory() as tmp:
        summary = run_case(case, tmp, progress=False)
        frame = pd.read_csv(f"{tmp}/timeseries.csv")
    basilisk = pd.read_csv(REFERENCE / "basilisk" / "heptane.csv")
    err = abs(summary["beta_max"] - BASILISK_BETA_MAX) / BASILISK_BETA_MAX

    def plot(path):
        from ..report import plot_spread
        plot_spread(frame, summary, path,
                    references=[("Basilisk VOF (with surface tension, 30 deg)", basilisk["t_ms"],
                                 basilisk["beta_contact"])])

    return finish("impact-chandra-24C", quick, "beta_max (contact diameter / D0)", summary["beta_max"],
                  BASILISK_BETA_MAX, err, "relative", None,
                  "none in this milestone: no surface tension yet, so no match with the reference is expected",
                  summary["particles"], summary["steps"], summary["wall_time_s"],
                  extra={"t_beta_max_s": summary["t_beta_max_s"], "regime": summary["regime"],
                         "particles_per_diameter": ppd, "notes": summary["notes"],
                         "beta_t": {"t_s": frame["t_s"].tolist(), "beta": frame["beta"].tolist()}},
                  plot=plot)
