"""Smoke runs of every scene and wall condition, run status on failure, and the netCDF output."""
import ctypes
import ctypes.util
import os
import platform
import subprocess
import sys

import numpy as np
import pytest
import xarray as xr
from threadpoolctl import threadpool_limits

from solver import load_scene, run
from solver.jit import blas_threads
from solver.simulation import Simulation

from conftest import ROOT, SCENES

PAPER_SCENES = ["A_high_fill", "B_low_fill", "C_floating_body", "D_baffle", "E_free_sloshing"]


@pytest.mark.parametrize("wall", ["neumann", "dirichlet", "hydrostatic"])
@pytest.mark.parametrize("name", PAPER_SCENES)
def test_scene_runs_a_few_steps(name, wall):
    scene = load_scene(SCENES / f"{name}.yaml", ["numerics.d0=0.02", f"numerics.wall_pressure={wall}",
                                                 "end_time=0.02", "output.snapshot_times=[]"])
    ds = run(scene)
    assert ds.attrs["status"] == "completed", ds.attrs["status_reason"]
    assert ds.attrs["n_steps"] >= 10
    assert np.all(np.isfinite(ds.pressure)) and np.all(np.isfinite(ds.elevation))
    assert ("density_ratio" in ds.coords) == (scene["body"] is not None)
    assert ("body_x" in ds) == (scene["body"] is not None)


def test_output_is_self_describing(tmp_path):
    path = tmp_path / "run.nc"
    out = subprocess.run([sys.executable, "-m", "solver", "run", str(SCENES / "C_floating_body.yaml"),
                          "--set", "numerics.d0=0.02", "--set", "end_time=0.03",
                          "--set", "output.snapshot_times=[0.03]", "--no-progress", "-o", str(path)],
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    ds = xr.open_dataset(path)
    assert ds.attrs["Conventions"].startswith("CF") and "10.1155/2014/765741" in ds.attrs["references"]
    for name, var in {**ds.data_vars, **ds.coords}.items():
        if var.dtype.kind == "f":
            assert "units" in var.attrs and "long_name" in var.attrs, name
    assert ds.time.attrs["units"] == "s"
    assert ds.sizes["snapshot"] == 1 and ds.sizes["particle"] == ds.attrs["n_particles"]
    assert float(ds.density_ratio) == 0.52
    assert not list(tmp_path.glob(".*.tmp"))
    mask = os.umask(0)
    os.umask(mask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~mask  # readable as any file the user writes, not 0600


def test_a_run_steps_with_one_blas_thread_and_gives_the_others_back(monkeypatch):
    """OpenBLAS's spinning worker slows a run beside another job nearly threefold (solver.jit.one_blas_thread)."""
    seen = []
    step = Simulation.step
    monkeypatch.setattr(Simulation, "step", lambda self, t: seen.append(blas_threads()) or step(self, t))
    scene = load_scene(SCENES / "E_free_sloshing.yaml", ["numerics.d0=0.02", "output.snapshot_times=[]"])
    with threadpool_limits(limits=2, user_api="blas"):
        outside = blas_threads()
        ds = run(scene, max_steps=3)
        after = blas_threads()
    if outside < 2:
        pytest.skip("BLAS allows one thread only here")
    assert seen == [1, 1, 1] and ds.attrs["blas_threads"] == 1
    assert after == outside


class _MallInfo2(ctypes.Structure):
    _fields_ = [(name, ctypes.c_size_t) for name in
                ("arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks", "fsmblks", "uordblks", "fordblks", "keepcost")]


@pytest.mark.skipif(platform.libc_ver()[0] != "glibc", reason="the setting is glibc's malloc's")
def test_a_run_keeps_the_memory_a_step_frees():
    """After a run has started (solver.jit.keep_freed_memory), an array of a step's size comes from the
    heap, not from a fresh mapping, and its memory stays in the heap once freed, so the next step's
    arrays reuse pages that have already been touched."""
    libc = ctypes.CDLL(ctypes.util.find_library("c"))
    if not hasattr(libc, "mallinfo2"):
        pytest.skip("glibc older than 2.33 (no mallinfo2)")
    libc.mallinfo2.restype = _MallInfo2
    scene = load_scene(SCENES / "E_free_sloshing.yaml", ["numerics.d0=0.02", "output.snapshot_times=[]"])
    ds = run(scene, max_steps=2)
    assert ds.attrs["malloc_keeps_freed_memory"] == "True"
    mapped = libc.mallinfo2().hblkhd
    pair_data = np.ones(2_000_000)  # 16 MB
    assert libc.mallinfo2().hblkhd == mapped
    del pair_data
    assert libc.mallinfo2().fordblks >= 16_000_000


def test_pcg_iteration_cap_stops_the_run_as_diverged():
    scene = load_scene(SCENES / "E_free_sloshing.yaml", ["numerics.d0=0.02", "numerics.pcg_max_iterations=1",
                                                         "output.snapshot_times=[]", "end_time=0.05"])
    ds = run(scene)
    assert ds.attrs["status"] == "diverged"
    assert "did not converge" in ds.attrs["status_reason"]


def test_particle_leaving_the_tank_stops_the_run(monkeypatch):
    def into_the_wall(sim):
        sim.particles.x[0] = -0.05

    ds = tripped(monkeypatch, change=into_the_wall)
    assert ds.attrs["status"] == "diverged" and "crossed the tank walls" in ds.attrs["status_reason"]
    assert ds.attrs["time_reached"] < 0.01


def test_cli_exit_code_for_a_diverged_run(tmp_path):
    out = subprocess.run([sys.executable, "-m", "solver", "run", str(SCENES / "E_free_sloshing.yaml"),
                          "--set", "numerics.d0=0.02", "--set", "numerics.pcg_max_iterations=1",
                          "--set", "output.snapshot_times=[]", "--no-progress", "-o", str(tmp_path / "x.nc")],
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 3 and "did not converge" in out.stderr
    assert xr.open_dataset(tmp_path / "x.nc").attrs["status"] == "diverged"


def test_progress_bar_in_a_log_redraws_at_its_own_pace(capsys, monkeypatch):
    """Written to a file or a pipe (not a terminal), the bar redraws every LOG_REFRESH_S of wall time, not
    every 20 steps as its postfix used to force: a 200-step run writes its first and last state only."""
    import solver.runner

    monkeypatch.setattr(solver.runner, "LOG_REFRESH_S", 3600.0)
    scene = load_scene(SCENES / "E_free_sloshing.yaml", ["numerics.d0=0.02", "end_time=0.2",
                                                         "output.snapshot_times=[]"])
    ds = run(scene, progress=True)
    assert ds.attrs["status"] == "completed" and ds.sizes["step"] >= 200
    err = capsys.readouterr().err
    assert 1 <= err.count("s sim") <= 3 and "0.200/0.200 s sim" in err


def test_progress_bar_on_a_terminal_redraws_every_tenth_of_a_second():
    import io

    from solver.runner import _progress

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    scene = load_scene(SCENES / "E_free_sloshing.yaml", ["numerics.d0=0.02"])
    bar = _progress(scene, Simulation(scene), stream=Terminal())
    assert bar.mininterval == 0.1
    bar.close()


def tripped(monkeypatch=None, overrides=(), change=None, name="E_free_sloshing", d0=0.02):
    """Run a short scene, after ``change(sim)`` has tampered with the fresh simulation."""
    scene = load_scene(SCENES / f"{name}.yaml", [f"numerics.d0={d0}", "end_time=0.05", "output.snapshot_times=[]",
                                                 *overrides])
    if change is not None:
        original = Simulation.__init__

        def init(self, sc):
            original(self, sc)
            change(self)

        monkeypatch.setattr(Simulation, "__init__", init)
    return run(scene)


def test_nan_stops_the_run(monkeypatch):
    def poison(sim):
        sim.particles.u[5] = np.nan

    ds = tripped(monkeypatch, change=poison)
    assert ds.attrs["status"] == "diverged" and "NaN" in ds.attrs["status_reason"]


def test_density_error_threshold_stops_the_run():
    ds = tripped(overrides=["numerics.max_density_error=1e-6"])
    assert ds.attrs["status"] == "diverged" and "density error" in ds.attrs["status_reason"]
    assert "numerics.max_density_error" in ds.attrs["status_reason"]


def test_time_step_floor_stops_the_run():
    ds = tripped(overrides=["numerics.dt_min=0.01"])
    assert ds.attrs["status"] == "diverged" and "numerics.dt_min" in ds.attrs["status_reason"]
    assert ds.attrs["n_steps"] == 0


def test_energy_growing_without_input_stops_the_run(monkeypatch):
    def kick(sim):  # a velocity field that the start energy does not know of
        sim.energy0 = sim.mechanical_energy()
        sim.particles.v[sim.fluid] += 0.5

    ds = tripped(monkeypatch, ["numerics.max_energy_gain=1e-3"], change=kick)
    assert ds.attrs["status"] == "diverged" and "numerics.max_energy_gain" in ds.attrs["status_reason"]


def test_energy_balance_of_a_still_tank_is_dissipative():
    ds = tripped(overrides=["excitation.type=none", "end_time=0.2"])
    assert ds.attrs["status"] == "completed"
    assert float(ds.tank_work.max()) == 0.0
    assert float(ds.energy_gain.max()) <= 0.0, float(ds.energy_gain.max())


def test_linear_solvers_give_the_same_run():
    runs = {name: run(load_scene(SCENES / "E_free_sloshing.yaml", [
        "numerics.d0=0.02", "end_time=0.1", "output.snapshot_times=[]", f"numerics.linear_solver={name}"]))
        for name in ("jacobi_pcg", "amg_pcg")}
    np.testing.assert_allclose(runs["amg_pcg"].pressure, runs["jacobi_pcg"].pressure, rtol=0, atol=1e-3)
    assert float(runs["amg_pcg"].pcg_iterations.mean()) < float(runs["jacobi_pcg"].pcg_iterations.mean())


def test_particle_inside_the_baffle_stops_the_run(monkeypatch):
    def into_baffle(sim):
        sim.particles.x[0], sim.particles.y[0] = 0.30, 0.05

    ds = tripped(monkeypatch, change=into_baffle, name="D_baffle", d0=0.01)
    assert ds.attrs["status"] == "diverged" and "into the baffle" in ds.attrs["status_reason"]


def test_particle_inside_the_body_stops_the_run(monkeypatch):
    def into_body(sim):
        sim.particles.x[0], sim.particles.y[0] = sim.body.center

    ds = tripped(monkeypatch, change=into_body, name="C_floating_body")
    assert ds.attrs["status"] == "diverged" and "into the body" in ds.attrs["status_reason"]


def test_snapshot_density_belongs_to_its_positions():
    """A snapshot's rho is the summation density of the positions it shows (it was the density of the
    positions the last step started from)."""
    from solver.simulation import Simulation

    scene = load_scene(SCENES / "A_high_fill.yaml", ["numerics.d0=0.02", "end_time=0.05",
                                                     "output.snapshot_times=[0.05]"])
    ds = run(scene)
    sim = Simulation(scene)
    sim.particles.x[:] = ds.particle_x.values[-1]
    sim.particles.y[:] = ds.particle_y.values[-1]
    np.testing.assert_allclose(ds.particle_rho.values[-1], sim.summation_density(), rtol=0, atol=1e-9)


@pytest.mark.parametrize("motion, start, expected", [
    ("{type: sine, amplitude: 0.004, omega: 7.4}", "lab", -0.004 * 7.4),  # at rest in the lab: -X'(0) in the tank
    ("{type: sine, amplitude: 0.004, omega: 7.4}", "tank", 0.0),
    ("{type: one_minus_cos, amplitude: 0.005, omega: 6.85}", "lab", 0.0),  # X'(0) = 0: both starts agree
])
def test_water_starts_at_rest_in_the_frame_asked(motion, start, expected):
    scene = load_scene(SCENES / "C_floating_body.yaml", [
        "numerics.d0=0.02", f"excitation={motion}", f"excitation.water_at_rest_in={start}"])
    sim = Simulation(scene)
    np.testing.assert_array_equal(sim.particles.u[sim.mobile], expected)  # water and body
    assert np.all(sim.particles.u[sim.wall] == 0) and np.all(sim.particles.v == 0)
    assert sim.body.velocity[0] == pytest.approx(expected, abs=1e-15)  # the rigid projection's round-off
    assert sim.body.omega == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("gradient, status", [("plain", "diverged"), ("corrected", "completed")])
def test_thin_layer_start_up(gradient, status):
    """The 5 % fill of the stability study (3 layers): with the paper's plain gradient the surface row,
    held by half the gradient it needs, falls onto the one below, the whole surface loses its p = 0
    flag within a step or two and the nearly singular PPE throws the water up (0.061 s, README
    stability section); the corrected surface gradient holds the row up (5 s measured)."""
    ds = run(load_scene(SCENES / "E_free_sloshing.yaml", [
        "fluid.fill_depth=0.03", "excitation.omega=2.829", "end_time=0.3", "output.snapshot_times=[]",
        f"numerics.free_surface_gradient={gradient}"]))
    assert ds.attrs["status"] == status, ds.attrs["status_reason"]
    if status == "diverged":
        assert "energy" in ds.attrs["status_reason"]
        assert ds.n_free_surface.values[0] == 60 and ds.n_free_surface.values[-1] < 10
