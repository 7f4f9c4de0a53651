#include "rotordyn/airfoil/table_airfoil.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rotordyn/core/error.hpp"

namespace rotordyn::airfoil {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Lower node index and weight of the upper node on a strictly increasing grid, clamped
// to the end nodes (Mach clamping, docs/theory/airfoil.md).
inline void locate_clamped(const std::vector<double>& x, double v, std::size_t& i0, std::size_t& i1,
                           double& w) {
  const std::size_t n = x.size();
  if (n == 1 || !(v > x.front())) {
    i0 = i1 = 0;
    w = 0.0;
    return;
  }
  if (v >= x.back()) {
    i0 = i1 = n - 1;
    w = 0.0;
    return;
  }
  const auto it = std::upper_bound(x.begin(), x.end(), v);
  i1 = static_cast<std::size_t>(it - x.begin());
  i0 = i1 - 1;
  w = (v - x[i0]) / (x[i1] - x[i0]);
}

// Periodic lookup in α (period 2π): inside the table by binary search, outside it across the
// seam between the last node and the first node + 2π (docs/theory/airfoil.md, "α wrapping").
inline void locate_periodic(const std::vector<double>& x, double a, double period, std::size_t& i0,
                            std::size_t& i1, double& w) {
  const std::size_t n = x.size();
  if (n == 1) {
    i0 = i1 = 0;
    w = 0.0;
    return;
  }
  const double first = x.front();
  const double last = x.back();
  if (a < first) a += period;
  if (a >= first + period) a -= period;
  if (a > last) {
    i0 = n - 1;
    i1 = 0;
    w = (a - last) / (first + period - last);
    return;
  }
  const auto it = std::upper_bound(x.begin(), x.end(), a);
  std::size_t k = static_cast<std::size_t>(it - x.begin());
  if (k == 0) k = 1;
  if (k > n - 1) k = n - 1;
  i0 = k - 1;
  i1 = k;
  w = (a - x[i0]) / (x[i1] - x[i0]);
}
}  // namespace

InterpolatedBlock::InterpolatedBlock(const C81Table& table)
    : mach_(table.mach), values_(table.values) {
  alpha_rad_.reserve(table.alpha_deg.size());
  for (double a : table.alpha_deg) alpha_rad_.push_back(deg_to_rad(a));
}

double InterpolatedBlock::evaluate(double alpha_rad_wrapped, double mach) const {
  std::size_t i0, i1, j0, j1;
  double t, u;
  locate_periodic(alpha_rad_, alpha_rad_wrapped, kTwoPi, i0, i1, t);
  locate_clamped(mach_, mach, j0, j1, u);
  const std::size_t nm = mach_.size();
  // Bilinear interpolation written as (1-w) v0 + w v1 so that w = 0 and w = 1 give the
  // nodes exactly.
  const double r0 = (1.0 - u) * values_[i0 * nm + j0] + u * values_[i0 * nm + j1];
  const double r1 = (1.0 - u) * values_[i1 * nm + j0] + u * values_[i1 * nm + j1];
  return (1.0 - t) * r0 + t * r1;
}

double column_value(const C81Table& table, std::size_t j_mach, double alpha_deg) {
  double a = alpha_deg;
  if (!(a >= -180.0 && a < 180.0)) a -= 360.0 * std::floor((a + 180.0) / 360.0);
  std::size_t i0, i1;
  double t;
  locate_periodic(table.alpha_deg, a, 360.0, i0, i1, t);
  return (1.0 - t) * table.value(i0, j_mach) + t * table.value(i1, j_mach);
}

double zero_lift_angle_deg(const C81Table& cl, std::size_t j_mach) {
  double best = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i + 1 < cl.alpha_deg.size(); ++i) {
    const double a0 = cl.alpha_deg[i], a1 = cl.alpha_deg[i + 1];
    if (a0 < -20.0 || a1 > 20.0) continue;
    const double c0 = cl.value(i, j_mach), c1 = cl.value(i + 1, j_mach);
    if (!(c0 < 0.0 && c1 >= 0.0)) continue;
    const double a = a0 + (0.0 - c0) / (c1 - c0) * (a1 - a0);
    if (std::isnan(best) || std::fabs(a) < std::fabs(best)) best = a;
  }
  return best;
}

TableAirfoil::TableAirfoil(C81Data data) : data_(std::move(data)) {
  validate_table(data_.cl, "CL block");
  validate_table(data_.cd, "CD block");
  validate_table(data_.cm, "CM block");
  cl_ = InterpolatedBlock(data_.cl);
  cd_ = InterpolatedBlock(data_.cd);
  cm_ = InterpolatedBlock(data_.cm);
  for (std::size_t j = 0; j < data_.cl.mach.size(); ++j) {
    double a0 = zero_lift_angle_deg(data_.cl, j);
    if (std::isnan(a0)) a0 = 0.0;
    const double dcl = column_value(data_.cl, j, a0 + 2.0) - column_value(data_.cl, j, a0 - 2.0);
    slope_per_rad_.push_back(dcl / deg_to_rad(4.0));
  }
}

Coefficients TableAirfoil::evaluate(double alpha_rad, double mach) const {
  const double a = wrap_angle_rad(alpha_rad);
  return {cl_.evaluate(a, mach), cd_.evaluate(a, mach), cm_.evaluate(a, mach)};
}

double TableAirfoil::lift_slope_per_rad(double mach) const {
  std::size_t j0, j1;
  double u;
  locate_clamped(data_.cl.mach, mach, j0, j1, u);
  return (1.0 - u) * slope_per_rad_[j0] + u * slope_per_rad_[j1];
}

}  // namespace rotordyn::airfoil
