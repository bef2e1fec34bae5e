"""Pressure points and wave gauges, evaluated on the particle field at the output times.

- Pressure at a point ``q``: Shepard-normalised kernel interpolation over fluid, body and wall
  particles, ``p(q) = sum_j p_j W(q - r_j) / sum_j W(q - r_j)``, where the fluid completeness
  ``c(q) = sum_fluid V W(q - r_j)`` (1 with a full kernel of water, about 0.5 on a wet wall face)
  reaches ``probes.dry_below``; 0 where it does not (a dry sensor reads nothing). Without the cut a
  dry wall probe would read the dummies' pressure, which C1 (a harmonic extension through the wall
  layers) carries up a wall ahead of the water: the Lobovsky sensor 4, 80 mm up the wall, then
  "felt" the impact at the wall's foot with no water within 3 h of it. ``c`` is recorded beside the
  pressure.
- Elevation at a gauge ``x_g``: the fluid completeness ``c(y) = sum_fluid V W`` is sampled on the
  vertical line ``x = x_g`` every ``d0 / 4``; the elevation is the highest ``y`` where ``c`` falls
  through 0.5 (linear interpolation), measured from the tank bottom; 0 when the gauge is dry.
  Gauges should stand at least ``3 h`` from a side wall (the wall is not water); a floating body over
  a gauge is not water either, so the gauge reads the water's surface under it.
- Surge front (``probes.front``): :func:`solver.validation.front_position` of the fluid particles,
  the distance from the left wall to the front of the water running along the floor.
- Beside a baffle a probe sees only its own side (the rule of :func:`solver.operators.hidden_by_baffle`).
"""
import numpy as np

from .geometry import baffle_cut
from .kernels import SUPPORT_RADIUS_OVER_H
from .neighbours import bin_particles
from .operators import interpolate
from .particles import FLUID
from .validation import front_position


class Probes:
    def __init__(self, scene, h):
        self.h = h
        self.dry_below = scene["probes"]["dry_below"]
        d0 = scene["numerics"]["d0"]
        self.volume = d0 * d0
        self.pressure_names = [p["name"] for p in scene["probes"]["pressure"]]
        self.px = np.array([p["x"] for p in scene["probes"]["pressure"]], float)
        self.py = np.array([p["y"] for p in scene["probes"]["pressure"]], float)
        self.elevation_names = [g["name"] for g in scene["probes"]["elevation"]]
        self.gauge_x = np.array([g["x"] for g in scene["probes"]["elevation"]], float)
        self.front_names = [f["name"] for f in scene["probes"]["front"]]
        self.front_settings = [(f["floor_layer_d0"], f["max_gap_d0"]) for f in scene["probes"]["front"]]
        self.d0 = d0
        self.line_y = np.arange(0.0, scene["tank"]["height"] + 0.25 * d0, 0.25 * d0)
        self.cut = baffle_cut(scene)

    def sample(self, particles, box):
        """``(pressure, completeness, elevation, front)`` arrays for the current particle state."""
        x, y = particles.x, particles.y
        ncx, ncy, _, cell_start, cell_particles = bin_particles(x, y, box, SUPPORT_RADIUS_OVER_H * self.h)
        everyone = np.ones(x.size, np.bool_)
        fluid = particles.kind == FLUID
        grid = (ncx, ncy, box, SUPPORT_RADIUS_OVER_H * self.h, cell_start, cell_particles, particles.side, *self.cut)
        pressure, _ = interpolate(self.px, self.py, x, y, particles.p, everyone, self.h, self.volume, *grid)
        _, completeness = interpolate(self.px, self.py, x, y, particles.p, fluid, self.h, self.volume, *grid)
        pressure[completeness < self.dry_below] = 0.0
        elevation = np.zeros(self.gauge_x.size)
        if self.gauge_x.size:
            qx = np.repeat(self.gauge_x, self.line_y.size)
            qy = np.tile(self.line_y, self.gauge_x.size)
            _, c = interpolate(qx, qy, x, y, particles.p, fluid, self.h, self.volume, *grid)
            for g, column in enumerate(c.reshape(self.gauge_x.size, self.line_y.size)):
                elevation[g] = surface_height(self.line_y, column)
        front = np.array([front_position(x[fluid], y[fluid], self.d0, layer, gap)
                          for layer, gap in self.front_settings])
        return pressure, completeness, elevation, front


def surface_height(y, c, level=0.5):
    """Highest ``y`` where the sampled fluid fraction ``c(y)`` crosses ``level`` downwards."""
    wet = np.flatnonzero(c >= level)
    if wet.size == 0:
        return 0.0
    k = wet[-1]
    if k + 1 >= y.size:
        return float(y[-1])
    return float(y[k] + (y[k + 1] - y[k]) * (c[k] - level) / (c[k] - c[k + 1]))
