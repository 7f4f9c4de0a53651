extends: base.yaml
rotor:
  radius: 3 kg
