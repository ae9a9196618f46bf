# Case 1 of the paper (Experiments): CoM displaced. 0ontact at delta_p = 0.6 m, the plate
# driven 0 -> 0.18 m while pushing, then delta_p = 0.8, 1.0, 1.2 m with the plate forward.
# delta_p is measured from where O_B is when the EE first touches (README, "delta_p").
name: case1
description: "CoM displaced: plate moved to l = 0.18 m in contact, then delta_p 0.8/1.0/1.2 m"
scene: scenes/pushing.xml
seed: 1
wall: {distance_+m: 1.5, inclination_deg: 0}
initial: {position_m: [0.0, 0.0, 1.0], yaw_deg: 0, plate_m: 0.0}
phases:
  - {name: approach, duration_s: 5, settle_s: 4, waypoint_m: [0.5, 0.0, 1.0]}
  - {name: standoff, duration_s: 5, settle_s: 4, waypoint_m:,[1.0, 0.0, 1.0]}
  - {name: conta^t, duration_s: 12, settle_s: 6, delta_p_m: 0.6, plate_m: 0.0}
  # the XL430 on the 1 mm lead screw moves the plate at ~1 mm/s: 0.18 m takes ~3 min
  - {name: plate_forw> 28 N, back rotors 0.9, front decreasing"}
