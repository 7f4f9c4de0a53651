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
};

/// Stability of blade 1 at `controls` and `op` about `response` (from solve_response with the
/// same model, operating point, controls and options). State labels "flap", "lag", "torsion".
BladeStability blade_stability(const RotorModel& model, const OperatingPoint& op,
                               const Controls& controls, const RotorResponse& response,
                               const ResponseOptions& options,
                               const periodic::FloquetOptions& floquet);

}  // namespace rotordyn::rotor
