"""The Snakemake study: configs validate, the DAG holds exactly the applicable runs, config errors stop
it before any job, and the smoke DAG runs end to end (collected datasets checked with xarray)."""
import re
import subprocess
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml

from solver.linear_theory import mode_frequency

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
import study  # noqa: E402

CONFIG = ROOT / "config" / "config.yaml"
SMOKE = ROOT / "config" / "smoke.yaml"
EXPECTED_FULL = {"A": 4, "B": 4, "C": 12, "D": 4, "E": 4, "hydrostatic": 4,
                 "dambreak_koshizuka": 6, "dambreak_lobovsky": 6, "dambreak_buchner": 4, "bouscasse_sway": 2}
BODY_SCENES = {"C"}


def snakemake(*args, timeout=900):
    return subprocess.run(["snakemake", *args], cwd=ROOT, capture_output=True, text=True, timeout=timeout)


def dry_run_jobs(*configfiles, extra=()):
    """``{rule: [wildcards line, ...]}`` of a forced dry run."""
    args = ["-n", "--forceall", "--nolock", *extra]
    if configfiles:
        args += ["--configfile", *map(str, configfiles)]
    out = snakemake(*args)
    assert out.returncode == 0, out.stdout + out.stderr
    jobs, rule = {}, None
    for line in (out.stdout + out.stderr).splitlines():
        m = re.match(r"^(?:local)?rule (\w+):", line)
        if m:
            rule = m.group(1)
            jobs.setdefault(rule, [])
        m = re.match(r"^\s+wildcards: (.*)$", line)
        if m and rule:
            jobs[rule].append(m.group(1))
    return jobs


def simulate_runs(jobs):
    return [w.split("run=")[1].split(",")[0] for w in jobs.get("simulate", [])]


@pytest.mark.parametrize("files", [[CONFIG], [CONFIG, SMOKE]], ids=["config", "smoke"])
def test_config_validates(files):
    config = study.validate_config(study.load_config(*files))
    assert study.config_errors(study.load_config(*files)) == []
    table = study.run_table(config)
    assert len(table) > 0


def test_run_table_axes_follow_the_scenes():
    config = study.validate_config(study.load_config(CONFIG))
    table = study.main_runs(study.run_table(config))
    assert table.groupby("scene").size().to_dict() == EXPECTED_FULL
    assert len(table[table["scene"].isin(list("ABCDE"))]) == 28
    assert table.loc[table["scene"] != "C", "beta"].isna().all()
    assert sorted(table.loc[table["scene"] == "C", "beta"].unique()) == [0.52, 1.0, 1.25]
    assert "scene~C/bc~neumann/d0~0.005/beta~0.52" in table.index
    assert "scene~A/bc~dirichlet/d0~0.01" in table.index


def test_validation_scenes_take_their_own_resolutions():
    """config/validation.yaml: each experiment at the d0 its catalogue entry lists, with C1 and C2."""
    config = study.validate_config(study.load_config(CONFIG, ROOT / "config" / "validation.yaml"))
    table = study.main_runs(study.run_table(config))
    d0s = {scene: sorted(set(rows["d0"])) for scene, rows in table.groupby("scene")}
    assert d0s == {"dambreak_koshizuka": [0.0073, 0.00973, 0.0146], "dambreak_lobovsky": [0.005, 0.01, 0.02],
                   "dambreak_buchner": [0.01, 0.02], "bouscasse_sway": [0.005]}
    assert set(table["bc"]) == {"neumann", "dirichlet"} and len(table) == 18
    assert study.experiment_specs(config, "dambreak_koshizuka")["front"]["value_scale"] == 0.146


@pytest.mark.parametrize("option", sorted((ROOT / "config" / "options").glob("*.yaml")), ids=lambda p: p.stem)
def test_option_configs_run_the_validation_scenes_once_each(option):
    """config/options/*.yaml: one wall condition, each validation scene at its own d0s, own results folder."""
    config = study.validate_config(study.load_config(CONFIG, ROOT / "config" / "validation.yaml", option))
    table = study.main_runs(study.run_table(config))
    assert len(table) == 9 and table["bc"].nunique() == 1
    assert config["results_dir"] == f"results/options/{option.stem}"


def test_the_other_tank_reading_is_resonant_and_moves_the_body_and_baffle_with_the_tank():
    """config/tank_052.yaml: C, D and E in the square tank whose first mode is the stated 7.4 rad/s."""
    config = study.validate_config(study.load_config(CONFIG, ROOT / "config" / "tank_052.yaml"))
    table = study.main_runs(study.run_table(config))
    assert table.groupby("scene").size().to_dict() == {"C": 6, "D": 2, "E": 2}
    assert set(table["bc"]) == {"neumann"} and config["results_dir"] == "results/tank052"
    for run_id, row in table.iterrows():
        scene = study.resolve_scene(config, row["scene"], study.run_params(table, run_id))
        length, depth = scene["tank"]["length"], scene["fluid"]["fill_depth"]
        assert (length, scene["tank"]["height"], depth) == (0.52, 0.52, 0.26), run_id
        assert mode_frequency(1, length, depth) == pytest.approx(scene["excitation"]["omega"], rel=0.005)
        if row["scene"] == "C":
            assert scene["body"]["center"] == [length / 2, depth]
        if row["scene"] == "D":
            assert scene["baffle"]["x"] == length / 2
    # the study's reading: the 0.6 m tank, 7.4 rad/s 8 % above its first mode
    ours = study.resolve_scene(study.validate_config(study.load_config(CONFIG)), "E", {"bc": "neumann", "d0": 0.01})
    first_mode = mode_frequency(1, ours["tank"]["length"], ours["fluid"]["fill_depth"])
    assert (ours["tank"]["length"], first_mode / ours["excitation"]["omega"]) == (0.6, pytest.approx(0.928, abs=0.001))


def test_dry_run_lists_exactly_the_applicable_runs():
    runs = simulate_runs(dry_run_jobs())
    assert len(runs) == len(set(runs))
    per_scene = Counter(r.split("/")[0].removeprefix("scene~") for r in runs)
    assert dict(per_scene) == EXPECTED_FULL
    assert sum(per_scene[s] for s in "ABCDE") == 28
    for run in runs:
        scene = run.split("/")[0].removeprefix("scene~")
        assert ("/beta~" in run) == (scene in BODY_SCENES), run


def test_a_variant_repeating_a_study_run_is_not_simulated_twice():
    """The stability study's 85 s B pair is the study's scene B at d0 = 0.01: it reads those two runs
    (the dry runs of tests/test_stability_study.py check that the DAG simulates neither)."""
    config = study.validate_config(study.load_config(CONFIG))
    assert study.run_table(config)["same_as"].dropna().to_dict() == {
        "stability/B_C1": "scene~B/bc~neumann/d0~0.01", "stability/B_C2": "scene~B/bc~dirichlet/d0~0.01"}
    config["sweep"]["d0"] = [0.005]  # no study run at the stability d0: every variant is its own run
    assert study.run_table(config)["same_as"].isna().all()


def test_scene_hash_follows_what_the_run_simulates(tmp_path):
    """The simulate rules' scene_hash param (Snakemake reruns a run whose params changed): it changes with
    the config's settings for a scene and with its motion file's content, not with its free text or the
    motion file's place."""
    import shutil

    config = study.validate_config(study.load_config(CONFIG))
    config["run_scenes"] = ["A", "tanker_braking"]
    config["stability"]["run_variants"] = []
    table = study.run_table(config)
    base, on_a = table["scene_hash"], table["scene"] == "A"
    assert base.notna().all() and base.is_unique and on_a.any() and not on_a.all()
    config["scenes"]["A"]["set"] = {"numerics.alpha": 0.05}
    changed = study.run_table(config)["scene_hash"]
    assert (changed[on_a] != base[on_a]).all() and (changed[~on_a] == base[~on_a]).all()

    def tanker_hashes():
        return study.run_table(config)["scene_hash"][~on_a]

    scene = yaml.safe_load((ROOT / "config" / "scenes" / "tanker_braking.yaml").read_text())
    motion = tmp_path / "motion.csv"
    shutil.copy(ROOT / "config" / "scenes" / "motions" / "tanker_braking.csv", motion)
    scene["excitation"]["file"] = str(motion)
    (tmp_path / "tank.yaml").write_text(yaml.safe_dump(scene))
    config["scenes"]["tanker_braking"]["file"] = str(tmp_path / "tank.yaml")
    assert (tanker_hashes() == base[~on_a]).all()  # the same content elsewhere
    scene["description"] = "a new description"
    (tmp_path / "tank.yaml").write_text(yaml.safe_dump(scene))
    assert (tanker_hashes() == base[~on_a]).all()
    lines = motion.read_text().splitlines()
    last_t, last_x = lines[-1].split(",")
    motion.write_text("\n".join(lines[:-1] + [f"{last_t},{float(last_x) + 1e-3}"]) + "\n")
    assert (tanker_hashes() != base[~on_a]).all()


def test_same_simulation_needs_the_same_time_steps():
    base = study.validate_config(study.load_config(CONFIG))
    variant = study.resolve_scene(base, "B", {}, "B_C1")
    twin = study.resolve_scene(base, "B", {"bc": "neumann", "d0": 0.01})
    assert twin["output"]["snapshot_times"] and study.same_simulation(variant, twin)
    off_grid = {**twin, "output": {**twin["output"], "snapshot_times": [0.505]}}  # a step would land on it
    assert not study.same_simulation(variant, off_grid)
    other = {**twin, "numerics": {**twin["numerics"], "alpha": 0.2}}
    assert not study.same_simulation(variant, other)


def test_dry_run_with_the_slurm_profile():
    out = snakemake("-n", "--forceall", "--nolock", "--profile", "profiles/slurm")
    assert out.returncode == 0, out.stdout + out.stderr
    assert "simulate" in out.stdout


def test_smoke_dag_exercises_every_rule():
    jobs = dry_run_jobs(SMOKE)
    for rule in ("simulate", "collect", "figure_series", "figure_snapshots", "animate", "tables", "claims",
                 "validation", "predict_cost", "simulate_stability", "stability_table", "stability_figure"):
        assert jobs.get(rule) is not None, f"the smoke DAG does not run rule {rule}"
    runs = simulate_runs(jobs)
    betas = {r.split("beta~")[1] for r in runs if "beta~" in r}
    assert len(betas) >= 2
    assert any("bc~dirichlet" in r for r in runs)


@pytest.mark.parametrize("bad, needle", [
    ({"run_scenes": ["A", "Nope"]}, "Nope"),
    ({"sweeep": {"d0": [0.01]}}, "sweeep"),
    ({"scenes": {"A": {"axis": ["bc"]}}}, "axis"),
    ({"sweep": {"d0": [0.0, 0.01]}}, "sweep.d0"),
    ({"sweep": {"d0": [-0.01]}}, "sweep.d0"),
    ({"sweep": {"bc": ["robin"]}}, "robin"),
    ({"scenes": {"A": {"axes": ["bc", "d0", "beta"]}}}, "beta"),
    ({"scenes": {"A": {"file": "config/scenes/missing.yaml"}}}, "missing.yaml"),
    ({"scenes": {"A": {"sweep": {"beta": [0.5]}}}}, "sweep.beta"),
    ({"scenes": {"A": {"sweep": {"d0": [-0.01]}}}}, "-0.01"),
    ({"scenes": {"dambreak_lobovsky": {"experiments": {"sensor1": {"file": "data/reference/missing.csv"}}}}},
     "scenes.dambreak_lobovsky.experiments.sensor1.file: 'data/reference/missing.csv' does not exist"),
], ids=["unknown-scene", "misspelt-key", "misspelt-scene-key", "d0-zero", "d0-negative", "bad-bc",
        "beta-without-body", "missing-scene-file", "scene-sweep-on-undeclared-axis", "scene-sweep-d0-negative",
        "missing-experiment-file"])
def test_bad_config_stops_before_any_job(tmp_path, bad, needle):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({"results_dir": str(tmp_path / "results"), **bad}))
    out = snakemake("-n", "--nolock", "--configfile", str(CONFIG), str(path))
    text = out.stdout + out.stderr
    assert out.returncode != 0
    assert needle in text, text
    assert "rule simulate" not in text and "Job stats" not in text


@pytest.mark.slow
def test_smoke_dag_end_to_end(tmp_path):
    results = tmp_path / "results"
    args = ["--configfile", str(CONFIG), str(SMOKE), "--config", f"results_dir={results}", "--cores", "2"]
    out = snakemake(*args, timeout=1500)
    assert out.returncode == 0, out.stdout[-4000:] + out.stderr[-4000:]
    again = snakemake(*args, "-n")  # the solver fingerprint is stable: a second call has nothing to do
    assert again.returncode == 0 and "Nothing to be done" in again.stdout + again.stderr, again.stdout[-3000:]
    edit = tmp_path / "edit.yaml"  # --config would pass 0.05 as a string
    edit.write_text("metrics: {max_shift: 0.05}\n")
    edited = snakemake("--configfile", str(CONFIG), str(SMOKE), str(edit), *args[3:], "-n")
    rules = set(re.findall(r"^(?:local)?rule (\w+):", edited.stdout + edited.stderr, re.M))
    assert {"collect", "tables", "claims", "validation"} <= rules and not rules & {"simulate", "simulate_stability"}, \
        rules  # a changed setting of the post-processing reruns it, not the runs
    report = snakemake(*args, "--report", str(results / "report.html"))
    assert report.returncode == 0, report.stderr[-3000:]
    assert (results / "report.html").stat().st_size > 10_000

    config = study.validate_config(study.load_config(CONFIG, SMOKE))
    table = study.main_runs(study.run_table(config, check_scenes=False))
    for scene in config["run_scenes"]:
        path = results / "collected" / f"scene~{scene}.nc"
        with xr.open_dataset(path) as ds:
            axes = [a for a in study.AXIS_ORDER if table.loc[table["scene"] == scene, a].notna().any()]
            dims = [study.AXES[a]["dim"] for a in axes]
            assert ds.attrs["sweep_dimensions"].split() == dims
            for dim in dims + ["time", "pressure_probe", "gauge"]:
                assert dim in ds.dims, (scene, dim)
            assert ("density_ratio" in ds.dims) == (scene in BODY_SCENES)
            assert ds["pressure"].attrs["units"] == "Pa"
            assert ds["elevation"].attrs["units"] == "m"
            assert ds["time"].attrs["units"] == "s"
            for var in ("pressure", "elevation", "status", "wall_time", "benchmark_wall_time", "max_rss"):
                assert var in ds, (scene, var)
            for var in ("pressure", "elevation", "tank_displacement"):
                assert "long_name" in ds[var].attrs
            completed = ds["status"] == "completed"
            known = ds["status"].isin(["completed", "diverged", "stopped", "failed"])  # every combination ran
            assert bool(known.all()), (scene, ds["status"].values)
            for var in ("pressure", "elevation"):
                values = ds[var].where(completed)
                n_completed = int(completed.sum())
                finite = np.isfinite(values).sum().item()
                assert finite == n_completed * ds.sizes["time"] * ds[var].shape[-1], (scene, var)
            assert float(ds["max_rss"].min()) > 0
            if scene in BODY_SCENES:
                assert "body_y" in ds and ds["body_y"].attrs["units"] == "m"

    validation = pd.read_csv(results / "tables" / "validation.csv")  # the K&O front, L/5 and L/10
    assert set(validation["scene"]) == {"dambreak_koshizuka"} and len(validation) == 4
    assert validation["verdict"].isin(["within", "outside"]).all() and np.isfinite(validation["error"]).all()

    figures = [f["name"] for f in config["figures"]] + ["error_vs_walltime", "validation_vs_walltime",
                                                         "validation_dambreak_koshizuka"]
    for name in figures:
        for ext in ("png", "pdf"):
            assert (results / "figures" / f"{name}.{ext}").stat().st_size > 1000, (name, ext)
    for name in ("runs", "errors", "metrics", "claims", "cost", "cost_prediction", "validation"):
        for ext in ("csv", "md"):
            assert (results / "tables" / f"{name}.{ext}").stat().st_size > 50, (name, ext)
    gifs = list((results / "animations").rglob("*.gif"))
    assert gifs and gifs[0].stat().st_size > 1000
    for run in table.index:
        for suffix in (".nc", ".log", ".benchmark.tsv"):
            assert (results / "runs" / f"{run}{suffix}").is_file(), (run, suffix)

    claims = pd.read_csv(results / "tables" / "claims.csv")
    assert list(claims["claim"]) == list(range(1, 8))
    assert claims["verdict"].isin(["reproduced", "not reproduced", "not measurable"]).all(), claims["verdict"]
    runs_table = (results / "tables" / "runs.csv").read_text()
    assert runs_table.count("\n") == len(table) + 1

    from test_stability_study import check_stability_outputs  # the smoke's stability variants
    check_stability_outputs(results, config)


def test_solver_fingerprint_follows_the_solver_source(tmp_path):
    """The simulate rules take the fingerprint as a parameter: a changed solver reruns the runs."""
    import shutil

    copy = tmp_path / "solver"
    shutil.copytree(ROOT / "solver", copy, ignore=shutil.ignore_patterns("__pycache__"))
    original = study.solver_fingerprint(copy)
    assert original == study.solver_fingerprint(ROOT / "solver")  # caches do not count
    (copy / "__pycache__").mkdir(exist_ok=True)
    (copy / "__pycache__" / "x.cpython-311.pyc").write_bytes(b"compiled")
    assert study.solver_fingerprint(copy) == original
    with open(copy / "ppe.py", "a") as f:
        f.write("# a change\n")
    assert study.solver_fingerprint(copy) != original
    (copy / "ppe.py").write_text((ROOT / "solver" / "ppe.py").read_text())
    schema = copy / "schema" / "scene.schema.yaml"
    schema.write_text(schema.read_text().replace("default: 0.97", "default: 0.96"))
    assert study.solver_fingerprint(copy) != original


def _collected_body_scene(reached):
    """A collected scene C along density_ratio: beta 1.25 sinks to the floor by 2 s tilted by 0.1 rad, so
    that a corner touches (at 1.89 s) before its centre says it lies flat (1.99 s); the others drift down
    slowly (no dive); a run whose ``reached`` time is below 10 s stopped there as diverged (NaN
    afterwards, as collect writes it)."""
    t = np.round(np.arange(0, 10.001, 0.01), 2)
    betas = [0.52, 1.0, 1.25]
    body_y = np.array([0.30 - 0.001 * t, 0.30 - 0.001 * t, np.maximum(0.30 - 0.14 * t, 0.02)])
    body_angle = np.array([0.0 * t, 0.0 * t, 0.1 + 0.0 * t])
    elevation = np.array([[0.30 + 0.001 * k + 0.0 * t for k, _ in enumerate(betas)]])
    for k, b in enumerate(betas):
        body_y[k, t > reached[b]] = np.nan
        elevation[0, k, t > reached[b]] = np.nan
    scene = {"fluid": {"fill_depth": 0.3}, "body": {"height": 0.03, "width": 0.26}}
    return xr.Dataset(
        {"body_y": (("density_ratio", "time"), body_y),
         "body_angle": (("density_ratio", "time"), body_angle),
         "elevation": (("gauge", "density_ratio", "time"), elevation),
         "pressure": (("pressure_probe", "density_ratio", "time"), np.zeros((0, 3, t.size))),
         "time_reached": ("density_ratio", [reached[b] for b in betas]),
         "status": ("density_ratio", ["completed" if reached[b] >= 10 else "diverged" for b in betas])},
        coords={"time": t, "density_ratio": betas, "gauge": ["P4"], "pressure_probe": np.array([], dtype=str),
                "d0": 0.005},
        attrs={"scene_name": "C", "sweep_dimensions": "density_ratio", "scene": yaml.safe_dump(scene)})


def test_claims_do_not_read_a_diverged_run_as_a_result():
    """A body run that diverged at 1.41 s neither 'does not dive' nor enters a 0-10 s mean (seen at d0 = 0.005)."""
    import importlib
    claims = importlib.import_module("claims")
    config = {"select": {"bc": "neumann", "beta": 0.52}, "scenes": {"C": {"paper_end_time": 10.0}}}
    diverged = {"C": _collected_body_scene({0.52: 10.0, 1.0: 1.41, 1.25: 10.0})}
    with pytest.raises(claims.Unmeasurable, match=r"does not dive by 1\.41 s \(the run diverged at 1\.41 s\)"):
        claims.claim6(diverged, config)
    with pytest.raises(claims.Unmeasurable, match=r"beta 1 run diverged at 1\.41 s"):
        claims.claim7(diverged, config)
    complete = {"C": _collected_body_scene({0.52: 10.0, 1.0: 10.0, 1.25: 10.0})}
    measured, ok, _ = claims.claim6(complete, config)  # no dive by 10 s: a wrong behaviour, not unmeasurable
    assert not ok and "does not dive by 10 s" in measured and "touches the bottom at 1.89 s (lies flat at 1.99 s)" in measured
    measured, ok, _ = claims.claim7(complete, config)
    assert ok and "beta 1.25: 0.302 m" in measured


def test_c1_c2_claims_do_not_read_a_diverged_run_as_a_result():
    """Scene A with C2 at d0 = 0.005 diverged at 0.253 s: its P2 peak over 0.25 s is no peak of the run, so
    claims 1 and 3 are not measurable there (claim 3 had called it reproduced)."""
    import importlib
    claims = importlib.import_module("claims")
    t = np.round(np.arange(0, 10.001, 0.01), 2)
    elevation = np.array([[0.30 + 0.1 * np.sin(t), np.where(t <= 0.25, 0.30, np.nan)]])
    scene = xr.Dataset(
        {"elevation": (("gauge", "wall_pressure", "time"), elevation),
         "pressure": (("pressure_probe", "wall_pressure", "time"), 1000.0 + 0 * elevation),
         "time_reached": ("wall_pressure", [10.0, 0.253]), "status": ("wall_pressure", ["completed", "diverged"])},
        coords={"time": t, "wall_pressure": ["neumann", "dirichlet"], "gauge": ["P2"], "pressure_probe": ["P1"],
                "d0": 0.005},
        attrs={"scene_name": "A", "sweep_dimensions": "wall_pressure", "scene": "{}"})
    config = {"select": {"bc": "neumann", "beta": 0.52}, "metrics": {"smoothing_window": 0.1},
              "output": {"sample_interval": 0.01}}
    for claim in (claims.claim1, claims.claim3):
        with pytest.raises(claims.Unmeasurable, match=r"the C2 run diverged at 0\.253 s"):
            claim({"A": scene}, config)


def test_checkpoints_and_rerun_trigger_agree_on_the_solver_version(tmp_path):
    """A run that Snakemake would rerun after a solver change must not resume its old checkpoint either:
    the study's fingerprint and the checkpoint's code key change together, on an edit to a source or a
    schema file, and neither changes on a compiled cache or another file."""
    import shutil
    from solver.checkpoint import code_key, source_hash

    assert study.solver_fingerprint() == code_key()[:16]
    package = tmp_path / "solver"
    shutil.copytree(ROOT / "solver", package, ignore=shutil.ignore_patterns("__pycache__"))
    keys = [(study.solver_fingerprint(package), source_hash(package)[:16])]
    (package / "__pycache__").mkdir(exist_ok=True)
    (package / "__pycache__" / "kernels.w-1.py311.nbi").write_bytes(b"cache")
    (package / "notes.txt").write_text("not source")
    keys.append((study.solver_fingerprint(package), source_hash(package)[:16]))
    with open(package / "kernels.py", "a") as f:
        f.write("\n# an edit\n")
    keys.append((study.solver_fingerprint(package), source_hash(package)[:16]))
    with open(package / "schema" / "scene.schema.yaml", "a") as f:
        f.write("\n# an edit\n")
    keys.append((study.solver_fingerprint(package), source_hash(package)[:16]))
    assert all(a == b for a, b in keys)
    assert keys[0] == keys[1] and keys[0][0] == code_key()[:16]
    assert len({a for a, _ in keys[1:]}) == 3


def test_cost_model_does_not_extrapolate_from_one_resolution():
    """Runs of one d0 differ in particles by a few per cent across scenes: a power law through them
    once predicted 1.7e9 CPU hours for the study; their median throughput is used instead."""
    from predict_cost import throughput_model

    one = pd.DataFrame({"n": [2824, 2900, 3010], "steps": [1e4, 1e4, 1e4], "wall": [126.0, 160.0, 120.0],
                        "status": "completed"})
    rate, model = throughput_model(one, 7e4)
    assert rate(12944) == pytest.approx(2824e4 / 126.0) and "median" in model  # of 2.24, 1.81, 2.51e5
    two = pd.DataFrame({"n": [2824, 9184], "steps": [1e4, 2e4], "wall": [126.0, 9184 * 2e4 / 1.2e5],
                        "status": "completed"})
    rate, model = throughput_model(two, 7e4)
    assert rate(2824) == pytest.approx(2824e4 / 126.0) and rate(9184) == pytest.approx(1.2e5) and "fitted" in model
    assert throughput_model(one.iloc[:0], 7e4)[0](1000) == 7e4


@pytest.mark.slow
def test_your_own_tank_in_the_study(tmp_path):
    """The README's "Your own tank": the example scene (role own) added to run_scenes runs through the
    DAG, gets its time-history figure and error rows, and its braking surge piles water at the front.
    Its catalogue entry's own sample_interval (5 ms) sets its runs' sampling and its collected time base."""
    results = tmp_path / "results"
    own = tmp_path / "own.yaml"
    own.write_text(yaml.safe_dump({"results_dir": str(results), "run_scenes": ["tanker_braking"],
                                   "sweep": {"d0": [0.02, 0.015]}, "animate": [],
                                   "stability": {"run_variants": []},
                                   "scenes": {"tanker_braking": {"end_time": 0.9, "snapshot_times": [],
                                                                     "sample_interval": 0.005}}}))
    out = snakemake("--configfile", str(CONFIG), str(own), "--cores", "2", "--nolock", timeout=900)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    assert (results / "figures" / "own_tanker_braking.png").stat().st_size > 10_000
    errors = pd.read_csv(results / "tables" / "errors.csv")
    assert set(errors["probe"]) == {"front_low", "front_high", "rear", "front"}
    assert set(errors["reference"]) == {"self", "finest run"}
    with xr.open_dataset(results / "collected" / "scene~tanker_braking.nc") as ds:
        assert (ds["status"] == "completed").all()
        assert np.allclose(np.diff(ds["time"].values), 0.005)
        late = ds["elevation"].sel(time=slice(0.8, 0.9)).mean("time")  # 0.1 s after the stop; still 0.2 m
        assert (late.sel(gauge="front") > 0.3).all() and (late.sel(gauge="rear") < 0.12).all(), late.values


def test_cost_model_takes_the_steps_a_scene_measured():
    """Steps per simulated second come from the scene's measured finest run, scaled by d0 (B at d0 = 0.01
    takes 1,446 a second against dt_max's 1,000); the measurements were once matched by the scene file's
    name instead of the study's key and never used."""
    from predict_cost import predict

    config = study.validate_config(study.load_config(CONFIG))
    config["run_scenes"] = ["A"]
    meas = pd.DataFrame({"scene": ["A"], "d0": [0.01], "n": [2824.0], "steps": [20000.0], "wall": [200.0],
                         "t": [10.0], "status": ["completed"]})
    _, runs, _ = predict(config, meas, 7e4)
    steps = runs.set_index("run")["steps"]
    assert steps["scene~A/bc~neumann/d0~0.01"] == 20000 and steps["scene~A/bc~neumann/d0~0.005"] == 40000
    assert set(runs["steps_from"]) == {"its d0 = 0.01 run to 10 s, scaled by d0"}
    diverged = pd.concat([meas, meas.assign(d0=0.005, steps=90000.0, t=1.0, status="diverged")], ignore_index=True)
    _, runs, _ = predict(config, diverged, 7e4)  # its tiny last steps would predict 90,000 a second
    assert runs.set_index("run")["steps"]["scene~A/bc~neumann/d0~0.005"] == 40000
    config["run_scenes"] = ["A", "E"]  # E has no run: dt_max's steps, flagged as a lower bound
    frame, runs, _ = predict(config, meas, 7e4)
    assert set(runs.loc[runs["scene"] == "E", "steps_from"]) == {"1 / dt_max (no run of this scene measured: a lower bound)"}
    assert frame.set_index("scene").loc["E", "steps_from"].endswith("a lower bound)")


def test_cost_model_keeps_a_scene_s_own_speed():
    """A scene whose runs go 1.5 times faster than the fit through every scene's runs is predicted so."""
    from predict_cost import predict

    config = study.validate_config(study.load_config(CONFIG))
    config["run_scenes"] = ["A", "E"]
    n, steps, t = [2824.0, 9184.0], [10000.0, 20000.0], [10.0, 10.0]
    wall_a = [ni * si / 2e5 for ni, si in zip(n, steps)]  # A at 2e5 particle-steps/s
    wall_e = [w / 1.5 for w in wall_a]  # E 1.5 times faster
    meas = pd.DataFrame({"scene": ["A", "A", "E", "E"], "d0": [0.01, 0.005] * 2, "n": n * 2, "steps": steps * 2,
                         "wall": wall_a + wall_e, "t": t * 2, "status": ["completed"] * 4})
    _, runs, _ = predict(config, meas, 7e4)
    runs = runs.set_index("run")["predicted_s"]
    ratio = runs["scene~A/bc~neumann/d0~0.01"] / runs["scene~E/bc~neumann/d0~0.01"]
    assert ratio == pytest.approx(1.5, rel=1e-9)


def _collected_low_fill(statuses):
    """A collected scene B over wall_pressure x d0 (85 s, P119 a sine, C2's with a 30 Hz ripple so it is
    the rougher); ``statuses`` maps (bc, d0) to the run's status, a run not completed ending at 40 s."""
    t = np.round(np.arange(0, 85.001, 0.01), 2)
    bcs, d0s = ["dirichlet", "neumann"], [0.005, 0.01]
    p = np.zeros((1, 2, 2, t.size))
    reached = np.zeros((2, 2))
    status = np.empty((2, 2), dtype=object)
    for i, bc in enumerate(bcs):
        for j, d0 in enumerate(d0s):
            st = statuses.get((bc, d0), "completed")
            end = 85.0 if st == "completed" else 40.0
            ripple = 50.0 * np.sin(2 * np.pi * 30 * t) if bc == "dirichlet" else 0.0
            p[0, i, j] = np.where(t <= end, 1000 + 500 * np.sin(3.116 * t) + ripple, np.nan)
            reached[i, j], status[i, j] = end, st
    return xr.Dataset(
        {"pressure": (("pressure_probe", "wall_pressure", "d0", "time"), p),
         "time_reached": (("wall_pressure", "d0"), reached), "status": (("wall_pressure", "d0"), status.astype(str))},
        coords={"time": t, "wall_pressure": bcs, "d0": d0s, "pressure_probe": ["P119"]},
        attrs={"scene_name": "B", "sweep_dimensions": "wall_pressure d0"})


def test_claim4_counts_only_a_divergence_against_a_wall_condition():
    """Claim 4 ("C1 stays stable to 85 s; C2 performs poorly or diverges"): a diverged C2 run reproduces it,
    a diverged C1 run refutes it, and a run that failed (an error) or was stopped (a step limit) is no
    evidence either way: not measurable, naming the run."""
    import importlib
    claims = importlib.import_module("claims")
    config = {"select": {"bc": "neumann", "beta": 0.52}, "metrics": {"smoothing_window": 0.1},
              "output": {"sample_interval": 0.01}, "scenes": {"B": {"paper_end_time": 85.0}}}
    measured, ok, _ = claims.claim4({"B": _collected_low_fill({})}, config)
    assert ok and "C2 d0 = 0.005: completed at 85 s" in measured  # both complete, C2 the rougher
    _, ok, _ = claims.claim4({"B": _collected_low_fill({("dirichlet", 0.005): "diverged"})}, config)
    assert ok
    _, ok, why = claims.claim4({"B": _collected_low_fill({("neumann", 0.01): "diverged"})}, config)
    assert not ok and why == "a C1 run diverged"
    for st in ("failed", "stopped"):
        with pytest.raises(claims.Unmeasurable, match=rf"the C2 run at d0 = 0.01 {st}, neither completed nor diverged"):
            claims.claim4({"B": _collected_low_fill({("dirichlet", 0.01): st})}, config)


def test_the_cost_table_gives_no_error_to_a_reference_run_and_names_a_truncated_reference():
    """tables.cost_table: a reference run's zero error against itself is no accuracy (blank), and each
    run says what its errors are against, a reference that diverged flagged; the figure's panel title too."""
    import importlib
    tables = importlib.import_module("tables")
    fine, coarse = "scene~E/bc~neumann/d0~0.005", "scene~E/bc~neumann/d0~0.01"
    runs = pd.DataFrame({"run": [fine, coarse], "job_wall_time_s": [900.0, 120.0], "status_reason": ["", ""]})
    detail = f"{fine} [reference diverged]"
    errs = pd.DataFrame({"run": [fine, coarse], "probe": ["P3", "P3"], "nrms": [0.0, 0.05],
                         "reference": ["self", "finest run"], "reference_detail": [f"{fine} (is the reference)", detail]})
    cost = tables.cost_table(runs, errs).set_index("run")
    assert np.isnan(cost.loc[fine, "nrms_P3"]) and cost.loc[coarse, "nrms_P3"] == 0.05
    assert cost.loc[coarse, "errors_against"] == detail and "status_reason" not in cost
    assert tables.reference_label(errs.iloc[1:]) == "finest C1 [reference diverged: errors over its span]"


def test_a_scene_without_the_selected_wall_condition_shows_the_same_run_in_every_figure():
    """Without config select.bc among a scene's runs, the snapshot rules (common.smk) and the series
    figures and claims (plotting.selected_point, on a collected dataset whose wall_pressure is sorted)
    fall back alike: to the first wall condition of the scene's sweep order."""
    import importlib
    plotting = importlib.import_module("plotting")
    config = {"select": {"bc": "neumann", "beta": 0.52}, "sweep": {"bc": ["neumann", "dirichlet", "hydrostatic"]},
              "scenes": {"X": {"sweep": {"bc": ["hydrostatic", "dirichlet"]}}, "Y": {}}}
    ds = xr.Dataset(coords={"wall_pressure": ["dirichlet", "hydrostatic"], "d0": [0.005, 0.01]},
                    attrs={"scene_name": "X", "sweep_dimensions": "wall_pressure d0"})
    assert plotting.selected_point(ds, config) == {"wall_pressure": "hydrostatic", "d0": 0.005}
    assert study.selected_bc(config, "Y", ["hydrostatic", "dirichlet"]) == "dirichlet"  # the study's order
    assert study.selected_bc(config, "Y", ["dirichlet", "neumann"]) == "neumann"  # select.bc when it ran


def test_claim1_reads_the_peaks_of_every_cycle_not_one_sample():
    """Claim 1 ("C2 oscillates and under-predicts the P1 peaks"): C2 rougher and 10 % lower every cycle,
    but with one spike of twice C1's peak, under-predicts the peaks (their median per excitation
    period); the largest single sample is reported beside them."""
    import importlib
    claims = importlib.import_module("claims")
    t = np.round(np.arange(0, 10.001, 0.01), 2)
    c1 = 2000 + 1000 * np.sin(6.85 * t)
    c2 = 2000 + 900 * np.sin(6.85 * t) + 100 * np.sin(2 * np.pi * 30 * t)
    c2[500] = 6000.0
    pressure = np.array([[[c1], [c2]]])
    scene = xr.Dataset(
        {"pressure": (("pressure_probe", "wall_pressure", "d0", "time"), pressure),
         "time_reached": (("wall_pressure", "d0"), [[10.0], [10.0]]),
         "status": (("wall_pressure", "d0"), [["completed"], ["completed"]])},
        coords={"time": t, "wall_pressure": ["neumann", "dirichlet"], "pressure_probe": ["P1"], "d0": [0.005]},
        attrs={"scene_name": "A", "sweep_dimensions": "wall_pressure d0",
               "scene": yaml.safe_dump({"excitation": {"type": "one_minus_cos", "amplitude": 0.005, "omega": 6.85}})})
    config = {"select": {"bc": "neumann", "beta": 0.52}, "metrics": {"smoothing_window": 0.1},
              "output": {"sample_interval": 0.01}}
    measured, ok, _ = claims.claim1({"A": scene}, config)
    assert ok, measured
    assert "median of 10 periods' largest" in measured and "largest sample C1 3000 Pa, C2 6000 Pa" in measured


def test_claim5_reads_the_baffle_and_the_body_by_their_period_peaks():
    """Claim 5 on synthetic scenes: the baffle scales P3 by 0.85 and P4's rise by 0.72, the body changes
    them by 2 %: reproduced, by the median period peaks, although one 10 kPa sample in D's P3 makes its
    largest sample the higher (reported beside)."""
    import importlib
    claims = importlib.import_module("claims")
    t = np.round(np.arange(0, 10.001, 0.01), 2)
    wave = np.sin(7.4 * t)

    def scene(name, p3, p4, body=False):
        dims = ("d0", "density_ratio") if body else ("d0",)
        shape = (1, 1) if body else (1,)
        data = {"pressure": (("pressure_probe", *dims, "time"), p3.reshape(1, *shape, -1)),
                "elevation": (("gauge", *dims, "time"), p4.reshape(1, *shape, -1)),
                "time_reached": (dims, np.full(shape, 10.0)), "status": (dims, np.full(shape, "completed"))}
        coords = {"time": t, "pressure_probe": ["P3"], "gauge": ["P4"], "d0": [0.005]}
        if body:
            coords["density_ratio"] = [0.52]
        attrs = {"scene_name": name, "sweep_dimensions": " ".join(dims),
                 "scene": yaml.safe_dump({"fluid": {"fill_depth": 0.3},
                                          "excitation": {"type": "sine", "amplitude": 0.004, "omega": 7.4}})}
        return xr.Dataset(data, coords=coords, attrs=attrs)

    e_p3, e_p4 = 2450 + 200 * wave, 0.3 + 0.05 * wave
    d_p3 = 0.85 * e_p3
    d_p3[600] = 10_000.0
    datasets = {"E": scene("E", e_p3, e_p4), "D": scene("D", d_p3, 0.3 + 0.72 * 0.05 * wave),
                "C": scene("C", 1.02 * e_p3, 0.3 + 1.02 * 0.05 * wave, body=True)}
    config = {"select": {"bc": "neumann", "beta": 0.52}}
    measured, ok, _ = claims.claim5(datasets, config)
    assert ok, measured
    assert "baffle lowers P3 by 15.0 %, P4 rise by 28.0 %; body (beta 0.52) changes them by +2.0 %, +2.0 %" in measured
    assert "by the largest sample: -277.4" in measured  # the spike: 10,000 Pa against E's 2,650
