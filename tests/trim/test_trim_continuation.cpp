// Continuation in airspeed (docs/theory/trim.md, "Continuation in airspeed"; issue 5 goal
// "every method converges on at least 97 % of the study's cases that have a physical trim ...
// failures are reported, never silent"): at high μ on a flap–lag–torsion blade the rotor
// response does not converge at the first-harmonic trim guess; the trim then solves at a
// fraction of the airspeed and steps it up. The answer is checked against an independent
// method (harmonic-balance trim of the same case), the cost against a direct solve, and a case
// without a physical trim must still fail with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/core/error.hpp"
#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/trim/first_harmonic.hpp"
#include "rotordyn/trim/trim.hpp"
#include "study_rotor.hpp"

namespace rotordyn::trim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// The study rotor (tests/trim/study_rotor.hpp) with its "lag-damper-10pct" flap–lag–torsion
// blade: ν_β = 1.04, ν_ζ = 0.3 with 10 % lag damping, torsion ν_φ = 4 with 2 % damping.
rotor::RotorSpec lag_damper_blade() {
  return rotordyn::trim::testing::study_rotor(1.04, true, 0.3, 0.10);
}
using rotordyn::trim::testing::study_case;

using TrimRun = rotordyn::trim::testing::StudyTrimRun;

TrimRun trim_with(const rotor::RotorModel& m, rotor::ResponseMethod response,
                  const std::string& method, const WindTunnelTrimSpec& w, bool continuation) {
  rotordyn::trim::testing::StudyTrimSettings s;
  s.continuation = continuation;
  return rotordyn::trim::testing::study_trim(m, w, response, method, s);
}

// μ = 0.35, C_T/σ = 0.10, α_s = +3° on the 10 % lag-damper blade (a study case, bench/
// trim_methods; Newton–Broyden on harmonic-balance responses). The first-harmonic trim guess
// (docs/theory/trim.md, "Solver cost"; textbook rotor without reverse flow) is where the
// harmonic-balance response does not converge, so the direct solve stops at its first
// evaluation. With continuation in airspeed the trim converges, and to the harmonic-balance
// trim of the same case (the simultaneous method, docs/theory/trim.md "Simultaneous
// harmonic-balance trim": another algorithm on the same response equations; both meet the trim
// tolerance 1e-8 on the scaled residuals, so the controls agree to ~1e-7 rad; bound 1e-6 rad).
TEST(TrimContinuation, TrimsWhereTheFirstHarmonicStartCannotBeEvaluated) {
  const rotor::RotorModel m(lag_damper_blade());
  const WindTunnelTrimSpec w = study_case(m, 0.35, 0.10, 3.0 * kDeg);
  const TrimRun direct =
      trim_with(m, rotor::ResponseMethod::kHarmonicBalance, "newton-broyden", w, false);
  EXPECT_FALSE(direct.result.converged);
  EXPECT_NE(direct.result.message.find("cannot be evaluated at the initial guess"),
            std::string::npos)
      << direct.result.message;
  EXPECT_TRUE(direct.result.continuation_fractions.empty());

  const TrimRun cont =
      trim_with(m, rotor::ResponseMethod::kHarmonicBalance, "newton-broyden", w, true);
  const TrimRun hb =
      trim_with(m, rotor::ResponseMethod::kHarmonicBalance, "harmonic-balance", w, true);
  ASSERT_TRUE(cont.result.converged) << cont.result.message;
  ASSERT_TRUE(hb.result.converged) << hb.result.message;
  EXPECT_TRUE(hb.result.continuation_fractions.empty());  // the direct solve converged
  ASSERT_GE(cont.result.continuation_fractions.size(), 2u);
  EXPECT_LT(cont.result.continuation_fractions.front(), 1.0);
  EXPECT_EQ(cont.result.continuation_fractions.back(), 1.0);
  EXPECT_NE(cont.result.message.find("continuation in airspeed"), std::string::npos);
  EXPECT_NEAR(cont.result.controls.theta0_rad, hb.result.controls.theta0_rad, 1e-6);
  EXPECT_NEAR(cont.result.controls.theta1c_rad, hb.result.controls.theta1c_rad, 1e-6);
  EXPECT_NEAR(cont.result.controls.theta1s_rad, hb.result.controls.theta1s_rad, 1e-6);
  // The trim is met at the full airspeed (not at a continuation stage's).
  EXPECT_NEAR(cont.result.rotor.mu, 0.35, 1e-12);
  EXPECT_NEAR(cont.result.rotor.CT / m.solidity(), 0.10, 1e-9);
  EXPECT_LT(std::abs(cont.result.rotor.beta1c_rad), 1e-8);
  EXPECT_LT(std::abs(cont.result.rotor.beta1s_rad), 1e-8);
  std::printf("  continuation: fractions");
  for (double f : cont.result.continuation_fractions) std::printf(" %.4g", f);
  std::printf("; %d evaluations, %.2f revolution-equivalents (direct: %d, %.2f)\n",
              cont.result.evaluations, cont.revolution_equivalents, direct.result.evaluations,
              direct.revolution_equivalents);
}

// The continuation's cost is counted: every stage's rotor evaluations and blade-equation
// evaluations are in the result and the workspace counter. On the same blade at the easier
// C_T/σ = 0.06 (same μ and α_s) the direct solve converges, without continuation; the
// continued hard case costs more than that direct solve and more than its own failed direct
// attempt (which it includes).
TEST(TrimContinuation, RevolutionsOfEveryStageAreCounted) {
  const rotor::RotorModel m(lag_damper_blade());
  const TrimRun easy = trim_with(m, rotor::ResponseMethod::kHarmonicBalance, "newton-broyden",
                                 study_case(m, 0.35, 0.06, 3.0 * kDeg), true);
  ASSERT_TRUE(easy.result.converged) << easy.result.message;
  EXPECT_TRUE(easy.result.continuation_fractions.empty());
  const WindTunnelTrimSpec hard = study_case(m, 0.35, 0.10, 3.0 * kDeg);
  const TrimRun failed =
      trim_with(m, rotor::ResponseMethod::kHarmonicBalance, "newton-broyden", hard, false);
  const TrimRun cont =
      trim_with(m, rotor::ResponseMethod::kHarmonicBalance, "newton-broyden", hard, true);
  ASSERT_TRUE(cont.result.converged) << cont.result.message;
  EXPECT_GT(cont.revolution_equivalents, easy.revolution_equivalents);
  EXPECT_GT(cont.revolution_equivalents, failed.revolution_equivalents);
  EXPECT_GT(cont.result.evaluations, easy.result.evaluations);
  EXPECT_GT(cont.result.evaluations, failed.result.evaluations);
  // At least one Newton–Broyden iteration per stage that converged.
  EXPECT_GE(cont.result.iterations, static_cast<int>(cont.result.continuation_fractions.size()));
}

// A target without a physical trim (as WindTunnelTrim.UnreachableTargetReportsResidual: the
// seed 004 textbook rotor, Johnson ch. 5, whose collective saturates at 0.15 rad, asked for
// C_T/σ = 0.2): the direct solve and every continuation stage fail; the result says so, names
// the unconverged residual and stays finite (never silent, never NaN).
TEST(TrimContinuation, NoPhysicalTrimStillFailsWithAMessage) {
  FirstHarmonicRotor rot;
  rot.num_blades = 4;
  rot.radius_m = 5.0;
  rot.tip_speed_m_s = 200.0;
  rot.solidity = 0.1;
  rot.lift_slope = 2.0 * kPi;
  rot.cd0 = 0.0079;
  rot.lock_number = 12.0;
  rot.flap_frequency_per_rev = 1.1;
  const RotorEvaluator stalled = [rot](const rotor::OperatingPoint& op, const rotor::Controls& u) {
    rotor::Controls c = u;
    c.theta0_rad = 0.15 * std::tanh(u.theta0_rad / 0.15);  // thrust saturates
    return evaluate_first_harmonic(rot, op, c);
  };
  WindTunnelTrimSpec spec;
  spec.operating_point.airspeed_m_s = 60.0;
  spec.radius_m = rot.radius_m;
  spec.tip_speed_m_s = rot.tip_speed_m_s;
  spec.thrust_value = 0.2;
  spec.solidity = rot.solidity;
  spec.initial = {0.1, 0.0, 0.0};
  TrimOptions opt;
  opt.max_iterations = 30;
  TrimOptions off = opt;
  off.airspeed_continuation = false;
  const TrimResult d = trim_wind_tunnel(stalled, spec, off);
  const TrimResult t = trim_wind_tunnel(stalled, spec, opt);
  EXPECT_FALSE(d.converged);
  EXPECT_FALSE(t.converged);
  EXPECT_FALSE(t.continuation_fractions.empty());
  EXPECT_GT(t.evaluations, d.evaluations);  // the stages were paid for
  EXPECT_TRUE(std::isfinite(t.controls.theta0_rad));
  EXPECT_TRUE(std::isfinite(t.residual_norm));
  const auto bad = t.unconverged();
  ASSERT_FALSE(bad.empty());
  EXPECT_EQ(bad.front(), "CT_over_sigma");
  EXPECT_NE(t.message.find("CT_over_sigma"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("continuation in airspeed did not converge"), std::string::npos)
      << t.message;
  std::printf("  no trim: %s\n", t.message.c_str());
}

TEST(TrimContinuation, BadOptionsThrow) {
  const RotorEvaluator none = [](const rotor::OperatingPoint&, const rotor::Controls&) {
    return rotor::RotorEvaluation{};
  };
  WindTunnelTrimSpec spec;
  spec.operating_point.airspeed_m_s = 60.0;
  spec.radius_m = 5.0;
  spec.tip_speed_m_s = 200.0;
  spec.thrust_value = 0.08;
  spec.solidity = 0.1;
  for (double f : {0.0, 1.0, -0.5}) {
    TrimOptions o;
    o.continuation_first_fraction = f;
    EXPECT_THROW(trim_wind_tunnel(none, spec, o), InputError) << f;
  }
  TrimOptions o;
  o.continuation_max_stages = 0;
  EXPECT_THROW(trim_wind_tunnel(none, spec, o), InputError);
}

}  // namespace
}  // namespace rotordyn::trim
