# The baseline rotor of seed 004 (Rotor/fuselage vibration isolation by a Floquet-harmonic
# iteration, Table 1): 4 blades, Lock number 12, rotating flap frequency 1.1/rev, solidity
# 0.1, lift slope 2π, Cd0 = 0.0079, C_W = 0.0032, fuselage flat-plate area A/R² = 0.037,
# hub 0.426 R above the c.g., zero precone and offsets; propulsive trim, uniform inflow.
# The seed is nondimensional: R = 5 m and ΩR = 200 m/s are chosen here to give it a size
# (every reported coefficient is independent of that choice).
# Vary the flight condition with --set flight.mu=0.1 (0.2, 0.3, ...).
name: seed004-baseline
description: Seed 004 Table 1 baseline rotor, free-flight trim
analysis: [trim]

rotor:
  blades: 4
  radius: "5 m"
  tip_speed: "200 m/s"
  solidity: 0.1
  twist: "0 deg"
  airfoil:
    model: linear
    lift_slope: 6.283185307179586
    cd0: 0.0079
  lock_number: 12
  flap_frequency: 1.1
  blade_model: flap

aerodynamics:
  radial_stations: 24
  azimuth_steps: 36
  linear_lift: true           # 2-D quasi-steady linear aerodynamics (seed 004 assumption 3)

inflow:
  model: uniform              # seed 004 assumption 4, Eqs 13-14

flight:
  mu: 0.3

airframe:
  weight_coefficient: 0.0032
  drag_area_ratio: 0.037
  hub_height_ratio: 0.426

trim:
  type: free-flight
  lateral: false              # seed 004 Eqs 6-9 have no side-force equation
