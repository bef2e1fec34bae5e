"""The still tank's criteria (the README's verification table) for the paper's scheme and for the options beyond it.

Runs config/scenes/hydrostatic.yaml (0.6 m x 0.3 m water, 2 s) once per variant and prints the
criteria: wall pressure at the bottom and at mid-depth against rho0 g (d - y) (mean over the last 0.5 s,
within 3 %), fluid volume drift (within 0.5 %), the largest particle speed at the end and over the last
0.5 s as a fraction of sqrt(g d) (below 1 %), and where the motion sits at the end: rms speed of the
top two rows of water, of the water within 3 h of a side wall, and of the rest.

    python benchmarks/still_tank.py [--variants paper exact_corrected ...] [--d0 0.01] [--set KEY=VALUE ...]
"""
import argparse

import numpy as np

from solver import load_scene, run
from solver.particles import FLUID

VARIANTS = {
    "paper": [],  # C1, zero-velocity dummies, plain gradient, alpha 0.1
    "corrected": ["numerics.free_surface_gradient=corrected"],
    "reflect": ["numerics.wall_velocity=reflect"],
    "exact": ["numerics.wall_pressure=hydrostatic"],
    "exact_corrected": ["numerics.wall_pressure=hydrostatic", "numerics.free_surface_gradient=corrected"],
    "exact_corrected_a0.03": ["numerics.wall_pressure=hydrostatic", "numerics.free_surface_gradient=corrected",
                              "numerics.alpha=0.03"],
    "exact_corrected_a0.02": ["numerics.wall_pressure=hydrostatic", "numerics.free_surface_gradient=corrected",
                              "numerics.alpha=0.02"],
    "exact_corrected_depth_a0.03": ["numerics.wall_pressure=hydrostatic", "numerics.free_surface_gradient=corrected",
                                    "numerics.free_surface_depth_d0=0.5", "numerics.alpha=0.03"],
    "exact_corrected_symmetric_a0.02": ["numerics.wall_pressure=hydrostatic", "numerics.free_surface_gradient=corrected",
                                        "numerics.pressure_gradient=symmetric", "numerics.alpha=0.02"],
}


def criteria(ds, scene):
    g, rho0, d = scene["gravity"], scene["fluid"]["rho0"], scene["fluid"]["fill_depth"]
    scale = np.sqrt(g * d)
    last = ds.pressure.sel(time=slice(float(ds.time[-1]) - 0.5, None)).mean("time")
    err = last / (rho0 * g * (d - ds.probe_y)) - 1
    speed = ds.max_speed.values
    late = ds.step_time.values >= float(ds.step_time[-1]) - 0.5
    rms = [np.nan] * 3  # a run that stopped before its snapshot (diverged) has no particles to split
    if "particle_kind" in ds:
        fluid = ds.particle_kind.values == FLUID
        x, y = ds.particle_x.values[-1][fluid], ds.particle_y.values[-1][fluid]
        s = np.hypot(ds.particle_u.values[-1][fluid], ds.particle_v.values[-1][fluid])
        d0, h = scene["numerics"]["d0"], float(ds.attrs["h"])
        top = y > y.max() - 1.5 * d0
        side = (x < 3 * h) | (x > scene["tank"]["length"] - 3 * h)
        rms = [float(np.sqrt(np.mean(s[m] ** 2))) for m in (top, side & ~top, ~top & ~side)]
    return {
        "status": f"{ds.attrs['status']} at t = {float(ds.step_time[-1]):.2f} s",
        "bottom": float(err.sel(pressure_probe="bottom_centre")),
        "mid_depth": float(err.sel(pressure_probe="wall_mid_depth")),
        "volume": float(ds.fluid_volume[-1] / ds.fluid_volume[0] - 1),
        "speed_end": speed[-1] / scale,
        "speed_late": speed[late].max() / scale,
        "rms": rms,
        "wall_s": float(ds.attrs["wall_time_s"]),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS))
    parser.add_argument("--d0", type=float, default=0.01)
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    args = parser.parse_args()
    print("| variant | status | bottom | mid-depth | volume | max speed end | max speed last 0.5 s | "
          "rms top rows / side walls / rest (m/s) | wall time |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in args.variants:
        scene = load_scene("config/scenes/hydrostatic.yaml", [
            f"numerics.d0={args.d0}", "output.snapshot_times=[2.0]", *VARIANTS[name], *args.overrides])
        c = criteria(run(scene), scene)
        print(f"| {name} | {c['status']} | {c['bottom']:+.2%} | {c['mid_depth']:+.2%} | {c['volume']:+.3%} | "
              f"{c['speed_end']:.2%} | {c['speed_late']:.2%} | {' / '.join(f'{r:.4f}' for r in c['rms'])} | "
              f"{c['wall_s']:.0f} s |", flush=True)


if __name__ == "__main__":
    main()
