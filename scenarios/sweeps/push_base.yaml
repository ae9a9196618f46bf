# The pushing run every point of push_map.yaml derives from: hover in front of the wall, touch
# gently at delta_p = 0.3 m, step to the point's delta_p (settle), then measure. The plate sits
# at the point's l from take-off (the sweep sets initial.plate_m and every phase's plate_m).
name: push_base
description: "sweep base: approach, contact at delta_p 0.3 m, settle and measure at the point's delta_p"
scene: scenes/pushing.xml
seed: 1
wall: {distance_m: 1.5, inclination_deg: 0}
initial: {position_m: [0.8, 0.0, 1.0], yaw_deg: 0, plate_m: 0.0}
phases:
  # hover with the EE 8 cm from the wall: with the shipped plant a 0.3 m step sent from 18 cm
  # (x = 0.9) with the plate forward swings the tilt to its limit in free flight and a crash
  # hull meets the wall (README, "Case 2's direct first contact"); from 8 cm every l touches
  - {name: approach, duration_s: 4, settle_s: 3, waypoint_m: [1.0, 0.0, 1.0]}
  - {name: contact, duration_s: 5, settle_s: 3, delta_p_m: 0.3}
  - {name: settle, duration_s: 5, settle_s: 3, delta_p_m: 0.6}
  - {name: measure, duration_s: 8, settle_s: 1, delta_p_m: 0.6}
