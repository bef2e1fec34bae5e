# Helpers shared by the rule files: config validation, the table of runs, and input functions.
import re
import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

sys.path.insert(0, str(Path(workflow.basedir) / "workflow" / "scripts"))
import study  # noqa: E402

_problems = study.config_errors(config)  # one line per problem, naming the key
if _problems:
    raise WorkflowError("invalid study config (workflow/schemas/config.schema.yaml):\n  " + "\n  ".join(_problems))
validate(config, schema=str(Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml"))  # + defaults
try:
    TABLE = study.run_table(config)  # the study's runs and the stability variants, one row each
    EXPERIMENTS = {s: study.experiment_specs(config, s) for s in config["run_scenes"]}  # files checked once
except study.StudyConfigError as err:
    raise WorkflowError(str(err))
RUNS = study.main_runs(TABLE)
STABILITY = study.stability_runs(TABLE)
VARIANTS = list(STABILITY["variant"])

R = config["results_dir"]
SOLVER = study.solver_fingerprint()
SCENES = list(config["run_scenes"])

#: what the post-processing rules (collect, tables, figures) read besides their declared inputs, so that
#: a change to it reruns them: the modules their scripts import (Snakemake tracks the script a rule
#: runs, not what that imports), as an input each, and the study config they read
#: (``snakemake.config``: select, metrics, the experiments' criteria, ...), as a param
HELPER_CODE = ["workflow/scripts/study.py", "workflow/scripts/metrics.py", "workflow/scripts/plotting.py",
               "workflow/scripts/stability.py", "workflow/scripts/tableio.py", "solver/validation.py"]
SETTINGS = config


wildcard_constraints:
    run=study.run_regex(RUNS),
    scene="|".join(SCENES),
    figure="[A-Za-z0-9_.-]+",
    variant="|".join(re.escape(v) for v in VARIANTS) or "(?!)",


# ---- the runs ----------------------------------------------------------------------------------


def runs_of(scene):
    """Run ids of one scene, in the table's order."""
    return list(RUNS.index[RUNS["scene"] == scene])


def run_file(run, ext=".nc"):
    return f"{R}/runs/{run}{ext}"


def scene_run_files(wildcards):
    return [run_file(r) for r in runs_of(wildcards.scene)]


def scene_benchmark_files(wildcards):
    return [run_file(r, ".benchmark.tsv") for r in runs_of(wildcards.scene)]


def scene_sweep(wildcards):
    """{run id: {axis: value}} of every run of the scene."""
    return {r: study.run_params(RUNS, r) for r in runs_of(wildcards.scene)}


def run_params(wildcards):
    """The sweep values of the run (only the axes its scene declares)."""
    return study.run_params(RUNS, wildcards.run)


def run_scene(wildcards):
    return RUNS.loc[wildcards.run, "scene"]


def run_scene_hash(wildcards):
    """The run's resolved scene, hashed (study.scene_fingerprint): a param, so that editing it reruns."""
    return RUNS.loc[wildcards.run, "scene_hash"]


# ---- the stability study -----------------------------------------------------------------------


def shared_run(variant):
    """The study run this variant repeats exactly (study.link_shared_variants), else None."""
    return STABILITY.loc[f"{study.STABILITY}/{variant}", "same_as"]


def stability_file(variant, ext=".nc"):
    """A variant's own file, or the study run's it repeats (that simulation is not run twice)."""
    shared = shared_run(variant)
    return run_file(shared, ext) if shared else f"{R}/stability/{variant}{ext}"


def variant_scene(wildcards):
    return STABILITY.loc[f"{study.STABILITY}/{wildcards.variant}", "scene"]


def variant_scene_hash(wildcards):
    return STABILITY.loc[f"{study.STABILITY}/{wildcards.variant}", "scene_hash"]


def variant_runtime_minutes(wildcards):
    """Cluster runtime request of a variant, from the same cost model as the study's runs."""
    run = f"{study.STABILITY}/{wildcards.variant}"
    return study.predicted_runtime_minutes(config, run, TABLE)


def stability_run_files(wildcards=None):
    return [stability_file(v) for v in VARIANTS]


def stability_benchmark_files(wildcards=None):
    return [stability_file(v, ".benchmark.tsv") for v in VARIANTS]


def stability_targets():
    if not VARIANTS:
        return []
    return [f"{R}/tables/stability.{ext}" for ext in ("csv", "md")] + figure_outputs(["stability"])


def selected_run(scene, beta=None):
    """The run a one-run-per-scene figure shows: config 'select' wall condition, finest d0."""
    rows = RUNS[RUNS["scene"] == scene]
    bc = study.selected_bc(config, scene, rows["bc"].unique())
    rows = rows[rows["bc"] == bc]
    rows = rows[rows["d0"] == study.finest(rows["d0"])]
    if rows["beta"].notna().any():
        want = config["select"]["beta"] if beta is None else beta
        betas = [b for b in rows["beta"] if b is not None]
        pick = min(betas, key=lambda b: abs(b - want))
        rows = rows[rows["beta"] == pick]
    return rows.index[0]


def estimated_runtime_minutes(wildcards):
    """Cluster runtime request: the cost model's prediction times the safety factor, at least 10 min."""
    return study.predicted_runtime_minutes(config, wildcards.run, RUNS)


# ---- figures -----------------------------------------------------------------------------------


def figures_to_draw():
    """Configured figures whose scenes all run, plus a time-history figure of every probe for each
    validation scene (against the experiment) and each user's own scene (role own)."""
    figs = {f["name"]: f for f in config["figures"] if all(s in SCENES for s in f["scenes"])}
    captions = {"validation": "Validation: scene {} against the experiment.",
                "own": "Scene {}: every probe, every wall condition and resolution."}
    for scene in SCENES:
        role = config["scenes"][scene]["role"]
        if role in captions:
            name = f"{role}_{scene}"
            figs[name] = {"name": name, "kind": "time_history", "scenes": [scene], "probes": [],
                          "caption": captions[role].format(scene), "all_beta": False}
    return figs


FIGURES = figures_to_draw()
SNAPSHOT_FIGURES = [n for n, f in FIGURES.items() if f["kind"] == "snapshots"]
SERIES_FIGURES = [n for n, f in FIGURES.items() if f["kind"] != "snapshots"]


def figure_spec(wildcards):
    return FIGURES[wildcards.figure]


def figure_collected_files(wildcards):
    return [f"{R}/collected/scene~{s}.nc" for s in FIGURES[wildcards.figure]["scenes"]]


def snapshot_runs(figure):
    spec = FIGURES[figure]
    if spec["all_beta"]:
        scene = spec["scenes"][0]
        betas = sorted({b for b in RUNS.loc[runs_of(scene), "beta"] if b is not None})
        return [selected_run(scene, beta=b) for b in betas]
    return [selected_run(s) for s in spec["scenes"]]


def snapshot_run_files(wildcards):
    return [run_file(r) for r in snapshot_runs(wildcards.figure)]


def experiment_files(scene):
    """Experiment CSVs of a scene: {probe: spec} (config entries, else data/experiments/)."""
    return EXPERIMENTS[scene]


def all_experiment_files(wildcards=None):
    return sorted({spec["file"] for s in SCENES for spec in experiment_files(s).values()})


def figure_outputs(names):
    return [f"{R}/figures/{n}.{ext}" for n in names for ext in ("png", "pdf")]


# ---- tables ------------------------------------------------------------------------------------

TABLES = ["runs", "errors", "metrics", "claims", "cost"]


def collected_files(wildcards=None):
    return [f"{R}/collected/scene~{s}.nc" for s in SCENES]


#: scenes whose experiments carry validation criteria (config scenes.<S>.experiments.<probe>.criteria)
VALIDATED = [s for s in SCENES if any(spec.get("criteria") for spec in experiment_files(s).values())]


def validated_collected_files(wildcards=None):
    return [f"{R}/collected/scene~{s}.nc" for s in VALIDATED]


def validation_targets():
    """The validation table and its figure, when a scene with criteria runs (nothing otherwise)."""
    if not VALIDATED:
        return []
    return [f"{R}/tables/validation.{ext}" for ext in ("csv", "md")] + figure_outputs(["validation_vs_walltime"])


def all_targets():
    targets = collected_files()
    targets += validation_targets()
    targets += figure_outputs(list(FIGURES) + ["error_vs_walltime"])
    targets += [f"{R}/tables/{t}.{ext}" for t in TABLES + ["cost_prediction"] for ext in ("csv", "md")]
    targets += [f"{R}/animations/{selected_run(s)}.gif" for s in config["animate"] if s in SCENES]
    targets += stability_targets()
    return targets
