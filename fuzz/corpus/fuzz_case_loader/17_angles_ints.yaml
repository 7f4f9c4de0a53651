rotor:
  pitch_rad: 0.1
  pitch: 5 deg
  blades: 4.5
  lineic: 0.5 lb/in
  mass: 13000 lb
