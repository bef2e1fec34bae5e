# Scene C: sloshing with a freely floating rigid body; the paper's figures 2(a), 7(b), 8, 9, 10
# (doi:10.1155/2014/765741).
# Stated: body 0.26 m long x 0.03 m high at the middle of the free surface; density ratios
# beta = 0.52, 1.0, 1.25; x = A sin w t, A = 0.004 m, w = 7.4 rad/s; d = 0.5 H.
# Assumed: the tank, probes and gauge of scene E; the body starts centred on the still surface
# (centre at y = d, half immersed: the equilibrium draft for beta = 0.5); the density ratio set here is
# overridden by the study's sweep.
# Cost: as E plus 78 body particles at d0 = 0.01 (312 at 0.005).
# Measured (the study regenerated 2026-12-14: jacobi_pcg, one thread a run, two at a time, job wall time):
# beta 0.52 / 1.0 / 1.25: d0 = 0.01 C1 133 / 133 / 136 s, C2 102 / 111 / 119 s; d0 = 0.005 C1 900 / 846 /
# 912 s, C2 730 / 663 / 683 s.
name: C_floating_body
description: Sloshing with a floating body 0.26 m x 0.03 m, 0.6 m square tank, 0.3 m water.
end_time: 10.0
tank: {length: 0.6, height: 0.6}
fluid: {fill_depth: 0.3}
excitation: {type: sine, amplitude: 0.004, omega: 7.4}
body: {width: 0.26, height: 0.03, density_ratio: 0.52, center: [0.3, 0.3]}
probes:
  pressure: [{name: P3, x: 0.0, y: 0.05}]
  elevation: [{name: P4, x: 0.05}]
output: {sample_interval: 0.01, snapshot_times: [0.5, 1.5, 2.0, 2.5, 3.0, 5.0, 9.5]}
