// Reverse flow with the textbook linear lift (AeroOptions::linear_lift) and full-quadrant
// angles. In the reverse-flow circle (r < −μ sin ψ on the retreating side, U_T < 0) the
// section sees the flow from its trailing edge: thin-airfoil theory gives a lift that
// reverses with U_T (Johnson, Helicopter Theory §5.2). A regression test: the lift once
// grew as a·(θ − φ) with φ ≈ ±π there, adding ~50% thrust at μ = 0.3.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rotor_test_util.hpp"

namespace rotordyn::rotor::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(RotorReverseFlow, LinearLiftSwitchMatchesTheLinearAirfoilModel) {
  // Two independent implementations of thin-airfoil reverse flow must agree: the rotor's
  // linear_lift switch and airfoil::LinearAirfoil (docs/theory/airfoil.md, reverse flow
  // α_r = α − π sgn α), both with c_l = a α_r and constant c_d = c_d0. μ = 0.35, α_s = 5°:
  // the reverse-flow circle reaches r/R = 0.35. (Before the fix the switch gave +50% C_T.)
  RotorSpec with_switch = seed004_spec(true);
  with_switch.aero.small_angles = false;
  with_switch.aero.reverse_flow = true;
  RotorSpec with_airfoil = with_switch;
  with_airfoil.aero.linear_lift = false;
  Controls c;
  c.theta0_rad = 8.0 * kDeg;
  c.theta1s_rad = -4.0 * kDeg;
  const RotorModel ms(with_switch), ma(with_airfoil);
  Workspace ws(ms), wa(ma);
  const ResponseOptions o;
  const RotorEvaluation es = evaluate(ms, flight(ms, 0.35, 5.0 * kDeg), c, o, ws);
  const RotorEvaluation ea = evaluate(ma, flight(ma, 0.35, 5.0 * kDeg), c, o, wa);
  ASSERT_TRUE(es.converged && ea.converged);
  // Same wrap rule (|α| > 90°) and the same coefficients: equal to solver precision.
  EXPECT_NEAR(es.CT, ea.CT, 1e-10);
  EXPECT_NEAR(es.hub_mean.Fx_N, ea.hub_mean.Fx_N, 1e-8 * ea.thrust_N);
  EXPECT_NEAR(es.beta1c_rad, ea.beta1c_rad, 1e-10);
}

TEST(RotorReverseFlow, LiftReversesInsideTheReverseFlowCircle) {
  // At ψ = 270°, r/R < μ the flow comes from the trailing edge: with positive pitch and
  // small U_P the section force is downward (Johnson §5.2). On the advancing side it is upward.
  RotorSpec s = seed004_spec(true);
  s.aero.small_angles = false;
  s.aero.reverse_flow = true;
  s.aero.radial_stations = 24;
  const RotorModel m(s);
  Workspace w(m);
  Controls c;
  c.theta0_rad = 24.0 * kDeg;  // high pitch: a clear reverse-flow down-load
  const RotorResponse r = solve_response(m, flight(m, 0.4, 0.0), c, ResponseOptions{}, w);
  ASSERT_TRUE(r.converged);
  const AirloadMap& map = r.airloads;
  const int j270 = (3 * map.azimuthal) / 4;
  ASSERT_NEAR(map.psi_rad[j270], 1.5 * std::numbers::pi, 1e-12);
  int inside = 0, outside = 0;
  for (int i = 0; i < map.radial; ++i) {
    const std::size_t k = static_cast<std::size_t>(j270) * map.radial + i;
    const double pitch_rad = map.alpha_rad[k] + std::atan2(map.up[k], map.ut[k]);
    if (map.ut[k] < 0.0 && std::abs(map.up[k]) < 0.25 * std::abs(map.ut[k]) &&
        pitch_rad > 0.3 + std::abs(map.up[k] / map.ut[k])) {
      // θ exceeds the inflow angle: the flow from the trailing edge pushes the plate down.
      EXPECT_LT(map.fz_N_m[k], 0.0) << "r/R = " << map.r_over_R[i];
      ++inside;
    }
    // The same station on the advancing side (ψ = 90°): ordinary flow from the leading edge
    // with 3° < α < 29° lifts up.
    const std::size_t k90 = static_cast<std::size_t>(map.azimuthal / 4) * map.radial + i;
    if (map.ut[k90] > 0.0 && map.alpha_rad[k90] > 0.05 && map.alpha_rad[k90] < 0.5) {
      EXPECT_GT(map.fz_N_m[k90], 0.0) << "r/R = " << map.r_over_R[i];
      ++outside;
    }
  }
  EXPECT_GT(inside, 0);
  EXPECT_GT(outside, 0);
}

}  // namespace
}  // namespace rotordyn::rotor::test
