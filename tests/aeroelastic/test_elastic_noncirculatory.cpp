// Noncirculatory (apparent-mass) airloads of the elastic rotor (issue 6 item 1;
// docs/theory/aeroelastic-rotor.md, "Noncirculatory (apparent-mass) airloads"): Theodorsen's
// noncirculatory lift and moment about the quarter chord (NACA Report 496; Bisplinghoff, Ashley
// & Halfman, Aeroelasticity §5-6; docs/theory/blade-element.md Eqs NC1–NC3) with the elastic
// kinematics, the q'' terms moved to the left-hand side, (I + M_a) q'' = rhs.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "aero_test_util.hpp"
#include "rotordyn/aeroelastic/gazelle.hpp"
#include "rotordyn/aeroelastic/propulsive_trim.hpp"
#include "rotordyn/aeroelastic/response.hpp"
#include "rotordyn/aeroelastic/trim.hpp"

namespace rotordyn::aeroelastic {
namespace {

using test::kDeg;
constexpr double kPi = std::numbers::pi;

// The stiff articulated blade of test_rigid_limit.cpp (EI, GJ, EA × 1e4, one flap mode,
// foreshortening off, hinge-reaction root moments), with the noncirculatory airloads on.
ElasticRotorSpec stiff_spec() {
  ElasticRotorSpec s;
  s.rotor = test::uniform_rotor_spec();
  s.rotor.aero.noncirculatory = true;
  BladeStructureSpec b;
  b.beam = test::uniform_beam(1e4);
  b.modes.kind = blade::ModeSelectionRule::Kind::kByType;
  b.modes.per_type = {1, 0, 0, 0};
  s.blades = {b};
  s.root_moments = RootMoments::kHingeReaction;
  s.foreshortening = false;
  // The rigid rotor's blade has no section pitch inertia: without Eq. A10's propeller moment and
  // pitch inertia of the control pitch (tested in test_pitch_inertia.cpp).
  s.inertial_forcing = false;
  return s;
}

// (1) Stiff-blade limit: the rigid rotor with the same noncirculatory model (rotor::RotorModel,
// kRigidFlap, small angles, blade-element.md NC1–NC3: its flap equation (I_b − G_ββ/Ω²) β'' =
// rhs) is the reference, as StiffBladeReproducesRigidRotorResponseAndHubLoads (tolerance 1e-4).
TEST(AeroelasticNoncirculatory, StiffBladeReproducesRigidRotorWithApparentMass) {
  const ElasticRotor er(stiff_spec());
  rotor::RotorSpec rs = test::uniform_rotor_spec();
  rs.aero.noncirculatory = true;
  const rotor::RotorModel rm(rs);
  const rotor::RotorModel rm_off(test::uniform_rotor_spec());
  const rotor::OperatingPoint op = test::forward_flight(0.3 * 200.0, 4.0 * kDeg);
  const rotor::Controls c{9.0 * kDeg, 1.5 * kDeg, -5.0 * kDeg};
  rotor::ResponseOptions ro;
  ro.tolerance = 1e-12;
  rotor::Workspace ws(rm), ws_off(rm_off);
  const rotor::RotorResponse rigid = rotor::solve_response(rm, op, c, ro, ws);
  const rotor::RotorResponse rigid_off = rotor::solve_response(rm_off, op, c, ro, ws_off);
  ASSERT_TRUE(rigid.converged && rigid_off.converged);
  ElasticResponseOptions eo;
  eo.azimuth_samples = 36;
  const ElasticRotorResponse el = solve_elastic_response(er, op, c, eo);
  ASSERT_TRUE(el.converged) << el.message;

  const ElasticBladeResponse& b = el.blades[0];
  const double beta_scale = std::abs(rigid.beta0_rad);
  std::printf("beta0 %.8f %.8f  1c %.8f %.8f  1s %.8f %.8f (off: %.8f %.8f %.8f)\n", b.beta0_rad,
              rigid.beta0_rad, b.beta1c_rad, rigid.beta1c_rad, b.beta1s_rad, rigid.beta1s_rad,
              rigid_off.beta0_rad, rigid_off.beta1c_rad, rigid_off.beta1s_rad);
  EXPECT_NEAR(el.lambda_i, rigid.lambda_i, 1e-4 * rigid.lambda_i);
  EXPECT_NEAR(b.beta0_rad, rigid.beta0_rad, 1e-4 * beta_scale);
  EXPECT_NEAR(b.beta1c_rad, rigid.beta1c_rad, 1e-4 * beta_scale);
  EXPECT_NEAR(b.beta1s_rad, rigid.beta1s_rad, 1e-4 * beta_scale);
  // The test can tell: the noncirculatory loads move the flapping by more than the tolerance.
  EXPECT_GT(std::abs(rigid.beta1s_rad - rigid_off.beta1s_rad), 10.0 * 1e-4 * beta_scale);

  const double f_scale = rigid.thrust_N, m_scale = rigid.torque_Nm;
  double moved = 0.0;
  for (std::size_t comp = 0; comp < 6; ++comp) {
    const double scale = comp < 3 ? f_scale : m_scale;
    for (int n : {0, 4, 8}) {
      const auto& he = el.hub_harmonics[comp][static_cast<std::size_t>(n)];
      const auto& hr = rigid.hub_harmonics[comp][static_cast<std::size_t>(n)];
      const auto& ho = rigid_off.hub_harmonics[comp][static_cast<std::size_t>(n)];
      std::printf("comp %zu n %d: %.6g %.6g | %.6g %.6g  (rel %.2e %.2e; nc effect %.2e)\n", comp,
                  n, he.cos, hr.cos, he.sin, hr.sin, std::abs(he.cos - hr.cos) / scale,
                  std::abs(he.sin - hr.sin) / scale,
                  std::hypot(hr.cos - ho.cos, hr.sin - ho.sin) / scale);
      moved = std::max(moved, std::hypot(hr.cos - ho.cos, hr.sin - ho.sin) / scale);
      EXPECT_NEAR(he.cos, hr.cos, 1e-4 * scale) << "component " << comp << " n " << n;
      EXPECT_NEAR(he.sin, hr.sin, 1e-4 * scale) << "component " << comp << " n " << n;
    }
  }
  EXPECT_GT(moved, 1e-3);
  std::printf("power %.3f %.3f W (off %.3f W)\n", el.power_W, rigid.power_W, rigid_off.power_W);
  EXPECT_NEAR(el.power_W, rigid.power_W, 1e-4 * rigid.power_W);
}

// (2) Closed form: hover, prescribed uniform inflow, textbook aerodynamics (small angles, linear
// lift, c_d = 0, no tip loss), articulated stiff blade. U_T θ̇ = 0 and U̇_P = (r − e)β̈, so the
// only noncirculatory term is the apparent mass −ρπ(c²/4)(r − e)β̈ (Theodorsen's L_nc,
// Bisplinghoff et al. §5-6), and the flap equation (Johnson, Helicopter Theory §9.2, rigid
// blade with offset e and root cut-out r_c) is
//   (I_b + I_nc) β'' + C β' + I_b ν² β = const,
//   I_b = m(R − e)³/3,  I_nc = ρπ(c²/4)[(R − e)³ − (r_c − e)³]/3,
//   C = ½ ρ a c R⁴ ∫_{x_c}^1 x (x − e/R)² dx,  ν² = 1 + (3/2)(e/R)/(1 − e/R),
// eigenvalues s = [−C/I_b ± i √(4(1 + I_nc/I_b) ν² − (C/I_b)²)] / (2(1 + I_nc/I_b)).
TEST(AeroelasticNoncirculatory, HoverFlapEigenvaluesCarryTheApparentMassInertia) {
  ElasticRotorSpec s = stiff_spec();
  airfoil::LinearAirfoilParams p;
  p.lift_slope_per_rad = 5.7;
  s.rotor.airfoils = airfoil::SpanwiseAirfoils(std::make_shared<airfoil::LinearAirfoil>(p));
  s.rotor.inflow_model = rotor::InflowModel::kPrescribed;
  s.rotor.linear_twist_rad = 0.0;
  const ElasticRotor r(s);
  const rotor::OperatingPoint op = test::forward_flight(0.0, 0.0);
  const FlowState flow = make_flow_state(r, op, {0.1, 0.0, 0.0}, 0.04);
  const ElasticBladeSystem sys(r, 0, flow);
  Eigen::MatrixXd A(2, 2);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2);
  for (int j = 0; j < 2; ++j) {  // central differences (the hover system is linear in x)
    Eigen::VectorXd xp = x0, xm = x0, fp(2), fm(2);
    xp(j) += 1e-4;
    xm(j) -= 1e-4;
    sys.derivative(0.3, xp, fp);
    sys.derivative(0.3, xm, fm);
    A.col(j) = (fp - fm) / 2e-4;
  }
  const double tr = A.trace(), det = A.determinant();
  const std::complex<double> s_fit =
      0.5 * tr + std::sqrt(std::complex<double>(0.25 * tr * tr - det));

  const double R = 5.0, e = 0.25, rc = 0.5, c = 0.3, rho = 1.225, a = 5.7, m = 10.0;
  const double xe = e / R, xc = rc / R;
  const double Ib = m * std::pow(R - e, 3) / 3.0;
  const double Inc = rho * kPi * c * c / 4.0 * (std::pow(R - e, 3) - std::pow(rc - e, 3)) / 3.0;
  auto prim = [&](double x) {
    return std::pow(x, 4) / 4.0 - 2.0 * xe * std::pow(x, 3) / 3.0 + xe * xe * x * x / 2.0;
  };
  const double Cb = 0.5 * rho * a * c * std::pow(R, 4) * (prim(1.0) - prim(xc)) / Ib;
  const double nu2 = 1.0 + 1.5 * xe / (1.0 - xe);
  auto root = [&](double ma) {
    return std::complex<double>(-Cb, std::sqrt(4.0 * (1.0 + ma) * nu2 - Cb * Cb)) /
           (2.0 * (1.0 + ma));
  };
  const std::complex<double> with = root(Inc / Ib), without = root(0.0);
  std::printf(
      "s fit %.8f %+.8fi, closed form %.8f %+.8fi (without I_nc %.8f %+.8fi), "
      "I_nc/I_b %.4e\n",
      s_fit.real(), std::abs(s_fit.imag()), with.real(), with.imag(), without.real(),
      without.imag(), Inc / Ib);
  EXPECT_NEAR(s_fit.real(), with.real(), 1e-5 * std::abs(with.real()));
  EXPECT_NEAR(std::abs(s_fit.imag()), with.imag(), 1e-5 * with.imag());
  // The apparent mass is resolved: it changes the decay rate by I_nc/I_b = 0.87 %.
  EXPECT_GT(std::abs(s_fit.real() - without.real()), 500.0 * 1e-5 * std::abs(with.real()));
}

// The implicit solve: q'' of derivative() satisfies the modal equations (A1) with the
// noncirculatory loads completed by that same q'' (blade_azimuth_loads with qdd), and
// blade_azimuth_loads without qdd uses it (Gazelle, 5 modes, forward flight, Drees inflow so
// that λ' ≠ 0, θ1c/θ1s so that θ_c', θ_c'' ≠ 0).
TEST(AeroelasticNoncirculatory, ImplicitAccelerationsSatisfyTheModalEquations) {
  GazelleRotorOptions g;
  g.modal_damping_ratio = 0.01;
  ElasticRotorSpec sp = gazelle_elastic_rotor_spec(g);
  sp.rotor.aero.noncirculatory = true;
  sp.rotor.inflow_model = rotor::InflowModel::kDrees;
  const ElasticRotor r(sp);
  const ModalBlade& B = r.blade(0);
  const int n = B.mode_count();
  const FlowState flow =
      make_flow_state(r, test::gazelle_flight(r, 0.3), test::gazelle_controls, 0.02);
  ASSERT_NE(flow.kx, 0.0);
  Eigen::VectorXd q(n), qd(n);
  for (int k = 0; k < n; ++k) q(k) = 0.01 * (k + 1) * (k % 2 ? -1 : 1), qd(k) = 0.003 * (n - k);
  const double psi = 1.1;
  const ElasticBladeSystem sys(r, 0, flow);
  Eigen::VectorXd x(2 * n), xdot(2 * n);
  x << q, qd;
  sys.derivative(psi, x, xdot);
  const Eigen::VectorXd qdd = xdot.tail(n);
  const BladeAzimuthLoads full = blade_azimuth_loads(r, 0, flow, psi, q, qd, &qdd);
  ASSERT_EQ(full.apparent_mass.rows(), n);
  // Residual of q'' + (C/Ω) q' + 2G q' + ν² q − N_fs − Q0 = Q(q, q', q'')/Ω² (Eqs A1, A10).
  const Eigen::VectorXd res = B.mass * qdd + B.damping * qd + 2.0 * B.coriolis * qd +
                              B.stiffness * q - foreshortening_coriolis(B, q, qd) -
                              undeformed_inertial_forcing(B, flow.controls, psi) -
                              B.offset_forcing - full.generalized_force;
  std::printf("|q''| %.4e, |M_a q''| %.4e, residual %.2e\n", qdd.norm(),
              (full.apparent_mass * qdd).norm(), res.norm());
  EXPECT_LT(res.norm(), 1e-12 * qdd.norm());
  // The apparent mass matters here (else the residual test would be empty).
  EXPECT_GT((full.apparent_mass * qdd).norm(), 1e-4 * qdd.norm());
  // M_a is −∂(Q/Ω²)/∂q'' of the completed loads (linear in q'': differences are exact to
  // rounding), with lag, torsion and the a.c. offset of the Gazelle's modes in play.
  double ma_err = 0.0;
  for (int m = 0; m < n; ++m) {
    Eigen::VectorXd qdd1 = qdd;
    qdd1(m) += 1.0;
    const BladeAzimuthLoads l1 = blade_azimuth_loads(r, 0, flow, psi, q, qd, &qdd1);
    ma_err =
        std::max(ma_err, (full.generalized_force - l1.generalized_force - full.apparent_mass.col(m))
                             .cwiseAbs()
                             .maxCoeff());
  }
  std::printf("max |M_a| %.4e, difference check %.2e\n", full.apparent_mass.cwiseAbs().maxCoeff(),
              ma_err);
  EXPECT_LT(ma_err, 1e-10 * full.apparent_mass.cwiseAbs().maxCoeff());
  const BladeAzimuthLoads implicit = blade_azimuth_loads(r, 0, flow, psi, q, qd, nullptr);
  EXPECT_NEAR(implicit.thrust_N, full.thrust_N, 1e-12 * std::abs(full.thrust_N));
  EXPECT_NEAR(implicit.aerodynamic_power_W, full.aerodynamic_power_W,
              1e-12 * std::abs(full.aerodynamic_power_W));
  EXPECT_LT((modal_accelerations(r, 0, flow, psi, q, qd) - qdd).norm(), 1e-14 * qdd.norm());
}

// (3) Energy balance (docs/theory/aeroelastic-rotor.md Eq. A6) with the noncirculatory loads:
// mean shaft power = −mean airload power + damper power, as EnergyBalanceOverARevolution
// (test_gazelle.cpp), Gazelle μ = 0.09, lag damper + 1 % modal damping, HB H = 16; 1e-6.
TEST(AeroelasticNoncirculatory, EnergyBalanceOverARevolution) {
  GazelleRotorOptions g;
  g.modal_damping_ratio = 0.01;
  ElasticRotorSpec sp = gazelle_elastic_rotor_spec(g);
  sp.rotor.aero.noncirculatory = true;
  const ElasticRotor r(sp);
  ElasticResponseOptions o;
  o.method = ResponseMethod::kHarmonicBalance;
  o.harmonic_balance.harmonics = 16;
  const ElasticRotorResponse s =
      solve_elastic_response(r, test::gazelle_flight(r, 0.09), test::gazelle_controls, o);
  ASSERT_TRUE(s.converged) << s.message;
  // − the power the prescribed control pitch puts into the twist (Eq. A10, aeroelastic-rotor.md
  // §5).
  const double balance = -s.aerodynamic_power_W + s.damper_power_W - s.pitch_inertia_power_W;
  std::printf("shaft power %.6f W, -aero + damper %.6f W (damper %.3f W), rel %.2e\n", s.power_W,
              balance, s.damper_power_W, std::abs(balance - s.power_W) / s.power_W);
  EXPECT_GT(s.damper_power_W, 0.0);
  EXPECT_NEAR(s.power_W, balance, 1e-6 * std::abs(s.power_W));
}

// (4) FEM in time (8 × 5th order) and harmonic balance (H = 24) agree to 1e-6 with the
// noncirculatory loads (issue 6; FiniteElementsInTimeAgreeWithHarmonicBalance, Gazelle
// μ = 0.09, below the root cut-out so the airloads are smooth in ψ).
TEST(AeroelasticNoncirculatory, FiniteElementsInTimeAgreeWithHarmonicBalance) {
  ElasticRotorSpec sp = gazelle_elastic_rotor_spec();
  sp.rotor.aero.noncirculatory = true;
  const ElasticRotor r(sp);
  const rotor::OperatingPoint op = test::gazelle_flight(r, 0.09);
  const ElasticRotorResponse a = solve_elastic_response(r, op, test::gazelle_controls, {});
  ElasticResponseOptions hb;
  hb.method = ResponseMethod::kHarmonicBalance;
  hb.harmonic_balance.harmonics = 24;
  const ElasticRotorResponse b = solve_elastic_response(r, op, test::gazelle_controls, hb);
  ASSERT_TRUE(a.converged && b.converged) << a.message << b.message;
  const double lambda = std::abs(a.lambda_i - b.lambda_i) / b.lambda_i;
  const double modal =
      (a.blades[0].q - b.blades[0].q).cwiseAbs().maxCoeff() / b.blades[0].q.cwiseAbs().maxCoeff();
  double force = 0.0, moment = 0.0;
  for (std::size_t j = 0; j < a.hub_history.size(); ++j) {
    const auto x = a.hub_history[j].as_array(), y = b.hub_history[j].as_array();
    for (std::size_t c = 0; c < 3; ++c) force = std::max(force, std::abs(x[c] - y[c]) / b.thrust_N);
    for (std::size_t c = 3; c < 6; ++c)
      moment = std::max(moment, std::abs(x[c] - y[c]) / b.torque_Nm);
  }
  std::printf("lambda %.2e modal %.2e force %.2e moment %.2e\n", lambda, modal, force, moment);
  EXPECT_LT(lambda, 1e-6);
  EXPECT_LT(modal, 1e-6);
  EXPECT_LT(force, 1e-6);
  EXPECT_LT(moment, 1e-6);
}

// Wind-tunnel trim (C_T/σ = 0.064, β1c = β1s = 0 at the tip, μ = 0.3, α_s = 3°): the pitch-rate
// lift ρπ(c²/4) U_T θ̇ acts as a cyclic advanced by 90° of relative size (c/R)/3, so the trimmed
// lateral cyclic moves by Δθ1c ≈ −(c/R) θ1s/3/(1 + μ²/2) (blade-element.md, "Noncirculatory
// loads", measured there +0.12° on the rigid rotor). That holds for blades stiff in torsion:
// the stiff uniform rotor and the Gazelle with GJ × 100, within 15 %. (With the Gazelle's own
// GJ the noncirculatory pitch-damping moment −ρπ(c³/8) U_T θ̇ twists the blade at 1/rev and the
// shift reverses, −0.24°: docs/theory/aeroelastic-rotor.md.)
void expect_lateral_cyclic_shift(ElasticRotorSpec sp, double c_over_R) {
  trim::TrimResult t[2];
  for (int nc = 0; nc < 2; ++nc) {
    sp.rotor.aero.noncirculatory = nc == 1;
    const ElasticRotor r(sp);
    trim::WindTunnelTrimSpec spec;
    spec.operating_point = test::forward_flight(0.3 * r.rotor().tip_speed_m_s(), 3.0 * kDeg);
    spec.thrust_value = 0.064;
    spec.initial = {8.0 * kDeg, 0.0, 0.0};
    spec.radius_m = r.rotor().radius_m();
    spec.tip_speed_m_s = r.rotor().tip_speed_m_s();
    spec.solidity = r.rotor().solidity();
    t[nc] = trim_elastic_wind_tunnel(r, spec);
    ASSERT_TRUE(t[nc].converged) << t[nc].message;
  }
  const double d1c = t[1].controls.theta1c_rad - t[0].controls.theta1c_rad;
  const double estimate = -c_over_R * t[0].controls.theta1s_rad / 3.0 / (1.0 + 0.5 * 0.3 * 0.3);
  std::printf("theta1s %.4f deg: d theta1c %.4f deg, estimate %.4f deg; d theta0 %.4f deg\n",
              t[0].controls.theta1s_rad / kDeg, d1c / kDeg, estimate / kDeg,
              (t[1].controls.theta0_rad - t[0].controls.theta0_rad) / kDeg);
  EXPECT_NEAR(d1c, estimate, 0.15 * std::abs(estimate));
}

TEST(AeroelasticNoncirculatory, WindTunnelTrimShiftsTheLateralCyclicOfTorsionallyStiffBlades) {
  ElasticRotorSpec uniform = stiff_spec();
  expect_lateral_cyclic_shift(uniform, 0.3 / 5.0);
  ElasticRotorSpec gazelle = gazelle_elastic_rotor_spec();
  for (auto& e : gazelle.blades[0].beam.elements) e.gj_Nm2 *= 100.0;
  expect_lateral_cyclic_shift(gazelle, 1.17 / 17.5);  // seed 002 Table 1 chord and radius
}

// Coupled propulsive trim of the Gazelle at seed 002's μ = 0.338 (line 249; as
// PropulsiveTrim.GazelleTrimsToResidualsBelow1e4OfTheWeight) with the noncirculatory airloads:
// converges to residuals below 1e-4 of W (W R for moments; deck trim_conv_crit, line 655). The
// changes against the circulatory-only trim are printed (docs/theory/aeroelastic-rotor.md).
TEST(AeroelasticNoncirculatory, GazellePropulsiveTrimConverges) {
  auto trim = [](bool nc, double& seconds) {
    GazelleRotorOptions g;
    g.clockwise = true;
    ElasticRotorSpec sp = gazelle_elastic_rotor_spec(g);
    sp.rotor.aero.noncirculatory = nc;
    const ElasticRotor r(sp);
    PropulsiveTrimSpec s;
    s.helicopter = gazelle_helicopter();
    s.airspeed_m_s = 0.338 * r.rotor().tip_speed_m_s();
    const auto t0 = std::chrono::steady_clock::now();
    PropulsiveTrimResult t = trim_propulsive(r, s);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return t;
  };
  double s_off = 0.0, s_on = 0.0;
  const PropulsiveTrimResult off = trim(false, s_off), on = trim(true, s_on);
  for (const PropulsiveTrimResult* t : {&off, &on}) {
    ASSERT_TRUE(t->trim.converged) << t->trim.message;
    for (const auto& res : t->trim.residuals) EXPECT_LE(std::abs(res.scaled), 1e-4) << res.name;
  }
  const trim::TrimResult &a = off.trim, &b = on.trim;
  auto line = [](const char* label, const PropulsiveTrimResult& p, double sec) {
    const trim::TrimResult& t = p.trim;
    std::printf(
        "%s alpha_s %.4f phi_s %.4f th0 %.4f th1c %.4f th1s %.4f deg, P %.3f kW (%.3f s, %d "
        "evals)\n",
        label, t.alpha_shaft_rad / kDeg, t.phi_shaft_rad / kDeg, t.controls.theta0_rad / kDeg,
        t.controls.theta1c_rad / kDeg, t.controls.theta1s_rad / kDeg, p.main_rotor_power_W / 1e3,
        sec, t.evaluations);
  };
  line("off:", off, s_off);
  line("on: ", on, s_on);
  std::printf("d th0 %.4f d th1c %.4f d th1s %.4f deg, dP %.3f %%\n",
              (b.controls.theta0_rad - a.controls.theta0_rad) / kDeg,
              (b.controls.theta1c_rad - a.controls.theta1c_rad) / kDeg,
              (b.controls.theta1s_rad - a.controls.theta1s_rad) / kDeg,
              100.0 * (on.main_rotor_power_W / off.main_rotor_power_W - 1.0));
}

}  // namespace
}  // namespace rotordyn::aeroelastic
