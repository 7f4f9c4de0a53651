# A plain four-bladed articulated rotor in level flight at 100 kt, trimmed in free flight.
# This is the embedded default case of `rotordyn demo` (the program is built with this text).
# Numbers are generic, of a 7.5-tonne utility helicopter; they come from no particular
# aircraft. Units may be written on any quantity; bare numbers are SI.
name: generic-articulated
description: Generic 4-bladed articulated rotor, 100 kt level flight, free-flight trim
analysis: [trim]

atmosphere:
  altitude: "0 m"

rotor:
  blades: 4
  radius: "7.5 m"
  speed: "27 rad/s"            # ΩR = 202.5 m/s
  rotation: ccw
  root_cutout_r: 0.15
  chord: "0.53 m"             # σ = N c / (π R) = 0.090
  twist: "-10 deg"            # linear, root to tip
  airfoil:
    table: "../../data/airfoils/naca0012.c81"
  hinge_offset: "0.30 m"      # e/R = 0.04
  lag_spring: "0 N m/rad"
  mass_per_length: "9 kg/m"
  blade_model: flap

aerodynamics:
  radial_stations: 24
  azimuth_steps: 36
  tip_loss: lift-fade         # linear lift fade 0.97R -> R (seed 000 part C)

inflow:
  model: uniform

flight:
  speed: "100 kt"

airframe:
  weight: "73500 N"
  drag_area: "2.0 m^2"
  hub_height: "1.8 m"
  tail_rotor:
    arm: "9.0 m"                # tail-rotor hub aft of the c.g.
    height: "1.5 m"             # tail-rotor hub above the c.g.
    radius: "1.4 m"             # for the tail-rotor collective estimate
    tip_speed: "200 m/s"
    solidity: 0.15

trim:
  type: free-flight
  lateral: true
  initial:
    theta0: "8 deg"

response:
  method: harmonic-balance
