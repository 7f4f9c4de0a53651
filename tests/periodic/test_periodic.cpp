// Generic periodic solvers against closed-form periodic solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "rotordyn/core/error.hpp"
#include "rotordyn/periodic/solvers.hpp"

namespace rotordyn::periodic {
namespace {

// Damped oscillator x'' + 2ζω x' + ω² x = F cos ψ + G sin 2ψ: steady state by superposition of
// the frequency response H(n) = 1/(ω² − n² + 2iζωn) (any vibration textbook, e.g. Meirovitch,
// Elements of Vibration Analysis §3.2).
class Oscillator : public PeriodicSystem {
 public:
  double w = 1.3, z = 0.1, F = 0.7, G = -0.4;
  int state_dimension() const override { return 2; }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    xd(0) = x(1);
    xd(1) = F * std::cos(psi) + G * std::sin(2 * psi) - 2 * z * w * x(1) - w * w * x(0);
  }
  // x(ψ) exact
  double exact(double psi) const {
    auto resp = [&](int n, double c, double s) {  // input c cos nψ + s sin nψ
      const double re = w * w - n * n, im = 2 * z * w * n, d = re * re + im * im;
      // X = (c − i s)·(re − i im)/d ; x = Re(X e^{inψ})
      const double Xr = (c * re - s * im) / d, Xi = (-s * re - c * im) / d;
      return Xr * std::cos(n * psi) - Xi * std::sin(n * psi);
    };
    return resp(1, F, 0.0) + resp(2, 0.0, G);
  }
};

TEST(HarmonicBalance, LinearOscillatorExactWithTwoHarmonics) {
  Oscillator o;
  HarmonicBalanceOptions opt;
  opt.harmonics = 2;
  opt.samples = 5;  // collocation
  const PeriodicSolution s = solve_harmonic_balance(o, opt, {});
  ASSERT_TRUE(s.converged);
  for (double psi : {0.0, 0.7, 2.0, 4.5}) EXPECT_NEAR(s.series.value(psi)(0), o.exact(psi), 1e-12);
  EXPECT_LE(s.iterations, 2);  // linear problem: one Newton step
}

TEST(TimeMarching, LinearOscillatorConvergesToPeriodicSolution) {
  Oscillator o;
  TimeMarchingOptions opt;
  opt.steps_per_period = 720;
  opt.tolerance = 1e-12;
  const PeriodicSolution s = march_to_periodic(o, opt, Eigen::Vector2d(0.0, 0.0));
  ASSERT_TRUE(s.converged);
  EXPECT_GT(s.iterations, 5);
  for (int j = 0; j < 720; j += 90) EXPECT_NEAR(s.states(0, j), o.exact(s.psi_rad[j]), 1e-9);
}

// Nonlinear, parametrically excited (Duffing–Mathieu) system: no closed form, so harmonic
// balance (Galerkin, dealiased) and RK4 marching are compared with each other.
class DuffingMathieu : public PeriodicSystem {
 public:
  int state_dimension() const override { return 2; }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    xd(0) = x(1);
    xd(1) = std::cos(psi) - 0.3 * x(1) - (1.5 + 0.4 * std::cos(2 * psi)) * x(0) -
            0.5 * x(0) * x(0) * x(0);
  }
};

TEST(HarmonicBalance, AgreesWithTimeMarchingOnNonlinearPeriodicSystem) {
  DuffingMathieu d;
  HarmonicBalanceOptions h;
  h.harmonics = 15;
  h.tolerance = 1e-13;
  const PeriodicSolution a = solve_harmonic_balance(d, h, {});
  TimeMarchingOptions t;
  t.steps_per_period = 1440;
  t.tolerance = 1e-13;
  const PeriodicSolution b = march_to_periodic(d, t, Eigen::Vector2d::Zero());
  ASSERT_TRUE(a.converged);
  ASSERT_TRUE(b.converged);
  for (int j = 0; j < 1440; j += 60) {
    const Eigen::VectorXd xa = a.series.value(b.psi_rad[static_cast<std::size_t>(j)]);
    EXPECT_NEAR(xa(0), b.states(0, j), 1e-9);
    EXPECT_NEAR(xa(1), b.states(1, j), 1e-9);
  }
  // Modified Newton (Jacobian reuse) reaches the same solution.
  HarmonicBalanceCache cache;
  h.jacobian_reuse_ratio = 0.5;
  const PeriodicSolution c = solve_harmonic_balance(d, h, {}, cache);
  ASSERT_TRUE(c.converged);
  EXPECT_NEAR((c.series.coefficients - a.series.coefficients).cwiseAbs().maxCoeff(), 0.0, 1e-11);
}

// Broyden updates between fresh Jacobians (Kelley 1995, Algorithm brsol): from a cold start
// with the Jacobian of the zero iterate kept as long as the residual contracts at all
// (reuse ratio 0.99), the iteration must reach the full-Newton solution, in fewer iterations
// than the same modified Newton without updates (superlinear against linear convergence) and
// with no more Jacobians.
TEST(HarmonicBalance, BroydenUpdatesAccelerateModifiedNewton) {
  DuffingMathieu d;
  HarmonicBalanceOptions full;
  full.harmonics = 12;
  full.tolerance = 1e-12;
  full.max_iterations = 200;
  const PeriodicSolution ref = solve_harmonic_balance(d, full, {});
  ASSERT_TRUE(ref.converged);
  HarmonicBalanceOptions modified = full;
  modified.jacobian_reuse_ratio = 0.99;
  HarmonicBalanceOptions broyden = modified;
  broyden.broyden_updates = true;
  HarmonicBalanceCache c_mod, c_bro;
  const PeriodicSolution a = solve_harmonic_balance(d, modified, {}, c_mod);
  const PeriodicSolution b = solve_harmonic_balance(d, broyden, {}, c_bro);
  ASSERT_TRUE(a.converged);
  ASSERT_TRUE(b.converged);
  EXPECT_LT((b.series.coefficients - ref.series.coefficients).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_LT(b.iterations, a.iterations);
  EXPECT_LE(c_bro.jacobian_evaluations, c_mod.jacobian_evaluations);
  // The residual history is recorded: one entry before the first iteration and one after each.
  ASSERT_EQ(b.residual_history.size(), static_cast<std::size_t>(b.iterations) + 1);
  EXPECT_LE(b.residual_history.back(), full.tolerance);
  std::printf(
      "  Duffing-Mathieu H=12: modified Newton %d its / %d Jacobians, Broyden %d its / %d\n",
      a.iterations, c_mod.jacobian_evaluations, b.iterations, c_bro.jacobian_evaluations);
}

// A sequence of nearby solves sharing one cache (as the rotor's trim evaluations do): the
// Jacobian refreshed at the converged solution (refresh_jacobian_at_solution) and the cached
// synthesis/projection matrices give the same solutions as independent full-Newton solves, and
// the refreshed Jacobian makes the next nearby solve converge in no more iterations than the
// Jacobian of the first iterate; a change of H rebuilds the cached basis.
class ForcedDuffingMathieu : public PeriodicSystem {
 public:
  double force = 1.0;
  int state_dimension() const override { return 2; }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    xd(0) = x(1);
    xd(1) = force * std::cos(psi) - 0.3 * x(1) - (1.5 + 0.4 * std::cos(2 * psi)) * x(0) -
            0.5 * x(0) * x(0) * x(0);
  }
};

TEST(HarmonicBalance, CachedJacobianSequenceMatchesIndependentSolves) {
  ForcedDuffingMathieu d;
  HarmonicBalanceOptions full;
  full.harmonics = 12;
  full.tolerance = 1e-12;
  HarmonicBalanceOptions reuse = full;
  reuse.jacobian_reuse_ratio = 0.25;
  HarmonicBalanceOptions refresh = reuse;
  refresh.refresh_jacobian_at_solution = true;
  HarmonicBalanceCache c_reuse, c_refresh;
  PeriodicSolution w_reuse = solve_harmonic_balance(d, reuse, {}, c_reuse);
  PeriodicSolution w_refresh = solve_harmonic_balance(d, refresh, {}, c_refresh);
  ASSERT_TRUE(w_reuse.converged);
  ASSERT_TRUE(w_refresh.converged);
  int its_reuse = 0, its_refresh = 0;
  for (int k = 1; k <= 5; ++k) {
    d.force = 1.0 + 0.01 * k;
    const PeriodicSolution ref = solve_harmonic_balance(d, full, {});
    w_reuse = solve_harmonic_balance(d, reuse, w_reuse.series, c_reuse);
    w_refresh = solve_harmonic_balance(d, refresh, w_refresh.series, c_refresh);
    ASSERT_TRUE(ref.converged && w_reuse.converged && w_refresh.converged);
    EXPECT_LT((w_refresh.series.coefficients - ref.series.coefficients).cwiseAbs().maxCoeff(),
              1e-11);
    EXPECT_LT((w_reuse.series.coefficients - ref.series.coefficients).cwiseAbs().maxCoeff(), 1e-11);
    its_reuse += w_reuse.iterations;
    its_refresh += w_refresh.iterations;
  }
  EXPECT_LE(its_refresh, its_reuse);
  // Change of H with the same cache: basis and Jacobian rebuilt.
  HarmonicBalanceOptions h8 = refresh;
  h8.harmonics = 8;
  const PeriodicSolution a = solve_harmonic_balance(d, h8, w_refresh.series, c_refresh);
  HarmonicBalanceOptions h8full = full;
  h8full.harmonics = 8;
  const PeriodicSolution b = solve_harmonic_balance(d, h8full, {});
  ASSERT_TRUE(a.converged && b.converged);
  EXPECT_LT((a.series.coefficients - b.series.coefficients).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(FourierSeries, SamplesRoundTrip) {
  Eigen::MatrixXd smp(1, 16);
  for (int j = 0; j < 16; ++j) {
    const double p = 2 * std::numbers::pi * j / 16;
    smp(0, j) = 0.3 + 1.5 * std::cos(p) - 0.25 * std::sin(3 * p);
  }
  const FourierSeries f = fourier_from_samples(smp, 4);
  EXPECT_NEAR(f.coefficients(0, 0), 0.3, 1e-14);
  EXPECT_NEAR(f.coefficients(0, 1), 1.5, 1e-14);
  EXPECT_NEAR(f.coefficients(0, 6), -0.25, 1e-14);
  EXPECT_NEAR(f.derivative(0.0)(0), -0.75, 1e-13);  // d/dψ at 0: −3·0.25
  EXPECT_THROW(fourier_from_samples(smp, 8), InputError);
}

}  // namespace
}  // namespace rotordyn::periodic
