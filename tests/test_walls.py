"""Dummy walls in the pressure equation: the flux a wall imposes through the divergence term.

Water falling at speed V onto a floor must see the floor's whole flux, ``sum_i V_i <div u>_i = -V L``
(``L`` the floor's length). With the dummies at rest (the paper's statement) the kernel splits the
velocity jump at the face between water and dummies, and the water sees half of it; with
``numerics.wall_velocity = reflect`` it sees all of it, and the first pressure solve of a still tank
carries the whole weight of the water instead of half of it.

And what a wall probe reads where the wall is dry.
"""
import numpy as np
import pytest

from solver import load_scene, run
from solver.geometry import lattice_kernel_sum
from solver.neighbours import find_neighbours
from solver.operators import divergence, kernel_sum, reflect_wall_velocity, pair_quantities
from solver.particles import FLUID, WALL
from solver.simulation import Simulation

from conftest import SCENES

D0, H = 0.01, 0.012


def _floor_flux(reflect):
    g = (np.arange(60) + 0.5) * D0
    x, y = [a.ravel() for a in np.meshgrid(g, (np.arange(-4, 20) + 0.5) * D0)]
    kind = np.where(y < 0, WALL, FLUID).astype(np.int8)
    ptr, idx = find_neighbours(x, y, 3 * H, (0, 0.6, -0.04, 0.2))
    wij, gx, gy, _ = pair_quantities(ptr, idx, x, y, H, 1e-4 * H * H, np.zeros(x.size, np.int8), np.nan, np.nan)
    u = np.zeros(x.size)
    v = np.where(kind == FLUID, -1.0, 0.0)
    if reflect:
        reflect_wall_velocity(ptr, idx, wij, kind, np.zeros(x.size), np.where(kind == WALL, 1.0, 0.0), u, v, u, v)
    ratio = kernel_sum(ptr, wij) / lattice_kernel_sum(D0, H)
    div = divergence(ptr, idx, gx, gy, u, v, D0 * D0, np.ones(x.size))
    # a column of the middle, away from the ends of the lattice (which have no side walls)
    middle = (kind == FLUID) & (np.abs(x - 0.3) < 0.1) & (ratio > 0.999)
    return D0 * D0 * div[middle].sum() / 0.2  # per metre of floor, in units of V


def test_dummies_at_rest_see_half_the_floor_flux():
    assert _floor_flux(reflect=False) == pytest.approx(-0.5, abs=0.01)


def test_reflected_dummies_see_the_whole_floor_flux():
    assert _floor_flux(reflect=True) == pytest.approx(-1.0, abs=0.01)


@pytest.mark.parametrize("wall_velocity, supported", [("zero", 0.47), ("reflect", 1.0)])
def test_first_pressure_solve_carries_the_weight(wall_velocity, supported):
    """Fraction of gravity the first step's pressure holds up in the middle of a still tank."""
    scene = load_scene("config/scenes/hydrostatic.yaml", [f"numerics.wall_velocity={wall_velocity}",
                                                          "numerics.density_source=compression"])
    sim = Simulation(scene)
    sim.step(1.0)
    pa = sim.particles
    middle = sim.fluid & (np.abs(pa.x - 0.3) < 0.1) & (np.abs(pa.y - 0.15) < 0.08)
    dt = sim.last["dt"]
    held = 1.0 + pa.v[middle].mean() / (9.81 * dt)
    assert held == pytest.approx(supported, abs=0.06)


def test_dry_wall_probe_reads_nothing():
    """C1 dummies above the water line carry pressure (a harmonic extension of the water's); a probe on
    the dry wall must not read it. Measured at t = 0.3 s: 133 Pa at y = 0.32 m without the cut, with
    no water within 3 h (completeness 0.000); a wet probe keeps its value."""
    probes = "[{name: wet, x: 0.0, y: 0.15}, {name: dry, x: 0.0, y: 0.32}]"
    runs = {dry: run(load_scene(SCENES / "hydrostatic.yaml", ["end_time=0.3", f"probes.pressure={probes}",
                                                              f"probes.dry_below={dry}"])) for dry in (0.0, 0.1)}
    dry_ungated = runs[0.0].sel(pressure_probe="dry")
    assert float(dry_ungated.probe_completeness[-1]) < 1e-3
    assert float(dry_ungated.pressure[-1]) > 50.0  # the dummies' pressure, which the cut removes
    assert float(runs[0.1].pressure.sel(pressure_probe="dry")[-1]) == 0.0
    np.testing.assert_array_equal(runs[0.1].pressure.sel(pressure_probe="wet"), runs[0.0].pressure.sel(pressure_probe="wet"))


@pytest.mark.parametrize("wall_pressure", ["neumann", "dirichlet"])
def test_c2_pins_the_kernel_deficient_dummy_layer(wall_pressure):
    """C2 applies the free-surface test to dummies: the outer layer of the side wall, kernel-deficient
    and seen by no water, is p = 0 in the equations of the layer inside it (which then has a positive
    row sum); with C1 that layer is out of the equation and the inner layer's row sums to zero. (C2's
    outer layer was left out as C1's is, so no dummy under water was ever pinned.)"""
    from solver import ppe
    from solver.particles import WALL

    sim = Simulation(load_scene(SCENES / "hydrostatic.yaml", ["numerics.d0=0.01",
                                                              f"numerics.wall_pressure={wall_pressure}"]))
    pa = sim.particles
    ptr, idx = find_neighbours(pa.x, pa.y, sim.radius, sim.box)
    wij, _, _, lapf = pair_quantities(ptr, idx, pa.x, pa.y, sim.h, sim.eta2, pa.side, *sim.cut)
    ratio = kernel_sum(ptr, wij) / sim.sigma0
    role, rhs_type = sim.pressure_roles(ptr, idx, ratio < sim.scene["numerics"]["free_surface_threshold"])
    layer = [np.flatnonzero((pa.kind == WALL) & np.isclose(pa.x, -(k + 0.5) * 0.01) & np.isclose(pa.y, 0.105))[0]
             for k in range(4)]
    rowptr, cols, vals, _, unknowns = ppe.assemble(ptr, idx, lapf, role, rhs_type, np.zeros(pa.n), sim.volume,
                                                   pa.x, pa.y, sim.rho0, np.array([0.0, -9.81]))
    r = int(np.flatnonzero(unknowns == layer[2])[0])
    row_sum = vals[rowptr[r]:rowptr[r + 1]].sum() / vals[rowptr[r]]
    if wall_pressure == "dirichlet":
        assert role[layer[3]] == ppe.DIRICHLET and all(role[k] == ppe.UNKNOWN for k in layer[:3])
        assert row_sum > 0.01
    else:
        assert role[layer[3]] == ppe.EXCLUDED
        assert abs(row_sum) < 1e-12


def _corner_normals(wx, wy):
    """Face normals of a dummy lattice filling x < 0 or y < 0: the tank's corner at the origin."""
    qx, qy = np.maximum(wx, 0.0) - wx, np.maximum(wy, 0.0) - wy
    norm = np.hypot(qx, qy)
    return qx / norm, qy / norm


@pytest.mark.parametrize("collision_normal", ["pair", "wall"])
def test_collisions_leave_no_contact_approaching_in_a_corner(collision_normal):
    """Water pressed into a corner of the dummy lattice (C2 draws it there at 7 g) touches several
    dummies at once. After the collisions no contact may still approach, or the particle slides between
    two dummy columns through the wall: scene A with C2 at d0 = 0.005 lost a corner particle through
    the floor at 0.253 s when each contact was corrected once, in neighbour order. "Approach" is along
    the collision direction: the pair line, or the face normal of the touched dummy."""
    from solver.operators import collisions

    d0 = 0.01
    layers = 4
    wx, wy = np.meshgrid((np.arange(-layers, 6) + 0.5) * d0, (np.arange(-layers, 6) + 0.5) * d0)
    wall = (wx < 0) | (wy < 0)
    face_nx, face_ny = _corner_normals(wx[wall], wy[wall])
    rng = np.random.default_rng(7)
    n = 400
    fx, fy = rng.uniform(-0.1, 1.0, n) * d0, rng.uniform(-0.1, 1.0, n) * d0  # each its own test
    speed = rng.uniform(0.1, 1.0, n)
    angle = rng.uniform(np.pi, 1.5 * np.pi, n)  # heading into the corner
    stopped = 0
    for i in range(n):
        x = np.r_[fx[i], wx[wall]]
        y = np.r_[fy[i], wy[wall]]
        kind = np.r_[FLUID, np.full(int(wall.sum()), WALL)].astype(np.int8)
        u, v = np.zeros(x.size), np.zeros(x.size)
        u[0], v[0] = speed[i] * np.cos(angle[i]), speed[i] * np.sin(angle[i])
        ptr, idx = find_neighbours(x, y, 3.6 * d0, np.array([-0.1, 0.1, -0.1, 0.1]))
        r = np.hypot(x[0] - x[1:], y[0] - y[1:])
        if collision_normal == "pair":
            normals = (np.empty(0), np.empty(0))
            nx, ny = (x[0] - x[1:]) / r, (y[0] - y[1:]) / r
        else:
            normals = (np.r_[0.0, face_nx], np.r_[0.0, face_ny])
            nx, ny = face_nx, face_ny
        collisions(ptr, idx, kind, np.zeros(x.size, np.int8), x, y, u, v, 0.75 * d0, 0.2, np.nan, np.nan, *normals)
        touching = r < 0.75 * d0
        vn = (u[0] * nx + v[0] * ny)[touching]
        assert np.all(vn >= -1e-12 * speed[i]), (i, fx[i] / d0, fy[i] / d0, vn.min())
        stopped += u[0] == 0.0 and v[0] == 0.0
    # most keep a tangential or outward motion (measured: 9 of 400 stop with the pair line, 0 with the face normal)
    assert stopped < n // 10, stopped


@pytest.mark.parametrize("collision_normal", ["pair", "wall"])
def test_a_particle_sliding_along_the_floor(collision_normal):
    """A particle 0.1 d0 above the floor's face, sliding at 1 m/s, touches the dummy ahead of it
    (0.72 d0 away). Along the pair line that contact takes 37 % of its velocity along the floor and
    throws it up at 0.55 m/s (falling at 0.5 m/s as well, 65 %): a friction of the dummy lattice, which slowed dam-break fronts
    at coarse d0 (docs/shortfalls.md). Along the face normal it keeps its speed exactly, and the
    floor still stops it falling."""
    from solver.operators import collisions

    d0 = 0.01
    wx, wy = np.meshgrid((np.arange(-6, 6) + 0.5) * d0, -(np.arange(4) + 0.5) * d0)
    x, y = np.r_[0.1 * d0, wx.ravel()], np.r_[0.1 * d0, wy.ravel()]
    kind = np.r_[FLUID, np.full(wx.size, WALL)].astype(np.int8)
    normals = (np.empty(0), np.empty(0)) if collision_normal == "pair" else \
        (np.r_[0.0, np.zeros(wx.size)], np.r_[0.0, np.ones(wx.size)])
    ptr, idx = find_neighbours(x, y, 3.6 * d0, np.array([-0.1, 0.1, -0.1, 0.1]))
    for v0, expect_u in ((0.0, 1.0), (-0.5, 1.0)):
        u, v = np.zeros(x.size), np.zeros(x.size)
        u[0], v[0] = 1.0, v0
        hits = collisions(ptr, idx, kind, np.zeros(x.size, np.int8), x, y, u, v, 0.75 * d0, 0.2, np.nan, np.nan,
                          *normals)
        if collision_normal == "wall":
            assert u[0] == expect_u and v[0] == pytest.approx(-0.2 * v0, abs=1e-15)
            assert hits == (0 if v0 == 0.0 else 1)  # the dummy ahead, whose face normal is (0, 1)
        else:  # n = (-0.4, 0.6) / 0.72 from the dummy ahead
            assert hits == 1
            assert (u[0], v[0]) == pytest.approx((0.6308, 0.5538) if v0 == 0.0 else (0.3538, 0.4692), abs=1e-4)
