# A complete case for the case-reader tests (not a physical aircraft).
rotor:
  radius: 28 ft
  blades: 4
  twist: -8 deg
  omega: 222 rpm
  chord: 0.5 m
  airfoils:
    - file: naca0012.c81
      r_over_R: 0
    - file: naca0012.c81
      r_over_R: 100 %
flight:
  speed: 150 kt
  altitude: 1000 m
  mode: forward
