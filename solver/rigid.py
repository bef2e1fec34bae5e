"""Freely floating rigid body: Koshizuka's passively moving solid (Koshizuka, Nobe & Oka 1998,
Int. J. Numer. Meth. Fluids 26:751; this paper section 4; METHOD.md section 4).

Body particles first take the fluid's predictor, pressure solve and corrector with their own mass.
Then their velocities are replaced by the rigid motion with the same linear and angular momentum:

.. math::
    r_c = \\frac{\\sum m_k r_k}{M}, \\quad q_k = r_k - r_c, \\quad I = \\sum m_k |q_k|^2, \\quad
    T = \\frac{\\sum m_k u_k}{M}, \\quad \\omega = \\frac{\\sum m_k (q_k \\times u_k)}{I}, \\quad
    u_k \\leftarrow T + \\omega e_z \\times q_k,

and the body moves rigidly: ``r_c += dt T``, ``theta += dt omega``, ``r_k = r_c + R(theta) q_k^0``, so
its shape never drifts.
"""
import numpy as np

from .jit import ordered_dot


class RigidBody:
    def __init__(self, x, y, mass):
        self.mass = mass.copy()
        self.total_mass = float(mass.sum())
        self.center = np.array([ordered_dot(mass, x), ordered_dot(mass, y)]) / self.total_mass
        self.offset_x = x - self.center[0]  # body-frame offsets at theta = 0
        self.offset_y = y - self.center[1]
        self.inertia = float(ordered_dot(mass, self.offset_x**2 + self.offset_y**2))
        self.angle = 0.0
        self.velocity = np.zeros(2)
        self.omega = 0.0
        self.caught_contacts = 0  # numerics.caught_particle = wall: corrections since the start

    def offsets(self):
        c, s = np.cos(self.angle), np.sin(self.angle)
        return c * self.offset_x - s * self.offset_y, s * self.offset_x + c * self.offset_y

    def project(self, u, v):
        """Set T and omega to the momentum and angular momentum of the particle velocities ``(u, v)``."""
        qx, qy = self.offsets()
        self.velocity = np.array([ordered_dot(self.mass, u), ordered_dot(self.mass, v)]) / self.total_mass
        self.omega = float(ordered_dot(self.mass, qx * v - qy * u)) / self.inertia

    def particle_velocities(self):
        """``u_k = T + omega e_z x q_k`` of every body particle."""
        qx, qy = self.offsets()
        return self.velocity[0] - self.omega * qy, self.velocity[1] + self.omega * qx

    def contact_state(self):
        """``[c_x, c_y, T_x, T_y, omega, M, I]`` for :func:`solver.operators.body_collisions`."""
        return np.array([*self.center, *self.velocity, self.omega, self.total_mass, self.inertia])

    def set_velocity(self, state):
        """Take the velocity and angular velocity back from a contact state."""
        self.velocity = state[2:4].copy()
        self.omega = float(state[4])

    def move(self, dt):
        """Advance the body rigidly; returns the new particle positions."""
        self.center = self.center + dt * self.velocity
        self.angle += dt * self.omega
        qx, qy = self.offsets()
        return self.center[0] + qx, self.center[1] + qy

    def state(self):
        return {"x": self.center[0], "y": self.center[1], "angle": self.angle,
                "u": self.velocity[0], "v": self.velocity[1], "omega": self.omega,
                "caught_contacts": self.caught_contacts}
