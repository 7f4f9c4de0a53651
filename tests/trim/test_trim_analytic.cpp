// Wind-tunnel and free-flight trim on the analytic first-harmonic rotor (Johnson, Helicopter
// Theory ch. 5; seed 004 notes §1.4 [DERIVED] closed forms), docs/theory/trim.md.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/core/error.hpp"
#include "rotordyn/inflow/inflow.hpp"
#include "rotordyn/trim/first_harmonic.hpp"
#include "rotordyn/trim/trim.hpp"

namespace rotordyn::trim {
namespace {

constexpr double kPi = std::numbers::pi;

// Seed 004 Table 1 baseline (nondimensional) with an illustrative size R = 5.5 m, ΩR = 200 m/s
// (seed 004 notes §2: dimensional R, Ω are not given).
FirstHarmonicRotor seed004_rotor() {
  FirstHarmonicRotor r;
  r.num_blades = 4;
  r.radius_m = 5.5;
  r.tip_speed_m_s = 200.0;
  r.solidity = 0.1;
  r.lift_slope = 2.0 * kPi;
  r.cd0 = 0.0079;
  r.lock_number = 12.0;
  r.flap_frequency_per_rev = 1.1;
  return r;
}

RotorEvaluator analytic(const FirstHarmonicRotor& r) {
  return [r](const rotor::OperatingPoint& op, const rotor::Controls& u) {
    return evaluate_first_harmonic(r, op, u);
  };
}

// The strip-load quadrature reproduces the closed-form C_T (both from Johnson ch. 5).
TEST(FirstHarmonicRotor, QuadratureMatchesClosedFormThrust) {
  auto r = seed004_rotor();
  r.twist_rad = -0.14;
  const auto s = first_harmonic_state(r, 0.3, 0.01, {0.15, 0.02, -0.05});
  EXPECT_TRUE(s.converged);
  EXPECT_NEAR(s.CT_quadrature, s.CT, 1e-14);
  // Hover, ν = 1: β1c = −θ1s, β1s = θ1c (Johnson ch. 5, no forward speed).
  r.flap_frequency_per_rev = 1.0;
  const auto h = first_harmonic_state(r, 0.0, 0.0, {0.1, 0.02, -0.03});
  EXPECT_NEAR(h.beta1c, 0.03, 1e-14);
  EXPECT_NEAR(h.beta1s, 0.02, 1e-14);
}

// Wind-tunnel trim to C_T/σ = 0.08 with zero flapping at μ = 0.25, α_s = −2°: with β1c = β1s = 0
// the flap equations invert in closed form (seed 004 notes §1.4):
//   θ1s = −(8μ/3 θ0 − 2μλ)/(1 + 3μ²/2),  θ1c = (4μ/3) β0 / (1 + μ²/2),
//   C_T/(σa) = θ0/6 (1 + 3μ²/2) + μθ1s/4 − λ/4, λ from uniform momentum at the target C_T.
TEST(WindTunnelTrim, ZeroFlappingMatchesClosedFormInversion) {
  const auto rot = seed004_rotor();
  const double mu = 0.25, alpha = -2.0 * kPi / 180.0, ct_s = 0.08;
  WindTunnelTrimSpec spec;
  spec.operating_point.airspeed_m_s = mu * rot.tip_speed_m_s / std::cos(alpha);
  spec.operating_point.alpha_shaft_rad = alpha;
  spec.radius_m = rot.radius_m;
  spec.tip_speed_m_s = rot.tip_speed_m_s;
  spec.thrust_value = ct_s;
  spec.solidity = rot.solidity;
  spec.initial = {0.1, 0.0, 0.0};
  TrimOptions opt;
  opt.tolerance = 1e-12;
  const TrimResult t = trim_wind_tunnel(analytic(rot), spec, opt);
  ASSERT_TRUE(t.converged) << t.message;

  const double CT = ct_s * rot.solidity, sa = rot.solidity * rot.lift_slope;
  const double lam = inflow::uniform_momentum(CT, mu, mu * std::tan(alpha)).lambda;
  const double m2 = mu * mu, k = 1.0 + 1.5 * m2;
  const double theta0 = (CT / sa + lam / 4.0 - mu * (2.0 * mu * lam) / (4.0 * k)) /
                        (k / 6.0 - mu * (8.0 * mu / 3.0) / (4.0 * k));
  const double theta1s = -(8.0 * mu / 3.0 * theta0 - 2.0 * mu * lam) / k;
  const double nu2 = 1.21;
  const double beta0 = 12.0 / nu2 * (theta0 / 8.0 * (1.0 + m2) + mu * theta1s / 6.0 - lam / 6.0);
  const double theta1c = (4.0 * mu / 3.0) * beta0 / (1.0 + 0.5 * m2);
  EXPECT_NEAR(t.controls.theta0_rad, theta0, 1e-8);
  EXPECT_NEAR(t.controls.theta1c_rad, theta1c, 1e-8);
  EXPECT_NEAR(t.controls.theta1s_rad, theta1s, 1e-8);
  EXPECT_NEAR(t.rotor.beta0_rad, beta0, 1e-8);
  EXPECT_EQ(t.method, "newton-broyden");
  EXPECT_GE(t.evaluations, 4);
  ASSERT_EQ(t.residuals.size(), 3u);
  EXPECT_EQ(t.residuals[0].name, "CT_over_sigma");
  // Hub moments vanish with zero flapping: a moment-target trim to 0 gives the same controls.
  spec.moment_target = MomentTarget::kHubMoments;
  const TrimResult m = trim_wind_tunnel(analytic(rot), spec, opt);
  ASSERT_TRUE(m.converged) << m.message;
  EXPECT_NEAR(m.controls.theta1c_rad, theta1c, 1e-8);
  EXPECT_NEAR(m.controls.theta1s_rad, theta1s, 1e-8);
}

// An evaluator whose collective saturates (a stand-in for stall) cannot reach C_T/σ = 0.2:
// converged = false, a finite best iterate, and the thrust residual named in the message.
TEST(WindTunnelTrim, UnreachableTargetReportsResidual) {
  const auto rot = seed004_rotor();
  RotorEvaluator stalled = [rot](const rotor::OperatingPoint& op, const rotor::Controls& u) {
    rotor::Controls c = u;
    c.theta0_rad = 0.15 * std::tanh(u.theta0_rad / 0.15);  // thrust saturates
    return evaluate_first_harmonic(rot, op, c);
  };
  WindTunnelTrimSpec spec;
  spec.operating_point.airspeed_m_s = 40.0;
  spec.radius_m = rot.radius_m;
  spec.tip_speed_m_s = rot.tip_speed_m_s;
  spec.thrust_value = 0.2;
  spec.solidity = rot.solidity;
  spec.initial = {0.1, 0.0, 0.0};
  TrimOptions opt;
  opt.max_iterations = 30;
  const TrimResult t = trim_wind_tunnel(stalled, spec, opt);
  EXPECT_FALSE(t.converged);
  EXPECT_TRUE(std::isfinite(t.controls.theta0_rad));
  EXPECT_TRUE(std::isfinite(t.residual_norm));
  const auto bad = t.unconverged();
  ASSERT_FALSE(bad.empty());
  EXPECT_EQ(bad.front(), "CT_over_sigma");
  EXPECT_NE(t.message.find("CT_over_sigma"), std::string::npos);
}

FreeFlightTrimSpec seed004_vehicle(const FirstHarmonicRotor& rot, double mu) {
  FreeFlightTrimSpec spec;
  const double rho = 1.225, A = kPi * rot.radius_m * rot.radius_m;
  spec.helicopter.weight_N = 0.0032 * rho * A * rot.tip_speed_m_s * rot.tip_speed_m_s;  // C_W
  spec.helicopter.drag_area_m2 = 0.037 * rot.radius_m * rot.radius_m;                   // A/R²
  spec.helicopter.hub_height_m = 0.426 * rot.radius_m;                                  // h2/R
  spec.airspeed_m_s = mu * rot.tip_speed_m_s;
  spec.density_kg_m3 = rho;
  spec.radius_m = rot.radius_m;
  spec.tip_speed_m_s = rot.tip_speed_m_s;
  spec.lateral = false;  // seed 004: no side-force equation
  spec.initial = {0.09, 0.0, 0.0};
  return spec;
}

// Articulated rotor (ν = 1, no hub moment): the pitch balance forces H = 0, so the x balance
// gives tan α = D/W and the thrust T = √(W² + D²) exactly (seed 004 Eqs 6–8 with Q_Y = h H).
TEST(FreeFlightTrim, ArticulatedRotorClosedForm) {
  auto rot = seed004_rotor();
  rot.flap_frequency_per_rev = 1.0;
  auto spec = seed004_vehicle(rot, 0.3);
  spec.lateral = true;
  TrimOptions opt;
  opt.tolerance = 1e-11;
  const TrimResult t = trim_free_flight(analytic(rot), spec, opt);
  ASSERT_TRUE(t.converged) << t.message;
  const double W = spec.helicopter.weight_N;
  const double D =
      0.5 * 1.225 * spec.airspeed_m_s * spec.airspeed_m_s * spec.helicopter.drag_area_m2;
  EXPECT_NEAR(t.alpha_shaft_rad, std::atan(D / W), 1e-8);
  EXPECT_NEAR(t.rotor.thrust_N / std::hypot(W, D), 1.0, 1e-8);
  EXPECT_NEAR(t.rotor.hub_mean.Fx_N / W, 0.0, 1e-9);
  EXPECT_NEAR(t.phi_shaft_rad, 0.0 - 0.0, 0.05);  // only the small rotor side force
  EXPECT_EQ(t.unknown_names.size(), 5u);
}

// With a tail rotor the yaw balance gives T_tr l_tr = Q (x_h = 0), the tail thrust points to
// +y (advancing side), so the main rotor must lean to −y: φ_s < 0 (advancing side up).
TEST(FreeFlightTrim, TailRotorTorqueBalance) {
  auto rot = seed004_rotor();
  auto spec = seed004_vehicle(rot, 0.2);
  spec.lateral = true;
  TailRotor tr;
  tr.arm_m = 1.2 * rot.radius_m;
  tr.height_m = 0.3 * rot.radius_m;
  tr.model = TailRotorModel{0.18 * rot.radius_m, 200.0, 0.15, 2.0 * kPi};
  spec.helicopter.tail_rotor = tr;
  const TrimResult t = trim_free_flight(analytic(rot), spec, {});
  ASSERT_TRUE(t.converged) << t.message;
  EXPECT_TRUE(t.has_tail_rotor);
  EXPECT_NEAR(t.tail_rotor_thrust_N * tr.arm_m / t.rotor.torque_Nm, 1.0, 1e-12);
  EXPECT_GT(t.tail_rotor_thrust_N, 0.0);
  EXPECT_LT(t.phi_shaft_rad, 0.0);
  ASSERT_TRUE(t.tail_rotor_collective_rad.has_value());
  EXPECT_GT(*t.tail_rotor_collective_rad, 0.0);
  EXPECT_LT(*t.tail_rotor_collective_rad, 0.4);
}

// Seed 004 Fig. 5 trends with the seed's own (first-harmonic) trim, baseline of Table 1,
// μ = 0–0.35: θ0 falls then rises, α grows monotonically, θ1c and θ1s grow in magnitude
// (seed 004 L343). At μ = 0 the hover check of the notes: θ0 ≈ 6C_T/(σa) + 1.5λ_h... with
// the 0.75R collective and no twist θ0 = 6C_T/(σa) + (3/2)√(C_T/2) = 0.0906 rad.
TEST(FreeFlightTrim, Seed004Figure5Trends) {
  const auto rot = seed004_rotor();
  std::vector<double> th0, th1c, th1s, alpha;
  const std::vector<double> mus = {0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35};
  rotor::Controls guess{0.09, 0.0, 0.0};
  for (double mu : mus) {
    auto spec = seed004_vehicle(rot, mu);
    spec.initial = guess;
    const TrimResult t = trim_free_flight(analytic(rot), spec, {});
    ASSERT_TRUE(t.converged) << "mu = " << mu << ": " << t.message;
    guess = t.controls;
    th0.push_back(t.controls.theta0_rad);
    th1c.push_back(t.controls.theta1c_rad);
    th1s.push_back(t.controls.theta1s_rad);
    alpha.push_back(t.alpha_shaft_rad);
  }
  EXPECT_NEAR(th0[0], 6.0 * 0.0032 / (0.1 * 2.0 * kPi) + 1.5 * std::sqrt(0.0016), 1e-8);
  const auto imin = std::min_element(th0.begin(), th0.end()) - th0.begin();
  EXPECT_GT(imin, 0);
  EXPECT_LT(imin, static_cast<long>(mus.size()) - 1);
  for (std::size_t i = 1; i < mus.size(); ++i) {
    EXPECT_GT(alpha[i], alpha[i - 1]) << "mu = " << mus[i];
    if (i >= 2) {
      EXPECT_GT(std::abs(th1c[i]), std::abs(th1c[i - 1])) << "mu = " << mus[i];
      EXPECT_GT(std::abs(th1s[i]), std::abs(th1s[i - 1])) << "mu = " << mus[i];
    }
  }
}

// A first-harmonic approximation only changes the path of the Newton–Broyden trim, not its
// answer: the wind-tunnel trim of the seed 004 rotor with an approximation that is off by
// 10–20 % in γ, a and ν_β still reaches the closed-form inversion of
// ZeroFlappingMatchesClosedFormInversion (seed 004 notes §1.4) to 1e-8, and with the exact
// approximation the analytic trim is already the answer (one rotor evaluation).
TEST(WindTunnelTrim, FirstHarmonicApproximationKeepsTheAnswer) {
  const auto rot = seed004_rotor();
  const double mu = 0.25, alpha = -2.0 * kPi / 180.0, ct_s = 0.08;
  WindTunnelTrimSpec spec;
  spec.operating_point.airspeed_m_s = mu * rot.tip_speed_m_s / std::cos(alpha);
  spec.operating_point.alpha_shaft_rad = alpha;
  spec.radius_m = rot.radius_m;
  spec.tip_speed_m_s = rot.tip_speed_m_s;
  spec.thrust_value = ct_s;
  spec.solidity = rot.solidity;
  spec.initial = {0.1, 0.0, 0.0};
  TrimOptions opt;
  opt.tolerance = 1e-12;
  const TrimResult plain = trim_wind_tunnel(analytic(rot), spec, opt);
  ASSERT_TRUE(plain.converged) << plain.message;

  const double CT = ct_s * rot.solidity, sa = rot.solidity * rot.lift_slope;
  const double lam = inflow::uniform_momentum(CT, mu, mu * std::tan(alpha)).lambda;
  const double m2 = mu * mu, k = 1.0 + 1.5 * m2;
  const double theta0 = (CT / sa + lam / 4.0 - mu * (2.0 * mu * lam) / (4.0 * k)) /
                        (k / 6.0 - mu * (8.0 * mu / 3.0) / (4.0 * k));
  const double theta1s = -(8.0 * mu / 3.0 * theta0 - 2.0 * mu * lam) / k;
  const double beta0 = 12.0 / 1.21 * (theta0 / 8.0 * (1.0 + m2) + mu * theta1s / 6.0 - lam / 6.0);
  const double theta1c = (4.0 * mu / 3.0) * beta0 / (1.0 + 0.5 * m2);

  FirstHarmonicRotor off = rot;
  off.lock_number *= 0.8;
  off.lift_slope *= 1.1;
  off.flap_frequency_per_rev = 1.04;
  for (int mode = 1; mode <= 3; ++mode) {
    TrimOptions o = opt;
    o.approximation = off;
    o.guess_from_first_harmonic = (mode & 1) != 0;
    o.jacobian_from_first_harmonic = (mode & 2) != 0;
    const TrimResult t = trim_wind_tunnel(analytic(rot), spec, o);
    ASSERT_TRUE(t.converged) << "mode " << mode << ": " << t.message;
    EXPECT_NEAR(t.controls.theta0_rad, theta0, 1e-8) << "mode " << mode;
    EXPECT_NEAR(t.controls.theta1c_rad, theta1c, 1e-8) << "mode " << mode;
    EXPECT_NEAR(t.controls.theta1s_rad, theta1s, 1e-8) << "mode " << mode;
    EXPECT_LE(t.residual_norm, 1e-12);
  }
  TrimOptions exact = opt;
  exact.approximation = rot;
  const TrimResult e = trim_wind_tunnel(analytic(rot), spec, exact);
  ASSERT_TRUE(e.converged) << e.message;
  EXPECT_EQ(e.evaluations, 1);
  EXPECT_NEAR(e.controls.theta0_rad, theta0, 1e-8);
}

// The same for free flight (5 × 5 with side force) at μ = 0.3: with a 20 % wrong Lock number
// and ν_β = 1.15 instead of 1.1 in the approximation, the trim agrees with the plain trim
// (both converged to 1e-11 on the scaled residuals) to 1e-8 rad.
TEST(FreeFlightTrim, FirstHarmonicApproximationKeepsTheAnswer) {
  const auto rot = seed004_rotor();
  auto spec = seed004_vehicle(rot, 0.3);
  spec.lateral = true;
  TrimOptions opt;
  opt.tolerance = 1e-11;
  const TrimResult plain = trim_free_flight(analytic(rot), spec, opt);
  ASSERT_TRUE(plain.converged) << plain.message;
  FirstHarmonicRotor off = rot;
  off.lock_number *= 1.2;
  off.flap_frequency_per_rev = 1.15;
  opt.approximation = off;
  const TrimResult t = trim_free_flight(analytic(rot), spec, opt);
  ASSERT_TRUE(t.converged) << t.message;
  EXPECT_NEAR(t.controls.theta0_rad, plain.controls.theta0_rad, 1e-8);
  EXPECT_NEAR(t.controls.theta1c_rad, plain.controls.theta1c_rad, 1e-8);
  EXPECT_NEAR(t.controls.theta1s_rad, plain.controls.theta1s_rad, 1e-8);
  EXPECT_NEAR(t.alpha_shaft_rad, plain.alpha_shaft_rad, 1e-8);
  EXPECT_NEAR(t.phi_shaft_rad, plain.phi_shaft_rad, 1e-8);
}

// first_harmonic_approximation reads the seed 004 Table 1 rotor back from a blade-element model
// built from it (σ = 0.1, a = 2π, C_d0 = 0.0079, γ = 12, ν_β = 1.1; −8° linear twist added).
TEST(FirstHarmonicRotor, ApproximationOfARotorModel) {
  rotor::RotorSpec s;
  s.num_blades = 4;
  s.radius_m = 5.0;
  s.rotor_speed_rad_s = 40.0;
  s.chord_root_m = 0.1 * kPi * 5.0 / 4.0;  // σ = N c / (π R) = 0.1
  s.linear_twist_rad = -8.0 * kPi / 180.0;
  airfoil::LinearAirfoilParams p;
  p.lift_slope_per_rad = 2.0 * kPi;
  p.cd0 = 0.0079;
  s.airfoils = airfoil::SpanwiseAirfoils(std::make_shared<airfoil::LinearAirfoil>(p));
  s.mass_input = rotor::MassInput::kLockNumber;
  s.lock_number = 12.0;
  s.lock_density_kg_m3 = 1.225;
  s.flap_frequency_per_rev = 1.1;
  for (bool linear : {true, false}) {
    s.aero.linear_lift = linear;
    const rotor::RotorModel m(s);
    const FirstHarmonicRotor fh = first_harmonic_approximation(m, 1.225);
    EXPECT_EQ(fh.num_blades, 4);
    EXPECT_DOUBLE_EQ(fh.radius_m, 5.0);
    EXPECT_DOUBLE_EQ(fh.tip_speed_m_s, 200.0);
    EXPECT_NEAR(fh.solidity, 0.1, 1e-12);
    EXPECT_NEAR(fh.lift_slope, 2.0 * kPi, 1e-9);
    EXPECT_NEAR(fh.cd0, 0.0079, 1e-12);
    EXPECT_NEAR(fh.lock_number, 12.0, 1e-9);
    EXPECT_NEAR(fh.flap_frequency_per_rev, 1.1, 1e-9);
    EXPECT_NEAR(fh.twist_rad, -8.0 * kPi / 180.0, 1e-9);
  }
  EXPECT_THROW(first_harmonic_approximation(rotor::RotorModel(s), 0.0), InputError);
}

TEST(Trim, BadInputThrows) {
  const auto rot = seed004_rotor();
  WindTunnelTrimSpec spec;
  spec.radius_m = rot.radius_m;
  spec.tip_speed_m_s = rot.tip_speed_m_s;
  spec.thrust_value = 0.08;
  spec.solidity = 0.0;  // C_T/σ without σ
  EXPECT_THROW(trim_wind_tunnel(analytic(rot), spec), InputError);
  spec.solidity = 0.1;
  TrimOptions opt;
  opt.method = "secant";
  EXPECT_THROW(trim_wind_tunnel(analytic(rot), spec, opt), InputError);
  auto ff = seed004_vehicle(rot, 0.1);
  ff.airspeed_m_s = -5.0;
  EXPECT_THROW(trim_free_flight(analytic(rot), ff), InputError);
}

}  // namespace
}  // namespace rotordyn::trim
