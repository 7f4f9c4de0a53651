// Periodic shooting (seed 000C, O'Malley, Izadpanah & Peters, Eqs 11–13; docs/theory/shooting.md):
// the periodic solution of x' = f(x, ψ) is found from its initial state x0 by Newton's method on
// the periodicity residual r(x0) = x(2π; x0) − x0, whose Jacobian is Φ(2π) − I with Φ the
// transition (monodromy) matrix, computed by forward-difference columns (seed 000C Eqs 9–10) or
// by integrating the variational equations Φ' = (∂f/∂x) Φ, Φ(0) = I alongside x (Eq 8).
// Linear systems: x0 = (I − Φ)⁻¹ x_f(2π) in one step (Eq 12). Parallel shooting: unknowns
// [x0; p], residuals [x(2π) − x0; c(p, ȳ)] in one Newton iteration (seed 000C §C.4, Fig. 3).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "rotordyn/periodic/adaptive.hpp"
#include "rotordyn/periodic/periodic_system.hpp"
#include "rotordyn/periodic/solvers.hpp"

namespace rotordyn::periodic {

/// How one revolution is integrated.
enum class ShootingIntegrator {
  kRk4,       ///< fixed-step RK4, `steps_per_period` steps (integrate_rk4 of solvers.hpp)
  kAdaptive,  ///< SUNDIALS (adaptive.hpp) with `adaptive` settings
};

/// How the transition matrix Φ(2π) is obtained.
enum class MonodromyMethod {
  kFiniteDifference,  ///< one extra revolution per state, x0 + ε e_j (seed 000C Eqs 9–10)
  kVariational,  ///< Φ' = (∂f/∂x) Φ integrated with x (seed 000C Eq 8); analytic ∂f/∂x
                 ///< when the system provides it, else forward differences at each stage
};

/// Settings of the shooting solvers.
struct ShootingOptions {
  ShootingIntegrator integrator = ShootingIntegrator::kRk4;
  int steps_per_period = 360;  ///< RK4 steps per revolution (kRk4); also the output samples
  /// SUNDIALS settings (kAdaptive); adaptive.samples = output samples per revolution.
  AdaptiveOptions adaptive;
  MonodromyMethod monodromy = MonodromyMethod::kVariational;
  double fd_step = 1e-7;  ///< relative step ε_j = fd_step · max(1, |x0_j|) (kFiniteDifference)
  /// Periodicity criterion of march_to_periodic: ‖x(2π; x0) − x0‖∞ ≤ tolerance · max(1, ‖x0‖∞).
  double tolerance = 1e-10;
  int max_iterations = 25;  ///< Newton updates of x0
  /// Keep the first Φ for all iterations (seed 000C Eq 13 with a frozen Φ: modified Newton,
  /// linear convergence); false → a fresh Φ at every iterate (Newton, quadratic convergence).
  bool modified_newton = false;
  int harmonics = 8;  ///< harmonics of the returned FourierSeries
  /// solve_parallel_shooting only: halve the Newton step up to this many times while the
  /// residual max-norm does not decrease (0 → plain Newton steps).
  int max_step_halvings = 4;
};

/// Result of a shooting solve.
struct ShootingResult {
  /// The revolution from the last initial state (iterations = Newton updates, residual_norm =
  /// last ‖x(2π; x0) − x0‖∞, samples at the RK4 steps or the adaptive output azimuths).
  PeriodicSolution solution;
  Eigen::VectorXd initial_state;         ///< x0 of the returned revolution
  Eigen::MatrixXd monodromy;             ///< last Φ(2π) computed (about the last linearised x0)
  std::vector<double> residual_history;  ///< ‖x(2π; x0_k) − x0_k‖∞ for k = 0..iterations
  int revolutions = 0;                   ///< one-period integrations of any size
  /// One-period integrations in units of an n-state revolution: a plain or perturbed revolution
  /// counts 1, a variational one (n + 1 vectors of n states) counts n + 1.
  double revolution_equivalents = 0.0;
  long function_evaluations = 0;  ///< calls of f (including difference Jacobians)
  long jacobian_evaluations = 0;  ///< calls of the analytic ∂f/∂x
};

/// Newton shooting on the initial conditions from x0 = `initial_state` (seed 000C Eq 13 with Φ
/// updated every iteration unless options.modified_newton). Returns converged = false with the
/// last iterate when the criterion is not met in max_iterations or the iterate becomes
/// non-finite; an integrator failure (adaptive) throws ConvergenceError (adaptive.hpp policy).
ShootingResult solve_periodic_shooting(const PeriodicSystem& system, const ShootingOptions& options,
                                       const Eigen::VectorXd& initial_state);

/// Linear shooting (seed 000C Eqs 11–12) for x' = A(ψ) x + b(ψ): x_f from zero initial state,
/// Φ(2π), x0 = (I − Φ)⁻¹ x_f(2π), then one revolution from x0 that checks the periodicity
/// criterion (converged = false if the system is not linear enough for it). Φ by
/// kFiniteDifference uses unit perturbations (exact for a linear system).
ShootingResult solve_linear_periodic_shooting(const PeriodicSystem& system,
                                              const ShootingOptions& options);

/// Result of parallel shooting.
struct ParallelShootingResult {
  ConstrainedSolution solution;  ///< periodic part, p, ȳ and outputs at the samples
  Eigen::VectorXd initial_state;
  std::vector<double> residual_history;  ///< max-norm of [x(2π) − x0; c] per iterate
  int iterations = 0;                    ///< Newton updates of [x0; p]
  int revolutions = 0;                   ///< one-period integrations of the n-state system
  long function_evaluations = 0;
};

/// Parallel shooting (seed 000C §C.4, Fig. 3) on a ConstrainedPeriodicSystem: unknowns [x0; p],
/// residuals [x(2π; x0, p) − x0; c(p, ȳ)] with ȳ the trapezoidal period mean of the outputs at
/// the integration samples; the Jacobian by forward-difference columns, one revolution per
/// unknown (n + m + 1 revolutions per iteration). Converged when the periodicity criterion
/// holds and ‖c‖∞ ≤ options.tolerance; Newton steps are halved (options.max_step_halvings)
/// while the residual max-norm does not decrease, each trial costing one revolution.
/// options.monodromy and modified_newton are ignored.
ParallelShootingResult solve_parallel_shooting(const ConstrainedPeriodicSystem& system,
                                               const ShootingOptions& options,
                                               const Eigen::VectorXd& initial_state,
                                               const Eigen::VectorXd& initial_parameters);

}  // namespace rotordyn::periodic
