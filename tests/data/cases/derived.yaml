extends: base.yaml
rotor:
  twist_deg: -12
flight:
  speed: 120 kt
