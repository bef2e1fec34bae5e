"""Snakemake adapter: the run, error, metric and cost tables (CSV + Markdown) and the
error-against-wall-time figure, from every collected scene dataset."""
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr
import yaml
from solver.validation import curve_on

sys.path.insert(0, str(Path(__file__).resolve().parent))
import metrics as M  # noqa: E402
import plotting as P  # noqa: E402
import study  # noqa: E402
from tableio import write  # noqa: E402


def run_rows(scene, ds):
    rows = []
    for point in P.sweep_points(ds):
        sel = ds.sel(point)
        params = M.point_params(point)
        scalar = {a: sel[study.AXES[a]["dim"]].values.item() for a in study.AXES if study.AXES[a]["dim"] in sel.coords}
        rows.append({
            "scene": scene, "run": study.run_id(scene, params),
            "bc": scalar.get("bc", ""), "d0": scalar.get("d0", np.nan), "beta": scalar.get("beta", np.nan),
            "linear_solver": scalar.get("solver", ""),
            "status": str(sel["status"].values), "time_reached_s": float(sel["time_reached"]),
            "n_steps": int(sel["n_steps"]), "n_particles": int(sel["n_particles"]),
            "solver_wall_time_s": float(sel["wall_time"]), "job_wall_time_s": float(sel["benchmark_wall_time"]),
            "cpu_time_s": float(sel["cpu_time"]), "max_rss_MB": float(sel["max_rss"]),
            "particle_steps_per_s": float(sel["n_particles"]) * float(sel["n_steps"]) / max(float(sel["wall_time"]), 1e-9),
            "status_reason": str(sel["status_reason"].values),
        })
    return rows


def error_rows(scene, ds, config):
    entry = config["scenes"][scene]
    geometry = yaml.safe_load(ds.attrs["scene"])
    experiments = study.experiment_specs(config, scene)
    dt = study.sample_interval(config, scene)
    max_shift = config["metrics"]["max_shift"]
    t = ds["time"].values
    rows = []
    for probe in P.all_probes(ds):
        series = P.probe_series(ds, probe)
        for point in P.sweep_points(ds):
            s = series.sel(point).values.astype(float).copy()
            s[t <= 0] = np.nan  # the t = 0 sample precedes the first pressure solve
            params = M.point_params(point)
            row = {"scene": scene, "run": study.run_id(scene, params), "probe": probe,
                   "quantity": series.attrs.get("long_name", series.name), "units": series.attrs.get("units", ""),
                   "bc": params.get("bc", ""), "d0": params.get("d0", np.nan), "beta": params.get("beta", np.nan),
                   "status": str(ds["status"].sel(point).values)}
            if probe in experiments:
                te, ve = study.read_experiment(experiments[probe])
                r = curve_on(te, ve, t)  # on the run's uniform times: the digitised samples are uneven
                row.update(reference="experiment", reference_detail=Path(experiments[probe]["file"]).name,
                           **M.errors(t, s, r, max_shift, dt))
            elif entry["reference"] == "hydrostatic":
                exact = np.full_like(t, M.exact_hydrostatic(ds, geometry, probe))
                row.update(reference="exact", reference_detail="rho0 g (d - y)" if probe in ds["pressure_probe"].values
                           else "still depth d", **M.errors(t, s, exact, 0.0, dt))
            else:
                ref = M.reference_point(ds, point, config)
                ref_id = study.run_id(scene, M.point_params(ref))
                r = series.sel(ref).values
                if ref == point:
                    row.update(reference="self", reference_detail=f"{ref_id} (is the reference)",
                               **M.errors(t, s, r, 0.0, dt))
                else:
                    row.update(reference="finest run", reference_detail=ref_id, **M.errors(t, s, r, max_shift, dt))
                if str(ds["status"].sel(ref).values) != "completed":
                    row["reference_detail"] += f" [reference {ds['status'].sel(ref).values}]"
            row["job_wall_time_s"] = float(ds["benchmark_wall_time"].sel(point))
            rows.append(row)
    return rows


def reference_label(rows):
    """What a panel's errors are measured against: ``finest C1, same beta`` from the reference run's id
    (``scene~C/bc~neumann/d0~0.005/beta~0.52``), else the reference kind (exact, experiment)."""
    if rows["reference"].iloc[0] != "finest run":
        return rows["reference"].iloc[0]
    detail = rows["reference_detail"].iloc[0]
    params = dict(part.split("~") for part in detail.split(" [")[0].split("/")[1:])
    label = "finest " + study.BC_LABELS.get(params.get("bc"), params.get("bc", "run"))
    label += (f", {params['solver']}" if "solver" in params else "") + (", same beta" if "beta" in params else "")
    truncated = sorted({d.split(" [", 1)[1].rstrip("]") for d in rows["reference_detail"] if " [" in d})
    return label + "".join(f" [{t}: errors over its span]" for t in truncated)  # e.g. "reference diverged"


def error_vs_walltime(errors, outputs):
    usable = errors[(errors["reference"] != "self") & np.isfinite(errors["nrms"].astype(float))]
    P.cost_panels(usable, "nrms", ["scene", "probe"], "nrms error (1)", outputs,
                  title=lambda key, group: f"scene {key[0]}, {key[1]} (vs {reference_label(group)})")


def cost_table(runs, errs):
    """The runs' table with each run's nrms per probe (``nrms_<probe>``) and what it is measured against
    (``errors_against``); a reference run's own errors (``self`` rows, zero by construction) are left blank."""
    scored = errs[errs["reference"] != "self"]
    pivot = scored.pivot_table(index="run", columns="probe", values="nrms", aggfunc="first", dropna=False)
    pivot = pivot.reindex(columns=errs["probe"].unique())  # a probe scored only on reference runs stays a column
    pivot.columns = [f"nrms_{c}" for c in pivot.columns]
    against = errs.groupby("run", sort=False)["reference_detail"].first().rename("errors_against")
    return (runs.merge(pivot, left_on="run", right_index=True, how="left")
            .merge(against, left_on="run", right_index=True, how="left").drop(columns=["status_reason"]))


def main(smk):
    config = smk.config
    runs, errs = [], []
    for scene, path in zip(smk.params.scenes, smk.input.collected):
        with xr.open_dataset(path) as ds:
            ds = ds.load()
        runs += run_rows(scene, ds)
        errs += error_rows(scene, ds, config)
    runs, errs = pd.DataFrame(runs), pd.DataFrame(errs)
    out = smk.output
    n_bad = int((runs["status"] != "completed").sum())
    write(runs, out.runs_csv, out.runs_md, "Runs",
          [f"{len(runs)} runs, {n_bad} not completed (their status and reason are listed; their errors cover "
           "the time they reached). Wall and CPU time and peak memory come from the benchmark files; for a run "
           "resumed from a checkpoint, whose benchmark covers only its last start, the job wall time is the "
           "solver's cumulative wall time (its CPU time stays the last start's)."])
    write(errs, out.errors_csv, out.errors_md, "Errors of every run against its reference",
          ["Definitions: see metrics.md. `self` rows are the reference runs themselves (zero error)."])
    defs = pd.DataFrame(M.DEFINITIONS, columns=["metric", "units", "definition"])
    write(defs, out.metrics_csv, out.metrics_md, "Metric definitions",
          [f"s = simulated signal, r = reference, on the scene's probe sample times (every "
           f"{config['output']['sample_interval']} s unless the scene's catalogue entry sets its own "
           "sample_interval, as the dam breaks do); an experiment's curve is interpolated linearly onto those "
           f"times and compared where it is defined; max_shift = {config['metrics']['max_shift']} s. nrms divides "
           "by the reference's largest value, which for an elevation above the bottom or a pressure includes the "
           "still-water part: a range-normalised error (rms / (max r - min r)) is larger by max|r| / (max r - min r)."])
    write(cost_table(runs, errs), out.cost_csv, out.cost_md, "Error against cost",
          ["Every run with its job wall time, CPU time, peak memory (benchmark files) and its nrms error per "
           "probe against the reference `errors_against` names (a reference run itself has no errors; a "
           "reference that did not complete is flagged there, its errors cover the time it reached); see "
           "figure error_vs_walltime."])
    error_vs_walltime(errs, [out.fig_png, out.fig_pdf])
    Path(smk.log[0]).write_text(f"{len(runs)} runs ({n_bad} not completed), {len(errs)} error rows\n")


if "snakemake" in globals():  # run by Snakemake's script directive; importable by the tests otherwise
    main(snakemake)  # noqa: F821
