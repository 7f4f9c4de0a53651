// Trim methods on lightly damped blades and in shallow descent (issue 5 goal "every method
// converges on at least 97 % of the study's physical cases"; docs/theory/trim.md, "The method
// study"): Anderson-accelerated marching (conventional and autopilot) against the plain methods
// and against parallel shooting, the Newton–Broyden globalisation, and the shallow-descent
// cases that the old vortex-ring rectangle refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/trim/first_harmonic.hpp"
#include "rotordyn/trim/trim.hpp"
#include "study_rotor.hpp"

namespace rotordyn::trim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// The study rotor (tests/trim/study_rotor.hpp), "hingeless" flap–lag–torsion blade ν_β = 1.12,
// ν_ζ = 0.7 with the given lag damping ratio, torsion ν_φ = 4 with 2 % damping (or the
// articulated flap blade ν_β = 1.04).
rotor::RotorSpec study_blade(double lag_damping_ratio, bool flap_lag_torsion = true) {
  return flap_lag_torsion ? rotordyn::trim::testing::study_rotor(1.12, true, 0.7, lag_damping_ratio)
                          : rotordyn::trim::testing::study_rotor(1.04);
}
using rotordyn::trim::testing::study_case;

using TrimRun = rotordyn::trim::testing::StudyTrimRun;

TrimRun trim_with(const rotor::RotorModel& m, rotor::ResponseMethod response,
                  const std::string& method, int anderson_depth, const WindTunnelTrimSpec& w,
                  int max_revolutions = 200) {
  rotordyn::trim::testing::StudyTrimSettings s;
  s.anderson_depth = anderson_depth;
  s.max_revolutions = max_revolutions;
  return rotordyn::trim::testing::study_trim(m, w, response, method, s);
}

// Hingeless blade with 0.1 % lag damping (transient e^{−2π·0.001·0.7} = 0.9956 per revolution),
// μ = 0.25, C_T/σ = 0.08, α_s = 2° (the study's --quick case). Plain autopilot: not periodic
// within 200 revolutions (the study's failure mode (a)). With Anderson acceleration (window 5)
// of the revolution map, the conventional and autopilot trims converge under the same strict
// periodicity test, agree with each other to 1e-8 rad (same RK4 physics and Nψ load samples),
// and with parallel shooting (seed 000C §C.4; same RK4 physics, loads averaged over every RK4
// step instead of the Nψ samples: 2.1e-6 rad measured in θ0, bound 5e-6); and they need far
// fewer revolutions than the
// plain autopilot was given.
TEST(TrimMarchingAnderson, LightlyDampedHingelessBladeTrims) {
  const rotor::RotorModel m(study_blade(0.001));
  const WindTunnelTrimSpec w = study_case(m, 0.25, 0.08, 2.0 * kDeg);
  const TrimRun plain = trim_with(m, rotor::ResponseMethod::kTimeIntegration, "autopilot", 0, w);
  EXPECT_FALSE(plain.result.converged);
  const TrimRun ap = trim_with(m, rotor::ResponseMethod::kTimeIntegration, "autopilot", 5, w);
  const TrimRun conv =
      trim_with(m, rotor::ResponseMethod::kTimeIntegration, "newton-broyden", 5, w);
  const TrimRun ps =
      trim_with(m, rotor::ResponseMethod::kHarmonicBalance, "parallel-shooting", 0, w);
  ASSERT_TRUE(ap.result.converged) << ap.result.message;
  ASSERT_TRUE(conv.result.converged) << conv.result.message;
  ASSERT_TRUE(ps.result.converged) << ps.result.message;
  const rotor::Controls& a = ap.result.controls;
  const rotor::Controls& c = conv.result.controls;
  const rotor::Controls& s = ps.result.controls;
  EXPECT_NEAR(a.theta0_rad, c.theta0_rad, 1e-8);
  EXPECT_NEAR(a.theta1c_rad, c.theta1c_rad, 1e-8);
  EXPECT_NEAR(a.theta1s_rad, c.theta1s_rad, 1e-8);
  EXPECT_NEAR(a.theta0_rad, s.theta0_rad, 5e-6);
  EXPECT_NEAR(a.theta1c_rad, s.theta1c_rad, 5e-6);
  EXPECT_NEAR(a.theta1s_rad, s.theta1s_rad, 5e-6);
  EXPECT_NEAR(ap.result.rotor.CT / m.solidity(), 0.08, 1e-9);
  EXPECT_LT(ap.result.revolutions, 100);
  EXPECT_LT(ap.revolution_equivalents, 0.5 * plain.revolution_equivalents);
  std::printf(
      "  0.1 %% lag damping: autopilot+AA %d revolutions (plain: %d, not converged), "
      "conventional+AA %.0f revolution-equivalents, parallel shooting %.0f\n",
      ap.result.revolutions, plain.result.revolutions, conv.revolution_equivalents,
      ps.revolution_equivalents);
}

// On a well-damped blade (articulated flap, where the plain methods converge) the accelerated
// methods return the plain methods' trim: same periodic solution, same criterion, to 1e-8 rad.
TEST(TrimMarchingAnderson, SameTrimAsPlainMarchingOnAWellDampedBlade) {
  const rotor::RotorModel m(study_blade(0.0, false));
  const WindTunnelTrimSpec w = study_case(m, 0.3, 0.08, 2.0 * kDeg);
  for (const char* method : {"newton-broyden", "autopilot"}) {
    const TrimRun p = trim_with(m, rotor::ResponseMethod::kTimeIntegration, method, 0, w);
    const TrimRun a = trim_with(m, rotor::ResponseMethod::kTimeIntegration, method, 5, w);
    ASSERT_TRUE(p.result.converged) << method << ": " << p.result.message;
    ASSERT_TRUE(a.result.converged) << method << ": " << a.result.message;
    EXPECT_NEAR(a.result.controls.theta0_rad, p.result.controls.theta0_rad, 1e-8) << method;
    EXPECT_NEAR(a.result.controls.theta1c_rad, p.result.controls.theta1c_rad, 1e-8) << method;
    EXPECT_NEAR(a.result.controls.theta1s_rad, p.result.controls.theta1s_rad, 1e-8) << method;
    EXPECT_LE(a.revolution_equivalents, 1.1 * p.revolution_equivalents) << method;
  }
}

// Shallow descent, μ = 0.05, α_s = −3°, C_T/σ = 0.06 (λ_c/λ_h ≈ −0.05, μ/λ_h ≈ 0.9): refused
// as vortex-ring state before the boundary was corrected (docs/theory/inflow.md); now every
// method trims it, and the harmonic-balance and Newton–Broyden trims (same response) agree.
TEST(TrimShallowDescent, IsTrimmedByMomentumInflow) {
  const rotor::RotorModel m(study_blade(0.0, false));
  const WindTunnelTrimSpec w = study_case(m, 0.05, 0.06, -3.0 * kDeg);
  const TrimRun hb =
      trim_with(m, rotor::ResponseMethod::kHarmonicBalance, "harmonic-balance", 0, w);
  const TrimRun nb = trim_with(m, rotor::ResponseMethod::kHarmonicBalance, "newton-broyden", 0, w);
  ASSERT_TRUE(hb.result.converged) << hb.result.message;
  ASSERT_TRUE(nb.result.converged) << nb.result.message;
  EXPECT_NEAR(hb.result.controls.theta0_rad, nb.result.controls.theta0_rad, 1e-7);
  EXPECT_LT(hb.result.rotor.lambda, 0.07);  // a normal-working-state inflow, not the fit's
  EXPECT_GT(hb.result.rotor.lambda, 0.0);
}

}  // namespace
}  // namespace rotordyn::trim
