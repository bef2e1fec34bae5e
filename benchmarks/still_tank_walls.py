"""Which walls make the C1 still tank noisy: C1 on the floor or on the side walls only.

A diagnostic for docs/shortfalls.md (the still tank). It runs config/scenes/hydrostatic.yaml (2 s, d0 = 0.01)
with C1 (zero right-hand side) on one set of wall dummies and the exact condition (the hydrostatic row of
``numerics.wall_pressure = hydrostatic``) on the other, by overriding the right-hand side type that
:meth:`solver.simulation.Simulation.pressure_roles` gives the dummies, and prints the criteria of
``benchmarks/still_tank.py``. On a side wall of a still tank the exact condition is dp/dn = 0, as C1's; the
two rows differ only by the hydrostatic offsets ``rho0 g (y_j - y_i)`` that the exact row adds, so C1's
harmonic average reproduces the hydrostatic field only where a dummy's support is complete.

    python benchmarks/still_tank_walls.py [--set KEY=VALUE ...]
"""
import argparse
import unittest.mock

from solver import load_scene, ppe, run
from solver.simulation import Simulation

from still_tank import criteria

SPLITS = {"C1 everywhere": None, "C1 floor, exact side walls": "side", "exact floor, C1 side walls": "floor"}


def mixed_walls(exact_on, length):
    """A ``pressure_roles`` giving the dummies of ``exact_on`` ('side' or 'floor') the exact row."""
    roles = Simulation.pressure_roles

    def pressure_roles(sim, ptr, idx, surface):
        role, rhs_type = roles(sim, ptr, idx, surface)
        x = sim.particles.x
        side = sim.wall & ((x < 0) | (x > length))
        rhs_type[side if exact_on == "side" else sim.wall & ~side] = ppe.HYDROSTATIC
        return role, rhs_type

    return pressure_roles


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    args = parser.parse_args()
    print("| walls | bottom | mid-depth | volume | max speed end | max speed last 0.5 s | "
          "rms top rows / side walls / rest (m/s) |")
    print("|---|---|---|---|---|---|---|")
    for name, exact_on in SPLITS.items():
        scene = load_scene("config/scenes/hydrostatic.yaml", [
            "numerics.d0=0.01", "output.snapshot_times=[2.0]", "numerics.wall_pressure=neumann", *args.overrides])
        if exact_on is None:
            ds = run(scene)
        else:
            with unittest.mock.patch.object(Simulation, "pressure_roles",
                                            mixed_walls(exact_on, scene["tank"]["length"])):
                ds = run(scene)
        c = criteria(ds, scene)
        print(f"| {name} | {c['bottom']:+.2%} | {c['mid_depth']:+.2%} | {c['volume']:+.3%} | {c['speed_end']:.2%} | "
              f"{c['speed_late']:.2%} | {' / '.join(f'{r:.4f}' for r in c['rms'])} |", flush=True)


if __name__ == "__main__":
    main()
