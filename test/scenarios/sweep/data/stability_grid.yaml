# Two points of tiny_base.yaml, each also linearized at the measure phase's settled point (its
# two least-damped modes): the sweep's stability output in the tests.
name: tiny_stability
description: "test grid with the stability output"
base: tiny_base.yaml
seed: 3
stability: {phase: measure, modes: 2}
points:
  - {delta_p_m: 0.4}
  - {delta_p_m: 0.8, l_m: 0.1}
