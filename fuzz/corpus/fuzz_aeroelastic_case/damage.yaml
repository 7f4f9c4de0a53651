extends: helicopter.yaml
flight: {mu: 0.338}
damage: {case: damage2, blade: 2, aerodynamic: true, mach_blend_width: 0.02, centrifugal_mass: undamaged}
aeroelastic:
  modal_damping: 0.02
  response: {blades: stacked}
  spanwise_stations: [0.1, 0.5, 1.0]
