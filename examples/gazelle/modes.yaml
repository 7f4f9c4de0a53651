# Rotating natural modes of the Gazelle blade (seed 002 Table 4, baseline) and the fan plot.
#   rotordyn run examples/gazelle/modes.yaml -o out/gazelle --plots
extends: blade.yaml
name: gazelle-modes
description: SA349/2 Gazelle blade modes, baseline (seed 002 Table 4)
analysis: [modes]
modes:
  method: finite_element
  count: 8                 # modes computed, reported and drawn in the fan plot
  select:                  # the seed's modal basis: 2 flap, 2 lag, 1 torsion (Appendix B)
    flap: 2
    lag: 2
    torsion: 1
  fan_plot:
    max_speed_ratio: 1.2   # 0-120% of 387 rpm
    speeds: 25
