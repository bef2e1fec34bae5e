"""Snakemake adapter: combine one scene's runs into one dataset along its sweep dimensions.

Probe time series, tank displacement and body motion (``SERIES``) and the per-step diagnostics in
``STEP`` are interpolated onto the scene's time base 0, dt, ..., end_time (dt = study.sample_interval: the scene's own, else
output.sample_interval); beyond the time a run
reached (diverged) they are NaN. Per run: status, reason, time reached, steps, particles, the solver's
wall time and the benchmark file's wall time, CPU time and peak memory. Particle snapshots, the energy
balance (``mechanical_energy``, ``tank_work``, ``energy_gain``), the collision counts and the body's
caught contacts stay in the run files. Combined with ``xarray.combine_by_coords`` (no dask).
"""
import logging
import sys
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
import study  # noqa: E402

SERIES = ["pressure", "elevation", "surge_front", "probe_completeness", "tank_displacement",
          "body_x", "body_y", "body_angle", "body_u", "body_v", "body_omega"]
STATIC = ["probe_x", "probe_y", "gauge_x"]
STEP = ["dt", "pcg_iterations", "pcg_residual", "n_free_surface", "density_error_mean", "density_error_max",
        "fluid_volume", "kinetic_energy", "max_divergence", "max_speed"]


def time_base(end_time, interval):
    base = np.arange(0.0, end_time + 0.5 * interval, interval)
    return base[base <= end_time * (1 + 1e-12)]


def reduce_run(path, bench, params, base):
    """One run as a dataset on the common time base, with length-1 sweep dimensions."""
    with xr.open_dataset(path) as ds:
        ds = ds.load()
    out = xr.Dataset(coords={"time": ("time", base, ds["time"].attrs)})
    for name in SERIES:
        if name in ds:
            if ds.sizes["time"] >= 2:
                out[name] = ds[name].interp(time=base)  # NaN outside the run's time range
            else:  # a run that stopped (or crashed) before its second sample
                out[name] = ds[name].reindex(time=base)
            out[name].attrs = ds[name].attrs
    for name in STATIC:
        out[name] = ds[name]
    step_t = ds["step_time"].values
    for name in STEP:
        if name in ds:
            values = ds[name].values.astype(float)
            interp = np.interp(base, step_t, values, left=np.nan, right=np.nan) if step_t.size else np.full(base.size, np.nan)
            if step_t.size:
                interp[(base > 0) & (base < step_t[0])] = values[0]
            out[name] = ("time", interp, {**ds[name].attrs, "comment": "per-step diagnostic interpolated onto time"})
    attrs = ds.attrs
    scalars = {
        "status": (np.array(attrs["status"], dtype=object), {"long_name": "run status (completed, diverged, stopped)"}),
        "status_reason": (np.array(attrs.get("status_reason", ""), dtype=object), {"long_name": "why the run stopped early"}),
        "time_reached": (attrs["time_reached"], {"units": "s", "long_name": "simulated time reached"}),
        "n_steps": (attrs["n_steps"], {"units": "1", "long_name": "time steps taken"}),
        "n_particles": (attrs["n_particles"], {"units": "1", "long_name": "particles (fluid, wall and body)"}),
        "n_fluid": (attrs["n_fluid"], {"units": "1", "long_name": "fluid particles"}),
        "wall_time": (attrs["wall_time_s"], {"units": "s", "long_name": "solver wall time (time loop)"}),
    }
    job = study.read_benchmark(bench)
    job["benchmark_wall_time"] = study.job_wall_time(job, attrs["wall_time_s"])
    for key, value in job.items():
        units, long_name = {"benchmark_wall_time": ("s", "job wall time (benchmark file; the solver's cumulative "
                                                         "wall time if larger, as for a resumed run)"),
                            "max_rss": ("MB", "peak resident memory (benchmark file)"),
                            "cpu_time": ("s", "job CPU time (benchmark file)"),
                            "mean_load": ("%", "mean CPU load (benchmark file)")}[key]
        scalars[key] = (value, {"units": units, "long_name": long_name})
    for key, (value, a) in scalars.items():
        out[key] = ((), value, a)
    dims = {}
    for axis in study.AXIS_ORDER:
        if axis in params:
            dim = study.AXES[axis]["dim"]
            value = ds[dim].item() if dim in ds.coords else params[axis]
            dims[dim] = [value]
    keep = {c: ds.coords[c] for c in ("d0", "wall_pressure", "linear_solver", "density_ratio")
            if c in ds.coords and c not in dims}
    out = out.assign_coords(keep)
    coord_attrs = {c: ds.coords[c].attrs for c in dims if c in ds.coords}
    out = out.expand_dims(dims)
    for c, a in coord_attrs.items():
        out[c].attrs = a
    for var in ("status", "status_reason"):
        out[var] = out[var].astype(str)
    return out, attrs


def main(smk):
    logging.basicConfig(filename=smk.log[0], filemode="w", level=logging.INFO, format="%(message)s")
    log = logging.getLogger("collect")
    interval = study.sample_interval(smk.config, smk.wildcards.scene)
    sweep = smk.params.sweep
    parts, first_attrs = [], None
    end_time = None
    for path, bench, run in zip(smk.input.runs, smk.input.benchmarks, sweep):
        with xr.open_dataset(path) as ds:
            scene = yaml.safe_load(ds.attrs["scene"])
        end_time = scene["end_time"] if end_time is None else end_time
        part, attrs = reduce_run(path, bench, sweep[run], time_base(end_time, interval))
        parts.append(part)
        first_attrs = first_attrs or attrs
        log.info("%s: %s at t = %.3f s", run, attrs["status"], attrs["time_reached"])
    combined = xr.combine_by_coords(parts, combine_attrs="drop_conflicts", join="outer")
    dims = [study.AXES[a]["dim"] for a in study.AXIS_ORDER if a in next(iter(sweep.values()))]
    combined = combined.transpose(*dims, "time", ...)
    for var in STATIC:  # probe positions are the same in every run
        combined[var] = combined[var].isel({d: 0 for d in dims}).reset_coords(drop=True)
    for var in ("status", "status_reason"):
        combined[var] = combined[var].astype(str)
    name = smk.wildcards.scene
    combined.attrs = {
        "Conventions": "CF-1.10",
        "title": f"ISPH sloshing study: scene {name}, all runs",
        "source": first_attrs.get("source", ""),
        "references": first_attrs.get("references", ""),
        "history": f"collected by workflow/scripts/collect.py from {len(parts)} runs",
        "scene_name": name,
        "scene_role": smk.config["scenes"][name]["role"],
        "scene_file": smk.config["scenes"][name]["file"],
        "sweep_dimensions": " ".join(dims),
        "runs": " ".join(sweep),
        "time_base": f"0 to {end_time} s every {interval} s (runs interpolated)",
        "scene": first_attrs.get("scene", ""),
        "scene_comment": "resolved scene of the first run; the sweep values differ per run",
    }
    encoding = {v: {"zlib": True, "complevel": 4} for v in combined.data_vars if combined[v].dtype.kind == "f"}
    Path(smk.output[0]).parent.mkdir(parents=True, exist_ok=True)
    combined.to_netcdf(smk.output[0], engine="netcdf4", encoding=encoding)
    log.info("wrote %s with dims %s", smk.output[0], dict(combined.sizes))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
