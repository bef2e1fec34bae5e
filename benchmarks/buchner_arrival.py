"""Impact arrival at Buchner's sensors P1 and P2 (criterion: within 10 %), for the paper's wall condition and beyond.

Runs config/scenes/dambreak_buchner.yaml (H = 0.6 m column, 1.9 s) once per wall condition and prints,
per sensor, the arrival t sqrt(g/H) against the experiment's (Buchner 2002 as in Marrone et al. 2011):
the first rise through 50 % of the first-impact peak (P1: t sqrt(g/H) <= 4.5, before the plunging
wave's impact; P2: <= 6.0, past its run-up hump), for the raw 1 ms signal ("own peak", the definition the Lobovsky test
uses), and the first rise through half the experiment's peak for the raw signal and its 5 and 10 ms
centred moving means; then the first peak and the mean over t sqrt(g/H) = 3-4 in units of rho g H.

    python benchmarks/buchner_arrival.py [--d0 0.01] [--walls neumann hydrostatic] [--set KEY=VALUE ...]
"""
import argparse

import numpy as np

from solver import load_scene, run
from solver.validation import arrival_time, load_reference, time_mean

H, G, RHO = 0.6, 9.81, 1000.0
SCALE = np.sqrt(H / G)
WINDOWS = {"P1": (0.0, 4.5 * SCALE), "P2": (0.0, 6.0 * SCALE)}  # as the tests: P1 before the plunging impact, P2 past its run-up hump


def arrivals(ds):
    rows = []
    for probe, window in WINDOWS.items():
        ref = load_reference(f"buchner_{probe}")
        t_exp = arrival_time(ref.time_s, ref.value, 0.5, window)
        level = 0.5 * ref.value[ref.time_s <= window[1]].max()
        p = ds.pressure.sel(pressure_probe=probe)
        t = ds.time.values
        own = arrival_time(t, p.values, 0.5, window)
        at_level = [arrival_time(t, p.rolling(time=n, center=True).mean().values, 0.5, window, level=level)
                    for n in (1, 5, 10)]
        mid = float(p.sel(time=slice(3 * SCALE, 4 * SCALE)).mean())
        mid_exp = time_mean(ref.time_s, ref.value, 3 * SCALE, 4 * SCALE)
        rows.append((probe, t_exp / SCALE, own / SCALE, [a / SCALE for a in at_level],
                     float(p.sel(time=slice(0, window[1])).max()) / (RHO * G * H),
                     2 * level / (RHO * G * H), mid / (RHO * G * H), mid_exp / (RHO * G * H)))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--d0", type=float, default=0.01)
    parser.add_argument("--walls", nargs="+", default=["neumann", "hydrostatic"])
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    args = parser.parse_args()
    print("| wall | sensor | experiment | own peak | half exp. peak: raw / 5 ms / 10 ms mean | "
          "first peak (exp.) | mean at T = 3-4 (exp.) | wall time |")
    print("|---|---|---|---|---|---|---|---|")
    for wall in args.walls:
        scene = load_scene("config/scenes/dambreak_buchner.yaml", [
            f"numerics.d0={args.d0}", f"numerics.wall_pressure={wall}", "output.snapshot_times=[]",
            *args.overrides])
        ds = run(scene)
        for probe, t_exp, own, levels, peak, peak_exp, mid, mid_exp in arrivals(ds):
            pct = [f"{a:.3f} ({100 * (a / t_exp - 1):+.1f} %)" for a in [own, *levels]]
            print(f"| {wall} | {probe} | {t_exp:.3f} | {pct[0]} | {' / '.join(pct[1:])} | "
                  f"{peak:.3f} ({peak_exp:.3f}) | {mid:.3f} ({mid_exp:.3f}) | "
                  f"{float(ds.attrs['wall_time_s']):.0f} s |", flush=True)


if __name__ == "__main__":
    main()
