extends: base.yaml
rotor:
  radius: 8 m
