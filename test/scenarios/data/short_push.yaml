# A short push used by the tests: approach, touch at delta_p 0.6 m, plate forward a little.
# The ideal plant (no fidelity option): the tests that use it compare with closed-form answers.
name: short_push
description: "test: 9 s, one push at delta_p 0.6 m"
scene: scenes/pushing.xml
seed: 3
wall: {distance_m: 1.4}
initial: {position_m: [0.9, 0.0, 1.0]}
plant: {base: ideal}
phases:
  - {name: hover, duration_s: 2, settle_s: 1, waypoint_m: [0.9, 0.0, 1.0]}
  - {name: push, duration_s: 7, settle_s: 4, delta_p_m: 0.6, plate_m: 0.004}
