"""Checkpoint and resume, and determinism across thread counts."""
import pickle

import numba
import numpy as np
import pytest
import xarray as xr

from solver import load_scene, run

from conftest import SCENES

OVERRIDES = ["numerics.d0=0.02", "end_time=0.3", "output.snapshot_times=[0.3]"]
COMPARED = ["pressure", "elevation", "body_x", "body_y", "body_angle", "pcg_iterations", "fluid_volume",
            "particle_x", "particle_p"]


@pytest.fixture(scope="module")
def uninterrupted():
    return run(load_scene(SCENES / "C_floating_body.yaml", OVERRIDES))


def test_stopped_run_resumes_to_the_uninterrupted_result(tmp_path, uninterrupted):
    scene = load_scene(SCENES / "C_floating_body.yaml", OVERRIDES)
    checkpoint = tmp_path / "run.checkpoint"
    first = run(scene, checkpoint=checkpoint, max_steps=137)
    assert first.attrs["status"] == "stopped" and checkpoint.is_file()
    resumed = run(scene, checkpoint=checkpoint)
    assert resumed.attrs["status"] == "completed" and not checkpoint.exists()
    assert resumed.attrs["n_steps"] == uninterrupted.attrs["n_steps"]
    for name in COMPARED:
        xr.testing.assert_equal(resumed[name], uninterrupted[name])


def test_amg_pcg_run_resumes_to_the_uninterrupted_result(tmp_path, monkeypatch):
    """The checkpoint keeps amg_pcg's reused hierarchy and its age: stopped mid-hierarchy (step 37 of
    its 50), the run resumes to the same bits; rebuilt at the resume instead, it would not."""
    from solver.linsolve import AmgPCG

    scene = load_scene(SCENES / "E_free_sloshing.yaml", ["numerics.d0=0.02", "end_time=0.12",
                                                        "numerics.linear_solver=amg_pcg", "output.snapshot_times=[]"])
    whole = run(scene)

    def stopped_and_resumed(name):
        checkpoint = tmp_path / name
        run(scene, checkpoint=checkpoint, max_steps=37)
        return run(scene, checkpoint=checkpoint)

    resumed = stopped_and_resumed("kept.checkpoint")
    for name in ("pressure", "elevation", "pcg_iterations", "pcg_residual", "kinetic_energy"):
        xr.testing.assert_equal(resumed[name], whole[name])
    monkeypatch.setattr(AmgPCG, "checkpointed", ())
    rebuilt = stopped_and_resumed("rebuilt.checkpoint")
    assert not rebuilt["pcg_residual"].equals(whole["pcg_residual"])


def test_checkpoint_of_another_scene_is_not_used(tmp_path, uninterrupted):
    checkpoint = tmp_path / "run.checkpoint"
    run(load_scene(SCENES / "C_floating_body.yaml", OVERRIDES + ["numerics.alpha=0.2"]), checkpoint=checkpoint,
        max_steps=50)
    with pytest.warns(UserWarning, match="another scene"):
        fresh = run(load_scene(SCENES / "C_floating_body.yaml", OVERRIDES), checkpoint=checkpoint)
    xr.testing.assert_equal(fresh.pressure, uninterrupted.pressure)


def test_checkpoint_of_other_solver_code_is_not_used(tmp_path, uninterrupted, monkeypatch):
    """A run killed before a change to the solver and resumed after it would mix two versions."""
    import solver.checkpoint

    checkpoint = tmp_path / "run.checkpoint"
    scene = load_scene(SCENES / "C_floating_body.yaml", OVERRIDES)
    run(scene, checkpoint=checkpoint, max_steps=50)
    monkeypatch.setattr(solver.checkpoint, "code_key", lambda: "the solver after an edit")
    with pytest.warns(UserWarning, match="other solver code"):
        fresh = run(scene, checkpoint=checkpoint)
    xr.testing.assert_equal(fresh.pressure, uninterrupted.pressure)
    assert fresh.attrs["time_reached"] == uninterrupted.attrs["time_reached"]


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="needs two numba threads")
def test_same_result_with_one_and_two_threads(uninterrupted):
    before = numba.get_num_threads()
    try:
        numba.set_num_threads(1 if before > 1 else 2)
        other = run(load_scene(SCENES / "C_floating_body.yaml", OVERRIDES))
    finally:
        numba.set_num_threads(before)
    assert other.attrs["numba_threads"] != uninterrupted.attrs["numba_threads"]
    for name in COMPARED:
        xr.testing.assert_equal(other[name], uninterrupted[name])


def test_sigterm_mid_run_checkpoints_and_resumes(tmp_path, uninterrupted):
    """SIGTERM (what Snakemake and SLURM send) mid-run: exit 130 with the checkpoint and no output, then
    the same command resumes to the uninterrupted result."""
    import os
    import signal
    import subprocess
    import sys
    import time

    output, checkpoint = tmp_path / "run.nc", tmp_path / "run.nc.checkpoint"
    command = [sys.executable, "-m", "solver", "run", str(SCENES / "C_floating_body.yaml"), "--output", str(output),
               "--no-progress", "--checkpoint-every", "0"] + [arg for o in OVERRIDES for arg in ("--set", o)]
    env = {**os.environ, "PYTHONPATH": str(SCENES.parent.parent)}
    process = subprocess.Popen(command, env=env, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not checkpoint.exists() and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)  # the checkpoint appears at the first output time: the loop is running
    process.send_signal(signal.SIGTERM)
    _, stderr = process.communicate(timeout=120)
    assert process.returncode == 130, stderr
    assert checkpoint.exists() and not output.exists()
    resumed = subprocess.run(command, env=env, capture_output=True, text=True, timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    with xr.open_dataset(output) as ds:
        assert ds.attrs["status"] == "completed"
        for name in COMPARED:
            assert name in ds, name
            np.testing.assert_array_equal(ds[name].values, uninterrupted[name].values, err_msg=name)
    assert not checkpoint.exists()


def test_signal_handler_defers_the_stop_to_the_run_loop():
    """The handler only records the signal (raising inside it once surfaced in a numba kernel as a
    SystemError, measured on an 85 s run: the run ended as failed, without a fresh checkpoint); the loop
    raises at its next output time; a second signal interrupts at once."""
    import signal

    from solver.runner import _StopRequest

    request = _StopRequest()
    request.check()  # nothing pending
    request.handler(signal.SIGTERM, None)
    with pytest.raises(KeyboardInterrupt):
        request.check()
    with pytest.raises(KeyboardInterrupt):
        request.handler(signal.SIGTERM, None)


E_TINY = ["numerics.d0=0.03", "end_time=0.05"]


def test_a_snapshot_at_a_sample_time_is_one_output_time():
    """2.8 s is a snapshot of scene B and, as 28 x 0.1 = 2.8000000000000003, a sample: one target, not two
    a round-off apart (collect then refused the run's duplicate time)."""
    from solver.runner import output_times

    _, targets = output_times(load_scene(SCENES / "B_low_fill.yaml"))
    assert np.all(np.diff(targets) > 1e-9)
    ds = run(load_scene(SCENES / "E_free_sloshing.yaml", E_TINY + ["output.snapshot_times=[0.03]",
                                                                    "output.sample_interval=0.01"]))
    assert np.all(np.diff(ds.time.values) > 0) and ds.time.size == 6 and ds.snapshot_time.size == 1


def test_snapshots_at_sample_times_leave_the_run_unchanged():
    """The study's stability variants reuse a study run that differs only by such snapshots
    (workflow/scripts/study.py, same_simulation): the time steps and every recorded value are the same."""
    scene = E_TINY + ["output.sample_interval=0.01"]
    plain = run(load_scene(SCENES / "E_free_sloshing.yaml", scene + ["output.snapshot_times=[]"]))
    snapped = run(load_scene(SCENES / "E_free_sloshing.yaml", scene + ["output.snapshot_times=[0.02, 0.04]"]))
    assert snapped.snapshot_time.size == 2
    for name in ["time", "step_time", "dt", "pressure", "elevation", "pcg_iterations", "fluid_volume"]:
        xr.testing.assert_identical(snapped[name], plain[name])


def test_stop_on_an_output_time_resumes_without_losing_it(tmp_path):
    """max_steps ending exactly on a sample and snapshot time (dt = dt_max = 1e-3 s, 20 steps = 0.02 s)."""
    scene = load_scene(SCENES / "E_free_sloshing.yaml", E_TINY + ["output.snapshot_times=[0.02]"])
    full = run(scene)
    checkpoint = tmp_path / "edge.checkpoint"
    first = run(scene, checkpoint=checkpoint, max_steps=20)
    assert first.attrs["status"] == "stopped" and abs(first.attrs["time_reached"] - 0.02) < 1e-12
    again = run(scene, checkpoint=checkpoint, max_steps=20)  # max_steps counts all steps: none more
    assert again.attrs["status"] == "stopped" and again.attrs["n_steps"] == 20
    xr.testing.assert_equal(again["time"], first["time"])
    resumed = run(scene, checkpoint=checkpoint)
    for name in ["time", "snapshot_time", "pressure", "elevation", "particle_x"]:
        xr.testing.assert_equal(resumed[name], full[name])


def test_a_second_signal_mid_step_keeps_the_consistent_checkpoint(tmp_path, monkeypatch):
    """A second SIGTERM arriving inside a step interrupts at once and saves nothing: the checkpoint of
    the last output time before it stays (checkpoints every output time here), and the run resumed
    from it equals the uninterrupted one. Saving mid-step put one step's velocities beside the previous
    step's positions."""
    import os
    import signal

    import solver.simulation as simulation

    scene = load_scene(SCENES / "E_free_sloshing.yaml", E_TINY + ["output.snapshot_times=[]"])
    full = run(scene)
    calls = [0]
    real = simulation.collisions

    def signalling(*args):
        calls[0] += 1
        hits = real(*args)
        if calls[0] in (15, 16):  # the second arrives in step 16, between its velocity and position updates
            os.kill(os.getpid(), signal.SIGTERM)
        return hits

    monkeypatch.setattr(simulation, "collisions", signalling)
    checkpoint = tmp_path / "sig.checkpoint"
    with pytest.raises(KeyboardInterrupt):
        run(scene, checkpoint=checkpoint, checkpoint_every=0.0)
    monkeypatch.setattr(simulation, "collisions", real)
    with open(checkpoint, "rb") as f:
        kept = pickle.load(f)
    assert 0 < kept["n_steps"] < 15, kept["n_steps"]  # an output time before the signals, not step 16
    resumed = run(scene, checkpoint=checkpoint)
    for name in ["pressure", "elevation"]:
        xr.testing.assert_equal(resumed[name], full[name])


def test_a_resumed_run_is_costed_whole(tmp_path):
    """Snakemake's benchmark file of a resumed job covers only its last start; the collected job wall
    time (the cost tables and error_vs_walltime) takes the solver's cumulative wall time when larger."""
    import sys

    from conftest import ROOT
    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
    import collect
    from solver.output import write_atomic

    scene = load_scene(SCENES / "E_free_sloshing.yaml", E_TINY + ["output.snapshot_times=[]"])
    ds = run(scene)
    ds.attrs["wall_time_s"] = 3600.0  # as if most of the run had happened before the last start
    write_atomic(ds, tmp_path / "run.nc")
    bench = tmp_path / "run.benchmark.tsv"
    bench.write_text("s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
                     "12.5\t0:00:12\t400\t600\t300\t350\t0\t1\t95\t11.9\n")
    out, _ = collect.reduce_run(tmp_path / "run.nc", bench, {}, collect.time_base(0.05, 0.01))
    assert float(out["benchmark_wall_time"]) == 3600.0
    ds.attrs["wall_time_s"] = 2.0  # an uninterrupted run: the job (imports, compilation) takes longer
    write_atomic(ds, tmp_path / "run.nc")
    out, _ = collect.reduce_run(tmp_path / "run.nc", bench, {}, collect.time_base(0.05, 0.01))
    assert float(out["benchmark_wall_time"]) == 12.5


def test_the_progress_bar_of_a_resumed_run_counts_from_its_checkpoint():
    """The bar starts at the checkpoint's time and its rate counts this process's steps (it once
    divided every step since t = 0 by the time since the resume: 526 steps/s for a run making 19)."""
    import time
    from types import SimpleNamespace

    from solver.runner import _advance, _progress

    sim = SimpleNamespace(t=5.0, n_steps=1000)
    bar = _progress({"end_time": 10.0, "name": "resumed"}, sim)
    sim.t, sim.n_steps = 5.5, 1020
    _advance(bar, sim, {"dt": 1e-3, "pcg_iterations": 7}, time.perf_counter() - 2.0, 1000)
    assert bar.format_dict["initial"] == 5.0 and bar.n == pytest.approx(5.5)
    assert bar.postfix.startswith("10.0 steps/s")  # 20 steps in 2 s
    bar.close()
