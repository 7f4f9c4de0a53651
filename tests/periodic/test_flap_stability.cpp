// Floquet stability of the rigid flapping blade in forward flight (docs/theory/floquet.md,
// "Flapping blade"): hover closed form, Hill's method (harmonic-balance linearisation),
// Liouville's formula, the constant-coefficient multiblade approximation, the frequency lock
// at ½/rev and the instability boundary in μ.
//
// The classical flap equation of an articulated/spring-restrained rigid blade with uniform
// inflow, no tip loss, aerodynamics of a centrally hinged blade (Johnson, Helicopter Theory,
// 1980, ch. 5 (flap motion in forward flight) and ch. 8 (stability); Bramwell, Helicopter
// Dynamics):
//   β'' + (γ/2) I₂(ψ) β' + [ν² + (γ/2) μ cos ψ I₁(ψ)] β = forcing,
//   I₂ = ∫₀¹ x² |u_T| dx,  I₁ = ∫₀¹ x |u_T| dx,  u_T = x + μ sin ψ,
// ν² = 1 + (3/2)ē/(1 − ē) + K_β/(I_bΩ²) (uniform blade), lift ∝ |u_T|(u_T θ − u_P) so that
// the reverse-flow region keeps positive damping. Without reverse flow (|u_T| → u_T):
//   β'' + (γ/8)(1 + (4/3)μ sin ψ) β' + [ν² + (γ/8)((4/3)μ cos ψ + μ² sin 2ψ)] β = …
// With reverse flow, for s = μ sin ψ: s ≥ 0: I₂ = 1/4 + s/3, I₁ = 1/3 + s/2; c = −s ∈ (0, 1):
// I₂ = 1/4 − c/3 + c⁴/6, I₁ = 1/3 − c/2 + c³/3; c ≥ 1: I₂ = c/3 − 1/4, I₁ = c/2 − 1/3.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <numbers>
#include <utility>
#include <vector>

#include "rotordyn/periodic/floquet.hpp"
#include "rotordyn/periodic/multiblade.hpp"

namespace rotordyn::periodic {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Flap {
  double gamma = 6.0, nu = 1.0, mu = 0.0;
  bool reverse_flow = true;

  void integrals(double psi, double& i2, double& i1) const {
    const double s = mu * std::sin(psi);
    if (!reverse_flow || s >= 0.0) {
      i2 = 0.25 + s / 3.0;
      i1 = 1.0 / 3.0 + s / 2.0;
      return;
    }
    const double c = -s;
    if (c < 1.0) {
      i2 = 0.25 - c / 3.0 + c * c * c * c / 6.0;
      i1 = 1.0 / 3.0 - c / 2.0 + c * c * c / 3.0;
    } else {
      i2 = c / 3.0 - 0.25;
      i1 = c / 2.0 - 1.0 / 3.0;
    }
  }
  // State (β, β').
  void operator()(double psi, Eigen::Ref<Eigen::MatrixXd> a) const {
    double i2 = 0.0, i1 = 0.0;
    integrals(psi, i2, i1);
    a(0, 1) = 1.0;
    a(1, 0) = -(nu * nu + 0.5 * gamma * mu * std::cos(psi) * i1);
    a(1, 1) = -0.5 * gamma * i2;
  }
  CoefficientMatrixFunction fn() const {
    const Flap f = *this;
    return [f](double psi, Eigen::Ref<Eigen::MatrixXd> a) { f(psi, a); };
  }
};

FloquetOptions accurate(double tolerance = 1e-11) {
  FloquetOptions o;
  o.variational.tolerance = tolerance;
  o.state_labels = {"flap", "flap"};
  return o;
}

Eigen::Matrix2d monodromy(const Flap& f) {
  VariationalOptions v;
  v.tolerance = 1e-9;  // A(ψ) is only finitely smooth with reverse flow: keep the cost bounded
  return transition_matrix_integrated(2, f.fn(), v).monodromy;
}

TEST(FlapStability, HoverExponentsMatchClosedForm) {
  // Hover (μ = 0): β'' + (γ/8)β' + ν²β = 0, η = −γ/16 ± i√(ν² − (γ/16)²) per rev (Johnson,
  // Helicopter Theory §5; seed 000B text l.1913). ν ≈ 0.93 > ½: the principal logarithm gives
  // Im η₀ = −0.073, the ambiguity rule must restore +0.927.
  for (double gamma : {6.0, 12.0})
    for (double nu : {1.0, 1.1}) {
      const Flap f{gamma, nu, 0.0};
      const std::complex<double> eta(-gamma / 16, std::sqrt(nu * nu - gamma * gamma / 256));
      const auto r = floquet_stability(2, f.fn(), accurate());
      FloquetOptions h = accurate();
      h.method = FloquetMethod::kHsu;
      h.hsu.series_order = 0;  // exact step exponentials: exact for constant A
      const auto rh = floquet_stability(2, f.fn(), h);
      h.hsu.series_order = 4;  // seed 004's truncated series, 52 steps
      const auto r4 = floquet_stability(2, f.fn(), h);
      for (const auto* res : {&r, &rh}) {
        ASSERT_EQ(res->modes.size(), 2u);
        EXPECT_NEAR(res->modes[0].exponent.real(), eta.real(), 1e-10);
        EXPECT_NEAR(std::abs(res->modes[0].exponent.imag()), eta.imag(), 1e-10);
        EXPECT_NEAR(res->modes[0].exponent.imag(), -res->modes[1].exponent.imag(), 1e-12);
        EXPECT_NEAR(res->modes[0].damping_ratio, gamma / 16 / nu, 1e-10);
        EXPECT_EQ(res->modes[0].dominant_label, "flap");
      }
      const double e4 = std::abs(r4.modes[0].exponent.real() - eta.real()) +
                        std::abs(std::abs(r4.modes[0].exponent.imag()) - eta.imag());
      std::printf("hover gamma=%g nu=%g: Hsu 52 steps/k=4 exponent error %.2e\n", gamma, nu, e4);
      EXPECT_LT(e4, 1e-3);
    }
}

// Hill's method (harmonic balance of x = e^{ηψ} Σ_m c_m e^{imψ}, m = −H..H; Hill 1886, e.g.
// Nayfeh & Mook, Nonlinear Oscillations §5.3) for the no-reverse-flow flap matrix, whose
// Fourier series ends at 2/rev: η c_m = Σ_l Â_{m−l} c_l − i m c_m.
struct HillMode {
  std::complex<double> eta;
  double central_fraction;  // |c_0,β|² / Σ_m |c_m,β|² (β component)
};

std::vector<HillMode> hill(const Flap& f, int H) {
  using C = std::complex<double>;
  const double g = f.gamma, mu = f.mu;
  // A(ψ) = A0 + A1c cos ψ + A1s sin ψ + A2s sin 2ψ.
  Eigen::Matrix2cd A0, A1c, A1s, A2s;
  A0 << 0, 1, -f.nu * f.nu, -g / 8;
  A1c << 0, 0, -g / 8 * 4.0 / 3 * mu, 0;
  A1s << 0, 0, 0, -g / 8 * 4.0 / 3 * mu;
  A2s << 0, 0, -g / 8 * mu * mu, 0;
  const C I(0.0, 1.0);
  // cos = (e^{iψ} + e^{−iψ})/2, sin = (e^{iψ} − e^{−iψ})/(2i).
  const Eigen::Matrix2cd Ap1 = A1c / 2.0 + A1s / (2.0 * I), Am1 = A1c / 2.0 - A1s / (2.0 * I);
  const Eigen::Matrix2cd Ap2 = A2s / (2.0 * I), Am2 = -A2s / (2.0 * I);
  const int M = 2 * H + 1;
  Eigen::MatrixXcd K = Eigen::MatrixXcd::Zero(2 * M, 2 * M);
  for (int r = 0; r < M; ++r) {
    const int m = r - H;
    K.block(2 * r, 2 * r, 2, 2) = A0 - I * static_cast<double>(m) * Eigen::Matrix2cd::Identity();
    if (r >= 1) K.block(2 * r, 2 * (r - 1), 2, 2) = Ap1;  // Â_{m−l} with m − l = +1
    if (r + 1 < M) K.block(2 * r, 2 * (r + 1), 2, 2) = Am1;
    if (r >= 2) K.block(2 * r, 2 * (r - 2), 2, 2) = Ap2;
    if (r + 2 < M) K.block(2 * r, 2 * (r + 2), 2, 2) = Am2;
  }
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(K);
  std::vector<HillMode> out;
  for (int i = 0; i < 2 * M; ++i) {
    const Eigen::VectorXcd v = es.eigenvectors().col(i);
    double beta_energy = 0.0;  // energy of the β component (state 0) over all harmonics
    for (int r = 0; r < M; ++r) beta_energy += std::norm(v(2 * r));
    out.push_back({es.eigenvalues()(i), std::norm(v(2 * H)) / beta_energy});
  }
  return out;
}

TEST(FlapStability, ForwardFlightExponentsAgreeWithHillsMethod) {
  // The time-periodic Floquet exponents (accurate and Hsu) against the harmonic-balance (Hill)
  // linearisation, no reverse flow. For each Floquet mode the Hill eigenvalue
  // with the same multiplier and the most central eigenvector is the one our ambiguity rule
  // should reproduce, frequency included. Liouville (det Φ = exp ∮ tr A): while the pair is
  // complex, Re η = −γ/16 exactly.
  // γ = 12 at μ = 0.5 is past the ½/rev lock (real multipliers), the others are not.
  const std::vector<std::pair<double, double>> cases = {
      {6.0, 0.1}, {6.0, 0.3}, {6.0, 0.6}, {12.0, 0.1}, {12.0, 0.5}};
  for (const auto& [gamma, mu] : cases) {
    Flap f{gamma, 1.0, mu, false};
    FloquetOptions o = accurate();
    o.state_weights = Eigen::Vector2d(1.0, 0.0);  // the rule on β's harmonics, as in hill()
    const auto r = floquet_stability(2, f.fn(), o);
    const auto hm = hill(f, 15);
    for (const auto& mode : r.modes) {
      const HillMode* best = nullptr;
      for (const auto& h : hm)
        if (std::abs(std::exp(kTwoPi * h.eta) - mode.multiplier) < 1e-6 &&
            (best == nullptr || h.central_fraction > best->central_fraction))
          best = &h;
      ASSERT_NE(best, nullptr) << "gamma " << gamma << " mu " << mu;
      EXPECT_NEAR(mode.exponent.real(), best->eta.real(), 1e-9) << gamma << " " << mu;
      if (std::abs(mode.multiplier.imag()) > 1e-9) {
        EXPECT_NEAR(mode.exponent.imag(), best->eta.imag(), 1e-9) << gamma << " " << mu;
        EXPECT_NEAR(mode.decay_rate, -gamma / 16, 1e-9);
      } else {  // real multiplier: ±Im η tie (conjugate harmonics of equal energy)
        EXPECT_NEAR(mode.frequency, std::abs(best->eta.imag()), 1e-9) << gamma << " " << mu;
      }
    }
    FloquetOptions h = accurate();
    h.method = FloquetMethod::kHsu;
    const auto rh = floquet_stability(2, f.fn(), h);
    for (std::size_t i = 0; i < 2; ++i)
      EXPECT_LT(std::abs(rh.modes[i].exponent - r.modes[i].exponent), 2e-3);
  }
}

TEST(FlapStability, ConstantCoefficientMultibladeApproximationAtLowAdvanceRatio) {
  // Three identical blades in multiblade coordinates, the fixed-frame matrix averaged over the
  // period (constant-coefficient approximation, Johnson, Helicopter Theory ch. 8). Its exponents
  // approximate the blade's Floquet exponents shifted by 0 and ±1/rev; the error grows with μ
  // (periodic terms of the fixed-frame system are neglected). No reverse flow.
  MultibladeTransform t(3, 2);
  double previous_error = 0.0;
  for (double mu : {0.1, 0.3}) {
    Flap f{6.0, 1.0, mu, false};
    const auto fl = floquet_stability(2, f.fn(), accurate());
    std::vector<Eigen::MatrixXd> samples;
    for (int j = 0; j < 72; ++j) {
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(6, 6);
      for (int k = 0; k < 3; ++k) {
        Eigen::MatrixXd ab = Eigen::MatrixXd::Zero(2, 2);
        f(kTwoPi * j / 72 + kTwoPi * k / 3, ab);
        a.block(2 * k, 2 * k, 2, 2) = ab;
      }
      samples.push_back(a);
    }
    const auto cc = constant_coefficient_stability(t.averaged_fixed_frame_matrix(samples));
    // Each constant-coefficient exponent near a Floquet exponent + i n, n ∈ {−1, 0, 1}.
    double err = 0.0;
    for (const auto& m : cc.modes) {
      double dmin = 1e9;
      for (const auto& e : fl.modes)
        for (int n = -1; n <= 1; ++n)
          dmin = std::min(dmin, std::abs(m.exponent - (e.exponent + std::complex<double>(0, n))));
      err = std::max(err, dmin);
    }
    std::printf("constant-coefficient multiblade (N = 3), mu = %.1f: max |eta error| = %.4f\n", mu,
                err);
    EXPECT_LT(err, 0.5 * mu * mu + 1e-3);  // O(μ²) neglected periodic terms
    EXPECT_GT(err, previous_error);
    previous_error = err;
  }
}

using MonodromyFn = std::function<Eigen::Matrix2d(const Flap&)>;

Eigen::Matrix2d hsu52(const Flap& f) {
  return transition_matrix_hsu(2, f.fn(), HsuOptions{}).monodromy;
}

// Regimes along μ: the first μ where the complex pair meets on the real axis (tr² = 4 det;
// frequency lock) and the sign of the multipliers there, and the first μ with spectral
// radius 1 (instability). Scan by `step`, then bisection to 1e-6.
struct Regimes {
  double split_mu = 0.0;
  bool lock_half_rev = false;  ///< multipliers < 0 at the split (½/rev), else > 0 (integer/rev)
  double instability_mu = 0.0;
};

Regimes regimes(Flap f, const MonodromyFn& phi, double step = 0.05, double mu_max = 3.0) {
  const auto disc = [&](double mu) {
    f.mu = mu;
    const Eigen::Matrix2d p = phi(f);
    return p.trace() * p.trace() - 4.0 * p.determinant();
  };
  const auto radius = [&](double mu) {
    f.mu = mu;
    return phi(f).eigenvalues().cwiseAbs().maxCoeff() - 1.0;
  };
  const auto refine = [](const std::function<double(double)>& g, double lo, double hi) {
    while (hi - lo > 1e-6) {
      const double m = 0.5 * (lo + hi);
      (g(m) < 0.0 ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
  };
  Regimes r;
  double mu = 0.0;
  for (; mu < mu_max && disc(mu + step) < 0.0; mu += step) {
  }
  r.split_mu = refine(disc, mu, mu + step);
  f.mu = r.split_mu + 1e-6;
  r.lock_half_rev = phi(f).trace() < 0.0;
  for (mu = r.split_mu; mu < mu_max && radius(mu + step) < 0.0; mu += step) {
  }
  r.instability_mu = refine(radius, mu, mu + step);
  return r;
}

// Liouville: Σ Re η = (1/2π)∫₀^{2π} tr A dψ (trapezoidal rule on 4096 points; with reverse
// flow the integrand is only C¹ where the whole blade enters reverse flow, μ sin ψ = −1, so the
// quadrature and the monodromy are accurate to ~1e-6 only there).
double mean_trace(const Flap& f) {
  double s = 0.0;
  Eigen::MatrixXd a(2, 2);
  for (int j = 0; j < 4096; ++j) {
    a.setZero();
    f(kTwoPi * j / 4096, a);
    s += a.trace() / 4096;
  }
  return s;
}

TEST(FlapStability, RealPartsSplitWhereTheFrequencyLocks) {
  // ν = 1. Below the split the pair is complex with equal real parts (= mean tr A / 2);
  // above it the multipliers are real, of one sign: negative → the frequency is locked at ½/rev,
  // positive → at an integer /rev, and the real parts split with a fixed sum (Liouville).
  // γ = 6 (seed 000B's case; its section model splits near μ ≈ 0.79) locks at 1/rev; γ = 12
  // (seed 004's Lock number) locks at ½/rev just above μ = 0.2.
  struct Case {
    double gamma;
    bool reverse_flow;
  };
  for (const Case c : {Case{6.0, false}, Case{6.0, true}, Case{12.0, false}, Case{12.0, true}}) {
    Flap f{c.gamma, 1.0, 0.0, c.reverse_flow};
    const Regimes r = regimes(f, monodromy);
    const Regimes rh = regimes(f, hsu52);
    std::printf("gamma=%g nu=1 %s reverse flow: split at mu = %.5f (%s/rev lock), Hsu 52: %.5f\n",
                c.gamma, c.reverse_flow ? "with" : "without", r.split_mu,
                r.lock_half_rev ? "1/2" : "integer", rh.split_mu);
    EXPECT_NEAR(rh.split_mu, r.split_mu, 0.01);
    EXPECT_EQ(rh.lock_half_rev, r.lock_half_rev);
    FloquetOptions o = accurate(1e-9);            // reverse flow: A(ψ) only finitely smooth
    o.state_weights = Eigen::Vector2d(1.0, 0.0);  // harmonic content of β (docs: weights)
    f.mu = r.split_mu - 0.01;
    const auto below = floquet_stability(2, f.fn(), o);
    EXPECT_GT(std::abs(below.modes[0].multiplier.imag()), 0.0);
    EXPECT_NEAR(below.modes[0].decay_rate, below.modes[1].decay_rate, 1e-9);
    EXPECT_NEAR(below.modes[0].decay_rate + below.modes[1].decay_rate, mean_trace(f), 1e-5);
    f.mu = r.split_mu + 0.01;
    const auto above = floquet_stability(2, f.fn(), o);
    EXPECT_GT(above.modes[0].decay_rate - above.modes[1].decay_rate, 1e-3);
    EXPECT_NEAR(above.modes[0].decay_rate + above.modes[1].decay_rate, mean_trace(f), 1e-5);
    for (const auto& m : above.modes) {
      EXPECT_NEAR(m.multiplier.imag(), 0.0, 1e-12);
      // Real multipliers: the frequency is exactly a half-integer (λ < 0) or an integer (λ > 0).
      const double expected_fraction = m.multiplier.real() < 0.0 ? 0.5 : 0.0;
      const double fr = m.frequency - std::floor(m.frequency);
      EXPECT_NEAR(fr, expected_fraction, 1e-12);
      if (r.lock_half_rev) {
        EXPECT_NEAR(m.frequency, 0.5, 1e-12);
      }
    }
  }
}

TEST(FlapStability, InstabilityBoundaryInAdvanceRatio) {
  // ν = 1, γ = 4…12, reverse flow included: the first μ with spectral radius 1. Accurate
  // integration and Hsu (52 steps, seed 004) must agree; the blade is stable just below and
  // unstable just above; the multipliers are real there. The table is in docs/theory/floquet.md.
  std::printf("gamma  split_mu lock  instability_mu | Hsu 52: split instability\n");
  for (double gamma : {4.0, 6.0, 8.0, 10.0, 12.0}) {
    Flap f{gamma, 1.0, 0.0, true};
    const Regimes r = regimes(f, monodromy);
    const Regimes rh = regimes(f, hsu52);
    std::printf("%5.1f  %7.4f  %s  %7.4f | %7.4f %7.4f\n", gamma, r.split_mu,
                r.lock_half_rev ? "1/2" : "1  ", r.instability_mu, rh.split_mu, rh.instability_mu);
    EXPECT_NEAR(rh.instability_mu, r.instability_mu, 0.01 * r.instability_mu);
    f.mu = r.instability_mu - 0.005;
    EXPECT_TRUE(floquet_stability(2, f.fn(), accurate(1e-9)).stable);
    f.mu = r.instability_mu + 0.005;
    const auto un = floquet_stability(2, f.fn(), accurate(1e-9));
    EXPECT_FALSE(un.stable);
    EXPECT_NEAR(un.modes[0].multiplier.imag(), 0.0, 1e-12);
    EXPECT_GT(std::abs(un.modes[0].multiplier), 1.0);
  }
}

}  // namespace
}  // namespace rotordyn::periodic
