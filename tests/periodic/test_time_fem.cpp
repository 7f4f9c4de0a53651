// Finite element in time (seed 002 §II.3) against the closed form of a forced damped oscillator.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotordyn/core/error.hpp"
#include "rotordyn/periodic/solvers.hpp"
#include "rotordyn/periodic/time_fem.hpp"

namespace rotordyn::periodic {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// x'' + 2ζω x' + ω² x = F cos ψ + G sin 2ψ; exact steady state from the frequency response
// H(n) = 1/(ω² − n² + 2iζωn) (Meirovitch, Elements of Vibration Analysis §3.2).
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

struct Errors {
  double node = 0;  // at ψ = 0 (an element end node)
  double max = 0;   // max over 4 Nt p samples (element interiors included)
};

Errors errors(const Oscillator& o, int Nt, int p) {
  TimeFiniteElementOptions opt;
  opt.elements = Nt;
  opt.order = p;
  const TimeFiniteElementSolution s = solve_time_finite_element(o, opt, {});
  EXPECT_TRUE(s.solution.converged);
  Errors e;
  e.node = (s.nodal_states.col(0) - o.exact(0.0)).cwiseAbs().maxCoeff();
  for (std::size_t j = 0; j < s.solution.psi_rad.size(); ++j)
    e.max = std::max(e.max, (s.solution.states.col(static_cast<Eigen::Index>(j)) -
                             o.exact(s.solution.psi_rad[j]))
                                .cwiseAbs()
                                .maxCoeff());
  return e;
}

TEST(TimeFiniteElement, ConvergenceOrderInNumberOfElements) {
  // Continuous Galerkin with test functions of degree p − 1 (Hulme, Math. Comp. 26 (1972)
  // 415–426; Estep & French, Math. Comp. 63 (1994)): error O(h^{p+1}) over the element and
  // O(h^{2p}) at the element end nodes (superconvergence). Observed orders between Nt = 8 and 16.
  Oscillator o;
  for (int p : {2, 3, 4}) {
    const Errors a = errors(o, 8, p), b = errors(o, 16, p);
    const double node_order = std::log2(a.node / b.node);
    const double max_order = std::log2(a.max / b.max);
    EXPECT_NEAR(node_order, 2.0 * p, 0.35) << "p = " << p;
    EXPECT_NEAR(max_order, p + 1.0, 0.35) << "p = " << p;
  }
}

TEST(TimeFiniteElement, ConvergenceInOrderAtFixedElements) {
  // p-refinement at Nt = 4: the error falls by at least 10× per order and is at round-off by p = 9.
  Oscillator o;
  double previous = errors(o, 4, 2).node;
  for (int p = 3; p <= 9; ++p) {
    const double e = errors(o, 4, p).node;
    if (previous > 1e-13) {
      EXPECT_LT(e, 0.1 * previous) << "p = " << p;
    }
    previous = e;
  }
  EXPECT_LT(previous, 1e-13);
}

TEST(TimeFiniteElement, SeedDefaultsOnLinearOscillator) {
  // Seed 002 (line 173 and Appendix B): 8 elements of 5th order. Linear problem with the analytic
  // Jacobian: one Newton step.
  Oscillator o;
  TimeFiniteElementOptions opt;
  ASSERT_EQ(opt.elements, 8);
  ASSERT_EQ(opt.order, 5);
  opt.harmonics = 2;
  const TimeFiniteElementSolution s = solve_time_finite_element(o, opt, {});
  ASSERT_TRUE(s.solution.converged);
  EXPECT_EQ(s.solution.iterations, 1);
  ASSERT_EQ(s.nodal_states.cols(), 40);  // 8 × 5 unknown nodes per state (seed notes 1.4)
  EXPECT_NEAR(s.nodal_states(0, 0), o.exact(0.0)(0), 1e-9);
  for (double psi : {0.3, 1.9, 4.0, 6.1}) EXPECT_NEAR(s.value(psi)(0), o.exact(psi)(0), 1e-5);
  // First harmonic of the closed form, from the element interpolant's Fourier integrals.
  const double re = o.w * o.w - 1, im = 2 * o.z * o.w, d = re * re + im * im;
  EXPECT_NEAR(s.solution.series.coefficients(0, 1), o.F * re / d, 1e-9);
  EXPECT_NEAR(s.solution.series.coefficients(0, 2), o.F * im / d, 1e-9);
  // Periodic loop: the interpolant is continuous through ψ = 2π ≡ 0.
  EXPECT_NEAR((s.value(kTwoPi - 1e-12) - s.value(0.0)).cwiseAbs().maxCoeff(), 0.0, 1e-10);
}

TEST(TimeFiniteElement, SingleElementAndDifferencedJacobian) {
  // One element: its first and last nodes are the same unknown (periodic corner of the matrix).
  Oscillator o;
  o.analytic = false;
  TimeFiniteElementOptions opt;
  opt.elements = 1;
  opt.order = 16;
  const TimeFiniteElementSolution s = solve_time_finite_element(o, opt, {});
  ASSERT_TRUE(s.solution.converged);
  EXPECT_LE(s.solution.iterations, 3);  // linear, but ∂f/∂x by differences
  EXPECT_NEAR(s.nodal_states(0, 0), o.exact(0.0)(0), 1e-8);
  EXPECT_NEAR(s.nodal_states(1, 0), o.exact(0.0)(1), 1e-8);
}

TEST(TimeFiniteElement, RejectsBadInput) {
  Oscillator o;
  TimeFiniteElementOptions opt;
  opt.elements = 0;
  EXPECT_THROW(solve_time_finite_element(o, opt, {}), InputError);
  opt.elements = 4;
  opt.order = 0;
  EXPECT_THROW(solve_time_finite_element(o, opt, {}), InputError);
  opt.order = 3;
  FourierSeries wrong;
  wrong.coefficients = Eigen::MatrixXd::Zero(3, 3);
  EXPECT_THROW(solve_time_finite_element(o, opt, wrong), InputError);
}

TEST(TimeFiniteElement, ReportsNonConvergence) {
  Oscillator o;
  TimeFiniteElementOptions opt;
  opt.max_iterations = 0;
  const TimeFiniteElementSolution s = solve_time_finite_element(o, opt, {});
  EXPECT_FALSE(s.solution.converged);
  EXPECT_GT(s.solution.residual_norm, 0.1);
}

}  // namespace
}  // namespace rotordyn::periodic
