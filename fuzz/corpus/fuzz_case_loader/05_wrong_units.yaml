rotor:
  radius: 3 kg
  twist: 8
  twist_deg: 8
