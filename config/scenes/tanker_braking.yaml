# Example of a user's own tank (README, "Your own tank"): a road-tanker compartment, as a 2D
# longitudinal section at model scale, braking hard. Not from the paper and not a validation case:
# it has no reference but its own finest run.
# Tank: 1.0 m long, 0.5 m high, 0.2 m of water (40 % fill). Motion: config/scenes/motions/tanker_braking.csv,
#   constant speed 1 m/s, then 5 m/s^2 of braking from t = 0.5 s to 0.7 s (the water starts at rest
#   in the tank frame, which is the same as moving with the tank at constant speed).
# Probes: the front wall (x = L, the direction of travel) low down and at 0.25 m, above the still
#   level, where the surge runs up; gauges 0.05 m from each end wall.
# Cost: 2,000 water and 1,264 wall particles at d0 = 0.01 (3 s: 3,188 steps, 103 s on one thread),
#   8,000 and 2,464 at d0 = 0.005.
name: tanker_braking
description: Road-tanker compartment (1.0 m x 0.5 m, 0.2 m water) braking at about 0.5 g from 1 m/s.
end_time: 3.0
tank: {length: 1.0, height: 0.5}
fluid: {fill_depth: 0.2}
excitation: {type: csv, file: motions/tanker_braking.csv}
probes:
  pressure: [{name: front_low, x: 1.0, y: 0.02}, {name: front_high, x: 1.0, y: 0.25}]
  elevation: [{name: rear, x: 0.05}, {name: front, x: 0.95}]
output: {sample_interval: 0.01, snapshot_times: [0.7, 1.0, 1.5, 2.5]}
