"""Initial particle layout of a scene: water lattice, wall dummy layers, baffle and body.

Every particle sits on a square lattice of spacing ``d0`` with cell centres at half-integer
multiples of ``d0`` from the tank's inner bottom-left corner, so the wall surfaces lie half a spacing
beyond the outermost water particles. Walls are ``n`` dummy layers thick (``n = ceil(3 h / d0)`` by
default, a full kernel support for the nearest water particle).
"""
import math

import numpy as np

from .kernels import SUPPORT_RADIUS_OVER_H
from .particles import BODY, FLUID, WALL, Particles


def smoothing_length(scene):
    num = scene["numerics"]
    return num["h_over_d0"] * num["d0"]


def dummy_layers(scene):
    num = scene["numerics"]
    if num["dummy_layers"] is not None:
        return num["dummy_layers"]
    return math.ceil(SUPPORT_RADIUS_OVER_H * num["h_over_d0"] - 1e-9)


def _lattice(x0, x1, y0, y1, d0):
    """Cell centres of the lattice (origin 0, spacing d0) that fall inside [x0, x1] x [y0, y1]."""
    i = np.arange(math.ceil(x0 / d0 - 0.5 - 1e-9), math.floor(x1 / d0 - 0.5 + 1e-9) + 1)
    j = np.arange(math.ceil(y0 / d0 - 0.5 - 1e-9), math.floor(y1 / d0 - 0.5 + 1e-9) + 1)
    gx, gy = np.meshgrid((i + 0.5) * d0, (j + 0.5) * d0, indexing="xy")
    return gx.ravel(), gy.ravel()


def _inside(x, y, x0, x1, y0, y1):
    return (x > x0) & (x < x1) & (y > y0) & (y < y1)


def _snap(centre, n, d0):
    """The centre nearest to ``centre`` for which ``n`` particles spaced ``d0`` sit on the water lattice.

    A tie (an odd ``n`` centred on a lattice line: scene C's 3-particle-high body at d0 = 0.01 on the
    surface at 0.3 m) goes down, whatever the round-off of ``centre / d0``.
    """
    shift = 0.5 * d0 if n % 2 else 0.0
    return math.ceil((centre - shift) / d0 - 0.5 - 1e-9) * d0 + shift


def body_lattice(body, d0):
    """Body particles: a ``round(w/d0) x round(h/d0)`` block on the water lattice.

    The block's centre is moved to the nearest point (at most ``d0 / 2`` away) for which the body's
    particles fall on the water lattice, so that no water particle is closer to it than ``d0``.
    Returns ``(x, y, area)`` with ``area = (x0, x1, y0, y1)``, the rectangle the particles represent.
    """
    nx = max(1, round(body["width"] / d0))
    ny = max(1, round(body["height"] / d0))
    xc = _snap(body["center"][0], nx, d0)
    yc = _snap(body["center"][1], ny, d0)
    qx = (np.arange(nx) - (nx - 1) / 2) * d0
    qy = (np.arange(ny) - (ny - 1) / 2) * d0
    gx, gy = np.meshgrid(qx, qy, indexing="xy")
    area = (xc - nx * d0 / 2, xc + nx * d0 / 2, yc - ny * d0 / 2, yc + ny * d0 / 2)
    return xc + gx.ravel(), yc + gy.ravel(), area


def build_particles(scene):
    """All particles of the scene at t = 0, at rest: water first, then walls (tank, baffle), then body."""
    d0 = scene["numerics"]["d0"]
    rho0 = scene["fluid"]["rho0"]
    length, height = scene["tank"]["length"], scene["tank"]["height"]
    fluid = scene["fluid"]
    n = dummy_layers(scene)

    width = fluid["column_width"] or length
    wx, wy = _lattice(0.0, width, 0.0, height, d0)
    a = fluid["initial_surface_amplitude"]
    surface = fluid["fill_depth"] + a * np.cos(np.pi * wx / length)
    keep = (wy < surface) & (wx < length) & (wy < height)  # a wall owns a lattice line on x = L or y = H
    wx, wy = wx[keep], wy[keep]

    tx, ty = _lattice(-n * d0, length + n * d0, -n * d0, height + n * d0, d0)
    wall = ~_inside(tx, ty, 0.0, length, 0.0, height)
    tx, ty = tx[wall], ty[wall]

    baffle = scene["baffle"]
    ghost_side = np.empty(0, np.int8)
    if baffle is not None:
        gx, gy, ghost_side, (left, right, top) = baffle_ghosts(baffle, d0, n)
        keep = ~((wx > left) & (wx < right) & (wy < top))
        wx, wy = wx[keep], wy[keep]
        under = (tx > left) & (tx < right) & (ty < 0.0)  # each face's stack brings its own floor there
        tx, ty = np.concatenate([tx[~under], gx]), np.concatenate([ty[~under], gy])

    body = scene["body"]
    if body is not None:
        sx, sy, area = body_lattice(body, d0)
        keep = ~_inside(wx, wy, *area)
        wx, wy = wx[keep], wy[keep]
    else:
        sx = sy = np.empty(0)

    x = np.concatenate([wx, tx, sx])
    y = np.concatenate([wy, ty, sy])
    kind = np.concatenate([np.full(wx.size, FLUID), np.full(tx.size, WALL), np.full(sx.size, BODY)])
    volume = d0 * d0
    mass = np.full(x.size, rho0 * volume)
    if body is not None:
        mass[kind == BODY] = body["density_ratio"] * rho0 * volume
    side = np.zeros(x.size, np.int8)
    if ghost_side.size:
        side[wx.size + tx.size - ghost_side.size: wx.size + tx.size] = ghost_side
    return Particles(x=x, y=y, kind=kind, mass=mass, side=side)


def baffle_faces(baffle, d0):
    """``(left, right, top)`` faces of the baffle on the water lattice: the water columns whose
    centres lie within ``thickness / 2`` of the centre line (and rows below its height) are removed."""
    half = baffle["thickness"] / 2
    i = np.arange(math.ceil((baffle["x"] - half) / d0 - 0.5 - 1e-9), math.floor((baffle["x"] + half) / d0 - 0.5 + 1e-9) + 1)
    rows = math.floor(baffle["height"] / d0 - 0.5 + 1e-9) + 1
    return i[0] * d0, (i[-1] + 1) * d0, rows * d0


def baffle_ghosts(baffle, d0, layers):
    """Dummy particles of a bottom-mounted baffle: ``layers`` columns behind each face.

    Behind a thin baffle the two stacks overlap; each is tagged with its face (``side`` -1 or +1) and
    seen only from that side (:func:`solver.operators.pair_quantities`), so every face has a full
    kernel support and the kernel never couples the two sides through the baffle. Each stack reaches
    ``layers`` rows below the floor: the corner block under a face, as at a tank wall. The tank's floor
    dummies under the baffle are left out (:func:`build_particles`); those beside it, under the other
    side's water, belong to that side, so each side sees one complete floor of its own.
    """
    left, right, top = baffle_faces(baffle, d0)
    rows = (np.arange(-layers, round(top / d0)) + 0.5) * d0
    cols_left = left + (np.arange(layers) + 0.5) * d0
    cols_right = right - (np.arange(layers) + 0.5) * d0
    lx, ly = [a.ravel() for a in np.meshgrid(cols_left, rows)]
    rx, ry = [a.ravel() for a in np.meshgrid(cols_right, rows)]
    side = np.concatenate([np.full(lx.size, -1, np.int8), np.full(rx.size, 1, np.int8)])
    return np.concatenate([lx, rx]), np.concatenate([ly, ry]), side, (left, right, top)


def baffle_cut(scene):
    """``(x, top)`` of the baffle's mid-plane, through which the kernel must not reach; NaN without one."""
    baffle = scene["baffle"]
    if baffle is None:
        return np.nan, np.nan
    left, right, top = baffle_faces(baffle, scene["numerics"]["d0"])
    return 0.5 * (left + right), top


def lattice_kernel_sum(d0, h):
    """``sum_j W(r_ij)`` over a complete square lattice: the reference number density ``sigma_0``."""
    from .kernels import w

    m = int(math.ceil(SUPPORT_RADIUS_OVER_H * h / d0)) + 1
    k = np.arange(-m, m + 1) * d0
    gx, gy = np.meshgrid(k, k)
    return float(sum(w(r, h) for r in np.hypot(gx, gy).ravel()))


def wall_face_points(scene, particles):
    """For every wall particle, the nearest point of the wall face it stands behind.

    Tank dummies map to the nearest point of the tank's inner boundary, baffle dummies to their own
    face (below the baffle's top). Used to ask whether a dummy stands behind water or behind air.
    """
    length, height = scene["tank"]["length"], scene["tank"]["height"]
    qx = np.clip(particles.x, 0.0, length)
    qy = np.clip(particles.y, 0.0, height)
    ghost = particles.side != 0
    if ghost.any():
        left, right, top = baffle_faces(scene["baffle"], scene["numerics"]["d0"])
        qx[ghost] = np.where(particles.side[ghost] < 0, left, right)
        qy[ghost] = np.clip(particles.y[ghost], 0.0, top)
    return qx, qy


def face_normals(scene, particles):
    """Unit vector from each wall particle to :func:`wall_face_points` (0 for particles in the water)."""
    qx, qy = wall_face_points(scene, particles)
    return _unit(qx - particles.x, qy - particles.y)


def reflect_normals(scene, particles):
    """The wall normals of ``numerics.wall_velocity = reflect``: :func:`face_normals`, except for a baffle
    dummy in its own half of the baffle (between its face and the mid-plane), which the water above the
    baffle's top sees too (:func:`solver.operators.pair_quantities`). It takes :func:`wall_normals`' normal,
    to the nearer of its face and the top, with the diagonal to the top corner where both are equally
    near (as a tank corner's dummy has), so that water falling onto the top is reflected there too. A
    dummy beyond the mid-plane is seen only by its side's water below the top and keeps its face's normal.
    """
    nx, ny = face_normals(scene, particles)
    ghost = particles.side != 0
    if not ghost.any():
        return nx, ny
    cut_x, top = baffle_cut(scene)
    x, side = particles.x, particles.side
    own_half = ghost & np.where(side < 0, x < cut_x, x > cut_x) & (particles.y < top)
    wx, wy = wall_normals(scene, particles, convex_corners="diagonal")
    return np.where(own_half, wx, nx), np.where(own_half, wy, ny)


def wall_normals(scene, particles, convex_corners="none"):
    """Unit normal of the wall face each wall particle stands behind, pointing into the water.

    ``n = (q - r) / |q - r|`` with ``q`` the nearest point of the water's boundary: for tank dummies
    :func:`wall_face_points` (a dummy in a corner block gets the diagonal to the corner: the tank's
    corners are concave); for a baffle face's dummies the nearer of their face and the part of the
    baffle's top on their side of the mid-plane. A dummy equally near both stands in the baffle's
    convex top corner, where no one direction keeps water out (a particle falling onto the top would
    slide along a diagonal into the corner): it gets ``n = 0``, and the collision falls back to the pair
    line there. 0 for fluid and body particles too. The collision direction of
    ``numerics.collision_normal = wall`` (:func:`solver.operators.collisions`). With ``convex_corners =
    "diagonal"`` such a dummy gets the diagonal to its corner instead (:func:`reflect_normals`).
    """
    nx, ny = face_normals(scene, particles)
    ghost = particles.side != 0
    if ghost.any():
        x, y = particles.x, particles.y
        qx, qy = wall_face_points(scene, particles)
        cut_x, top = baffle_cut(scene)
        left, right, _ = baffle_faces(scene["baffle"], scene["numerics"]["d0"])
        lo = np.where(particles.side < 0, left, cut_x)
        hi = np.where(particles.side < 0, cut_x, right)
        tx, ty = np.clip(x, lo, hi) - x, top - y
        to_face = np.hypot(qx - x, qy - y)
        to_top = np.hypot(tx, ty)
        ux, uy = _unit(tx, ty)
        corner = ghost & np.isclose(to_top, to_face, rtol=0.0, atol=1e-9 * scene["numerics"]["d0"])
        cx, cy = (0.0, 0.0) if convex_corners == "none" else _unit(qx - x, top - y)
        nx = np.where(corner, cx, np.where(ghost & (to_top < to_face), ux, nx))
        ny = np.where(corner, cy, np.where(ghost & (to_top < to_face), uy, ny))
    wall = particles.kind == WALL
    return np.where(wall, nx, 0.0), np.where(wall, ny, 0.0)


def _unit(vx, vy):
    norm = np.hypot(vx, vy)
    norm = np.where(norm > 0.0, norm, np.inf)
    return vx / norm, vy / norm
