// Blade stability of the rotor model (rotor/stability.hpp) against the classical rigid flapping
// blade: hover exponents −γ/16 ± i√(ν² − (γ/16)²) per rev (seed 000 Paper B line 1913; Johnson,
// Helicopter Theory §5.x), and in forward flight the Floquet exponents of the periodic flap
// equation with the coefficients of Johnson, Helicopter Theory Eq. 5.x (e = 0, uniform inflow,
// no reverse flow):
//   β'' + (γ/8)(1 + (4/3) μ sin ψ) β' + [ν² + (γ/8)((4/3) μ cos ψ + μ² sin 2ψ)] β = forcing,
// which the blade-element model with linear lift and small angles reproduces term by term.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "../trim/study_rotor.hpp"
#include "rotor_test_util.hpp"
#include "rotordyn/periodic/floquet.hpp"
#include "rotordyn/rotor/stability.hpp"

namespace rotordyn::rotor {
namespace {

using test::flight;
using test::seed004_spec;

std::vector<std::complex<double>> sorted_exponents(const periodic::StabilityResult& r) {
  std::vector<std::complex<double>> e;
  for (const auto& m : r.modes) e.push_back(m.exponent);
  std::sort(e.begin(), e.end(), [](auto a, auto b) {
    return a.imag() != b.imag() ? a.imag() < b.imag() : a.real() < b.real();
  });
  return e;
}

struct Case {
  RotorModel model;
  OperatingPoint op;
  Controls controls{0.12, 0.0, 0.0};
  ResponseOptions options;
  RotorResponse response;
  explicit Case(double mu)
      : model([] {
          RotorSpec s = seed004_spec(true);
          s.inflow_model = InflowModel::kPrescribed;
          s.prescribed_lambda_i = 0.05;
          return s;
        }()) {
    op = flight(model, mu);
    Workspace ws(model);
    response = solve_response(model, op, controls, options, ws);
  }
};

// Hover: γ = 12, ν = 1.1 → η = −0.75 ± 0.80467i per rev; Floquet and constant-coefficient agree.
TEST(BladeStability, HoverMatchesClassicalFlapExponents) {
  Case c(0.0);
  ASSERT_TRUE(c.response.converged);
  const BladeStability s = blade_stability(c.model, c.op, c.controls, c.response, c.options, {});
  ASSERT_TRUE(s.time_invariant);
  ASSERT_TRUE(s.constant.has_value());
  const double g16 = 12.0 / 16.0, wd = std::sqrt(1.21 - g16 * g16);
  for (const auto* r : {&s.floquet, &*s.constant}) {
    ASSERT_EQ(r->modes.size(), 2u);
    const auto e = sorted_exponents(*r);
    EXPECT_NEAR(e[0].real(), -g16, 1e-6);
    EXPECT_NEAR(e[1].real(), -g16, 1e-6);
    EXPECT_NEAR(e[0].imag(), -wd, 1e-6);
    EXPECT_NEAR(e[1].imag(), wd, 1e-6);
    EXPECT_TRUE(r->stable);
    EXPECT_EQ(r->modes.front().dominant_label, "flap");
  }
}

// Forward flight μ = 0.3: the rotor blade's Floquet exponents equal those of the classical
// periodic flap equation above (Floquet of A(ψ) written out here).
TEST(BladeStability, ForwardFlightMatchesClassicalPeriodicFlapEquation) {
  for (double mu : {0.15, 0.3}) {
    Case c(mu);
    ASSERT_TRUE(c.response.converged);
    const BladeStability s = blade_stability(c.model, c.op, c.controls, c.response, c.options, {});
    EXPECT_FALSE(s.time_invariant);
    const double g = 12.0, nu2 = 1.21;
    const periodic::CoefficientMatrixFunction A = [&](double psi, Eigen::Ref<Eigen::MatrixXd> a) {
      a(0, 0) = 0.0;
      a(0, 1) = 1.0;
      a(1, 0) = -(nu2 + g / 8.0 * (4.0 / 3.0 * mu * std::cos(psi) + mu * mu * std::sin(2 * psi)));
      a(1, 1) = -g / 8.0 * (1.0 + 4.0 / 3.0 * mu * std::sin(psi));
    };
    const periodic::StabilityResult ref = periodic::floquet_stability(2, A, {});
    const auto e = sorted_exponents(s.floquet), r = sorted_exponents(ref);
    ASSERT_EQ(e.size(), 2u);
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(e[k].real(), r[k].real(), 1e-6) << "mu " << mu;
      EXPECT_NEAR(e[k].imag(), r[k].imag(), 1e-6) << "mu " << mu;
    }
    std::printf("  mu %.2f: blade %.6f%+.6fi, classical %.6f%+.6fi per rev\n", mu, e[1].real(),
                e[1].imag(), r[1].real(), r[1].imag());
  }
}

}  // namespace
}  // namespace rotordyn::rotor

namespace rotordyn::rotor {
namespace {

// The study's flap–lag–torsion blade with a 10 % lag damper (tests/trim/study_rotor.hpp; docs/
// theory/trim.md, "The method study") at μ = 0.15, α_s = +3°: reverse flow reaches stations up
// to x = 0.15, where U_T changes sign twice a revolution, so A(ψ) jumps there and the extrapolated
// integrator's error estimate stalls (docs/theory/floquet.md, "Rotor blade stability").
// Reference independent of the Floquet code: two RK4-marched trajectories of the NONLINEAR blade
// from the periodic state ± ε e_k; their difference δ decays by the least-stable multiplier's
// modulus per revolution once the other modes have died out (power iteration on the flow map),
// so Re η_max = ln(|δ_k+1| / |δ_k|) / 2π (Floquet: λ = e^{2πη}; Nayfeh & Mook, Nonlinear
// Oscillations §3.4).
TEST(BladeStability, NonSmoothAirloadsFallBackToHsuAndMatchThePerturbationDecay) {
  const RotorSpec spec = trim::testing::study_rotor(1.04, true, 0.3, 0.1);
  const RotorModel model(spec);
  OperatingPoint op;
  op.alpha_shaft_rad = 3.0 * std::numbers::pi / 180.0;
  op.airspeed_m_s = 0.15 * model.tip_speed_m_s() / std::cos(op.alpha_shaft_rad);
  const Controls controls{0.135, 0.01, -0.045};
  const ResponseOptions options;  // harmonic balance
  Workspace ws(model);
  const RotorResponse response = solve_response(model, op, controls, options, ws);
  ASSERT_TRUE(response.converged);
  const BladeStability st = blade_stability(model, op, controls, response, options, {});
  std::printf(
      "integrated error estimate %.3e; fallback %d, Hsu %d steps, change %.2e, "
      "max Re eta %.6f/rev\n",
      st.integrated_error_estimate, st.hsu_fallback, st.floquet.steps, st.floquet.error_estimate,
      st.floquet.max_decay_rate);
  EXPECT_TRUE(st.hsu_fallback);  // the integrated monodromy does not converge here
  EXPECT_TRUE(st.floquet.converged);
  EXPECT_LE(st.floquet.error_estimate, kHsuFallbackTolerance);

  // Perturbation decay of the nonlinear blade (RK4, 360 steps/rev).
  const BladeSystem sys(model, op, controls, response.lambda_i, options.hub_motion);
  const int n = model.num_dofs(), m = 2 * n;
  Eigen::VectorXd x0(m);
  for (int k = 0; k < n; ++k) {
    double q = 0.0, qd = 0.0;
    for (const Harmonic& h : response.dof_harmonics[static_cast<std::size_t>(k)]) {
      q += h.cos;  // ψ = 0: cos nψ = 1, sin nψ = 0
      qd += h.n * h.sin;
    }
    x0[k] = q;
    x0[n + k] = qd;
  }
  const double eps = 1e-5;
  Eigen::VectorXd xp = x0, xm = x0;
  xp.array() += eps;
  xm.array() -= eps;
  const int steps = 360;
  const double dpsi = 2.0 * std::numbers::pi / steps;
  Eigen::VectorXd k1(m), k2(m), k3(m), k4(m);
  // The least-stable mode is the lag pair at ≈ 0.3/rev: |δ| beats with its period (≈ 3.3 rev),
  // so the decay is read from the envelope, the maximum of |δ(ψ)| over all RK4 steps of a
  // 10-revolution window (three beat periods), in revolutions 20–30 and 50–60.
  double window_max[2] = {0.0, 0.0};
  for (int j = 0; j < 60 * steps; ++j) {
    const double psi = (j % steps) * dpsi;
    for (Eigen::VectorXd* x : {&xp, &xm}) {
      sys.derivative(psi, *x, k1);
      sys.derivative(psi + 0.5 * dpsi, *x + 0.5 * dpsi * k1, k2);
      sys.derivative(psi + 0.5 * dpsi, *x + 0.5 * dpsi * k2, k3);
      sys.derivative(psi + dpsi, *x + dpsi * k3, k4);
      *x += dpsi / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    const int rev = j / steps;
    const double d = (xp - xm).norm();
    if (rev >= 20 && rev < 30) window_max[0] = std::max(window_max[0], d);
    if (rev >= 50) window_max[1] = std::max(window_max[1], d);
  }
  const double rate = std::log(window_max[1] / window_max[0]) / (30.0 * 2.0 * std::numbers::pi);
  // Reference accuracy: the envelope of a 10-revolution window (measured 1.5e-4/rev apart).
  std::printf("perturbation decay %.6f/rev, Floquet (Hsu fallback) %.6f/rev\n", rate,
              st.floquet.max_decay_rate);
  EXPECT_NEAR(st.floquet.max_decay_rate, rate, 5e-4);
}

}  // namespace
}  // namespace rotordyn::rotor
