# Calibration of the fidelity options on Case 1 only, as case1_fidelity_fit.yaml plus the two
# thrust losses (README, "Fidelity"): the lower coaxial rotors' thrust ratio and the plate's
# shadow on the back discs (its loss and the plate's unknown width). Case 1's contact phase at
# l = 0 (13 N) is the one target the shadow can move much. Case 1's pushes are stable in the paper:
# their yaw oscillation amplitude is a target too (0, on the scale of the oscillation verdict's
# yaw threshold, 0.58 deg with the mocap velocity), so that a force fit cannot buy its forces
# with an undamped yaw mode. An experiment, not the shipped fit.
name: case1_fidelity_thrust_fit
description: "Case 1 fit with the coaxial and plate-inflow thrust losses, pushes stable"
seed: 1
optimizer: {algorithm: bobyqa, max_evals: 60, rel_tol: 1e-3}
parameters:
  - {name: rotor_hover_speed_ratio, initial: 0.55, min: 0.5, max: 0.75, source: "paper ~0.5 (speed) to 0.707 (thrust reading); battery sag"}
  - {name: ee_tip_height_m, initial: 0.02, min: -0.1, max: 0.1, source: "assumed: within the airframe's height"}
  - {name: back_thrust_offset_m, initial: 0.0, min: -0.03, max: 0.03, source: "assumed: motor posts on the 20 mm tube"}
  - {name: tilt_stiffness_Nm_per_rad, initial: 9.16, min: 2.29, max: 36.6, source: "datasheet: AX-12A compliance slope 8..128 units"}
  - {name: coaxial_lower_thrust_ratio, initial: 0.8, min: 0.5, max: 1.0, source: "literature: lower coaxial rotor 0.6-0.8 of isolated thrust (MODEL_CARD)"}
  - {name: plate_inflow_loss, initial: 0.5, min: 0.0, max: 1.0, source: "assumed: 0 (no effect) to 1 (the shadowed area gives no thrust)"}
  - {name: plate_width_m, initial: 0.3, min: 0.12, max: 0.45, source: "the model's 0.12 m plate up to the 0.45 m between the rotor pairs"}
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
  # stability: the paper's Case 1 pushes are stable with the attitude held
  - {phase: push_0.8, metric: yaw_oscillation_amplitude_deg, value: 0, scale: 0.5, weight: 1,
     source: "paper, Case 1: stable at 0.8 m"}
  - {phase: push_1.0, metric: yaw_oscillation_amplitude_deg, value: 0, scale: 0.5, weight: 1,
     source: "paper, Case 1: stable at 1.0 m"}
  - {phase: push_1.2, metric: yaw_oscillation_amplitude_deg, value: 0, scale: 0.5, weight: 1,
     source: "paper, Case 1: stable at 1.2 m, attitude held"}
