// The SA349/2 Gazelle blade of seed 002 (Table 2 and the Appendix B UMARC deck), as a beam
// blade in the seed's nondimensional units (m0 = Ω = R = 1: stiffness / (m0 Ω² R⁴), mass / m0,
// lengths / R), for validation tests and benchmarks. The case file
// examples/gazelle/blade.yaml holds the same data for the program; the choices where the seed
// is silent are explained in docs/theory/beam-element.md, "Gazelle SA349/2".
#pragma once

#include "rotordyn/blade/beam_modes.hpp"

namespace rotordyn::blade {

struct GazelleOptions {
  /// Hinge offset e/R (coincident flap and lag hinges). The root element, seed 002 r =
  /// 0.021-0.0905, is made to span e-0.0905. Chosen 0.044 (seed: not given).
  double hinge_offset_r = 0.044;
  double pitch_spring = 0.15;           ///< K_φ / (m0 Ω² R³); the deck says 0.0150
  double lag_spring = 0.0663;           ///< deck lag_spring_constant
  double lag_damper = 0.0151;           ///< deck lag_damper_constant, / (m0 Ω R³)
  double pitch_flap_coupling = 0.0294;  ///< deck delta3_constant read as tan δ3
  /// Chordwise offsets (e_g, e_d) as fractions of the chord 0.0667 R (the reading adopted).
  /// false: as fractions of R (the literal reading, whose mass matrix is not positive).
  bool offsets_in_chord = true;
};

/// The Gazelle blade, elements root to tip (8 elements).
BeamBlade gazelle_sa349_blade(const GazelleOptions& options = {});

}  // namespace rotordyn::blade
