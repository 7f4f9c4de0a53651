// Validation against closed forms (issue 3, "Validation tests").
#include <gtest/gtest.h>

#include <cmath>

#include "rotor_test_util.hpp"

namespace rotordyn::rotor {
namespace {

// Hover, linear lift, uniform momentum inflow, no tip loss: combined blade-element/momentum
// theory gives θ(0.75R) = 6 C_T/(σa) + (3/2) √(C_T/2) for zero or linear twist (Johnson,
// Helicopter Theory §2.4.1; seed 004 notes §1.4 hover check; issue 3 validation list).
void check_hover_relation(double twist_rad, double theta0_rad) {
  RotorSpec s = test::seed004_spec(true);
  s.linear_twist_rad = twist_rad;
  s.inflow_model = InflowModel::kUniformMomentum;
  const RotorModel m(s);
  Workspace ws(m);
  ResponseOptions o;
  const RotorResponse r = solve_response(m, test::flight(m, 0.0), {theta0_rad, 0.0, 0.0}, o, ws);
  ASSERT_TRUE(r.converged);
  const double sa = 0.1 * 2.0 * std::numbers::pi;
  EXPECT_NEAR(theta0_rad, 6.0 * r.CT / sa + 1.5 * std::sqrt(r.CT / 2.0), 1e-6);
  // Momentum theory: λ_i = √(C_T/2) (seed 003 Eq. 3.3, μ_z = 0).
  EXPECT_NEAR(r.lambda_i, std::sqrt(r.CT / 2.0), 1e-9);
  // The closed-form thrust itself: C_T/(σa) = θ.75/6 − λ/4 with λ = √(C_T/2), solved as a
  // quadratic in √C_T — the thrust from blade integration must equal it.
  const double k = sa / 4.0 / std::sqrt(2.0);  // C_T = σaθ/6 − k √C_T
  const double sq = (-k + std::sqrt(k * k + 4.0 * sa * theta0_rad / 6.0)) / 2.0;
  EXPECT_NEAR(r.CT, sq * sq, 1e-10);
  EXPECT_NEAR(r.blade_element_CT, r.CT, 1e-12);
}

TEST(RotorHover, CollectiveMatchesMomentumBladeElementNoTwist) {
  check_hover_relation(0.0, 0.0906);  // seed 004 notes §1.4: θ0 ≈ 0.0906 rad for C_T = 0.0032
}

TEST(RotorHover, CollectiveMatchesMomentumBladeElementLinearTwist) {
  check_hover_relation(-10.0 * std::numbers::pi / 180.0, 0.12);
}

TEST(RotorHover, SeedFourHoverCheck) {
  // Seed 004 notes §1.4 [DERIVED]: C_T = 0.0032, σa = 0.2π → θ0 = 0.0906 rad.
  RotorSpec s = test::seed004_spec(true);
  const RotorModel m(s);
  Workspace ws(m);
  const RotorResponse r = solve_response(m, test::flight(m, 0.0), {0.0906, 0, 0}, {}, ws);
  EXPECT_NEAR(r.CT, 0.0032, 2e-5);
}

// Forward flight, textbook assumptions (linear lift, small angles, uniform inflow, no reverse
// flow, no tip loss, e = 0, flap spring ν_β = 1.1): harmonic balance with H = 1 must equal the
// first-harmonic closed form of Johnson, Helicopter Theory §5.4 (the equations of the seed 004
// notes §1.4 [DERIVED], re-derived with sympy including linear twist) to 1e-8.
struct FF {
  double mu, twist_deg;
};
class RotorForwardTextbook : public ::testing::TestWithParam<FF> {};

TEST_P(RotorForwardTextbook, FirstHarmonicClosedForm) {
  const FF p = GetParam();
  RotorSpec s = test::seed004_spec(true);
  s.linear_twist_rad = p.twist_deg * std::numbers::pi / 180.0;
  s.inflow_model = InflowModel::kPrescribed;
  s.prescribed_lambda_i = 0.03;
  const RotorModel m(s);
  Workspace ws(m);
  ResponseOptions o;
  o.harmonics = 1;
  o.tolerance = 1e-13;
  const double alpha = 0.05;  // forward shaft tilt
  const OperatingPoint op = test::flight(m, p.mu, alpha);
  const Controls c{0.11, 0.02, -0.05};
  // Start from the solution at other controls (warm start), so the Newton iteration has to
  // move: the closed-form seed would already be the answer.
  ASSERT_TRUE(solve_response(m, op, {0.05, -0.03, 0.04}, o, ws).converged);
  const RotorResponse r = solve_response(m, op, c, o, ws);
  EXPECT_GE(r.newton_iterations, 1);
  ASSERT_TRUE(r.converged);
  const double lambda = p.mu * std::tan(alpha) + 0.03;
  EXPECT_NEAR(r.lambda, lambda, 1e-14);
  // Closed form written out here (not the library's helper), Johnson §5.4:
  const double g = 12.0, nu2 = 1.21, mu = p.mu, m2 = mu * mu, tw = s.linear_twist_rad;
  Eigen::Matrix3d A;
  Eigen::Vector3d b;
  A << nu2, 0, 0, g * mu / 6, nu2 - 1, g / 8 * (1 + m2 / 2), 0, -g / 8 * (1 - m2 / 2), nu2 - 1;
  b << g * (c.theta0_rad / 8 * (1 + m2) + tw * (1.0 / 160 - m2 / 96) + mu * c.theta1s_rad / 6 -
            lambda / 6),
      g / 8 * (1 + m2 / 2) * c.theta1c_rad,
      g / 8 * (1 + 1.5 * m2) * c.theta1s_rad + g * mu / 3 * c.theta0_rad - g * mu / 4 * lambda;
  const Eigen::Vector3d beta = A.lu().solve(b);
  EXPECT_NEAR(r.beta0_rad, beta(0), 1e-8);
  EXPECT_NEAR(r.beta1c_rad, beta(1), 1e-8);
  EXPECT_NEAR(r.beta1s_rad, beta(2), 1e-8);
  // C_T/(σa) = θ0/6 (1 + 3μ²/2) − θ_tw μ²/16 + μθ1s/4 − λ/4 (twist zero at 0.75R).
  const double ct =
      0.2 * std::numbers::pi *
      (c.theta0_rad / 6 * (1 + 1.5 * m2) - tw * m2 / 16 + mu * c.theta1s_rad / 4 - lambda / 4);
  EXPECT_NEAR(r.blade_element_CT, ct, 1e-8);
  EXPECT_NEAR(r.CT, ct, 1e-8);
  // The library's seeding closed form agrees with the one written here.
  const auto fh =
      first_harmonic_flapping(g, 1.1, mu, lambda, c.theta0_rad, tw, c.theta1c_rad, c.theta1s_rad);
  EXPECT_NEAR(fh[0], beta(0), 1e-12);
  EXPECT_NEAR(fh[1], beta(1), 1e-12);
  EXPECT_NEAR(fh[2], beta(2), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Mu, RotorForwardTextbook,
                         ::testing::Values(FF{0.1, 0.0}, FF{0.2, 0.0}, FF{0.3, 0.0}, FF{0.3, -8.0},
                                           FF{0.0, -8.0}));

}  // namespace
}  // namespace rotordyn::rotor
