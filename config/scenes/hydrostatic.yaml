# Hydrostatic tank: still water at rest, the exact reference p = rho0 g (d - y).
# Used to verify the wall pressure conditions and to calibrate alpha (METHOD.md section 1).
# Cost: about 1,800 water particles at d0 = 0.01 and 7,200 at 0.005; the study's four runs (both d0,
# C1 and C2, 2 s each) took 314 s together (the study regenerated 2026-12-14, jacobi_pcg, one thread a
# run): d0 = 0.01 C1 19 s, C2 17 s; d0 = 0.005 C1 156 s, C2 122 s.
name: hydrostatic
description: Still water, 0.6 m x 0.3 m, in a 0.6 m x 0.6 m tank; exact reference rho0 g (d - y).
end_time: 2.0
tank: {length: 0.6, height: 0.6}
fluid: {fill_depth: 0.3}
probes:
  pressure:
    - {name: bottom_centre, x: 0.3, y: 0.0}
    - {name: wall_mid_depth, x: 0.0, y: 0.15}
    - {name: wall_bottom, x: 0.0, y: 0.02}
  elevation:
    - {name: centre, x: 0.3}
output: {sample_interval: 0.01}
