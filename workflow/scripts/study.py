"""The study's sweep, derived in one place from the validated config.

``run_table(config)`` turns the config's scene catalogue, its ``run_scenes`` list and the ``sweep``
lists into one table of runs (a ``pandas.DataFrame`` indexed by run id). A scene varies only along
the axes it declares (``scenes.<name>.axes``), so a scene without a body never carries a density
ratio. Everything else (Snakemake rules, wildcard constraints, figures, tables, tests, the cost
prediction) derives from this table.

Run ids name the parameters in a fixed order, e.g. ``scene~C/bc~neumann/d0~0.005/beta~0.52``;
the run's netCDF is ``<results_dir>/runs/<run id>.nc``, with ``.log`` and ``.benchmark.tsv`` beside it.

The stability study (config ``stability``) adds rows of role ``stability`` to the same table: one per
name in ``stability.run_variants``, with run id ``stability/<variant>`` and netCDF
``<results_dir>/stability/<variant>.nc``. A variant is a base scene plus ``--set``-style solver
overrides at ``stability.d0``, simulated to its own end time (else ``stability.end_time``); one that
repeats a study run exactly (column ``same_as``) reads that run's file instead of being simulated.
``main_runs`` and ``stability_runs`` split the table.

Importable without Snakemake (the tests and ``predict_cost.py`` use it).
"""
import copy
import hashlib
import json
import re
import sys
from pathlib import Path

import pandas as pd
import yaml

REPO = Path(__file__).resolve().parents[2]
if str(REPO) not in sys.path:  # the solver package is imported from the repository root
    sys.path.insert(0, str(REPO))

SCHEMA = REPO / "workflow" / "schemas" / "config.schema.yaml"

#: sweep axes: the key used in config and paths -> the solver's scalar coordinate and override key
AXES = {
    "bc": {"dim": "wall_pressure", "override": "numerics.wall_pressure", "long_name": "wall pressure condition"},
    "d0": {"dim": "d0", "override": "numerics.d0", "long_name": "initial particle spacing"},
    "beta": {"dim": "density_ratio", "override": "body.density_ratio", "long_name": "body to fluid density ratio"},
    "solver": {"dim": "linear_solver", "override": "numerics.linear_solver", "long_name": "pressure solver"},
}
AXIS_ORDER = ["bc", "d0", "beta", "solver"]

#: how the paper names the wall pressure conditions
BC_LABELS = {"neumann": "C1", "dirichlet": "C2", "hydrostatic": "C3 (hydrostatic)"}


class StudyConfigError(ValueError):
    """A study config that cannot be turned into runs; the message names the offending entry."""


def solver_fingerprint(package=REPO / "solver"):
    """Short hash of the solver package's source and schema: the first 16 digits of
    ``solver.checkpoint.source_hash``, which checkpoints also record.

    The simulate rules take it as a parameter, so Snakemake's params rerun trigger reruns every run
    after a change to the solver; a run file itself records the git commit it was made with. The
    module is loaded by path: importing the package (numba) would slow every DAG build by seconds.
    """
    import importlib.util

    spec = importlib.util.spec_from_file_location("_solver_checkpoint", REPO / "solver" / "checkpoint.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.source_hash(Path(package))[:16]


def fmt(value):
    """A parameter value as written in paths: floats as ``repr`` (0.005, 1.0), strings unchanged."""
    return repr(float(value)) if isinstance(value, (int, float)) else str(value)


def run_id(scene, params):
    parts = [f"scene~{scene}"] + [f"{axis}~{fmt(params[axis])}" for axis in AXIS_ORDER if axis in params]
    return "/".join(parts)


def load_config(*paths):
    """Load and deep-merge YAML configs (later ones win), as Snakemake does with ``--configfile``."""
    merged = {}
    for path in paths:
        with open(path) as f:
            _merge(merged, yaml.safe_load(f) or {})
    return merged


def _merge(base, extra):
    for key, value in extra.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            _merge(base[key], value)
        else:
            base[key] = copy.deepcopy(value)
    return base


def validate_config(config):
    """Schema validation with defaults filled in (the same check the Snakefile runs)."""
    from snakemake.utils import validate

    validate(config, str(SCHEMA), set_default=True)
    return config


def scene_path(config, name):
    path = Path(config["scenes"][name]["file"])
    return path if path.is_absolute() else REPO / path


def _yaml_value(value):
    return yaml.safe_dump(value, default_flow_style=True).strip().removesuffix("...").strip()


def variant_end_time(config, variant):
    spec = config["stability"]["variants"][variant]
    return float(spec["end_time"] if spec.get("end_time") is not None else config["stability"]["end_time"])


def stability_overrides(config, variant):
    """The overrides of one stability variant: the study's scene settings, d0, end time, then its own ``set``."""
    stab = config["stability"]
    spec = stab["variants"][variant]
    entry = config["scenes"][spec["scene"]]
    overrides = [f"numerics.d0={fmt(stab['d0'])}", f"numerics.linear_solver={config['linear_solver']}",
                 f"end_time={variant_end_time(config, variant)}",
                 f"output.sample_interval={config['output']['sample_interval']}",
                 f"output.snapshot_times={list(spec.get('snapshot_times') or [])}"]
    for key, value in (entry.get("set") or {}).items():
        overrides.append(f"{key}={_yaml_value(value)}")
    for key, value in (spec.get("set") or {}).items():
        overrides.append(f"{key}={_yaml_value(value)}")
    return overrides


def sample_interval(config, name):
    """Probe sampling (s) of scene ``name``'s study runs and collected dataset: its own
    ``sample_interval`` if the catalogue gives one, else ``output.sample_interval``."""
    return config.get("scenes", {}).get(name, {}).get("sample_interval") or config["output"]["sample_interval"]


def scene_overrides(config, name, params, variant=None):
    """The ``key=value`` overrides that turn a scene file into one run of the study (or a stability variant)."""
    if variant is not None:
        return stability_overrides(config, variant)
    entry = config["scenes"][name]
    overrides = [f"{AXES[axis]['override']}={fmt(value)}" for axis, value in params.items()]
    if "solver" not in params:
        overrides.append(f"numerics.linear_solver={config['linear_solver']}")
    if entry.get("end_time") is not None:
        overrides.append(f"end_time={entry['end_time']}")
    if entry.get("snapshot_times") is not None:
        overrides.append(f"output.snapshot_times={list(entry['snapshot_times'])}")
    overrides.append(f"output.sample_interval={sample_interval(config, name)}")
    for key, value in (entry.get("set") or {}).items():
        overrides.append(f"{key}={_yaml_value(value)}")
    return overrides


def resolve_scene(config, name, params, variant=None):
    """The validated solver scene of one run; snapshot times after the end time are dropped."""
    from solver import SceneError, load_scene

    path = scene_path(config, name)
    overrides = scene_overrides(config, name, params, variant)
    if variant is not None:
        try:
            return load_scene(path, overrides)
        except SceneError as err:
            raise StudyConfigError(f"config: stability.variants.{variant} (scene {name!r}, {path}): {err}") from err
    try:
        raw = load_scene(path)  # for the end time and snapshot times before the check
        end = float(next((o.split("=", 1)[1] for o in reversed(overrides) if o.startswith("end_time=")),
                         raw["end_time"]))
        snaps = [t for t in raw["output"]["snapshot_times"] if t <= end]
        if config["scenes"][name].get("snapshot_times") is not None:
            snaps = [t for t in config["scenes"][name]["snapshot_times"] if t <= end]
        overrides = [o for o in overrides if not o.startswith("output.snapshot_times=")]
        overrides.append(f"output.snapshot_times={snaps}")
        return load_scene(path, overrides)
    except SceneError as err:
        raise StudyConfigError(f"config: scene {name!r} ({path}), run {run_id(name, params)}: {err}") from err


def scene_fingerprint(scene):
    """Short hash of a resolved scene (the scene file with the run's overrides) and of its motion CSV's
    content, leaving out the free text (``description``, ``references``), which changes no result.

    The simulate rules take it as a parameter, so Snakemake's params rerun trigger reruns a run when its
    scene file, its motion file or the config's settings for it change; the CSV's path is left out (a
    moved checkout reruns nothing).
    """
    physics = {k: v for k, v in scene.items() if k not in ("description", "references")}
    digest = hashlib.sha256()
    if scene["excitation"]["type"] == "csv":
        digest.update(Path(scene["excitation"]["file"]).read_bytes())
        physics["excitation"] = {**scene["excitation"], "file": None}
    digest.update(json.dumps(physics, sort_keys=True).encode())
    return digest.hexdigest()[:16]


def run_table(config, check_scenes=True):
    """One row per simulation: index run id; columns scene, role, bc, d0, beta, solver, variant (None if
    n/a), same_as (the study run a stability variant repeats, see ``link_shared_variants``) and
    scene_hash (``scene_fingerprint`` of the resolved scene; None without ``check_scenes``).

    The study's runs first, then the stability variants (role ``stability``, see ``stability_rows``).
    """
    from solver import SceneError, load_scene

    rows, resolved = [], {}
    known = sorted(config["scenes"])
    for name in config["run_scenes"]:
        if name not in config["scenes"]:
            raise StudyConfigError(f"config: run_scenes names unknown scene {name!r}; "
                                   f"the scenes declared under 'scenes' are {known}")
        entry = config["scenes"][name]
        path = scene_path(config, name)
        if not path.is_file():
            raise StudyConfigError(f"config: scene {name!r}: scene file {entry['file']!r} does not exist")
        try:
            base = load_scene(path)
        except SceneError as err:
            raise StudyConfigError(f"config: scene {name!r} ({entry['file']}): {err}") from err
        axes = list(entry["axes"])
        if "beta" in axes and base["body"] is None:
            raise StudyConfigError(f"config: scene {name!r} declares the axis 'beta' (density ratio) but "
                                   f"{entry['file']} has no body")
        values = {axis: entry["sweep"].get(axis) or config["sweep"].get(axis) for axis in axes}
        for axis in axes:
            if not values[axis]:
                raise StudyConfigError(f"config: scene {name!r} declares the axis {axis!r} but sweep.{axis} is empty")
        unused = sorted(set(entry["sweep"]) - set(axes))
        if unused:
            raise StudyConfigError(f"config: scene {name!r} has its own sweep.{unused[0]} but does not declare "
                                   f"the axis {unused[0]!r} (axes {axes})")
        combos = [{}]
        for axis in [a for a in AXIS_ORDER if a in axes]:
            combos = [{**c, axis: v} for c in combos for v in values[axis]]
        for params in combos:
            if check_scenes:
                resolved[run_id(name, params)] = resolve_scene(config, name, params)
            rows.append({"run": run_id(name, params), "scene": name, "role": entry["role"],
                         **{axis: params.get(axis) for axis in AXIS_ORDER}, "variant": None})
    rows += stability_rows(config, check_scenes, resolved)
    table = pd.DataFrame(rows, columns=["run", "scene", "role", *AXIS_ORDER, "variant"]).set_index("run", drop=False)
    table = table.astype(object).where(table.notna(), None)
    if table.index.has_duplicates:
        dup = table.index[table.index.duplicated()][0]
        raise StudyConfigError(f"config: the sweep lists a run twice ({dup}); remove duplicate values")
    table["scene_hash"] = [scene_fingerprint(resolved[run]) if run in resolved else None for run in table.index]
    return link_shared_variants(config, table, resolved)


STABILITY = "stability"


def stability_rows(config, check_scenes=True, resolved=None):
    """Rows of the stability variants named in ``stability.run_variants`` (run id ``stability/<variant>``)."""
    stab = config.get("stability") or {}
    variants = stab.get("variants") or {}
    known_scenes = sorted(config["scenes"])
    rows = []
    for variant in stab.get("run_variants") or []:
        if variant not in variants:
            raise StudyConfigError(f"config: stability.run_variants names unknown variant {variant!r}; "
                                   f"the variants declared under stability.variants are {sorted(variants)}")
        spec = variants[variant]
        scene = spec["scene"]
        if scene not in config["scenes"]:
            raise StudyConfigError(f"config: stability.variants.{variant}.scene names unknown scene {scene!r}; "
                                   f"the scenes declared under 'scenes' are {known_scenes}")
        if not scene_path(config, scene).is_file():
            raise StudyConfigError(f"config: stability.variants.{variant}: scene file "
                                   f"{config['scenes'][scene]['file']!r} does not exist")
        if check_scenes:
            scene_dict = resolve_scene(config, scene, {}, variant)
            if resolved is not None:
                resolved[f"{STABILITY}/{variant}"] = scene_dict
        rows.append({"run": f"{STABILITY}/{variant}", "scene": scene, "role": STABILITY,
                     **{axis: None for axis in AXIS_ORDER}, "d0": float(stab["d0"]), "variant": variant})
    return rows


def same_simulation(a, b):
    """Whether two resolved scenes are one simulation: equal but for the snapshot times, with the same
    output times (the step lands on each, so equal output times mean the same time steps, bit for bit)."""
    from solver.runner import output_times

    def physics(scene):
        return {**scene, "output": {k: v for k, v in scene["output"].items() if k != "snapshot_times"}}

    return physics(a) == physics(b) and list(output_times(a)[1]) == list(output_times(b)[1])


def link_shared_variants(config, table, resolved=None):
    """Fill column ``same_as``: the study run a stability variant repeats exactly, else None.

    The paper's 85 s B pair is both a stability variant and the study's B runs at d0 = 0.01; such a
    variant reads the study's run file (which may hold more snapshots) instead of simulating it again.
    """
    resolved = {} if resolved is None else resolved
    main = main_runs(table)

    def scene_of(run):
        if run not in resolved:
            row = table.loc[run]
            resolved[run] = resolve_scene(config, row["scene"], run_params(main, run) if run in main.index else {},
                                          row["variant"])
        return resolved[run]

    table["same_as"] = None
    for run, row in stability_runs(table).iterrows():
        for other in main.index[(main["scene"] == row["scene"]) & (main["d0"] == row["d0"])]:
            if same_simulation(scene_of(run), scene_of(other)):
                table.at[run, "same_as"] = other
                break
    return table


def main_runs(table):
    """The study's runs (every role but the stability variants)."""
    return table[table["role"] != STABILITY]


def stability_runs(table):
    """The stability variants, in the order of ``stability.run_variants``."""
    return table[table["role"] == STABILITY]


def run_params(table, run):
    """The sweep parameters of one run as ``{axis: value}`` (only the axes its scene declares)."""
    row = table.loc[run]
    return {axis: row[axis] for axis in AXIS_ORDER if row[axis] is not None}


def run_regex(table):
    """A wildcard constraint matching exactly the runs of the table."""
    return "|".join(re.escape(r) for r in table.index) or "(?!)"


def finest(values):
    return min(float(v) for v in values)


def selected_bc(config, scene, available):
    """The wall condition a one-run figure or claim of ``scene`` reads: config ``select.bc`` if the scene
    ran it, else the first of its sweep's (the scene's own ``sweep.bc``, else the study's) that it ran."""
    available = list(available)
    if config["select"]["bc"] in available:
        return config["select"]["bc"]
    entry = config.get("scenes", {}).get(scene, {})
    order = (entry.get("sweep") or {}).get("bc") or config.get("sweep", {}).get("bc") or []
    return next((b for b in order if b in available), available[0])


# ---- experiments -------------------------------------------------------------------------------


def experiment_specs(config, scene):
    """Experimental series of a scene: ``{probe: spec}`` with an absolute ``file``.

    Config entries (``scenes.<S>.experiments``) first, each of which must exist (a mistyped path would
    otherwise drop that series' criteria from the tables without a word); any
    ``data/experiments/<scene>_<probe>.csv`` (columns time_s,value in SI) adds the probes not configured.
    """
    specs = {}
    defaults = {"label": "experiment", "time_scale": 1.0, "time_shift": 0.0, "value_scale": 1.0, "value_offset": 0.0}
    for probe, spec in (config["scenes"][scene].get("experiments") or {}).items():
        path = Path(spec["file"])
        path = path if path.is_absolute() else REPO / path
        if not path.is_file():
            raise StudyConfigError(f"config: scenes.{scene}.experiments.{probe}.file: {spec['file']!r} does not exist")
        specs[probe] = {**defaults, **spec, "file": str(path)}
    for path in sorted((REPO / "data" / "experiments").glob(f"{scene}_*.csv")):
        probe = path.stem[len(scene) + 1:]
        specs.setdefault(probe, {**defaults, "file": str(path)})
    return specs


def read_experiment(spec):
    """``(time_s, value)`` arrays of one experimental series in s and SI units."""
    frame = pd.read_csv(spec["file"], comment="#")
    t = frame.iloc[:, 0].to_numpy(float) * spec["time_scale"] + spec["time_shift"]
    v = frame.iloc[:, 1].to_numpy(float) * spec["value_scale"] + spec["value_offset"]
    return t, v


# ---- cost model --------------------------------------------------------------------------------


def read_benchmark(path):
    """The last row of a Snakemake benchmark file (a resumed run's last start): wall time (s), peak
    memory (MB), CPU time (s) and mean load (%)."""
    row = pd.read_csv(path, sep="\t").iloc[-1]
    return {"benchmark_wall_time": float(row["s"]), "max_rss": float(row["max_rss"]),
            "cpu_time": float(row["cpu_time"]), "mean_load": float(row["mean_load"])}


def job_wall_time(benchmark, solver_wall_time_s):
    """A run's job wall time (s): its :func:`read_benchmark` wall time, or the solver's cumulative wall
    time (the run file's ``wall_time_s``) if larger, as for a run resumed from a checkpoint, whose
    benchmark saw only its last start."""
    return max(benchmark["benchmark_wall_time"], float(solver_wall_time_s))


def particle_count(scene):
    """Exact number of particles of a resolved scene (built with the solver's own geometry)."""
    from solver.geometry import build_particles

    return int(build_particles(scene).x.size)


def predicted_steps(scene, mean_dt=None):
    """Steps to the end time: end_time / mean dt (dt_max unless a measured mean dt is given)."""
    dt = scene["numerics"]["dt_max"] if mean_dt is None else min(mean_dt, scene["numerics"]["dt_max"])
    return scene["end_time"] / dt


def predicted_runtime_minutes(config, run, table):
    """Runtime request of one run for a cluster: particles x steps / throughput x safety, >= 10 min."""
    params = run_params(table, run)
    scene = resolve_scene(config, table.loc[run, "scene"], params, table.loc[run, "variant"])
    seconds = particle_count(scene) * predicted_steps(scene) / config["cost"]["particle_steps_per_second"]
    return max(10, int(seconds * config["cost"]["safety_factor"] / 60) + 1)


def config_errors(config):
    """Every schema violation of ``config`` as one short line naming the key (for error messages)."""
    import jsonschema

    with open(SCHEMA) as f:
        schema = yaml.safe_load(f)
    lines = []
    for err in sorted(jsonschema.Draft202012Validator(schema).iter_errors(config), key=lambda e: list(e.absolute_path)):
        where = ".".join(str(p) for p in err.absolute_path) or "<config>"
        lines.append(f"{where}: {err.message}")
    return lines
