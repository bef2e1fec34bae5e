"""Predict the cost of a study (CPU hours per scene) before running it.

Model: a run costs particles x steps / throughput(particles) seconds on one thread, with
particles counted exactly by the solver's geometry, steps = end_time x max(1 / dt_max, steps per
simulated second measured at d0_m scaled by d0_m / d0), and throughput = a N^b fitted to the
measured runs (particles x steps / solver wall time) when their particle counts span a factor of
two, else their median throughput (config cost.particle_steps_per_second without any run). A scene
with runs of its own scales that throughput by their median ratio of measured to fitted throughput
(its pressure solves take more or fewer iterations than the average scene's: B's shallow water about
1.5 times fewer).

Snakemake: ``snakemake predict_cost --configfile config/smoke.yaml`` calibrates on the smoke runs and
predicts config cost.predict_for (default config/config.yaml). Command line:
``python workflow/scripts/predict_cost.py --study config/config.yaml --calibrate results/smoke/collected/*.nc``.
"""
import argparse
import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

sys.path.insert(0, str(Path(__file__).resolve().parent))
import study  # noqa: E402
from tableio import write  # noqa: E402


def measurements(paths):
    rows = []
    for path in paths:
        with xr.open_dataset(path) as ds:
            scene = ds.attrs["scene_name"]
            dims = ds.attrs["sweep_dimensions"].split()
            stacked = ds[["n_particles", "n_steps", "wall_time", "time_reached", "status"]]
            frame = stacked.to_dataframe().reset_index() if dims else stacked.to_dataframe()
            for _, r in frame.iterrows():
                d0 = r["d0"] if "d0" in frame else float(ds["d0"])
                rows.append({"scene": scene, "d0": float(d0), "n": float(r["n_particles"]),
                             "steps": float(r["n_steps"]), "wall": float(r["wall_time"]),
                             "t": float(r["time_reached"]), "status": r["status"]})
    return pd.DataFrame(rows, columns=["scene", "d0", "n", "steps", "wall", "t", "status"])


#: the particle counts a power-law fit needs: largest / smallest (one resolution spans only the
#: scenes' differences, a few per cent, and a fit through them extrapolates wildly)
MIN_SPREAD = 2.0


def completed_runs(meas):
    """The measured runs a throughput can be read from, and that throughput (particle-steps/s)."""
    ok = meas[(meas["status"] == "completed") & (meas["wall"] > 0.5)] if len(meas) else meas
    return ok, ok["n"] * ok["steps"] / ok["wall"]


def throughput_model(meas, default):
    """``(rate(n), description)``: a N^b fitted over at least two resolutions, else one constant (the
    measured median when there are runs, else ``default``)."""
    ok, rate = completed_runs(meas)
    if len(ok) == 0:
        return (lambda n: default), f"constant {default:.3g} particle-steps/s (config cost)"
    if ok["n"].max() < MIN_SPREAD * ok["n"].min():
        median = float(rate.median())
        return (lambda n: median), (f"constant {median:.3g} particle-steps/s, the median of {len(ok)} runs "
                                    f"of {ok['n'].min():.0f}-{ok['n'].max():.0f} particles (too narrow a "
                                    "range for a fit)")
    b, log_a = np.polyfit(np.log(ok["n"]), np.log(rate), 1)
    return (lambda n: float(np.exp(log_a) * n ** b)), (
        f"throughput = {np.exp(log_a):.3g} N^{b:.3f} particle-steps/s fitted to {len(ok)} runs")


def measured_seconds(stem):
    """:func:`study.job_wall_time` of the study run ``stem`` (``stem.benchmark.tsv`` and ``stem.nc``);
    NaN when the run has not been made."""
    bench, nc = stem.with_name(stem.name + ".benchmark.tsv"), stem.with_name(stem.name + ".nc")
    if not bench.is_file():
        return np.nan
    solver_wall = 0.0
    if nc.is_file():
        with xr.open_dataset(nc) as ds:
            solver_wall = float(ds.attrs["wall_time_s"])
    return study.job_wall_time(study.read_benchmark(bench), solver_wall)


def predict(study_config, meas, default_rate):
    rate, model = throughput_model(meas, default_rate)
    table = study.main_runs(study.run_table(study_config))  # the stability variants are not costed here
    rows = []
    for run, row in table.iterrows():
        params = study.run_params(table, run)
        scene = study.resolve_scene(study_config, row["scene"], params)
        n = study.particle_count(scene)
        sps = 1.0 / scene["numerics"]["dt_max"]
        m = meas[(meas["scene"] == row["scene"]) & (meas["t"] > 0)] if len(meas) else meas  # study scene keys
        speed = 1.0
        steps_from = "1 / dt_max (no run of this scene measured: a lower bound)"
        if len(m):
            finished = m[m["status"] == "completed"]  # a diverged run's steps per second are no guide
            k = (finished if len(finished) else m)["d0"].idxmin()
            scaled = m.loc[k, "steps"] / m.loc[k, "t"] * m.loc[k, "d0"] / scene["numerics"]["d0"]
            if scaled > sps:
                steps_from = f"its d0 = {m.loc[k, 'd0']:g} run to {m.loc[k, 't']:g} s, scaled by d0"
            sps = max(sps, scaled)
            ok, measured = completed_runs(m)
            if len(ok):
                speed = float(np.median(measured / ok["n"].map(rate)))
        steps = scene["end_time"] * sps
        seconds = n * steps / (rate(n) * speed)
        measured = measured_seconds(Path(study.REPO) / study_config["results_dir"] / "runs" / run)
        rows.append({"scene": row["scene"], "run": run, "particles": n, "steps": round(steps),
                     "steps_from": steps_from, "predicted_s": seconds, "measured_s": measured})
    runs = pd.DataFrame(rows)
    per_scene = runs.groupby("scene", sort=False).agg(runs=("run", "size"), particles_max=("particles", "max"),
                                                      predicted_cpu_h=("predicted_s", "sum"),
                                                      measured_cpu_h=("measured_s", lambda s: s.sum(min_count=1)),
                                                      steps_from=("steps_from", lambda s: "; ".join(dict.fromkeys(s))))
    per_scene["predicted_cpu_h"] /= 3600
    per_scene["measured_cpu_h"] /= 3600
    per_scene = per_scene.reset_index()
    total = pd.DataFrame([{"scene": "total", "runs": len(runs), "particles_max": runs["particles"].max(),
                           "predicted_cpu_h": per_scene["predicted_cpu_h"].sum(),
                           "measured_cpu_h": per_scene["measured_cpu_h"].sum(min_count=1), "steps_from": ""}])
    return pd.concat([per_scene, total], ignore_index=True), runs, model


def report(frame, model, target, cores):
    lines = [f"Predicted cost of {target} ({model}):", frame.to_string(index=False, float_format=lambda v: f"{v:.3g}"),
             f"=> about {frame['predicted_cpu_h'].iloc[-1] / cores:.3g} h wall on {cores} cores "
             f"(one thread per run)"]
    return "\n".join(lines)


def from_snakemake(smk):
    target = smk.input.study
    study_config = study.validate_config(study.load_config(study.REPO / target))
    meas = measurements(smk.input.collected)
    frame, runs, model = predict(study_config, meas, smk.config["cost"]["particle_steps_per_second"])
    text = report(frame, model, target, os.cpu_count())  # this machine's cores (not a param: -j reruns nothing)
    print(text)
    Path(smk.log[0]).write_text(text + "\n\nper run:\n" + runs.to_string(index=False) + "\n")
    write(frame, smk.output.csv, smk.output.md, f"Predicted cost of {target}",
          [model + ".", "CPU hours as a cluster bills them: the job wall time of each run, one thread a run "
           "(not the CPU time the process used, which is less when jobs share cores); measured_cpu_h is that "
           "job wall time of the study's runs where they exist (study.job_wall_time). steps_from says where a "
           "scene's step counts come from: its finest completed measured run, scaled by d0, or, with no run "
           "of the scene measured, 1 / dt_max, a lower bound (scene B at d0 = 0.005 takes 3.5 times as many)."])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--study", default="config/config.yaml", help="study config to predict")
    parser.add_argument("--calibrate", nargs="*", default=[], help="collected scene datasets to fit the throughput")
    parser.add_argument("--rate", type=float, default=7.0e4, help="particle-steps/s without calibration")
    parser.add_argument("--cores", type=int, default=2)
    args = parser.parse_args(argv)
    study_config = study.validate_config(study.load_config(args.study))
    frame, _, model = predict(study_config, measurements(args.calibrate), args.rate)
    print(report(frame, model, args.study, args.cores))


if "snakemake" in globals():
    from_snakemake(snakemake)  # noqa: F821
elif __name__ == "__main__":
    main()
