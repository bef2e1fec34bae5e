# Scene A: high fill (d = 0.5 H) in a square tank at resonance, after Koh et al. (2013), as in
# the paper's section 2 / figures 1(a), 3, 4 (doi:10.1155/2014/765741).
# Stated: x = A (1 - cos w t), A = 0.005 m, w = w0 = 6.85 rad/s, d = 0.5 H, square tank.
# Derived: L = H = 0.6 m (linear theory w1^2 = g k tanh(k d), k = pi / L gives w1 = 6.86 rad/s).
# Assumed (the paper shows them only in its figure 1): P1 on the left wall 0.05 m above the bottom
# corner; P2 a wave gauge 0.05 m from the left wall (3 h from it at d0 = 0.01 as the gauge method needs).
# Cost: 2,824 particles (water and dummies) at d0 = 0.01 and 9,184 at d0 = 0.005; 10 s is 10,000
# steps at dt_max = 1e-3 (10,340 with C1 at d0 = 0.005, where the CFL limit sometimes governs).
# Measured (the study regenerated 2026-12-14: jacobi_pcg, one thread a run, two at a time, job wall time):
# d0 = 0.01 C1 127 s, C2 93 s; d0 = 0.005 C1 897 s, C2 653 s.
name: A_high_fill
description: High fill sloshing at resonance, 0.6 m square tank, 0.3 m water (Koh et al. 2013 set-up).
end_time: 10.0
tank: {length: 0.6, height: 0.6}
fluid: {fill_depth: 0.3}
excitation: {type: one_minus_cos, amplitude: 0.005, omega: 6.85}
probes:
  pressure: [{name: P1, x: 0.0, y: 0.05}]
  elevation: [{name: P2, x: 0.05}]
output: {sample_interval: 0.01, snapshot_times: [0.1, 7.5, 9.0]}
