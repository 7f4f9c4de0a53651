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
