"""Linear sloshing theory of a rectangular tank: the exact small-amplitude reference (METHOD.md section 7).

Potential flow in a tank of length ``L`` filled to depth ``d``, small amplitude. The natural
frequencies are ``w_m^2 = g k_m tanh(k_m d)``, ``k_m = m pi / L``. Under sway ``X(t)`` the free surface,
in the tank frame with ``x`` from the left wall, is a sum of the odd modes

.. math::
    \\zeta(x, t) = \\sum_{m\\ odd} b_m(t) \\cos(k_m x), \\qquad
    b_m'' + \\omega_m^2 b_m = c_m X''(t), \\qquad c_m = \\frac{4 L k_m \\tanh(k_m d)}{(m \\pi)^2}

(Faltinsen & Timokha 2009, *Sloshing*, ch. 5; ``c_m`` follows from the static tilt
``zeta = -(X''/g)(x - L/2)``, whose cosine series has the coefficients ``4 L / (m pi)^2 X'' / g``).
Water at rest in the tank frame starts from ``b_m = b_m' = 0``; water at rest in the laboratory while the
tank starts at ``X'(0)`` (``excitation.water_at_rest_in = lab``) has taken the impulse of ``X'`` jumping
from 0 to ``X'(0)``: ``b_m'(0) = c_m X'(0)``.
"""
import numpy as np


def mode_frequency(m, length, depth, g=9.81):
    """``w_m = sqrt(g k_m tanh(k_m d))`` (rad s-1), ``k_m = m pi / L``."""
    k = m * np.pi / length
    return np.sqrt(g * k * np.tanh(k * depth))


def sway_elevation(excitation, length, depth, x, times, water_at_rest_in="tank", g=9.81, modes=99):
    """Linear free-surface elevation ``zeta(x, t)`` (m, from the still level) under sway.

    ``excitation`` is a :class:`solver.excitation.Excitation` (its ``acceleration`` and ``velocity``);
    ``x`` (m from the left wall) a number or an array, ``times`` increasing from 0. Odd modes up to
    ``modes``; the modal equations are integrated by scipy's DOP853 to 1e-10 relative. Returns an array
    ``(len(times), len(x))`` (or ``(len(times),)`` for a single ``x``).
    """
    from scipy.integrate import solve_ivp

    m = np.arange(1, modes + 1, 2)
    k = m * np.pi / length
    w2 = mode_frequency(m, length, depth, g) ** 2
    c = 4.0 * length * w2 / (g * (m * np.pi) ** 2)  # 4 L k_m tanh(k_m d) / (m pi)^2
    rate0 = c * excitation.velocity(0.0) if water_at_rest_in == "lab" else np.zeros(m.size)

    def rhs(t, state):
        b, db = state[:m.size], state[m.size:]
        return np.concatenate([db, c * excitation.acceleration(t) - w2 * b])

    times = np.asarray(times, float)
    sol = solve_ivp(rhs, (0.0, times[-1]), np.concatenate([np.zeros(m.size), rate0]), method="DOP853",
                    t_eval=times, rtol=1e-10, atol=1e-14, max_step=0.25 * 2 * np.pi / np.sqrt(w2[-1]))
    if not sol.success:
        raise RuntimeError(f"linear sway theory: {sol.message}")
    b = sol.y[:m.size].T  # (time, mode)
    zeta = b @ np.cos(np.outer(k, np.atleast_1d(x)))
    return zeta[:, 0] if np.ndim(x) == 0 else zeta
