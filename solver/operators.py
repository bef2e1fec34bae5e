"""SPH operators on compressed-row neighbour lists (METHOD.md section 2).

Every pair sum runs over ``k in range(ptr[i], ptr[i+1])``, ``j = idx[k]``; per-pair kernel data are
computed once per step by :func:`pair_quantities`. The simulation passes ``ptr`` as an unsigned view
and ``idx`` as ``uint32`` (:mod:`solver.jit`), so the loops index without wraparound checks; int64
arrays give the same results, more slowly. ``V`` is the common particle volume ``d0**2``.
Each loop is over ``i`` only, so the results do not depend on the thread count.
"""
import numba
import numpy as np

from .jit import njit, parallel_njit
from .kernels import SUPPORT_RADIUS_OVER_H, w, w_and_dw_dr
from .particles import BODY, FLUID, WALL


@njit
def hidden_by_baffle(xi, yi, side_i, xj, yj, side_j, cut_x, cut_top):
    """Whether the baffle hides two points from each other (the rule of :func:`pair_quantities`).

    A point is a particle (``side`` its baffle face, 0 for the others) or a probe (side 0). Every
    operator that pairs particles applies it, the collisions and the probes included, so that
    nothing couples the two sides through the baffle.
    """
    if side_i != 0 and side_j != 0:
        return side_i != side_j
    if side_i != 0 or side_j != 0:
        xg, sg, xo, yo = xi, side_i, xj, yj
        if side_i == 0:
            xg, sg, xo, yo = xj, side_j, xi, yi
        if yo >= cut_top:  # above the baffle: each face's own half of the baffle
            return (xg - cut_x) * sg < -1e-12  # hide the half behind the mid-plane
        return (xo - cut_x) * sg < 0.0
    if (xi - cut_x) * (xj - cut_x) < 0.0:
        yc = yi + (yj - yi) * (cut_x - xi) / (xj - xi)
        return yc <= cut_top
    return False


@njit
def _baffle_blocks(i, j, x, y, side, cut_x, cut_top):
    """Whether the baffle hides particles ``i`` and ``j`` from each other."""
    return hidden_by_baffle(x[i], y[i], side[i], x[j], y[j], side[j], cut_x, cut_top)


@parallel_njit
def pair_quantities(ptr, idx, x, y, h, eta2, side, cut_x, cut_top):
    """Kernel value, gradient and Laplacian weight of every neighbour pair.

    Returns ``(wij, gx, gy, lapf)`` with ``grad_i W_ij = (r_ij / r) dW/dr`` and
    ``lapf_ij = (r_ij . grad_i W_ij) / (|r_ij|^2 + eta^2)`` (Lishi et al. / Shao & Lo Laplacian).

    A baffle (``cut_x`` finite) hides its two sides from each other: a pair of ordinary particles
    whose segment crosses the mid-plane ``x = cut_x`` below ``cut_top`` gets zero weight; a baffle
    dummy of ``side[j] = -1`` (left face) or ``+1`` (right face) is seen only by particles on its side
    of the mid-plane below the baffle's top (the tank's floor dummies included) and, above the top,
    only where it lies in its own half of the baffle (the two halves tile the baffle once). Each face
    thus has a full stack of dummy layers, and its own floor under it, however thin the baffle is.
    """
    m = idx.size
    wij = np.empty(m)
    gx = np.empty(m)
    gy = np.empty(m)
    lapf = np.empty(m)
    has_cut = np.isfinite(cut_x)
    for i in numba.prange(x.size):
        for k in range(ptr[i], ptr[i + 1]):
            j = idx[k]
            dx = x[i] - x[j]
            dy = y[i] - y[j]
            r2 = dx * dx + dy * dy
            r = np.sqrt(r2)
            if has_cut and _baffle_blocks(np.int64(i), j, x, y, side, cut_x, cut_top):
                wij[k] = 0.0
                gx[k] = 0.0
                gy[k] = 0.0
                lapf[k] = 0.0
                continue
            wij[k], dwdr = w_and_dw_dr(r, h)
            if r > 0.0:
                gx[k] = dwdr * dx / r
                gy[k] = dwdr * dy / r
                lapf[k] = dwdr * r / (r2 + eta2)
            else:
                gx[k] = 0.0
                gy[k] = 0.0
                lapf[k] = 0.0
    return wij, gx, gy, lapf


@parallel_njit
def kernel_sum(ptr, wij):
    """``sigma_i = sum_j W_ij`` (self included): the number density; ``rho_i = rho0 sigma_i / sigma_0``
    with ``sigma_0`` the sum over a complete lattice (:func:`solver.geometry.lattice_kernel_sum`)."""
    n = ptr.size - 1
    sigma = np.empty(n)
    for i in numba.prange(n):
        s = 0.0
        for k in range(ptr[i], ptr[i + 1]):
            s += wij[k]
        sigma[i] = s
    return sigma


@parallel_njit
def viscous_predictor(ptr, idx, lapf, kind, u, v, volume, nu, dt, body_ax, body_ay, ustar, vstar):
    """Predictor ``u* = u + dt (nu <lap u> + g + f)`` for every particle that is not a wall.

    ``nu <lap u>_i = sum_j 2 V nu lapf_ij (u_i - u_j)`` (Shao & Lo 2003, eq. 9; walls carry zero
    velocity in the tank frame, hence no slip; pairs inside the rigid body are skipped). ``(body_ax, body_ay)`` is gravity plus the inertial
    force of the tank frame. Walls keep ``u* = 0``.
    """
    for i in numba.prange(u.size):
        if kind[i] == WALL:
            ustar[i] = 0.0
            vstar[i] = 0.0
            continue
        lu = 0.0
        lv = 0.0
        for k in range(ptr[i], ptr[i + 1]):
            j = idx[k]
            if kind[i] == BODY and kind[j] == BODY:
                continue
            lu += lapf[k] * (u[i] - u[j])
            lv += lapf[k] * (v[i] - v[j])
        ustar[i] = u[i] + dt * (2.0 * volume * nu * lu + body_ax)
        vstar[i] = v[i] + dt * (2.0 * volume * nu * lv + body_ay)


@parallel_njit
def divergence(ptr, idx, gx, gy, u, v, volume, rho_over_rho0):
    """``<div u>_i = (rho0 / rho_i) V sum_j (u_j - u_i) . grad_i W_ij``; ``rho_over_rho0 = rho_i / rho0``."""
    n = u.size
    div = np.empty(n)
    for i in numba.prange(n):
        s = 0.0
        for k in range(ptr[i], ptr[i + 1]):
            j = idx[k]
            s += (u[j] - u[i]) * gx[k] + (v[j] - v[i]) * gy[k]
        div[i] = volume * s / rho_over_rho0[i]
    return div


@parallel_njit
def particle_shift(ptr, idx, wij, gx, gy, kind, near_surface, u, v, volume, w_d0, coefficient, h, dt, dx, dy, du, dv):
    """Fickian particle shifting (Lind et al. 2012, J. Comput. Phys. 231, 1499-1523, eqs. 18-23) of the
    fluid particles, with their velocities carried along to first order.

    ``dr_i = -D grad C_i``, ``D = A h |u_i| dt`` (``coefficient`` = A), ``grad C_i = V sum_j (1 + 0.2
    (W_ij / W(d0))^4) grad_i W_ij`` (the factor is Lind's tensile-instability term, R = 0.2, n = 4).
    Particles on or next to the free surface (``near_surface``) move only along it: the component of
    ``dr`` along the surface normal ``sum_j grad_i W_ij`` (without the tensile term, which is what
    leaves ``dr`` a tangential part) is removed. Velocities get ``du_i = dr_i . grad u_i`` with
    ``grad u_i = V sum_j (u_j - u_i) grad_i W_ij`` (Lind's eq. 23). Walls and bodies do not shift.
    """
    for i in numba.prange(kind.size):
        dx[i] = 0.0
        dy[i] = 0.0
        du[i] = 0.0
        dv[i] = 0.0
        if kind[i] != FLUID:
            continue
        cx = 0.0
        cy = 0.0
        nx = 0.0
        ny = 0.0
        uxx = 0.0
        uxy = 0.0
        vxx = 0.0
        vxy = 0.0
        for k in range(ptr[i], ptr[i + 1]):
            j = idx[k]
            if j == i:
                continue
            q = wij[k] / w_d0
            f = 1.0 + 0.2 * q * q * q * q
            cx += f * gx[k]
            cy += f * gy[k]
            nx += gx[k]
            ny += gy[k]
            uxx += (u[j] - u[i]) * gx[k]
            uxy += (u[j] - u[i]) * gy[k]
            vxx += (v[j] - v[i]) * gx[k]
            vxy += (v[j] - v[i]) * gy[k]
        diffusion = coefficient * h * np.sqrt(u[i] * u[i] + v[i] * v[i]) * dt
        sx = -diffusion * volume * cx
        sy = -diffusion * volume * cy
        if near_surface[i]:
            norm2 = nx * nx + ny * ny
            if norm2 > 0.0:
                along = (sx * nx + sy * ny) / norm2
                sx -= along * nx
                sy -= along * ny
        dx[i] = sx
        dy[i] = sy
        du[i] = volume * (sx * uxx + sy * uxy)
        dv[i] = volume * (sx * vxx + sy * vxy)


@parallel_njit
def pressure_acceleration(ptr, idx, gx, gy, x, y, kind, p, volume, material_density, symmetric, corrected, min_det,
                          ax, ay):
    """Pressure acceleration of every non-wall particle.

    plain:
        ``a_i = -(V / rho_mat_i) sum_j p_j grad_i W_ij``,
    symmetric (momentum conserving, equal volumes):
        ``a_i = -(V / rho_mat_i) sum_j (p_i + p_j) grad_i W_ij``,
    and for the particles flagged ``corrected`` the renormalised difference form (Randles & Libersky
    1996; Bonet & Lok 1999), exact for a linear pressure also where the free surface cuts the support:
        ``a_i = -(1 / rho_mat_i) M_i^-1 V sum_j (p_j - p_i) grad_i W_ij``,
        ``M_i = V sum_j grad_i W_ij (x_j - x_i)^T`` (the identity in a full support, about I/2 on a flat
        surface); where ``det M_i < min_det`` (a splash with few neighbours) the plain form is kept.
    ``rho_mat`` is rho0 for fluid and rho_s for body particles, so a body feels ``-(1/rho_s) grad p``.
    Pairs inside the body are kept: the body's own pressure (solved with the fluid's) closes the surface
    integral of the pressure on it; without them a body would feel half its buoyancy.
    """
    for i in numba.prange(p.size):
        if kind[i] == WALL:
            ax[i] = 0.0
            ay[i] = 0.0
            continue
        sx = 0.0
        sy = 0.0
        if corrected[i]:
            dsx = 0.0
            dsy = 0.0
            mxx = 0.0
            mxy = 0.0
            myx = 0.0
            myy = 0.0
            for k in range(ptr[i], ptr[i + 1]):
                j = idx[k]
                sx += p[j] * gx[k]
                sy += p[j] * gy[k]
                dsx += (p[j] - p[i]) * gx[k]
                dsy += (p[j] - p[i]) * gy[k]
                dx = x[j] - x[i]
                dy = y[j] - y[i]
                mxx += gx[k] * dx
                mxy += gx[k] * dy
                myx += gy[k] * dx
                myy += gy[k] * dy
            mxx *= volume
            mxy *= volume
            myx *= volume
            myy *= volume
            det = mxx * myy - mxy * myx
            if det >= min_det:  # solve M grad p = V ds
                sx = (myy * dsx - mxy * dsy) / det
                sy = (mxx * dsy - myx * dsx) / det
        else:
            pi = p[i] if symmetric else 0.0
            for k in range(ptr[i], ptr[i + 1]):
                q = pi + p[idx[k]]
                sx += q * gx[k]
                sy += q * gy[k]
        ax[i] = -volume * sx / material_density[i]
        ay[i] = -volume * sy / material_density[i]


@parallel_njit
def interpolate(qx, qy, x, y, values, include, h, volume, ncx, ncy, box, cell_size, cell_start, cell_particles,
                side, cut_x, cut_top):
    """Shepard-normalised kernel interpolation at query points.

    ``f(q) = sum_j V f_j W(q - r_j) / sum_j V W(q - r_j)`` over particles with ``include[j]`` that the
    baffle does not hide from ``q`` (:func:`hidden_by_baffle`; ``cut_x`` NaN without a baffle); returns
    ``(f, completeness)`` where ``completeness = sum_j V W`` is 1 for a full kernel support.
    """
    nq = qx.size
    f = np.zeros(nq)
    completeness = np.zeros(nq)
    radius = SUPPORT_RADIUS_OVER_H * h
    has_cut = np.isfinite(cut_x)
    for a in numba.prange(nq):
        cx = min(max(int((qx[a] - box[0]) / cell_size), 0), ncx - 1)
        cy = min(max(int((qy[a] - box[2]) / cell_size), 0), ncy - 1)
        s = 0.0
        sw = 0.0
        for jy in range(max(cy - 1, 0), min(cy + 2, ncy)):
            for jx in range(max(cx - 1, 0), min(cx + 2, ncx)):
                c = jx + ncx * jy
                for t in range(cell_start[c], cell_start[c + 1]):
                    j = cell_particles[t]
                    if not include[j]:
                        continue
                    if has_cut and hidden_by_baffle(qx[a], qy[a], 0, x[j], y[j], side[j], cut_x, cut_top):
                        continue
                    r = np.sqrt((qx[a] - x[j]) ** 2 + (qy[a] - y[j]) ** 2)
                    if r < radius:
                        wq = w(r, h)
                        s += values[j] * wq
                        sw += wq
        completeness[a] = volume * sw
        f[a] = s / sw if sw > 0.0 else 0.0
    return f, completeness


@parallel_njit
def reflect_wall_velocity(ptr, idx, wij, kind, nx, ny, u, v, wall_u, wall_v):
    """Velocity of each dummy for the divergence: the kernel average ``u~ = sum_j u_j W_dj / sum_j W_dj``
    of its fluid and body neighbours, reflected in the wall face, ``u_d = u~ - 2 (u~ . n) n`` (``n`` the
    face's unit normal; tank frame). Other particles keep their own velocity.

    The water's normal velocity then reverses across the face (its tangential velocity, which does not
    enter the flux, is left alone), so the face carries zero normal velocity as in Adami, Hu & Adams
    2012 (doi:10.1016/j.jcp.2012.05.005, eq. 22-23). With the dummies at rest instead, a velocity jump
    at the face is split by the kernel between the water and the dummies, and the water's divergence
    sees only half of the wall's flux.
    """
    for i in numba.prange(u.size):
        if kind[i] != WALL:
            wall_u[i] = u[i]
            wall_v[i] = v[i]
            continue
        su = 0.0
        sv = 0.0
        sw = 0.0
        for k in range(ptr[i], ptr[i + 1]):
            j = idx[k]
            if kind[j] != WALL:
                su += wij[k] * u[j]
                sv += wij[k] * v[j]
                sw += wij[k]
        if sw > 0.0:
            su /= sw
            sv /= sw
        un = su * nx[i] + sv * ny[i]
        wall_u[i] = su - 2.0 * un * nx[i]
        wall_v[i] = sv - 2.0 * un * ny[i]


@parallel_njit
def touches_mobile(ptr, idx, kind):
    """True for particles with at least one fluid or body neighbour."""
    n = kind.size
    out = np.zeros(n, np.bool_)
    for i in numba.prange(n):
        for k in range(ptr[i], ptr[i + 1]):
            if kind[idx[k]] != WALL:
                out[i] = True
                break
    return out


@njit
def _contact_normal(i, j, x, y, d2):
    """``(n_x, n_y, True)``, the unit vector from ``j`` to ``i``, when the pair is closer than ``sqrt(d2)``
    (and apart); ``(0, 0, False)`` otherwise."""
    dx = x[i] - x[j]
    dy = y[i] - y[j]
    r2 = dx * dx + dy * dy
    if r2 >= d2 or r2 == 0.0:
        return 0.0, 0.0, False
    r = np.sqrt(r2)
    return dx / r, dy / r, True


@njit
def _near_wall(i, j, kind, x, y, d2):
    """Whether ``j`` is a wall particle closer than ``sqrt(d2)`` to ``i``: the cheap part of
    :func:`_wall_contact`, tested first in the pair loops. Small enough for LLVM to inline, where the full
    test (with the baffle's) is a call per pair: 25 times the cost of the loop without it (a shallow
    tank of 8,700 particles at d0 = 0.0025: 9.7 ms against 0.4 ms a sweep, measured)."""
    if kind[j] != WALL:
        return False
    dx = x[i] - x[j]
    dy = y[i] - y[j]
    r2 = dx * dx + dy * dy
    return r2 < d2 and r2 > 0.0


@njit
def _wall_contact(i, j, kind, side, x, y, d2, cut_x, cut_top, wall_nx, wall_ny):
    """``(n_x, n_y, True)`` when ``j`` is a wall particle closer than ``sqrt(d2)`` to ``i`` that the baffle
    does not hide from it (``cut_x`` NaN without a baffle); ``(0, 0, False)`` otherwise.

    ``n`` is the unit vector from ``j`` to ``i`` (``numerics.collision_normal = pair``) or, when
    ``wall_nx`` is not empty (``wall``), ``j``'s face normal ``(wall_nx[j], wall_ny[j])`` where that is
    not zero (a convex corner has none: the pair line)."""
    if kind[j] != WALL:
        return 0.0, 0.0, False
    if np.isfinite(cut_x) and _baffle_blocks(np.int64(i), j, x, y, side, cut_x, cut_top):
        return 0.0, 0.0, False
    nx, ny, close = _contact_normal(i, j, x, y, d2)
    if close and wall_nx.size and (wall_nx[j] != 0.0 or wall_ny[j] != 0.0):
        return wall_nx[j], wall_ny[j], True
    return nx, ny, close


@njit
def collisions(ptr, idx, kind, side, x, y, u, v, distance, restitution, cut_x, cut_top, wall_nx, wall_ny,
               max_sweeps=16):
    """Koshizuka's collision model (Koshizuka & Oka 1996; Lee et al. 2011) against the walls.

    A fluid particle ``i`` closer than ``distance`` to a wall particle ``j`` and approaching it
    loses the approaching normal velocity, ``u_i -= (1 + e) (u_ij . n) n`` with ``n = r_ij / |r_ij|``
    (walls do not move), or with ``n`` the normal of ``j``'s wall face when ``wall_nx, wall_ny`` are
    given (:func:`solver.geometry.wall_normals`; empty arrays: the pair line). On the pair line a
    particle sliding along a wall, in contact with the dummy ahead of it, loses tangential velocity
    too; the face normal leaves it. Free-surface particles carry p = 0 and so feel no pressure from a wall:
    without this they would pass through. Dummies the baffle hides from ``i`` (the other face's
    stack, which lies in the water beside a thin baffle) are not walls to it. Fluid against a body:
    :func:`body_collisions`; a body against the walls: :func:`body_wall_collisions`.

    A particle touching several dummies (in a corner, or in the gap between two dummy columns) has its
    contacts resolved together: after the first sweep (with restitution) further sweeps remove, with
    e = 0, any approach that a later contact's correction brought back to an earlier one, until no
    contact approaches (Gauss-Seidel projection onto the cone ``u . n_k >= 0``); after ``max_sweeps``
    a particle whose last sweep still corrected a contact is stopped. One sweep alone let a particle
    pressed into a corner slide between the dummy columns through the floor. Serial, hence
    deterministic. Returns the number of corrections.
    """
    d2 = distance * distance
    hits = 0
    for i in range(kind.size):
        if kind[i] != FLUID:
            continue
        approaching = False
        for sweep in range(max_sweeps):
            e = restitution if sweep == 0 else 0.0
            approaching = False
            for k in range(ptr[i], ptr[i + 1]):
                if not _near_wall(i, idx[k], kind, x, y, d2):
                    continue
                nx, ny, close = _wall_contact(i, idx[k], kind, side, x, y, d2, cut_x, cut_top, wall_nx, wall_ny)
                if not close:
                    continue
                vn = u[i] * nx + v[i] * ny
                if vn >= 0.0:
                    continue
                u[i] -= (1.0 + e) * vn * nx
                v[i] -= (1.0 + e) * vn * ny
                hits += 1
                approaching = True
            if not approaching:
                break
        if approaching:
            u[i] = 0.0
            v[i] = 0.0
    return hits


@njit
def body_collisions(ptr, idx, kind, side, mass, x, y, u, v, distance, restitution, rigid, cut_x, cut_top, wall_nx,
                    wall_ny, caught_as_wall, max_sweeps=16):
    """The collision model between fluid particles and a rigid body, after the body's projection.

    ``rigid = [c_x, c_y, T_x, T_y, omega, M, I]``: centre, velocity, angular velocity, mass and moment
    of inertia. A body particle ``j`` moves with ``u_j = T + omega e_z x q_j``, ``q_j = r_j - c``. A
    fluid particle ``i`` closer than ``distance`` to ``j`` and approaching it, ``v_n = (u_i - u_j) . n
    < 0`` with ``n = r_ij / |r_ij|``, exchanges with the body the impulse of a rigid contact,

    .. math::
        J = -(1 + e) v_n \\Big/ \\left(\\frac{1}{m_i} + \\frac{1}{M} + \\frac{(q_j \\times n)^2}{I}\\right),
        \\quad u_i \\mathrel{+}= \\frac{J}{m_i} n, \\quad T \\mathrel{-}= \\frac{J}{M} n, \\quad
        \\omega \\mathrel{-}= \\frac{J (q_j \\times n)}{I},

    which conserves linear and angular momentum and keeps the body rigid (Baraff 1989 for the impulse).
    Judged against the rigid velocities, not the particle velocities before the projection: a water
    particle resting on a turning body otherwise creeps into it by a few thousandths of d0 per step
    (scene C, beta 1.0, d0 = 0.005 diverged so at 1.41 s).

    With ``caught_as_wall`` (``numerics.caught_particle = wall``, the default), a fluid particle the body pushes
    towards a wall it touches (a wall contact of :func:`collisions` with normal ``n_w``, ``n . n_w < 0``)
    is caught: it cannot give way, so it acts as part of the wall. The body takes the impulse of a
    contact with an immovable point, ``J = -(1 + e) v_n / (1/M + (q_j x n)^2 / I)``, and the particle
    keeps its velocity (the wall collisions have left it not approaching the wall, and free to leave
    along the gap). Further sweeps with e = 0 resolve the caught contacts again until none approaches
    (another particle's impulse may have turned the body back onto one). Without it (``free``) the
    particle takes its share of the impulse, towards the wall, and a body pressed against a wall can
    push it through (scene C, 0.52 m tank, beta 1.0, d0 = 0.005, at 7.15 s).

    Updates ``rigid`` in place, not ``u, v`` of the body particles; serial, hence deterministic.
    Returns the number of collisions and the number of caught-particle corrections.
    """
    d2 = distance * distance
    cx, cy, inv_mass, inv_inertia = rigid[0], rigid[1], 1.0 / rigid[5], 1.0 / rigid[6]
    hits = 0
    caught_hits = 0
    for sweep in range(max_sweeps):
        e = restitution if sweep == 0 else 0.0
        caught_approaching = False
        for i in range(kind.size):
            if kind[i] != FLUID:
                continue
            for k in range(ptr[i], ptr[i + 1]):
                j = idx[k]
                if kind[j] != BODY:
                    continue
                nx, ny, close = _contact_normal(i, j, x, y, d2)
                if not close:
                    continue
                qx = x[j] - cx
                qy = y[j] - cy
                uj = rigid[2] - rigid[4] * qy
                vj = rigid[3] + rigid[4] * qx
                vn = (u[i] - uj) * nx + (v[i] - vj) * ny
                if vn >= 0.0:
                    continue  # before the wall test below, which walks i's neighbours
                caught = caught_as_wall and _pushed_onto_wall(i, nx, ny, ptr, idx, kind, side, x, y, d2, cut_x,
                                                              cut_top, wall_nx, wall_ny)
                if sweep > 0 and not caught:
                    continue
                q_cross_n = qx * ny - qy * nx
                inv_mass_i = 0.0 if caught else 1.0 / mass[i]  # a caught particle is immovable
                impulse = -(1.0 + e) * vn / (inv_mass_i + inv_mass + q_cross_n * q_cross_n * inv_inertia)
                if caught:
                    caught_hits += 1
                    caught_approaching = True
                else:
                    u[i] += impulse / mass[i] * nx
                    v[i] += impulse / mass[i] * ny
                rigid[2] -= impulse * inv_mass * nx
                rigid[3] -= impulse * inv_mass * ny
                rigid[4] -= impulse * q_cross_n * inv_inertia
                hits += 1
        if not caught_approaching:
            break
    return hits, caught_hits


@njit
def _pushed_onto_wall(i, nx, ny, ptr, idx, kind, side, x, y, d2, cut_x, cut_top, wall_nx, wall_ny):
    """Whether fluid particle ``i`` touches a wall particle (as :func:`collisions` sees it) whose contact
    normal ``n_w`` opposes ``n``, the direction a body contact pushes it: ``n . n_w < 0``."""
    for k in range(ptr[i], ptr[i + 1]):
        if not _near_wall(i, idx[k], kind, x, y, d2):
            continue
        wx, wy, close = _wall_contact(i, idx[k], kind, side, x, y, d2, cut_x, cut_top, wall_nx, wall_ny)
        if close and nx * wx + ny * wy < 0.0:
            return True
    return False


@njit
def body_wall_collisions(ptr, idx, kind, side, x, y, distance, restitution, rigid, cut_x, cut_top, wall_nx, wall_ny,
                         max_sweeps=16):
    """The collision model between a rigid body and the walls, after the body's projection.

    A body particle ``j`` (rigid velocity ``u_j = T + omega e_z x q_j``, ``q_j = r_j - c``; ``rigid`` as in
    :func:`body_collisions`) closer than ``distance`` to a wall particle ``w`` and approaching it,
    ``v_n = u_j . n < 0`` with ``n = r_jw / |r_jw|`` (or ``w``'s face normal, as in :func:`collisions`), takes the impulse of a rigid contact with an
    immovable wall,

    .. math::
        J = -(1 + e) v_n \\Big/ \\left(\\frac{1}{M} + \\frac{(q_j \\times n)^2}{I}\\right), \\quad
        T \\mathrel{+}= \\frac{J}{M} n, \\quad \\omega \\mathrel{+}= \\frac{J (q_j \\times n)}{I},

    which leaves that contact separating at ``-e v_n``. Applied particle by particle before the
    projection, as for water, the bounce of the particles touching the wall was averaged with the
    rest of the body: a block falling flat on the floor kept 60 % of its approach. The contacts are
    resolved together, as in :func:`collisions`: a first sweep with restitution, then sweeps with
    e = 0 (sequential impulses) until no contact approaches; after ``max_sweeps`` a body whose last
    sweep still corrected a contact is stopped. Serial, deterministic; updates ``rigid`` in place;
    returns the number of corrections.
    """
    d2 = distance * distance
    cx, cy, inv_mass, inv_inertia = rigid[0], rigid[1], 1.0 / rigid[5], 1.0 / rigid[6]
    hits = 0
    approaching = False
    for sweep in range(max_sweeps):
        e = restitution if sweep == 0 else 0.0
        approaching = False
        for j in range(kind.size):
            if kind[j] != BODY:
                continue
            for k in range(ptr[j], ptr[j + 1]):
                if not _near_wall(j, idx[k], kind, x, y, d2):
                    continue
                nx, ny, close = _wall_contact(j, idx[k], kind, side, x, y, d2, cut_x, cut_top, wall_nx, wall_ny)
                if not close:
                    continue
                qx = x[j] - cx
                qy = y[j] - cy
                vn = (rigid[2] - rigid[4] * qy) * nx + (rigid[3] + rigid[4] * qx) * ny
                if vn >= 0.0:
                    continue
                q_cross_n = qx * ny - qy * nx
                impulse = -(1.0 + e) * vn / (inv_mass + q_cross_n * q_cross_n * inv_inertia)
                rigid[2] += impulse * inv_mass * nx
                rigid[3] += impulse * inv_mass * ny
                rigid[4] += impulse * q_cross_n * inv_inertia
                hits += 1
                approaching = True
        if not approaching:
            break
    if approaching:
        rigid[2] = 0.0
        rigid[3] = 0.0
        rigid[4] = 0.0
    return hits
