"""Equations of state: inverse, sound speed at the reference density."""
import pytest
from hypothesis import given, strategies as st

from dropwall.sph.eos import LINEAR, TAIT, density, pressure, sound_speed_squared


@pytest.mark.parametrize("eos", [TAIT, LINEAR])
@given(ratio=st.floats(min_value=0.9, max_value=1.1))
def test_density_inverts_pressure(eos, ratio):
    rho0, c0, gamma, pb = 680.0, 12.0, 7.0, 50.0
    p = pressure(eos, ratio * rho0, rho0, c0, gamma, pb)
    assert density(eos, p, rho0, c0, gamma, pb) == pytest.approx(ratio * rho0, rel=1e-12)


@pytest.mark.parametrize("eos", [TAIT, LINEAR])
def test_sound_speed_at_reference_density(eos):
    rho0, c0 = 1000.0, 20.0
    d = 1e-6 * rho0
    dpdrho = (pressure(eos, rho0 + d, rho0, c0, 7.0, 0.0) - pressure(eos, rho0 - d, rho0, c0, 7.0, 0.0)) / (2 * d)
    assert dpdrho == pytest.approx(c0 ** 2, rel=1e-8)
    assert pressure(eos, rho0, rho0, c0, 7.0, 3.0) == pytest.approx(3.0)


@pytest.mark.parametrize("eos", [TAIT, LINEAR])
@given(ratio=st.floats(min_value=0.95, max_value=1.05))
def test_sound_speed_is_the_pressure_derivative(eos, ratio):
    rho0, c0 = 1000.0, 20.0
    rho, d = ratio * rho0, 1e-5 * rho0
    slope = (pressure(eos, rho + d, rho0, c0, 7.0, 0.0) - pressure(eos, rho - d, rho0, c0, 7.0, 0.0)) / (2 * d)
    assert sound_speed_squared(eos, rho, rho0, c0, 7.0) == pytest.approx(slope, rel=1e-7)
