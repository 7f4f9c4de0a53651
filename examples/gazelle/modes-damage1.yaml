# Seed 002 Damage 1: EI_flap, EI_lag, GJ and mass halved on the outboard 10% of one blade
# (seed line 219, 241). Blades 2 and 3 keep the baseline modes. The default model is the
# physically consistent one: the halved mass also halves its centrifugal tension. Add
# `centrifugal_mass: undamaged` to the damage entry for the reading that reproduces the
# seed's Table 4 trends (docs/theory/beam-element.md, "Damage").
extends: modes.yaml
name: gazelle-modes-damage1
description: SA349/2 Gazelle blade modes, Damage 1 (outboard 10% of blade 1, seed 002)
rotor:
  structure:
    damage:
      - blade: 1
        r_start: 0.9
        r_end: 1.0
        scale: {mass: 0.5, ei_flap: 0.5, ei_lag: 0.5, gj: 0.5}
