// Uniform momentum inflow in axial descent (airspeed 0, climb speed < 0): the vortex-ring fit
// of seed 003 Eq. 3.6 (Leishman, Principles of Helicopter Aerodynamics, 2nd ed., §2.14:
// λ_i/λ_h = κ + k1 x + k2 x² + k3 x³ + k4 x⁴, x = λ_c/λ_h, κ = 1.15, k1 = −1.125, k2 = −1.372,
// k3 = −1.718, k4 = −0.655) for −2 ≤ x < 0 and momentum theory in the windmill-brake state
// (seed 003 Eq. 3.4) below (docs/theory/blade-element.md, "Inflow from the thrust").
#include <gtest/gtest.h>

#include <cmath>

#include "rotor_test_util.hpp"

namespace rotordyn::rotor {
namespace {

// Finds the descent speed with λ_c = x λ_h(C_T) at the converged thrust (fixed point on the
// climb speed) and returns that response.
RotorResponse descent_at(const RotorModel& m, double x, const ResponseOptions& o, Workspace& ws,
                         const Controls& c) {
  OperatingPoint op;
  RotorResponse r;
  double lh = 0.05;
  for (int it = 0; it < 60; ++it) {
    op.climb_speed_m_s = x * lh * m.tip_speed_m_s();
    r = solve_response(m, op, c, o, ws);
    EXPECT_TRUE(r.converged) << "fixed-point iteration " << it;
    const double next = std::sqrt(0.5 * r.CT);
    if (std::abs(next - lh) < 1e-14) break;
    lh = next;
  }
  op.climb_speed_m_s = x * lh * m.tip_speed_m_s();
  return solve_response(m, op, c, o, ws);
}

void check_descent(double x, double lambda_i_over_h, ResponseMethod method) {
  const RotorSpec s = test::seed004_spec(true);  // textbook: linear lift, small angles
  const RotorModel m(s);
  Workspace ws(m);
  ResponseOptions o;
  o.method = method;
  o.tolerance = 1e-12;
  o.inflow_tolerance = 1e-13;
  const Controls c{0.12, 0.0, 0.0};
  const RotorResponse r = descent_at(m, x, o, ws, c);
  ASSERT_TRUE(r.converged);
  const double lh = std::sqrt(0.5 * r.CT);  // λ_h consistent with the converged thrust
  const double lc = r.lambda - r.lambda_i;
  EXPECT_NEAR(lc / lh, x, 1e-9);
  EXPECT_NEAR(r.lambda_i / lh, lambda_i_over_h, 1e-8) << "x = " << x;
  // Steady thrust: hover blade-element closed form with the uniform λ (zero twist, linear
  // lift): C_T = (σa/2)(θ0/3 − λ/2) (Johnson, Helicopter Theory §2.4), and no azimuthal
  // variation of the thrust or the flapping.
  const double sa = m.solidity() * 2.0 * std::numbers::pi;
  EXPECT_NEAR(r.CT, 0.5 * sa * (c.theta0_rad / 3.0 - 0.5 * r.lambda), 1e-10);
  for (const HubLoads& h : r.hub_history) EXPECT_NEAR(h.Fz_N, r.thrust_N, 1e-9 * r.thrust_N);
  EXPECT_NEAR(r.beta1c_rad, 0.0, 1e-10);
  EXPECT_NEAR(r.beta1s_rad, 0.0, 1e-10);
}

// λ_c/λ_h = −1: fit value 1.15 + 1.125 − 1.372 + 1.718 − 0.655 = 1.966 (issue 3 brief).
TEST(RotorAxialDescent, VortexRingFitAtMinusOneHarmonicBalance) {
  check_descent(-1.0, 1.966, ResponseMethod::kHarmonicBalance);
}
TEST(RotorAxialDescent, VortexRingFitAtMinusOneTimeMarching) {
  check_descent(-1.0, 1.966, ResponseMethod::kTimeIntegration);
}
// λ_c/λ_h = −0.5: 1.15 + 0.5625 − 0.343 + 0.21475 − 0.0409375 = 1.5433125. (The windmill-brake
// branch, x < −2, is not exercised here: with linear lift and a moderate pitch the thrust at
// such descent rates gives λ_h ≥ σa·1.309/4 ≈ 0.2, far outside the model's range.)
TEST(RotorAxialDescent, VortexRingFitAtMinusHalf) {
  check_descent(-0.5, 1.5433125, ResponseMethod::kHarmonicBalance);
}

}  // namespace
}  // namespace rotordyn::rotor
