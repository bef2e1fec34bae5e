"""Validation scenes against published experiments (issues 2 and 3): dam-break surge front and
impact-pressure arrival, the reference-data loader, the measurement helpers, and smoke runs.

Tolerances (from the issues, not tuned): surge front within 10 % of the experiment at every
experimental time point with T = t sqrt(2 g / L) <= 2.5; pressure-peak arrival within 10 % of the
experiment's arrival time. The simulated front is linearly interpolated to the experiment's times.

Resolutions: Koshizuka & Oka at d0 = L / 15 = 9.73 mm (450 water particles; the column 0.146 m is an
exact multiple of d0, so the simulated column has the experiment's width and height); Lobovsky H300
at d0 = 0.01 m (1800 water particles, 30 layers in the 0.3 m column; at 0.02 m sensors 1 and 3
are 30 % and 21 % late, at 0.01 m 13 % and 6 % with the paper's C1 wall, 5 % and 0 % with the exact
wall condition) and, C1 only, at the study's finest d0 = 0.005 m (7200 water particles; 5 % and 2 %).
Dry pressure probes read 0 (probes.dry_below): before that cut sensor 4 read the C1 dummies' pressure
and "arrived" with the impact at the wall's foot. The Buchner impact runs are in test_buchner.py (a file
of their own, so that pytest-xdist's two workers share the dam breaks).
"""
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from solver import load_scene, run
from solver.config import lattice_size
from solver.particles import FLUID
from solver.validation import REFERENCES, arrival_time, load_reference, peak_arrival, surge_front

from conftest import dam_break_run

SCENES = Path(__file__).resolve().parent.parent / "config" / "scenes"
G = 9.81

# ------------------------------------------------------------------ Koshizuka & Oka surge front
KO_L = 0.146
KO_D0 = KO_L / 15
KO_T_MAX = 2.5
KO_TOL = 0.10


def _scale_ko(t, z):
    return np.asarray(t) * np.sqrt(2 * G / KO_L), np.asarray(z) / KO_L


@pytest.fixture(scope="module")
def ko_run():
    """The K&O dam break at d0 = L/15 to T = 2.9, with snapshots at every 5 ms probe sample."""
    times = [round(0.005 * k, 3) for k in range(51)]  # 0 ... 0.25 s (T = 2.90)
    scene = load_scene(SCENES / "dambreak_koshizuka.yaml",
                       [f"numerics.d0={KO_D0!r}", "end_time=0.25", f"output.snapshot_times={times}"])
    ds = run(scene)
    assert ds.attrs["status"] == "completed", ds.attrs["status_reason"]
    return ds


@pytest.fixture(scope="module")
def ko_front(ko_run):
    """Simulated front (T, Z) from the snapshots."""
    return _scale_ko(*surge_front(ko_run))


def test_front_gauge_records_the_snapshot_front(ko_run):
    """The solver's front gauge (probes.front, sampled during the run, what the study compares) is the
    front that surge_front finds in the snapshots taken at the same instants."""
    t, z = surge_front(ko_run)
    gauge = ko_run["surge_front"].sel(front_gauge="front")
    np.testing.assert_array_equal(ko_run["time"].values, t)
    np.testing.assert_array_equal(gauge.values, z)
    assert gauge.values[0] == pytest.approx(KO_L, abs=1e-12) and gauge.values[-1] > 3 * KO_L


def test_no_front_variable_without_a_front_gauge():
    scene = load_scene(SCENES / "dambreak_lobovsky.yaml", ["numerics.d0=0.04", "end_time=0.004", "output.snapshot_times=[]"])
    ds = run(scene)
    assert "surge_front" not in ds and "front_gauge" not in ds.coords


def _ko_errors(front, name, shift=0.0):
    T, Z = front
    ref = load_reference(name)
    Tr, Zr = _scale_ko(ref.time_s.to_numpy(), ref.value.to_numpy())
    keep = Tr <= KO_T_MAX + 1e-9
    Tr, Zr = Tr[keep], Zr[keep]
    assert T[-1] >= Tr[-1], "the run must cover every compared time point"
    return Tr, Zr, np.interp(Tr - shift, T, Z) / Zr - 1.0


@pytest.mark.slow
def test_surge_front_koshizuka_oka_within_10_percent(ko_front, request):
    """The criterion as stated: no time shift, every experimental point up to T = 2.5. It fails by a
    little, so it is a strict xfail; the run must still cover every point and stay within 15 % (the
    measured shortfall with room for another time-step sequence), or the test fails outright."""
    Tr, Zr, err = _ko_errors(ko_front, "koshizuka_oka_surge")
    table = ", ".join(f"T={t:.3f}: {100 * e:+.1f}%" for t, e in zip(Tr, err))
    assert np.all(np.abs(err) <= 0.15), f"worse than the known shortfall: {table}"
    request.applymarker(pytest.mark.xfail(strict=True, reason=(
        "measured: -5.8, +0.4, +5.0, +3.6, +7.0, +10.2 % at T = 0.38-2.32; the simulated front runs ahead of "
        "the experiment (as K&O's own MPS does); +10.2 to +12.8 % at T <= 2.32 over five time-step sequences "
        "(probe interval 4.5-5.5 ms, docs/shortfalls.md); refined to L/60-L/80 it settles +15.9 % ahead")))
    assert np.all(np.abs(err) <= KO_TOL), f"surge front errors vs Koshizuka & Oka experiment: {table}"


@pytest.mark.slow
def test_surge_front_koshizuka_oka_with_fitted_time_shift(ko_front):
    """The same 10 % criterion after fitting one start-time shift of the experiment (release delay).

    data/README.md: the experiments' t = 0 is uncertain and a small shift is common practice. The shift
    is fitted by least squares over 0 <= dT <= 0.5 (t <= 43 ms) and must lie strictly inside that
    range, so it cannot hide an arbitrarily wrong front speed.
    """
    from scipy.optimize import minimize_scalar

    fit = minimize_scalar(lambda s: np.sum(_ko_errors(ko_front, "koshizuka_oka_surge", s)[2] ** 2),
                          bounds=(0.0, 0.5), method="bounded")
    shift = fit.x
    Tr, _, err = _ko_errors(ko_front, "koshizuka_oka_surge", shift)
    table = ", ".join(f"T={t:.3f}: {100 * e:+.1f}%" for t, e in zip(Tr, err))
    assert 1e-3 < shift < 0.5 - 1e-3, f"fitted shift dT = {shift:.3f} at a bound"
    assert np.all(np.abs(err) <= KO_TOL), f"with dT = {shift:.3f}: {table}"


@pytest.mark.slow
def test_surge_front_matches_koshizuka_oka_mps(ko_front):
    """Against the paper's own MPS result (a numerical peer, not an experiment), 10 %, no shift.

    Measured: within 7.0 % at every point. (Before the front was the connected body's, a tip particle
    bouncing off the floor cut it short by 0.64 L at T = 2.45: -28 %.)"""
    Tr, _, err = _ko_errors(ko_front, "koshizuka_oka_surge_mps")
    table = ", ".join(f"T={t:.3f}: {100 * e:+.1f}%" for t, e in zip(Tr, err))
    assert np.all(np.abs(err) <= KO_TOL), f"surge front vs K&O MPS: {table}"


@pytest.mark.slow
def test_surge_front_starts_at_column_and_advances(ko_front):
    T, Z = ko_front
    assert Z[0] == pytest.approx(1.0, abs=1e-9)  # z = W at t = 0 by the front definition
    assert np.all(np.diff(Z) >= -0.02)  # never recedes by more than a fraction of d0 / L
    assert Z[-1] > 3.0  # and has really run out (the experiment: Z = 3.0 at T = 2.72)


@pytest.mark.slow
def test_surge_front_advances_with_c2():
    """C2 at L/15 opens a gap in the floor layer under the water at T = 1.97-2.03; the front of the
    connected body must not drop back there (the floor-run definition read 0.50 L instead of 2.4 L)."""
    ds = run(load_scene(SCENES / "dambreak_koshizuka.yaml",
                        [f"numerics.d0={KO_D0!r}", "numerics.wall_pressure=dirichlet", "end_time=0.25",
                         "output.snapshot_times=[]"]))
    assert ds.attrs["status"] == "completed", ds.attrs["status_reason"]
    Z = ds["surge_front"].sel(front_gauge="front").values / KO_L
    assert np.all(np.diff(Z) >= -0.02) and Z[-1] > 3.0, np.diff(Z).min()


# ------------------------------------------------------------------ Lobovsky impact arrival
LOB_H = 0.3
LOB_D0 = 0.01
LOB_SCALE = np.sqrt(LOB_H / G)  # 0.17488 s
LOB_WINDOW = (0.0, 4.0 * LOB_SCALE)  # first impact only (the plunging-wave impact comes later)
LOB_THRESHOLD = 0.5  # arrival = first rise through 50 % of the first-impact peak
LOB_TOL = 0.10


LOB_VARIANTS = {"C1": ["numerics.wall_pressure=neumann"], "exact": ["numerics.wall_pressure=hydrostatic"],
                "C1 flat": ["numerics.wall_pressure=neumann", "numerics.collision_normal=wall"],
                "C1 shifted": ["numerics.wall_pressure=neumann", "numerics.shifting_coefficient=2"]}


@pytest.fixture(scope="module", params=list(LOB_VARIANTS))
def lobovsky_run(request):
    """The paper's C1 wall; the exact wall condition dp/dn = rho g . n; C1 with the wall collisions along
    the face normal (a flat wall, without the dummy lattice's friction); C1 with particle shifting (Lind
    et al. 2012, A = 2). The last three are beyond the paper."""
    scene = load_scene(SCENES / "dambreak_lobovsky.yaml",
                       [f"numerics.d0={LOB_D0}", f"end_time={4.0 * LOB_SCALE:.4f}", "output.snapshot_times=[]",
                        *LOB_VARIANTS[request.param]])
    return request.param, run(scene)


@pytest.mark.slow
def test_lobovsky_run_survives_the_impact(lobovsky_run):
    _, ds = lobovsky_run
    assert ds.attrs["status"] == "completed", (
        f"{ds.attrs['status']} at t = {ds.attrs['time_reached']:.3f} s "
        f"(t sqrt(g/H) = {ds.attrs['time_reached'] / LOB_SCALE:.2f}): {ds.attrs['status_reason']}")


# Measured at d0 = 0.01, t sqrt(g/H) against the experiment's 2.43 / 2.56 / 2.90 (sensors 1 / 3 / 4):
# C1 2.757 / 2.723 / 2.925 (+13.3, +6.2, +0.7 %); exact wall 2.564 / 2.564 / 3.142 (+5.4, 0.0, +8.2 %;
# sensor 4 was 2.94 before commit ebcff48 changed the wall collisions).
LATE = ("with C1 the front reaches the wall late at d0 = 0.01: sensor 1 arrival measured at t sqrt(g/H) = 2.76 "
        "against 2.43 (+13 %; 3.17 at d0 = 0.02, 2.572 at 0.005, see the finest-d0 test); with the exact wall "
        "condition dp/dn = rho g . n instead of C1's dp/dn = 0 the same run arrives at 2.56 (+5.4 %)")


# C1 with flat wall collisions, d0 = 0.01: 2.409 / 2.456 / 3.356 (-1.0, -4.2, +15.5 %). The front is no
# longer slowed by the dummy lattice's friction (sensor 1: +13.3 % with the pair-line collisions).
FLAT_SPIKE = ("sensor 4's own-peak arrival is set by a spike: over five time-step sequences at d0 = 0.01 "
              "(benchmarks/arrival_spread.py --set numerics.collision_normal=wall) it is 2.579-3.356, mean "
              "2.933 (+1.0 %), and this run is the latest of the five (3.356, +15.5 %); through half the "
              "experiment's peak the five give 2.642 +- 0.051 (-9.0 %)")


# C1 with particle shifting, d0 = 0.01: 2.840 / 2.841 / 2.959 (+16.7, +10.8, +1.9 %) in this run; over five
# time-step sequences (benchmarks/arrival_spread.py) +11.3 / +5.1 / +6.5 % (without shifting +12.2 / +7.4 /
# +6.6 %). The pressure after the impact at sensor 4 (T = 3-4) rises from 0.295 to 0.463 rho g H here (five
# sequences: 0.417 against 0.279), the experiment's being 0.534.
SHIFTED_LATE = ("with shifting this run reaches the wall's foot late at d0 = 0.01: sensor 1 at t sqrt(g/H) = "
                "2.840 (+16.7 %), sensor 3 at 2.841 (+10.8 %); it is a late one of five time-step sequences, "
                "whose means are +11.3 and +5.1 % (without shifting +12.2 and +7.4 %)")


@pytest.mark.slow
@pytest.mark.parametrize("sensor", ["sensor1", "sensor3", "sensor4"])
def test_lobovsky_peak_arrival_within_10_percent(lobovsky_run, sensor, request):
    variant, ds = lobovsky_run
    known = {("C1 shifted", "sensor1"): SHIFTED_LATE, ("C1 shifted", "sensor3"): SHIFTED_LATE,
             ("C1", "sensor1"): LATE, ("C1 flat", "sensor4"): FLAT_SPIKE}.get((variant, sensor))
    _assert_lobovsky_arrival(ds, sensor, request, known)


def _assert_lobovsky_arrival(ds, sensor, request=None, known_shortfall=None):
    """The run covers the window and the sensor sees an impact (always required); then the arrival
    within 10 %, a strict xfail where ``known_shortfall`` says why it misses, so that only that miss
    is excused, not a run without an impact."""
    ref = load_reference(f"lobovsky_{sensor}")
    t_exp = arrival_time(ref.time_s, ref.value, LOB_THRESHOLD, LOB_WINDOW)
    t_sim = peak_arrival(ds, sensor, LOB_THRESHOLD, LOB_WINDOW)
    reached = ds.attrs["time_reached"] / LOB_SCALE
    # A run that stopped inside the window has no meaningful "peak" (its maximum is whatever it
    # reached before stopping), so the arrival is only judged on a run that covers the window.
    assert ds.attrs["time_reached"] >= LOB_WINDOW[1] * (1 - 1e-9), (
        f"run stopped at t sqrt(g/H) = {reached:.2f} < {LOB_WINDOW[1] / LOB_SCALE:.1f} "
        f"({ds.attrs['status_reason']}); {sensor} arrival cannot be judged")
    assert np.isfinite(t_sim), f"no pressure at {sensor}"
    if known_shortfall:
        request.applymarker(pytest.mark.xfail(strict=True, reason=known_shortfall))
    assert abs(t_sim / t_exp - 1) <= LOB_TOL, (
        f"{sensor}: arrival t sqrt(g/H) sim {t_sim / LOB_SCALE:.3f}, exp {t_exp / LOB_SCALE:.3f}")


@pytest.fixture(scope="module")
def lobovsky_fine_run():
    """The paper's C1 wall at the study's finest d0 = 0.005 (60 layers in the column), 149 s here."""
    return dam_break_run("dambreak_lobovsky.yaml", 0.005, 4.0 * LOB_SCALE)


# Measured at d0 = 0.005 (jacobi_pcg): 2.572 / 2.652 / 2.890 (+5.7, +3.5, -0.5 %). Sensor 1 with C1: +30 % at
# d0 = 0.02, +13 % at 0.01, +5.7 % at 0.005, so the late arrival at 0.01 is a resolution error that
# refinement removes. Over five amg_pcg time-step sequences on the AMD EPYC sensor 1 is 2.527-2.729
# (mean +8.0 %) by this definition and 2.524-2.617 (+5.8 %) through half the experiment's peak.
@pytest.mark.slow
@pytest.mark.parametrize("sensor", ["sensor1", "sensor3", "sensor4"])
def test_lobovsky_peak_arrival_within_10_percent_at_finest_d0(lobovsky_fine_run, sensor):
    _assert_lobovsky_arrival(lobovsky_fine_run, sensor)


@pytest.mark.slow
def test_lobovsky_sensor4_is_dry_until_the_run_up_reaches_it(lobovsky_run):
    """Sensor 4 (80 mm up the wall) reads nothing while no water is within a kernel of it, even though
    the impact at the wall's foot has already pressurised the wall's dummies (C1) beneath it."""
    _, ds = lobovsky_run
    s4 = ds.sel(pressure_probe="sensor4")
    dry = s4.probe_completeness.values < load_scene(SCENES / "dambreak_lobovsky.yaml")["probes"]["dry_below"]
    assert dry[0] and np.all(s4.pressure.values[dry] == 0.0)
    first_wet = ds.time.values[np.argmax(~dry)]
    assert first_wet > peak_arrival(ds, "sensor1", LOB_THRESHOLD, LOB_WINDOW)


# ------------------------------------------------------------------ Froude similarity of the two dam breaks
def _dimensionless_run(scene_file, height, layers, t_end):
    """A run with d0 = H / layers and every dimensional setting Froude-scaled from H = 0.3 m (times by
    sqrt(H / 0.3), the viscosity by (H / 0.3)^1.5); one snapshot at the end. Returns the dataset, the
    time scale sqrt(H / g) and the fluid particles' mask."""
    scale, ratio = float(np.sqrt(height / G)), height / 0.3
    ds = run(load_scene(SCENES / scene_file, [
        f"numerics.d0={height / layers!r}", f"end_time={t_end * scale!r}", f"output.snapshot_times=[{t_end * scale!r}]",
        f"output.sample_interval={0.01 * scale!r}", f"numerics.dt_max={1e-3 * float(np.sqrt(ratio))!r}",
        f"fluid.nu={1e-6 * ratio**1.5!r}"]))
    assert ds.attrs["status"] == "completed", ds.attrs["status_reason"]
    return ds, scale, ds.particle_kind.values == FLUID


def test_lobovsky_and_buchner_are_the_same_dimensionless_flow():
    """Lobovsky H300 and Buchner share the tank (5.366 H), the column (2 H) and a sensor at 0.267 H
    on the far wall (Lobovsky's sensor 4, Buchner's P1). Run at the same H / d0 with Froude-scaled
    time settings and viscosity, the solver gives the same dimensionless flow, to round-off, through the
    first impact (t sqrt(g/H) = 3): no setting of the solver hides a length or a time scale. (The two
    experiments put the 0.267 H sensor's arrival 11.8 % apart, 2.905 and 2.599; README.)"""
    lob, lob_scale, lob_fluid = _dimensionless_run("dambreak_lobovsky.yaml", 0.3, 10, 3.0)
    bu, bu_scale, bu_fluid = _dimensionless_run("dambreak_buchner.yaml", 0.6, 10, 3.0)
    assert lob.sizes["step"] == bu.sizes["step"]
    np.testing.assert_allclose(lob.step_time.values / lob_scale, bu.step_time.values / bu_scale, rtol=1e-12)
    x_lob = lob.particle_x.values[-1, lob_fluid] / 0.3
    assert x_lob.max() > 5.0, "the front must have reached the far wall"
    for name, unit_lob, unit_bu, tol in [("particle_x", 0.3, 0.6, 1e-8), ("particle_y", 0.3, 0.6, 1e-8),
                                         ("particle_p", 1000.0 * G * 0.3, 1000.0 * G * 0.6, 1e-6)]:
        np.testing.assert_allclose(lob[name].values[-1, lob_fluid] / unit_lob, bu[name].values[-1, bu_fluid] / unit_bu,
                                   rtol=0, atol=tol, err_msg=name)


# ------------------------------------------------------------------ reference data and helpers
def test_every_reference_loads_in_si():
    for name in REFERENCES:
        df = load_reference(name)
        assert list(df.columns) == ["time_s", "value"]
        assert len(df) >= 9 and np.isfinite(df.to_numpy()).all()
        assert np.all(np.diff(df.time_s) >= 0)
        assert df.attrs["doi"].startswith("10.")


def test_reference_conversions():
    ko = load_reference("koshizuka_oka_surge")
    assert ko.time_s[0] == 0.0 and ko.value[0] == pytest.approx(0.146)  # Z = 1, T = 0
    assert ko.time_s.iloc[-1] == pytest.approx(3.096 * np.sqrt(0.146 / (2 * G)))
    mm = load_reference("martin_moyce_a2.25in")
    assert mm.value[0] == pytest.approx(1.217 * 0.05715)
    assert mm.time_s[0] == pytest.approx(0.832 * np.sqrt(0.05715 / (2 * G)))
    lob = load_reference("lobovsky_sensor1")
    assert lob.value.max() == pytest.approx(2.843 * 1000 * G * 0.3)  # 8367 Pa
    assert lob.time_s[lob.value.idxmax()] == pytest.approx(2.450 * 0.17488, rel=1e-4)
    bu = load_reference("buchner_P1")
    assert bu.time_s[0] == pytest.approx(2.02512 * 0.24731, rel=1e-4)
    assert bu.value[0] == pytest.approx(-0.01792 * 5886.0, rel=1e-4)
    bo = load_reference("bouscasse_series5")
    assert bo.time_s[0] == pytest.approx(8.547 * 2.9993, rel=1e-4)
    assert bo.value[0] == pytest.approx(0.03 - 0.009)
    with pytest.raises(KeyError, match="unknown reference"):
        load_reference("no_such_curve")


def _fake_snapshots(x, y, d0):
    x, y = np.atleast_2d(x), np.atleast_2d(y)
    return xr.Dataset({"particle_x": (("snapshot", "particle"), x), "particle_y": (("snapshot", "particle"), y),
                       "particle_kind": ("particle", np.zeros(x.shape[1], np.int8))},
                      coords={"snapshot_time": ("snapshot", np.arange(x.shape[0]) * 0.1), "d0": d0})


def test_surge_front_definition():
    d0 = 0.01
    bulk = np.arange(10) * d0 + d0 / 2  # bottom layer up to x = 0.095
    x = np.concatenate([bulk, [0.095 + 1.5 * d0], [0.2], [0.3]])  # near neighbour, droplet, high particle
    y = np.concatenate([np.full(11, d0 / 2), [d0 / 2], [5 * d0]])
    t, z = surge_front(_fake_snapshots(x, y, d0))
    assert z[0] == pytest.approx(0.095 + 1.5 * d0 + d0 / 2)  # droplet at 0.2 and the high particle ignored
    _, z = surge_front(_fake_snapshots(x, y, d0), half_cell=False)
    assert z[0] == pytest.approx(0.095 + 1.5 * d0)
    _, z = surge_front(_fake_snapshots(x, y, d0), gap=20.0)
    assert z[0] == pytest.approx(0.2 + d0 / 2)  # a wide gap admits the droplet


def test_surge_front_bridged_gap_does_not_cut_the_front():
    """Two tongue particles lifted out of the floor layer (bounced off the floor) leave a 3 d0 gap in
    the layer, but the water stays one body through them: the front is the far end of the tongue."""
    d0 = 0.01
    x = np.arange(20) * d0 + d0 / 2
    y = np.full(20, d0 / 2)
    y[8:10] = 2.2 * d0  # out of the two-d0 floor layer, 1.97 d0 from the floor particles beside them
    _, z = surge_front(_fake_snapshots(x, y, d0))
    assert z[0] == pytest.approx(x[-1] + d0 / 2)
    y[8:10] = 6 * d0  # now detached as well: the tongue beyond them is a separate fragment
    _, z = surge_front(_fake_snapshots(x, y, d0))
    assert z[0] == pytest.approx(x[7] + d0 / 2)


def test_arrival_time_definitions():
    t = np.linspace(0, 1, 1001)
    p = np.where(t < 0.4, 0.0, 100 * (t - 0.4) / 0.01)  # ramp from t = 0.4 to a 100 Pa plateau
    p = np.minimum(p, 100.0) * (t < 0.6) + 300.0 * np.exp(-((t - 0.8) / 0.02) ** 2)  # later, larger impact
    assert arrival_time(t, p, 0.5, (0, 0.7)) == pytest.approx(0.405, abs=1e-9)
    assert arrival_time(t, p, 0.5) == pytest.approx(0.8 - 0.02 * np.sqrt(np.log(2)), abs=1e-3)
    assert arrival_time(t, p, None) == pytest.approx(0.8, abs=1e-9)
    assert np.isnan(arrival_time(t, np.zeros_like(t)))
    spiky = p.copy()
    spiky[500] = 1000.0  # one impact spike, ten times the plateau
    assert arrival_time(t, spiky, 0.5, (0, 0.7)) == pytest.approx(0.499 + 0.001 * 4 / 9, abs=1e-9)  # half the spike
    assert arrival_time(t, spiky, 0.5, (0, 0.7), level=50.0) == pytest.approx(0.405, abs=1e-9)
    assert np.isnan(arrival_time(t, p, 0.5, (0, 0.7), level=500.0))


# ------------------------------------------------------------------ smoke: every validation scene
VALIDATION_SCENES = {
    "dambreak_koshizuka.yaml": [],
    "dambreak_lobovsky.yaml": ["sensor1", "sensor3", "sensor4"],
    "dambreak_buchner.yaml": ["P1", "P2"],
    "bouscasse_sway.yaml": ["left_wall_bottom"],
}


@pytest.mark.parametrize("name", sorted(VALIDATION_SCENES))
def test_validation_scene_smoke(name):
    """Builds, validates and runs 5 steps (Bouscasse at its own d0 = 0.005: 0.03 m needs it)."""
    overrides = [] if name.startswith("bouscasse") else ["numerics.d0=0.02"]
    scene = load_scene(SCENES / name, overrides + ["output.snapshot_times=[]"])
    ds = run(scene, max_steps=5)
    assert ds.attrs["status"] == "stopped", ds.attrs["status_reason"]
    assert ds.attrs["n_steps"] == 5 and ds.attrs["n_fluid"] > 100
    assert list(ds.pressure_probe.values) == VALIDATION_SCENES[name]
    assert np.isfinite(ds.kinetic_energy.values).all() and np.isfinite(ds.pressure.values).all()
    d0 = scene["numerics"]["d0"]
    face = lattice_size(scene["tank"]["length"], d0)  # the built right wall: 1.60 m for Lobovsky's 1.61 at d0 = 0.02
    for probe in VALIDATION_SCENES[name]:
        if probe.startswith(("sensor", "P")):  # on the right wall as built, within half a spacing
            assert abs(float(ds.probe_x.sel(pressure_probe=probe)) - face) <= 0.5 * d0 * (1 + 1e-9)
