// Adaptive time integration of a PeriodicSystem with SUNDIALS 6.4 (CVODE BDF/Adams with a dense
// direct linear solver, or ARKODE explicit Runge–Kutta) and adaptive time marching to a periodic
// steady state (docs/theory/shooting.md, "Adaptive marching").
//
// Failure policy (the same for every function of this header and for the shooting solvers that
// use it): a SUNDIALS integrator failure (too much work, repeated error-test or convergence
// failures, an exception thrown by the system's `derivative`, a non-finite state) throws
// rotordyn::ConvergenceError naming the SUNDIALS flag and ψ; marching that stays non-periodic after
// `max_periods` revolutions returns `converged = false` with the last revolution.
#pragma once

#include <memory>

#include <Eigen/Dense>

#include "rotordyn/periodic/periodic_system.hpp"

namespace rotordyn::periodic {

/// Which SUNDIALS integrator.
enum class AdaptiveMethod {
  kBdf,    ///< CVODE, variable-order BDF (orders 1–5), Newton with a dense direct solver
  kAdams,  ///< CVODE, variable-order Adams–Moulton (orders 1–12), Newton with a dense solver
  kErk,    ///< ARKODE ERKStep, explicit Runge–Kutta of order `erk_order`
};

/// Settings of the adaptive integrator and of adaptive marching.
struct AdaptiveOptions {
  AdaptiveMethod method = AdaptiveMethod::kBdf;
  double relative_tolerance = 1e-10;  ///< SUNDIALS rtol (local error control)
  double absolute_tolerance = 1e-12;  ///< SUNDIALS atol (same for every state)
  long max_internal_steps = 100000;   ///< internal steps allowed between two outputs
  double max_step_rad = 0.0;          ///< largest internal step in ψ; 0 → no limit
  /// ARKODE ERK order (2–8; ARKODE's default table of that order: 8 = Fehlberg 13-7-8). The
  /// order-6 table (Verner 8-5-6) gave errors of ~500 rtol on x' = −x + cos ψ in our tests.
  int erk_order = 8;
  int samples = 360;      ///< M dense-output azimuths per revolution (> 0)
  int harmonics = 8;      ///< harmonics of the returned FourierSeries (≤ (M−1)/2)
  int max_periods = 500;  ///< revolutions before giving up (marching)
  /// Periodicity criterion of march_to_periodic (solvers.hpp):
  /// ‖x(2π(k+1)) − x(2πk)‖∞ ≤ tolerance · max(1, ‖x(2πk)‖∞). Keep it well above the
  /// integration error (≈ 10–100 × relative_tolerance): the revolution-to-revolution change of an
  /// adaptive integration carries that error as noise.
  double tolerance = 1e-10;
};

/// Counters of the SUNDIALS integrator (cumulative over the integrator's life).
struct AdaptiveStatistics {
  long steps = 0;                 ///< internal steps
  long rhs_evaluations = 0;       ///< calls of f (including those of difference Jacobians)
  long jacobian_evaluations = 0;  ///< Jacobian evaluations (CVODE)
  long error_test_failures = 0;   ///< rejected steps
  long nonlinear_failures = 0;    ///< nonlinear-solver convergence failures (CVODE)
};

/// An adaptive integrator bound to one system (RAII owner of the SUNDIALS context, vector,
/// matrix, linear solver and integrator memory; move-only). The analytic Jacobian of the system
/// is used by CVODE when `PeriodicSystem::jacobian` returns true, otherwise CVODE differences.
class AdaptiveIntegrator {
 public:
  AdaptiveIntegrator(const PeriodicSystem& system, const AdaptiveOptions& options);
  ~AdaptiveIntegrator();
  AdaptiveIntegrator(AdaptiveIntegrator&&) noexcept;
  AdaptiveIntegrator& operator=(AdaptiveIntegrator&&) noexcept;
  AdaptiveIntegrator(const AdaptiveIntegrator&) = delete;
  AdaptiveIntegrator& operator=(const AdaptiveIntegrator&) = delete;

  /// (Re)starts the integration at x(ψ0) = x0 (history discarded).
  void reset(double psi0_rad, const Eigen::VectorXd& x0);
  /// States at ψ_j = ψ_start + span·j/intervals, j = 1..intervals (n × intervals), where ψ_start
  /// is the current azimuth: intermediate ones by the integrator's dense output, the last one
  /// exactly at ψ_start + span (stop time). Throws ConvergenceError on integrator failure.
  Eigen::MatrixXd advance(double span_rad, int intervals);
  /// Current azimuth and state.
  double psi_rad() const;
  Eigen::VectorXd state() const;
  AdaptiveStatistics statistics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One adaptive integration from x(ψ0) = x0 over `span_rad`: n × (intervals + 1) states at
/// ψ0 + span·j/intervals, j = 0..intervals (column 0 = x0).
Eigen::MatrixXd integrate_adaptive(const PeriodicSystem& system, const AdaptiveOptions& options,
                                   const Eigen::VectorXd& initial_state, double psi0_rad,
                                   double span_rad, int intervals);

/// Adaptive time marching from x(0) = `initial_state`, one revolution at a time (continuous
/// integration, stop time at every 2πk), until the periodicity criterion of `options` holds.
/// Returns the last revolution at M = options.samples azimuths ψ_j = 2πj/M (dense output);
/// `iterations` = revolutions integrated; `residual_norm` = last ‖x(2π(k+1)) − x(2πk)‖∞.
/// `statistics` (optional) receives the SUNDIALS counters.
PeriodicSolution march_to_periodic_adaptive(const PeriodicSystem& system,
                                            const AdaptiveOptions& options,
                                            const Eigen::VectorXd& initial_state,
                                            AdaptiveStatistics* statistics = nullptr);

}  // namespace rotordyn::periodic
