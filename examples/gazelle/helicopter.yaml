# The SA349/2 Gazelle helicopter of seed 002 for the coupled propulsive trim of its elastic rotor
# (seed 002 Eqs 2-6; docs/theory/propulsive-trim.md, "Gazelle data"). The level-flight and damage
# cases extend this file and set the flight condition.
#   rotordyn run examples/gazelle/level-mu0.256.yaml -o out/gazelle-0.256 --plots
extends: blade.yaml
analysis: [trim]
aeroelastic:
  modes: {flap: 2, lag: 2, torsion: 1}   # the deck's modal basis (Appendix B, lines 664-674)
  response:
    method: time-finite-element          # seed 002 §II.3: 8 elements of 5th order
    elements: 8
    order: 5
    tolerance: 1.0e-8
helicopter:
  weight: 4400 lbf                       # Table 1 gross weight
  fuselage:                              # Table 1 (on 1/2 rho V^2 pi R^2, moments x R; chosen)
    lift: 0.00499
    drag: 0.0092
    side: 0.0                            # C_Yf not given
    roll: -0.0001
    pitch: -0.00086
    yaw: 0.0001
  hub_above_cg_r: 0.25                   # deck cg_below_hub
  hub_aft_of_cg_r: 0.017                 # deck cg_hub_offset_x
  tail_rotor:                            # deck lines 565-571
    radius_r: 0.0662
    gear_ratio: 15.2
    solidity: 0.4644
    lift_slope: 5.7
    cd0: 0.01                            # not in the deck (assumed)
    twist: 0 deg
    aft_of_cg_r: 1.1162
    above_cg_r: 0.0933
trim:
  type: propulsive
  tolerance: 1.0e-4                      # deck trim_conv_crit, of W (forces) and W R (moments)
  jacobian: finite-difference            # seed 002 Eq. 6, 5 % perturbations (deck delta_controls)
flight:
  mu: 0.256
