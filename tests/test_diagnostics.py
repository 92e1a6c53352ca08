"""Spread factor, droplet counting and the regime rules on constructed particle sets."""
import numpy as np
import pytest

from dropwall.diagnostics import classify_regime, droplet_labels, impact_diagnostics
from dropwall.geometry import box_lattice, lattice_in_ball


def test_contact_diameter_of_a_flat_disc():
    dx, d0 = 0.1, 1.0
    disc = box_lattice([-1.0, -1.0, 0.0], [1.0, 1.0, dx], dx)
    disc = disc[np.hypot(disc[:, 0], disc[:, 1]) <= 1.0]
    row = impact_diagnostics(disc, np.zeros_like(disc), np.ones(len(disc)), dx, d0)
    # outermost centres sit at r <= 1 - dx/2 on the lattice; adding dx recovers the disc's 2.0 within dx
    assert row["beta"] == pytest.approx(2.0, abs=dx)
    assert row["main_body_in_contact"] and row["droplets_detached"] == 0


def test_droplets_are_counted_and_lifted_ones_are_off_the_wall():
    dx = 0.1
    body = box_lattice([-1, -1, 0], [1, 1, 0.2], dx)
    flying = lattice_in_ball(0.5, dx, 3, [3.0, 0.0, 1.0])
    sitting = lattice_in_ball(0.4, dx, 3, [-3.0, 0.0, 0.2])
    sitting[:, 2] -= sitting[:, 2].min() - 0.05
    x = np.vstack([body, flying, sitting])
    labels, main, counts = droplet_labels(x, dx)
    assert len(counts) == 3 and counts[main] == len(body)
    row = impact_diagnostics(x, np.zeros_like(x), np.ones(len(x)), dx, 1.0)
    assert row["droplets_detached"] == 2 and row["droplets_off_wall"] == 1


def rows(*flags):
    return [{"t_s": i * 1e-4, "main_body_in_contact": c, "droplets_detached": d, "droplets_off_wall": o}
            for i, (c, d, o) in enumerate(flags)]


@pytest.mark.parametrize("series, regime", [
    (rows((True, 0, 0), (True, 0, 0)), "deposition"),
    (rows((True, 0, 0), (False, 0, 0)), "rebound"),
    (rows((True, 0, 0), (False, 1, 0)), "partial-rebound"),
    (rows((True, 0, 0), (True, 2, 2), (True, 0, 0)), "splash"),
    (rows((True, 0, 0), (True, 3, 0)), "breakup"),
])
def test_regime_rules(series, regime):
    assert classify_regime(series) == regime
