"""Pre-analysis of the relaxation coefficient alpha on the hydrostatic tank (METHOD.md section 1).

For each alpha (and wall condition) runs config/scenes/hydrostatic.yaml and prints, over the last
0.5 s: the wall-pressure error at the bottom and at mid-depth against rho0 g (d - y), the pressure
oscillation (standard deviation), the volume drift and the largest particle speed at the end.

    python benchmarks/calibrate_alpha.py [--alphas 0 0.001 0.01 0.05 0.1 0.5 1] [--set KEY=VALUE ...]
"""
import argparse

import numpy as np

from solver import load_scene, run


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="config/scenes/hydrostatic.yaml")
    parser.add_argument("--alphas", type=float, nargs="+", default=[0.0, 1e-3, 1e-2, 0.05, 0.1, 0.3, 0.5, 1.0])
    parser.add_argument("--walls", nargs="+", default=["neumann"])
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    args = parser.parse_args()
    print("wall        alpha   status     bottom_err  middepth_err  p_std/p   vol_drift  max_speed/sqrt(gd)")
    for wall in args.walls:
        for alpha in args.alphas:
            scene = load_scene(args.scene, [f"numerics.alpha={alpha}", f"numerics.wall_pressure={wall}",
                                            *args.overrides])
            ds = run(scene)
            g, rho0, d = scene["gravity"], scene["fluid"]["rho0"], scene["fluid"]["fill_depth"]
            last = ds.sel(time=slice(ds.time[-1] - 0.5, None))
            exact = rho0 * g * (d - ds.probe_y)
            mean = last.pressure.mean("time")
            err = (mean - exact) / exact
            std = float((last.pressure.std("time") / exact).max())
            vol = float(ds.fluid_volume[-1] / ds.fluid_volume[0] - 1)
            speed = float(ds.max_speed[-1] / np.sqrt(g * d))
            print(f"{wall:10s} {alpha:6.3g}  {ds.attrs['status']:9s} {float(err.sel(pressure_probe='bottom_centre')):+10.4f}"
                  f"  {float(err.sel(pressure_probe='wall_mid_depth')):+11.4f}  {std:8.4f} {vol:+10.5f}  {speed:10.4f}",
                  flush=True)


if __name__ == "__main__":
    main()
