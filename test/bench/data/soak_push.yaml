# The soak of scripts/bench (issue "Reliability", long runs): Case 1 (scenarios/case1.yaml) up
# to the plate at its 0.18 m limit, then one hour of simulated time pushing at delta_p = 1.2 m.
# (The plate goes forward in contact, as in Case 1: flown from take-off at 0.18 m the vehicle
# does not reach the wall intact.) The bench compares the force of minute 5 of the hour with
# minute 60 and samples the process's resident memory.
name: soak_push
description: "Case 1, then one hour pushing at delta_p 1.2 m with the plate at its limit (scripts/bench soak)"
scene: scenes/pushing.xml
seed: 1
wall: {distance_m: 1.5, inclination_deg: 0}
initial: {position_m: [0.0, 0.0, 1.0], yaw_deg: 0, plate_m: 0.0}
phases:
  - {name: approach, duration_s: 5, settle_s: 4, waypoint_m: [0.5, 0.0, 1.0]}
  - {name: standoff, duration_s: 5, settle_s: 4, waypoint_m: [1.0, 0.0, 1.0]}
  - {name: contact, duration_s: 12, settle_s: 6, delta_p_m: 0.6, plate_m: 0.0}
  - {name: plate_forward, duration_s: 200, settle_s: 5, delta_p_m: 0.6, plate_m: 0.18}
  - {name: push_1.2_hour, duration_s: 3600, settle_s: 60, delta_p_m: 1.2}
