// Rigid-blade section and inertia properties (docs/theory/rigid-blade.md): mass per length
// along the span, integrals about an offset hinge, root springs from natural frequencies.
// SI units throughout; r is measured from the rotor centre.
#pragma once

#include <vector>

namespace rotordyn::blade {

/// Piecewise-linear law value(r/R) given at increasing stations; constant beyond the ends.
struct RadialTable {
  std::vector<double> r_over_R;
  std::vector<double> value;
  bool empty() const { return r_over_R.empty(); }
  /// Throws InputError unless sizes match, ≥ 1 station, stations strictly increasing in [0, 1].
  void validate(const char* what) const;
  double operator()(double r_over_R_query) const;
};

/// Integrals of the blade mass outboard of a hinge at r = e (rigid blade, mass on the axis):
///   M_b = ∫ m dr,  S_b = ∫ m (r − e) dr,  I_b = ∫ m (r − e)² dr  over e ≤ r ≤ R
/// (seed 003 Eq. 2.7; seed 004 notes §1.2).
struct HingeInertia {
  double mass_kg = 0.0;             ///< M_b
  double first_moment_kg_m = 0.0;   ///< S_b
  double flap_inertia_kg_m2 = 0.0;  ///< I_b
};

/// Integrals of a mass law m(r/R) [kg/m] over e..R by 24-point Gauss–Legendre on each linear
/// piece (exact for piecewise-linear m). Requires 0 ≤ e < R.
HingeInertia hinge_inertia(const RadialTable& mass_per_length_kg_m, double radius_m,
                           double hinge_offset_m);

/// The same for uniform mass per length m0 (closed form): M_b = m0 (R−e), S_b = m0 (R−e)²/2,
/// I_b = m0 (R−e)³/3.
HingeInertia uniform_hinge_inertia(double mass_per_length_kg_m, double radius_m,
                                   double hinge_offset_m);

/// Rotating flap frequency of a rigid blade with offset hinge and spring (seed 003 Eq. 2.8,
/// seed 004 notes §1.2): ν_β² = 1 + e S_b / I_b + K_β / (I_b Ω²)  [per rev].
double flap_frequency_per_rev(const HingeInertia& inertia, double hinge_offset_m,
                              double spring_Nm_rad, double omega_rad_s);
/// Flap spring that gives ν_β: K_β = (ν_β² − 1 − e S_b/I_b) I_b Ω². Throws InputError when
/// negative (ν_β below the hinge-offset value).
double flap_spring_for_frequency(const HingeInertia& inertia, double hinge_offset_m,
                                 double nu_per_rev, double omega_rad_s);
/// Lag frequency ν_ζ² = e S_b / I_b + K_ζ / (I_b Ω²) (lag hinge at the flap hinge).
double lag_frequency_per_rev(const HingeInertia& inertia, double hinge_offset_m,
                             double spring_Nm_rad, double omega_rad_s);
double lag_spring_for_frequency(const HingeInertia& inertia, double hinge_offset_m,
                                double nu_per_rev, double omega_rad_s);
/// Torsion (feathering) frequency ν_φ² = 1 + K_φ / (I_f Ω²) (propeller moment + pitch spring).
double pitch_frequency_per_rev(double pitch_inertia_kg_m2, double spring_Nm_rad,
                               double omega_rad_s);
double pitch_spring_for_frequency(double pitch_inertia_kg_m2, double nu_per_rev,
                                  double omega_rad_s);

}  // namespace rotordyn::blade
