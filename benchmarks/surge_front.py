"""Dam-break surge front against Koshizuka & Oka (1996) and Martin & Moyce (1952) (the project's front criterion).

Runs config/scenes/dambreak_koshizuka.yaml (column L = 0.146 m, aspect 2) once per (d0 as a fraction
L/n, wall condition), its front gauge sampled every 5 ms to T = t sqrt(2g/L) = 2.9 (the same front as
particle snapshots at those times give, tests/test_validation_scenes.py), and prints the error at
every experimental time point with T <= 2.5 (the project's criterion: within 10 %, no time shift), for
K&O's experiment and, the same run scaled by its column width, for Martin & Moyce's two series with the
same column aspect (n^2 = 2).

    python benchmarks/surge_front.py [--n 10 15 20] [--walls neumann hydrostatic] [--set KEY=VALUE ...]
"""
import argparse

import numpy as np

from solver import load_scene, run
from solver.validation import load_reference

L, G, T_MAX = 0.146, 9.81, 2.5
SERIES = {"K&O": ("koshizuka_oka_surge", L), "M&M 2.25 in": ("martin_moyce_a2.25in", 2.25 * 0.0254),
          "M&M 1.125 in": ("martin_moyce_a1.125in", 1.125 * 0.0254)}


def errors(t, z, name, width):
    """Front error z_sim / z_exp - 1 at the reference's points with T <= T_MAX, both in units of width."""
    ref = load_reference(name)
    T_ref = ref.time_s.to_numpy() * np.sqrt(2 * G / width)
    Z_ref = ref.value.to_numpy() / width
    keep = T_ref <= T_MAX + 1e-9
    T_sim, Z_sim = t * np.sqrt(2 * G / L), z / L
    return T_ref[keep], np.interp(T_ref[keep], T_sim, Z_sim) / Z_ref[keep] - 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, nargs="+", default=[15], help="d0 = L / n")
    parser.add_argument("--walls", nargs="+", default=["neumann"])
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    args = parser.parse_args()
    print("| d0 | wall | series | error at T (%) | worst | wall time |")
    print("|---|---|---|---|---|---|")
    for n in args.n:
        for wall in args.walls:
            scene = load_scene("config/scenes/dambreak_koshizuka.yaml", [
                f"numerics.d0={L / n!r}", f"numerics.wall_pressure={wall}", "end_time=0.25",
                "output.sample_interval=0.005", "output.snapshot_times=[]", *args.overrides])
            ds = run(scene)
            if ds.attrs["status"] != "completed":
                print(f"| L/{n} | {wall} | - | {ds.attrs['status']}: {ds.attrs['status_reason']} | | |")
                continue
            t, z = ds["time"].values, ds["surge_front"].sel(front_gauge="front").values
            for series, (name, width) in SERIES.items():
                T, err = errors(t, z, name, width)
                worst = err[np.argmax(np.abs(err))]
                cells = ", ".join(f"{100 * e:+.1f} ({x:.2f})" for x, e in zip(T, err))
                print(f"| L/{n} | {wall} | {series} | {cells} | {100 * worst:+.1f} % | "
                      f"{float(ds.attrs['wall_time_s']):.0f} s |", flush=True)


if __name__ == "__main__":
    main()
