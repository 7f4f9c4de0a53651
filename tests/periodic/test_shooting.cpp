// Periodic shooting (seed 000C Eqs 11–13) against closed forms and against itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "rotordyn/core/error.hpp"
#include "rotordyn/periodic/shooting.hpp"
#include "rotordyn/periodic/solvers.hpp"

namespace rotordyn::periodic {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Damped oscillator x'' + 2ζω x' + ω² x = F cos ψ + G sin 2ψ. Steady state by superposition of
// the frequency response H(n) = 1/(ω² − n² + 2iζωn) (Meirovitch, Elements of Vibration Analysis,
// §3.2): for the input c cos nψ + s sin nψ, X = (c − i s) H(n), x = Re(X e^{inψ}).
class Oscillator : public PeriodicSystem {
 public:
  double w = 1.3, z = 0.1, F = 0.7, G = -0.4;
  bool analytic = true;
  int state_dimension() const override { return 2; }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    xd(0) = x(1);
    xd(1) = F * std::cos(psi) + G * std::sin(2 * psi) - 2 * z * w * x(1) - w * w * x(0);
  }
  bool jacobian(double, const Eigen::Ref<const Eigen::VectorXd>&,
                Eigen::Ref<Eigen::MatrixXd> A) const override {
    if (!analytic) return false;
    A << 0.0, 1.0, -w * w, -2 * z * w;
    return true;
  }
  // [x, x'] of the exact steady state.
  Eigen::Vector2d exact(double psi) const {
    Eigen::Vector2d out = Eigen::Vector2d::Zero();
    auto add = [&](int n, double c, double s) {
      const double re = w * w - n * n, im = 2 * z * w * n, d = re * re + im * im;
      const double Xr = (c * re - s * im) / d, Xi = (-s * re - c * im) / d;
      out(0) += Xr * std::cos(n * psi) - Xi * std::sin(n * psi);
      out(1) += -n * (Xr * std::sin(n * psi) + Xi * std::cos(n * psi));
    };
    add(1, F, 0.0);
    add(2, 0.0, G);
    return out;
  }
};

// Forced Duffing oscillator x'' + 2ζ x' + x + ε x³ = F cos ψ (Nayfeh & Mook, Nonlinear
// Oscillations, ch. 4), with its analytic Jacobian.
class Duffing : public PeriodicSystem {
 public:
  double zeta = 0.1, eps = 1.0, F = 1.0;
  bool analytic = true;
  int state_dimension() const override { return 2; }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    xd(0) = x(1);
    xd(1) = F * std::cos(psi) - 2 * zeta * x(1) - x(0) - eps * x(0) * x(0) * x(0);
  }
  bool jacobian(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::MatrixXd> A) const override {
    if (!analytic) return false;
    A << 0.0, 1.0, -1.0 - 3 * eps * x(0) * x(0), -2 * zeta;
    return true;
  }
};

TEST(LinearShooting, OneStepGivesClosedFormPeriodicSolution) {
  // Seed 000C Eq 12: x0 = (I − Φ)⁻¹ x_f(2π) is exactly periodic for a linear system (V15 of the
  // seed notes). With RK4 the discrete map is linear, so the check revolution closes to
  // round-off; the state agrees with the closed form to the RK4 truncation error.
  for (MonodromyMethod method :
       {MonodromyMethod::kFiniteDifference, MonodromyMethod::kVariational}) {
    Oscillator o;
    ShootingOptions opt;
    opt.steps_per_period = 720;
    opt.monodromy = method;
    opt.tolerance = 1e-12;
    const ShootingResult r = solve_linear_periodic_shooting(o, opt);
    ASSERT_TRUE(r.solution.converged);
    EXPECT_LE(r.residual_history.back(), 1e-13);
    const Eigen::Vector2d x0 = o.exact(0.0);
    EXPECT_NEAR(r.initial_state(0), x0(0), 1e-9);
    EXPECT_NEAR(r.initial_state(1), x0(1), 1e-9);
    for (int j = 0; j < 720; j += 60)
      EXPECT_NEAR(r.solution.states(0, j), o.exact(r.solution.psi_rad[j])(0), 1e-9);
    EXPECT_EQ(r.revolutions, method == MonodromyMethod::kVariational ? 2 : 4);
  }
}

TEST(LinearShooting, NewtonShootingTakesExactlyOneStepOnLinearSystem) {
  // From x0 = 0 the first Newton step is Eq 12; with Φ from the variational equations the RK4
  // map is differentiated exactly, so the second residual is at round-off: iterations == 1.
  Oscillator o;
  ShootingOptions opt;
  opt.steps_per_period = 720;
  opt.tolerance = 1e-12;
  const ShootingResult r = solve_periodic_shooting(o, opt, Eigen::Vector2d::Zero());
  ASSERT_TRUE(r.solution.converged);
  EXPECT_EQ(r.solution.iterations, 1);
  ASSERT_EQ(r.residual_history.size(), 2u);
  EXPECT_GT(r.residual_history[0], 0.1);
  EXPECT_LE(r.residual_history[1], 1e-13);
  EXPECT_NEAR(r.initial_state(0), o.exact(0.0)(0), 1e-9);
  EXPECT_NEAR(r.initial_state(1), o.exact(0.0)(1), 1e-9);
}

TEST(LinearShooting, AdaptiveIntegratorReachesClosedForm) {
  // The adaptive map x0 → x(2π) is linear only to the integration tolerance, so one step lands
  // within about that tolerance of periodicity.
  Oscillator o;
  ShootingOptions opt;
  opt.integrator = ShootingIntegrator::kAdaptive;
  opt.adaptive.method = AdaptiveMethod::kBdf;
  opt.adaptive.relative_tolerance = 1e-12;
  opt.adaptive.absolute_tolerance = 1e-13;
  opt.adaptive.samples = 72;
  opt.tolerance = 1e-9;
  const ShootingResult r = solve_linear_periodic_shooting(o, opt);
  ASSERT_TRUE(r.solution.converged);
  for (int j = 0; j < 72; j += 6) {
    const Eigen::Vector2d ex = o.exact(r.solution.psi_rad[j]);
    EXPECT_NEAR(r.solution.states(0, j), ex(0), 1e-9);
    EXPECT_NEAR(r.solution.states(1, j), ex(1), 1e-9);
  }
}

TEST(NonlinearShooting, ConvergesQuadraticallyOnForcedDuffing) {
  // Newton on the initial conditions with the exact derivative of the RK4 map (variational
  // equations integrated by the same RK4 steps): e_{k+1} ≤ C e_k² (Dennis & Schnabel, Numerical
  // Methods for Unconstrained Optimization, Thm 5.2.1). The ratios must stay bounded while the
  // residual falls from O(1) to round-off.
  Duffing d;
  ShootingOptions opt;
  opt.steps_per_period = 720;
  opt.tolerance = 1e-13;
  const ShootingResult r = solve_periodic_shooting(d, opt, Eigen::Vector2d::Zero());
  ASSERT_TRUE(r.solution.converged);
  const auto& e = r.residual_history;
  ASSERT_GE(e.size(), 4u);  // at least three Newton steps from the zero start
  EXPECT_GT(e[0], 0.1);
  int quadratic_steps = 0;
  for (std::size_t k = 0; k + 1 < e.size(); ++k) {
    if (e[k + 1] < 1e-12) break;  // round-off floor reached
    const double ratio = e[k + 1] / (e[k] * e[k]);
    std::printf("  k = %zu  e_k = %.3e  e_k+1 = %.3e  e_k+1/e_k^2 = %.3f\n", k, e[k], e[k + 1],
                ratio);
    EXPECT_LT(ratio, 5.0) << "k = " << k << " e_k = " << e[k] << " e_k+1 = " << e[k + 1];
    ++quadratic_steps;
  }
  EXPECT_GE(quadratic_steps, 2);
  EXPECT_LE(r.solution.iterations, 8);
  // Last step super-linear: from ≥ 1e-5 to round-off.
  EXPECT_LE(e.back(), 1e-13);

  // The same discrete periodic orbit as RK4 marching with the same steps (solvers.hpp).
  TimeMarchingOptions mo;
  mo.steps_per_period = 720;
  mo.tolerance = 1e-13;
  const PeriodicSolution m = march_to_periodic(d, mo, Eigen::Vector2d::Zero());
  ASSERT_TRUE(m.converged);
  EXPECT_GT(m.iterations, 3 * r.revolutions);  // marching needs many more revolutions
  std::printf("  RK4 marching: %d revolutions; shooting: %d revolutions, %.0f rev.-equivalents\n",
              m.iterations, r.revolutions, r.revolution_equivalents);
  for (int j = 0; j < 720; j += 45) {
    EXPECT_NEAR(r.solution.states(0, j), m.states(0, j), 1e-11);
    EXPECT_NEAR(r.solution.states(1, j), m.states(1, j), 1e-11);
  }
}

TEST(NonlinearShooting, FiniteDifferenceAndFrozenMonodromyVariants) {
  Duffing d;
  d.analytic = false;  // variational equations with differenced ∂f/∂x
  ShootingOptions opt;
  opt.steps_per_period = 720;
  opt.tolerance = 1e-12;
  const ShootingResult var = solve_periodic_shooting(d, opt, Eigen::Vector2d::Zero());
  opt.monodromy = MonodromyMethod::kFiniteDifference;
  const ShootingResult fd = solve_periodic_shooting(d, opt, Eigen::Vector2d::Zero());
  opt.modified_newton = true;  // seed 000C Eq 13 with Φ of the first guess kept
  opt.max_iterations = 200;
  const ShootingResult frozen = solve_periodic_shooting(d, opt, Eigen::Vector2d::Zero());
  ASSERT_TRUE(var.solution.converged);
  ASSERT_TRUE(fd.solution.converged);
  ASSERT_TRUE(frozen.solution.converged);
  EXPECT_EQ(var.jacobian_evaluations, 0);
  // Forward differences: n + 1 revolutions per Newton iteration plus the last check.
  EXPECT_EQ(fd.revolutions, 3 * fd.solution.iterations + 1);
  // Frozen Φ converges only linearly: more iterations than Newton.
  EXPECT_GT(frozen.solution.iterations, fd.solution.iterations);
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(fd.initial_state(s), var.initial_state(s), 1e-10);
    EXPECT_NEAR(frozen.initial_state(s), var.initial_state(s), 1e-10);
  }
  // Φ(2π) of a damped system: det Φ = exp(∫ tr A dψ) = exp(−2ζ·2π) (Liouville's formula).
  EXPECT_NEAR(var.monodromy.determinant(), std::exp(-2 * d.zeta * kTwoPi), 1e-9);
}

TEST(NonlinearShooting, AdaptiveIntegratorAgreesWithRk4) {
  Duffing d;
  ShootingOptions rk;
  rk.steps_per_period = 2000;  // RK4 error ~1e-11 here
  rk.tolerance = 1e-12;
  const ShootingResult a = solve_periodic_shooting(d, rk, Eigen::Vector2d::Zero());
  for (AdaptiveMethod method :
       {AdaptiveMethod::kBdf, AdaptiveMethod::kAdams, AdaptiveMethod::kErk}) {
    ShootingOptions ad;
    ad.integrator = ShootingIntegrator::kAdaptive;
    ad.adaptive.method = method;
    ad.adaptive.relative_tolerance = 1e-12;
    ad.adaptive.absolute_tolerance = 1e-13;
    ad.adaptive.samples = 100;
    ad.tolerance = 1e-10;
    const ShootingResult b = solve_periodic_shooting(d, ad, Eigen::Vector2d::Zero());
    ASSERT_TRUE(b.solution.converged) << static_cast<int>(method);
    EXPECT_LE(b.solution.iterations, 10);
    for (int s = 0; s < 2; ++s)
      EXPECT_NEAR(b.initial_state(s), a.initial_state(s), 1e-8) << static_cast<int>(method);
  }
}

// Parallel shooting (seed 000C §C.4): oscillator with an unknown constant load p and the
// constraint mean(x) = target. Closed form: mean(x) = p/ω², so p = ω² target, and the harmonic
// part is the closed form of Oscillator.
class LoadedOscillator : public ConstrainedPeriodicSystem {
 public:
  Oscillator o;
  double target = 0.25;
  int state_dimension() const override { return 2; }
  int parameter_dimension() const override { return 1; }
  int output_dimension() const override { return 1; }
  void evaluate(double psi, const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::VectorXd& p,
                Eigen::Ref<Eigen::VectorXd> xd, Eigen::Ref<Eigen::VectorXd> y) const override {
    o.derivative(psi, x, xd);
    xd(1) += p(0);
    y(0) = x(0);
  }
  void constraints(const Eigen::VectorXd&, const Eigen::VectorXd& ybar,
                   Eigen::Ref<Eigen::VectorXd> c) const override {
    c(0) = ybar(0) - target;
  }
};

TEST(ParallelShooting, LoadedOscillatorMatchesClosedForm) {
  LoadedOscillator s;
  ShootingOptions opt;
  opt.steps_per_period = 720;
  opt.tolerance = 1e-12;
  const ParallelShootingResult r =
      solve_parallel_shooting(s, opt, Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(1));
  ASSERT_TRUE(r.solution.periodic.converged);
  EXPECT_LE(r.iterations, 2);  // linear problem: one Newton step (plus FD round-off)
  EXPECT_NEAR(r.solution.parameters(0), s.o.w * s.o.w * s.target, 1e-9);
  EXPECT_NEAR(r.solution.output_means(0), s.target, 1e-12);
  const Eigen::Vector2d ex = s.o.exact(0.0);
  EXPECT_NEAR(r.initial_state(0), ex(0) + s.target, 1e-9);
  EXPECT_NEAR(r.initial_state(1), ex(1), 1e-9);
  EXPECT_EQ(r.revolutions, 4 * r.iterations + 1);  // n + m + 1 per iteration, plus the check
}

// Nonlinear: Duffing with an unknown mean load p and the constraint mean(x) = target (the cubic
// couples the mean to the 1/rev response), against constrained harmonic balance of solvers.hpp
// (spectral, H = 20).
class LoadedDuffing : public ConstrainedPeriodicSystem {
 public:
  Duffing d;
  double target = 0.3;
  int state_dimension() const override { return 2; }
  int parameter_dimension() const override { return 1; }
  int output_dimension() const override { return 1; }
  void evaluate(double psi, const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::VectorXd& p,
                Eigen::Ref<Eigen::VectorXd> xd, Eigen::Ref<Eigen::VectorXd> y) const override {
    d.derivative(psi, x, xd);
    xd(1) += p(0);
    y(0) = x(0);
  }
  void constraints(const Eigen::VectorXd&, const Eigen::VectorXd& ybar,
                   Eigen::Ref<Eigen::VectorXd> c) const override {
    c(0) = ybar(0) - target;
  }
};

TEST(ParallelShooting, NonlinearAgreesWithConstrainedHarmonicBalance) {
  LoadedDuffing s;
  ShootingOptions opt;
  opt.steps_per_period = 2000;
  opt.tolerance = 1e-12;
  const ParallelShootingResult r =
      solve_parallel_shooting(s, opt, Eigen::Vector2d::Zero(), Eigen::VectorXd::Constant(1, 0.3));
  ASSERT_TRUE(r.solution.periodic.converged);
  HarmonicBalanceOptions hb;
  hb.harmonics = 20;
  hb.tolerance = 1e-12;
  HarmonicBalanceCache cache;
  // Harmonic balance diverges from the zero start here; it is seeded with the shooting solution
  // (its own residual decides convergence, so the comparison stays independent).
  const ConstrainedSolution h = solve_constrained_harmonic_balance(
      s, hb, r.solution.periodic.series, r.solution.parameters, cache);
  ASSERT_TRUE(h.periodic.converged) << h.periodic.residual_norm << " " << h.periodic.iterations;
  EXPECT_NEAR(r.solution.parameters(0), h.parameters(0), 1e-8);
  const Eigen::VectorXd x0 = h.periodic.series.value(0.0);
  EXPECT_NEAR(r.initial_state(0), x0(0), 1e-8);
  EXPECT_NEAR(r.initial_state(1), x0(1), 1e-8);
  EXPECT_NEAR(r.solution.output_means(0), s.target, 1e-11);
}

// Mean-square constraint mean(x²) = target (Duffing with an unknown mean load p). From x = 0 the
// constraint row of the Jacobian vanishes (∂ȳ/∂[x0; p] = 0 when x ≡ 0) and Newton fails, so the
// start is x0 = (1.5, 0), p = 0. Checked against constrained harmonic balance seeded with the
// result.
class MeanSquareDuffing : public ConstrainedPeriodicSystem {
 public:
  Duffing d;
  double target = 0.6;
  int state_dimension() const override { return 2; }
  int parameter_dimension() const override { return 1; }
  int output_dimension() const override { return 1; }
  void evaluate(double psi, const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::VectorXd& p,
                Eigen::Ref<Eigen::VectorXd> xd, Eigen::Ref<Eigen::VectorXd> y) const override {
    d.derivative(psi, x, xd);
    xd(1) += p(0);
    y(0) = x(0) * x(0);
  }
  void constraints(const Eigen::VectorXd&, const Eigen::VectorXd& ybar,
                   Eigen::Ref<Eigen::VectorXd> c) const override {
    c(0) = ybar(0) - target;
  }
};

TEST(ParallelShooting, MeanSquareConstraintAgreesWithHarmonicBalance) {
  MeanSquareDuffing s;
  ShootingOptions opt;
  opt.steps_per_period = 2048;
  opt.tolerance = 1e-12;
  const ParallelShootingResult r =
      solve_parallel_shooting(s, opt, Eigen::Vector2d(1.5, 0.0), Eigen::VectorXd::Zero(1));
  ASSERT_TRUE(r.solution.periodic.converged);
  EXPECT_LE(r.iterations, 10);
  EXPECT_NEAR(r.solution.output_means(0), s.target, 1e-11);
  // Newton on [x0; p]: the last steps are quadratic (1.5e-8 → round-off when written).
  ASSERT_GE(r.residual_history.size(), 3u);
  const std::size_t K = r.residual_history.size();
  EXPECT_LT(r.residual_history[K - 1], 1e-3 * r.residual_history[K - 2]);
  HarmonicBalanceOptions hb;
  hb.harmonics = 20;
  hb.tolerance = 1e-12;
  HarmonicBalanceCache cache;
  const ConstrainedSolution h = solve_constrained_harmonic_balance(
      s, hb, r.solution.periodic.series, r.solution.parameters, cache);
  ASSERT_TRUE(h.periodic.converged);
  EXPECT_NEAR(r.solution.parameters(0), h.parameters(0), 1e-8);
  const Eigen::VectorXd x0 = h.periodic.series.value(0.0);
  EXPECT_NEAR(r.initial_state(0), x0(0), 1e-8);
  EXPECT_NEAR(r.initial_state(1), x0(1), 1e-8);
}

TEST(Shooting, RejectsBadInput) {
  Oscillator o;
  ShootingOptions opt;
  EXPECT_THROW(solve_periodic_shooting(o, opt, Eigen::VectorXd::Zero(3)), InputError);
  opt.steps_per_period = 0;
  EXPECT_THROW(solve_periodic_shooting(o, opt, Eigen::Vector2d::Zero()), InputError);
  LoadedOscillator s;
  ShootingOptions ok;
  EXPECT_THROW(solve_parallel_shooting(s, ok, Eigen::Vector2d::Zero(), Eigen::VectorXd()),
               InputError);
}

TEST(Shooting, ReportsNonConvergenceWithoutThrowing) {
  Duffing d;
  ShootingOptions opt;
  opt.max_iterations = 1;
  opt.tolerance = 1e-14;
  const ShootingResult r = solve_periodic_shooting(d, opt, Eigen::Vector2d::Zero());
  EXPECT_FALSE(r.solution.converged);
  EXPECT_EQ(r.solution.iterations, 1);
  EXPECT_EQ(r.residual_history.size(), 2u);
}

}  // namespace
}  // namespace rotordyn::periodic
