# Scene D: sloshing with a bottom-mounted middle baffle; the paper's figures 2(b), 7(c), 8
# (doi:10.1155/2014/765741).
# Stated: baffle 0.15 m high at the middle of the bottom; tank and excitation as scene C.
# Assumed: the tank, probes and gauge of scene E; baffle thickness 0.02 m (not given).
# Cost: as E less the water the baffle displaces.
# Measured (the study regenerated 2026-12-14: jacobi_pcg, one thread a run, two at a time, job wall time):
# d0 = 0.01 C1 150 s, C2 92 s; d0 = 0.005 C1 933 s, C2 564 s.
name: D_baffle
description: Sloshing with a 0.15 m bottom-mounted baffle at mid-length, 0.6 m square tank, 0.3 m water.
end_time: 10.0
tank: {length: 0.6, height: 0.6}
fluid: {fill_depth: 0.3}
excitation: {type: sine, amplitude: 0.004, omega: 7.4}
baffle: {x: 0.3, height: 0.15, thickness: 0.02}
probes:
  pressure: [{name: P3, x: 0.0, y: 0.05}]
  elevation: [{name: P4, x: 0.05}]
output: {sample_interval: 0.01, snapshot_times: [2.0, 5.0, 9.5]}
