// Floquet analysis of linear(ised) 2π-periodic systems x' = A(ψ) x (+ b(ψ))
// (docs/theory/floquet.md): the transition (monodromy) matrix Φ(2π) by Hsu's method (seed 004,
// L254: N steps, A piecewise constant, exp by a truncated series) or by accurate integration
// of the variational equations (Gragg–Bulirsch–Stoer extrapolation), characteristic exponents
// per rev with the ±k/rev ambiguity resolved from the harmonic content of the mode's periodic
// part, damping ratios and dominant states, constant-coefficient eigen-analysis, and the Floquet
// periodic solution of linear forced systems (seed 004 Eqs 18–20).
#pragma once

#include <complex>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "rotordyn/periodic/periodic_system.hpp"

namespace rotordyn::periodic {

/// A(ψ) of a linear 2π-periodic system: writes the n × n matrix at ψ into `a` (already sized
/// and zeroed by the caller, so only non-zero entries need be written).
using CoefficientMatrixFunction =
    std::function<void(double psi_rad, Eigen::Ref<Eigen::MatrixXd> a)>;
/// b(ψ) of a forced linear system: writes the n-vector at ψ into `b` (already sized, zeroed).
using ForcingFunction = std::function<void(double psi_rad, Eigen::Ref<Eigen::VectorXd> b)>;

/// x' = A(ψ) x + b(ψ) seen as a PeriodicSystem (its Jacobian is A), e.g. to march it with the
/// solvers of solvers.hpp. `b` may be empty (homogeneous system).
class LinearPeriodicSystem final : public PeriodicSystem {
 public:
  LinearPeriodicSystem(int n, CoefficientMatrixFunction a, ForcingFunction b = {});
  int state_dimension() const override { return n_; }
  void derivative(double psi_rad, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xdot) const override;
  bool jacobian(double psi_rad, const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::MatrixXd> dfdx) const override;
  const CoefficientMatrixFunction& coefficients() const { return a_; }
  const ForcingFunction& forcing() const { return b_; }

 private:
  int n_;
  CoefficientMatrixFunction a_;
  ForcingFunction b_;
  mutable Eigen::MatrixXd a_scratch_;
  mutable Eigen::VectorXd b_scratch_;
};

/// A(ψ) = ∂f/∂x along a periodic solution x_p(ψ) of a (nonlinear) PeriodicSystem: the system's
/// analytic Jacobian when it provides one, else forward differences with relative step
/// `fd_step` (column j: step fd_step · max(1, |x_j|)). The returned function keeps references to
/// `system` (which must outlive it) and a copy of `solution`.
CoefficientMatrixFunction linearised_coefficients(const PeriodicSystem& system,
                                                  const FourierSeries& solution,
                                                  double fd_step = 1e-7);

/// Where Hsu's method samples A(ψ) in step j (ψ_j = 2πj/N, width Δ = 2π/N).
enum class HsuSampling {
  kMidpoint,   ///< A(ψ_j + Δ/2): second order in Δ (exponential midpoint rule)
  kStepStart,  ///< A(ψ_j): first order in Δ
};

/// Settings of Hsu's method (seed 004, L254: 52 intervals, 4th-order series).
struct HsuOptions {
  int steps = 52;        ///< N equal intervals per period (> 0)
  int series_order = 4;  ///< k: exp(AΔ) ≈ Σ_{j=0..k} (AΔ)^j / j!; 0 → exact (Padé, Eigen)
  HsuSampling sampling = HsuSampling::kMidpoint;
};

/// Settings of the accurate integration of Φ' = A(ψ) Φ, Φ(0) = I.
struct VariationalOptions {
  /// Target on the estimated max-norm error of Φ(2π), relative to max(1, ‖Φ(2π)‖∞).
  double tolerance = 1e-10;
  int initial_macro_steps = 4;  ///< macro steps per period at the first attempt (> 0)
  /// The number of macro steps grows (×2 … ×16, predicted from the error estimate) up to this
  /// limit, or until the error estimate stops falling (less than 2× per attempt: noise-limited
  /// A(ψ), e.g. by forward differences).
  int max_macro_steps = 8192;
  int extrapolation_stages = 6;  ///< K: modified-midpoint sequence 2, 4, …, 2K (order 2K)
};

/// A transition matrix over one period.
struct TransitionMatrix {
  Eigen::MatrixXd monodromy;             ///< Φ(2π)
  std::vector<double> psi_rad;           ///< sample azimuths 2πj/M, j = 0..M−1 (if requested)
  std::vector<Eigen::MatrixXd> history;  ///< Φ(ψ_j) at those azimuths (history[0] = I)
  int steps = 0;                         ///< Hsu steps, or macro steps of the integrator
  int coefficient_evaluations = 0;       ///< calls of A(ψ)
  double error_estimate = 0.0;           ///< integrator: estimated max-norm error of Φ(2π)
  bool converged = true;                 ///< integrator: error_estimate met the tolerance
};

/// Φ(2π) by Hsu's method: Φ(2π) = Π_{j=N−1..0} E_j, E_j ≈ exp(A_j Δ) (seed 004, L254; Hsu
/// 1974). `history_samples` M > 0 also stores Φ at ψ = 2πj/M; N must then be a multiple of M.
TransitionMatrix transition_matrix_hsu(int n, const CoefficientMatrixFunction& a,
                                       const HsuOptions& options, int history_samples = 0);

/// Φ(2π) by integrating Φ' = AΦ with Gragg–Bulirsch–Stoer extrapolation on equal macro steps,
/// increasing their number until the error estimate meets the tolerance (Hairer, Nørsett &
/// Wanner, Solving ODEs I, §II.9). `history_samples` M > 0 also stores Φ at ψ = 2πj/M (the
/// macro-step count is then kept a multiple of M).
TransitionMatrix transition_matrix_integrated(int n, const CoefficientMatrixFunction& a,
                                              const VariationalOptions& options,
                                              int history_samples = 0);

/// One Floquet (or constant-coefficient) mode.
struct FloquetMode {
  std::complex<double> multiplier;  ///< λ, eigenvalue of Φ(2π) (= exp(2π s) for constant A)
  std::complex<double> exponent;    ///< η per rev (units of Ω): ln(λ)/(2π) + i k
  int harmonic_shift = 0;           ///< k added to the principal value (ambiguity rule)
  double decay_rate = 0.0;          ///< Re η per rev (> 0: unstable)
  double frequency = 0.0;           ///< |Im η| per rev
  double damping_ratio = 0.0;       ///< −Re η / |η| (1 for a real exponent η < 0)
  /// Fraction of the periodic part's energy at harmonic 0 after the shift (1 for constant A).
  double harmonic_zero_fraction = 1.0;
  Eigen::VectorXcd eigenvector;  ///< mode shape at ψ = 0 (unit 2-norm)
  /// Share of each state in the mean energy of the periodic part, Σ = 1.
  Eigen::VectorXd state_participation;
  int dominant_state = 0;      ///< index of the largest participation
  std::string dominant_label;  ///< label of the group (see FloquetOptions) that dominates
};

/// Floquet stability of a linear(ised) periodic system.
struct StabilityResult {
  std::vector<FloquetMode> modes;  ///< sorted by decreasing decay_rate (least stable first)
  Eigen::MatrixXd monodromy;       ///< Φ(2π) (constant-coefficient analysis: exp(2πA))
  double max_decay_rate = 0.0;     ///< max Re η per rev
  bool stable = true;              ///< all |λ| < 1 (max_decay_rate < 0)
  int steps = 0;                   ///< as TransitionMatrix::steps
  double error_estimate = 0.0;     ///< as TransitionMatrix::error_estimate
  bool converged = true;           ///< monodromy met its tolerance
};

/// How the monodromy is computed.
enum class FloquetMethod { kIntegrated, kHsu };

/// Settings of the stability analysis.
struct FloquetOptions {
  FloquetMethod method = FloquetMethod::kIntegrated;
  HsuOptions hsu;                  ///< with kHsu; steps must be a multiple of `samples`
  VariationalOptions variational;  ///< with kIntegrated
  /// M azimuths at which Φ(ψ) is sampled to resolve the ±k/rev ambiguity (harmonics |m| < M/2
  /// are distinguished). 0 → automatic: 16 with kIntegrated; with kHsu the largest divisor of
  /// hsu.steps in 3..16 (13 for the seed's 52 steps), else hsu.steps. With kHsu, hsu.steps must
  /// be a multiple of M.
  int samples = 0;
  /// Optional weights w_i ≥ 0 of the states in the harmonic energy (default all 1).
  Eigen::VectorXd state_weights;
  /// Optional label of each state (size n); states sharing a label (e.g. "flap" for β and β')
  /// are grouped in the dominant-state identification. Default: "x0", "x1", …
  std::vector<std::string> state_labels;
};

/// Floquet stability of x' = A(ψ)x (n states).
StabilityResult floquet_stability(int n, const CoefficientMatrixFunction& a,
                                  const FloquetOptions& options);

/// Floquet stability of a PeriodicSystem about its periodic solution (A = ∂f/∂x along it).
StabilityResult floquet_stability(const PeriodicSystem& system, const FourierSeries& solution,
                                  const FloquetOptions& options, double fd_step = 1e-7);

/// As above from a solver's PeriodicSolution: the solution is taken as the trigonometric
/// interpolant of its samples (H = ⌊(M − 1)/2⌋).
StabilityResult floquet_stability(const PeriodicSystem& system, const PeriodicSolution& solution,
                                  const FloquetOptions& options, double fd_step = 1e-7);

/// Constant-coefficient analysis: the eigenvalues s of A are the exponents per rev (no
/// ambiguity); multipliers exp(2πs). `state_labels` as in FloquetOptions.
StabilityResult constant_coefficient_stability(const Eigen::MatrixXd& a,
                                               const std::vector<std::string>& state_labels = {});

/// Periodic solution of x' = A(ψ)x + b(ψ) (seed 004 Eqs 18–20).
struct ForcedPeriodicSolution {
  Eigen::VectorXd initial_state;  ///< x(0) = (I − Φ(2π))⁻¹ Φ(2π) ∫₀^{2π} Φ⁻¹(s) b(s) ds (Eq. 20)
  Eigen::MatrixXd monodromy;          ///< Φ(2π)
  double reciprocal_condition = 0.0;  ///< of I − Φ(2π) (LU estimate)
  PeriodicSolution solution;          ///< x at ψ_j = 2πj/M (converged = integrator converged)
};

/// How the particular-solution integral of Eq. 20 is evaluated.
enum class ForcedQuadrature {
  /// Integrate [Φ, x_p]' = A[Φ, x_p] + [0, b] from [I, 0]: x_p(2π) = Φ(2π)∫Φ⁻¹b exactly, with
  /// the chosen monodromy method (with Hsu: A and b piecewise constant, exp of the augmented
  /// matrix [[A, b], [0, 0]] by the same series).
  kAugmented,
  /// Seed 004 L254, "ordinary summation": Σ_j Φ⁻¹(ψ_j) b(ψ_j) Δ over the Hsu grid (first order).
  kSeedRectangleRule,
};

/// Settings of the forced periodic solution.
struct ForcedOptions {
  FloquetMethod method = FloquetMethod::kIntegrated;
  HsuOptions hsu;
  VariationalOptions variational;
  ForcedQuadrature quadrature = ForcedQuadrature::kAugmented;
  int samples = 64;    ///< M output samples (Hsu: steps must be a multiple of M)
  int harmonics = -1;  ///< harmonics in the returned series; −1 → ⌊(M − 1)/2⌋
};

/// x(0) from Eq. 20, then x(ψ_j) = Φ(ψ_j)x(0) + x_p(ψ_j) (Eq. 19). Throws InputError when
/// I − Φ(2π) is singular (a multiplier equal to 1: no unique periodic solution).
ForcedPeriodicSolution floquet_periodic_solution(int n, const CoefficientMatrixFunction& a,
                                                 const ForcingFunction& b,
                                                 const ForcedOptions& options);

}  // namespace rotordyn::periodic
