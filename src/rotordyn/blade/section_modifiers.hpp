// Span-range modifiers of beam section properties: damage and design changes (seed 002 §IV.2,
// line 219: "50% reduction in EI_y, EI_z, GJ and mass" of the damaged blade section; Damage 1 =
// outboard 10%, Damage 2 = outboard 20%, line 241). Elements are split at the range ends, so a
// range need not fall on element boundaries (docs/theory/beam-element.md, "Damage").
#pragma once

#include <string>
#include <vector>

#include "rotordyn/blade/beam_modes.hpp"

namespace rotordyn::blade {

/// Factors on section properties (1 = unchanged). k_m1, k_m2 and the offsets scale lengths.
struct SectionScale {
  double mass = 1.0;
  double ei_flap = 1.0;
  double ei_lag = 1.0;
  double gj = 1.0;
  double ea = 1.0;
  double cg_offset = 1.0;
  double tension_axis_offset = 1.0;
  double ac_offset = 1.0;
  double km1 = 1.0;
  double km2 = 1.0;
};

/// Which mass the centrifugal (Ω²) terms of a modified section use.
enum class CentrifugalMass {
  kModified,   ///< the scaled mass: physically consistent (default)
  kUndamaged,  ///< the mass before scaling: reproduces seed 002 Table 4 trends (named option)
};

/// One modifier: scale the properties of the blade over r ∈ [r_start, r_end] (radii from the
/// rotor centre).
struct SpanModifier {
  double r_start_m = 0.0;
  double r_end_m = 0.0;
  SectionScale scale;
  CentrifugalMass centrifugal_mass = CentrifugalMass::kModified;
};

/// The blade with an element boundary at r (unchanged if r is within `tolerance_m` of one, or
/// outside the blade). The two parts keep the element's properties.
BeamBlade split_blade_at(const BeamBlade& blade, double r_m, double tolerance_m);

/// Applies the modifiers in order: splits elements at each range end (within 1e-9 of the
/// blade length of an existing boundary counts as on it), then scales every element inside the
/// range. Throws InputError for a range outside the blade, r_end <= r_start, or a negative or
/// non-finite factor; a c.g. offset scaled beyond k_m2 fails later in beam_modes.
BeamBlade apply_modifiers(const BeamBlade& blade, const std::vector<SpanModifier>& modifiers);

/// Seed 002 damage: EI_flap, EI_lag, GJ and mass × 0.5 on the outboard `fraction` of the
/// radius R (Damage 1: 0.1, Damage 2: 0.2).
SpanModifier seed002_damage(double radius_m, double outboard_fraction,
                            CentrifugalMass centrifugal_mass = CentrifugalMass::kModified);

}  // namespace rotordyn::blade
