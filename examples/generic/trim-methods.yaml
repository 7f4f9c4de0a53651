# One wind-tunnel trim of the generic articulated rotor (articulated.yaml: 4 blades, NACA 0012
# C81 table, flap DOF, uniform momentum inflow, 24 x 36 stations) solved by every trim method of
# docs/theory/trim.md from the same start, with the comparison in results.json
# `trim_comparison` and trim_methods.csv (seed 000C §C.4 compares revolutions to convergence):
#   conventional        Newton–Broyden on time-integrated responses (RK4 until periodic)
#   sequential-shooting Newton–Broyden on responses by periodic shooting
#   parallel-shooting   initial conditions, inflow and controls in one Newton iteration
#   harmonic-balance    harmonics, inflow and controls in one Newton iteration (the default)
#   autopilot           time integration with the controls driven once per revolution
#   newton-broyden      Newton–Broyden on harmonic-balance responses
# The answer reported under `trim` is the `method` one (auto: harmonic-balance).
extends: articulated.yaml
name: generic-trim-methods
description: Generic articulated rotor, wind-tunnel trim by every trim method
analysis: [trim]

flight:
  speed: "100 kt"
  shaft_angle: "3 deg"        # forward tilt, given in a wind-tunnel trim

airframe:                     # not needed for a wind-tunnel trim: remove the inherited one

trim:
  type: wind-tunnel
  lateral:                    # (free-flight key of the base case: removed)
  CT_over_sigma: 0.09
  moments: zero-flapping
  compare: [conventional, sequential-shooting, parallel-shooting, harmonic-balance, autopilot,
            newton-broyden]
