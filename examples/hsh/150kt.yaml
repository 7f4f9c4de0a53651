# The seed 001 hsh helicopter at 150 kt, trimmed as the seed does: tip-path-plane angle
# from the start-up estimate α_T = 4.585° (Eq. 1), thrust T = 13 644 lb (Eq. 2), constant
# Wheatley inflow, cyclic iterated to zero first-harmonic thrust moment (Eqs 14-19),
# 24 elements x 36 azimuths.
extends: aircraft.yaml
name: hsh-150kt
description: Seed 001 hsh helicopter, 150 kt, seed 001 thrust-moment trim
analysis: [trim]

flight:
  speed: "150 kt"
  shaft_angle: "4.585 deg"    # α_T of seed 001 Eq. 1 (tip-path plane; zero 1st-harmonic flap)

trim:
  type: wind-tunnel
  method: seed001-thrust-moment
  thrust: "13644 lbf"         # seed 001 Eq. 2
  moments: zero-flapping
  initial:
    theta0: "10 deg"
    theta1s: "-8 deg"
