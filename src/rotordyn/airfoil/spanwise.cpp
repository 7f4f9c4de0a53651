// Radial blending of section airfoils (docs/theory/airfoil.md, "Radial blending"):
// c(r) = (1 - w) c_i + w c_{i+1}, w = (r/R - r_i)/(r_{i+1} - r_i), nearest station outside.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "rotordyn/airfoil/airfoil.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::airfoil {

SpanwiseAirfoils::SpanwiseAirfoils(AirfoilPtr single) {
  if (!single) throw InputError({}, "expected an airfoil for the spanwise set, got none");
  stations_.push_back({0.0, std::move(single)});
}

SpanwiseAirfoils::SpanwiseAirfoils(std::vector<Station> stations) : stations_(std::move(stations)) {
  if (stations_.empty()) throw InputError({}, "expected at least one spanwise airfoil station");
  for (std::size_t k = 0; k < stations_.size(); ++k) {
    if (!stations_[k].airfoil)
      throw InputError({}, fmt::format("spanwise airfoil station {} has no airfoil", k + 1));
    if (!std::isfinite(stations_[k].r_over_R))
      throw InputError({},
                       fmt::format("spanwise airfoil station {}: expected a finite r/R", k + 1));
    if (k > 0 && !(stations_[k].r_over_R > stations_[k - 1].r_over_R))
      throw InputError({}, fmt::format("spanwise airfoil stations must have strictly increasing "
                                       "r/R: station {} has r/R = {} after {}",
                                       k + 1, stations_[k].r_over_R, stations_[k - 1].r_over_R));
  }
}

void SpanwiseAirfoils::locate(double r_over_R, std::size_t& i, double& w) const {
  const std::size_t n = stations_.size();
  if (n == 1 || !(r_over_R > stations_.front().r_over_R)) {
    i = 0;
    w = 0.0;
    return;
  }
  if (r_over_R >= stations_.back().r_over_R) {
    i = n - 1;
    w = 0.0;
    return;
  }
  auto it = std::upper_bound(stations_.begin(), stations_.end(), r_over_R,
                             [](double r, const Station& s) { return r < s.r_over_R; });
  i = static_cast<std::size_t>(it - stations_.begin()) - 1;
  w = (r_over_R - stations_[i].r_over_R) / (stations_[i + 1].r_over_R - stations_[i].r_over_R);
}

Coefficients SpanwiseAirfoils::evaluate(double r_over_R, double alpha_rad, double mach) const {
  // One airfoil along the whole span (the common case): no blending, no search.
  if (stations_.size() == 1) return stations_.front().airfoil->evaluate(alpha_rad, mach);
  if (stations_.empty()) throw InputError({}, "no airfoil defined for the blade");
  std::size_t i = 0;
  double w = 0.0;
  locate(r_over_R, i, w);
  const Coefficients a = stations_[i].airfoil->evaluate(alpha_rad, mach);
  if (w == 0.0) return a;
  const Coefficients b = stations_[i + 1].airfoil->evaluate(alpha_rad, mach);
  return {(1.0 - w) * a.cl + w * b.cl, (1.0 - w) * a.cd + w * b.cd, (1.0 - w) * a.cm + w * b.cm};
}

double SpanwiseAirfoils::lift_slope_per_rad(double r_over_R, double mach) const {
  if (stations_.empty()) throw InputError({}, "no airfoil defined for the blade");
  std::size_t i = 0;
  double w = 0.0;
  locate(r_over_R, i, w);
  const double a = stations_[i].airfoil->lift_slope_per_rad(mach);
  if (w == 0.0) return a;
  return (1.0 - w) * a + w * stations_[i + 1].airfoil->lift_slope_per_rad(mach);
}

}  // namespace rotordyn::airfoil
