// Linear (analytic) airfoil: cl = a (α - α0), cd = Cd0 + Cd1 α + Cd2 α², cm = Cm0, with
// optional stall limits, flat-plate post-stall and Prandtl–Glauert compressibility
// (docs/theory/airfoil.md, "Linear airfoil").
#pragma once

#include <string>

#include "rotordyn/airfoil/airfoil.hpp"

namespace rotordyn::airfoil {

/// What the lift does beyond the stall limits.
enum class PostStall {
  kHoldLift,   ///< cl stays at its value at the stall angle (drag keeps the polynomial)
  kFlatPlate,  ///< flat-plate normal force: cl = Cd90 sin α cos α, cd = Cd0 + Cd90 sin² α
};

struct LinearAirfoilParams {
  std::string name = "linear";
  double lift_slope_per_rad = 2.0 * std::numbers::pi;  ///< a, incompressible [1/rad]
  double alpha0_rad = 0.0;                             ///< zero-lift angle α0
  double cd0 = 0.0;                                    ///< Cd0
  double cd1_per_rad = 0.0;                            ///< Cd1 [1/rad]
  double cd2_per_rad2 = 0.0;                           ///< Cd2 [1/rad²]
  double cm0 = 0.0;                                    ///< Cm0 about the quarter chord
  bool stall = false;                                  ///< apply the stall limits
  double alpha_stall_pos_rad = deg_to_rad(15.0);       ///< positive stall angle (> α0)
  double alpha_stall_neg_rad = deg_to_rad(-15.0);      ///< negative stall angle (< α0)
  PostStall post_stall = PostStall::kHoldLift;
  double cd90 = 1.98;            ///< flat-plate normal-force coefficient (Hoerner 1965, 2-D plate)
  bool prandtl_glauert = false;  ///< a(M) = a / sqrt(1 - M²)
  double mach_limit = 0.95;      ///< Prandtl–Glauert uses min(M, mach_limit)
};

/// Immutable, allocation-free linear airfoil. Reverse flow (|α| > 90°, α wrapped to [-π, π)):
/// the section is seen trailing edge first; the forward model is evaluated at
/// α_r = α - π sgn(α) for cl and cd, and cm = -Cm0 + cl/2 (normal force
/// cn = -cl acting at the 3/4 chord).
class LinearAirfoil final : public Airfoil {
 public:
  /// Throws rotordyn::InputError for non-finite or inconsistent parameters.
  explicit LinearAirfoil(LinearAirfoilParams params);
  Coefficients evaluate(double alpha_rad, double mach) const override;
  double lift_slope_per_rad(double mach) const override;
  std::string name() const override { return p_.name; }
  const LinearAirfoilParams& params() const { return p_; }

 private:
  Coefficients forward(double alpha_rad, double slope_per_rad) const;
  LinearAirfoilParams p_;
};

}  // namespace rotordyn::airfoil
