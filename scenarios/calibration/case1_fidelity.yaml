# Calibration base: Case 1 of the paper with the plant's tilt-drive and mocap-velocity models on.
# Case 1 of the paper (Experiments): CoM displaced. Contact at delta_p = 0.6 m, the plate
# driven 0 -> 0.18 m while pushing, then delta_p = 0.8, 1.0, 1.2 m with the plate forward.
# delta_p is measured from where O_B is when the EE first touches (README, "delta_p").
name: case1_fidelity
description: "Case 1 with the tilt drive and the mocap velocity path on (calibration base)"
scene: scenes/pushing.xml
seed: 1
wall: {distance_m: 1.5, inclination_deg: 0}
initial: {position_m: [0.0, 0.0, 1.0], yaw_deg: 0, plate_m: 0.0}
phases:
  - {name: approach, duration_s: 5, settle_s: 4, waypoint_m: [0.5, 0.0, 1.0]}
  - {name: standoff, duration_s: 5, settle_s: 4, waypoint_m: [1.0, 0.0, 1.0]}
  - {name: contact, duration_s: 12, settle_s: 6, delta_p_m: 0.6, plate_m: 0.0}
  # the XL430 on the 1 mm lead screw moves the plate at ~1 mm/s: 0.18 m takes ~3 min
  - {name: plate_forward, duration_s: 200, settle_s: 5, delta_p_m: 0.6, plate_m: 0.18}
  - {name: push_0.8, duration_s: 15, settle_s: 7, delta_p_m: 0.8}
  - {name: push_1.0, duration_s: 15, settle_s: 7, delta_p_m: 1.0}
  - {name: push_1.2, duration_s: 15, settle_s: 7, delta_p_m: 1.2}
# ../shared/reference/aerobull_paper.yaml, experiments.case1
paper_points:
  - {phase: contact, delta_p_m: 0.6, force_N: 13, behaviour: "stable contact"}
  - {phase: plate_forward, delta_p_m: 0.6, force_N: 13, behaviour: "~13 N while the plate moves, attitude held"}
  - {phase: push_0.8, delta_p_m: 0.8, force_N: 19, max_speed_ratio: 0.62, behaviour: "stable"}
  - {phase: push_1.0, delta_p_m: 1.0, force_N: 23, behaviour: "stable"}
  - {phase: push_1.2, delta_p_m: 1.2, force_N: 28, max_speed_ratio: 0.9, behaviour: "> 28 N, back rotors 0.9, front decreasing"}
plant: {base: ideal, tilt_drive: true, mocap_velocity: true}
