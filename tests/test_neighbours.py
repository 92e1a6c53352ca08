"""Cell-list neighbour search against brute force, with and without periodic axes."""
import numpy as np
import pytest

from dropwall.sph.neighbours import Grid, pair_list, transpose_pairs


def brute_force(xt, xs, radius, box, same):
    out = []
    for i in range(len(xt)):
        d = xt[i] - xs
        for k in range(d.shape[1]):
            if box[k] > 0:
                d[:, k] -= box[k] * np.rint(d[:, k] / box[k])
        r = np.sqrt((d ** 2).sum(axis=1))
        hits = set(np.flatnonzero(r < radius))
        if same:
            hits.discard(i)
        out.append(hits)
    return out


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("periodic", [False, True])
def test_pairs_match_brute_force(rng, dim, periodic):
    n = 400 if dim == 2 else 600
    x = rng.uniform(0, 1, size=(n, dim))
    radius = 0.12
    box = np.zeros(dim)
    if periodic:
        box[0] = 1.0
    lower = np.where(box > 0, 0.0, x.min(axis=0))
    g = Grid(lower, x.max(axis=0), radius, box)
    start, nbr = pair_list(x, x, dim, g.origin, g.cell_size, g.ncell, g.box, radius, True)
    expected = brute_force(x, x, radius, g.box, True)
    for i in range(n):
        assert set(nbr[start[i]:start[i + 1]]) == expected[i]


def test_transpose_gives_the_reverse_pairs(rng):
    xt, xs = rng.uniform(0, 1, (50, 2)), rng.uniform(0, 1, (70, 2))
    g = Grid(np.minimum(xt.min(0), xs.min(0)), np.maximum(xt.max(0), xs.max(0)), 0.2, np.zeros(2))
    start, nbr = pair_list(xt, xs, 2, g.origin, g.cell_size, g.ncell, g.box, 0.2, False)
    rstart, rnbr = transpose_pairs(start, nbr, len(xs))
    forward = {(t, s) for t in range(len(xt)) for s in nbr[start[t]:start[t + 1]]}
    backward = {(t, s) for s in range(len(xs)) for t in rnbr[rstart[s]:rstart[s + 1]]}
    assert forward == backward and len(forward) > 50


@pytest.mark.parametrize("dim", [2, 3])
def test_targets_outside_the_source_grid_find_their_sources(rng, dim):
    """Walls are binned once on a grid of their own; fluid targets anywhere (clamped to its edge cells)
    must still find exactly the sources within the radius."""
    xs = rng.uniform(0, 1, (300, dim))
    xs[:, -1] *= 0.2                                     # a thin slab of sources, like a wall
    xt = rng.uniform(-0.5, 1.5, (400, dim))
    g = Grid(xs.min(axis=0), xs.max(axis=0), 0.15, np.zeros(dim))
    start, nbr = pair_list(xt, xs, dim, g.origin, g.cell_size, g.ncell, g.box, 0.15, False)
    expected = brute_force(xt, xs, 0.15, np.zeros(dim), False)
    assert sum(len(e) for e in expected) > 100
    for i in range(len(xt)):
        assert set(nbr[start[i]:start[i + 1]]) == expected[i]


def test_short_periodic_box_is_refused():
    with pytest.raises(ValueError, match="periodic length"):
        Grid(np.zeros(2), np.ones(2), 0.4, np.array([1.0, 0.0]))
