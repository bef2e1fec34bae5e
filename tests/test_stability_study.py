"""The stability study in the DAG: the dry run lists exactly the declared variants, config errors in a
variant stop before any job, the first-warning rule, and the smoke's stability table and figure."""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
import stability as S  # noqa: E402
import study  # noqa: E402

CONFIG = ROOT / "config" / "config.yaml"
SMOKE = ROOT / "config" / "smoke.yaml"
TABLE_COLUMNS = ["variant", "status", "status_reason", "time_reached_s", "density_error_max", "volume_drift",
                 "pcg_iterations_median", "pcg_iterations_max", "energy_gain_J_per_m", "energy_gain_over_tank_work",
                 "energy_gain_over_Mgd", "warning_sign", "warning_time_s", "solver_wall_time_s", "job_wall_time_s"]


def snakemake(*args, timeout=600):
    return subprocess.run(["snakemake", *args], cwd=ROOT, capture_output=True, text=True, timeout=timeout)


def stability_jobs(*configfiles):
    out = snakemake("-n", "--forceall", "--nolock", "--configfile", *map(str, configfiles))
    assert out.returncode == 0, out.stdout + out.stderr
    variants, rule = [], None
    for line in out.stdout.splitlines():
        if line.startswith(("rule ", "localrule ")):
            rule = line.split()[1].rstrip(":")
        elif rule == "simulate_stability" and line.strip().startswith("wildcards: variant="):
            variants.append(line.split("variant=")[1].strip())
    return variants


@pytest.mark.parametrize("files", [[CONFIG], [CONFIG, SMOKE]], ids=["config", "smoke"])
def test_dry_run_lists_exactly_the_declared_variants(files):
    config = study.validate_config(study.load_config(*files))
    declared = config["stability"]["run_variants"]
    assert declared, "the config runs no stability variant"
    variants = stability_jobs(*files)
    table = study.stability_runs(study.run_table(config))
    own = [v for v, shared in zip(table["variant"], table["same_as"]) if shared is None]
    assert sorted(variants) == sorted(own)  # a variant repeating a study run reads that run's file
    assert len(own) < len(declared)  # config: the 85 s B pair; smoke: B_C1
    assert len(variants) == len(set(variants))
    assert list(table["variant"]) == declared
    assert all(table.index == [f"stability/{v}" for v in declared])


def test_full_config_brackets_the_brief():
    config = study.validate_config(study.load_config(CONFIG))
    stab = config["stability"]
    assert stab["d0"] == 0.01
    sets = {v: stab["variants"][v]["set"] for v in stab["run_variants"]}
    values = {(k, val) for s in sets.values() for k, val in s.items()}
    for key, val in [("body.density_ratio", 0.1), ("body.density_ratio", 3.0), ("excitation.amplitude", 0.02),
                     ("fluid.fill_depth", 0.03), ("fluid.fill_depth", 0.54), ("numerics.cfl", 0.05),
                     ("numerics.cfl", 1.0), ("numerics.alpha", 0.0), ("numerics.alpha", 1.0),
                     ("numerics.pcg_tolerance", 1e-3), ("numerics.eta2_over_h2", 0.01),
                     ("numerics.h_over_d0", 1.0), ("numerics.h_over_d0", 1.5),
                     ("numerics.wall_pressure", "neumann"), ("numerics.wall_pressure", "dirichlet")]:
        assert (key, val) in values, (key, val)
    # resonant omegas of the fill variants from w1^2 = g k tanh(k d), k = pi / L
    for v in ("fill5", "fill90"):
        scene = study.resolve_scene(config, stab["variants"][v]["scene"], {}, v)
        k = math.pi / scene["tank"]["length"]
        w1 = math.sqrt(scene["gravity"] * k * math.tanh(k * scene["fluid"]["fill_depth"]))
        assert scene["excitation"]["omega"] == pytest.approx(w1, rel=1e-3)
    b = [v for v in stab["run_variants"] if stab["variants"][v]["scene"] == "B"]
    assert len(b) == 2 and all(study.variant_end_time(config, v) == 85.0 for v in b)


@pytest.mark.parametrize("bad, needle", [
    ({"stability": {"run_variants": ["alpha0", "nope"]}}, "nope"),
    ({"stability": {"variants": {"alpha0": {"scene": "Z"}}}}, "'Z'"),
    ({"stability": {"variants": {"alpha0": {"set": {"numerics.alpah": 0.0}}}}}, "alpah"),
    ({"stability": {"variants": {"alpha0": {"set": {"numerics.alpha": 2.0}}}}}, "numerics.alpha"),
    ({"stability": {"variants": {"alpha0": {"sett": {}}}}}, "sett"),
    ({"stability": {"d0": 0.0}}, "stability.d0"),
], ids=["unknown-variant", "unknown-scene", "misspelt-override", "override-out-of-range", "misspelt-key", "d0-zero"])
def test_bad_variant_stops_before_any_job(tmp_path, bad, needle):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({"results_dir": str(tmp_path / "results"), **bad}))
    out = snakemake("-n", "--nolock", "--configfile", str(CONFIG), str(SMOKE), str(path))
    text = out.stdout + out.stderr
    assert out.returncode != 0
    assert needle in text, text
    assert "rule simulate" not in text and "Job stats" not in text


def test_first_warning_sign():
    t = np.linspace(0.01, 1.0, 100)
    flat = np.full(100, 0.01)
    it = np.full(100, 50.0)
    gain = np.full(100, -1.0)
    sign, when = S.first_warning(t, flat, it, gain, 10.0)
    assert sign == "" and np.isnan(when)
    dens = flat.copy()
    dens[60:] = 0.05
    pcg = it.copy()
    pcg[40:] = 200
    assert S.first_warning(t, dens, it, gain, 10.0) == ("density", pytest.approx(t[60]))
    assert S.first_warning(t, dens, pcg, gain, 10.0) == ("pcg", pytest.approx(t[40]))
    hot = gain.copy()
    hot[20:] = 0.2  # above 1 % of M g d = 0.1
    assert S.first_warning(t, dens, pcg, hot, 10.0) == ("energy", pytest.approx(t[20]))
    nan = flat.copy()
    nan[70] = np.nan  # a NaN is a warning
    assert S.first_warning(t, nan, it, gain, 10.0) == ("density", pytest.approx(t[70]))


def check_stability_outputs(results, config):
    """The stability table has one row per variant with the documented columns; the figure exists."""
    variants = config["stability"]["run_variants"]
    frame = pd.read_csv(results / "tables" / "stability.csv", keep_default_na=False, na_values=[""])
    assert list(frame["variant"]) == variants
    for col in TABLE_COLUMNS:
        assert col in frame.columns, col
    assert set(frame["status"]) <= {"completed", "diverged", "stopped", "failed"}
    for _, row in frame.iterrows():
        assert row["time_reached_s"] > 0
        if row["status"] == "completed":
            assert row["time_reached_s"] == pytest.approx(study.variant_end_time(config, row["variant"]), abs=1e-9)
        assert row["pcg_iterations_max"] >= row["pcg_iterations_median"] > 0
        assert np.isfinite(row["density_error_max"]) and np.isfinite(row["volume_drift"])
        assert row["job_wall_time_s"] > 0
    md = (results / "tables" / "stability.md").read_text()
    assert md.count("\n| ") >= len(variants) + 1 and "First warning sign" in md
    for ext in ("png", "pdf"):
        assert (results / "figures" / f"stability.{ext}").stat().st_size > 1000
    shared = study.run_table(config)["same_as"]
    for v in variants:
        own = shared[f"{study.STABILITY}/{v}"]
        for suffix in (".nc", ".log", ".benchmark.tsv"):
            path = results / "runs" / f"{own}{suffix}" if own else results / "stability" / f"{v}{suffix}"
            assert path.is_file(), (v, suffix)
        assert (results / "stability" / f"{v}.nc").exists() == (own is None), v


def test_smoke_stability_rules_end_to_end(tmp_path):
    """Only the stability targets of the smoke config (a few seconds); the full smoke DAG checks them too."""
    results = tmp_path / "results"
    targets = [str(results / "tables" / "stability.md"), str(results / "figures" / "stability.png")]
    out = snakemake(*targets, "--cores", "2", "--nolock", "--configfile", str(CONFIG), str(SMOKE),
                    "--config", f"results_dir={results}")
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    check_stability_outputs(results, study.validate_config(study.load_config(CONFIG, SMOKE)))
