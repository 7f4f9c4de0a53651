// Blade stability about a periodic response (docs/theory/floquet.md).
#include "rotordyn/rotor/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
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
  if (fo.method == periodic::FloquetMethod::kIntegrated && !out.floquet.converged) {
    // The blade-element A(ψ) is only piecewise smooth (a station's U_T changing sign switches
    // the section model), so the extrapolation's error estimate stalls or grows. Hsu's method
    // converges on such A (first order at the jumps): double its steps until the multipliers
    // settle.
    out.hsu_fallback = true;
    out.integrated_error_estimate = out.floquet.error_estimate;
    periodic::FloquetOptions h = fo;
    h.method = periodic::FloquetMethod::kHsu;
    h.hsu.series_order = 0;
    h.hsu.sampling = periodic::HsuSampling::kMidpoint;
    h.samples = 0;
    h.hsu.steps = 52;
    periodic::StabilityResult previous = periodic::floquet_stability(system, series, h);
    double last_change = std::numeric_limits<double>::infinity();
    for (;;) {
      h.hsu.steps *= 2;
      periodic::StabilityResult next = periodic::floquet_stability(system, series, h);
      // Change of each exponent, |Δλ| / (2π|λ|) per rev (λ = e^{2πη}), to the nearest previous
      // multiplier; modes decaying 1000× faster than the least stable one are not held to it.
      double largest = 0.0;
      for (const periodic::FloquetMode& a : next.modes)
        largest = std::max(largest, std::abs(a.multiplier));
      double change = 0.0;
      for (const periodic::FloquetMode& a : next.modes) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const periodic::FloquetMode& b : previous.modes)
          nearest = std::min(nearest, std::abs(a.multiplier - b.multiplier));
        change = std::max(change, nearest / (2.0 * std::numbers::pi *
                                             std::max(std::abs(a.multiplier), 1e-3 * largest)));
      }
      // Convergence at the jumps is first order and erratic (the jump's place in its step
      // changes with N): two successive changes must meet the tolerance.
      next.error_estimate = std::max(change, last_change);
      next.converged = next.error_estimate <= kHsuFallbackTolerance;
      last_change = change;
      previous = std::move(next);
      if (previous.converged || 2 * h.hsu.steps > kHsuFallbackMaxSteps) break;
    }
    out.floquet = std::move(previous);
  }
  out.time_invariant = response.mu == 0.0 && options.hub_motion.z_m.empty();
  if (out.time_invariant) {
    Eigen::MatrixXd A(2 * n, 2 * n);
    periodic::linearised_coefficients(system, series)(0.0, A);
    out.constant = periodic::constant_coefficient_stability(A, fo.state_labels);
  }
  return out;
}

}  // namespace rotordyn::rotor
