--set rotor.radius=28 ft
rotor:
  radius: 8 m
