# Calibration of the fidelity options on Case 1 only, as case1_fidelity_fit.yaml plus the paper's
# pitch and yaw errors growing with delta_p (README, "Fidelity"): an experiment, not the shipped fit.
name: case1_fidelity_attitude_fit
description: "Case 1 fit with the pitch and yaw growth targets"
seed: 1
optimizer: {algorithm: bobyqa, max_evals: 36, rel_tol: 1e-3}
parameters:
  - {name: rotor_hover_speed_ratio, initial: 0.55, min: 0.5, max: 0.75, source: "paper ~0.5 (speed) to 0.707 (thrust reading); battery sag"}
  - {name: ee_tip_height_m, initial: 0.02, min: -0.1, max: 0.1, source: "assumed: within the airframe's height"}
  - {name: back_thrust_offset_m, initial: 0.0, min: -0.03, max: 0.03, source: "assumed: motor posts on the 20 mm tube"}
  - {name: tilt_stiffness_Nm_per_rad, initial: 9.16, min: 2.29, max: 36.6, source: "datasheet: AX-12A compliance slope 8..128 units"}
scenarios:
  - case1_fidelity.yaml
targets:
  # forces: the paper's Case 1 phase values, read to about 1 N
  - {phase: contact, metric: force_mean_N, value: 13, scale: 1.0, weight: 1,
     source: "paper, Case 1: 13 N at delta_p 0.6 m"}
  - {phase: push_0.8, metric: force_mean_N, value: 19, scale: 1.0, weight: 1,
     source: "paper, Case 1: 19 N at delta_p 0.8 m"}
  - {phase: push_1.0, metric: force_mean_N, value: 23, scale: 1.0, weight: 1,
     source: "paper, Case 1: 23 N at delta_p 1.0 m"}
  - {phase: push_1.2, metric: force_mean_N, value: 28, scale: 1.0, weight: 1,
     source: "paper, Case 1: > 28 N at delta_p 1.2 m"}
  # rotor speed ratios, read to about 0.05
  - {phase: push_0.8, metric: omega_ratio_max_back, value: 0.62, scale: 0.05,
     weight: 1, source: "paper, Case 1: highest rotor saturation 0.62 of max speed at 0.8 m"}
  - {phase: push_1.2, metric: omega_ratio_max_back, value: 0.9, scale: 0.05,
     weight: 1, source: "paper, Case 1: back rotors reach 0.9 of max speed at 1.2 m"}
  # trends over the pushes with the plate forward
  - {phases: [push_0.8, push_1.0, push_1.2], metric: omega_ratio_max_front,
     trend: decreasing, scale: 0.01, weight: 1, source: "paper, Case 1: front rotors keep decreasing"}
  - {phases: [push_0.8, push_1.0, push_1.2], metric: omega_ratio_max_back,
     trend: increasing, scale: 0.01, weight: 1, source: "paper, Case 1: back rotors rise to 0.9"}
  - {phases: [push_0.8, push_1.0, push_1.2], metric: attitude_error_max_pitch_deg,
     trend: increasing, scale: 0.5, weight: 1, source: "paper, Case 1: pitch error grows with delta_p"}
  - {phases: [push_0.8, push_1.0, push_1.2], metric: attitude_error_max_yaw_deg,
     trend: increasing, scale: 0.5, weight: 1, source: "paper, Case 1: yaw error grows with delta_p"}
