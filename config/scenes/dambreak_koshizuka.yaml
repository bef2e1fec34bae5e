# Dam break, surge front: Koshizuka & Oka 1996, "Moving-particle semi-implicit method for
# fragmentation of incompressible fluid", Nucl. Sci. Eng. 123:421-434 (doi:10.13182/NSE96-A24205).
# Reference: data/reference/koshizuka_oka_1996_surge_exp_pysph.csv (experiment shown in that paper,
# digitised by PySPH); T = t sqrt(2 g / L), Z = z / L with L = 0.146 m the column width.
# Stated: column L = 0.146 m wide, 2L = 0.292 m high, against the left wall; tank 4L = 0.584 m long.
# Assumed: tank height 0.35 m (not in the source; only the run-up after T ~ 3.3 can reach it, after
#   the compared window); water at rest at t = 0 (the gate is removed instantly, no gate model).
# Measured: the front gauge `front` (probes.front, solver.validation.front_position) at every probe
#   sample (5 ms, T = 0.058) up to end_time = 0.26 s = 3 sqrt(L / (2 g)) (T = 3.01); the tests compute
#   the same from particle snapshots (solver.validation.surge_front).
# Resolution: use d0 = L / n (n integer, e.g. 0.146 / 15 = 9.733 mm) so that the lattice column has
#   exactly the experiment's width; at d0 = 0.01 the lattice rounds it to 0.15 m (+2.7 %).
# In the study (config/config.yaml): d0 = 0.0146, 0.00973, 0.0073 (L/10, L/15, L/20), C1 and C2,
#   2 s a run; worst error up to T = 2.5 with C1 +8.8 / +10.3 / +11.6 % (README).
# Cost (measured, shared 2-core machine, after the numba cache is warm): d0 = L/15: 450 water + 832
#   wall particles, 270 steps (dt_max = 1e-3 governs), ~1-3 s (20 s with a cold JIT cache);
#   d0 = 0.01: 435 + 808; d0 = L/30 (4.87 mm): 1,800 water + ~1,600 wall, 5 s with the front gauge
#   (93 s when particle snapshots every 5 ms gave the front; completes; front at T = 2.32 13.7 % ahead of the experiment, against 10.2 % at L/15;
#   docs/verification.md).
name: dambreak_koshizuka
description: >
  Dam break after Koshizuka & Oka (1996): water column 0.146 m x 0.292 m in a 0.584 m long tank
  (height 0.35 m assumed); surge front compared with the experiment up to T = t sqrt(2g/L) = 3.
references: "doi:10.13182/NSE96-A24205"
end_time: 0.26
tank: {length: 0.584, height: 0.35}
fluid: {fill_depth: 0.292, column_width: 0.146}
numerics: {d0: 0.01}
probes:
  front: [{name: front}]
output:
  sample_interval: 0.005
  snapshot_times: [0.0, 0.02, 0.04, 0.06, 0.08, 0.10, 0.12, 0.14, 0.16, 0.18, 0.20, 0.22, 0.24, 0.26]
