rotor:
  radius: [8, 9
