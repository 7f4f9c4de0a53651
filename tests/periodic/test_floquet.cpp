// Floquet transition matrices, exponents, multiblade coordinates and the forced periodic
// solution against published values (Abramowitz & Stegun Table 20.1), exact identities
// (Liouville's formula, constant-coefficient exponentials) and independent integrators.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <numbers>
#include <vector>

#include <unsupported/Eigen/MatrixFunctions>

#include "rotordyn/core/error.hpp"
#include "rotordyn/periodic/floquet.hpp"
#include "rotordyn/periodic/multiblade.hpp"
#include "rotordyn/periodic/solvers.hpp"

namespace rotordyn::periodic {
namespace {

using namespace std::complex_literals;
constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * kPi;

// ---- Mathieu equation ----------------------------------------------------------------------
// x'' + (a − 2q cos 2t) x = 0 has period π in t. With ψ = 2t (period 2π, d/dt = 2 d/dψ):
// x_ψψ = −(a − 2q cos ψ)/4 · x, so Φ(2π) in ψ is the monodromy over one period π in t.
CoefficientMatrixFunction mathieu(double a, double q) {
  return [a, q](double psi, Eigen::Ref<Eigen::MatrixXd> m) {
    m(0, 1) = 1.0;
    m(1, 0) = -(a - 2.0 * q * std::cos(psi)) / 4.0;
  };
}

Eigen::MatrixXd mathieu_monodromy(double a, double q) {
  VariationalOptions o;
  o.tolerance = 1e-13;
  return transition_matrix_integrated(2, mathieu(a, q), o).monodromy;
}

// Zeros in a of Φ21(a) (family 0) and Φ12(a) (family 1) on [lo, hi]: scan, then bisection.
std::vector<std::vector<double>> zeros(double q, double lo, double hi, double step) {
  std::vector<std::vector<double>> out(2);
  const auto g = [](const Eigen::MatrixXd& p, int fam) { return fam == 0 ? p(1, 0) : p(0, 1); };
  Eigen::MatrixXd p0 = mathieu_monodromy(lo, q);
  for (double a0 = lo; a0 + step <= hi + 1e-12; a0 += step) {
    const double a1 = a0 + step;
    const Eigen::MatrixXd p1 = mathieu_monodromy(a1, q);
    for (int fam = 0; fam < 2; ++fam) {
      if ((g(p0, fam) < 0) == (g(p1, fam) < 0)) continue;
      double l = a0, h = a1;
      const bool low_negative = g(p0, fam) < 0;
      while (h - l > 1e-11) {
        const double m = 0.5 * (l + h);
        if ((g(mathieu_monodromy(m, q), fam) < 0) == low_negative)
          l = m;
        else
          h = m;
      }
      out[static_cast<std::size_t>(fam)].push_back(0.5 * (l + h));
    }
    p0 = p1;
  }
  return out;
}

struct MathieuRow {
  double q, a0, a1, a2, b1, b2;
};

TEST(FloquetMathieu, TransitionCurvesMatchCharacteristicValues) {
  // q = 5: Abramowitz & Stegun, Handbook of Mathematical Functions, ch. 20, Table 20.1
  // (characteristic values a_r, b_r for q = 0(5)25), 8 decimals.
  // q = 1, 2 are not in Table 20.1 (its q step is 5); their values are the standard ones
  // (SciPy mathieu_a/mathieu_b reference values for q = 1; the WolframAlpha values quoted in the
  // Chebfun periodic-eigenvalue example for q = 2). All three rows also agree to 1e-9 with a
  // Hill (tridiagonal Fourier) determinant computed independently while writing this test.
  const std::vector<MathieuRow> rows = {
      {1.0, -0.45513860, 1.85910807, 4.37130098, -0.11024882, 3.91702477},
      {2.0, -1.51395689, 2.37919988, 5.17266513, -1.39067650, 3.67223271},
      {5.0, -5.80004602, 1.85818754, 7.44910974, -5.79008060, 2.09946045},
  };
  for (const auto& r : rows) {
    // Transition curves: |tr Φ| = 2. For this even A(ψ), Φ11 = Φ22 and det Φ = 1, so
    // |tr Φ| = 2 ⇔ Φ12Φ21 = 0: Φ21 = 0 is the even solution (a_r), Φ12 = 0 the odd one (b_r).
    const auto z = zeros(r.q, -2 * r.q - 1, 8.0, 0.1);
    const auto& a = z[0];
    const auto& b = z[1];
    ASSERT_GE(a.size(), 3u) << "q = " << r.q;
    ASSERT_GE(b.size(), 2u) << "q = " << r.q;
    EXPECT_NEAR(a[0], r.a0, 1e-6) << "a0, q = " << r.q;
    EXPECT_NEAR(a[1], r.a1, 1e-6) << "a1, q = " << r.q;
    EXPECT_NEAR(a[2], r.a2, 1e-6) << "a2, q = " << r.q;
    EXPECT_NEAR(b[0], r.b1, 1e-6) << "b1, q = " << r.q;
    EXPECT_NEAR(b[1], r.b2, 1e-6) << "b2, q = " << r.q;
    // The curves are where the Floquet exponents turn real: |trace| = 2 there (a_0, b_2, a_2:
    // trace +2, period π; a_1, b_1: trace −2, period 2π).
    const double expected_trace[] = {2.0, -2.0, 2.0};
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(mathieu_monodromy(a[static_cast<std::size_t>(i)], r.q).trace(), expected_trace[i],
                  1e-8);
    EXPECT_NEAR(mathieu_monodromy(b[0], r.q).trace(), -2.0, 1e-8);
    EXPECT_NEAR(mathieu_monodromy(b[1], r.q).trace(), 2.0, 1e-8);
  }
}

TEST(FloquetMathieu, ExponentsInsideAndOutsideTheFirstInstabilityTongue) {
  // Between b_1 and a_1 (q = 1, A&S values above) the solutions of period 2π in t grow: the
  // multipliers are real and negative, one of modulus > 1; below b_1 they are on the unit circle.
  FloquetOptions o;
  o.variational.tolerance = 1e-12;
  const auto inside = floquet_stability(2, mathieu(0.9, 1.0), o);
  EXPECT_FALSE(inside.stable);
  EXPECT_LT(inside.modes[0].multiplier.real(), -1.0);
  // Real negative multiplier: frequency ½ per rev of ψ (= 1 per unit t, the 2π-periodic tongue).
  EXPECT_NEAR(inside.modes[0].frequency, 0.5, 1e-12);
  const auto below = floquet_stability(2, mathieu(-0.3, 1.0), o);
  EXPECT_NEAR(below.max_decay_rate, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(below.modes[0].multiplier), 1.0, 1e-9);
}

// ---- a 6-state rigid flap–lag–torsion-like blade -------------------------------------------
// M q'' + C(ψ) q' + K(ψ) q = 0, q = (β, ζ, φ), written in the form of seed 004 Eq. 17 with the
// state {q', q} (L218). Coefficients in the style of the rigid-blade equations of
// docs/theory/rigid-blade.md at γ = 6, μ = 0.3, ν_β = 1.1, ν_ζ = 0.7, ν_φ = 3.5 (a test
// system, not a derived blade): 1/rev and 2/rev periodic terms, flap–lag Coriolis, pitch–flap
// aerodynamic coupling.
CoefficientMatrixFunction flap_lag_torsion(double mu = 0.3) {
  return [mu](double psi, Eigen::Ref<Eigen::MatrixXd> a) {
    const double g = 6.0, s = std::sin(psi), c = std::cos(psi);
    Eigen::Matrix3d M, C, K;
    M << 1.0, 0.0, 0.02, 0.0, 1.0, 0.0, 0.02, 0.0, 0.1;
    C << g / 8 * (1 + 4.0 / 3 * mu * s), -0.12, 0.0, 0.12 + 0.05 * mu * c, 0.25 + 0.1 * mu * s, 0.0,
        0.0, 0.0, 0.08;
    K << 1.21 + g / 8 * (4.0 / 3 * mu * c + mu * mu * std::sin(2 * psi)), 0.0,
        -g / 8 * (1 + 8.0 / 3 * mu * s + 2 * mu * mu * s * s), 0.05 * mu * s, 0.49, 0.1 * mu * c,
        0.01 * mu * c, 0.0, 0.1 * 12.25;
    const Eigen::Matrix3d Mi = M.inverse();
    a.topLeftCorner(3, 3) = -Mi * C;
    a.topRightCorner(3, 3) = -Mi * K;
    a.bottomLeftCorner(3, 3).setIdentity();
    a.bottomRightCorner(3, 3).setZero();
  };
}

double max_abs(const Eigen::MatrixXd& m) {
  return m.cwiseAbs().maxCoeff();
}

TEST(FloquetTransition, IntegratedMonodromyMatchesIndependentRk4) {
  // Columns of Φ(2π) by integrate_rk4 (solvers.hpp) from unit initial states with 4000 steps
  // (RK4 error ~ h⁴ ≈ 6e-12 here) against the extrapolation integrator.
  const auto A = flap_lag_torsion();
  VariationalOptions o;
  o.tolerance = 1e-12;
  const TransitionMatrix tm = transition_matrix_integrated(6, A, o);
  ASSERT_TRUE(tm.converged);
  LinearPeriodicSystem sys(6, A);
  Eigen::MatrixXd rk(6, 6);
  for (int j = 0; j < 6; ++j) {
    const Eigen::MatrixXd x =
        integrate_rk4(sys, Eigen::VectorXd::Unit(6, j), 0.0, kTwoPi / 4000, 4000);
    rk.col(j) = x.col(4000);
  }
  EXPECT_LT(max_abs(tm.monodromy - rk), 1e-9);
  // Liouville: det Φ(2π) = exp(∫₀^{2π} tr A dψ); tr A = −tr(M⁻¹C) is a trigonometric polynomial
  // of degree 1, so the 64-point trapezoidal rule integrates it exactly.
  double integral = 0.0;
  Eigen::MatrixXd a(6, 6);
  for (int j = 0; j < 64; ++j) {
    a.setZero();
    A(kTwoPi * j / 64, a);
    integral += a.trace() * kTwoPi / 64;
  }
  EXPECT_NEAR(tm.monodromy.determinant() / std::exp(integral), 1.0, 1e-10);
}

TEST(FloquetHsu, ConvergesAtSecondOrderWithMidpointsAndFirstWithStepStarts) {
  // Hsu's method (seed 004 L254): A piecewise constant over N steps. With A sampled at the step
  // midpoints the product of exact exponentials is the exponential midpoint rule, error O(Δ²);
  // sampled at the step starts it is O(Δ). The truncated series of order k adds O(Δ^k).
  const auto A = flap_lag_torsion();
  VariationalOptions vo;
  vo.tolerance = 1e-13;
  const Eigen::MatrixXd ref = transition_matrix_integrated(6, A, vo).monodromy;
  struct Case {
    HsuSampling sampling;
    int order;
    double expected_ratio;
  };
  for (const Case c : {Case{HsuSampling::kMidpoint, 4, 4.0}, Case{HsuSampling::kMidpoint, 0, 4.0},
                       Case{HsuSampling::kStepStart, 4, 2.0}}) {
    std::vector<double> err;
    for (int N : {52, 104, 208, 416, 832}) {
      HsuOptions h;
      h.steps = N;
      h.series_order = c.order;
      h.sampling = c.sampling;
      err.push_back(max_abs(transition_matrix_hsu(6, A, h).monodromy - ref));
    }
    std::printf("Hsu (%s, k = %d): error N=52 %.3e, ratios",
                c.sampling == HsuSampling::kMidpoint ? "midpoint" : "step start", c.order, err[0]);
    for (std::size_t i = 1; i < err.size(); ++i) std::printf(" %.3f", err[i - 1] / err[i]);
    std::printf("\n");
    // The last doublings are in the asymptotic range: ratio 2^p within 10 %.
    EXPECT_NEAR(err[3] / err[4], c.expected_ratio, 0.1 * c.expected_ratio);
    EXPECT_NEAR(err[2] / err[3], c.expected_ratio, 0.15 * c.expected_ratio);
  }
  // Seed 004's setting (52 steps, 4th-order series, midpoints): the error of Φ(2π) and of the
  // least stable exponent, quantified against the accurate monodromy.
  HsuOptions seed;
  const Eigen::MatrixXd p52 = transition_matrix_hsu(6, A, seed).monodromy;
  const double e52 = max_abs(p52 - ref);
  FloquetOptions fo_ref, fo_hsu;
  fo_ref.variational.tolerance = 1e-13;
  fo_hsu.method = FloquetMethod::kHsu;
  const auto s_ref = floquet_stability(6, A, fo_ref);
  const auto s_hsu = floquet_stability(6, A, fo_hsu);
  double de = 0.0;
  for (std::size_t i = 0; i < 6; ++i)
    de = std::max(de, std::abs(s_ref.modes[i].exponent - s_hsu.modes[i].exponent));
  std::printf("Hsu 52 steps: max |dPhi| = %.3e, max |d eta| = %.3e per rev\n", e52, de);
  EXPECT_LT(e52, 5e-3);
  EXPECT_LT(de, 3e-3);
  EXPECT_GT(e52, 1e-6);  // it is an approximation: a zero error would mean a broken reference
}

TEST(FloquetTransition, ConstantCoefficientsGiveTheMatrixExponential) {
  // For constant A, Φ(2π) = exp(2πA) (any ODE text). Hsu with exact step exponentials is exact
  // for any N; the integrator to its tolerance.
  Eigen::MatrixXd A(4, 4);
  A << 0, 1, 0, 0, -5.29 - 0.0144, -0.24, 0.3, 0, 0, 0, 0, 1, 0.1, 0, -0.81, -0.1;
  const auto f = [&A](double, Eigen::Ref<Eigen::MatrixXd> m) { m = A; };
  const Eigen::MatrixXd exact = (A * kTwoPi).exp();
  HsuOptions h;
  h.steps = 7;
  h.series_order = 0;
  EXPECT_LT(max_abs(transition_matrix_hsu(4, f, h).monodromy - exact), 1e-12 * max_abs(exact));
  VariationalOptions v;
  v.tolerance = 1e-12;
  EXPECT_LT(max_abs(transition_matrix_integrated(4, f, v).monodromy - exact),
            1e-10 * max_abs(exact));
}

TEST(FloquetExponents, AmbiguityRuleRecoversConstantCoefficientEigenvalues) {
  // A constant A with eigenvalues −0.12 ± 2.3i and −0.05 ± 0.9i: the principal logarithm gives
  // Im η ∈ (−½, ½] (0.3 and −0.1); the harmonic content of e^{−η₀ψ}Φ(ψ)v must restore 2.3 and
  // 0.9 exactly (Φ(ψ)v = e^{sψ}v is a pure harmonic). Compared with constant_coefficient_stability.
  Eigen::MatrixXd A(4, 4);
  A << 0, 1, 0, 0, -(0.12 * 0.12 + 2.3 * 2.3), -0.24, 0, 0, 0, 0, 0, 1, 0, 0, -(0.05 * 0.05 + 0.81),
      -0.1;
  const auto f = [&A](double, Eigen::Ref<Eigen::MatrixXd> m) { m = A; };
  FloquetOptions o;
  o.state_labels = {"a", "a", "b", "b"};
  const auto fl = floquet_stability(4, f, o);
  const auto cc = constant_coefficient_stability(A, o.state_labels);
  ASSERT_EQ(fl.modes.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(fl.modes[i].exponent.real(), cc.modes[i].exponent.real(), 1e-10);
    EXPECT_NEAR(fl.modes[i].exponent.imag(), cc.modes[i].exponent.imag(), 1e-10);
    EXPECT_NEAR(fl.modes[i].harmonic_zero_fraction, 1.0, 1e-9);
    EXPECT_EQ(fl.modes[i].dominant_label, cc.modes[i].dominant_label);
  }
  // Least stable first: the −0.05 pair, dominated by states "b".
  EXPECT_NEAR(fl.modes[0].decay_rate, -0.05, 1e-10);
  EXPECT_NEAR(fl.modes[0].frequency, 0.9, 1e-10);
  EXPECT_EQ(fl.modes[0].dominant_label, "b");
  EXPECT_NEAR(fl.modes[2].frequency, 2.3, 1e-10);
  EXPECT_NEAR(fl.modes[2].damping_ratio, 0.12 / std::hypot(0.12, 2.3), 1e-10);
  EXPECT_EQ(fl.modes[2].dominant_label, "a");
  EXPECT_TRUE(fl.stable);
}

// ---- forced periodic solution --------------------------------------------------------------

ForcingFunction blade_forcing() {
  return [](double psi, Eigen::Ref<Eigen::VectorXd> b) {
    b(0) = 0.3 + 0.2 * std::cos(psi) - 0.1 * std::sin(2 * psi) + 0.05 * std::cos(3 * psi);
    b(1) = 0.02 * std::sin(psi);
    b(2) = -0.4 + 0.1 * std::cos(psi);
  };
}

TEST(FloquetForced, PeriodicSolutionEqualsMarchingSolution) {
  // x' = A(ψ)x + b(ψ) with the 6-state blade: seed 004 Eq. 20 gives x(0) in one step; RK4
  // marching (solvers.hpp) until revolution-to-revolution changes are below 1e-14 must land on
  // the same periodic solution. RK4 with 2048 steps/rev has a global error ~1e-12 here.
  const auto A = flap_lag_torsion();
  const auto b = blade_forcing();
  ForcingFunction b6 = [&b](double psi, Eigen::Ref<Eigen::VectorXd> v) {
    v.setZero();
    b(psi, v.head(3));
  };
  ForcedOptions fo;
  fo.samples = 64;
  fo.variational.tolerance = 1e-13;
  const ForcedPeriodicSolution fl = floquet_periodic_solution(6, A, b6, fo);
  ASSERT_TRUE(fl.solution.converged);
  LinearPeriodicSystem sys(6, A, b6);
  TimeMarchingOptions t;
  t.steps_per_period = 2048;
  t.tolerance = 1e-14;
  t.max_periods = 2000;
  t.harmonics = 20;
  const PeriodicSolution m = march_to_periodic(sys, t, Eigen::VectorXd::Zero(6));
  ASSERT_TRUE(m.converged);
  double dmax = 0.0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 6; ++i)
      dmax = std::max(dmax, std::abs(fl.solution.states(i, j) - m.states(i, j * 32)));
  std::printf("Floquet periodic solution vs RK4 marching (%d revs): max difference %.3e\n",
              m.iterations, dmax);
  EXPECT_LT(dmax, 1e-10);
  // One period of Eq. 19 from x(0) returns to x(0) (seed 004 step 3).
  EXPECT_LT(fl.solution.residual_norm, 1e-12);

  // Seed 004's own numerics: 52 Hsu steps (order 4) with the rectangle-rule integral of
  // Eq. 20 ("ordinary summation"), and the augmented (piecewise-constant, exact-integral)
  // variant on the same grid: errors of x(0) quantified against the accurate solution.
  ForcedOptions seed;
  seed.method = FloquetMethod::kHsu;
  seed.samples = 52;
  seed.quadrature = ForcedQuadrature::kSeedRectangleRule;
  const auto s1 = floquet_periodic_solution(6, A, b6, seed);
  seed.quadrature = ForcedQuadrature::kAugmented;
  const auto s2 = floquet_periodic_solution(6, A, b6, seed);
  const double e1 = (s1.initial_state - fl.initial_state).cwiseAbs().maxCoeff();
  const double e2 = (s2.initial_state - fl.initial_state).cwiseAbs().maxCoeff();
  const double xmax = fl.initial_state.cwiseAbs().maxCoeff();
  std::printf("x(0) error, 52 Hsu steps: rectangle rule %.3e, augmented %.3e (|x0| %.3f)\n", e1, e2,
              xmax);
  EXPECT_LT(e2, e1);           // the first-order rectangle rule dominates the seed's error
  EXPECT_LT(e2, 1e-2 * xmax);  // second-order: ≈ (2π/52)² relative
}

TEST(FloquetForced, SingularPeriodicProblemThrows) {
  // x' = b with A = 0: Φ = I, multiplier 1, no unique periodic solution.
  const auto A = [](double, Eigen::Ref<Eigen::MatrixXd>) {};
  const auto b = [](double, Eigen::Ref<Eigen::VectorXd> v) { v(0) = 1.0; };
  EXPECT_THROW(floquet_periodic_solution(1, A, b, {}), InputError);
}

// ---- nonlinear system about its periodic solution ------------------------------------------
// The Duffing–Mathieu oscillator of tests/periodic/test_periodic.cpp.
class DuffingMathieu : public PeriodicSystem {
 public:
  bool analytic = false;
  int state_dimension() const override { return 2; }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    xd(0) = x(1);
    xd(1) = std::cos(psi) - 0.3 * x(1) - (1.5 + 0.4 * std::cos(2 * psi)) * x(0) -
            0.5 * x(0) * x(0) * x(0);
  }
  bool jacobian(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::MatrixXd> j) const override {
    if (!analytic) return false;
    j << 0.0, 1.0, -(1.5 + 0.4 * std::cos(2 * psi)) - 1.5 * x(0) * x(0), -0.3;
    return true;
  }
};

TEST(FloquetNonlinear, MonodromyAboutPeriodicSolutionMatchesPerturbedIntegration) {
  DuffingMathieu d;
  HarmonicBalanceOptions h;
  h.harmonics = 15;
  h.tolerance = 1e-13;
  const PeriodicSolution p = solve_harmonic_balance(d, h, {});
  ASSERT_TRUE(p.converged);
  // Reference: central differences of the nonlinear flow, Φ e_j ≈ (x⁺(2π) − x⁻(2π))/(2ε),
  // RK4 with 4000 steps (integrate_rk4), ε = 1e-5 (error O(ε²) ≈ 1e-10).
  const Eigen::VectorXd x0 = p.series.value(0.0);
  Eigen::Matrix2d ref;
  for (int j = 0; j < 2; ++j) {
    const double eps = 1e-5;
    const Eigen::MatrixXd xp =
        integrate_rk4(d, x0 + eps * Eigen::VectorXd::Unit(2, j), 0.0, kTwoPi / 4000, 4000);
    const Eigen::MatrixXd xm =
        integrate_rk4(d, x0 - eps * Eigen::VectorXd::Unit(2, j), 0.0, kTwoPi / 4000, 4000);
    ref.col(j) = (xp.col(4000) - xm.col(4000)) / (2 * eps);
  }
  VariationalOptions o;
  o.tolerance = 1e-12;
  const auto fd = transition_matrix_integrated(2, linearised_coefficients(d, p.series), o);
  d.analytic = true;
  const auto an = transition_matrix_integrated(2, linearised_coefficients(d, p.series), o);
  EXPECT_TRUE(an.converged);
  EXPECT_LT(max_abs(an.monodromy - ref), 1e-7);
  EXPECT_LT(max_abs(fd.monodromy - an.monodromy), 1e-6);  // forward differences, step 1e-7
  // The PeriodicSolution overload (trigonometric interpolation of the HB samples).
  FloquetOptions fo;
  fo.variational.tolerance = 1e-12;
  const auto s1 = floquet_stability(d, p, fo);
  const auto s2 = floquet_stability(d, p.series, fo);
  EXPECT_NEAR(s1.max_decay_rate, s2.max_decay_rate, 1e-9);
  // Liouville: det Φ = exp(∫ tr A) = exp(−0.3 · 2π), independent of the solution.
  EXPECT_NEAR(an.monodromy.determinant(), std::exp(-0.3 * kTwoPi), 1e-10);
  EXPECT_TRUE(s1.stable);
}

// ---- multiblade coordinates ----------------------------------------------------------------

TEST(Multiblade, TransformIsInvertibleAndHoverMatrixIsConstant) {
  Eigen::MatrixXd Ab(2, 2);
  Ab << 0.0, 1.0, -1.0, -0.75;  // flap in hover, γ = 6, ν = 1: β'' + (γ/8)β' + ν²β = 0
  for (int N : {1, 2, 3, 4, 5}) {
    MultibladeTransform t(N, 2);
    for (double psi : {0.0, 0.4, 2.9}) {
      EXPECT_LT(max_abs(t.to_multiblade(psi) * t.to_individual(psi) -
                        Eigen::MatrixXd::Identity(2 * N, 2 * N)),
                1e-13);
      // Numerical derivative of T.
      const Eigen::MatrixXd dT = (t.to_individual(psi + 1e-6) - t.to_individual(psi - 1e-6)) / 2e-6;
      EXPECT_LT(max_abs(dT - t.to_individual_derivative(psi)), 1e-8);
      // Uncoupled identical blades: T⁻¹(A T − T') is constant and equals the block form.
      Eigen::MatrixXd Aind = Eigen::MatrixXd::Zero(2 * N, 2 * N);
      for (int k = 0; k < N; ++k) Aind.block(2 * k, 2 * k, 2, 2) = Ab;
      EXPECT_LT(max_abs(t.fixed_frame_matrix(Aind, psi) - t.fixed_frame_from_blade(Ab)), 1e-12);
    }
  }
  // Fixed-frame exponents of the hover flap modes: s ± i n for cyclic n (Johnson, Helicopter
  // Theory ch. 8: the cyclic modes are the rotating-frame frequency shifted by ±1/rev).
  MultibladeTransform t(4, 2);
  const auto cc = constant_coefficient_stability(t.fixed_frame_from_blade(Ab),
                                                 t.state_labels({"beta", "beta'"}));
  const std::complex<double> s(-0.375, std::sqrt(1.0 - 0.375 * 0.375));
  std::vector<std::complex<double>> expected = {s,        std::conj(s),        s + 1.0i,
                                                s - 1.0i, std::conj(s) + 1.0i, std::conj(s) - 1.0i,
                                                s,        std::conj(s)};
  for (const auto& e : expected) {
    double dmin = 1e9;
    for (const auto& m : cc.modes) dmin = std::min(dmin, std::abs(m.exponent - e));
    EXPECT_LT(dmin, 1e-12);
  }
  EXPECT_EQ(t.coordinate_names(), (std::vector<std::string>{"0", "1c", "1s", "N/2"}));
}

TEST(FloquetInput, BadSettingsThrowInputError) {
  const auto A = mathieu(1.0, 1.0);
  HsuOptions h;
  h.steps = 0;
  EXPECT_THROW(transition_matrix_hsu(2, A, h), InputError);
  h.steps = 52;
  EXPECT_THROW(transition_matrix_hsu(2, A, h, 10), InputError);  // 52 not a multiple of 10
  VariationalOptions v;
  v.tolerance = 0.0;
  EXPECT_THROW(transition_matrix_integrated(2, A, v), InputError);
  EXPECT_THROW(transition_matrix_integrated(0, A, {}), InputError);
  FloquetOptions o;
  o.state_labels = {"only one"};
  EXPECT_THROW(floquet_stability(2, A, o), InputError);
  EXPECT_THROW(MultibladeTransform(0, 2), InputError);
}

}  // namespace
}  // namespace rotordyn::periodic
