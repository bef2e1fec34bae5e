"""Cell-linked list against brute force, on random particles and near walls."""
import numba
import numpy as np
import pytest

from solver.geometry import build_particles
from solver.config import load_scene
from solver.jit import unsigned
from solver.neighbours import brute_force_neighbours, find_neighbours
from solver.operators import kernel_sum, pair_quantities
from solver.particles import WALL
from solver.simulation import Simulation

from conftest import SCENES


def _same(x, y, radius, box, fixed=None):
    """Every list equals brute force; with ``fixed``, a fixed particle with only fixed neighbours has none."""
    ptr, idx = find_neighbours(x, y, radius, box, fixed)
    ref = brute_force_neighbours(x, y, radius)
    emptied = 0
    for i, expected in enumerate(ref):
        if fixed is not None and fixed[expected].all():
            expected = expected[:0]
            emptied += 1
        assert np.array_equal(np.sort(idx[ptr[i]:ptr[i + 1]]), expected), i
    return emptied


def test_random_particles_equal_brute_force():
    rng = np.random.default_rng(1)
    x, y = rng.uniform(0, 1, 800), rng.uniform(0, 0.5, 800)
    _same(x, y, 0.07, (-0.1, 1.1, -0.1, 0.6))


def test_particles_outside_the_box_are_still_found():
    rng = np.random.default_rng(2)
    x, y = rng.uniform(-0.3, 1.3, 400), rng.uniform(-0.3, 0.8, 400)
    _same(x, y, 0.1, (0.0, 1.0, 0.0, 0.5))


def test_tank_with_walls_equals_brute_force():
    scene = load_scene(SCENES / "D_baffle.yaml", ["numerics.d0=0.02"])
    pa = build_particles(scene)
    _same(pa.x, pa.y, 3 * 1.2 * 0.02, (-0.2, 0.8, -0.2, 0.8))


def test_dummies_that_see_no_water_have_empty_lists():
    """The dummies above the water line and behind the wet ones get no list; every other list is whole."""
    scene = load_scene(SCENES / "D_baffle.yaml", ["numerics.d0=0.02"])
    pa = build_particles(scene)
    wall = pa.kind == WALL
    emptied = _same(pa.x, pa.y, 3 * 1.2 * 0.02, (-0.2, 0.8, -0.2, 0.8), wall)
    assert 0 < emptied < wall.sum()


def test_simulation_density_of_unlisted_dummies_is_their_full_sum():
    """A dummy with an empty list keeps the number density of its full list (the dummies around it),
    so the C2 free-surface test and the divergence see it as before."""
    scene = load_scene(SCENES / "D_baffle.yaml", ["numerics.d0=0.02"])
    sim = Simulation(scene)
    pa = sim.particles
    full_ptr, full_idx = find_neighbours(pa.x, pa.y, sim.radius, sim.box)
    full = pair_quantities(unsigned(full_ptr), full_idx, pa.x, pa.y, sim.h, sim.eta2, pa.side, *sim.cut)[0]
    ptr, idx = sim.neighbours()
    wij = pair_quantities(ptr, idx, pa.x, pa.y, sim.h, sim.eta2, pa.side, *sim.cut)[0]
    assert np.any(ptr[1:] == ptr[:-1])
    assert np.array_equal(sim.number_density(ptr, wij), kernel_sum(unsigned(full_ptr), full))


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="needs two numba threads")
def test_lists_are_the_same_on_any_thread_count():
    """The fill pass writes every candidate and keeps the neighbours (branch-free), one row per
    iteration of a parallel loop: no row may spill into the next, whichever thread has it."""
    rng = np.random.default_rng(3)
    x, y = rng.uniform(0, 1, 3000), rng.uniform(0, 0.5, 3000)
    before = numba.get_num_threads()
    try:
        lists = []
        for threads in (1, 2):
            numba.set_num_threads(threads)
            lists.append(find_neighbours(x, y, 0.05, (-0.1, 1.1, -0.1, 0.6)))
    finally:
        numba.set_num_threads(before)
    for a, b in zip(*lists):
        assert np.array_equal(a, b)
