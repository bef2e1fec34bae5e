"""Cell-linked list against brute force, on random particles and near walls."""
import numba
import numpy as np
import pytest

from solver.geometry import build_particles
from solver.config import load_scene
from solver.neighbours import brute_force_neighbours, find_neighbours

from conftest import SCENES


def _same(x, y, radius, box):
    ptr, idx = find_neighbours(x, y, radius, box)
    ref = brute_force_neighbours(x, y, radius)
    for i, expected in enumerate(ref):
        assert np.array_equal(np.sort(idx[ptr[i]:ptr[i + 1]]), expected), i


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
