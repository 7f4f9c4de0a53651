# The five-bladed "hsh" sample helicopter of seed 001 (Gerstenberger & Wood 1963, §2,
# seed 001 lines 319-349): the aircraft, described once; flight conditions extend it.
# Blade mass: the 0.5 lb/in of §3.1 taken as uniform (the seed gives it at 50% R).
# Not in the seed: the twist law (taken linear), the airfoil table (rotordyn's NACA 0012).
name: hsh
description: Seed 001 hsh helicopter

atmosphere:
  altitude: "0 ft"            # sea level (seed 001 Fig. 22)

rotor:
  blades: 5
  radius: "28 ft"
  speed: "222 rpm"            # ΩR = 650.9 ft/s
  solidity: 0.086             # chord 18.16 in (the seed quotes 18.25 in)
  twist: "-4 deg"
  airfoil:
    table: "../../data/airfoils/naca0012.c81"
  hinge_offset: "12.625 in"   # coincident flap and lag hinges
  lag_damper: "32506 lbf*in*s/rad"
  mass_per_length: "0.5 lb/in"
  blade_model: flap

aerodynamics:
  radial_stations: 24
  azimuth_steps: 36

inflow:
  model: uniform


airframe:
  weight: "13600 lbf"         # gross weight W_T (seed 001 §2)
  drag_area: "11.4 ft^2"      # fuselage parasite drag area: D_F = 870 lb at 150 kt
  hub_height: "6 ft"          # not in seed 001; assumed, typical of the class
