// Blade stability about a periodic response (docs/theory/floquet.md).
#include "rotordyn/rotor/stability.hpp"

#include <string>
#include <vector>

#include "rotordyn/core/error.hpp"

namespace rotordyn::rotor {

BladeStability blade_stability(const RotorModel& model, const OperatingPoint& op,
                               const Controls& controls, const RotorResponse& response,
                               const ResponseOptions& options,
                               const periodic::FloquetOptions& floquet) {
  const int n = model.num_dofs();
  if (static_cast<int>(response.dof_harmonics.size()) != n)
    throw InputError({{}, 0, 0, "analysis"},
                     "a full periodic response (solve_response) before the stability analysis");
  // State series [q; q'] from the response's harmonics: q' is the ψ-derivative of q.
  const int H = static_cast<int>(response.dof_harmonics.front().size()) - 1;
  periodic::FourierSeries series;
  series.coefficients = Eigen::MatrixXd::Zero(2 * n, 2 * H + 1);
  for (int k = 0; k < n; ++k) {
    for (const Harmonic& h : response.dof_harmonics[static_cast<std::size_t>(k)]) {
      if (h.n == 0) {
        series.coefficients(k, 0) = h.cos;
        continue;
      }
      series.coefficients(k, 2 * h.n - 1) = h.cos;
      series.coefficients(k, 2 * h.n) = h.sin;
      series.coefficients(n + k, 2 * h.n - 1) = h.n * h.sin;  // d/dψ (c cos nψ + s sin nψ)
      series.coefficients(n + k, 2 * h.n) = -h.n * h.cos;
    }
  }
  const BladeSystem system(model, op, controls, response.lambda_i, options.hub_motion);
  periodic::FloquetOptions fo = floquet;
  if (fo.state_labels.empty()) {
    static const char* names[3] = {"flap", "lag", "torsion"};
    for (int rep = 0; rep < 2; ++rep)
      for (int k = 0; k < n; ++k) fo.state_labels.emplace_back(names[k]);
  }
  BladeStability out;
  out.floquet = periodic::floquet_stability(system, series, fo);
  out.time_invariant = response.mu == 0.0 && options.hub_motion.z_m.empty();
  if (out.time_invariant) {
    Eigen::MatrixXd A(2 * n, 2 * n);
    periodic::linearised_coefficients(system, series)(0.0, A);
    out.constant = periodic::constant_coefficient_stability(A, fo.state_labels);
  }
  return out;
}

}  // namespace rotordyn::rotor
