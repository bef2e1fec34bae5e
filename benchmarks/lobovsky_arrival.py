"""Impact arrival at Lobovsky's sensors 1, 3 and 4 (criterion: within 10 %) over resolution and wall condition.

Runs config/scenes/dambreak_lobovsky.yaml (H300, to t sqrt(g/H) = 4, the first impact) once per
(d0, wall condition) and prints, per sensor, the arrival t sqrt(g/H) against the experiment's: the
first rise through 50 % of the first-impact peak of the raw 1 ms signal (the definition
tests/test_validation_scenes.py uses), and the first rise through half the experiment's peak; then the
first peak in units of rho g H (experiment's in brackets) and the run's wall time.

    python benchmarks/lobovsky_arrival.py [--d0 0.01 0.005] [--walls neumann hydrostatic] [--set KEY=VALUE ...]
"""
import argparse

import numpy as np

from solver import load_scene, run
from solver.validation import arrival_time, load_reference

H, G, RHO = 0.3, 9.81, 1000.0
SCALE = np.sqrt(H / G)
WINDOW = (0.0, 4.0 * SCALE)  # the first impact only; the plunging-wave impact comes later
SENSORS = ("sensor1", "sensor3", "sensor4")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--d0", type=float, nargs="+", default=[0.01])
    parser.add_argument("--walls", nargs="+", default=["neumann", "hydrostatic"])
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    args = parser.parse_args()
    print("| d0 | wall | sensor | experiment | own peak | half exp. peak | first peak (exp.) | wall time |")
    print("|---|---|---|---|---|---|---|---|")
    for d0 in args.d0:
        for wall in args.walls:
            scene = load_scene("config/scenes/dambreak_lobovsky.yaml", [
                f"numerics.d0={d0}", f"numerics.wall_pressure={wall}", f"end_time={WINDOW[1]:.4f}",
                "output.snapshot_times=[]", *args.overrides])
            ds = run(scene)
            if ds.attrs["status"] != "completed":
                print(f"| {d0} | {wall} | - | {ds.attrs['status']} at t sqrt(g/H) = "
                      f"{ds.attrs['time_reached'] / SCALE:.2f}: {ds.attrs['status_reason']} | | | | |")
                continue
            for sensor in SENSORS:
                ref = load_reference(f"lobovsky_{sensor}")
                t_exp = arrival_time(ref.time_s, ref.value, 0.5, WINDOW)
                peak_exp = ref.value[ref.time_s <= WINDOW[1]].max()
                p = ds.pressure.sel(pressure_probe=sensor).values
                t = ds.time.values
                own = arrival_time(t, p, 0.5, WINDOW)
                half_exp = arrival_time(t, p, 0.5, WINDOW, level=0.5 * peak_exp)
                pct = [f"{a / SCALE:.3f} ({100 * (a / t_exp - 1):+.1f} %)" for a in (own, half_exp)]
                peak = p[t <= WINDOW[1]].max()
                print(f"| {d0} | {wall} | {sensor} | {t_exp / SCALE:.3f} | {pct[0]} | {pct[1]} | "
                      f"{peak / (RHO * G * H):.3f} ({peak_exp / (RHO * G * H):.3f}) | "
                      f"{float(ds.attrs['wall_time_s']):.0f} s |", flush=True)


if __name__ == "__main__":
    main()
