# Case 2 of the paper (Experiments): CoM fixed (plate at l = 0), delta_p = 0.4, 0.6, 0.8 m.
# The paper's direct first contact at delta_p = 1.0 m is the separate case2_direct.yaml.
name: case2
description: "CoM fixed (l = 0): delta_p 0.4/0.6/0.8 m"
scene: scenes/pushing.xml
seed: 1
wall: {distance_m: 1.5, inclination_deg: 0}
initial: {position_m: [0.0, 0.0, 1.0], yaw_deg: 0, plate_m: 0.0}
phases:
  - {name: approach, duration_s: 5, settle_s: 4, waypoint_m: [0.5, 0.0, 1.0]}
  - {name: standoff, duration_s: 5, settle_s: 4, waypoint_m: [1.0, 0.0, 1.0]}
  - {name: push_0.4, duration_s: 15, settle_s: 7, delta_p_m: 0.4, plate_m: 0.0}
  - {name: push_0.6, duration_s: 15, settle_s: 7, delta_p_m: 0.6}
  - {name: push_0.8, duration_s: 15, settle_s: 7, delta_p_m: 0.8}
# the paper, Case 2 (forces and rotor speed ratios it reports)
paper_points:
  - {phase: push_0.4, delta_p_m: 0.4, force_N: 10, behaviour: "stable, more oscillation than case 1"}
  - {phase: push_0.6, delta_p_m: 0.6, force_N: 13, behaviour: "explicit oscillations"}
  - {phase: push_0.8, delta_p_m: 0.8, force_N: 20, max_speed_ratio: 0.85, behaviour: "strong oscillation (20 N impulse), stopped"}
