// Seed 001 start-up estimates and azimuth-wise thrust-moment trim (seed 001 Eqs 1–2, 6–19).
#include "rotordyn/trim/seed001.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace rotordyn::trim {
namespace {

constexpr double kPi = std::numbers::pi;

// Linear section without stall (test-local): c_l = a α, c_d = c_d0.
class TestLinearAirfoil final : public airfoil::Airfoil {
 public:
  airfoil::Coefficients evaluate(double alpha, double) const override {
    return {2.0 * kPi * alpha, 0.008, 0.0};
  }
  double lift_slope_per_rad(double) const override { return 2.0 * kPi; }
  std::string name() const override { return "test-linear"; }
};

// Seed 001 Eqs (1)–(2), 150-kt sample: α_T = atan((870 + 220)/13 600) = 4.585° in the paper
// (exact arithmetic 4.582°), T = 13 644 lb; within 0.5 %. (Pounds used as consistent units.)
TEST(Seed001, StartUpEstimates150kt) {
  const auto s = seed001_start_up(13600.0, 0.0, 870.0, 220.0);
  EXPECT_NEAR(s.alpha_tpp_rad * 180.0 / kPi, 4.585, 0.005 * 4.585);
  EXPECT_NEAR(s.alpha_tpp_rad * 180.0 / kPi, 4.5823, 1e-3);
  EXPECT_NEAR(s.thrust_N, 13644.0, 0.005 * 13644.0);
}

// The seed 001 blade of the hsh example (R = 28 ft, e = 12.625 in, 5 blades, chord 18.25 in,
// −4° twist, 150 kt, v_i = 4.58 ft/s, α_T = 4.585°) in SI, with a linear airfoil: the
// thrust-moment iteration (Eqs 14–19 with the outer r̄_T loop) and Newton–Broyden on the same
// per-azimuth loads must agree.
TEST(Seed001, ThrustMomentTrimAgreesWithNewton) {
  const double ft = 0.3048;
  Seed001Blade b;
  b.radius_m = 28.0 * ft;
  b.hinge_offset_m = 12.625 * 0.0254;
  b.chord_m = 18.25 * 0.0254;
  b.linear_twist_rad = -4.0 * kPi / 180.0;
  b.reference_r_over_R = 0.7;  // seed 001 quotes pitch at 0.7R
  b.airfoil = std::make_shared<TestLinearAirfoil>();
  b.omega_rad_s = 222.0 * 2.0 * kPi / 60.0;
  b.airspeed_m_s = 150.0 * 0.514444;
  b.alpha_tpp_rad = 4.585 * kPi / 180.0;
  b.induced_velocity_m_s = 4.58 * ft;
  b.coning_rad = 4.0 * kPi / 180.0;
  b.density_kg_m3 = 1.225;
  Seed001Problem p;
  p.loads = b.function();
  p.num_blades = 5;
  p.thrust_arm_m = 0.7 * b.radius_m - b.hinge_offset_m;  // Eq. 5 start: thrust at 0.7R
  const double thrust_N = 13644.0 * 4.448222;
  TrimOptions opt;
  opt.tolerance = 1e-9;
  opt.max_iterations = 200;
  const TrimResult s = trim_thrust_moment_seed001(p, thrust_N, {0.1, 0.0, 0.0}, opt);
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_EQ(s.method, "seed001-thrust-moment");
  ASSERT_EQ(s.residuals.size(), 4u);
  EXPECT_EQ(s.residuals[3].name, "thrust");

  // Newton–Broyden on residuals (b T̄ − T, M_1c, M_1s) of the same loads.
  auto F = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    r.setZero(3);
    for (int k = 0; k < 36; ++k) {
      const double psi = 2.0 * kPi * k / 36;
      const double th = x[0] + x[1] * std::cos(psi) + x[2] * std::sin(psi);
      const AzimuthLoads l = p.loads(psi, th);
      r[0] += 5.0 * l.thrust_N / 36.0;
      r[1] += 2.0 * l.moment_Nm * std::cos(psi) / 36.0;
      r[2] += 2.0 * l.moment_Nm * std::sin(psi) / 36.0;
    }
    r[0] = (r[0] - thrust_N) / thrust_N;
    r[1] /= thrust_N * b.radius_m;
    r[2] /= thrust_N * b.radius_m;
    return true;
  };
  Eigen::VectorXd x0(3);
  x0 << 0.1, 0.0, 0.0;
  SolverOptions so;
  so.tolerance = 1e-12;
  so.unknown_scale = {0.1, 0.1, 0.1};
  const SolverResult n = solve_nonlinear(F, x0, so);
  ASSERT_TRUE(n.converged) << n.message;
  EXPECT_NEAR(s.controls.theta0_rad, n.x[0], 1e-7);
  EXPECT_NEAR(s.controls.theta1c_rad, n.x[1], 1e-7);
  EXPECT_NEAR(s.controls.theta1s_rad, n.x[2], 1e-7);
  // Forward flight needs forward (negative) θ1s to cancel the advancing-side lift.
  EXPECT_LT(s.controls.theta1s_rad, 0.0);
}

}  // namespace
}  // namespace rotordyn::trim
