# Scene E: free sloshing, the reference for C (body) and D (baffle); the paper's figures 7(a), 8
# (doi:10.1155/2014/765741).
# Stated: x = A sin w t, A = 0.004 m, w = 7.4 rad/s, d = 0.5 H; "the same tank" as C and D.
# Assumed: the 0.6 m x 0.6 m tank of scene A (METHOD.md section 5; the other consistent reading is
# L = 0.52 m, d = 0.26 m); P3 on the left wall 0.05 m above the bottom; P4 a gauge 0.05 m from it.
# Cost: 2,824 particles (water and dummies) at d0 = 0.01 and 9,184 at d0 = 0.005; 10 s is 10,000 steps.
# Measured (the study regenerated 2026-12-14: jacobi_pcg, one thread a run, two at a time, job wall time):
# d0 = 0.01 C1 134 s, C2 107 s; d0 = 0.005 C1 932 s, C2 629 s.
name: E_free_sloshing
description: Free sloshing, 0.6 m square tank, 0.3 m water, x = 0.004 sin(7.4 t).
end_time: 10.0
tank: {length: 0.6, height: 0.6}
fluid: {fill_depth: 0.3}
excitation: {type: sine, amplitude: 0.004, omega: 7.4}
probes:
  pressure: [{name: P3, x: 0.0, y: 0.05}]
  elevation: [{name: P4, x: 0.05}]
output: {sample_interval: 0.01, snapshot_times: [2.0, 5.0, 9.5]}
