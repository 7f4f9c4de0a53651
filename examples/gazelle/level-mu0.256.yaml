# Seed 002 level flight at mu = 0.256 (Table 1 rotor, Appendix B blade; Figs 3-8 speed range):
# coupled propulsive trim of the three identical elastic blades, hub loads only at 3k/rev.
#   rotordyn run examples/gazelle/level-mu0.256.yaml -o out/gazelle-mu0.256 --plots
extends: helicopter.yaml
name: gazelle-level-mu0.256
description: SA349/2 Gazelle, level flight, mu = 0.256, elastic blades, propulsive trim
flight:
  mu: 0.256
