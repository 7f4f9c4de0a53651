// Span modifiers (damage, seed 002 §IV.2) and the root and section extensions of the beam
// blade (δ3 pitch link, lag damper, teetering root, tension-axis offset): exact identities and
// closed-form rigid-blade limits (docs/theory/beam-element.md).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/blade/section_modifiers.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {
namespace {

BeamSection section(double length, double ei, double gj, double ea) {
  BeamSection s;
  s.length_m = length;
  s.mass_kg_m = 1.0;
  s.ei_flap_Nm2 = ei;
  s.ei_lag_Nm2 = 3.0 * ei;
  s.gj_Nm2 = gj;
  s.ea_N = ea;
  s.km1_m = 0.02;
  s.km2_m = 0.06;
  s.cg_offset_m = 0.01;
  return s;
}

BeamBlade uniform(int n, double root, double tip, const BeamSection& s, BeamRootType type) {
  BeamBlade b;
  b.root_radius_m = root;
  BeamSection e = s;
  e.length_m = (tip - root) / n;
  b.elements.assign(n, e);
  b.root.type = type;
  return b;
}

std::vector<double> per_rev(const BeamBlade& b, double omega, int n) {
  std::vector<double> f;
  for (const BeamMode& m : beam_modes(b, omega, n)) f.push_back(m.frequency_rad_s);
  return f;
}

// Halving mass and every stiffness over the whole blade leaves ω² = (stiffness + Ω² mass
// terms)/mass unchanged: every term of K is linear in EI, GJ, EA or m, and M is linear in m.
TEST(SectionModifiers, HalvingMassAndStiffnessEverywhereKeepsFrequencies) {
  const BeamBlade b =
      uniform(6, 0.1, 1.0, section(1.0, 0.01, 0.002, 50.0), BeamRootType::kHingeless);
  SpanModifier m;
  m.r_start_m = 0.1;
  m.r_end_m = 1.0;
  m.scale.mass = m.scale.ei_flap = m.scale.ei_lag = m.scale.gj = m.scale.ea = 0.5;
  const BeamBlade h = apply_modifiers(b, {m});
  ASSERT_EQ(h.elements.size(), b.elements.size());
  const auto f0 = per_rev(b, 1.0, 8), f1 = per_rev(h, 1.0, 8);
  for (std::size_t k = 0; k < f0.size(); ++k) EXPECT_NEAR(f1[k] / f0[k], 1.0, 1e-9) << k;
}

// With the centrifugal terms taken from the undamaged mass (the named seed-reproduction
// option), halving mass and stiffness doubles the Ω² part of K relative to M: the blade then
// has exactly the frequencies of the unmodified blade at rotor speed √2 Ω.
TEST(SectionModifiers, UndamagedCentrifugalMassActsAsFasterRotation) {
  const BeamBlade b =
      uniform(6, 0.1, 1.0, section(1.0, 0.01, 0.002, 50.0), BeamRootType::kHingeless);
  SpanModifier m;
  m.r_start_m = 0.1;
  m.r_end_m = 1.0;
  m.scale.mass = m.scale.ei_flap = m.scale.ei_lag = m.scale.gj = m.scale.ea = 0.5;
  m.centrifugal_mass = CentrifugalMass::kUndamaged;
  const auto f1 = per_rev(apply_modifiers(b, {m}), 1.0, 8);
  const auto f2 = per_rev(b, std::sqrt(2.0), 8);
  for (std::size_t k = 0; k < f1.size(); ++k) EXPECT_NEAR(f1[k] / f2[k], 1.0, 1e-9) << k;
}

// A range whose ends fall inside elements splits them there; exactly the parts inside are
// scaled, the blade keeps its span.
TEST(SectionModifiers, SplitsElementsAtRangeEnds) {
  const BeamBlade b =
      uniform(4, 0.0, 1.0, section(1.0, 0.01, 0.002, 50.0), BeamRootType::kHingeless);
  SpanModifier m;
  m.r_start_m = 0.3;
  m.r_end_m = 0.8;
  m.scale.ei_flap = 0.25;
  m.scale.mass = 0.5;
  const BeamBlade d = apply_modifiers(b, {m});
  ASSERT_EQ(d.elements.size(), 6u);  // 0-0.25, 0.25-0.3, 0.3-0.5, 0.5-0.75, 0.75-0.8, 0.8-1
  const double lengths[6] = {0.25, 0.05, 0.2, 0.25, 0.05, 0.2};
  const bool scaled[6] = {false, false, true, true, true, false};
  for (int e = 0; e < 6; ++e) {
    EXPECT_NEAR(d.elements[e].length_m, lengths[e], 1e-12) << e;
    EXPECT_DOUBLE_EQ(d.elements[e].ei_flap_Nm2, scaled[e] ? 0.0025 : 0.01) << e;
    EXPECT_DOUBLE_EQ(d.elements[e].mass_kg_m, scaled[e] ? 0.5 : 1.0) << e;
    EXPECT_DOUBLE_EQ(d.elements[e].ei_lag_Nm2, 0.03) << e;
  }
  EXPECT_NEAR(d.tip_radius_m(), 1.0, 1e-12);
  // A range on existing boundaries splits nothing.
  m.r_start_m = 0.5;
  m.r_end_m = 1.0;
  EXPECT_EQ(apply_modifiers(b, {m}).elements.size(), 4u);
}

// Seed 002 line 219 and 241: EI_y, EI_z, GJ and mass halved on the outboard 10% (Damage 1).
TEST(SectionModifiers, Seed002DamageDefinition) {
  const SpanModifier d = seed002_damage(5.334, 0.1);
  EXPECT_NEAR(d.r_start_m, 0.9 * 5.334, 1e-12);
  EXPECT_NEAR(d.r_end_m, 5.334, 1e-12);
  EXPECT_EQ(d.scale.mass, 0.5);
  EXPECT_EQ(d.scale.ei_flap, 0.5);
  EXPECT_EQ(d.scale.ei_lag, 0.5);
  EXPECT_EQ(d.scale.gj, 0.5);
  EXPECT_EQ(d.scale.ea, 1.0);
  EXPECT_EQ(d.centrifugal_mass, CentrifugalMass::kModified);
}

TEST(SectionModifiers, BadInputThrows) {
  const BeamBlade b =
      uniform(4, 0.1, 1.0, section(1.0, 0.01, 0.002, 50.0), BeamRootType::kHingeless);
  SpanModifier m;
  m.r_start_m = 0.05;  // inboard of the root
  m.r_end_m = 0.5;
  EXPECT_THROW(apply_modifiers(b, {m}), InputError);
  m.r_start_m = 0.6;  // end before start
  EXPECT_THROW(apply_modifiers(b, {m}), InputError);
  m.r_start_m = 0.2;
  m.r_end_m = 1.2;  // beyond the tip
  EXPECT_THROW(apply_modifiers(b, {m}), InputError);
  m.r_end_m = 0.5;
  m.scale.gj = -1.0;
  EXPECT_THROW(apply_modifiers(b, {m}), InputError);
}

// ---- root and section extensions of the beam blade (beam_modes.hpp, beam_element.hpp) ----

// A very stiff articulated blade is a rigid flap–pitch pair: flap about the hinge (I_β =
// ∫m(r−e)², K_β = Ω²∫m r(r−e)) and rigid pitch (I_φ = ∫m k_m²; k_m1 = k_m2 removes the
// propeller moment) joined by the pitch link ½K_φ(φ + K_Pβ β)². Its two eigenvalues, and the
// pitch-down-with-flap-up sense of δ3 (φ → −K_Pβ β as K_φ → ∞).
TEST(BeamRoot, PitchFlapCouplingRigidLimit) {
  const double e = 0.1, R = 1.0, km = 0.05, kphi = 0.02, kpb = 0.5;
  BeamSection s = section(1.0, 1e4, 1e4, 1e6);
  s.km1_m = s.km2_m = km;
  s.cg_offset_m = 0.0;
  BeamBlade b = uniform(4, e, R, s, BeamRootType::kArticulated);
  b.root.pitch_spring_Nm_rad = kphi;
  b.root.pitch_flap_coupling = kpb;
  const double i_beta = std::pow(R - e, 3) / 3.0;
  const double k_beta = (R * R * R / 3.0 - e * R * R / 2.0) - (e * e * e / 3.0 - e * e * e / 2.0);
  const double i_phi = (R - e) * 2.0 * km * km;  // k_m² = k_m1² + k_m2²
  Eigen::Matrix2d k, m;
  k << k_beta + kphi * kpb * kpb, kphi * kpb, kphi * kpb, kphi;
  m << i_beta, 0.0, 0.0, i_phi;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> exact(k, m);
  std::vector<double> fe;
  for (const BeamMode& mode : beam_modes(b, 1.0, 4))
    if (mode.kind != BeamModeKind::kLag) fe.push_back(mode.eigenvalue_rad2_s2);
  ASSERT_GE(fe.size(), 2u);
  EXPECT_NEAR(fe[0] / exact.eigenvalues()(0), 1.0, 1e-4);
  EXPECT_NEAR(fe[1] / exact.eigenvalues()(1), 1.0, 1e-4);
  b.root.pitch_spring_Nm_rad = 1e3;  // nearly rigid pitch link
  for (const BeamMode& mode : beam_modes(b, 1.0, 3)) {
    if (mode.kind != BeamModeKind::kFlap) continue;
    const double ratio =
        mode.shape(beam_node_dof(0, kDofPhi)) / mode.shape(beam_node_dof(0, kDofWs));
    EXPECT_NEAR(ratio, -kpb, 1e-3);
  }
}

// Rigid lag mode of a stiff articulated blade: mass-normalised v'² = 1/I_ζ, so the damper
// gives ζ = c / (2 I_ζ ω) with I_ζ = ∫m(r−e)² (single-DOF damped oscillator).
TEST(BeamRoot, LagDamperModalDampingRigidLimit) {
  const double e = 0.1, R = 1.0, c = 0.01;
  BeamSection s = section(1.0, 1e4, 1e4, 1e6);
  s.cg_offset_m = 0.0;
  BeamBlade b = uniform(4, e, R, s, BeamRootType::kArticulated);
  b.root.pitch_spring_Nm_rad = 1.0;
  b.root.lag_damper_Nms_rad = c;
  const double i_zeta = std::pow(R - e, 3) / 3.0;
  const std::vector<BeamMode> modes = beam_modes(b, 1.0, 4);
  int lag = 0;
  for (const BeamMode& m : modes) {
    if (m.kind == BeamModeKind::kLag) {
      EXPECT_NEAR(m.lag_damper_damping_ratio / (c / (2.0 * i_zeta * m.frequency_rad_s)), 1.0, 1e-4);
      ++lag;
    } else {
      EXPECT_LT(m.lag_damper_damping_ratio, 1e-8);  // flap and pitch do not move the lag hinge
    }
  }
  EXPECT_EQ(lag, 1);
}

// Teetering: a rigid blade pair rocking about the rotor centre has ν = 1 exactly
// (K = Ω²∫m r², I = ∫m r²), whatever the rigid hub radius; the collective (coning) flap modes
// are those of the cantilever at the hub radius when flap is uncoupled (e_g = 0, θ = 0).
TEST(BeamRoot, TeeteringRigidLimitAndCollectiveModes) {
  BeamSection stiff = section(1.0, 1e4, 1e4, 1e6);
  stiff.cg_offset_m = 0.0;
  BeamBlade t = uniform(4, 0.15, 1.0, stiff, BeamRootType::kTeetering);
  t.root.pitch_spring_Nm_rad = 1.0;
  const std::vector<BeamMode> rigid = beam_modes(t, 1.0, 3);
  ASSERT_FALSE(rigid.empty());
  EXPECT_EQ(rigid[0].symmetry, BeamModeSymmetry::kTeeter);
  EXPECT_EQ(rigid[0].kind, BeamModeKind::kFlap);
  EXPECT_NEAR(rigid[0].frequency_per_rev, 1.0, 1e-4);
  EXPECT_NEAR(rigid[0].shape(beam_node_dof(0, kDofW)),
              0.15 * rigid[0].shape(beam_node_dof(0, kDofWs)), 1e-12);

  BeamSection soft = section(1.0, 0.01, 0.002, 50.0);
  soft.cg_offset_m = 0.0;
  BeamBlade teeter = uniform(6, 0.15, 1.0, soft, BeamRootType::kTeetering);
  teeter.root.pitch_spring_Nm_rad = 0.1;
  BeamBlade clamped = teeter;
  clamped.root.type = BeamRootType::kHingeless;
  std::vector<double> coll, cant;
  for (const BeamMode& m : beam_modes(teeter, 1.0, 12))
    if (m.symmetry == BeamModeSymmetry::kCollective && m.kind == BeamModeKind::kFlap)
      coll.push_back(m.frequency_rad_s);
  for (const BeamMode& m : beam_modes(clamped, 1.0, 12))
    if (m.kind == BeamModeKind::kFlap) cant.push_back(m.frequency_rad_s);
  ASSERT_GE(coll.size(), 2u);
  ASSERT_GE(cant.size(), 2u);
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(coll[k] / cant[k], 1.0, 1e-9) << k;
}

// Tension-axis offset e_A (axial strain u' − e_A v_lead''): with no axial load the tension axis
// does not stretch, so a tip lag force F gives the Euler–Bernoulli tip deflection F L³/(3 EI)
// whatever e_A (EI about the tension axis) and shortens the elastic axis by
// u_tip = −e_A F L²/(2 EI) (fibres toward the leading edge stretch when the blade lags back).
TEST(BeamElement, TensionAxisOffsetStaticTipLoad) {
  const double L = 2.0, ei_lag = 3.0, e_a = 0.05;
  BeamSection s = section(L, 1.0, 1.0, 100.0);
  s.ei_lag_Nm2 = ei_lag;
  s.tension_axis_offset_m = e_a;
  const BeamBlade b = uniform(3, 0.0, L, s, BeamRootType::kHingeless);
  const BeamSystem sys = assemble_beam(b, 0.0);
  const int nf = static_cast<int>(sys.free_dofs.size());
  Eigen::MatrixXd k(nf, nf);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(nf);
  const int tip_v = beam_node_dof(3, kDofV), tip_u = beam_node_dof(3, kDofU);
  int iv = -1, iu = -1;
  for (int a = 0; a < nf; ++a) {
    for (int c = 0; c < nf; ++c) k(a, c) = sys.stiffness(sys.free_dofs[a], sys.free_dofs[c]);
    if (sys.free_dofs[a] == tip_v) iv = a;
    if (sys.free_dofs[a] == tip_u) iu = a;
  }
  ASSERT_GE(iv, 0);
  ASSERT_GE(iu, 0);
  f(iv) = 1.0;
  const Eigen::VectorXd x = k.ldlt().solve(f);
  EXPECT_NEAR(x(iv) / (L * L * L / (3.0 * ei_lag)), 1.0, 1e-9);
  EXPECT_NEAR(x(iu) / (-e_a * L * L / (2.0 * ei_lag)), 1.0, 1e-9);
}

}  // namespace
}  // namespace rotordyn::blade
