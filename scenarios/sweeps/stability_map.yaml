# The stability margin map of scenarios/sweeps/README.md: the damping ratio of the closed
# loop's least-damped mode over delta_p 0.4 .. 1.2 m by 0.2 m and plate position l 0 .. 0.18 m
# by 0.06 m (20 points), linearized at the settled point of the measure phase. Not run by
# scripts/demo.
name: stability_map
description: "least-damped mode (frequency, damping ratio) over (delta_p, l)"
base: push_base.yaml
seed: 1
measure_phase: measure
delta_p_phases: [settle, measure]
stability: {phase: measure, modes: 1}
parameters:
  delta_p_m: {from: 0.4, to: 1.2, step: 0.2}
  l_m: {from: 0.0, to: 0.18, step: 0.06}
