name: b
base: push_base.yaml
parameters: {[1]: 2}
points:
  - {? [a] : 1}
