# Seed 002 Damage 2: EI_flap, EI_lag, GJ and mass halved on the outboard 20% of one blade
# (seed line 219, 241). See modes-damage1.yaml for the centrifugal-mass option.
extends: modes.yaml
name: gazelle-modes-damage2
description: SA349/2 Gazelle blade modes, Damage 2 (outboard 20% of blade 1, seed 002)
rotor:
  structure:
    damage:
      - blade: 1
        r_start: 0.8
        r_end: 1.0
        scale: {mass: 0.5, ei_flap: 0.5, ei_lag: 0.5, gj: 0.5}
