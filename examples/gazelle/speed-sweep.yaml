# Seed 002 Figs 3-5: power and tip flap harmonics (beta0, beta1c, beta1s) of the trimmed Gazelle
# against mu, each trim warm-started from the previous speed (aeroelastic_sweep.csv).
#   rotordyn run examples/gazelle/speed-sweep.yaml -o out/gazelle-sweep --plots
extends: helicopter.yaml
name: gazelle-speed-sweep
description: SA349/2 Gazelle, level-flight trims from mu = 0.14 to 0.378
output:
  histories: false
  spanwise: false
trim:
  sweep_mu: [0.14, 0.2, 0.256, 0.3, 0.333, 0.378]
flight:
  mu: 0.14
