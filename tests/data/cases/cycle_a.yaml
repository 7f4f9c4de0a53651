extends: cycle_b.yaml
rotor:
  radius: 8 m
