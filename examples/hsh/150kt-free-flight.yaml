# The seed 001 hsh helicopter at 150 kt trimmed in free flight (seed 004 Eqs 6-14 form):
# weight 13 600 lb, fuselage drag area 11.4 ft^2 (D_F = 870 lb at 150 kt, seed 001 Eq. 1).
# The airframe (weight, drag area, assumed hub height) is in aircraft.yaml.
extends: aircraft.yaml
name: hsh-150kt-free-flight
description: Seed 001 hsh helicopter, 150 kt, free-flight (propulsive) trim
analysis: [trim]

flight:
  speed: "150 kt"

trim:
  type: free-flight
  lateral: false
  initial:
    theta0: "10 deg"
    theta1s: "-8 deg"
