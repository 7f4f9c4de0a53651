# Seed 004 baseline rotor (baseline.yaml) trimmed in free flight, then the Floquet stability
# of its blade about the trimmed periodic response: Hsu's method with the seed's 52 steps and a
# 4th-order exponential series (seed 004 §3), inflow frozen at the trimmed value.
# Vary the flight condition with --set flight.mu=0 (hover: the coefficients are constant and
# the constant-coefficient eigenvalues are reported beside the Floquet exponents), 0.1, ... 0.3.
extends: baseline.yaml
name: seed004-stability
description: Seed 004 baseline rotor, free-flight trim and Floquet blade stability
analysis: [trim, stability]

stability:
  method: hsu                 # or: integrated (variational equations to 1e-10)
  steps: 52                   # seed 004: N = 52 azimuth steps per revolution
  series_order: 4             # exp(A Δψ) truncated after the 4th power
