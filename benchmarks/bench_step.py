"""Throughput of the ISPH step on the 0.6 m x 0.6 m tank filled to 0.3 m (the project's step benchmark).

Runs scene E (sway-excited) for a fixed number of steps after a warm-up (which also compiles),
and prints particles, particle-steps per second, pressure-solver iterations per step and the time
share of each phase, for each resolution and linear solver.

    python benchmarks/bench_step.py [--d0 0.01 0.005] [--solvers jacobi_pcg amg_pcg] [--steps 100] [--threads 1]
"""
import argparse
import time

import numba
import numpy as np

from solver import load_scene
from solver.jit import keep_freed_memory, one_blas_thread
from solver.simulation import Simulation


def measure(d0, solver, steps, warmup):
    scene = load_scene("config/scenes/E_free_sloshing.yaml", [f"numerics.d0={d0}",
                                                              f"numerics.linear_solver={solver}"])
    sim = Simulation(scene)
    for _ in range(warmup):
        sim.step(scene["end_time"])
    sim.timers = dict.fromkeys(sim.timers, 0.0)
    iterations = []
    start = time.perf_counter()
    for _ in range(steps):
        iterations.append(sim.step(scene["end_time"])["pcg_iterations"])
    elapsed = time.perf_counter() - start
    shares = {k: v / elapsed for k, v in sim.timers.items()}
    return sim.particles.n, sim.particles.n * steps / elapsed, float(np.mean(iterations)), shares, elapsed / steps


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--d0", type=float, nargs="+", default=[0.01, 0.005])
    parser.add_argument("--solvers", nargs="+", default=["jacobi_pcg", "amg_pcg"])
    parser.add_argument("--steps", type=int, default=100)
    parser.add_argument("--warmup", type=int, default=30)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    numba.set_num_threads(args.threads)
    keep_freed_memory()  # as solver.run does
    print(f"threads = {args.threads}, {args.steps} steps after {args.warmup} warm-up steps")
    print(f"{'d0':>6} {'solver':>11} {'particles':>9} {'particle-steps/s':>16} {'ms/step':>8} {'iter/step':>9}"
          f" {'neighbours':>10} {'assembly':>9} {'solve':>6} {'rest':>6}")
    for d0 in args.d0:
        for solver in args.solvers:
            with one_blas_thread():  # as solver.run steps a scene
                n, rate, its, shares, per_step = measure(d0, solver, args.steps, args.warmup)
            print(f"{d0:6.3f} {solver:>11} {n:9d} {rate:16,.0f} {1e3 * per_step:8.1f} {its:9.1f}"
                  f" {shares['neighbours']:10.0%} {shares['assembly']:9.0%} {shares['solve']:6.0%} {shares['rest']:6.0%}",
                  flush=True)


if __name__ == "__main__":
    main()
