# the stiffness bound is above what the scenario loader allows
name: bad_bound
parameters:
  - {name: ee_stiffness_N_m, initial: 3000, min: 500, max: 5e6}
scenarios: [../../data/short_push.yaml]
targets:
  - {phase: push, metric: force_mean_N, value: 13}
