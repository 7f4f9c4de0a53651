// Blade stability about a periodic response (docs/theory/floquet.md, "Rotor blade stability"):
// Floquet analysis of blade 1's equations linearised about its periodic response, with the
// inflow frozen at the response's λ_i (no inflow dynamics) and the hub fixed. For identical
// blades on a fixed hub the blades are uncoupled, so blade 1's exponents are the rotor's (in
// the rotating frame). In hover (μ = 0, no hub motion) the coefficients are constant and the
// constant-coefficient eigenvalues are reported alongside; the two must agree.
#pragma once

#include <optional>

#include "rotordyn/periodic/floquet.hpp"
#include "rotordyn/rotor/rotor.hpp"

namespace rotordyn::rotor {

struct BladeStability {
  periodic::StabilityResult floquet;  ///< time-periodic (Floquet) analysis
  bool time_invariant = false;        ///< μ = 0 and no hub motion
  /// Eigenvalues of A (constant-coefficient analysis) when time_invariant.
  std::optional<periodic::StabilityResult> constant;
  /// The integrated monodromy (FloquetMethod::kIntegrated) did not meet its tolerance, and
  /// `floquet` is from Hsu's method instead (exact exponentials, midpoint sampling), its steps
  /// doubled from 52 until every exponent changes by less than kHsuFallbackTolerance in two
  /// successive doublings (docs/theory/floquet.md, "Rotor blade stability": A(ψ) of the
  /// blade-element model jumps where a station's U_T changes sign, which defeats the extrapolated
  /// integrator). floquet.steps, .error_estimate (the larger of the last two changes) and
  /// .converged describe that sequence.
  bool hsu_fallback = false;
  double integrated_error_estimate = 0.0;  ///< of the abandoned integrated monodromy
};

/// Fallback of blade_stability: every Floquet exponent η (per rev) changes by less than this
/// between step doublings, |Δλ|/(2π|λ|) (modes decaying 1000× faster than the least stable one
/// measured against 1e-3 of its |λ|).
inline constexpr double kHsuFallbackTolerance = 1e-5;
/// At most 52 · 2^7 steps.
inline constexpr int kHsuFallbackMaxSteps = 52 * 128;

/// Stability of blade 1 at `controls` and `op` about `response` (from solve_response with the
/// same model, operating point, controls and options). State labels "flap", "lag", "torsion".
BladeStability blade_stability(const RotorModel& model, const OperatingPoint& op,
                               const Controls& controls, const RotorResponse& response,
                               const ResponseOptions& options,
                               const periodic::FloquetOptions& floquet);

}  // namespace rotordyn::rotor
