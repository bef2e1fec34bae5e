"""Snakemake adapter: run one row of the study's run table with the solver.

Rules ``simulate`` (a run of the sweep, ``params.variant`` None) and ``simulate_stability`` (a
stability variant, ``params.variant`` its name) both use it.

The scene file, the sweep values of this run and the config's per-scene settings become solver
overrides (study.scene_overrides); the solver writes the netCDF atomically. A run that diverges is a
result (status 'diverged' in the file), not a failed job; so is a solver crash (status 'failed', the
exception in the file and the log). Only a scene error fails the job.
"""
import logging
import sys
from pathlib import Path

import numba

sys.path.insert(0, str(Path(__file__).resolve().parent))
import study  # noqa: E402


def failed_dataset(scene, reason):
    """A run that crashed before producing output: one NaN sample at t = 0 and status 'failed'."""
    import numpy as np
    import xarray as xr
    from solver.output import base_attributes, sweep_coordinates
    from solver.runner import BODY_VARIABLES

    pressure = [p["name"] for p in scene["probes"]["pressure"]]
    gauges = [g["name"] for g in scene["probes"]["elevation"]]
    ds = xr.Dataset(coords={"time": ("time", [0.0], {"units": "s", "long_name": "simulated time since the start"}),
                            "pressure_probe": ("pressure_probe", np.array(pressure, dtype=str)),
                            "gauge": ("gauge", np.array(gauges, dtype=str)),
                            "step_time": ("step", np.zeros(0), {"units": "s"}), **sweep_coordinates(scene)})
    nan = np.full((1, len(pressure)), np.nan)
    ds["pressure"] = (("time", "pressure_probe"), nan, {"units": "Pa", "long_name": "pressure at probe"})
    ds["probe_completeness"] = (("time", "pressure_probe"), nan.copy(), {"units": "1"})
    ds["elevation"] = (("time", "gauge"), np.full((1, len(gauges)), np.nan),
                       {"units": "m", "long_name": "free-surface elevation above the tank bottom"})
    ds["tank_displacement"] = ("time", [0.0], {"units": "m", "long_name": "tank sway displacement X(t)"})
    ds["probe_x"] = ("pressure_probe", [p["x"] for p in scene["probes"]["pressure"]], {"units": "m"})
    ds["probe_y"] = ("pressure_probe", [p["y"] for p in scene["probes"]["pressure"]], {"units": "m"})
    ds["gauge_x"] = ("gauge", [g["x"] for g in scene["probes"]["elevation"]], {"units": "m"})
    fronts = [f["name"] for f in scene["probes"]["front"]]
    if fronts:
        ds = ds.assign_coords(front_gauge=("front_gauge", np.array(fronts, dtype=str)))
        ds["surge_front"] = (("time", "front_gauge"), np.full((1, len(fronts)), np.nan),
                             {"units": "m", "long_name": "surge front distance from the left wall"})
    if scene["body"] is not None:
        for k, (units, long_name) in BODY_VARIABLES.items():
            ds[f"body_{k}"] = ("time", [np.nan], {"units": units, "long_name": long_name})
    ds.attrs.update(base_attributes(scene, f"ISPH sloshing run: {scene['name']} (failed)"))
    ds.attrs.update({"status": "failed", "status_reason": reason, "time_reached": 0.0, "n_steps": 0,
                     "wall_time_s": 0.0, "n_particles": 0, "n_fluid": 0})
    return ds


def main(smk):
    logging.basicConfig(filename=smk.log[0], filemode="w", level=logging.INFO,
                        format="%(asctime)s %(levelname)s %(message)s")
    log = logging.getLogger("simulate")
    numba.set_num_threads(smk.threads)
    from solver import run
    from solver.output import write_atomic

    params = dict(smk.params.sweep)
    variant = smk.params.variant
    scene = study.resolve_scene(smk.config, smk.params.scene, params, variant)
    name = smk.wildcards.get("run") or f"{study.STABILITY}/{variant}"
    log.info("run %s: scene file %s", name, study.scene_path(smk.config, smk.params.scene))
    log.info("overrides: %s", study.scene_overrides(smk.config, smk.params.scene, params, variant))
    log.info("snapshot times kept: %s (end time %s s)", scene["output"]["snapshot_times"], scene["end_time"])
    log.info("numba threads: %d", numba.get_num_threads())
    try:
        # The checkpoint is no declared output, so Snakemake's incomplete-output cleanup keeps it and
        # a killed job resumes where it stopped when it is run again.
        checkpoint = str(Path(smk.output.nc).with_suffix(".checkpoint"))
        ds = run(scene, output=smk.output.nc, progress=False, checkpoint=checkpoint, checkpoint_every=300.0)
    except Exception as err:  # a solver crash is recorded as a result so the study's tables show it
        log.exception("the solver raised an exception")
        ds = failed_dataset(scene, f"{type(err).__name__}: {err}")
        write_atomic(ds, smk.output.nc)
    log.info("status %s at t = %.4f s after %d steps, %.1f s wall, %d particles",
             ds.attrs["status"], ds.attrs["time_reached"], ds.attrs["n_steps"], ds.attrs["wall_time_s"],
             ds.attrs["n_particles"])
    if ds.attrs["status"] != "completed":
        log.warning("run did not complete: %s", ds.attrs["status_reason"])


main(snakemake)  # noqa: F821
