name: bad_empty_targets
parameters:
  - {name: ee_friction, initial: 1.2, min: 0.5, max: 1.5}
scenarios: [../../data/short_push.yaml]
targets: []
