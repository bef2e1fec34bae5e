"""Snakemake adapter: the validation criteria of every run of a scene with real experiments, against
its job wall time (table ``validation`` and figure ``validation_vs_walltime``).

Each experimental series in the config (``scenes.<S>.experiments.<probe>``) may list ``criteria``; they
are evaluated in the series' own dimensionless units (the CSV's columns: t / time_scale and
(value - value_offset) / value_scale, so t sqrt(g/H) and p / (rho g H) for a dam break):

- ``arrival``: when the first impact arrives, the first rise through 50 % of the largest value within
  ``window`` (:func:`solver.validation.arrival_time`), the same definition for the run and for the
  experiment's curve; error = t_run / t_experiment - 1.
- ``front``: the worst relative error z_run / z_experiment - 1 at the experiment's points with
  t <= ``until`` (the run interpolated to them); the largest in magnitude is reported.
- ``mean``: the time mean over ``window`` (:func:`solver.validation.time_mean` for both);
  error = mean_run / mean_experiment - 1.
- ``rms_of_range``: the rms of run - experiment over the experiment's span, on the run's samples,
  divided by the experiment's range (max - min); the value is the error.

A criterion is met when |error| <= ``tolerance`` (when it has one). A criterion with a tolerance is
missed ("outside") also by a run that diverged before the end of its window ("outside (diverged)") and,
for an arrival, by a run whose signal is defined throughout the window but never positive ("outside
(no impact)"); a run that failed or was stopped before the end of the window, or whose signal is
undefined there, is "not measurable". The judged criteria, met or missed, are the table's denominator.
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr
from solver.validation import arrival_time, curve_on, time_mean

sys.path.insert(0, str(Path(__file__).resolve().parent))
import metrics as M  # noqa: E402
import plotting as P  # noqa: E402
import study  # noqa: E402
from tableio import write  # noqa: E402


def describe(criterion):
    kind = criterion["kind"]
    if kind == "arrival":
        lo, hi = criterion["window"]
        return f"arrival (50 % of the largest value, t in [{lo:g}, {hi:g}])"
    if kind == "front":
        return f"front, worst error up to t = {criterion['until']:g}"
    if kind == "mean":
        lo, hi = criterion["window"]
        return f"mean over t in [{lo:g}, {hi:g}]"
    return "rms error / range of the experiment"


def evaluate(criterion, t, s, te, ve):
    """``(run value, experiment value, error)`` of one criterion; the signals in the experiment's units."""
    kind = criterion["kind"]
    if kind == "arrival":
        window = tuple(criterion["window"])
        t_run = arrival_time(t, s, 0.5, window)
        t_exp = arrival_time(te, ve, 0.5, window)
        return t_run, t_exp, t_run / t_exp - 1.0
    if kind == "mean":
        lo, hi = criterion["window"]
        m_run, m_exp = time_mean(t, s, lo, hi), time_mean(te, ve, lo, hi)
        return m_run, m_exp, m_run / m_exp - 1.0
    if kind == "front":
        keep = te <= criterion["until"] * (1 + 1e-9)
        ok = np.isfinite(s)
        z = np.interp(te[keep], t[ok], s[ok], left=np.nan, right=np.nan)
        rel = z / ve[keep] - 1.0
        k = int(np.nanargmax(np.abs(rel))) if np.isfinite(rel).any() else 0
        return z[k], ve[keep][k], rel[k]
    r = curve_on(te, ve, t)
    both = np.isfinite(s) & np.isfinite(r)
    value = float(np.sqrt(np.mean((s[both] - r[both]) ** 2)) / (ve.max() - ve.min())) if both.sum() > 1 else np.nan
    return value, 0.0, value


def criterion_end(criterion, te):
    """The latest (dimensionless) time a run must reach for the criterion to be measurable."""
    if criterion["kind"] in ("arrival", "mean"):
        return criterion["window"][1]
    if criterion["kind"] == "front":
        return float(te[te <= criterion["until"] * (1 + 1e-9)].max())
    return float(te.max())


def file_units(spec, t, value=0.0):
    """``(t, value)`` from s and SI back to the experiment file's own units (read_experiment's inverse)."""
    return ((np.asarray(t, float) - spec["time_shift"]) / spec["time_scale"],
            (np.asarray(value, float) - spec["value_offset"]) / spec["value_scale"])


def unmeasured_verdict(criterion, status, reached, end, t, s):
    """The verdict of a criterion with a tolerance that has no error: a divergence before the window's
    end, or an arrival criterion whose run never presses in the window, misses it; anything else
    (a failed or stopped run, an undefined signal) leaves it unjudged."""
    if status == "diverged" and reached < end * (1 - 1e-9):
        return "outside (diverged)"
    if criterion["kind"] == "arrival" and reached >= end * (1 - 1e-9):
        lo, hi = criterion["window"]
        inside = (t >= lo) & (t <= hi)
        if inside.any() and np.isfinite(s[inside]).all() and not np.any(s[inside] > 0):
            return "outside (no impact)"
    return "not measurable"


def is_judged(verdicts):
    return verdicts.str.startswith(("within", "outside"))


def criterion_rows(scene, ds, config):
    rows = []
    t = ds["time"].values
    for probe, spec in study.experiment_specs(config, scene).items():
        if not spec.get("criteria"):
            continue
        te, ve = file_units(spec, *study.read_experiment(spec))
        tu = file_units(spec, t)[0]
        series = P.probe_series(ds, probe)
        for point in P.sweep_points(ds):
            s = file_units(spec, 0.0, series.sel(point).values.astype(float))[1]
            reached = file_units(spec, float(ds["time_reached"].sel(point)))[0]
            params = M.point_params(point)
            for criterion in spec["criteria"]:
                row = {"scene": scene, "probe": probe, "criterion": describe(criterion),
                       "bc": params.get("bc", ""), "d0": params.get("d0", np.nan),
                       "status": str(ds["status"].sel(point).values)}
                run_value = exp_value = error = np.nan
                end = criterion_end(criterion, te)
                if reached >= end * (1 - 1e-9):
                    run_value, exp_value, error = evaluate(criterion, tu, s, te, ve)
                tol = criterion.get("tolerance")
                if not np.isfinite(error):
                    verdict = ("not measurable" if tol is None
                               else unmeasured_verdict(criterion, row["status"], reached, end, tu, s))
                else:
                    verdict = "reported" if tol is None else "within" if abs(error) <= tol else "outside"
                row.update(run=float(run_value), experiment=float(exp_value), error=float(error),
                           tolerance=np.nan if tol is None else float(tol), verdict=verdict,
                           job_wall_time_s=float(ds["benchmark_wall_time"].sel(point)),
                           reference_detail=f"{spec['label']} ({Path(spec['file']).name})")
                rows.append(row)
    return rows


def main(smk):
    rows = []
    for scene, path in zip(smk.params.scenes, smk.input.collected):
        with xr.open_dataset(path) as ds:
            rows += criterion_rows(scene, ds.load(), smk.config)
    table = pd.DataFrame(rows)
    n_met = int((table["verdict"] == "within").sum()) if len(table) else 0
    n_judged = int(is_judged(table["verdict"]).sum()) if len(table) else 0
    write(table, smk.output.csv, smk.output.md, "Validation against the experiments",
          ["Each criterion in the experiment's own dimensionless units (t sqrt(g/H), p / (rho g H) for the "
           "dam breaks; t sqrt(2g/L), z / L for the Koshizuka & Oka front; t / T and m for the Bouscasse "
           "gauge). `error` is relative (run / experiment - 1), except for the rms error, a fraction of "
           "the experiment's range; `tolerance` is the acceptance criterion of the project's validation (10 %). Definitions: "
           "workflow/scripts/validation_table.py.",
           f"{n_met} of {n_judged} judged criteria within their tolerance (a run that diverged before a "
           "criterion's window ended misses it; one that failed or was stopped leaves it unjudged)."])
    P.cost_panels(table.assign(abs_error=table["error"].abs()) if len(table) else table, "abs_error",
                  ["scene", "probe", "criterion"], "|error| (1)", [smk.output.png, smk.output.pdf],
                  title=lambda key, group: f"{key[0]} {key[1]}: {key[2]}", tolerance="tolerance")
    Path(smk.log[0]).write_text(f"{len(table)} criterion rows, {n_met} of {n_judged} within tolerance\n")


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
