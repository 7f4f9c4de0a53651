// Precone, sweep and droop of the 15-DOF rotating beam (docs/theory/beam-element.md, "Precone,
// sweep and droop"): zero-angle and rotation invariances, rigid-blade closed forms, and a rigid
// kinked blade against an independent rigid-body reference (Euler's equations for small
// rotations about the hinge in the rotating frame).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "rotordyn/blade/beam_element.hpp"
#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {
namespace {

constexpr double kOmega = 40.0, kMass = 10.0, kSpan = 5.0;

// A blade that is rigid against the centrifugal field: EI, GJ, EA = 10⁴ × the centrifugal
// scale (as in test_beam_modes.cpp, RigidBladeLimitArticulated).
BeamBlade stiff_articulated_blade(double hinge_m, int n_elements, double km2_m) {
  BeamSection s;
  s.mass_kg_m = kMass;
  s.ei_flap_Nm2 = s.ei_lag_Nm2 = 1e4 * kMass * kOmega * kOmega * std::pow(kSpan, 4);
  s.gj_Nm2 = s.ea_N = 1e4 * kMass * kOmega * kOmega * kSpan * kSpan;
  s.km1_m = 0.0;
  s.km2_m = km2_m;
  s.length_m = (kSpan - hinge_m) / n_elements;
  BeamBlade b;
  b.root_radius_m = hinge_m;
  b.elements.assign(n_elements, s);
  b.root.type = BeamRootType::kArticulated;
  return b;
}

std::vector<double> eigenvalues_per_rev2(const BeamBlade& b, int count) {
  std::vector<double> out;
  for (const BeamMode& m : beam_modes(b, kOmega, count))
    out.push_back(m.eigenvalue_rad2_s2 / (kOmega * kOmega));
  return out;
}

// ---- independent rigid-body reference ---------------------------------------------------
// A rigid kinked blade turning by a small rotation vector α about the hinge point H (hub
// frame: x radial, y lead, z up), with the kinematic assumption of the beam model (docs/theory/
// beam-element.md, "Precone, sweep and droop"): the axis point X = H + q moves by α×q, and each
// straight segment shortens along its own axis by ½|α_⊥|² per unit length (α_⊥ = α − (α·a)a),
// worked by the axial force T(ξ) = a·∫_outboard Ω² P X dm; the transverse static centrifugal
// loads are not worked. Then (P = diag(1,1,0))
//   V₂ = −½Ω² ∫dm |P(α×q)|² + ½ Σ_seg |α_⊥|² ∫_seg T dξ,
//   K = −Ω² ∫dm [q]ₓᵀ P [q]ₓ + Σ_seg (I − a aᵀ) ∫_seg T dξ,
// and the kinetic energy ½ α̇ᵀ J α̇, J = ∫dm (|q|² I − q qᵀ) (relative motion; sections as four
// point masses m/4 at ±√2 k_m2 b, ±√2 k_m1 n: exact second moments). Rigid-body integrals over
// the polyline, no shape functions or junction transformations: it checks the frames, the
// junction rotation of the node DOFs, the axial-force chain and the G-matrix spin softening.
struct RigidSegment {
  Eigen::Matrix3d axes;  // columns a, b, n
  double length_m;
};
struct RigidResult {
  Eigen::VectorXd nu2;    // ν² ascending
  Eigen::MatrixXd modes;  // columns: α in the root frame (φ, −w', −v')
};
RigidResult rigid_reference(const std::vector<RigidSegment>& segs, double hinge_m, double km1,
                            double km2, double pitch_spring, const Eigen::Matrix3d& root_axes) {
  const Eigen::Vector3d h(hinge_m, 0.0, 0.0);
  Eigen::Matrix3d pr = Eigen::Matrix3d::Zero();
  pr(0, 0) = pr(1, 1) = 1.0;
  const double w2 = kOmega * kOmega;
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero(), k = Eigen::Matrix3d::Zero();
  // Segment start points (relative to H) and the centrifugal force outboard of each segment.
  const int ns = static_cast<int>(segs.size());
  std::vector<Eigen::Vector3d> start(ns + 1, Eigen::Vector3d::Zero());
  for (int i = 0; i < ns; ++i) start[i + 1] = start[i] + segs[i].axes.col(0) * segs[i].length_m;
  // ∫_ξ^l Ω² m P X dξ' on segment i (X = H + start + ξ' a).
  auto force_from = [&](int i, double xi) {
    const double l = segs[i].length_m;
    return Eigen::Vector3d(
        kMass * w2 * pr *
        ((h + start[i]) * (l - xi) + segs[i].axes.col(0) * 0.5 * (l * l - xi * xi)));
  };
  std::vector<Eigen::Vector3d> outboard(ns + 1, Eigen::Vector3d::Zero());
  for (int i = ns - 1; i >= 0; --i) outboard[i] = outboard[i + 1] + force_from(i, 0.0);
  const double gx[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const double gw[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  for (int i = 0; i < ns; ++i) {
    const RigidSegment& sg = segs[i];
    const Eigen::Vector3d a = sg.axes.col(0);
    double tension_integral = 0.0;
    for (int g = 0; g < 3; ++g) {
      const double xi = gx[g] * sg.length_m, dm = kMass * gw[g] * sg.length_m;
      tension_integral += gw[g] * sg.length_m * a.dot(outboard[i + 1] + force_from(i, xi));
      const Eigen::Vector3d p = start[i] + a * xi;
      Eigen::Matrix3d px;
      px << 0, -p(2), p(1), p(2), 0, -p(0), -p(1), p(0), 0;
      k -= w2 * dm * px.transpose() * pr * px;
      const Eigen::Vector3d offs[4] = {
          std::sqrt(2.0) * km2 * sg.axes.col(1), -std::sqrt(2.0) * km2 * sg.axes.col(1),
          std::sqrt(2.0) * km1 * sg.axes.col(2), -std::sqrt(2.0) * km1 * sg.axes.col(2)};
      for (const Eigen::Vector3d& o : offs) {
        const Eigen::Vector3d q = p + o;
        j += 0.25 * dm * (q.squaredNorm() * Eigen::Matrix3d::Identity() - q * q.transpose());
      }
    }
    k += tension_integral * (Eigen::Matrix3d::Identity() - a * a.transpose());
  }
  Eigen::Matrix3d kl = root_axes.transpose() * k * root_axes;
  const Eigen::Matrix3d jl = root_axes.transpose() * j * root_axes;
  kl(0, 0) += pitch_spring;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> es(kl, jl);
  return {es.eigenvalues() / w2, es.eigenvectors()};
}

Eigen::Matrix3d rot_y(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rot_z(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Root rotation vector (φ, −w', −v') of a beam mode, normalised like `ref`.
Eigen::Vector3d root_rotation(const BeamMode& m) {
  return Eigen::Vector3d(m.shape(beam_node_dof(0, kDofPhi)), -m.shape(beam_node_dof(0, kDofWs)),
                         -m.shape(beam_node_dof(0, kDofVs)));
}

// (a) Zero angles reproduce the plain blade exactly: precone 0 and a kink of zero sweep and
// droop give bit-identical assembled matrices.
TEST(PreconeSweep, ZeroAnglesReproduceMatrices) {
  BeamBlade plain = stiff_articulated_blade(0.4, 6, 0.1);
  plain.elements[2].cg_offset_m = 0.02;
  plain.elements[3].pitch_rad = 0.2;
  plain.root.pitch_spring_Nm_rad = 1e3;
  BeamBlade zero = plain;
  zero.precone_rad = 0.0;
  zero.kinks.push_back({plain.root_radius_m + 3 * plain.elements[0].length_m, 0.0, 0.0});
  const BeamSystem a = assemble_beam(plain, kOmega), b = assemble_beam(zero, kOmega);
  EXPECT_EQ((a.stiffness - b.stiffness).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.mass - b.mass).cwiseAbs().maxCoeff(), 0.0);
}

// Rotating an element about the shaft axis (axes and origin by the same rotation R_z(ψ))
// leaves the centrifugal field, and so the element matrices, unchanged: the general-frame
// terms must collapse to the radial-element ones (c.g. offset, pitch, k_m1, k_m2 all on).
TEST(PreconeSweep, ElementInvariantUnderRotationAboutShaft) {
  BeamSection s;
  s.length_m = 0.7;
  s.mass_kg_m = 8.0;
  s.ei_flap_Nm2 = 2e4;
  s.ei_lag_Nm2 = 6e4;
  s.gj_Nm2 = 1e4;
  s.ea_N = 1e7;
  s.cg_offset_m = 0.03;
  s.km1_m = 0.01;
  s.km2_m = 0.06;
  s.pitch_rad = 0.3;
  s.tension_axis_offset_m = 0.01;
  const double r_in = 1.3, t_out = 2.5e4;
  const BeamElementMatrices radial = beam_element_matrices(s, r_in, t_out, kOmega);
  BeamElementFrame f;
  f.axes = rot_z(0.8);
  f.origin_m = f.axes * Eigen::Vector3d(r_in, 0.0, 0.0);
  const BeamElementMatrices turned = beam_element_matrices(s, f, t_out, kOmega);
  const double scale = radial.stiffness.cwiseAbs().maxCoeff();
  EXPECT_LT((radial.stiffness - turned.stiffness).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_LT((radial.mass - turned.mass).cwiseAbs().maxCoeff(), 1e-14);
}

// (d) Invariance: a blade swept by Λ at the root with the root on the shaft (root radius 0) is
// the same blade turned about the shaft: identical frequencies (hingeless). A droop kink of
// −β at the root radius is precone β: identical frequencies (articulated).
TEST(PreconeSweep, KinkAtRootEqualsRotationOrPrecone) {
  BeamBlade straight = stiff_articulated_blade(0.0, 8, 0.1);
  for (BeamSection& e : straight.elements) {  // an elastic blade: non-trivial modes
    e.ei_flap_Nm2 = 3e5;
    e.ei_lag_Nm2 = 9e5;
    e.gj_Nm2 = 2e4;
    e.ea_N = 1e8;
    e.cg_offset_m = 0.02;
    e.pitch_rad = 0.15;
  }
  straight.root.type = BeamRootType::kHingeless;
  BeamBlade swept = straight;
  swept.kinks.push_back({0.0, 0.35, 0.0});
  const auto f0 = eigenvalues_per_rev2(straight, 8), f1 = eigenvalues_per_rev2(swept, 8);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(f1[i] / f0[i], 1.0, 1e-9) << "mode " << i;

  BeamBlade coned = straight;
  coned.root.type = BeamRootType::kArticulated;
  coned.root.pitch_spring_Nm_rad = 5e3;
  for (BeamSection& e : coned.elements) e.length_m = (kSpan - 0.3) / 8;
  coned.root_radius_m = 0.3;
  BeamBlade drooped = coned;
  coned.precone_rad = 0.12;
  drooped.kinks.push_back({0.3, 0.0, -0.12});
  const auto c0 = eigenvalues_per_rev2(coned, 8), c1 = eigenvalues_per_rev2(drooped, 8);
  const auto p0 = eigenvalues_per_rev2(
      [&] {
        BeamBlade b = coned;
        b.precone_rad = 0.0;
        return b;
      }(),
      8);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(c1[i] / c0[i], 1.0, 1e-9) << "mode " << i;
  // ... and precone does change the modes (the test above is not vacuous).
  EXPECT_GT(std::abs(c0[0] / p0[0] - 1.0), 1e-3);
}

// (b) Rigid articulated blade with precone β_p, hinge at e, blade length L = R − e along the
// preconed axis, linearised about the preconed axis. Derivation (docs/theory/beam-element.md):
// the point at s on the blade is at (e + s cosβ_p, 0, s sinβ_p); a flap rotation β about the
// lead axis gives V = −½Ω²∫m (e + s cos(β_p + β))² ds, and a lag rotation ζ about the normal
// to the preconed axis gives V = −½Ω²∫m[(e + s cosβ_p cosζ)² + s² sin²ζ] ds; with I = mL³/3,
//   ν_β² = cos 2β_p + (3/2)(e/L) cos β_p,   ν_ζ² = (3/2)(e/L) cos β_p − sin²β_p.
// (β_p = 0: the seed 003 Eq. 2.8 limits 1 + 1.5 e/L and 1.5 e/L.)
TEST(PreconeSweep, RigidArticulatedBladePreconeClosedForm) {
  for (double beta : {0.05, 0.1, 0.2}) {
    for (double e_over_l : {0.08, 0.15}) {
      const double e = kSpan * e_over_l / (1.0 + e_over_l);
      BeamBlade b = stiff_articulated_blade(e, 8, 0.1);
      b.root.pitch_spring_Nm_rad = 1e3;
      b.precone_rad = beta;
      const auto modes = beam_modes(b, kOmega, 6);
      std::vector<double> flap, lag;
      for (const BeamMode& m : modes) {
        const double nu2 = m.eigenvalue_rad2_s2 / (kOmega * kOmega);
        if (m.kind == BeamModeKind::kFlap) flap.push_back(nu2);
        if (m.kind == BeamModeKind::kLag) lag.push_back(nu2);
      }
      ASSERT_FALSE(flap.empty());
      ASSERT_FALSE(lag.empty());
      EXPECT_NEAR(flap[0], std::cos(2 * beta) + 1.5 * e_over_l * std::cos(beta), 1e-4)
          << "β_p " << beta << " e/L " << e_over_l;
      EXPECT_NEAR(lag[0], 1.5 * e_over_l * std::cos(beta) - std::pow(std::sin(beta), 2), 1e-4)
          << "β_p " << beta << " e/L " << e_over_l;
    }
  }
}

// Compare the three rigid modes (pitch, flap, lag about the root hinges) of a stiff kinked
// blade with the rigid-body reference: ν² to 1e-4, and the root rotation vector (sign and size
// of the sweep/droop couplings) to 1e-3.
void expect_rigid_match(const BeamBlade& b, const std::vector<RigidSegment>& segs) {
  const Eigen::Matrix3d root_axes = beam_element_frames(b).front().axes;
  const RigidResult ref =
      rigid_reference(segs, b.root_radius_m, b.elements[0].km1_m, b.elements[0].km2_m,
                      b.root.pitch_spring_Nm_rad, root_axes);
  const auto modes = beam_modes(b, kOmega, 3);
  for (int i = 0; i < 3; ++i) {
    const double nu2 = modes[i].eigenvalue_rad2_s2 / (kOmega * kOmega);
    EXPECT_NEAR(nu2, ref.nu2(i), 1e-4 * std::max(1.0, std::abs(ref.nu2(i)))) << "mode " << i;
    Eigen::Vector3d fe = root_rotation(modes[i]).normalized();
    Eigen::Vector3d rr = ref.modes.col(i).normalized();
    if (fe.dot(rr) < 0.0) rr = -rr;
    EXPECT_LT((fe - rr).norm(), 1e-3)
        << "mode " << i << " FE " << fe.transpose() << " ref " << rr.transpose();
  }
}

// (c) Sweep: a stiff blade swept aft by Λ_s outboard of r_k. Its c.g. lies behind the pitch
// axis, so flap and pitch couple (K_xy = −½Ω²∫dm q_y (e + 2q_x), J_xy = −∫dm q_x q_y in the
// rigid reference): the beam model must give the same coupled modes, including the sign of
// the pitch in the flap mode. Precone is added to exercise both rotations together.
TEST(PreconeSweep, RigidSweptBladeMatchesRigidBody) {
  const double e = 0.4, km2 = 1e-4 * kSpan;
  for (double sweep : {0.15, -0.25}) {
    for (double precone : {0.0, 0.06}) {
      BeamBlade b = stiff_articulated_blade(e, 10, km2);
      b.root.pitch_spring_Nm_rad = 1e-3 * kMass * kOmega * kOmega * std::pow(kSpan, 3);
      b.precone_rad = precone;
      const double lk = 7 * b.elements[0].length_m;  // kink at node 7
      b.kinks.push_back({e + lk, sweep, 0.0});
      const Eigen::Matrix3d a0 = rot_y(-precone);
      expect_rigid_match(b, {{a0, lk}, {a0 * rot_z(-sweep), kSpan - e - lk}});
    }
  }
}

// Droop: the tip below the pitch axis couples pitch with lag; sweep and droop at two kinks.
TEST(PreconeSweep, RigidDroopedBladeMatchesRigidBody) {
  const double e = 0.4, km2 = 1e-4 * kSpan;
  BeamBlade b = stiff_articulated_blade(e, 10, km2);
  b.root.pitch_spring_Nm_rad = 1e-3 * kMass * kOmega * kOmega * std::pow(kSpan, 3);
  const double l = b.elements[0].length_m;
  b.kinks.push_back({e + 8 * l, 0.0, 0.2});
  expect_rigid_match(b, {{Eigen::Matrix3d::Identity(), 8 * l}, {rot_y(0.2), 2 * l}});
  b.kinks.push_back({e + 5 * l, 0.1, 0.0});
  const Eigen::Matrix3d a1 = rot_z(-0.1);
  expect_rigid_match(b,
                     {{Eigen::Matrix3d::Identity(), 5 * l}, {a1, 3 * l}, {a1 * rot_y(0.2), 2 * l}});
}

TEST(PreconeSweep, BadInputThrows) {
  BeamBlade b = stiff_articulated_blade(0.4, 4, 0.1);
  b.root.pitch_spring_Nm_rad = 1e3;
  b.kinks.push_back({1.0, 0.1, 0.0});  // not at an element boundary
  EXPECT_THROW(assemble_beam(b, kOmega), InputError);
  b.kinks = {{kSpan, 0.1, 0.0}};  // at the tip: nothing outboard
  EXPECT_THROW(assemble_beam(b, kOmega), InputError);
  b.kinks.clear();
  b.precone_rad = 0.05;
  b.root.type = BeamRootType::kTeetering;
  EXPECT_THROW(assemble_beam(b, kOmega), InputError);
  BeamElementFrame f;
  f.axes(0, 1) = 0.1;  // not orthonormal
  EXPECT_THROW(beam_element_matrices(b.elements[0], f, 0.0, kOmega), InputError);
}

}  // namespace
}  // namespace rotordyn::blade
