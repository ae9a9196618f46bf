# The base of the sweep tests: 5 s of sim time, hover, touch at delta_p 0.3 m, measure. The
# ideal plant: the tests check the sweep's machinery, not the calibration of models/plant.yaml.
name: tiny_base
description: "test: hover 1 s, contact 2 s, measure 2 s"
scene: scenes/pushing.xml
seed: 1
wall: {distance_m: 1.4}
initial: {position_m: [0.9, 0.0, 1.0]}
plant: {base: ideal}
phases:
  - {name: hover, duration_s: 1, settle_s: 0.5, waypoint_m: [0.9, 0.0, 1.0]}
  - {name: contact, duration_s: 2, settle_s: 1, delta_p_m: 0.3}
  - {name: measure, duration_s: 2, settle_s: 1, delta_p_m: 0.6}
