name: bad_unknown_key
optimizer: {algorithm: bobyqa, max_evals: 5, tolerance: 1e-3}
parameters:
  - {name: ee_friction, initial: 1.2, min: 0.5, max: 1.5}
scenarios: [../../data/short_push.yaml]
targets:
  - {phase: push, metric: force_mean_N, value: 13}
