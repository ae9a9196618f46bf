# Calibration on Case 1 only (README, "Calibration"): Case 2 is the check, never a target.
# Targets are the paper's Case 1 figures; the parameters are the plant options that exist
# today, bounded by what this hardware can justify (models/MODEL_CARD.md). New physical
# parameters become calibratable once the sweep lists them.
name: case1_fit
description: "Case 1 forces and rotor speed ratios of the paper vs EE stiffness and friction"
seed: 1
optimizer: {algorithm: bobyqa, max_evals: 40, rel_tol: 1e-3}
parameters:
  - {name: ee_stiffness_N_m, initial: 3000, min: 500, max: 3000,
     source: "assumed: compliant plunger, 9-60 mm at the paper's 28 N inside its 20 mm travel"}
  - {name: ee_friction, initial: 1.2, min: 0.5, max: 1.5,
     source: "assumed: high static-friction rubber tip on paint, 1.0-1.5; <= 0.4 chatters (README)"}
scenarios:
  - case1
targets:
  # forces: the paper's Case 1 phase values, read to about 1 N
  - {scenario: case1, phase: contact, metric: force_mean_N, value: 13, scale: 1.0, weight: 1,
     source: "paper, Case 1: 13 N at delta_p 0.6 m"}
  - {scenario: case1, phase: push_0.8, metric: force_mean_N, value: 19, scale: 1.0, weight: 1,
     source: "paper, Case 1: 19 N at delta_p 0.8 m"}
  - {scenario: case1, phase: push_1.0, metric: force_mean_N, value: 23, scale: 1.0, weight: 1,
     source: "paper, Case 1: 23 N at delta_p 1.0 m"}
  - {scenario: case1, phase: push_1.2, metric: force_mean_N, value: 28, scale: 1.0, weight: 1,
     source: "paper, Case 1: > 28 N at delta_p 1.2 m"}
  # rotor speed ratios, read to about 0.05
  - {scenario: case1, phase: push_0.8, metric: omega_ratio_max_back, value: 0.62, scale: 0.05,
     weight: 1, source: "paper, Case 1: highest rotor saturation 0.62 of max speed at 0.8 m"}
  - {scenario: case1, phase: push_1.2, metric: omega_ratio_max_back, value: 0.9, scale: 0.05,
     weight: 1, source: "paper, Case 1: back rotors reach 0.9 of max speed at 1.2 m"}
  # trends over the pushes with the plate forward
  - {scenario: case1, phases: [push_0.8, push_1.0, push_1.2], metric: omega_ratio_max_front,
     trend: decreasing, scale: 0.01, weight: 1, source: "paper, Case 1: front rotors keep decreasing"}
  - {scenario: case1, phases: [push_0.8, push_1.0, push_1.2], metric: omega_ratio_max_back,
     trend: increasing, scale: 0.01, weight: 1, source: "paper, Case 1: back rotors rise to 0.9"}
