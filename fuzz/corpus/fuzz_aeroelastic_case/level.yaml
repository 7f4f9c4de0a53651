extends: helicopter.yaml
name: fuzz-level
flight:
  mu: 0.3
