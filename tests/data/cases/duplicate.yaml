rotor:
  radius: 8 m
  blades: 4
  radius: 9 m
