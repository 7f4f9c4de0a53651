extends: ../base.yaml
rotor:
  airfoils:
    - file: ../naca0012.c81
      r_over_R: 0.5
  chord: 1.5 ft
