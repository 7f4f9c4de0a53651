rotor:
  radius: 8 m
	blades: 4
