"""Measurements for the validation scenes (dam breaks, shallow-water sway) and their reference data.

- :func:`front_position` / :func:`surge_front` -- the dam-break surge front of a particle state, and
  ``z(t)`` from a run's particle snapshots.
- :func:`peak_arrival` / :func:`arrival_time` -- when a pressure impact arrives at a probe.
- :func:`load_reference` -- a curve from ``data/reference/`` converted to SI units with the
  normalisations of ``data/README.md``.
- :func:`curve_on` / :func:`time_mean` -- a digitised curve interpolated onto a run's (uniform) sample
  times, and its mean over a window, so that a mean or an rms over time weighs every instant alike, not
  the digitiser's denser points more.

The same arrival definition is applied to the simulated signal and to the experimental curve, so
the two arrival times are comparable.
"""
from pathlib import Path

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

FLUID = 0
REFERENCE_DIR = Path(__file__).resolve().parent.parent / "data" / "reference"
G_REF = 9.81  # m s-2, the value used by the digitisations (data/README.md)
RHO_REF = 1000.0  # kg m-3

# ----------------------------------------------------------------------------- surge front


def front_position(x, y, d0, floor_layer=2.0, max_gap=2.0, half_cell=True):
    """Surge front (m from the left wall) of one particle state; ``x``, ``y`` the fluid particles'.

    The water is split into connected bodies: two fluid particles are linked when they are closer
    than ``max_gap * d0``. The front is the largest ``x`` of a particle in the floor layer
    (``y < floor_layer * d0``) that belongs to the same body as the floor-layer particle nearest the
    back wall. Droplets and fragments ahead of the bulk are not part of that body and do not count;
    a gap in the floor layer that the water above bridges (a tip particle bouncing off the floor, a
    pocket under the tongue) does not cut the front short. With ``half_cell`` the half spacing
    ``d0 / 2`` that a particle's cell extends beyond its centre is added, so that the front reads the
    column width ``W`` exactly at t = 0, as in the experiments' ``Z = z / L = 1``. NaN when the floor
    layer is dry. The solver's front gauge (``probes.front``) samples this during a run.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    floor = np.flatnonzero(y < floor_layer * d0)
    if floor.size == 0:
        return np.nan
    pairs = cKDTree(np.column_stack([x, y])).query_pairs(max_gap * d0, output_type="ndarray")
    links = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(x.size, x.size))
    _, body = connected_components(links, directed=False)
    bulk = body[floor[np.argmin(x[floor])]]
    front = x[floor[body[floor] == bulk]].max()
    return float(front + (0.5 * d0 if half_cell else 0.0))


def surge_front(ds, bottom=2.0, gap=2.0, half_cell=True):
    """Surge front ``(t, z)`` (s, m) at every particle snapshot of a dam-break run.

    :func:`front_position` of each snapshot, with ``bottom`` and ``gap`` its ``floor_layer`` and
    ``max_gap`` (in d0). A run with a front gauge (``probes.front``) records the same at every probe
    sample instead, without snapshots.
    """
    d0 = float(ds["d0"])
    fluid = np.asarray(ds["particle_kind"]) == FLUID
    px = np.asarray(ds["particle_x"])[:, fluid]
    py = np.asarray(ds["particle_y"])[:, fluid]
    t = np.asarray(ds["snapshot_time"], float)
    z = np.array([front_position(px[k], py[k], d0, bottom, gap, half_cell) for k in range(t.size)])
    return t, z


# ----------------------------------------------------------------------------- pressure arrival


def arrival_time(t, p, threshold=0.5, t_window=(None, None), level=None):
    """Arrival of the first pressure impact in the signal ``p(t)``, within ``t_window``.

    ``threshold`` a number in (0, 1]: the first time ``p`` rises through ``threshold * max(p)`` (the
    largest value within the window), linearly interpolated between samples. ``threshold=None``: the
    time of the first peak, i.e. of the largest sample between that 50 % crossing and the next time
    the signal falls back below 50 % of the window's maximum. The window ``(t0, t1)`` (either end
    ``None`` for open) restricts the search to the first impact; choose it to exclude later, larger
    impacts (for instance the plunging-wave impact of a dam break) when they are not the subject.
    ``level`` (Pa), if given, replaces ``threshold * max(p)``: the first time ``p`` rises through that
    fixed pressure, for instance half the experiment's first peak, so that impact spikes of the
    simulated signal (several times the experiment's smoothed peak at a coarse d0) do not move it.
    Returns NaN if the signal never becomes positive in the window (or never reaches ``level``). The
    caller must make sure the signal covers the whole window: on a run that stopped early the "peak"
    is just the last value.
    """
    t = np.asarray(t, float)
    p = np.asarray(p, float)
    keep = np.isfinite(p)
    if t_window[0] is not None:
        keep &= t >= t_window[0]
    if t_window[1] is not None:
        keep &= t <= t_window[1]
    t, p = t[keep], p[keep]
    if t.size == 0 or not np.any(p > 0):
        return np.nan
    if level is not None:
        if threshold is None:
            raise ValueError("arrival_time: give a threshold or a level, not level with threshold=None")
        if not np.any(p >= level):
            return np.nan
    else:
        level = (0.5 if threshold is None else threshold) * p.max()
    above = p >= level
    k = int(np.argmax(above))
    if threshold is not None:
        if k == 0:
            return float(t[0])
        return float(t[k - 1] + (t[k] - t[k - 1]) * (level - p[k - 1]) / (p[k] - p[k - 1]))
    below = np.flatnonzero(~above[k:])
    stop = k + (below[0] if below.size else p.size - k)
    return float(t[k + int(np.argmax(p[k:stop]))])


def peak_arrival(ds, probe, threshold=0.5, t_window=(None, None), level=None):
    """:func:`arrival_time` of the pressure probe ``probe`` of a run (s)."""
    series = ds["pressure"].sel(pressure_probe=probe)
    return arrival_time(ds["time"].values, series.values, threshold, t_window, level)


def curve_on(t_curve, v_curve, t):
    """``v_curve(t)``: the piecewise-linear curve through ``(t_curve, v_curve)`` at the times ``t``,
    NaN outside ``[t_curve[0], t_curve[-1]]`` (never extrapolated or clamped).

    Digitised curves are sampled unevenly, densest where they bend (Bouscasse's bores: 52 % of the
    samples above eta = 0.01 m, 38 % of the time), so a plain mean over their samples is biased; every
    time mean and rms against a curve is taken on the run's uniform times through this function. A
    repeated time (a vertical jump of the digitisation) keeps its first value, as ``np.interp`` needs
    increasing abscissae.
    """
    t_curve, v_curve = np.asarray(t_curve, float), np.asarray(v_curve, float)
    t_unique, first = np.unique(t_curve, return_index=True)
    return np.interp(np.asarray(t, float), t_unique, v_curve[first], left=np.nan, right=np.nan)


def time_mean(t, v, lo, hi, points=101):
    """Time mean of the curve ``(t, v)`` over ``[lo, hi]``: its :func:`curve_on` values at ``points``
    evenly spaced times, so an unevenly digitised curve and a run's samples are averaged alike."""
    return float(np.mean(curve_on(t, v, np.linspace(lo, hi, points))))


# ----------------------------------------------------------------------------- reference data

# name -> (file, (time scale, value scale)): SI = column * scale (data/README.md, g = 9.81, rho = 1000).
_SQRT = np.sqrt


def _surge(width):
    return (_SQRT(width / (2.0 * G_REF)), width)


def _pressure(height):
    return (_SQRT(height / G_REF), RHO_REF * G_REF * height)


_BOUSCASSE_T = 2.0 * np.pi / 2.0949  # T = 2 pi / w = 2.9993 s
_INCH = 0.0254
REFERENCES = {
    "koshizuka_oka_surge": ("koshizuka_oka_1996_surge_exp_pysph.csv", _surge(0.146)),
    "koshizuka_oka_surge_mps": ("koshizuka_oka_1996_surge_mps_NUMERICAL.csv", _surge(0.146)),
    "martin_moyce_a1.125in": ("martin_moyce_1952_n2_a1.125in_surge.csv", _surge(1.125 * _INCH)),
    "martin_moyce_a2.25in": ("martin_moyce_1952_n2_a2.25in_surge.csv", _surge(2.25 * _INCH)),
    "lobovsky_sensor1": ("lobovsky_2014_H300_sensor1_pysph.csv", _pressure(0.3)),
    "lobovsky_sensor3": ("lobovsky_2014_H300_sensor3_pysph.csv", _pressure(0.3)),
    "lobovsky_sensor4": ("lobovsky_2014_H300_sensor4_pysph.csv", _pressure(0.3)),
    "buchner_P1": ("buchner_2002_dambreak_P1_trixi.csv", _pressure(0.6)),
    "buchner_P2": ("buchner_2002_dambreak_P2_trixi.csv", _pressure(0.6)),
    # eta is already in m relative to the still level; + 0.03 m gives the height above the bottom,
    # the quantity the solver's gauges report.
    "bouscasse_series5": ("bouscasse_2013_series5_elevation_pysph.csv", (_BOUSCASSE_T, 1.0)),
}
_OFFSETS = {"bouscasse_series5": 0.03}
_UNITS = {"koshizuka_oka_surge": "m", "koshizuka_oka_surge_mps": "m", "martin_moyce_a1.125in": "m",
          "martin_moyce_a2.25in": "m", "bouscasse_series5": "m above the tank bottom"}


def load_reference(name):
    """Reference curve ``name`` (a key of :data:`REFERENCES`) in SI: a DataFrame ``time_s, value``.

    ``value`` is the surge-front distance from the back wall (m) for the surge data, the pressure (Pa)
    for the Lobovsky and Buchner sensors, and the free-surface height above the tank bottom
    (m, 0.03 + eta) for Bouscasse series 5. The frame's ``attrs`` hold the file, its ``# source`` and
    ``# doi`` lines, the units and the scale factors used.
    """
    import pandas as pd

    if name not in REFERENCES:
        raise KeyError(f"unknown reference {name!r}; known: {', '.join(sorted(REFERENCES))}")
    fname, (t_scale, v_scale) = REFERENCES[name]
    path = REFERENCE_DIR / fname
    raw = pd.read_csv(path, comment="#")
    if raw.shape[1] != 2:
        raise ValueError(f"{path}: expected two columns, found {list(raw.columns)}")
    df = pd.DataFrame({"time_s": raw.iloc[:, 0].to_numpy(float) * t_scale,
                       "value": raw.iloc[:, 1].to_numpy(float) * v_scale + _OFFSETS.get(name, 0.0)})
    header = [line.strip() for line in path.read_text().splitlines()[:2]]
    df.attrs.update({
        "file": str(path), "source": header[0].removeprefix("# source:").strip(),
        "doi": header[1].removeprefix("# doi:").strip(), "time_scale_s": float(t_scale),
        "value_scale": float(v_scale), "units": _UNITS.get(name, "Pa"),
        "columns": list(raw.columns),
    })
    return df
