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
