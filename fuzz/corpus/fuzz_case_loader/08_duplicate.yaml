rotor:
  radius: 8 m
  radius: 9 m
