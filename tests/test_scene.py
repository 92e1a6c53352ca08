"""Case -> scene: particle counts, mass, and the wall frame of an inclined wall."""
import math

import numpy as np
import pytest

from dropwall.case import load_case
from dropwall.paths import CASES
from dropwall.scene import STANDARD_GRAVITY, impact_scene


def scene_for(*overrides):
    return impact_scene(load_case(CASES / "chandra-24C.yaml", ["numerics.particles_per_diameter=10", *overrides]))


def test_drop_mass_and_size_match_the_case():
    sc = scene_for()
    volume = math.pi * 1.5e-3 ** 3 / 6
    assert sc.state.m.sum() == pytest.approx(sc.liquid.rho * volume, rel=1e-12)
    # lattice points in a ball of radius 5 dx miss its volume by O(dx/R): up to ~10 %
    assert sc.state.n_fluid == pytest.approx(volume / sc.dx ** 3, rel=0.1)
    assert sc.state.x[:, -1].min() == pytest.approx(1.5 * sc.dx)     # one spacing of gap, half a spacing
    assert (sc.state.wall_x[:, -1] < 0).all()


def test_inclined_wall_turns_gravity_and_impact_velocity():
    sc = scene_for("wall.inclination=30 deg")
    a = math.radians(30)
    assert sc.state.v[0] == pytest.approx([0.93 * math.sin(a), 0.0, -0.93 * math.cos(a)])
    assert (sc.prm.gx, sc.prm.gy, sc.prm.gz) == pytest.approx(
        (STANDARD_GRAVITY * math.sin(a), 0.0, -STANDARD_GRAVITY * math.cos(a)))
    # the normal approach sets the nominal contact time
    assert sc.contact_time == pytest.approx(sc.dx / (0.93 * math.cos(a)))


def test_two_dimensional_scene_and_switches():
    sc = scene_for("numerics.dimension=2", "physics.gravity=false", "physics.viscosity=false")
    assert sc.state.dim == 2 and sc.prm.mu == 0.0 and sc.prm.gy == 0.0
    assert any("planar 2-D" in note for note in sc.notes)
    assert np.allclose(sc.state.v, [0.0, -0.93])


def test_axisymmetric_scene_holds_rings_of_the_drop():
    """Rings in the half-plane r > 0: masses proportional to r, summing to the 3-D drop's mass; the wall
    spans the axis so that the axis ghosts meet it."""
    sc = scene_for("numerics.dimension=axisymmetric")
    st = sc.state
    assert st.dim == 2 and sc.prm.axisymmetric and (st.x[:, 0] > 0).all()
    assert st.m.sum() == pytest.approx(sc.liquid.rho * math.pi * 1.5e-3 ** 3 / 6, rel=1e-12)
    np.testing.assert_allclose(st.m / st.x[:, 0], st.m[0] / st.x[0, 0], rtol=1e-12)
    # the half-disc of radius 5 dx holds about (pi/8) 10^2 lattice sites
    assert st.n_fluid == pytest.approx(math.pi / 8 * 100, rel=0.15)
    assert st.wall_x[:, 0].min() < -2.5 * sc.prm.h
    assert np.allclose(st.v, [0.0, -0.93])
    assert any("axisymmetric" in note for note in sc.notes)


def test_ambient_gas_fills_the_box_around_the_drop():
    """Gas on the drop's lattice up to the lid, none on a drop site; the gas density is air's at 24 degC,
    1 atm (ideal gas p M / (R T) to 0.1 %: air's compressibility factor there is 0.9997)."""
    sc = scene_for("numerics.dimension=2", "physics.ambient_gas=true", "numerics.gas_height=1.6",
                   "numerics.domain_radius=2")
    st = sc.state
    liquid = st.phase == 0
    n_side = math.ceil(2.0 * 1.5e-3 / sc.dx)
    lid_layers = round(1.6 * 10)
    assert st.n_fluid == 2 * n_side * lid_layers            # the box holds liquid and gas, one per site
    keys = {tuple(k) for k in np.rint(st.x / sc.dx - 0.5).astype(int)}
    assert len(keys) == st.n_fluid                          # no two particles on one site
    assert sc.prm.multiphase and sc.prm.rho0_gas == pytest.approx(101325 * 0.028965 / (8.314462618 * 297.15),
                                                                  rel=1e-3)
    assert np.all(st.rho[~liquid] == sc.prm.rho0_gas) and np.all(st.v[~liquid] == 0.0)
    assert sc.periodic[1][0] == pytest.approx(2 * n_side * sc.dx) and sc.periodic[1][1] == 0.0
    lid = sc.wall_unit_normal[:, -1] < 0
    assert st.wall_x[lid, -1].min() > st.x[:, -1].max()     # the lid sits above every fluid particle
    assert sc.gas[0] == pytest.approx(1.8e-5, rel=0.05)     # air's viscosity at 24 degC


def test_gas_lid_too_low_is_named():
    from dropwall.case import CaseError
    with pytest.raises(CaseError, match=r"numerics.gas_height = 1.1 D0: .* must be >= 1.4 D0"):
        scene_for("physics.ambient_gas=true", "numerics.gas_height=1.1")


def test_pressure_correction_reaches_the_parameters_and_is_refused_with_gas():
    from dropwall.case import CaseError
    assert not scene_for().prm.pressure_correction
    assert scene_for("numerics.pressure_correction=true").prm.pressure_correction
    with pytest.raises(CaseError, match=r"numerics.pressure_correction = true: .* allowed with "
                                        r"physics.ambient_gas = true: false"):
        scene_for("physics.ambient_gas=true", "numerics.pressure_correction=true")
