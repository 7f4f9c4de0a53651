# Aerospatiale SA349/2 Gazelle main rotor and its elastic blade, from seed 002 (Kim, "Blade and
# Hub Loads of Ballistically Damaged Helicopter Rotors"): Table 1 (rotor), Table 2 and the
# Appendix B UMARC deck (blade elements, root springs). The seed lists elements TIP (1) to
# ROOT (8); they are written here in that order with `order: tip-to-root`.
# Values the seed does not give, or gives ambiguously, are CHOSEN here (docs/theory/
# beam-element.md, "Gazelle SA349/2"):
#  - hinge offset e = 0.044 R (0.77 ft). The element lengths of Table 2 end at r = 0.021 R, but
#    with the hinge there the first lag mode is 0.446/rev (Table 4: 0.492). Lag frequency
#    ν² ≈ (e S_b + K_ζ/Ω²)/I_b places e at 0.044 R; the root element (seed: 0.0695 R from
#    r = 0.021) therefore spans 0.044-0.0905 R (length 0.0465 R).
#  - pitch restraint K_φ = 0.15 m0Ω²R³, ten times the deck's pitch_spring_constant 0.0150:
#    with 0.0150 the first torsion mode is 3.87/rev; Table 4's 4.289 is that of a (nearly)
#    rigid control system (4.31/rev as K_φ -> ∞); 0.15 is within 0.7% of that limit.
#  - offsets e_g, e_a, e_d are read as FRACTIONS OF CHORD (c = 0.0667 R): read as fractions
#    of R the c.g. of element 6 would lie 0.84 chord behind the elastic axis and outside
#    its radius of gyration (k_m2² = 0.000249 R² < e_g²), a mass matrix that is not
#    positive; as chord fractions every section is consistent. k_m1², k_m2² are in R².
#  - the deck's e_d (aerodynamic centre BEHIND the elastic axis, positive) becomes
#    ac_offset_chord = -e_d (positive toward the leading edge, docs/conventions.md).
#  - delta3_constant 0.0294 is read as K_Pβ = tan δ3 (δ3 = 1.68 deg); lag_damper_constant
#    0.0151 in m0ΩR³, springs in m0Ω²R³ (the seed states no basis).
#  - no pretwist (the deck's twist(deg) = 0; the text's nonlinear twist is not given).
#  - m0 = 9.7 kg/m from the Lock number γ = ρ a c R⁴/I_b = 5.13 (Table 1) with a = 6.0 (deck
#    ref_lift_curve_slope), sea-level ρ and I_b = 0.2812 m0R³ about the hinge. Frequencies per
#    rev do not depend on m0 (every term scales with it); dimensional values do.
name: gazelle-sa349-2
description: SA349/2 Gazelle rotor and elastic blade (seed 002 Tables 1, 2 and Appendix B)

rotor:
  blades: 3
  radius: "17.5 ft"
  speed: "387 rpm"
  rotation: cw
  chord: "1.17 ft"          # Table 1 (solidity 3c/(pi R) = 0.0638; Table 1 rounds it to 0.064)
  root_cutout_r: 0.10
  airfoil:                 # OA209 tables are not in the seed: linear, deck lift slope
    model: linear
    lift_slope: 6.0
    cd0: 0.01
  hinge_offset_r: 0.044    # rigid-blade models use the same hinge as the beam below
  lock_number: 5.13        # Table 1 (the deck says 5.5)
  structure:
    units: nondimensional  # stiffness / (m0 Ω² R⁴), mass / m0, lengths / R (seed 002 Table 2)
    reference_mass_per_length: "9.7 kg/m"
    root:
      type: articulated
      radius_r: 0.044       # chosen hinge offset (see above)
      lag_spring: 0.0663    # deck lag_spring_constant
      lag_damper: 0.0151    # deck lag_damper_constant (recorded; modal damping ratio per mode)
      pitch_spring: 0.15    # chosen (deck: 0.0150; see above)
      pitch_flap_coupling: 0.0294  # deck delta3_constant, read as tan δ3
    order: tip-to-root
    elements:
      # seed element 1 (tip), r = 0.9-1.0
      - {length: 0.1000, chord: 0.0667, ei_flap: 0.000781, ei_lag: 0.088477, gj: 0.000724,
         ea: 50.0, mass: 0.5900, cg_offset_chord: 0.023, ac_offset_chord: 0.060,
         km2_sq: 0.000381, km1_sq: 0.0000110}
      # 2, r = 0.8-0.9
      - {length: 0.1000, chord: 0.0667, ei_flap: 0.000494, ei_lag: 0.026000, gj: 0.001800,
         ea: 50.0, mass: 1.7796, cg_offset_chord: -0.003, ac_offset_chord: 0.060,
         km2_sq: 0.000180, km1_sq: 0.0000040}
      # 3, r = 0.624-0.8
      - {length: 0.1760, chord: 0.0667, ei_flap: 0.000620, ei_lag: 0.031780, gj: 0.001184,
         ea: 50.0, mass: 0.7796, cg_offset_chord: -0.023, ac_offset_chord: -0.057,
         km2_sq: 0.000248, km1_sq: 0.0000030}
      # 4, r = 0.5225-0.624
      - {length: 0.1015, chord: 0.0667, ei_flap: 0.000608, ei_lag: 0.039430, gj: 0.001077,
         ea: 50.0, mass: 0.7755, cg_offset_chord: -0.026, ac_offset_chord: -0.057,
         km2_sq: 0.000248, km1_sq: 0.0000030}
      # 5, r = 0.421-0.5225
      - {length: 0.1015, chord: 0.0667, ei_flap: 0.000597, ei_lag: 0.039430, gj: 0.001077,
         ea: 50.0, mass: 0.7755, cg_offset_chord: -0.029, ac_offset_chord: -0.057,
         km2_sq: 0.000248, km1_sq: 0.0000030}
      # 6, r = 0.2086-0.421
      - {length: 0.2124, chord: 0.0667, ei_flap: 0.000012, ei_lag: 0.045540, gj: 0.000964,
         ea: 50.0, mass: 0.8129, cg_offset_chord: -0.056, ac_offset_chord: -0.010,
         km2_sq: 0.000249, km1_sq: 0.0000170}
      # 7, r = 0.0905-0.2086
      - {length: 0.1181, chord: 0.0667, ei_flap: 0.003862, ei_lag: 0.017200, gj: 0.052152,
         ea: 50.0, mass: 3.6113, km2_sq: 0.000155, km1_sq: 0.0000001}
      # 8 (root): seed length 0.0695 from r = 0.021; here from the hinge at 0.044 to 0.0905
      - {length: 0.0465, chord: 0.0667, ei_flap: 0.051004, ei_lag: 0.242910, gj: 0.070430,
         ea: 50.0, mass: 7.8198, km2_sq: 0.000544, km1_sq: 0.0001090}
