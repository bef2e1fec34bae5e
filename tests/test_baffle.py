"""The baffle: each face is a wall like the tank's, nothing couples the two sides, no particle crosses
it, and the water's volume is kept (issue 3)."""
import numpy as np
import pytest

from solver import load_scene, run
from solver.geometry import baffle_cut, baffle_faces, build_particles, face_normals, reflect_normals, wall_normals
from solver.operators import collisions
from solver.particles import FLUID, WALL
from solver.probes import Probes
from solver.simulation import Simulation

from conftest import SCENES

D0 = 0.02


@pytest.fixture(scope="module")
def baffle_tank():
    """Scene D at d0 = 0.02, its particles and neighbour lists at t = 0 (nothing moved)."""
    sim = Simulation(load_scene(SCENES / "D_baffle.yaml", [f"numerics.d0={D0}"]))
    from solver.neighbours import find_neighbours
    from solver.operators import pair_quantities

    pa = sim.particles
    ptr, idx = find_neighbours(pa.x, pa.y, sim.radius, sim.box)
    wij = pair_quantities(ptr, idx, pa.x, pa.y, sim.h, sim.eta2, pa.side, *sim.cut)[0]
    return sim, ptr, idx, wij


def _particle_at(sim, x, y, kind=FLUID):
    pa = sim.particles
    at = np.flatnonzero((pa.kind == kind) & (np.abs(pa.x - x) < 1e-9) & (np.abs(pa.y - y) < 1e-9))
    assert at.size == 1, (x, y, at)
    return int(at[0])


def _seen(sim, ptr, idx, wij, i):
    """What particle ``i``'s kernel sees: ``{(dx, dy, kind)}`` in units of d0, weighted pairs only."""
    pa = sim.particles
    k = np.arange(ptr[i], ptr[i + 1])
    k = k[wij[k] > 0]
    j = idx[k]
    return {(round((pa.x[m] - pa.x[i]) / D0), round((pa.y[m] - pa.y[i]) / D0), int(pa.kind[m])) for m in j}


def test_baffle_foot_is_a_tank_corner(baffle_tank):
    """The water at the foot of each face, and the first dummy behind it, see what they would see in a
    corner of the tank: the same water, dummies and floor, neighbour for neighbour. (Before each face
    had its own floor, the foot particle's support had a hole under the far half of the baffle, and the
    plain pressure gradient pulled it into the corner.)"""
    sim, ptr, idx, wij = baffle_tank
    left, right, _ = baffle_faces(sim.scene["baffle"], D0)
    length = sim.scene["tank"]["length"]
    half = 0.5 * D0
    pairs = [((left - half, half), (length - half, half)),  # water at the left face / at the right wall
             ((right + half, half), (half, half))]
    for (bx, by), (tx, ty) in pairs:
        assert _seen(sim, ptr, idx, wij, _particle_at(sim, bx, by)) == \
            _seen(sim, ptr, idx, wij, _particle_at(sim, tx, ty))
    pa = sim.particles
    ghost = np.flatnonzero((pa.side == -1) & (np.abs(pa.x - (left + half)) < 1e-9) & (np.abs(pa.y - half) < 1e-9))
    assert ghost.size == 1
    assert _seen(sim, ptr, idx, wij, int(ghost[0])) == \
        _seen(sim, ptr, idx, wij, _particle_at(sim, length + half, half, WALL))


def test_collisions_ignore_the_other_faces_dummies(baffle_tank):
    """Beside a thin baffle the other face's dummy stack lies in the water; those dummies are not walls
    to it. (Scene D with C2 diverged at 0.41 s when the foot particle, bounced off them, was driven
    through the floor.) The floor still stops a particle."""
    sim, ptr, idx, _ = baffle_tank
    pa = sim.particles
    left, right, _ = baffle_faces(sim.scene["baffle"], D0)
    hidden = np.flatnonzero((pa.side == 1) & (pa.x < left) & (pa.y > 2 * D0) & (pa.y < 3 * D0))
    assert hidden.size, "the right face's stack should reach into the left water at this d0"
    g = int(hidden[0])
    i = _particle_at(sim, pa.x[g], pa.y[g])
    x, y = pa.x.copy(), pa.y.copy()
    u, v = np.zeros(pa.n), np.zeros(pa.n)
    x[i] -= 0.3 * D0  # 0.3 d0 from the hidden dummy, heading for it
    u[i] = 1.0
    hits = collisions(ptr, idx, pa.kind, pa.side, x, y, u, v, 0.75 * D0, 0.2, *sim.cut, *sim.collision_normals)
    assert hits == 0 and u[i] == 1.0 and v[i] == 0.0
    foot = _particle_at(sim, left - 0.5 * D0, 0.5 * D0)
    y[foot] -= 0.3 * D0
    v[:] = 0.0
    u[:] = 0.0
    v[foot] = -1.0
    hits = collisions(ptr, idx, pa.kind, pa.side, x, y, u, v, 0.75 * D0, 0.2, *sim.cut, *sim.collision_normals)
    assert hits >= 1 and v[foot] > 0.0


def test_probes_see_one_side_of_the_baffle(baffle_tank):
    """A pressure probe on a face reads that side's water and dummies only: with p = 1 on the left side
    and 2 on the right, a probe on each face reads exactly 1 and 2."""
    sim, _, _, _ = baffle_tank
    pa = sim.particles
    cut_x, _ = baffle_cut(sim.scene)
    left, right, top = baffle_faces(sim.scene["baffle"], D0)
    left_side = np.where(pa.side != 0, pa.side < 0, pa.x < cut_x)
    pa.p[:] = np.where(left_side, 1.0, 2.0)
    scene = dict(sim.scene)
    scene["probes"] = dict(sim.scene["probes"], pressure=[{"name": "left_face", "x": left, "y": 0.5 * top},
                                                          {"name": "right_face", "x": right, "y": 0.5 * top}],
                           elevation=[])
    pressure, completeness, _, _ = Probes(scene, sim.h).sample(pa, sim.box)
    np.testing.assert_allclose(pressure, [1.0, 2.0], rtol=0, atol=1e-12)
    assert np.all(completeness > 0.4)


@pytest.mark.slow
def test_baffle_scene_conserves_volume_and_is_never_crossed():
    ds = run(load_scene(SCENES / "D_baffle.yaml", ["numerics.d0=0.01", "end_time=2.0", "output.snapshot_times=[]"]))
    # a particle inside the baffle (or through any wall) stops the run as diverged
    assert ds.attrs["status"] == "completed", ds.attrs["status_reason"]
    drift = float(abs(ds.fluid_volume / ds.fluid_volume[0] - 1).max())
    assert drift < 0.01, f"volume drift {drift:.4f}"


def test_reflect_normals_of_the_baffle_include_its_top():
    """``numerics.wall_velocity = reflect`` at d0 = 0.005 (two columns in each half of the 0.02 m baffle):
    in its own half, a top-row dummy reflects the vertical velocity (before, every baffle dummy had its
    side face's normal, so water falling onto the top kept its downward velocity in the dummies there)
    and a top-corner dummy the diagonal to its corner; every other dummy keeps its face's normal."""
    d0 = 0.005
    scene = load_scene(SCENES / "D_baffle.yaml", [f"numerics.d0={d0}"])
    pa = build_particles(scene)
    nx, ny = reflect_normals(scene, pa)
    fx, fy = face_normals(scene, pa)
    left, right, top = baffle_faces(scene["baffle"], d0)
    cut_x = baffle_cut(scene)[0]
    own_half = (pa.side != 0) & np.where(pa.side < 0, pa.x < cut_x, pa.x > cut_x)
    top_row = own_half & (np.abs(pa.y - (top - 0.5 * d0)) < 1e-9)
    at_face = np.abs(pa.x - np.where(pa.side < 0, left + 0.5 * d0, right - 0.5 * d0)) < 1e-9
    corners, inner = top_row & at_face, top_row & ~at_face
    assert corners.sum() == 2 and inner.sum() == 2
    assert np.allclose(nx[inner], 0.0) and np.allclose(ny[inner], 1.0)
    assert np.allclose(ny[corners], np.sqrt(0.5)) and np.allclose(nx[corners], np.sqrt(0.5) * pa.side[corners])
    changed = (nx != fx) | (ny != fy)
    assert not (changed & ~own_half).any()  # the tank's dummies and those beyond the mid-plane
    assert np.array_equal(np.flatnonzero(changed & (pa.y < top - 2 * d0)), [])  # face normals lower down
    sim = Simulation(load_scene(SCENES / "D_baffle.yaml", [f"numerics.d0={d0}", "numerics.wall_velocity=reflect"]))
    assert np.array_equal(sim.wall_normal[1], ny)


def test_wall_normals_point_from_each_dummy_to_its_face(baffle_tank):
    """``numerics.collision_normal = wall``: the tank's dummies point to their face (a corner block's
    diagonally to the corner), a baffle face's dummies to their face, and the two dummies in the baffle's
    convex top corners have none (their collisions keep the pair line)."""
    sim = baffle_tank[0]
    pa = sim.particles
    nx, ny = wall_normals(sim.scene, pa)
    wall = pa.kind == WALL
    left, right, top = baffle_faces(sim.scene["baffle"], D0)
    top_corners = wall & (np.abs(pa.y - (top - 0.5 * D0)) < 1e-9) & (
        ((pa.side == -1) & (np.abs(pa.x - (left + 0.5 * D0)) < 1e-9))
        | ((pa.side == 1) & (np.abs(pa.x - (right - 0.5 * D0)) < 1e-9)))
    assert top_corners.sum() == 2
    assert not nx[top_corners].any() and not ny[top_corners].any()
    assert np.allclose(np.hypot(nx[wall & ~top_corners], ny[wall & ~top_corners]), 1.0, rtol=0, atol=1e-12)
    assert not nx[~wall].any() and not ny[~wall].any()
    length, height = sim.scene["tank"]["length"], sim.scene["tank"]["height"]
    tank = wall & (pa.side == 0)
    inside_x, inside_y = (pa.x > 0) & (pa.x < length), (pa.y > 0) & (pa.y < height)

    def normals(mask):
        assert mask.any()
        return {(round(a, 12), round(b, 12)) for a, b in zip(nx[mask], ny[mask])}

    assert normals(tank & inside_x & (pa.y < 0)) == {(0.0, 1.0)}
    assert normals(tank & inside_y & (pa.x < 0)) == {(1.0, 0.0)}
    assert normals(tank & inside_y & (pa.x > length)) == {(-1.0, 0.0)}
    assert normals(tank & inside_x & (pa.y > height)) == {(0.0, -1.0)}
    for corner_x, corner_y in ((0.0, 0.0), (length, 0.0), (0.0, height), (length, height)):
        block = tank & ((pa.x < 0) if corner_x == 0 else (pa.x > length)) & (
            (pa.y < 0) if corner_y == 0 else (pa.y > height))
        assert np.allclose(nx[block] * (corner_y - pa.y[block]), ny[block] * (corner_x - pa.x[block]))  # to the corner
        assert np.all(nx[block] * (corner_x - pa.x[block]) + ny[block] * (corner_y - pa.y[block]) > 0)
    for side, face, sign in ((-1, left, -1.0), (1, right, 1.0)):
        first = wall & (pa.side == side) & (np.abs(pa.x - (face - sign * 0.5 * D0)) < 1e-9)
        assert normals(first & (pa.y > 0) & (pa.y < top - D0)) == {(sign, 0.0)}


def test_flat_wall_collisions_keep_the_pair_line_at_the_baffle_top_corners(baffle_tank):
    """Water falling onto the baffle's top next to its corner touches only the corner's dummy (0.72 d0
    away). With ``collision_normal = wall`` that contact is the pair line's, which takes the approach
    to the corner off (a diagonal face normal would let it slide into the corner)."""
    sim, ptr, idx, _ = baffle_tank
    pa = sim.particles
    left, _, top = baffle_faces(sim.scene["baffle"], D0)
    i = _particle_at(sim, left + 0.5 * D0, top + 0.5 * D0)
    corner = int(np.flatnonzero((pa.side == -1) & (np.abs(pa.x - (left + 0.5 * D0)) < 1e-9)
                                & (np.abs(pa.y - (top - 0.5 * D0)) < 1e-9))[0])  # the left face's stack
    x, y = pa.x.copy(), pa.y.copy()
    x[i], y[i] = left + 0.9 * D0, top + 0.1 * D0
    result = {}
    for name, normals in (("pair", (np.empty(0), np.empty(0))), ("wall", wall_normals(sim.scene, pa))):
        u, v = np.zeros(pa.n), np.zeros(pa.n)
        v[i] = -1.0
        hits = collisions(ptr, idx, pa.kind, pa.side, x, y, u, v, 0.75 * D0, 0.2, *sim.cut, *normals)
        result[name] = (hits, u[i], v[i])
    assert result["wall"] == result["pair"]
    hits, u, v = result["wall"]
    assert hits == 1 and u * (x[i] - pa.x[corner]) + v * (y[i] - pa.y[corner]) > 0
