// Periodic solvers on one 6-state nonlinear test system (issue 5 item 1; docs/theory/shooting.md
// and time-finite-element.md, "Cost"): three rigid flapping blades at μ = 0.3 with cubic root
// springs, cubic aerodynamic damping and a weak interblade coupling (the system of
// tests/periodic/test_solver_agreement.cpp). Each solver starts cold from x = 0 and is run to the
// accuracy at which all of them agree to 1e-8 on x(0) and the first harmonics. Counters:
// `rev_equiv` = revolution-equivalents (one-period integrations of the 6 states; a variational
// revolution counts 7), `f_evals` = calls of f, `iterations` = Newton iterations or revolutions.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "rotordyn/periodic/adaptive.hpp"
#include "rotordyn/periodic/shooting.hpp"
#include "rotordyn/periodic/solvers.hpp"
#include "rotordyn/periodic/time_fem.hpp"

namespace {

using namespace rotordyn::periodic;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Flap equation per blade (Johnson, Helicopter Theory, 1980, ch. 5), ψ_k = ψ + 2π(k−1)/3:
// β'' + γ M_β' (β' + c3 β'³) + (ν_k² + γ M_β) β + ε β³ + κ (β − β̄) = γ M_θ θ.
class ThreeBladeFlap : public PeriodicSystem {
 public:
  double gamma = 6.0, mu = 0.3, theta_rad = 0.15, eps = 20.0, c3 = 5.0, kappa = 0.1;
  double nu[3] = {1.05, 1.10, 1.15};
  bool analytic = true;
  mutable long calls = 0;
  int state_dimension() const override { return 6; }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    ++calls;
    const double mean = (x(0) + x(2) + x(4)) / 3.0;
    for (int k = 0; k < 3; ++k) {
      double Mbd, Mb, Mt;
      coefficients(psi, k, Mbd, Mb, Mt);
      const double b = x(2 * k), bd = x(2 * k + 1);
      xd(2 * k) = bd;
      xd(2 * k + 1) = gamma * Mt * theta_rad - gamma * Mbd * (bd + c3 * bd * bd * bd) -
                      (nu[k] * nu[k] + gamma * Mb) * b - eps * b * b * b - kappa * (b - mean);
    }
  }
  bool jacobian(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::MatrixXd> A) const override {
    if (!analytic) return false;
    A.setZero();
    for (int k = 0; k < 3; ++k) {
      double Mbd, Mb, Mt;
      coefficients(psi, k, Mbd, Mb, Mt);
      const double b = x(2 * k), bd = x(2 * k + 1);
      A(2 * k, 2 * k + 1) = 1.0;
      A(2 * k + 1, 2 * k + 1) = -gamma * Mbd * (1.0 + 3.0 * c3 * bd * bd);
      A(2 * k + 1, 2 * k) = -(nu[k] * nu[k] + gamma * Mb) - 3.0 * eps * b * b - kappa;
      for (int l = 0; l < 3; ++l) A(2 * k + 1, 2 * l) += kappa / 3.0;
    }
    return true;
  }

 private:
  void coefficients(double psi, int k, double& Mbd, double& Mb, double& Mt) const {
    const double pk = psi + kTwoPi * k / 3.0, s = std::sin(pk), c = std::cos(pk);
    Mbd = 0.125 + mu * s / 6.0;
    Mb = mu * c / 6.0 + mu * mu * std::sin(2 * pk) / 8.0;
    Mt = 0.125 + mu * s / 3.0 + mu * mu * s * s / 4.0;
  }
};

// The three counters of one solver run (see the header comment).
void counters(benchmark::State& state, double rev_equiv, double f_evals, double iterations) {
  state.counters["rev_equiv"] = rev_equiv;
  state.counters["f_evals"] = f_evals;
  state.counters["iterations"] = iterations;
}

void BM_HarmonicBalance(benchmark::State& state) {
  ThreeBladeFlap sys;
  HarmonicBalanceOptions opt;
  opt.harmonics = static_cast<int>(state.range(0));
  opt.tolerance = 1e-12;
  PeriodicSolution s;
  for (auto _ : state) {
    sys.calls = 0;
    s = solve_harmonic_balance(sys, opt, {});
    benchmark::DoNotOptimize(s.states.data());
  }
  // HB evaluates f at M samples per sweep: a revolution-equivalent is taken as M evaluations.
  const int M = 4 * opt.harmonics + 4;
  counters(state, static_cast<double>(sys.calls) / M, static_cast<double>(sys.calls), s.iterations);
  if (!s.converged) state.SkipWithError("harmonic balance did not converge");
}
BENCHMARK(BM_HarmonicBalance)->Arg(16)->Unit(benchmark::kMicrosecond);

void BM_MarchRk4(benchmark::State& state) {
  ThreeBladeFlap sys;
  TimeMarchingOptions opt;
  opt.steps_per_period = static_cast<int>(state.range(0));
  opt.tolerance = 1e-12;
  PeriodicSolution s;
  for (auto _ : state) {
    sys.calls = 0;
    s = march_to_periodic(sys, opt, Eigen::VectorXd::Zero(6));
    benchmark::DoNotOptimize(s.states.data());
  }
  counters(state, s.iterations, static_cast<double>(sys.calls), s.iterations);
  if (!s.converged) state.SkipWithError("RK4 marching did not converge");
}
BENCHMARK(BM_MarchRk4)->Arg(512)->Arg(2048)->Unit(benchmark::kMillisecond);

void BM_MarchAdaptive(benchmark::State& state) {
  ThreeBladeFlap sys;
  AdaptiveOptions opt;
  opt.method = static_cast<AdaptiveMethod>(state.range(0));
  opt.relative_tolerance = 1e-12;
  opt.absolute_tolerance = 1e-13;
  opt.tolerance = 1e-11;
  opt.samples = 128;
  PeriodicSolution s;
  AdaptiveStatistics stats;
  for (auto _ : state) {
    s = march_to_periodic_adaptive(sys, opt, Eigen::VectorXd::Zero(6), &stats);
    benchmark::DoNotOptimize(s.states.data());
  }
  counters(state, s.iterations, static_cast<double>(stats.rhs_evaluations), s.iterations);
  if (!s.converged) state.SkipWithError("adaptive marching did not converge");
}
// 0 = CVODE BDF, 1 = CVODE Adams, 2 = ARKODE ERK order 8.
BENCHMARK(BM_MarchAdaptive)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_Shooting(benchmark::State& state) {
  ThreeBladeFlap sys;
  ShootingOptions opt;
  const int variant = static_cast<int>(state.range(0));
  // 0: RK4 2048 steps + variational; 1: RK4 2048 + finite differences;
  // 2: ERK-8 adaptive + finite differences; 3: CVODE Adams + variational.
  opt.steps_per_period = 2048;
  opt.tolerance = 1e-12;
  opt.monodromy = (variant == 1 || variant == 2) ? MonodromyMethod::kFiniteDifference
                                                 : MonodromyMethod::kVariational;
  if (variant >= 2) {
    opt.integrator = ShootingIntegrator::kAdaptive;
    opt.adaptive.method = variant == 2 ? AdaptiveMethod::kErk : AdaptiveMethod::kAdams;
    opt.adaptive.relative_tolerance = 1e-12;
    opt.adaptive.absolute_tolerance = 1e-13;
    opt.adaptive.samples = 128;
    opt.tolerance = 1e-11;
  }
  ShootingResult r;
  for (auto _ : state) {
    r = solve_periodic_shooting(sys, opt, Eigen::VectorXd::Zero(6));
    benchmark::DoNotOptimize(r.initial_state.data());
  }
  counters(state, r.revolution_equivalents, static_cast<double>(r.function_evaluations),
           r.solution.iterations);
  if (!r.solution.converged) state.SkipWithError("shooting did not converge");
}
BENCHMARK(BM_Shooting)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_TimeFiniteElement(benchmark::State& state) {
  ThreeBladeFlap sys;
  TimeFiniteElementOptions opt;
  opt.elements = static_cast<int>(state.range(0));
  opt.order = static_cast<int>(state.range(1));
  opt.tolerance = 1e-12;
  TimeFiniteElementSolution t;
  for (auto _ : state) {
    t = solve_time_finite_element(sys, opt, {});
    benchmark::DoNotOptimize(t.nodal_states.data());
  }
  // Revolution-equivalent: one sweep of f over the Nt (p + 1) quadrature points.
  const double per_sweep = static_cast<double>(opt.elements) * (opt.order + 1);
  counters(state, static_cast<double>(t.function_evaluations) / per_sweep,
           static_cast<double>(t.function_evaluations), t.solution.iterations);
  if (!t.solution.converged) state.SkipWithError("time FEM did not converge");
}
BENCHMARK(BM_TimeFiniteElement)->Args({8, 5})->Args({16, 8})->Unit(benchmark::kMicrosecond);

}  // namespace
