"""Time stepping of the stabilised ISPH scheme (METHOD.md section 1).

One step ``n -> n+1``:

1. neighbours and summation density ``rho_i = rho0 sigma_i / sigma_0`` at ``r^n``
   (``sigma_0``: the kernel sum of a complete lattice), free-surface flags
   ``rho_i < numerics.free_surface_threshold rho0``;
2. predictor ``u* = u^n + dt (nu <lap u> + g - X''(t) e_x)`` (tank frame, ``t`` at mid-step);
3. pressure Poisson equation with density-invariance relaxation (:mod:`solver.ppe`), solved by the
   configured linear solver warm-started from ``p^n``;
4. corrector ``u^{n+1} = u* - (dt / rho) <grad p^{n+1}>``; wall collisions
   (:func:`solver.operators.collisions`); rigid-body projection of body particles, then fluid-body
   collisions against the rigid motion (:func:`solver.operators.body_collisions`);
5. positions ``r^{n+1} = r^n + dt u^{n+1}`` (rigid motion for the body).

The time step is ``dt = min(C h / u_max, dt_max, F sqrt(h / g_max), V h^2 / nu)``, with
``g_max = sqrt(g^2 + max |X''|^2)`` the largest body force over the whole excitation (a constant bound,
not the current ``|g_eff|``), shortened evenly so that every output time is hit exactly.
"""
import math
import time as wallclock

import numpy as np

from . import ppe
from .excitation import Excitation
from .geometry import (baffle_cut, baffle_faces, build_particles, dummy_layers, lattice_kernel_sum, smoothing_length,
                       reflect_normals, wall_face_points, wall_normals)
from .jit import ordered_dot, unsigned
from .kernels import SUPPORT_RADIUS_OVER_H, w
from .linsolve import make_solver
from .neighbours import bin_particles, find_neighbours
from .operators import (body_collisions, body_wall_collisions, collisions, divergence, interpolate, kernel_sum, pair_quantities,
                        particle_shift, pressure_acceleration, reflect_wall_velocity, touches_mobile, viscous_predictor)
from .particles import BODY, FLUID, WALL
from .probes import Probes
from .rigid import RigidBody


class Diverged(RuntimeError):
    """The run cannot go on; the message says why."""


STEP_DIAGNOSTICS = {
    "dt": ("s", "time step"),
    "pcg_iterations": ("1", "linear solver iterations"),
    "pcg_residual": ("1", "final relative residual of the pressure solve"),
    "n_free_surface": ("1", "number of free-surface fluid particles"),
    "n_collisions": ("1", "particle-wall, fluid-body and body-wall collisions corrected this step"),
    "density_error_mean": ("1", "mean |rho/rho0 - 1| over interior fluid particles"),
    "density_error_max": ("1", "max |rho/rho0 - 1| over interior fluid particles"),
    "fluid_volume": ("m2", "fluid volume sum_fluid V / max(rho_i / rho0, 1)"),
    "max_speed": ("m s-1", "largest fluid or body particle speed in the tank frame"),
    "kinetic_energy": ("J m-1", "fluid kinetic energy in the tank frame"),
    "mechanical_energy": ("J m-1", "kinetic plus potential energy of fluid and body in the tank frame"),
    "tank_work": ("J m-1", "work done on fluid and body by the tank's inertial force since t = 0"),
    "energy_gain": ("J m-1", "mechanical energy minus its start value minus the tank's work (<= 0 without numerical gain)"),
    "max_divergence": ("s-1", "max |div u^{n+1}| over interior fluid particles"),
}


class Simulation:
    """A scene's particles and state; :meth:`step` advances it (:func:`solver.run` runs it to the end time)."""

    def __init__(self, scene):
        self.scene = scene
        num = scene["numerics"]
        self.d0 = num["d0"]
        self.h = smoothing_length(scene)
        self.radius = SUPPORT_RADIUS_OVER_H * self.h
        self.volume = self.d0**2
        self.eta2 = num["eta2_over_h2"] * self.h**2
        self.rho0 = scene["fluid"]["rho0"]
        self.nu = scene["fluid"]["nu"]
        self.gravity = scene["gravity"]
        self.sigma0 = lattice_kernel_sum(self.d0, self.h)
        self.excitation = Excitation(scene["excitation"])
        self.solver = make_solver(num["linear_solver"], num["pcg_tolerance"], num["pcg_max_iterations"],
                                  num["amg_smoother_blocks"])
        self.particles = build_particles(scene)
        pa = self.particles
        self.fluid = pa.kind == FLUID
        self.wall = pa.kind == WALL
        self.body_mask = pa.kind == BODY
        self.mobile = ~self.wall
        self.material_density = pa.mass / self.volume
        self.ppe_density = None  # the paper: the PPE sees every particle as water
        if self.body_mask.any() and num["ppe_body_density"] == "own":
            self.ppe_density = np.where(self.body_mask, self.material_density / self.rho0, 1.0)
        self.body = RigidBody(pa.x[self.body_mask], pa.y[self.body_mask], pa.mass[self.body_mask]) \
            if self.body_mask.any() else None
        self.cut = baffle_cut(scene)
        self.face_x, self.face_y = wall_face_points(scene, pa)
        self.wall_normal = None  # unit normal of each dummy's face, for numerics.wall_velocity = reflect
        if scene["numerics"]["wall_velocity"] == "reflect":
            self.wall_normal = reflect_normals(scene, pa)
            self._wall_uv = (np.empty(pa.n), np.empty(pa.n))
        self.collision_normals = wall_normals(scene, pa) if num["collision_normal"] == "wall" else (np.empty(0), np.empty(0))
        self.baffle_box = baffle_faces(scene["baffle"], self.d0) if scene["baffle"] is not None else None
        if self.body is not None:  # half sizes of the area the body's particles represent
            self.body_half = (np.ptp(self.body.offset_x) / 2 + self.d0 / 2, np.ptp(self.body.offset_y) / 2 + self.d0 / 2)
        length, height = scene["tank"]["length"], scene["tank"]["height"]
        margin = (dummy_layers(scene) + 1) * self.d0 + self.radius
        self.box = np.array([-margin, length + margin, -margin, height + margin])
        self.inner = (length, height)
        self._wall_sigma = self._dummies_kernel_sum()
        self.probes = Probes(scene, self.h)
        self.wall_rhs = {"neumann": ppe.ZERO, "dirichlet": ppe.SOURCE, "hydrostatic": ppe.HYDROSTATIC}[
            num["wall_pressure"]]
        self.divergence_weight = 1.0 - num["alpha"] if num["divergence_weight"] == "one_minus_alpha" else 1.0
        if scene["excitation"]["water_at_rest_in"] == "lab":
            pa.u[self.mobile] = -self.excitation.velocity(0.0)
            if self.body is not None:
                self.body.project(pa.u[self.body_mask], pa.v[self.body_mask])
        self.t = 0.0
        self.n_steps = 0
        self.tank_work = 0.0
        self.energy0 = self.mechanical_energy()
        self.energy_scale = float(np.sum(pa.mass[self.fluid])) * self.gravity * scene["fluid"]["fill_depth"]
        self.last = {}
        self._ustar = np.zeros(pa.n)
        self._vstar = np.zeros(pa.n)
        self._ax = np.zeros(pa.n)
        self._ay = np.zeros(pa.n)
        self._p_fixed = np.zeros(pa.n)  # Dirichlet pressures; stay 0 unless numerics.free_surface_depth_d0 > 0
        self._uncorrected = np.zeros(pa.n, np.bool_)
        # dx, dy, du, dv of particle shifting; allocated only when it is on
        self._shift_buffers = tuple(np.empty(pa.n) for _ in range(4)) if num["shifting_coefficient"] > 0 else ()
        self.timers = {"neighbours": 0.0, "assembly": 0.0, "solve": 0.0, "rest": 0.0}

    def mechanical_energy(self):
        pa, m = self.particles, self.mobile
        return float(np.sum(pa.mass[m] * (0.5 * (pa.u[m] ** 2 + pa.v[m] ** 2) + self.gravity * pa.y[m])))

    # ------------------------------------------------------------------ one step
    def body_force(self, t):
        """Gravity plus the inertial force of the tank frame, ``(-X''(t), -g)``."""
        return np.array([-self.excitation.acceleration(t), -self.gravity])

    def time_step(self, t_target):
        num = self.scene["numerics"]
        pa = self.particles
        speed = np.sqrt(pa.u[self.mobile] ** 2 + pa.v[self.mobile] ** 2)
        umax = float(speed.max()) if speed.size else 0.0
        g_max = math.hypot(self.gravity, self.excitation.max_acceleration)
        dt = num["dt_max"]
        if umax > 0:
            dt = min(dt, num["cfl"] * self.h / umax)
        if g_max > 0:
            dt = min(dt, num["force_number"] * math.sqrt(self.h / g_max))
        if self.nu > 0:
            dt = min(dt, num["viscous_number"] * self.h**2 / self.nu)
        if dt < num["dt_min"]:
            raise Diverged(f"time step {dt:.3g} s below numerics.dt_min = {num['dt_min']} s "
                           f"(largest particle speed {umax:.3g} m/s)")
        remaining = t_target - self.t
        return remaining / max(1, math.ceil(remaining / dt - 1e-9))

    def _check_finite(self):
        pa = self.particles
        for name in ("x", "y", "u", "v", "p"):
            bad = ~np.isfinite(getattr(pa, name))
            if bad.any():
                raise Diverged(f"NaN or Inf in particle {name} ({int(bad.sum())} particles, first {int(np.argmax(bad))})")

    def _check_state(self):
        pa = self.particles
        self._check_finite()
        length, height = self.inner
        tol = 0.5 * self.d0
        out = self.mobile & ((pa.x < -tol) | (pa.x > length + tol) | (pa.y < -tol) | (pa.y > height + tol))
        if out.any():
            i = int(np.flatnonzero(out)[0])
            raise Diverged(f"{int(out.sum())} particles crossed the tank walls (particle {i} at "
                           f"x = {pa.x[i]:.4f}, y = {pa.y[i]:.4f} m)")
        if self.baffle_box is not None:
            left, right, top = self.baffle_box
            inside = self.fluid & (pa.x > left + tol) & (pa.x < right - tol) & (pa.y < top - tol)
            if inside.any():
                i = int(np.flatnonzero(inside)[0])
                raise Diverged(f"{int(inside.sum())} particles went into the baffle (particle {i} at "
                               f"x = {pa.x[i]:.4f}, y = {pa.y[i]:.4f} m)")
        if self.body is not None:
            c, s = np.cos(self.body.angle), np.sin(self.body.angle)
            dx, dy = pa.x[self.fluid] - self.body.center[0], pa.y[self.fluid] - self.body.center[1]
            half_w, half_h = self.body_half
            inside = (np.abs(c * dx + s * dy) < half_w - tol) & (np.abs(-s * dx + c * dy) < half_h - tol)
            if inside.any():
                i = int(np.flatnonzero(self.fluid)[np.flatnonzero(inside)[0]])
                raise Diverged(f"{int(inside.sum())} particles went into the body (particle {i} at "
                               f"x = {pa.x[i]:.4f}, y = {pa.y[i]:.4f} m)")

    def _divergence(self, ptr, idx, wij, gx, gy, u, v, ratio):
        """``<div u>`` of every particle, the dummies moving as ``numerics.wall_velocity`` says."""
        if self.wall_normal is not None:  # reflect
            reflect_wall_velocity(ptr, idx, wij, self.particles.kind, *self.wall_normal, u, v, *self._wall_uv)
            u, v = self._wall_uv
        return divergence(ptr, idx, gx, gy, u, v, self.volume, ratio)

    def step(self, t_target):
        """Advance one time step, no further than ``t_target``; returns the step's diagnostics."""
        pa = self.particles
        num = self.scene["numerics"]
        clock = wallclock.perf_counter()
        self._check_finite()
        ptr, idx = self.neighbours()
        wij, gx, gy, lapf = pair_quantities(ptr, idx, pa.x, pa.y, self.h, self.eta2, pa.side, *self.cut)
        clock = self._tick("neighbours", clock)

        ratio = self.number_density(ptr, wij) / self.sigma0
        dt = self.time_step(t_target)
        g_eff = self.body_force(self.t + 0.5 * dt)
        viscous_predictor(ptr, idx, lapf, pa.kind, pa.u, pa.v, self.volume, self.nu, dt,
                          g_eff[0], g_eff[1], self._ustar, self._vstar)

        surface = ratio < num["free_surface_threshold"]
        role, rhs_type = self.pressure_roles(ptr, idx, surface)
        div = self._divergence(ptr, idx, wij, gx, gy, self._ustar, self._vstar, ratio)
        compression = np.maximum(ratio, 1.0) if num["density_source"] == "compression" else ratio
        source = ppe.source_term(div, compression, self.rho0, dt, num["alpha"], self.divergence_weight)
        p_fixed = self.dirichlet_pressure(surface, g_eff)
        rowptr, cols, vals, b, unknowns = ppe.assemble(ptr, idx, lapf, role, rhs_type, source, self.volume,
                                                       pa.x, pa.y, self.rho0, g_eff, self.ppe_density, p_fixed)
        clock = self._tick("assembly", clock)

        result = self.solver.solve(rowptr, cols, vals, b, pa.p[unknowns], **(
            {"unknowns": unknowns, "n_total": pa.n} if self.solver.name == "amg_pcg" else {}))
        clock = self._tick("solve", clock)
        if not result.converged:
            raise Diverged(f"pressure solve ({self.solver.name}) did not converge: relative residual "
                           f"{result.residual:.3g} after {result.iterations} iterations "
                           f"(tolerance {num['pcg_tolerance']})")
        pa.p[:] = p_fixed
        pa.p[unknowns] = result.x

        corrected = surface & self.fluid if num["free_surface_gradient"] == "corrected" else self._uncorrected
        pressure_acceleration(ptr, idx, gx, gy, pa.x, pa.y, pa.kind, pa.p, self.volume, self.material_density,
                              num["pressure_gradient"] == "symmetric", corrected, num["surface_gradient_min_det"],
                              self._ax, self._ay)
        pa.u[:] = np.where(self.mobile, self._ustar + dt * self._ax, 0.0)
        pa.v[:] = np.where(self.mobile, self._vstar + dt * self._ay, 0.0)
        n_collisions = 0
        contact = num["collision_distance"] * self.d0
        if contact > 0:
            n_collisions = collisions(ptr, idx, pa.kind, pa.side, pa.x, pa.y, pa.u, pa.v, contact,
                                      num["collision_restitution"], *self.cut, *self.collision_normals)
        if self.body is not None:
            self.body.project(pa.u[self.body_mask], pa.v[self.body_mask])
            if contact > 0:
                state = self.body.contact_state()
                hits, caught = body_collisions(ptr, idx, pa.kind, pa.side, pa.mass, pa.x, pa.y, pa.u, pa.v, contact,
                                               num["collision_restitution"], state, *self.cut, *self.collision_normals,
                                               num["caught_particle"] == "wall")
                n_collisions += hits
                self.body.caught_contacts += caught
                n_collisions += body_wall_collisions(ptr, idx, pa.kind, pa.side, pa.x, pa.y, contact,
                                                     num["collision_restitution"], state, *self.cut,
                                                     *self.collision_normals)
                self.body.set_velocity(state)
            pa.u[self.body_mask], pa.v[self.body_mask] = self.body.particle_velocities()
        interior = self.fluid & ~surface
        div_new = self._divergence(ptr, idx, wij, gx, gy, pa.u, pa.v, ratio)
        self.tank_work += dt * g_eff[0] * ordered_dot(pa.mass[self.mobile], pa.u[self.mobile])
        pa.x[self.fluid] += dt * pa.u[self.fluid]
        pa.y[self.fluid] += dt * pa.v[self.fluid]
        if num["shifting_coefficient"] > 0:
            self._shift(ptr, idx, wij, gx, gy, surface & self.fluid, dt)
        if self.body is not None:
            pa.x[self.body_mask], pa.y[self.body_mask] = self.body.move(dt)
        self.t = self.t + dt if abs(t_target - self.t - dt) > 1e-12 * max(1.0, t_target) else t_target
        self.n_steps += 1

        err = np.abs(ratio[interior] - 1.0)
        fluid_mass = pa.mass[self.fluid]
        self.last = {
            "dt": dt,
            "pcg_iterations": result.iterations,
            "pcg_residual": result.residual,
            "n_free_surface": int(np.count_nonzero(surface & self.fluid)),
            "n_collisions": int(n_collisions),
            "density_error_mean": float(err.mean()) if err.size else 0.0,
            "density_error_max": float(err.max()) if err.size else 0.0,
            "fluid_volume": float(np.sum(self.volume / np.maximum(ratio[self.fluid], 1.0))),
            "max_speed": float(np.sqrt(np.max(pa.u[self.mobile] ** 2 + pa.v[self.mobile] ** 2))),
            "mechanical_energy": self.mechanical_energy(),
            "tank_work": self.tank_work,
            "kinetic_energy": float(0.5 * np.sum(fluid_mass * (pa.u[self.fluid] ** 2 + pa.v[self.fluid] ** 2))),
            "max_divergence": float(np.abs(div_new[interior]).max()) if interior.any() else 0.0,
        }
        self.last["energy_gain"] = self.last["mechanical_energy"] - self.energy0 - self.tank_work
        self._check_state()
        if self.last["energy_gain"] > num["max_energy_gain"] * self.energy_scale:
            raise Diverged(f"mechanical energy grew by {self.last['energy_gain']:.3g} J/m more than the tank's work, "
                           f"above numerics.max_energy_gain = {num['max_energy_gain']} x M g d")
        if self.last["density_error_max"] > num["max_density_error"]:
            raise Diverged(f"density error {self.last['density_error_max']:.3g} above numerics.max_density_error "
                           f"= {num['max_density_error']}")
        self._tick("rest", clock)
        return self.last

    def _shift(self, ptr, idx, wij, gx, gy, surface, dt):
        """Particle shifting (``numerics.shifting_coefficient``) from this step's pair quantities (of the
        positions it started from), applied after the move; the free surface and its neighbours shift
        along it only."""
        pa = self.particles
        near_surface = surface.copy()
        near_surface[idx[np.repeat(surface, np.diff(ptr.view(np.int64)))]] = True
        dx, dy, du, dv = self._shift_buffers
        particle_shift(ptr, idx, wij, gx, gy, pa.kind, near_surface, pa.u, pa.v, self.volume, w(self.d0, self.h),
                       self.scene["numerics"]["shifting_coefficient"], self.h, dt, dx, dy, du, dv)
        pa.x += dx
        pa.y += dy
        pa.u += du
        pa.v += dv

    def neighbours(self):
        """The neighbour lists ``(ptr, idx)`` of the current positions, ``ptr`` as the pair kernels
        take it (:func:`solver.jit.unsigned`); a dummy that no water or body particle sees has an empty
        list (:func:`solver.neighbours.find_neighbours`)."""
        pa = self.particles
        ptr, idx = find_neighbours(pa.x, pa.y, self.radius, self.box, self.wall)
        return unsigned(ptr), idx

    def number_density(self, ptr, wij):
        """``sigma_i = sum_j W_ij`` of every particle; a dummy with an empty list (it sees only dummies)
        gets its sum over the dummies, which do not move, so it is computed once, in the same order."""
        sigma = kernel_sum(ptr, wij)
        unlisted = ptr[1:] == ptr[:-1]
        sigma[unlisted] = self._wall_sigma[unlisted]
        return sigma

    def _dummies_kernel_sum(self):
        """``sum_j W_ij`` over the dummies ``j`` of each dummy ``i`` (0 for the other particles)."""
        pa = self.particles
        wall = np.flatnonzero(self.wall)
        sigma = np.zeros(pa.n)
        if wall.size:
            x, y = pa.x[wall], pa.y[wall]
            ptr, idx = find_neighbours(x, y, self.radius, self.box)
            wij = pair_quantities(unsigned(ptr), idx, x, y, self.h, self.eta2, pa.side[wall], *self.cut)[0]
            sigma[wall] = kernel_sum(unsigned(ptr), wij)
        return sigma

    def summation_density(self):
        """``rho0 sigma_i / sigma_0`` at the particles' current positions (kg m-3). A step's own density
        is that of the positions it starts from; this is the one after its move, for snapshots."""
        pa = self.particles
        ptr, idx = self.neighbours()
        wij = pair_quantities(ptr, idx, pa.x, pa.y, self.h, self.eta2, pa.side, *self.cut)[0]
        return self.rho0 * self.number_density(ptr, wij) / self.sigma0

    def pressure_roles(self, ptr, idx, surface):
        """Each particle's role in the PPE and its right-hand side type (:mod:`solver.ppe`).

        Free-surface fluid and body particles are Dirichlet (their pressure: :meth:`dirichlet_pressure`).
        C1 and the hydrostatic condition: every dummy a fluid or body particle sees is an unknown. C2:
        the free-surface test holds for dummies too, so the kernel-deficient outer layers, which no water
        sees but the inner layers do, enter their equations as p = 0, and the other dummies take the
        fluid's right-hand side.
        Dummies left over (no water sees them, and for C2 not deficient) are out of the equation.
        """
        pa = self.particles
        num = self.scene["numerics"]
        role = np.where(surface, ppe.DIRICHLET, ppe.UNKNOWN).astype(np.int8)
        rhs_type = np.full(pa.n, ppe.SOURCE, np.int8)
        if self.wall.any():
            active_wall = self.wall & touches_mobile(ptr, idx, pa.kind)
            idle = self.wall & ~active_wall
            if self.wall_rhs == ppe.SOURCE:  # C2
                idle &= ~surface
            else:  # C1 and hydrostatic: every active dummy is an unknown
                role[self.wall] = ppe.UNKNOWN
                if num["dry_wall_threshold"] > 0:
                    role[self.dry_walls(active_wall, num["dry_wall_threshold"])] = ppe.DIRICHLET
            role[idle] = ppe.EXCLUDED
            rhs_type[self.wall] = self.wall_rhs
        return role, rhs_type

    def dirichlet_pressure(self, surface, g_eff):
        """The pressure of every Dirichlet particle: 0 (the paper), or on the free surface's fluid and body
        particles ``rho0 |g_eff| delta d0`` with ``delta = numerics.free_surface_depth_d0``.

        A surface particle sits inside the water: a row of particles d0 apart fills the water to d0 / 2
        beyond its centres, so in still water the surface row's hydrostatic pressure is rho0 g d0 / 2, not
        0 (delta = 0.5; beyond the paper). C2's wall layers and dry dummies stay at 0.
        """
        p_fixed = self._p_fixed
        delta = self.scene["numerics"]["free_surface_depth_d0"]
        if delta > 0:
            p_fixed[:] = np.where(surface & self.mobile, self.rho0 * math.hypot(*g_eff) * delta * self.d0, 0.0)
        return p_fixed

    def dry_walls(self, active, threshold):
        """Active dummies whose wall face has less than ``threshold`` of a kernel of water or body beside it.

        A wet face has half a kernel of water beside it (0.5); above the water line the fraction falls
        to 0. Such dummies stand behind air and get p = 0, like the free surface they continue.
        """
        pa = self.particles
        which = np.flatnonzero(active)
        if which.size == 0:
            return which
        qx, qy = self.face_x[which], self.face_y[which]
        ncx, ncy, _, cell_start, cell_particles = bin_particles(pa.x, pa.y, self.box, self.radius)
        _, wet = interpolate(qx, qy, pa.x, pa.y, pa.p, self.mobile, self.h, self.volume, ncx, ncy, self.box,
                             self.radius, cell_start, cell_particles, pa.side, *self.cut)
        return which[wet < threshold]

    def _tick(self, phase, since):
        now = wallclock.perf_counter()
        self.timers[phase] += now - since
        return now

    def sample_probes(self):
        return self.probes.sample(self.particles, self.box)
