"""Sway excitation of the tank: displacement X(t) and acceleration X''(t).

The solver works in the tank's frame, where the walls stay fixed and every particle feels the
inertial force ``-X''(t) e_x`` (METHOD.md section 1, step 2).
"""
import numpy as np


def read_motion_csv(path):
    """Rows ``(time_s, x_m)`` of a motion file: ``#`` comment lines, an optional header line (a first
    line that is not all numbers, such as ``time_s,x_m``), then numbers."""
    with open(path) as f:
        lines = [line for line in f if line.strip() and not line.lstrip().startswith("#")]
    if lines and not _numbers(lines[0]):
        lines = lines[1:]
    return np.loadtxt(lines, delimiter=",", ndmin=2)


def _numbers(line):
    try:
        [float(field) for field in line.split(",")]
    except ValueError:
        return False
    return True


class Excitation:
    """``X(t)`` from the scene's ``excitation`` section."""

    def __init__(self, spec):
        self.kind = spec["type"]
        self.amplitude = spec["amplitude"]
        self.omega = spec["omega"]
        self._spline = None
        if self.kind == "csv":
            from scipy.interpolate import CubicSpline

            data = read_motion_csv(spec["file"])
            self._spline = CubicSpline(data[:, 0], data[:, 1], bc_type="natural", extrapolate=False)
            self._t_range = (data[0, 0], data[-1, 0])
        self.max_acceleration = self._max_acceleration()

    def _max_acceleration(self):
        """The largest ``|X''|`` (m s-2): ``|A| w^2``; for a CSV the cubic spline's, at its knots, where a
        natural cubic spline's second derivative (piecewise linear) takes its extremes."""
        if self.kind in ("sine", "one_minus_cos"):
            return abs(self.amplitude) * self.omega**2
        if self.kind == "csv":
            return float(np.max(np.abs(self._spline(self._spline.x, 2))))
        return 0.0

    def displacement(self, t):
        """``X(t)`` (m)."""
        a, w = self.amplitude, self.omega
        if self.kind == "sine":
            return a * np.sin(w * t)
        if self.kind == "one_minus_cos":
            return a * (1.0 - np.cos(w * t))
        if self.kind == "csv":
            return float(self._spline(np.clip(t, *self._t_range)))
        return 0.0

    def acceleration(self, t):
        """``X''(t)`` (m s-2); outside a CSV's time range the tank is at rest."""
        a, w = self.amplitude, self.omega
        if self.kind == "sine":
            return -a * w * w * np.sin(w * t)
        if self.kind == "one_minus_cos":
            return a * w * w * np.cos(w * t)
        if self.kind == "csv":
            if not self._t_range[0] <= t <= self._t_range[1]:
                return 0.0
            return float(self._spline(t, 2))
        return 0.0

    def velocity(self, t):
        """``X'(t)`` (m s-1)."""
        a, w = self.amplitude, self.omega
        if self.kind == "sine":
            return a * w * np.cos(w * t)
        if self.kind == "one_minus_cos":
            return a * w * np.sin(w * t)
        if self.kind == "csv":
            if not self._t_range[0] <= t <= self._t_range[1]:
                return 0.0
            return float(self._spline(t, 1))
        return 0.0
