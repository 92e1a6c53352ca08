"""Every validation at reduced resolution, with a tolerance that resolution justifies.

The full-resolution runs (the committed results in validation/results/) are marked slow.
"""
import numpy as np
import pandas as pd
import pytest

from dropwall.validations import REGISTRY, elliptical_drop, hydrostatic, impact_chandra, poiseuille
from dropwall.validations.common import REFERENCE


def test_elliptical_drop_quick_meets_the_one_percent_target():
    # nx = 40 (5025 particles): PySPH's WCSPH reaches 1.09 % here with the cubic spline, dropwall's default
    # hyperbolic kernel 0.72 %; the error roughly halves with each doubling of nx
    result = elliptical_drop.run(quick=True)
    assert result["error"] <= 0.01
    assert result["passed"] is True


def test_poiseuille_quick_profile():
    # 20 particles across: the lattice-corrected viscous operator leaves about 0.7 % (near-wall error)
    result = poiseuille.run(quick=True)
    assert result["error"] <= 0.02


def test_hydrostatic_quick_meets_the_two_percent_target():
    # with the lattice-calibrated gradient the settled error is the 0.25 % compression the reference
    # neglects (hydrostatic.py docstring), far inside 2 % even at 20 (2-D) and 12 (3-D) layers
    result = hydrostatic.run(quick=True)
    for case in result["cases"]:
        assert case["rel_error"] <= hydrostatic.TOLERANCE
        assert case["drift_rel"] <= hydrostatic.DRIFT_TOLERANCE


def test_hydrostatic_quick_column_comes_to_rest():
    result = hydrostatic.run(quick=True)
    for case in result["cases"]:
        assert case["max_speed_over_sqrt_gH"] < 0.01


def test_impact_quick_spreads_like_the_reference_in_the_inertial_phase():
    result = impact_chandra.run(quick=True)
    ppd = result["particles_per_diameter"]
    t, beta = result["beta_t"]["t_s"], result["beta_t"]["beta"]
    assert result["criterion"].startswith("none")
    # the contact diameter moves in steps of one particle on each side: 2/ppd in beta
    early = [b for ti, b in zip(t, beta) if 0.1e-3 <= ti <= 1.0e-3]
    assert all(b2 >= b1 - 2.0 / ppd for b1, b2 in zip(early, early[1:]))
    # for t << the capillary time sqrt(rho D^3/sigma) = 10 ms the spreading is inertial, so the Basilisk
    # curve (with surface tension) is the reference here; at 12 particles per diameter SPH lags it by
    # about 12 % at 0.5 ms: allow 20 %
    basilisk = pd.read_csv(REFERENCE / "basilisk" / "heptane.csv")
    at = min(zip(t, beta), key=lambda tb: abs(tb[0] - 0.5e-3))
    assert at[1] == pytest.approx(np.interp(at[0] * 1e3, basilisk["t_ms"], basilisk["beta_contact"]), rel=0.2)
    assert result["value"] > 2.0


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(REGISTRY))
def test_full_resolution_validation(name):
    result = REGISTRY[name].run(quick=False)
    assert result["passed"] in (True, None)
