"""The rigid body: exact free fall, Archimedes' draft, a heavy body resting on the bottom."""
import numpy as np
import pytest

from solver import load_scene, run
from solver.operators import body_collisions, body_wall_collisions
from solver.particles import BODY, FLUID
from solver.simulation import Simulation

from conftest import SCENES

PAIR = (np.empty(0), np.empty(0))  # numerics.collision_normal = pair: the line from dummy to particle

G = 9.81


def test_free_fall_is_exact_and_rigid():
    """A body far from water and walls falls at g and keeps its shape.

    Its interior particles see a complete kernel, so the density-invariance term acts on the
    round-off of the summation density (about 1e-16, times rho0 alpha / dt^2); the resulting pressure
    moves the fall's velocity off exact g by 1.9e-9 relative after 60 steps (measured; the tolerance
    is 5e-9) and its centre by 2.4e-10. The shape is exact.
    """
    scene = load_scene(SCENES / "archimedes.yaml", ["numerics.d0=0.01"])
    scene["fluid"]["fill_depth"] = 0.03  # the body far above the water: the scene check would refuse it
    scene["body"]["center"] = [0.2, 0.24]
    scene["body"]["density_ratio"] = 0.7
    sim = Simulation(scene)
    body = sim.particles.kind == BODY
    x0, y0 = sim.particles.x[body].copy(), sim.particles.y[body].copy()
    dist0 = np.hypot(x0[:, None] - x0[None, :], y0[:, None] - y0[None, :])
    for _ in range(60):
        sim.step(1.0)
    x, y = sim.particles.x[body], sim.particles.y[body]
    assert sim.t == pytest.approx(0.06)
    assert sim.body.velocity[1] == pytest.approx(-G * sim.t, rel=5e-9)
    assert abs(sim.body.velocity[0]) < 1e-15 and abs(sim.body.omega) < 1e-12
    dist = np.hypot(x[:, None] - x[None, :], y[:, None] - y[None, :])
    assert np.abs(dist - dist0).max() < 1e-12
    # semi-implicit Euler: y_c(t_n) = y_c(0) - g dt^2 n(n+1)/2 for a constant dt
    dt = sim.last["dt"]
    assert sim.body.center[1] == pytest.approx(np.mean(y0) - G * dt * dt * 60 * 61 / 2, rel=1e-9)


def test_body_collision_is_a_rigid_contact():
    """A water particle hitting the tip of a turning body: momentum kept, the contact left separating.

    Body: a row of 5 particles (mass 2 each) turning about its centre; the water particle (mass 1)
    sits 0.6 d0 above the tip particle, falling onto it. After the impulse the normal velocity relative
    to the body's *rigid* velocity at the tip is -e times what it was, and linear and angular momentum
    (about the origin) are unchanged to round-off.
    """
    d0, e = 0.01, 0.2
    bx = np.array([-2.0, -1.0, 0.0, 1.0, 2.0]) * d0 + 0.3
    by = np.full(5, 0.2)
    x = np.append(bx, bx[-1])
    y = np.append(by, by[-1] + 0.6 * d0)
    kind = np.array([BODY] * 5 + [FLUID], np.int8)
    mass = np.array([2.0] * 5 + [1.0])
    u = np.zeros(6)
    v = np.zeros(6)
    u[5], v[5] = 0.05, -0.3
    ptr = np.array([0, 0, 0, 0, 0, 0, 5])  # only the water particle's neighbours matter
    idx = np.arange(5)
    qx, qy = bx - 0.3, by - 0.2
    M, I = 10.0, float(np.sum(2.0 * (qx**2 + qy**2)))
    rigid = np.array([0.3, 0.2, 0.01, 0.02, 1.5, M, I])

    def momenta(state):
        T, w = state[2:4], state[4]
        px, py = mass[5] * u[5] + M * T[0], mass[5] * v[5] + M * T[1]
        L = mass[5] * (x[5] * v[5] - y[5] * u[5]) + M * (state[0] * T[1] - state[1] * T[0]) + I * w
        return np.array([px, py, L])

    def normal_velocity(state):
        vj = state[3] + state[4] * qx[4]
        return v[5] - vj  # n points from the tip straight up

    before, vn0 = momenta(rigid), normal_velocity(rigid)
    assert vn0 < 0
    hits, caught = body_collisions(ptr, idx, kind, np.zeros(6, np.int8), mass, x, y, u, v, 0.75 * d0, e, rigid,
                                   np.nan, np.nan, *PAIR, True)
    assert (hits, caught) == (1, 0)  # no wall: the particle is free under either setting
    assert normal_velocity(rigid) == pytest.approx(-e * vn0, rel=1e-12)
    np.testing.assert_allclose(momenta(rigid), before, rtol=0, atol=1e-15)
    assert u[:5].tolist() == [0.0] * 5  # the body's particles take their velocity from the rigid state


@pytest.mark.parametrize("caught_particle", ["free", "wall"])
def test_a_particle_caught_between_body_and_wall(caught_particle):
    """A body moving right at 0.5 m/s onto a water particle that touches the right wall (0.6 d0 from the
    body's end particle, 0.6 d0 from a wall particle beyond it), the particle at rest after the wall
    collisions. ``free``: the particle takes its share of the impulse and moves on into the wall.
    ``wall``: it cannot give way; the body takes the impulse of a contact with an immovable point
    (its approach reversed to -e times, T_x = -e 0.5 for a contact through the centre line), and the
    particle keeps its velocity, so nothing pushes it through the wall."""
    from solver.particles import WALL

    d0, e = 0.01, 0.2
    bx = np.array([-2.0, -1.0, 0.0, 1.0, 2.0]) * d0 + 0.3
    x = np.append(bx, [bx[-1] + 0.6 * d0, bx[-1] + 1.2 * d0])
    y = np.full(7, 0.2)
    kind = np.array([BODY] * 5 + [FLUID, WALL], np.int8)
    mass = np.array([2.0] * 5 + [1.0, 1.0])
    u, v = np.zeros(7), np.zeros(7)
    ptr = np.array([0, 0, 0, 0, 0, 0, 2, 2])  # the water particle's neighbours: the end particle and the wall
    idx = np.array([4, 6])
    M, I = 10.0, float(np.sum(2.0 * (bx - 0.3) ** 2))
    rigid = np.array([0.3, 0.2, 0.5, 0.0, 0.0, M, I])
    hits, caught = body_collisions(ptr, idx, kind, np.zeros(7, np.int8), mass, x, y, u, v, 0.75 * d0, e, rigid,
                                   np.nan, np.nan, *PAIR, caught_particle == "wall")
    if caught_particle == "free":
        assert (hits, caught) == (1, 0)
        assert u[5] == pytest.approx((1 + e) * 0.5 / (1 + 1 / M), rel=1e-12)  # into the wall
        assert rigid[2] + u[5] / M == pytest.approx(0.5, rel=1e-12)  # momentum kept
    else:
        assert (hits, caught) == (1, 1)
        assert u[5] == 0.0 and v[5] == 0.0
        assert rigid[2] == pytest.approx(-e * 0.5, rel=1e-12)
        assert rigid[3] == 0.0 and rigid[4] == 0.0


def test_body_wall_collision_is_a_rigid_contact():
    """The tip of a falling, turning body on a wall particle: after the impulse the contact separates at
    -e times its approach, and the angular momentum about the contact point is unchanged (the wall's
    impulse acts there)."""
    from solver.particles import WALL

    d0, e = 0.01, 0.2
    bx = np.array([-2.0, -1.0, 0.0, 1.0, 2.0]) * d0 + 0.3
    x = np.append(bx, bx[-1])
    y = np.append(np.full(5, 0.2), 0.2 - 0.6 * d0)  # the wall particle under the tip
    kind = np.array([BODY] * 5 + [WALL], np.int8)
    side = np.zeros(6, np.int8)
    ptr = np.array([0, 0, 0, 0, 0, 1, 1])  # the tip's only neighbour is the wall particle
    idx = np.array([5])
    qx, qy = bx - 0.3, np.zeros(5)
    M, I = 10.0, float(np.sum(2.0 * (qx**2 + qy**2)))
    rigid = np.array([0.3, 0.2, 0.01, -0.2, -1.5, M, I])

    def tip_normal_velocity(state):
        return state[3] + state[4] * qx[4]  # n points from the wall particle straight up

    def momentum_about_contact(state):
        rx, ry = state[0] - x[5], state[1] - y[5]
        return M * (rx * state[3] - ry * state[2]) + I * state[4]

    vn0, L0 = tip_normal_velocity(rigid), momentum_about_contact(rigid)
    assert vn0 < 0
    hits = body_wall_collisions(ptr, idx, kind, side, x, y, 0.75 * d0, e, rigid, np.nan, np.nan, *PAIR)
    assert hits == 1
    assert tip_normal_velocity(rigid) == pytest.approx(-e * vn0, rel=1e-12)
    assert momentum_about_contact(rigid) == pytest.approx(L0, rel=1e-12)


@pytest.mark.parametrize("collision_normal", ["pair", "wall"])
def test_block_falling_flat_on_the_floor_bounces(collision_normal):
    """Scene C's 26 x 3 block falling flat at 0.5 m/s, its bottom row 0.7 d0 above the floor's dummies:
    after the body-wall collisions no bottom particle approaches the floor and the block rises. (Applied
    to the particles before the rigid projection, the block kept 60 % of its approach.)"""
    from solver.neighbours import find_neighbours
    from solver.particles import WALL

    d0, e = 0.01, 0.2
    fx, fy = np.meshgrid((np.arange(-10, 40) + 0.5) * d0, -(np.arange(4) + 0.5) * d0)
    bx, by = np.meshgrid((np.arange(26) + 2.5) * d0, (np.arange(3) + 0.2) * d0)
    x, y = np.concatenate([fx.ravel(), bx.ravel()]), np.concatenate([fy.ravel(), by.ravel()])
    kind = np.r_[np.full(fx.size, WALL), np.full(bx.size, BODY)].astype(np.int8)
    body = kind == BODY
    mass = np.full(x.size, 1.25 * 1000 * d0**2)
    ptr, idx = find_neighbours(x, y, 3.6 * d0, np.array([-0.2, 0.5, -0.1, 0.2]))
    cx, cy = x[body].mean(), y[body].mean()
    qx, qy = x[body] - cx, y[body] - cy
    rigid = np.array([cx, cy, 0.0, -0.5, 0.0, mass[body].sum(), float(np.sum(mass[body] * (qx**2 + qy**2)))])
    floor_normals = (np.zeros(x.size), np.where(kind == WALL, 1.0, 0.0))  # collision_normal = wall
    normals = PAIR if collision_normal == "pair" else floor_normals
    hits = body_wall_collisions(ptr, idx, kind, np.zeros(x.size, np.int8), x, y, 0.75 * d0, e, rigid, np.nan, np.nan,
                                *normals)
    assert hits > 0
    bottom = qy < qy.min() + 1e-12
    assert np.all(rigid[3] + rigid[4] * qx[bottom] >= -1e-12)
    assert rigid[3] > 0.0


def _first_steps(density_ratio, ppe_body_density, steps=10):
    """Vertical velocity of a scene C body (d0 = 0.01, starting half immersed) over its first steps."""
    scene = load_scene(SCENES / "C_floating_body.yaml", ["numerics.d0=0.01", f"body.density_ratio={density_ratio}",
                                                          f"numerics.ppe_body_density={ppe_body_density}"])
    sim = Simulation(scene)
    velocity = []
    for _ in range(steps):
        sim.step(1.0)
        velocity.append(sim.body.velocity[1])
    return np.array(velocity)


def test_paper_coupling_throws_a_light_body_out_of_the_water():
    """The paper's form (the PPE sees a body particle as water, the corrector moves it by -(1/rho_s)
    grad p) over-corrects a light body step after step: at beta = 0.15 its velocity alternates in sign
    and grows (measured: -0.04, +0.08, -0.31, +0.92, -1.36, +4.5 m/s), where buoyancy alone would give
    it at most 0.03 m/s upwards per 1 ms step. README: the boundary lies at beta 0.3-0.35 for this
    body, 0.15-0.25 for the thicker Archimedes block."""
    v = _first_steps(0.15, "water")
    assert np.abs(v).max() > 1.0
    assert np.all(v[:5] * v[1:6] < 0)  # sign flips step to step


@pytest.mark.parametrize("density_ratio", [0.15, 0.52, 1.25])
def test_own_density_in_the_ppe_keeps_the_body_smooth(density_ratio):
    """With numerics.ppe_body_density = own the same start is smooth: no sign flips after the first
    step and a few centimetres per second, as gravity and buoyancy allow over 10 ms."""
    v = _first_steps(density_ratio, "own")
    assert np.abs(v).max() < 0.1
    assert np.all(v[1:-1] * v[2:] > 0)


def lowest_particle(ds, d0, width, height):
    nx, ny = round(width / d0), round(height / d0)
    c, s = np.cos(ds.body_angle), np.sin(ds.body_angle)
    return ds.body_y - ((ny - 1) / 2 * d0 * np.abs(c) + (nx - 1) / 2 * d0 * np.abs(s))


@pytest.mark.slow
def test_light_body_floats_at_archimedes_draft():
    ds = run(load_scene(SCENES / "archimedes.yaml", ["numerics.d0=0.01", "end_time=3.0"]))
    assert ds.attrs["status"] == "completed", ds.attrs["status_reason"]
    last = ds.sel(time=slice(2.0, None))
    draft = float((last.elevation.sel(gauge="level") - (last.body_y - 0.04)).mean())
    assert abs(draft / (0.52 * 0.08) - 1) < 0.10, f"draft {draft:.4f} m against {0.52 * 0.08:.4f} m"
    assert float(np.abs(last.body_angle).max()) < np.radians(5), "the body does not stay upright"


@pytest.mark.slow
def test_heavy_body_sinks_and_rests_on_the_bottom():
    ds = run(load_scene(SCENES / "archimedes.yaml", ["numerics.d0=0.01", "body.density_ratio=1.25",
                                                     "end_time=4.0"]))
    assert ds.attrs["status"] == "completed", ds.attrs["status_reason"]
    low = lowest_particle(ds, 0.01, 0.16, 0.08)
    assert float(low.min()) > 0.0, "a body particle went below the tank floor"
    rest = ds.sel(time=slice(1.0, None))
    assert float(rest.body_y.max() - rest.body_y.min()) < 0.005, "the body does not stay on the bottom"
    assert float(lowest_particle(rest, 0.01, 0.16, 0.08).max()) < 0.015, "the body is not on the bottom"


def test_body_snaps_to_the_lattice_and_down_on_a_tie():
    """Scene C's body (0.26 x 0.03 m, centre on the surface at 0.3 m): at d0 = 0.005 (6 rows) it sits
    half immersed; at d0 = 0.01 (3 rows) the lattice allows 0.295 or 0.305 m and the tie goes down
    (two thirds immersed), whatever the round-off; at 0.02 it is 2 rows, 0.04 m high, half immersed."""
    from solver.geometry import body_lattice

    body = {"width": 0.26, "height": 0.03, "center": [0.3, 0.3]}
    for d0, centre, height in [(0.005, 0.3, 0.03), (0.01, 0.295, 0.03), (0.02, 0.3, 0.04)]:
        _, y, (_, _, y0, y1) = body_lattice(body, d0)
        assert (y0 + y1) / 2 == pytest.approx(centre, abs=1e-12) and y1 - y0 == pytest.approx(height, abs=1e-12)
        assert np.allclose(np.round(y / d0 - 0.5), y / d0 - 0.5)  # on the water lattice
    for nudge in (-1e-13, 1e-13):
        _, _, (_, _, y0, y1) = body_lattice(dict(body, center=[0.3, 0.3 + nudge]), 0.01)
        assert (y0 + y1) / 2 == pytest.approx(0.295, abs=1e-12)


def test_body_in_a_corner_leaves_no_contact_approaching():
    """A tilted block driven into a corner of the dummy lattice (38 of the 40 trials collide, 25 of them
    within reach of both walls at once; the test asserts at least 35 and 20); after the
    body-wall collisions no contact may still approach (each contact's impulse, taken one after another,
    can bring back an approach another contact had removed)."""
    from solver.neighbours import find_neighbours
    from solver.particles import WALL

    d0, e = 0.01, 0.2
    wx, wy = np.meshgrid((np.arange(-4, 12) + 0.5) * d0, (np.arange(-4, 12) + 0.5) * d0)
    wall = (wx < 0) | (wy < 0)
    rng = np.random.default_rng(3)
    both_walls = struck = 0
    for trial in range(40):
        angle = rng.uniform(0.05, 0.6)
        qx, qy = np.meshgrid((np.arange(6) - 2.5) * d0, (np.arange(3) - 1.0) * d0)
        c, s = np.cos(angle), np.sin(angle)
        bx, by = c * qx.ravel() - s * qy.ravel(), s * qx.ravel() + c * qy.ravel()
        shift_x = -bx.min() + rng.uniform(-0.6, -0.25) * d0 + 0.5 * d0  # lowest-left particles
        shift_y = -by.min() + rng.uniform(-0.6, -0.25) * d0 + 0.5 * d0  # within 0.75 d0 of the dummies
        x = np.r_[wx[wall], bx + shift_x]
        y = np.r_[wy[wall], by + shift_y]
        kind = np.r_[np.full(int(wall.sum()), WALL), np.full(bx.size, BODY)].astype(np.int8)
        body = kind == BODY
        mass = np.full(x.size, 1.25 * 1000 * d0**2)
        ptr, idx = find_neighbours(x, y, 3.6 * d0, np.array([-0.1, 0.2, -0.1, 0.2]))
        cx, cy = x[body].mean(), y[body].mean()
        inertia = float(np.sum(mass[body] * ((x[body] - cx) ** 2 + (y[body] - cy) ** 2)))
        speed, heading = rng.uniform(0.1, 1.0), rng.uniform(np.pi, 1.5 * np.pi)
        rigid = np.array([cx, cy, speed * np.cos(heading), speed * np.sin(heading), rng.uniform(-20, 20),
                          mass[body].sum(), inertia])
        close = [np.hypot(x[body][:, None] - x[~body & side][None, :], y[body][:, None] - y[~body & side][None, :]).min()
                 < 0.75 * d0 for side in (x < 0, y < 0)]
        both_walls += all(close)
        hits = body_wall_collisions(ptr, idx, kind, np.zeros(x.size, np.int8), x, y, 0.75 * d0, e, rigid, np.nan, np.nan,
                                    *PAIR)
        struck += hits > 0
        for j in np.flatnonzero(body):
            dx, dy = x[j] - x[~body], y[j] - y[~body]
            r = np.hypot(dx, dy)
            near = r < 0.75 * d0
            uj = rigid[2] - rigid[4] * (y[j] - cy)
            vj = rigid[3] + rigid[4] * (x[j] - cx)
            vn = (uj * dx[near] + vj * dy[near]) / r[near]
            assert np.all(vn >= -1e-12), (trial, j, vn.min())
    assert struck >= 35 and both_walls >= 20, f"{struck} of 40 trials collide, {both_walls} touch both walls"
