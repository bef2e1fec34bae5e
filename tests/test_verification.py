"""Verification against exact references: hydrostatics, the first sloshing mode and forced sway by
linear theory (marked slow)."""
import numpy as np
import pytest
from scipy.integrate import trapezoid

from solver import load_scene, run
from solver.excitation import Excitation
from solver.linear_theory import mode_frequency, sway_elevation
from solver.particles import FLUID

from conftest import SCENES

pytestmark = pytest.mark.slow
RHO0, G, DEPTH = 1000.0, 9.81, 0.3
LENGTH = 0.6  # the hydrostatic scene's tank (m)


# The paper's scheme (C1, as the issue states the check) and two combinations of options beyond the paper
# that meet every criterion, at d0 = 0.01 and at 0.005 (docs/shortfalls.md; benchmarks/still_tank.py
# prints the full table).
STILL_TANKS = {
    "paper_C1": ["numerics.wall_pressure=neumann"],
    "exact_wall_corrected_surface_depth": [
        "numerics.wall_pressure=hydrostatic", "numerics.free_surface_gradient=corrected",
        "numerics.free_surface_depth_d0=0.5", "numerics.alpha=0.03"],
    "exact_wall_corrected_symmetric_fine": [
        "numerics.d0=0.005", "numerics.wall_pressure=hydrostatic", "numerics.free_surface_gradient=corrected",
        "numerics.pressure_gradient=symmetric", "numerics.alpha=0.02"],
}
AT_REST = {
    "paper_C1": "measured 0.11-0.14 sqrt(g d) at d0 = 0.01, carried by the free-surface rows (rms 0.094 m/s in the "
                "top two rows, 0.018 m/s inside; docs/shortfalls.md)",
}


@pytest.fixture(scope="module", params=list(STILL_TANKS))
def hydrostatic(request):
    ds = run(load_scene(SCENES / "hydrostatic.yaml", ["numerics.d0=0.01", *STILL_TANKS[request.param]]))
    ds.attrs["variant"] = request.param
    return ds


def test_hydrostatic_run_completes(hydrostatic):
    assert hydrostatic.attrs["status"] == "completed", hydrostatic.attrs["status_reason"]


@pytest.mark.parametrize("probe", ["bottom_centre", "wall_mid_depth"])
def test_hydrostatic_wall_pressure_within_3_percent(hydrostatic, probe):
    """The time mean over the last 0.5 s (the issue's criterion), not every sample."""
    ds = hydrostatic.sel(pressure_probe=probe)
    exact = RHO0 * G * (DEPTH - float(ds.probe_y))
    mean = float(ds.pressure.sel(time=slice(1.5, None)).mean())
    assert abs(mean / exact - 1) < 0.03, f"{probe}: {mean:.1f} Pa against {exact:.1f} Pa"


def test_hydrostatic_volume_within_half_percent(hydrostatic):
    drift = np.abs(hydrostatic.fluid_volume / hydrostatic.fluid_volume[0] - 1)
    assert float(drift.max()) < 0.005, float(drift.max())  # at every step, not only the last


def test_hydrostatic_particles_at_rest(hydrostatic, request):
    """The largest speed over the last 0.5 s below 1 % of sqrt(g d). The paper's scheme misses it (a
    strict xfail), but must stay within twice its measured shortfall, or the test fails outright."""
    late = hydrostatic.step_time >= float(hydrostatic.step_time[-1]) - 0.5  # the end, and the last 0.5 s
    fastest = float(hydrostatic.max_speed[late].max()) / np.sqrt(G * DEPTH)
    if hydrostatic.attrs["variant"] in AT_REST:
        assert fastest < 0.28, f"{fastest:.3f} sqrt(g d): worse than the known shortfall"
        request.applymarker(pytest.mark.xfail(strict=True, reason=AT_REST[hydrostatic.attrs["variant"]]))
    assert fastest < 0.01, f"{fastest:.4f} sqrt(g d)"


def zero_crossing_period(t, signal):
    s = signal - signal.mean()
    up = np.flatnonzero((s[:-1] < 0) & (s[1:] >= 0))
    times = t[up] - s[up] * (t[up + 1] - t[up]) / (s[up + 1] - s[up])
    return float(np.mean(np.diff(times)))


def free_oscillation_period(d0):
    # amg_pcg solves to the same tolerance as the paper's Jacobi-PCG (tests/test_runs.py), twice as fast
    scene = load_scene(SCENES / "hydrostatic.yaml", [
        f"numerics.d0={d0}", "fluid.initial_surface_amplitude=0.01", "end_time=2.9", "numerics.linear_solver=amg_pcg",
        "probes.elevation=[{name: left, x: 0.03}]", "probes.pressure=[]"])
    ds = run(scene)
    assert ds.attrs["status"] == "completed", ds.attrs["status_reason"]
    return zero_crossing_period(ds.time.values, ds.elevation.sel(gauge="left").values)


def test_free_oscillation_period_within_3_percent():
    """Measured: +4.6 % at d0 = 0.01, +0.23 % at d0 = 0.005 (two periods, zero up-crossings)."""
    period = free_oscillation_period(0.005)
    exact = 2 * np.pi / mode_frequency(1, LENGTH, DEPTH)
    assert abs(period / exact - 1) < 0.03, f"period {period:.4f} s against {exact:.4f} s"


SWAY = {"type": "sine", "amplitude": 0.003, "omega": 4.8, "file": None}  # 0.7 w1: off resonance, k zeta ~ 0.03


def water_centre_theory(times, start, length=LENGTH):
    """Linear theory's horizontal centre of the water, x_c - L/2 = (1 / (L d)) int zeta (x - L/2) dx (m)."""
    xs = np.linspace(0.0, length, 4001)
    zeta = sway_elevation(Excitation(SWAY), length, DEPTH, xs, times, start)
    return trapezoid(zeta * (xs - length / 2), xs, axis=1) / (length * DEPTH)


@pytest.fixture(scope="module", params=["tank", "lab"])
def forced_sway(request):
    times = [round(0.05 * k, 2) for k in range(1, 41)]
    motion = ", ".join(f"{k}: {v}" for k, v in SWAY.items() if v is not None)
    ds = run(load_scene(SCENES / "hydrostatic.yaml", [
        "numerics.d0=0.005", "end_time=2.0", "numerics.linear_solver=amg_pcg", "probes.pressure=[]",
        f"excitation={{{motion}, water_at_rest_in: {request.param}}}", f"output.snapshot_times={times}"]))
    assert ds.attrs["status"] == "completed", ds.attrs["status_reason"]
    fluid = ds.particle_kind.values == FLUID
    return request.param, ds.snapshot_time.values, ds.particle_x.values[:, fluid].mean(axis=1) - LENGTH / 2


def test_forced_sway_moves_the_water_as_linear_theory(forced_sway):
    """The tank frame's inertial force and the start condition, through the water's centre of mass (an
    integral, blind to the surface particles' hopping, which swamps a gauge at this amplitude).
    Measured over the 2 s: 4.9 % (tank) and 3.2 % (lab) rms of the largest excursion (2.3 and 3.3 mm),
    and 24 % and 32 % against the other start's theory; allowed 10 %, the first mode's +0.23 % period
    error at d0 = 0.005 alone shifting the phase by 3 % over 2 s."""
    start, t, xc = forced_sway
    for theory in ("tank", "lab"):
        lin = water_centre_theory(t, theory)
        rms = np.sqrt(np.mean((xc - lin) ** 2)) / np.abs(lin).max()
        if theory == start:
            assert rms < 0.10, f"water at rest in the {start} frame: {rms:.1%} from linear theory"
        else:
            assert rms > 0.20, f"the run cannot tell the {start} start from the {theory} start ({rms:.1%})"
