# Case 2, last experiment: delta_p = 1.0 m sent directly for the first contact, plate at
# l = 0. The paper: "the system ran into instability after contacting the surface".
name: case2_direct
description: "CoM fixed (l = 0): first contact made directly with delta_p 1.0 m"
scene: scenes/pushing.xml
seed: 1
wall: {distance_m: 1.5, inclination_deg: 0}
initial: {position_m: [0.0, 0.0, 1.0], yaw_deg: 0, plate_m: 0.0}
phases:
  - {name: approach, duration_s: 5, settle_s: 4, waypoint_m: [0.5, 0.0, 1.0]}
  - {name: standoff, duration_s: 5, settle_s: 4, waypoint_m: [1.0, 0.0, 1.0]}
  - {name: push_1.0_direct, duration_s: 15, settle_s: 7, delta_p_m: 1.0, plate_m: 0.0}
# the paper, Case 2 (no force reported)
paper_points:
  - {phase: push_1.0_direct, delta_p_m: 1.0, behaviour: "unstable after contact"}
