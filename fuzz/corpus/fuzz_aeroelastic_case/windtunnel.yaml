extends: blade.yaml
analysis: [trim]
aeroelastic: {modes: {flap: 2, lag: 1, torsion: 1}, response: {elements: 6, order: 4}}
trim: {type: wind-tunnel, CT_over_sigma: 0.07}
flight: {mu: 0.25, shaft_angle: "-5 deg"}
