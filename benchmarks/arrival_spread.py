"""Spread of the dam-break impact arrivals over realizations that differ only in their time steps.

The time step is shortened so that every output time is hit exactly, so a different probe sampling
interval changes the step sequence at round-off level and nothing else in the model. After an impact
these differences grow, and one run is one realization out of a spread. This script runs one scene
once per sampling interval and prints, per pressure sensor, the arrival t sqrt(g/H) of each run by
the tests' definition (first rise through 50 % of the run's own first-impact peak, raw signal) and by
the first rise through half the experiment's first peak, then their mean, standard deviation and
range, the mean error against the experiment, and the mean pressure over t sqrt(g/H) = 3-4.

Lobovsky H300 and Buchner are the same dimensionless dam break (tank 5.366 H, column 2 H, Lobovsky's
sensor 4 and Buchner's P1 both at 0.267 H on the far wall), so at equal H / d0 their runs are the same
flow up to these realization differences (`--scene lobovsky --d0 0.01` against `--scene buchner --d0 0.02`).

    python benchmarks/arrival_spread.py --scene buchner|lobovsky [--d0 0.02] [--intervals 0.8e-3 ...]
                                        [--set KEY=VALUE ...]
"""
import argparse

import numpy as np

from solver import load_scene, run
from solver.validation import arrival_time, load_reference, time_mean

G, RHO = 9.81, 1000.0
SCENES = {  # scene file, H, {sensor: end of the first-impact window in t sqrt(g/H)}
    "lobovsky": ("dambreak_lobovsky.yaml", 0.3, {"sensor1": 4.0, "sensor3": 4.0, "sensor4": 4.0}),
    "buchner": ("dambreak_buchner.yaml", 0.6, {"P1": 4.5}),
}


def mean_over_3_to_4(t, p):
    """Time mean of p over t sqrt(g/H) = 3-4: the digitised experiments are sampled unevenly, so a
    plain mean of their samples is biased (Lobovsky's sensor 3: 0.721 against 0.686 rho g H)."""
    return time_mean(t, p, 3.0, 4.0)


def experiment(name, height, t_end):
    """The experiment's arrival (tests' definition), half its first peak and its mean over T = 3-4,
    in t sqrt(g/H) and rho g H."""
    ref = load_reference(name)
    t = ref.time_s.to_numpy() / np.sqrt(height / G)
    p = ref.value.to_numpy() / (RHO * G * height)
    return arrival_time(t, p, 0.5, (0.0, t_end)), 0.5 * p[t <= t_end].max(), mean_over_3_to_4(t, p)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", choices=list(SCENES), required=True)
    parser.add_argument("--d0", type=float, default=0.02)
    parser.add_argument("--intervals", type=float, nargs="+", default=[0.8e-3, 0.9e-3, 1.0e-3, 1.1e-3, 1.2e-3],
                        help="probe sampling intervals (s), one realization each")
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    args = parser.parse_args()
    scene_file, height, windows = SCENES[args.scene]
    scale = np.sqrt(height / G)
    exp = {sensor: experiment(f"{args.scene}_{sensor}", height, t_end) for sensor, t_end in windows.items()}
    results = {sensor: [] for sensor in windows}  # (own peak, half exp. peak, mean p over T = 3-4) per run
    print(f"{args.scene}, d0 = {args.d0} (H / d0 = {height / args.d0:.0f}), C1 unless --set says otherwise")
    print("| sampling interval | sensor | own peak | half exp. peak | mean p, T = 3-4 (rho g H) | wall time |")
    print("|---|---|---|---|---|---|")
    for interval in args.intervals:
        scene = load_scene(f"config/scenes/{scene_file}", [
            f"numerics.d0={args.d0}", f"end_time={max(windows.values()) * scale:.4f}", "output.snapshot_times=[]",
            f"output.sample_interval={interval}", "numerics.linear_solver=amg_pcg",
            "numerics.amg_smoother_blocks=1", *args.overrides])
        ds = run(scene)
        if ds.attrs["status"] != "completed":
            print(f"| {interval} | - | {ds.attrs['status']}: {ds.attrs['status_reason']} | | | |")
            continue
        t = ds.time.values / scale
        for sensor, t_end in windows.items():
            p = ds.pressure.sel(pressure_probe=sensor).values / (RHO * G * height)
            row = (arrival_time(t, p, 0.5, (0.0, t_end)), arrival_time(t, p, 0.5, (0.0, t_end), level=exp[sensor][1]),
                   mean_over_3_to_4(t, p))
            results[sensor].append(row)
            print(f"| {interval * 1e3:.2f} ms | {sensor} | {row[0]:.3f} | {row[1]:.3f} | {row[2]:.3f} | "
                  f"{float(ds.attrs['wall_time_s']):.0f} s |", flush=True)
    print("\n| sensor | experiment | definition | mean | std | range | mean error | mean p, T = 3-4 (exp.) |")
    print("|---|---|---|---|---|---|---|---|")
    for sensor, rows in results.items():
        if not rows:
            continue
        t_exp, _, p_exp = exp[sensor]
        rows = np.array(rows)
        for k, name in enumerate(("own peak", "half exp. peak")):
            a = rows[:, k]
            print(f"| {sensor} | {t_exp:.3f} | {name} | {a.mean():.3f} | {a.std(ddof=1) if a.size > 1 else 0:.3f} | "
                  f"{a.min():.3f}-{a.max():.3f} | {100 * (a.mean() / t_exp - 1):+.1f} % | "
                  f"{rows[:, 2].mean():.3f} ({p_exp:.3f}) |")


if __name__ == "__main__":
    main()
