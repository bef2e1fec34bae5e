"""Shallow-water sway (Bouscasse et al. 2013, series 5): the gauge elevation against the experiment.

Runs config/scenes/bouscasse_sway.yaml (1 m tank, 0.03 m water, X = 0.07 sin(2.0949 t), 33.5 s) once
per start condition and compares the elevation at x = 0.05 m with the experiment's over its window,
t / T = 8.55-11.0 (three bores reach the left wall in it). Printed per run: for each bore, when it
arrives (eta rising through 0.02 m, the experiment's half crest) and its crest height; the rms error
over the window (a time mean on the run's samples, with the experiment interpolated onto them) as a
fraction of the experiment's range; and the wall time. eta is read from the
still level the gauge saw at t = 0 (a constant gauge offset of a fraction of d0 drops out).

    python benchmarks/bouscasse_sway.py [--start tank lab] [--set KEY=VALUE ...] [--nc RUN.nc ...]

``--nc`` reads finished runs instead of running.
"""
import argparse

import numpy as np
import xarray as xr

from solver import load_scene, run
from solver.validation import arrival_time, curve_on, load_reference

SCENE = "config/scenes/bouscasse_sway.yaml"
PERIOD = 2.0 * np.pi / 2.0949  # s
LEVEL = 0.02  # m: the bore arrival level, half the experiment's crest of 0.056-0.060 m
BORES = [(8.5, 9.5), (9.5, 10.5), (10.5, 11.0)]  # t / T windows, each holding one bore at the gauge


def bores(t, eta):
    """``[(arrival t / T, crest m), ...]`` of the bores in :data:`BORES`."""
    out = []
    for lo, hi in BORES:
        keep = (t / PERIOD >= lo) & (t / PERIOD < hi)
        rise = arrival_time(t, eta, t_window=(lo * PERIOD, hi * PERIOD), level=LEVEL)
        out.append((rise / PERIOD, float(eta[keep].max())))
    return out


def compare(ds):
    """The experiment's and the run's bores and the rms error over the experiment's window."""
    ref = load_reference("bouscasse_series5")
    t_ref, eta_ref = ref.time_s.to_numpy(), ref.value.to_numpy() - 0.03
    gauge = ds.elevation.sel(gauge="gauge")
    t, eta = ds.time.values, gauge.values - float(gauge[0])
    if t[-1] < t_ref[-1]:
        raise SystemExit(f"the run ends at {t[-1]:.2f} s, before the experiment's window ({t_ref[-1]:.2f} s)")
    window = (t >= t_ref[0]) & (t <= t_ref[-1])
    err = eta[window] - curve_on(t_ref, eta_ref, t[window])  # on the run's uniform times, not the digitiser's
    return bores(t_ref, eta_ref), bores(t, eta), float(np.sqrt(np.mean(err**2)) / np.ptp(eta_ref))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--start", nargs="+", default=["tank", "lab"], choices=["tank", "lab"],
                        help="excitation.water_at_rest_in of each run")
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    parser.add_argument("--nc", nargs="+", help="finished runs to compare instead of running")
    args = parser.parse_args()
    runs = [(path, xr.open_dataset(path)) for path in args.nc] if args.nc else [
        (f"water_at_rest_in = {start}", run(load_scene(SCENE, [f"excitation.water_at_rest_in={start}",
                                                               "output.snapshot_times=[]", *args.overrides])))
        for start in args.start]
    print("| run | status | bore 1 / 2 / 3 arrival t/T (exp.) | crest 1 / 2 / 3 (m) (exp.) | rms error / range | wall time |")
    print("|---|---|---|---|---|---|")
    for name, ds in runs:
        exp, sim, rms = compare(ds)
        arrivals = " / ".join(f"{s[0]:.3f} ({e[0]:.3f})" for s, e in zip(sim, exp))
        crests = " / ".join(f"{s[1]:.4f} ({e[1]:.3f})" for s, e in zip(sim, exp))
        print(f"| {name} | {ds.attrs['status']} | {arrivals} | {crests} | {rms:.1%} | "
              f"{float(ds.attrs['wall_time_s']):.0f} s |", flush=True)


if __name__ == "__main__":
    main()
