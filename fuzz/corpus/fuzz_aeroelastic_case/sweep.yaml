extends: helicopter.yaml
trim: {type: propulsive, sweep_mu: [0.1, 0.2], jacobian: rigid-flap, tolerance: 1e-5}
flight: {mu: 0.2, flight_path: "3 deg"}
helicopter:
  weight: 20000 N
  hub_above_cg_r: 0.2
  tail_rotor: {radius_r: 0.07, gear_ratio: 15, solidity: 0.4, aft_of_cg_r: 1.2}
