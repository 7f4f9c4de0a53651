# Rotating natural modes of the Gazelle blade by Myklestad transfer matrices (seed 001 Eqs
# 21-31, docs/theory/myklestad.md), to set beside the finite-element modes of modes.yaml.
#   rotordyn run examples/gazelle/modes-myklestad.yaml -o out/gazelle-myklestad --plots
# The Myklestad model has no pitch-flap coupling, so delta3 is set to ZERO here (the deck's
# delta3_constant 0.0294 = tan 1.68 deg is refused by method myklestad with an error naming
# the key). Leaving it out moves the finite-element frequencies by at most 0.1% (flap 3 +0.10%,
# torsion -0.08%, flap 2 -0.03%, lag 1 and flap 1 < 1e-5; test
# GazelleMyklestad.Delta3MovesFiniteElementFrequenciesLittle). Run modes.yaml with
#   --set rotor.structure.root.pitch_flap_coupling=0
# for the finite-element modes of exactly this blade: the first five agree within 0.05%.
extends: blade.yaml
name: gazelle-modes-myklestad
description: SA349/2 Gazelle blade modes by Myklestad transfer matrices, delta3 = 0
analysis: [modes]
rotor:
  structure:
    root:
      pitch_flap_coupling: 0.0  # not in the Myklestad model (see above)
modes:
  method: myklestad
  # Segments over the blade. Element 6 (EI_flap 1.2e-5 m0 Omega^2 R^4) needs short segments for
  # the centrifugal tension (T l^2/EI <= 2, docs/theory/myklestad.md): about 130 at 120% speed.
  stations: 160
  count: 8
  select:
    flap: 2
    lag: 2
    torsion: 1
  fan_plot:
    max_speed_ratio: 1.2
    speeds: 25
