# Seed 002 §3.4: the damaged Gazelle at mu = 0.338, re-trimmed. damage.case selects the seed's
# cases (--set damage.case=none|damage1|damage2): Damage 1 halves EI_flap, EI_lag, GJ and the
# mass of the outboard 10 % of blade 1 and applies the Table 3 aerodynamic deficiency there;
# Damage 2 does the same on the outboard 20 %. The undamaged rotor is trimmed at the same
# condition and written beside it (hub_forces_vs_baseline.csv, baseline_*.csv).
#   rotordyn run examples/gazelle/damage-mu0.338.yaml --set damage.case=damage2 -o out/damage2 --plots
extends: helicopter.yaml
name: gazelle-damage-mu0.338
description: SA349/2 Gazelle at mu = 0.338 with ballistic damage on blade 1 (seed 002)
flight:
  mu: 0.338
damage:
  case: damage1
  blade: 1
  aerodynamic: true          # Table 3 deficiency functions (step at M_inc = 0.7)
  compare_baseline: true
