// Validation (i) of issue 6: with very stiff blades the elastic rotor reproduces the rigid-blade
// rotor (rotor::RotorModel, kRigidFlap, same data). Reference: the rigid articulated blade's
// rotating flap frequency ν² = 1 + (3/2)(e/R)/(1 − e/R) for a uniform blade (Johnson,
// Helicopter Theory §9.2; issue 4's rigid-blade limit test) and the rigid model's periodic
// response and hub loads (docs/theory/rigid-blade.md, hub-loads.md).
#include <gtest/gtest.h>

#include <cmath>

#include "aero_test_util.hpp"
#include "rotordyn/aeroelastic/response.hpp"

namespace rotordyn::aeroelastic {
namespace {

using test::kDeg;

ElasticRotorSpec stiff_spec(int flap_modes) {
  ElasticRotorSpec s;
  s.rotor = test::uniform_rotor_spec();
  BladeStructureSpec b;
  b.beam = test::uniform_beam(1e4);
  b.modes.kind = blade::ModeSelectionRule::Kind::kByType;
  b.modes.per_type = {flap_modes, 0, 0, 0};
  s.blades = {b};
  s.root_moments = RootMoments::kHingeReaction;
  s.foreshortening = false;  // the rigid model's small-angle kinematics have none
  // The rigid rotor's blade has no section pitch inertia: without Eq. A10's propeller moment and
  // pitch inertia of the control pitch (tested in test_pitch_inertia.cpp).
  s.inertial_forcing = false;
  return s;
}

TEST(AeroelasticRigidLimit, StiffBladeFlapFrequencyIsTheRigidHingeValue) {
  const ElasticRotor r(stiff_spec(1));
  const double e = 0.25 / 5.0;
  const double nu2 = 1.0 + 1.5 * e / (1.0 - e);  // uniform rigid blade, hinge offset e
  EXPECT_NEAR(r.blade(0).frequency_per_rev(0) * r.blade(0).frequency_per_rev(0), nu2, 1e-4);
}

TEST(AeroelasticRigidLimit, ModalMassOfTheSampledShapesIsTheIdentity) {
  // The c.g. displacements sampled at the structural Gauss points carry the beam's kinetic
  // energy (beam_element.cpp), so Σ m P_k·P_l + I_cg φ_k φ_l dr = δ_kl for mass-normalised
  // modes (x_kᵀ M x_l = δ_kl, beam_modes.hpp).
  ElasticRotorSpec s = stiff_spec(1);
  s.blades[0].beam = test::uniform_beam(1.0);
  s.blades[0].beam.elements[3].cg_offset_m = 0.01;
  s.blades[0].beam.elements[5].pitch_rad = 0.2;
  s.blades[0].modes.kind = blade::ModeSelectionRule::Kind::kCount;
  s.blades[0].modes.count = 6;
  const ElasticRotor r(s);
  const ModalBlade& B = r.blade(0);
  const Eigen::VectorXd mw = B.g_mass_kg_m.cwiseProduct(B.g_weight_m);
  const Eigen::MatrixXd Mm =
      B.g_px.transpose() * mw.asDiagonal() * B.g_px +
      B.g_py.transpose() * mw.asDiagonal() * B.g_py +
      B.g_pz.transpose() * mw.asDiagonal() * B.g_pz +
      B.g_phi.transpose() * B.g_inertia_cg_kg_m.cwiseProduct(B.g_weight_m).asDiagonal() * B.g_phi;
  EXPECT_LT((Mm - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(AeroelasticRigidLimit, StiffBladeReproducesRigidRotorResponseAndHubLoads) {
  const ElasticRotor er(stiff_spec(1));
  const rotor::RotorModel rm(test::uniform_rotor_spec());
  const rotor::OperatingPoint op = test::forward_flight(0.3 * 200.0, 4.0 * kDeg);
  const rotor::Controls c{9.0 * kDeg, 1.5 * kDeg, -5.0 * kDeg};
  rotor::Workspace ws(rm);
  rotor::ResponseOptions ro;
  ro.tolerance = 1e-12;
  const rotor::RotorResponse rigid = rotor::solve_response(rm, op, c, ro, ws);
  ASSERT_TRUE(rigid.converged);
  ElasticResponseOptions eo;
  eo.azimuth_samples = 36;
  const ElasticRotorResponse el = solve_elastic_response(er, op, c, eo);
  ASSERT_TRUE(el.converged) << el.message;

  EXPECT_NEAR(el.lambda_i, rigid.lambda_i, 1e-4 * rigid.lambda_i);
  const ElasticBladeResponse& b = el.blades[0];
  const double beta_scale = std::abs(rigid.beta0_rad);
  EXPECT_NEAR(b.beta0_rad, rigid.beta0_rad, 1e-4 * beta_scale);
  EXPECT_NEAR(b.beta1c_rad, rigid.beta1c_rad, 1e-4 * beta_scale);
  EXPECT_NEAR(b.beta1s_rad, rigid.beta1s_rad, 1e-4 * beta_scale);
  std::printf("beta0 %.8f %.8f  1c %.8f %.8f  1s %.8f %.8f\n", b.beta0_rad, rigid.beta0_rad,
              b.beta1c_rad, rigid.beta1c_rad, b.beta1s_rad, rigid.beta1s_rad);

  // Hub loads at 0 and N/rev (all others cancel for 4 identical blades).
  const double f_scale = rigid.thrust_N;
  const double m_scale = rigid.torque_Nm;
  for (std::size_t comp = 0; comp < 6; ++comp) {
    const double scale = comp < 3 ? f_scale : m_scale;
    for (int n : {0, 4, 8}) {
      const auto& he = el.hub_harmonics[comp][static_cast<std::size_t>(n)];
      const auto& hr = rigid.hub_harmonics[comp][static_cast<std::size_t>(n)];
      std::printf("comp %zu n %d: %.6g %.6g | %.6g %.6g  (rel %.2e %.2e)\n", comp, n, he.cos,
                  hr.cos, he.sin, hr.sin, std::abs(he.cos - hr.cos) / scale,
                  std::abs(he.sin - hr.sin) / scale);
      EXPECT_NEAR(he.cos, hr.cos, 1e-4 * scale) << "component " << comp << " n " << n;
      EXPECT_NEAR(he.sin, hr.sin, 1e-4 * scale) << "component " << comp << " n " << n;
    }
  }
  EXPECT_NEAR(el.power_W, rigid.power_W, 1e-4 * rigid.power_W);
}

}  // namespace
}  // namespace rotordyn::aeroelastic

#include "rotordyn/aeroelastic/trim.hpp"

namespace rotordyn::aeroelastic {
namespace {

TEST(AeroelasticRigidLimit, StiffBladeWindTunnelTrimMatchesTheRigidRotorTrim) {
  // Wind-tunnel trim to C_T/σ = 0.08 and β1c = β1s = 0 (trim::trim_wind_tunnel) of the stiff
  // elastic rotor and of the rigid rotor with the same data: controls agree to 1e-4 rad.
  const ElasticRotor er(stiff_spec(1));
  const rotor::RotorModel rm(test::uniform_rotor_spec());
  trim::WindTunnelTrimSpec spec;
  spec.operating_point = test::forward_flight(0.25 * 200.0, 3.0 * kDeg);
  spec.thrust_value = 0.08;
  spec.initial = {8.0 * kDeg, 0.0, 0.0};
  spec.radius_m = rm.radius_m();
  spec.tip_speed_m_s = rm.tip_speed_m_s();
  spec.solidity = rm.solidity();
  rotor::Workspace ws(rm);
  rotor::ResponseOptions ro;
  ro.tolerance = 1e-12;
  const trim::TrimResult rigid = trim::trim_wind_tunnel(
      [&](const rotor::OperatingPoint& op, const rotor::Controls& c) {
        return rotor::evaluate(rm, op, c, ro, ws);
      },
      spec);
  ASSERT_TRUE(rigid.converged) << rigid.message;
  ElasticResponseOptions eo;
  eo.azimuth_samples = 36;
  const trim::TrimResult el = trim_elastic_wind_tunnel(er, spec, eo);
  ASSERT_TRUE(el.converged) << el.message;
  std::printf("rigid %.7f %.7f %.7f  elastic %.7f %.7f %.7f (%d evaluations)\n",
              rigid.controls.theta0_rad, rigid.controls.theta1c_rad, rigid.controls.theta1s_rad,
              el.controls.theta0_rad, el.controls.theta1c_rad, el.controls.theta1s_rad,
              el.evaluations);
  EXPECT_NEAR(el.controls.theta0_rad, rigid.controls.theta0_rad, 1e-4);
  EXPECT_NEAR(el.controls.theta1c_rad, rigid.controls.theta1c_rad, 1e-4);
  EXPECT_NEAR(el.controls.theta1s_rad, rigid.controls.theta1s_rad, 1e-4);
  EXPECT_NEAR(el.rotor.power_W, rigid.rotor.power_W, 1e-4 * rigid.rotor.power_W);
}

}  // namespace
}  // namespace rotordyn::aeroelastic

namespace rotordyn::aeroelastic {
namespace {

TEST(AeroelasticRigidLimit, RootCentrifugalForceInSeed002Units) {
  // No airloads (zero pitch, no twist, hover, c_d0 = 0): the radial root force is the centrifugal
  // force of the uniform blade, m0 Ω² (R² − e²)/2, i.e. (1 − (e/R)²)/2 = 0.49875 in m0Ω²R² (seed
  // 002 Figs 13–15 basis, line 249), e/R = 0.05.
  ElasticRotorSpec s;
  s.rotor = test::uniform_rotor_spec();
  s.rotor.linear_twist_rad = 0.0;
  s.rotor.inflow_model = rotor::InflowModel::kPrescribed;  // λ_i = 0
  airfoil::LinearAirfoilParams p;
  p.lift_slope_per_rad = 5.7;
  s.rotor.airfoils = airfoil::SpanwiseAirfoils(std::make_shared<airfoil::LinearAirfoil>(p));
  BladeStructureSpec b;
  b.beam = test::uniform_beam(1.0);
  s.blades = {b};
  const ElasticRotor r(s);
  EXPECT_DOUBLE_EQ(r.reference_mass_kg_m(), 10.0);
  const ElasticRotorResponse el = solve_elastic_response(r, test::forward_flight(0.0, 0.0), {});
  ASSERT_TRUE(el.converged) << el.message;
  const rotor::BladeRootLoads& root = el.blades[0].root[0];
  const auto nd = nondimensional_loads(r, {root.Fx_N, root.Fy_N, root.Fz_N, 0, 0, 0});
  EXPECT_NEAR(nd[0], 0.5 * (1.0 - 0.05 * 0.05), 1e-9);
  EXPECT_NEAR(el.thrust_N, 0.0, 1e-6);
}

}  // namespace
}  // namespace rotordyn::aeroelastic

namespace rotordyn::aeroelastic {
namespace {

TEST(AeroelasticRigidLimit, ForeshorteningCoriolisIsTheRigidFlapLagCoupling) {
  // Rigid articulated blade, lag equation I ζ'' + … + 2 I β β' = … (docs/theory/rigid-blade.md
  // Eq. R2; Johnson, Helicopter Theory §12.1). With the stiff blade's rigid-like modes
  // w = a_w (r − e) q_f, v = a_v (r − e) q_l (mass-normalised: a² I = 1), the modal form is
  // q_l'' ∋ −2 (a_w² / a_v) q_f q_f'.
  ElasticRotorSpec s = stiff_spec(1);
  s.blades[0].modes.per_type = {1, 1, 0, 0};
  const ElasticRotor r(s);
  const ModalBlade& B = r.blade(0);
  const int f = B.modes[0].kind == blade::BeamModeKind::kFlap ? 0 : 1, l = 1 - f;
  const int ne = static_cast<int>(s.blades[0].beam.elements.size());
  const double arm = 5.0 - 0.25;
  const double a_w =
      B.modes[static_cast<std::size_t>(f)].shape(blade::beam_node_dof(ne, blade::kDofW)) / arm;
  const double a_v =
      B.modes[static_cast<std::size_t>(l)].shape(blade::beam_node_dof(ne, blade::kDofV)) / arm;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2), qd = Eigen::VectorXd::Zero(2);
  q(f) = 0.3;
  qd(f) = -0.7;
  const Eigen::VectorXd N = foreshortening_coriolis(B, q, qd);
  const double expected = -2.0 * a_w * a_w / a_v * q(f) * qd(f);
  EXPECT_NEAR(N(l), expected, 1e-4 * std::abs(expected));
  EXPECT_NEAR(N(f), 0.0, 1e-6 * std::abs(expected));
  EXPECT_NEAR(qd.dot(N), 0.0, 1e-12 * std::abs(expected));  // workless
}

}  // namespace
}  // namespace rotordyn::aeroelastic
