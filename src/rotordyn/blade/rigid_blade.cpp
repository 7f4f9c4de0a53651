#include "rotordyn/blade/rigid_blade.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rotordyn/blade/quadrature.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {

void RadialTable::validate(const char* what) const {
  const std::string name(what);
  if (r_over_R.empty()) throw InputError({{}, 0, 0, name}, "a table with at least one station");
  if (r_over_R.size() != value.size())
    throw InputError({{}, 0, 0, name}, "as many values as r/R stations");
  for (std::size_t i = 0; i < r_over_R.size(); ++i) {
    if (!std::isfinite(r_over_R[i]) || !std::isfinite(value[i]) || r_over_R[i] < 0.0 ||
        r_over_R[i] > 1.0)
      throw InputError({{}, 0, 0, name}, "finite values and stations r/R in [0, 1]");
    if (i > 0 && !(r_over_R[i] > r_over_R[i - 1]))
      throw InputError({{}, 0, 0, name}, "strictly increasing r/R stations");
  }
}

double RadialTable::operator()(double x) const {
  if (x <= r_over_R.front()) return value.front();
  if (x >= r_over_R.back()) return value.back();
  const auto it = std::upper_bound(r_over_R.begin(), r_over_R.end(), x);
  const std::size_t k = static_cast<std::size_t>(it - r_over_R.begin());
  const double t = (x - r_over_R[k - 1]) / (r_over_R[k] - r_over_R[k - 1]);
  return value[k - 1] + t * (value[k] - value[k - 1]);
}

HingeInertia hinge_inertia(const RadialTable& m, double R, double e) {
  if (!(R > 0.0) || !(e >= 0.0) || !(e < R))
    throw InputError({}, "hinge inertia needs 0 <= hinge offset < radius");
  m.validate("mass_table");
  // Break points: hinge, table stations outboard of it, tip (m is linear on each piece).
  std::vector<double> edges{e};
  for (double xr : m.r_over_R)
    if (xr * R > e && xr * R < R) edges.push_back(xr * R);
  edges.push_back(R);
  HingeInertia h;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
    const Quadrature q = gauss_legendre(4, edges[k], edges[k + 1]);  // exact: degree 3
    for (std::size_t i = 0; i < q.nodes.size(); ++i) {
      const double r = q.nodes[i], mr = m(r / R) * q.weights[i];
      h.mass_kg += mr;
      h.first_moment_kg_m += mr * (r - e);
      h.flap_inertia_kg_m2 += mr * (r - e) * (r - e);
    }
  }
  return h;
}

HingeInertia uniform_hinge_inertia(double m0, double R, double e) {
  if (!(R > 0.0) || !(e >= 0.0) || !(e < R))
    throw InputError({}, "hinge inertia needs 0 <= hinge offset < radius");
  const double L = R - e;
  return {m0 * L, m0 * L * L / 2.0, m0 * L * L * L / 3.0};
}

double flap_frequency_per_rev(const HingeInertia& h, double e, double K, double omega) {
  return std::sqrt(1.0 + e * h.first_moment_kg_m / h.flap_inertia_kg_m2 +
                   K / (h.flap_inertia_kg_m2 * omega * omega));
}

double flap_spring_for_frequency(const HingeInertia& h, double e, double nu, double omega) {
  const double k = (nu * nu - 1.0 - e * h.first_moment_kg_m / h.flap_inertia_kg_m2) *
                   h.flap_inertia_kg_m2 * omega * omega;
  if (k < -1e-9 * h.flap_inertia_kg_m2 * omega * omega)
    throw InputError({{}, 0, 0, "flap_frequency_per_rev"},
                     "a flap frequency at least sqrt(1 + e S_b/I_b) = " +
                         std::to_string(flap_frequency_per_rev(h, e, 0.0, omega)) +
                         "/rev (the hinge-offset value without spring)");
  return std::max(k, 0.0);
}

double lag_frequency_per_rev(const HingeInertia& h, double e, double K, double omega) {
  return std::sqrt(e * h.first_moment_kg_m / h.flap_inertia_kg_m2 +
                   K / (h.flap_inertia_kg_m2 * omega * omega));
}

double lag_spring_for_frequency(const HingeInertia& h, double e, double nu, double omega) {
  const double k = (nu * nu - e * h.first_moment_kg_m / h.flap_inertia_kg_m2) *
                   h.flap_inertia_kg_m2 * omega * omega;
  if (k < -1e-9 * h.flap_inertia_kg_m2 * omega * omega)
    throw InputError({{}, 0, 0, "lag_frequency_per_rev"},
                     "a lag frequency at least sqrt(e S_b/I_b) = " +
                         std::to_string(lag_frequency_per_rev(h, e, 0.0, omega)) + "/rev");
  return std::max(k, 0.0);
}

double pitch_frequency_per_rev(double If, double K, double omega) {
  return std::sqrt(1.0 + K / (If * omega * omega));
}

double pitch_spring_for_frequency(double If, double nu, double omega) {
  if (!(nu >= 1.0))
    throw InputError({{}, 0, 0, "pitch_frequency_per_rev"},
                     "a torsion frequency of at least 1/rev (propeller moment alone)");
  return (nu * nu - 1.0) * If * omega * omega;
}

}  // namespace rotordyn::blade
