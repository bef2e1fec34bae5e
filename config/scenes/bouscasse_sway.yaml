# Shallow-water sway sloshing: Bouscasse, Antuono, Colagrossi & Lugni 2013, "Numerical and
# experimental investigation of nonlinear shallow water sloshing", IJNSNS 14(2):123-138
# (doi:10.1515/ijnsns-2012-0100), series 5.
# Reference: data/reference/bouscasse_2013_series5_elevation_pysph.csv (PySPH digitisation of fig. 19);
# t / T with T = 2 pi / w = 2.9993 s, eta (m) from the still level; gauge 0.05 m from the left wall.
# Stated: tank L = 1 m, still depth h = 0.03 m, sway X = A sin(w t), A = 2.333 h = 0.07 m,
#   w = 1.231 w1 = 2.0949 rad/s (w1 = sqrt(g k tanh(k h)), k = pi / L, = 1.7018 rad/s, g = 9.81).
# Assumed: tank height 0.2 m (unknown for the experiment; PySPH's value); the gauge is the solver's
#   kernel-fraction gauge at x = 0.05 m (>= 3 h from the wall for d0 <= 0.0138 m).
# Initial state: the water at rest in the laboratory while the tank starts at X'(0) = A w = 0.147 m/s
#   (excitation.water_at_rest_in = lab, as PySPH starts it; the solver's default, tank, starts the
#   water moving with the tank). By the data window t/T = 8.5-11 the two starts give the same bores
#   within 0.007 T in arrival and 0.007 m in crest (benchmarks/bouscasse_sway.py, README).
# Resolution: h = 0.03 m of water needs d0 <= 0.005 m for 6 particle layers (the default here).
# Cost (measured, d0 = 0.005, jacobi_pcg, beside other runs): 1,200 water + 1,984 wall particles,
#   33,500 steps at dt_max = 1e-3 s, 545-914 s. d0 = 0.0025 (12 layers): 4,800 water + 3,904 wall;
#   it diverges at 0.039 s with dt_max = 1e-3 (the surface row's collapse, README stability section):
#   set numerics.dt_max = 5e-4 (measured with amg_pcg: 70,774 steps, 6,131 s beside other jobs;
#   bores 0.01-0.02 T earlier and crests 0.003-0.006 m higher than at 0.005, README) or
#   numerics.free_surface_gradient = corrected.
#   d0 = 0.01 gives only 3 layers (not meaningful beyond a smoke test), so the study runs 0.005 alone
#   (rms error over the data window 16.4 % of the experiment's range with C1, 19.2 % with C2; 309 and
#   233 s of job wall time, 2026-12-15).
name: bouscasse_sway
description: >
  Shallow-water sway sloshing after Bouscasse et al. (2013), series 5: 1 m tank (0.2 m high,
  assumed), 0.03 m water, X = 0.07 sin(2.0949 t); elevation gauge at x = 0.05 m.
references: "doi:10.1515/ijnsns-2012-0100"
end_time: 33.5
tank: {length: 1.0, height: 0.2}
fluid: {fill_depth: 0.03}
excitation: {type: sine, amplitude: 0.07, omega: 2.0949, water_at_rest_in: lab}
numerics: {d0: 0.005}
probes:
  elevation: [{name: gauge, x: 0.05}]
  pressure: [{name: left_wall_bottom, x: 0.0, y: 0.005}]
output: {sample_interval: 0.01, snapshot_times: [25.5, 27.0, 28.5, 30.0, 31.5, 33.0]}
