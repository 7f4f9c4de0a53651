extends: blade.yaml
analysis: [response]
aeroelastic:
  modes: {max_frequency_per_rev: 5.0}
  root_moments: hinge-reaction
  foreshortening: false
  modal_damping: 0.01
flight: {mu: 0.2, shaft_angle: "4 deg"}
controls: {theta0: "8 deg", theta1c: "1 deg", theta1s: "-3 deg"}
inflow: {model: drees}
