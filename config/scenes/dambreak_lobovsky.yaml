# Dam break, impact pressure: Lobovsky, Botia-Vera, Castellana, Mas-Soler & Souto-Iglesias 2014,
# "Experimental investigation of dynamic pressure loads during dam break", J. Fluids Struct.
# 48:407-434 (doi:10.1016/j.jfluidstructs.2014.03.009), case H300.
# Reference: data/reference/lobovsky_2014_H300_sensor{1,3,4}_pysph.csv (median-type curves digitised
# by PySPH); t sqrt(g / H), p / (rho g H), H = 0.3 m.
# Stated: column H = 0.3 m high, W = 0.6 m long, against the left wall; tank 1.61 m long (0.15 m
#   wide 3-D experiment, treated as 2-D); sensors on the right wall, centres at y = 3, 30, 80 mm
#   (sensor 2 at 15 mm has no reference curve and is not probed).
# Assumed: tank height 0.6 m (believed, unverified; irrelevant for t sqrt(g/H) <= 7 unless the
#   run-up overtops); the probe is a point at the sensor centre on the wall face x = 1.61 m
#   (the real sensing face, ~4.2 mm across per a secondary source, is not modelled; at d0 >= 0.005
#   the kernel (3 h = 3.6 d0) is wider than the sensor anyway); instant gate removal.
#   Note: at d0 = 0.02 the sensor at y = 3 mm lies below the centre of the first water layer.
# sample_interval = 1 ms so the sharp impact (rise over ~0.01 t sqrt(g/H) = 2 ms) is resolved;
#   it costs nothing extra while dt_max = 1e-3 s.
# end_time 1.25 s covers the data (t sqrt(g/H) <= 7, t <= 1.224 s).
# Cost (measured in the study, 2026-12-15, jacobi_pcg, to 1.25 s, C1 / C2 job wall time): d0 = 0.02:
#   450 water + 982 wall particles, 1,250 steps, 6 / 6 s; d0 = 0.01: 1,800 water + 1,832 wall,
#   2,098 / 1,883 steps (CFL at u ~ 3.4 m/s), 19 / 15 s; d0 = 0.005: 7,200 water + 3,600 wall,
#   3,681 / 3,748 steps, 290 / 202 s.
# Status (measured, d0 = 0.01, to t sqrt(g/H) = 4): completes; pressure-peak arrival (first rise through
#   50 % of the first-impact peak) at t sqrt(g/H) = 2.76 / 2.72 / 2.93 at sensors 1 / 3 / 4 with C1
#   (experiment 2.43 / 2.56 / 2.90: +13, +6, +1 %), 2.56 / 2.56 / 3.14 with the exact wall condition
#   numerics.wall_pressure = hydrostatic (+5, 0, +8 %; sensor 4 was 2.94, +1 %, before commit ebcff48);
#   at d0 = 0.005 with C1 +5.7 / +3.5 / -0.5 % (jacobi_pcg); see tests/test_validation_scenes.py, docs/verification.md.
name: dambreak_lobovsky
description: >
  Dam break after Lobovsky et al. (2014), H300: column 0.6 m x 0.3 m in a 1.61 m long tank
  (height 0.6 m assumed); wall pressure at sensors 1, 3, 4 (y = 3, 30, 80 mm) on the right wall.
references: "doi:10.1016/j.jfluidstructs.2014.03.009"
end_time: 1.25
tank: {length: 1.61, height: 0.6}
fluid: {fill_depth: 0.3, column_width: 0.6}
numerics: {d0: 0.01}
probes:
  pressure:
    - {name: sensor1, x: 1.61, y: 0.003}
    - {name: sensor3, x: 1.61, y: 0.030}
    - {name: sensor4, x: 1.61, y: 0.080}
output: {sample_interval: 0.001, snapshot_times: [0.2, 0.4, 0.6, 1.0]}
