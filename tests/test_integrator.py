"""The two time integrators: second order in dt, and the leapfrog's one evaluation per step."""
import numpy as np
import pytest

from dropwall.validations.common import advance
from dropwall.validations.elliptical_drop import initial_state

END_TIME = 5e-4   # s: 1/15 of the elliptical-drop test, long enough for the pressure field to build up


def _positions(scheme, dt):
    state, prm = initial_state(10)
    integ, _ = advance(state, prm, END_TIME, fixed_dt=dt, scheme=scheme)
    return state.x[np.argsort(state.ids)], integ


@pytest.mark.parametrize("scheme", ["predictor-corrector", "leapfrog"])
def test_scheme_is_second_order_in_time(scheme):
    """Elliptical drop at nx = 10 (h/c0 = 9.3e-5 s): halving dt from 1e-5 s must cut the position
    error against a dt = 1.25e-6 s run by 4 for a second-order scheme; 3.2 allows the reference's own
    error (1/64 of the coarsest) and the O(dt^3) terms."""
    reference, _ = _positions(scheme, 1.25e-6)
    errors = [np.abs(_positions(scheme, dt)[0] - reference).max() for dt in (1e-5, 5e-6)]
    assert errors[0] / errors[1] > 3.2, errors
    assert errors[0] / errors[1] < 5.0, errors


def test_leapfrog_evaluates_the_rates_once_per_step():
    _, pc = _positions("predictor-corrector", 1e-5)
    _, lf = _positions("leapfrog", 1e-5)
    steps = 50
    assert pc.times.calls["fluid_rates"] == 2 * steps
    assert lf.times.calls["fluid_rates"] == steps + 1      # the first step evaluates its first kick too


def test_unknown_scheme_is_refused():
    state, prm = initial_state(10)
    with pytest.raises(ValueError, match="leapfrog"):
        advance(state, prm, 1e-5, scheme="rk4")
