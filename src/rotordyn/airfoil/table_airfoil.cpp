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

IndexedGrid::IndexedGrid(std::vector<double> nodes) : x_(std::move(nodes)) {
  const std::size_t n = x_.size();
  if (n < 2) return;
  const double span = x_.back() - x_.front();
  double min_spacing = span;
  for (std::size_t i = 0; i + 1 < n; ++i) min_spacing = std::min(min_spacing, x_[i + 1] - x_[i]);
  // Cells no wider than the smallest spacing hold at most one node each, so the guess is at
  // most one node (plus rounding) below the answer.
  std::size_t cells = kMaxCells;
  if (min_spacing > 0.0 && span / min_spacing < static_cast<double>(kMaxCells))
    cells = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(span / min_spacing)));
  inv_h_ = static_cast<double>(cells) / span;
  if (!std::isfinite(inv_h_) || !(span > 0.0)) {
    cells = 1;
    inv_h_ = 0.0;
  }
  step_up_.assign(x_.begin() + 1, x_.end());
  step_up_.back() = std::numeric_limits<double>::infinity();
  const double h = span / static_cast<double>(cells);
  cells_.resize(cells);
  std::size_t i = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    const double cell_start = x_.front() + static_cast<double>(c) * h;
    while (i + 2 < n && x_[i + 1] <= cell_start) ++i;
    cells_[c] = {step_up_[i], static_cast<std::uint32_t>(i)};
  }
}

std::size_t IndexedGrid::lower_node(double v) const {
  const std::size_t n = x_.size();
  if (n < 2) return 0;
  if (!(v >= x_.front() && v <= x_.back())) {
    // Outside the grid or NaN: the binary search this index replaces, clamped to [0, n-2].
    std::size_t k =
        static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), v) - x_.begin());
    if (k == 0) k = 1;
    if (k > n - 1) k = n - 1;
    return k - 1;
  }
  const std::size_t c =
      std::min(static_cast<std::size_t>((v - x_.front()) * inv_h_), cells_.size() - 1);
  // A cell holds at most one node, so one step up (written without a branch) is almost always
  // the answer; the loops fix the rare cases (rounding of c, cells capped at kMaxCells).
  const Cell& cell = cells_[c];
  std::size_t i = cell.lower + static_cast<std::size_t>(v >= cell.step_up);
  if (v >= step_up_[i] || (i > 0 && x_[i] > v)) [[unlikely]] {
    while (v >= step_up_[i]) ++i;
    while (i > 0 && x_[i] > v) --i;
  }
  return i;
}

InterpolatedBlock::InterpolatedBlock(const C81Table& table)
    : mach_(table.mach), values_(table.values), nm_(table.mach.size()) {
  std::vector<double> alpha_rad;
  alpha_rad.reserve(table.alpha_deg.size());
  for (double a : table.alpha_deg) alpha_rad.push_back(deg_to_rad(a));
  alpha_ = IndexedGrid(std::move(alpha_rad));
  if (!alpha_.nodes().empty())
    seam_width_rad_ = alpha_.nodes().front() + kTwoPi - alpha_.nodes().back();
}

// Periodic lookup in α (period 2π): inside the table between the bracketing nodes, outside it
// across the seam between the last node and the first node + 2π (docs/theory/airfoil.md,
// "α wrapping").
Bracket InterpolatedBlock::locate_alpha(double a) const {
  const std::vector<double>& x = alpha_.nodes();
  const std::size_t n = x.size();
  if (n == 1) return {0, 0, 0.0};
  const double first = x.front();
  const double last = x.back();
  if (a < first) a += kTwoPi;
  if (a >= first + kTwoPi) a -= kTwoPi;
  if (a > last) return {n - 1, 0, (a - last) / seam_width_rad_};
  const std::size_t i0 = alpha_.lower_node(a);
  return {i0, i0 + 1, (a - x[i0]) / (x[i0 + 1] - x[i0])};
}

// Mach clamped to the end nodes (docs/theory/airfoil.md, "Table airfoil").
Bracket InterpolatedBlock::locate_mach(double v) const {
  const std::vector<double>& x = mach_.nodes();
  const std::size_t n = x.size();
  if (n == 1 || !(v > x.front())) return {0, 0, 0.0};
  if (v >= x.back()) return {n - 1, n - 1, 0.0};
  const std::size_t i0 = mach_.lower_node(v);
  return {i0, i0 + 1, (v - x[i0]) / (x[i0 + 1] - x[i0])};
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
  cd_alpha_as_cl_ = cd_.alpha_rad() == cl_.alpha_rad();
  cd_mach_as_cl_ = cd_.mach() == cl_.mach();
  cm_alpha_as_cl_ = cm_.alpha_rad() == cl_.alpha_rad();
  cm_mach_as_cl_ = cm_.mach() == cl_.mach();
  for (std::size_t j = 0; j < data_.cl.mach.size(); ++j) {
    double a0 = zero_lift_angle_deg(data_.cl, j);
    if (std::isnan(a0)) a0 = 0.0;
    const double dcl = column_value(data_.cl, j, a0 + 2.0) - column_value(data_.cl, j, a0 - 2.0);
    slope_per_rad_.push_back(dcl / deg_to_rad(4.0));
  }
}

Coefficients TableAirfoil::evaluate(double alpha_rad, double mach) const {
  const double a = wrap_angle_rad(alpha_rad);
  const Bracket cl_alpha = cl_.locate_alpha(a);
  const Bracket cl_mach = cl_.locate_mach(mach);
  const Bracket cd_alpha = cd_alpha_as_cl_ ? cl_alpha : cd_.locate_alpha(a);
  const Bracket cd_mach = cd_mach_as_cl_ ? cl_mach : cd_.locate_mach(mach);
  const Bracket cm_alpha = cm_alpha_as_cl_ ? cl_alpha : cm_.locate_alpha(a);
  const Bracket cm_mach = cm_mach_as_cl_ ? cl_mach : cm_.locate_mach(mach);
  return {cl_.interpolate(cl_alpha, cl_mach), cd_.interpolate(cd_alpha, cd_mach),
          cm_.interpolate(cm_alpha, cm_mach)};
}

double TableAirfoil::lift_slope_per_rad(double mach) const {
  std::size_t j0, j1;
  double u;
  locate_clamped(data_.cl.mach, mach, j0, j1, u);
  return (1.0 - u) * slope_per_rad_[j0] + u * slope_per_rad_[j1];
}

}  // namespace rotordyn::airfoil
