"""The linear sloshing reference (solver.linear_theory) against limits known in closed form."""
import numpy as np
import pytest

from solver.excitation import Excitation
from solver.linear_theory import mode_frequency, sway_elevation

L, D, G = 0.6, 0.3, 9.81


class Ramp:
    """Acceleration a0 (1 - exp(-t / tau)): slow enough that the water follows quasi-statically."""

    def __init__(self, a0, tau):
        self.a0, self.tau = a0, tau

    def acceleration(self, t):
        return self.a0 * (1.0 - np.exp(-t / self.tau))

    def velocity(self, t):
        return 0.0


def test_first_mode_of_the_study_tank():
    assert 2 * np.pi / mode_frequency(1, L, D) == pytest.approx(0.9154, abs=1e-4)


def test_steady_acceleration_tilts_the_surface_by_a_over_g():
    """zeta = -(a / g)(x - L/2): the static limit that fixes c_m (residual: the ramp's free oscillation)."""
    x = np.array([0.1, 0.2, 0.4, 0.5])  # inside, where the cosine series converges fast
    zeta = sway_elevation(Ramp(0.5, 50.0), L, D, x, np.array([0.0, 800.0]))[-1]
    np.testing.assert_allclose(zeta, -(0.5 / G) * (x - L / 2), rtol=3e-3)


def test_lab_start_is_the_impulse_of_the_tank_velocity():
    """Water at rest in the lab = the tank frame's solution plus the free modes set going by the jump of
    X' from 0 to A w: b_m'(0) = c_m A w. Checked against the first mode's closed form at resonance-free w."""
    a, w = 0.002, 4.0
    exc = Excitation({"type": "sine", "amplitude": a, "omega": w, "file": None})
    t = np.linspace(0.0, 3.0, 301)
    tank = sway_elevation(exc, L, D, L, t, "tank", modes=1)
    lab = sway_elevation(exc, L, D, L, t, "lab", modes=1)
    k, w1 = np.pi / L, mode_frequency(1, L, D)
    c1 = 4 * L * k * np.tanh(k * D) / np.pi**2
    # b'' + w1^2 b = -c1 a w^2 sin(w t), b(0) = 0, b'(0) = 0 (tank) or c1 a w (lab); zeta(L) = -b
    forced = -c1 * a * w**2 / (w1**2 - w**2) * (np.sin(w * t) - (w / w1) * np.sin(w1 * t))
    np.testing.assert_allclose(tank, -forced, atol=1e-9 * np.abs(forced).max())
    np.testing.assert_allclose(lab - tank, -c1 * a * w / w1 * np.sin(w1 * t), atol=1e-9 * np.abs(forced).max())
