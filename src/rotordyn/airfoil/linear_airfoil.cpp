#include "rotordyn/airfoil/linear_airfoil.hpp"

#include <cmath>

#include <fmt/format.h>

#include "rotordyn/core/error.hpp"

namespace rotordyn::airfoil {

namespace {
void require_finite(double v, const char* what) {
  if (!std::isfinite(v))
    throw InputError({}, fmt::format("linear airfoil: expected a finite {}", what));
}
}  // namespace

LinearAirfoil::LinearAirfoil(LinearAirfoilParams params) : p_(std::move(params)) {
  require_finite(p_.lift_slope_per_rad, "lift slope");
  require_finite(p_.alpha0_rad, "zero-lift angle");
  require_finite(p_.cd0, "Cd0");
  require_finite(p_.cd1_per_rad, "Cd1");
  require_finite(p_.cd2_per_rad2, "Cd2");
  require_finite(p_.cm0, "Cm0");
  require_finite(p_.cd90, "flat-plate Cd90");
  if (!(p_.mach_limit >= 0.0 && p_.mach_limit < 1.0))
    throw InputError({}, "linear airfoil: expected a Prandtl-Glauert Mach limit in [0, 1)");
  if (p_.stall) {
    require_finite(p_.alpha_stall_pos_rad, "positive stall angle");
    require_finite(p_.alpha_stall_neg_rad, "negative stall angle");
    if (!(p_.alpha_stall_neg_rad < p_.alpha0_rad && p_.alpha0_rad < p_.alpha_stall_pos_rad &&
          p_.alpha_stall_pos_rad <= std::numbers::pi / 2 &&
          p_.alpha_stall_neg_rad >= -std::numbers::pi / 2))
      throw InputError({},
                       "linear airfoil: expected -90 deg <= negative stall angle < zero-lift "
                       "angle < positive stall angle <= 90 deg");
  }
}

// Attached-flow model and stall limits for |α| <= π/2 (docs/theory/airfoil.md, eqs. L1-L4).
Coefficients LinearAirfoil::forward(double alpha_rad, double slope_per_rad) const {
  Coefficients c;
  c.cd = p_.cd0 + p_.cd1_per_rad * alpha_rad + p_.cd2_per_rad2 * alpha_rad * alpha_rad;
  c.cm = p_.cm0;
  if (!p_.stall || (alpha_rad <= p_.alpha_stall_pos_rad && alpha_rad >= p_.alpha_stall_neg_rad)) {
    c.cl = slope_per_rad * (alpha_rad - p_.alpha0_rad);
    return c;
  }
  if (p_.post_stall == PostStall::kHoldLift) {
    const double a_s =
        alpha_rad > p_.alpha_stall_pos_rad ? p_.alpha_stall_pos_rad : p_.alpha_stall_neg_rad;
    c.cl = slope_per_rad * (a_s - p_.alpha0_rad);
    return c;
  }
  // Flat plate: normal force Cd90 sin α resolved into lift and drag (Hoerner 1965).
  const double s = std::sin(alpha_rad);
  c.cl = p_.cd90 * s * std::cos(alpha_rad);
  c.cd = p_.cd0 + p_.cd90 * s * s;
  return c;
}

double LinearAirfoil::lift_slope_per_rad(double mach) const {
  if (!p_.prandtl_glauert) return p_.lift_slope_per_rad;
  const double m = std::fmin(std::fabs(mach), p_.mach_limit);
  return p_.lift_slope_per_rad / std::sqrt(1.0 - m * m);  // Prandtl–Glauert (Glauert 1928)
}

Coefficients LinearAirfoil::evaluate(double alpha_rad, double mach) const {
  constexpr double kHalfPi = std::numbers::pi / 2;
  const double a = wrap_angle_rad(alpha_rad);
  const double slope = lift_slope_per_rad(mach);
  if (a <= kHalfPi && a >= -kHalfPi) return forward(a, slope);
  // Reverse flow: trailing edge first (docs/theory/airfoil.md, eq. L5).
  const double a_r = a > 0.0 ? a - std::numbers::pi : a + std::numbers::pi;
  Coefficients c = forward(a_r, slope);
  c.cm = -p_.cm0 + 0.5 * c.cl;  // normal force cn = -cl acting at the 3/4 chord
  return c;
}

}  // namespace rotordyn::airfoil
