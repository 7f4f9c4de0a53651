// All periodic solvers on the same nonlinear problems (issue 5, "All five periodic solvers agree
// on the same nonlinear rotor problem to 1e-8"): harmonic balance (solvers.hpp, the spectral
// reference), RK4 marching, adaptive (CVODE) marching, shooting (RK4 and adaptive) and finite
// elements in time agree to 1e-8 in max-norm on x(0) and on the first harmonics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "rotordyn/periodic/adaptive.hpp"
#include "rotordyn/periodic/shooting.hpp"
#include "rotordyn/periodic/solvers.hpp"
#include "rotordyn/periodic/time_fem.hpp"

namespace rotordyn::periodic {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Forced Duffing oscillator x'' + 2ζ x' + x + ε x³ = F cos ψ (Nayfeh & Mook, Nonlinear
// Oscillations, ch. 4); single-valued response at these parameters.
class Duffing : public PeriodicSystem {
 public:
  double zeta = 0.1, eps = 1.0, F = 1.0;
  int state_dimension() const override { return 2; }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    xd(0) = x(1);
    xd(1) = F * std::cos(psi) - 2 * zeta * x(1) - x(0) - eps * x(0) * x(0) * x(0);
  }
  bool jacobian(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::MatrixXd> A) const override {
    A << 0.0, 1.0, -1.0 - 3 * eps * x(0) * x(0), -2 * zeta;
    return true;
  }
};

// Three rigid flapping blades in forward flight, hinge at the centre, uniform pitch θ, no
// inflow: per blade k at ψ_k = ψ + 2π(k−1)/3 (Johnson, Helicopter Theory, 1980, ch. 5: flap
// motion in forward flight, no root cutout or tip loss, linear lift, uniform chord; with M_β' = 1/8
// + μ sin ψ/6, M_β = μ cos ψ/6 + μ² sin 2ψ/8, M_θ = 1/8 + μ sin ψ/3 + μ² sin² ψ/4):
//   β'' + γ M_β' (β' + c3 β'³) + (ν_k² + γ M_β) β + ε β³ + κ (β − β̄) = γ M_θ θ,
// with dissimilar ν_k, a cubic root spring ε, a smooth cubic aerodynamic damping c3 (a smooth
// stand-in for quadratic damping, which is not differentiable at β' = 0) and a weak coupling κ
// through the mean flap β̄. Six states [β1, β1', β2, β2', β3, β3'].
class ThreeBladeFlap : public PeriodicSystem {
 public:
  double gamma = 6.0, mu = 0.3, theta_rad = 0.15, eps = 20.0, c3 = 5.0, kappa = 0.1;
  double nu[3] = {1.05, 1.10, 1.15};
  int state_dimension() const override { return 6; }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    const double mean = (x(0) + x(2) + x(4)) / 3.0;
    for (int k = 0; k < 3; ++k) {
      const double pk = psi + kTwoPi * k / 3.0, s = std::sin(pk), c = std::cos(pk);
      const double Mbd = 0.125 + mu * s / 6.0, Mb = mu * c / 6.0 + mu * mu * std::sin(2 * pk) / 8.0;
      const double Mt = 0.125 + mu * s / 3.0 + mu * mu * s * s / 4.0;
      const double b = x(2 * k), bd = x(2 * k + 1);
      xd(2 * k) = bd;
      xd(2 * k + 1) = gamma * Mt * theta_rad - gamma * Mbd * (bd + c3 * bd * bd * bd) -
                      (nu[k] * nu[k] + gamma * Mb) * b - eps * b * b * b - kappa * (b - mean);
    }
  }
};

struct Reference {
  Eigen::VectorXd x0;
  Eigen::MatrixXd first;  // n × 3: c0, c1, s1
};

Reference from_series(const FourierSeries& s) {
  return {s.value(0.0), s.coefficients.leftCols(3)};
}

void expect_agree(const Reference& ref, const Eigen::VectorXd& x0, const FourierSeries& series,
                  const std::string& who, double tol = 1e-8) {
  const double e0 = (x0 - ref.x0).cwiseAbs().maxCoeff();
  const double e1 = (series.coefficients.leftCols(3) - ref.first).cwiseAbs().maxCoeff();
  EXPECT_LE(e0, tol) << who << ": state at psi = 0";
  EXPECT_LE(e1, tol) << who << ": mean and first harmonic";
  std::printf("  %-28s |dx(0)| = %.2e  |d harmonics 0-1| = %.2e\n", who.c_str(), e0, e1);
}

void all_solvers_agree(const PeriodicSystem& sys) {
  const int n = sys.state_dimension();
  HarmonicBalanceOptions hb;
  hb.harmonics = 24;
  hb.tolerance = 1e-13;
  const PeriodicSolution h = solve_harmonic_balance(sys, hb, {});
  ASSERT_TRUE(h.converged);
  const Reference ref = from_series(h.series);

  TimeMarchingOptions rk;
  rk.steps_per_period = 2048;
  rk.tolerance = 1e-13;
  const PeriodicSolution m = march_to_periodic(sys, rk, Eigen::VectorXd::Zero(n));
  ASSERT_TRUE(m.converged);
  expect_agree(ref, m.states.col(0), m.series, "RK4 marching");

  AdaptiveOptions ad;
  ad.relative_tolerance = 1e-12;
  ad.absolute_tolerance = 1e-13;
  ad.tolerance = 1e-11;
  ad.samples = 128;
  const PeriodicSolution a = march_to_periodic_adaptive(sys, ad, Eigen::VectorXd::Zero(n));
  ASSERT_TRUE(a.converged);
  expect_agree(ref, a.states.col(0), a.series, "CVODE BDF marching");

  ShootingOptions sh;
  sh.steps_per_period = 2048;
  sh.tolerance = 1e-13;
  const ShootingResult s1 = solve_periodic_shooting(sys, sh, Eigen::VectorXd::Zero(n));
  ASSERT_TRUE(s1.solution.converged);
  expect_agree(ref, s1.initial_state, s1.solution.series, "shooting RK4 variational");

  ShootingOptions sa;
  sa.integrator = ShootingIntegrator::kAdaptive;
  sa.adaptive.method = AdaptiveMethod::kErk;
  sa.adaptive.relative_tolerance = 1e-12;
  sa.adaptive.absolute_tolerance = 1e-13;
  sa.adaptive.samples = 128;
  sa.monodromy = MonodromyMethod::kFiniteDifference;
  sa.tolerance = 1e-11;
  const ShootingResult s2 = solve_periodic_shooting(sys, sa, Eigen::VectorXd::Zero(n));
  ASSERT_TRUE(s2.solution.converged);
  expect_agree(ref, s2.initial_state, s2.solution.series, "shooting ERK finite-diff");

  TimeFiniteElementOptions fe;
  fe.elements = 16;
  fe.order = 8;
  fe.tolerance = 1e-12;
  const TimeFiniteElementSolution t = solve_time_finite_element(sys, fe, {});
  ASSERT_TRUE(t.solution.converged);
  expect_agree(ref, t.nodal_states.col(0), t.solution.series, "time FEM 16 x 8");
}

TEST(SolverAgreement, ForcedDuffing) {
  Duffing d;
  all_solvers_agree(d);
}

TEST(SolverAgreement, ThreeBladeNonlinearFlap) {
  ThreeBladeFlap b;
  all_solvers_agree(b);
}

TEST(SolverAgreement, TimeFemSeedDefaultsOnDuffingNearReference) {
  // Seed 002 discretisation (8 elements, 5th order) is coarser: about 5e-8 here (measured), so a
  // 1e-7 bound; 16 elements of 5th order are 1000× closer (nodal order 2p = 10).
  Duffing d;
  HarmonicBalanceOptions hb;
  hb.harmonics = 24;
  const PeriodicSolution h = solve_harmonic_balance(d, hb, {});
  ASSERT_TRUE(h.converged);
  TimeFiniteElementOptions fe;
  const TimeFiniteElementSolution t8 = solve_time_finite_element(d, fe, {});
  fe.elements = 16;
  const TimeFiniteElementSolution t16 = solve_time_finite_element(d, fe, {});
  const double e8 = (t8.nodal_states.col(0) - h.series.value(0.0)).cwiseAbs().maxCoeff();
  const double e16 = (t16.nodal_states.col(0) - h.series.value(0.0)).cwiseAbs().maxCoeff();
  EXPECT_LT(e8, 1e-7);
  EXPECT_GT(e8 / e16, 300.0);
}

}  // namespace
}  // namespace rotordyn::periodic
