rotor:
  radius: 8.5 m
  blades: 4
  twist: -8 deg
  omega: 222 rpm
flight:
  speed: 150 kt
