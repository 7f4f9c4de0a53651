// Adaptive (SUNDIALS) marching against RK4 marching and the closed form, and the failure policy.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "rotordyn/core/error.hpp"
#include "rotordyn/periodic/adaptive.hpp"
#include "rotordyn/periodic/solvers.hpp"

namespace rotordyn::periodic {
namespace {

// Damped oscillator x'' + 2ζω x' + ω² x = F cos ψ + G sin 2ψ; closed-form steady state from the
// frequency response H(n) = 1/(ω² − n² + 2iζωn) (Meirovitch, Elements of Vibration Analysis §3.2).
class Oscillator : public PeriodicSystem {
 public:
  double w = 1.3, z = 0.1, F = 0.7, G = -0.4;
  bool analytic = true;
  mutable long jacobian_calls = 0;
  int state_dimension() const override { return 2; }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    xd(0) = x(1);
    xd(1) = F * std::cos(psi) + G * std::sin(2 * psi) - 2 * z * w * x(1) - w * w * x(0);
  }
  bool jacobian(double, const Eigen::Ref<const Eigen::VectorXd>&,
                Eigen::Ref<Eigen::MatrixXd> A) const override {
    if (!analytic) return false;
    ++jacobian_calls;
    A << 0.0, 1.0, -w * w, -2 * z * w;
    return true;
  }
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

TEST(AdaptiveMarching, CvodeRk4AndClosedFormAgreeOnLinearOscillator) {
  Oscillator o;
  TimeMarchingOptions rk;
  rk.steps_per_period = 720;
  rk.tolerance = 1e-10;
  const PeriodicSolution r = march_to_periodic(o, rk, Eigen::Vector2d::Zero());
  ASSERT_TRUE(r.converged);
  for (AdaptiveMethod method :
       {AdaptiveMethod::kBdf, AdaptiveMethod::kAdams, AdaptiveMethod::kErk}) {
    AdaptiveOptions opt;
    opt.method = method;
    opt.relative_tolerance = 1e-12;
    opt.absolute_tolerance = 1e-13;
    opt.samples = 720;      // same azimuths as the RK4 steps
    opt.tolerance = 1e-10;  // 100 rtol: above the integration noise (AdaptiveOptions::tolerance)
    AdaptiveStatistics stats;
    const PeriodicSolution a = march_to_periodic_adaptive(o, opt, Eigen::Vector2d::Zero(), &stats);
    ASSERT_TRUE(a.converged) << static_cast<int>(method);
    EXPECT_LE(a.residual_norm, 1e-10);
    // Transient decays as e^{−ζω ψ}: about ln(1e10)/(2π ζω) ≈ 28 revolutions; both marchers
    // use the same criterion, so they stop within a revolution or two of each other.
    EXPECT_NEAR(a.iterations, r.iterations, 2);
    EXPECT_GT(stats.steps, 0);
    for (int j = 0; j < 720; j += 30) {
      const Eigen::Vector2d ex = o.exact(a.psi_rad[j]);
      EXPECT_NEAR(a.states(0, j), ex(0), 2e-9) << static_cast<int>(method) << " j = " << j;
      EXPECT_NEAR(a.states(1, j), ex(1), 2e-9) << static_cast<int>(method) << " j = " << j;
      EXPECT_NEAR(a.states(0, j), r.states(0, j), 3e-9);
    }
    // First harmonic: x1c, x1s of the closed form (frequency response at n = 1).
    const double re = o.w * o.w - 1, im = 2 * o.z * o.w, d = re * re + im * im;
    EXPECT_NEAR(a.series.coefficients(0, 1), o.F * re / d, 2e-9);
    EXPECT_NEAR(a.series.coefficients(0, 2), o.F * im / d, 2e-9);
  }
}

TEST(AdaptiveMarching, BdfUsesTheAnalyticJacobianWhenGiven) {
  Oscillator with;
  Oscillator without;
  without.analytic = false;
  AdaptiveOptions opt;
  opt.samples = 36;
  AdaptiveStatistics s1, s2;
  const PeriodicSolution a = march_to_periodic_adaptive(with, opt, Eigen::Vector2d::Zero(), &s1);
  const PeriodicSolution b = march_to_periodic_adaptive(without, opt, Eigen::Vector2d::Zero(), &s2);
  ASSERT_TRUE(a.converged);
  ASSERT_TRUE(b.converged);
  EXPECT_GT(with.jacobian_calls, 1);
  EXPECT_GT(s1.jacobian_evaluations, 0);
  EXPECT_EQ(without.jacobian_calls, 0);
  EXPECT_GT(s2.jacobian_evaluations, 0);  // CVODE's difference-quotient Jacobian instead
  for (int j = 0; j < 36; ++j) EXPECT_NEAR(a.states(0, j), b.states(0, j), 1e-8);
}

TEST(AdaptiveIntegrator, DenseOutputMatchesExactTransient) {
  // x' = −x + cos ψ from x(0) = 1: x = (cos ψ + sin ψ)/2 + e^{−ψ}/2 (variation of constants).
  struct Relaxation : PeriodicSystem {
    int state_dimension() const override { return 1; }
    void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                    Eigen::Ref<Eigen::VectorXd> xd) const override {
      xd(0) = -x(0) + std::cos(psi);
    }
  } sys;
  for (AdaptiveMethod method :
       {AdaptiveMethod::kBdf, AdaptiveMethod::kAdams, AdaptiveMethod::kErk}) {
    AdaptiveOptions opt;
    opt.method = method;
    opt.relative_tolerance = 1e-11;
    opt.absolute_tolerance = 1e-13;
    const Eigen::MatrixXd x = integrate_adaptive(sys, opt, Eigen::VectorXd::Ones(1), 0.0, 6.0, 24);
    ASSERT_EQ(x.cols(), 25);
    for (int j = 0; j <= 24; ++j) {
      const double t = 6.0 * j / 24;
      EXPECT_NEAR(x(0, j), 0.5 * (std::cos(t) + std::sin(t)) + 0.5 * std::exp(-t), 1e-9)
          << static_cast<int>(method) << " t = " << t;
    }
  }
}

TEST(AdaptiveIntegrator, FailuresThrowConvergenceErrorAndSystemErrorsPropagate) {
  // x' = x² from x(0) = 1 blows up at ψ = 1 (x = 1/(1 − ψ)): CVODE cannot pass it.
  struct BlowUp : PeriodicSystem {
    int state_dimension() const override { return 1; }
    void derivative(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                    Eigen::Ref<Eigen::VectorXd> xd) const override {
      xd(0) = x(0) * x(0);
    }
  } blow;
  for (AdaptiveMethod method : {AdaptiveMethod::kBdf, AdaptiveMethod::kErk}) {
    AdaptiveOptions opt;
    opt.method = method;
    opt.max_internal_steps = 2000;
    EXPECT_THROW(integrate_adaptive(blow, opt, Eigen::VectorXd::Ones(1), 0.0, 2.0, 4),
                 ConvergenceError);
  }
  // Too much work: 5 internal steps allowed between outputs.
  Oscillator o;
  AdaptiveOptions tight;
  tight.max_internal_steps = 5;
  tight.samples = 2;
  EXPECT_THROW(march_to_periodic_adaptive(o, tight, Eigen::Vector2d::Zero()), ConvergenceError);
  // An exception from the system crosses SUNDIALS intact.
  struct Throws : PeriodicSystem {
    int state_dimension() const override { return 1; }
    void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>&,
                    Eigen::Ref<Eigen::VectorXd> xd) const override {
      if (psi > 0.5) throw std::domain_error("outside the model");
      xd(0) = 1.0;
    }
  } thrower;
  EXPECT_THROW(
      integrate_adaptive(thrower, AdaptiveOptions{}, Eigen::VectorXd::Zero(1), 0.0, 1.0, 2),
      std::domain_error);
}

TEST(AdaptiveMarching, NonPeriodicAfterMaxPeriodsIsReportedNotThrown) {
  Oscillator o;
  AdaptiveOptions opt;
  opt.max_periods = 2;
  opt.samples = 36;
  const PeriodicSolution a = march_to_periodic_adaptive(o, opt, Eigen::Vector2d::Zero());
  EXPECT_FALSE(a.converged);
  EXPECT_EQ(a.iterations, 2);
  EXPECT_GT(a.residual_norm, 1e-3);
}

TEST(AdaptiveMarching, RejectsBadInput) {
  Oscillator o;
  AdaptiveOptions opt;
  opt.samples = 0;
  EXPECT_THROW(march_to_periodic_adaptive(o, opt, Eigen::Vector2d::Zero()), InputError);
  AdaptiveOptions neg;
  neg.relative_tolerance = -1.0;
  EXPECT_THROW(march_to_periodic_adaptive(o, neg, Eigen::Vector2d::Zero()), InputError);
  EXPECT_THROW(march_to_periodic_adaptive(o, AdaptiveOptions{}, Eigen::VectorXd::Zero(3)),
               InputError);
  AdaptiveOptions erk;
  erk.method = AdaptiveMethod::kErk;
  erk.erk_order = 11;
  EXPECT_THROW(march_to_periodic_adaptive(o, erk, Eigen::Vector2d::Zero()), InputError);
}

}  // namespace
}  // namespace rotordyn::periodic
