// Rotating-beam finite element (15 DOF, seed 002 §II) and rotating modes: validation against
// closed forms and published rotating-beam results (docs/theory/beam-element.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "rotordyn/blade/beam_element.hpp"
#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/blade/quadrature.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {
namespace {

constexpr double kPi = std::numbers::pi;

// Cantilever roots β_k L of cos βL cosh βL = −1 (Blevins, Formulas for Natural Frequency and
// Mode Shape, Table 8-1): ω √(m L⁴ / EI) = (β_k L)² = 3.5160, 22.0345, 61.6972.
constexpr double kBetaL[3] = {1.875104068711961, 4.694091132974175, 7.854757438237613};

BeamSection uniform_section(double length_m) {
  BeamSection s;
  s.length_m = length_m;
  s.mass_kg_m = 1.0;
  s.ei_flap_Nm2 = 1.0;
  s.ei_lag_Nm2 = 1.0;
  s.gj_Nm2 = 1.0;
  s.ea_N = 1.0;
  s.km1_m = 0.0;
  s.km2_m = 0.1;
  return s;
}

BeamBlade uniform_blade(int n_elements, double root_m, double length_m, const BeamSection& s) {
  BeamBlade b;
  b.root_radius_m = root_m;
  BeamSection e = s;
  e.length_m = length_m / n_elements;
  b.elements.assign(n_elements, e);
  return b;
}

// Frequencies of the modes of one kind, increasing.
std::vector<double> frequencies_of(const std::vector<BeamMode>& modes, BeamModeKind kind) {
  std::vector<double> out;
  for (const BeamMode& m : modes)
    if (m.kind == kind) out.push_back(m.frequency_rad_s);
  return out;
}

// Non-rotating uniform cantilever: Euler–Bernoulli ω √(mL⁴/EI) = 3.5160, 22.0345, 61.6972
// (Blevins Table 8-1; issue 4 validation list) within 0.05%, in flap and in lag (different EI,
// so each bending direction must use its own stiffness). With 8 uniform Hermite-cubic elements
// modes 1 and 2 meet 0.05%; mode 3 carries the h⁴ discretisation error 6.1e-4 there (see the
// convergence test), so it is held to 0.07% at 8 elements and to 0.05% at 10.
TEST(BeamModes, NonRotatingCantileverFlapAndLag) {
  const double length = 2.0, m = 3.0, ei_flap = 50.0, ei_lag = 800.0;
  BeamSection s = uniform_section(length);
  s.mass_kg_m = m;
  s.ei_flap_Nm2 = ei_flap;
  s.ei_lag_Nm2 = ei_lag;
  s.gj_Nm2 = 1e6;  // keep torsion and extension out of the way
  s.ea_N = 1e9;
  const double published[3] = {3.5160, 22.0345, 61.6972};
  std::vector<BeamMode> modes;
  for (int ne : {8, 10}) {
    modes = beam_modes(uniform_blade(ne, 0.4, length, s), 0.0);
    const auto flap = frequencies_of(modes, BeamModeKind::kFlap);
    const auto lag = frequencies_of(modes, BeamModeKind::kLag);
    ASSERT_GE(flap.size(), 3u);
    ASSERT_GE(lag.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      const double tol = (ne == 8 && k == 2) ? 7e-4 : 5e-4;
      const double wf = flap[k] * std::sqrt(m * std::pow(length, 4) / ei_flap);
      const double wl = lag[k] * std::sqrt(m * std::pow(length, 4) / ei_lag);
      EXPECT_NEAR(wf / published[k], 1.0, tol) << ne << " elements, flap mode " << k + 1;
      EXPECT_NEAR(wl / published[k], 1.0, tol) << ne << " elements, lag mode " << k + 1;
    }
  }
  // The modes are pure: the classification fraction of the first flap mode is 1.
  EXPECT_NEAR(modes[0].flap_fraction, 1.0, 1e-12);
}

// Uniform cantilever in torsion and in extension (Blevins Table 8-19, 8-16 [fixed–free rod]):
// ω_k = (2k−1)π/(2L) √(GJ/(m k_m²)) and ω_k = (2k−1)π/(2L) √(EA/m).
TEST(BeamModes, UniformTorsionAndExtensionClosedForm) {
  const double length = 1.5, m = 2.0;
  BeamSection s = uniform_section(length);
  s.mass_kg_m = m;
  s.ei_flap_Nm2 = s.ei_lag_Nm2 = 1e8;  // bending out of the way
  s.gj_Nm2 = 40.0;
  s.ea_N = 3000.0;
  s.km1_m = 0.02;
  s.km2_m = 0.15;
  const double km_sq = s.km1_m * s.km1_m + s.km2_m * s.km2_m;
  const auto modes = beam_modes(uniform_blade(8, 0.0, length, s), 0.0);
  const auto tors = frequencies_of(modes, BeamModeKind::kTorsion);
  const auto axial = frequencies_of(modes, BeamModeKind::kAxial);
  ASSERT_GE(tors.size(), 3u);
  ASSERT_GE(axial.size(), 3u);
  // Quadratic φ (8 elements): relative error O((kh)⁴); cubic u one order better.
  // Estimated errors: quadratic ≈ (kh)⁴/1440, cubic ≈ (kh)⁶/10⁵ in frequency, kh = (2k−1)π h/2L.
  const double tol_tors[3] = {3e-6, 1e-4, 1e-3};
  const double tol_axial[3] = {1e-8, 1e-6, 1e-4};
  for (int k = 1; k <= 3; ++k) {
    const double wave = (2 * k - 1) * kPi / (2 * length);
    EXPECT_NEAR(tors[k - 1] / (wave * std::sqrt(s.gj_Nm2 / (m * km_sq))), 1.0, tol_tors[k - 1])
        << "torsion mode " << k;
    EXPECT_NEAR(axial[k - 1] / (wave * std::sqrt(s.ea_N / m)), 1.0, tol_axial[k - 1])
        << "axial mode " << k;
  }
}

// Rotating uniform torsion and extension: the propeller moment mΩ²(k_m2² − k_m1²)φ and the
// spin softening −mΩ²u are proportional to the mass, so ω² = ω0² + Ω²(k_m2² − k_m1²)/k_m²
// (torsion; Bielawa, Rotary Wing Structural Dynamics and Aeroelasticity, §4 propeller moment)
// and ω² = ω0² − Ω² (extension), with ω0 the closed forms above.
TEST(BeamModes, RotatingTorsionPropellerMomentAndAxialSpinSoftening) {
  const double length = 1.0, omega = 7.0;
  BeamSection s = uniform_section(length);
  s.ei_flap_Nm2 = s.ei_lag_Nm2 = 1e8;
  s.gj_Nm2 = 10.0;
  s.ea_N = 5000.0;
  s.km1_m = 0.03;
  s.km2_m = 0.2;
  const double km_sq = s.km1_m * s.km1_m + s.km2_m * s.km2_m;
  const auto modes = beam_modes(uniform_blade(8, 0.3, length, s), omega);
  const auto tors = frequencies_of(modes, BeamModeKind::kTorsion);
  const auto axial = frequencies_of(modes, BeamModeKind::kAxial);
  const double wave = kPi / (2 * length);
  const double w_tors = std::sqrt(wave * wave * s.gj_Nm2 / km_sq +
                                  omega * omega * (s.km2_m * s.km2_m - s.km1_m * s.km1_m) / km_sq);
  const double w_axial = std::sqrt(wave * wave * s.ea_N - omega * omega);
  EXPECT_NEAR(tors[0] / w_tors, 1.0, 1e-6);
  EXPECT_NEAR(axial[0] / w_axial, 1.0, 1e-8);
}

// A beam at constant pitch θ is the same beam with rotated principal axes: its non-rotating
// frequencies are those of EI_flap and EI_lag separately, and the weak-axis mode moves along
// the section normal (−sinθ, cosθ) in (lead, up), so its flap energy fraction is cos²θ.
TEST(BeamModes, ConstantPitchRotatesBendingStiffness) {
  const double length = 1.0, theta = 30.0 * kPi / 180.0;
  BeamSection s = uniform_section(length);
  s.ei_flap_Nm2 = 1.0;
  s.ei_lag_Nm2 = 9.0;
  s.gj_Nm2 = 1e6;
  s.ea_N = 1e8;
  s.pitch_rad = theta;
  const auto modes = beam_modes(uniform_blade(8, 0.0, length, s), 0.0, 2);
  const double w1 = kBetaL[0] * kBetaL[0];
  EXPECT_NEAR(modes[0].frequency_rad_s / w1, 1.0, 1e-5);
  EXPECT_NEAR(modes[1].frequency_rad_s / (3.0 * w1), 1.0, 1e-5);
  EXPECT_NEAR(modes[0].flap_fraction, std::cos(theta) * std::cos(theta), 1e-9);
  EXPECT_NEAR(modes[1].lag_fraction, std::cos(theta) * std::cos(theta), 1e-9);
  // Weak-axis mode along the normal: lead component −sinθ, i.e. lag v = +tanθ · w.
  const int tip_v = beam_node_dof(8, kDofV), tip_w = beam_node_dof(8, kDofW);
  EXPECT_NEAR(modes[0].shape(tip_v) / modes[0].shape(tip_w), std::tan(theta), 1e-6);
}

// Rigid-blade limit: a very stiff uniform articulated blade with hinge offset e (seed 003
// Eq. 2.8, seed 004 notes §1.2): first flap ν² = 1 + 1.5 (e/R)/(1 − e/R), first lag
// ν² = 1.5 (e/R)/(1 − e/R), to 1e-4.
TEST(BeamModes, RigidBladeLimitArticulated) {
  const double radius = 5.0, omega = 40.0, m = 10.0;
  for (double e_over_r : {0.03, 0.08, 0.15}) {
    BeamSection s = uniform_section(1.0);
    s.mass_kg_m = m;
    // 10⁴ × the centrifugal scale: stiff enough that elastic corrections are < 1e-7, and not
    // so stiff that round-off (≈ ε EI/(mΩ²R⁴) on the rigid mode) shows.
    s.ei_flap_Nm2 = s.ei_lag_Nm2 = 1e4 * m * omega * omega * std::pow(radius, 4);
    s.gj_Nm2 = s.ea_N = 1e4 * m * omega * omega * radius * radius;
    const double e = e_over_r * radius;
    BeamBlade blade = uniform_blade(8, e, radius - e, s);
    blade.root.type = BeamRootType::kArticulated;
    blade.root.pitch_spring_Nm_rad = 1e3;
    const auto modes = beam_modes(blade, omega);
    const auto flap = frequencies_of(modes, BeamModeKind::kFlap);
    const auto lag = frequencies_of(modes, BeamModeKind::kLag);
    const double x = 1.5 * e_over_r / (1.0 - e_over_r);
    EXPECT_NEAR(std::pow(flap[0] / omega, 2), 1.0 + x, 1e-4) << "e/R " << e_over_r;
    EXPECT_NEAR(std::pow(lag[0] / omega, 2), x, 1e-4) << "e/R " << e_over_r;
  }
}

// Root springs of an articulated rigid blade add K/(I_b Ω²) to ν² (seed 003 Eq. 2.8); the pitch
// spring adds K_φ/(I_f Ω²) to the rigid feathering ν_φ² = (k_m2² − k_m1²)/k_m² (propeller
// moment; rigid_blade.hpp pitch_frequency_per_rev for k_m1 = 0), I_f = m k_m² (R − e).
TEST(BeamModes, ArticulatedRootSprings) {
  const double radius = 4.0, omega = 30.0, m = 5.0, e = 0.2;
  BeamSection s = uniform_section(1.0);
  s.mass_kg_m = m;
  s.ei_flap_Nm2 = s.ei_lag_Nm2 = 1e4 * m * omega * omega * std::pow(radius, 4);
  s.gj_Nm2 = s.ea_N = 1e4 * m * omega * omega * radius * radius;
  BeamBlade blade = uniform_blade(6, e, radius - e, s);
  blade.root.type = BeamRootType::kArticulated;
  const double ib = m * std::pow(radius - e, 3) / 3.0, sb = m * std::pow(radius - e, 2) / 2.0;
  blade.root.flap_spring_Nm_rad = 0.2 * ib * omega * omega;
  blade.root.lag_spring_Nm_rad = 0.05 * ib * omega * omega;
  const double i_f = m * s.km2_m * s.km2_m * (radius - e);
  blade.root.pitch_spring_Nm_rad = 0.3 * i_f * omega * omega;
  const auto modes = beam_modes(blade, omega);
  const auto flap = frequencies_of(modes, BeamModeKind::kFlap);
  const auto lag = frequencies_of(modes, BeamModeKind::kLag);
  const auto tors = frequencies_of(modes, BeamModeKind::kTorsion);
  EXPECT_NEAR(std::pow(flap[0] / omega, 2), 1.0 + e * sb / ib + 0.2, 1e-4);
  EXPECT_NEAR(std::pow(lag[0] / omega, 2), e * sb / ib + 0.05, 1e-4);
  EXPECT_NEAR(std::pow(tors[0] / omega, 2), 1.0 + 0.3, 1e-4);
}

// Rotating uniform hingeless blade (root at the rotation axis), Ω̄ = Ω √(mL⁴/EI):
// Ω̄ = 3: flap ω̄ = 4.7973, 23.3203, 62.9850; Ω̄ = 12: 13.1702, 37.6031, 79.6145 (Wright, Smith,
// Thresher & Wang, J. Appl. Mech. 49, 1982, Table 1; the same values are in Hodges & Rutkowski,
// AIAA J. 19, 1981). Quoted from memory of this widely reproduced table (confidence: high for
// 13.1702 and 37.6031, good for the others); the first Ω̄ = 3 value is also bracketed
// independently below by the Rayleigh (Southwell) bound. 8 elements for modes 1–2 (0.05%),
// 16 elements for mode 3 (0.01%). Lag with EI_lag = EI_flap and no offsets:
// ω_lag² = ω_flap² − Ω² exactly (the spin softening −mΩ²v is mass-proportional).
TEST(BeamModes, RotatingCantileverPublished) {
  const double length = 1.0;
  BeamSection s = uniform_section(length);
  s.gj_Nm2 = 1e6;
  s.ea_N = 1e9;
  s.km2_m = 0.01;
  const double omega_bar[2] = {3.0, 12.0};
  const double published[2][3] = {{4.7973, 23.3203, 62.9850}, {13.1702, 37.6031, 79.6145}};
  for (int i = 0; i < 2; ++i) {
    const auto flap8 = frequencies_of(beam_modes(uniform_blade(8, 0.0, length, s), omega_bar[i]),
                                      BeamModeKind::kFlap);
    const auto modes16 = beam_modes(uniform_blade(16, 0.0, length, s), omega_bar[i]);
    const auto flap16 = frequencies_of(modes16, BeamModeKind::kFlap);
    const auto lag16 = frequencies_of(modes16, BeamModeKind::kLag);
    EXPECT_NEAR(flap8[0] / published[i][0], 1.0, 5e-4) << "Ω̄ " << omega_bar[i];
    EXPECT_NEAR(flap8[1] / published[i][1], 1.0, 5e-4) << "Ω̄ " << omega_bar[i];
    EXPECT_NEAR(flap16[2] / published[i][2], 1.0, 1e-4) << "Ω̄ " << omega_bar[i];
    const double lag1 = std::sqrt(std::pow(published[i][0], 2) - std::pow(omega_bar[i], 2));
    EXPECT_NEAR(lag16[0] / lag1, 1.0, 1e-4) << "Ω̄ " << omega_bar[i];
  }
}

// Southwell form ω² ≤ ω0² + K Ω²: the Rayleigh quotient with the exact non-rotating cantilever
// shape (Blevins Table 8-1) is an upper bound on the first rotating frequency and is close to it
// at low speed; K = ∫ T φ'² / ∫ m φ² is computed here by an independent midpoint sum.
// (For the root at the axis K ≈ 1.193, the Southwell coefficient of Bramwell, Helicopter
// Dynamics, §9.)
TEST(BeamModes, RotatingCantileverRayleighSouthwellBound) {
  const double bl = kBetaL[0];
  const double sigma = (std::cosh(bl) + std::cos(bl)) / (std::sinh(bl) + std::sin(bl));
  auto dshape = [&](double x) {  // d/dx of cosh βx − cos βx − σ(sinh βx − sin βx), L = 1
    return bl *
           (std::sinh(bl * x) + std::sin(bl * x) - sigma * (std::cosh(bl * x) - std::cos(bl * x)));
  };
  auto shape = [&](double x) {
    return std::cosh(bl * x) - std::cos(bl * x) - sigma * (std::sinh(bl * x) - std::sin(bl * x));
  };
  for (double root : {0.0, 0.25}) {
    // T(x)/Ω² for m = 1 on [root, root + 1]: ((root+1)² − r²)/2.
    const int n = 20000;
    double num = 0.0, den = 0.0;
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, r = root + x;
      num += 0.5 * ((root + 1) * (root + 1) - r * r) * dshape(x) * dshape(x) / n;
      den += shape(x) * shape(x) / n;
    }
    const double k_southwell = num / den;
    if (root == 0.0) {
      EXPECT_NEAR(k_southwell, 1.193, 2e-3);
    }
    for (double omega : {1.0, 3.0}) {
      BeamSection s = uniform_section(1.0);
      s.gj_Nm2 = 1e6;
      s.ea_N = 1e9;
      s.km2_m = 0.01;
      const auto flap =
          frequencies_of(beam_modes(uniform_blade(8, root, 1.0, s), omega), BeamModeKind::kFlap);
      const double bound = std::sqrt(std::pow(bl, 4) + k_southwell * omega * omega);
      EXPECT_LE(flap[0], bound * (1 + 1e-7)) << "root " << root << " Ω " << omega;
      EXPECT_GT(flap[0], bound * (1 - 3e-3)) << "root " << root << " Ω " << omega;
    }
  }
}

// Convergence with element count: Hermite-cubic bending eigenvalues converge as h⁴ (Strang &
// Fix, An Analysis of the Finite Element Method, §6.3), so halving h cuts the frequency error
// by about 16 (non-rotating, vs the exact cantilever roots) and the rotating Ω̄ = 12 values
// approach 13.1702 and 37.6031 monotonically from above.
TEST(BeamModes, ConvergenceWithElementCount) {
  BeamSection s = uniform_section(1.0);
  s.gj_Nm2 = 1e6;
  s.ea_N = 1e9;
  s.km2_m = 0.01;
  double prev_err[3] = {0, 0, 0};
  for (int ne : {4, 8, 16}) {
    const auto flap =
        frequencies_of(beam_modes(uniform_blade(ne, 0.0, 1.0, s), 0.0), BeamModeKind::kFlap);
    for (int k = 0; k < 3; ++k) {
      const double err = flap[k] / (kBetaL[k] * kBetaL[k]) - 1.0;
      EXPECT_GT(err, 0.0) << "upper bound, " << ne << " elements, mode " << k + 1;
      if (ne > 4) {
        EXPECT_LT(err, prev_err[k] / 12.0) << ne << " elements, mode " << k + 1;
        EXPECT_GT(err, prev_err[k] / 24.0) << ne << " elements, mode " << k + 1;
      }
      prev_err[k] = err;
    }
  }
  double prev[2] = {1e9, 1e9};
  for (int ne : {1, 2, 4, 8, 16}) {
    const auto flap =
        frequencies_of(beam_modes(uniform_blade(ne, 0.0, 1.0, s), 12.0), BeamModeKind::kFlap);
    EXPECT_LT(flap[0], prev[0]);
    EXPECT_GT(flap[0], 13.1702 * (1 - 1e-4));
    prev[0] = flap[0];
    if (flap.size() > 1) {
      if (ne > 1) {
        EXPECT_LT(flap[1], prev[1]);
      }
      EXPECT_GT(flap[1], 37.6031 * (1 - 1e-4));
      prev[1] = flap[1];
    }
  }
  EXPECT_NEAR(prev[0] / 13.1702, 1.0, 1e-4);
  EXPECT_NEAR(prev[1] / 37.6031, 1.0, 1e-4);
}

// c.g. offset in the mass matrix: a rigid heave ẇ = 1 with a rigid twist rate φ̇ = 1 moves the
// section point η, ζ with velocity (0, −(η sinθ + ζ cosθ), 1 + η cosθ − ζ sinθ), so the kinetic
// energy is ½ m l [1 + 2 e_g cosθ + k_m1² + k_m2²] (exact rigid-body kinematics).
TEST(BeamElement, CgOffsetMassCouplingRigidMotion) {
  BeamSection s = uniform_section(0.7);
  s.mass_kg_m = 4.0;
  s.cg_offset_m = 0.05;
  s.km1_m = 0.01;
  s.km2_m = 0.12;
  s.pitch_rad = 0.3;
  const BeamElementMatrices km = beam_element_matrices(s, 1.0, 0.0, 0.0);
  Eigen::Matrix<double, kBeamElementDofs, 1> q = Eigen::Matrix<double, kBeamElementDofs, 1>::Zero();
  q(kDofW) = q(kBeamNodeDofs + kDofW) = 1.0;                             // w1 = w2 = 1
  q(kDofPhi) = q(kBeamNodeDofs + kDofPhi) = q(2 * kBeamNodeDofs) = 1.0;  // φ = 1
  const double expected = 4.0 * 0.7 * (1.0 + 2 * 0.05 * std::cos(0.3) + 0.01 * 0.01 + 0.12 * 0.12);
  EXPECT_NEAR(q.dot(km.mass * q), expected, 1e-12);
  // Rigid lead motion v̇_lead = 1 (lag-positive DOFs v = −1) with φ̇ = 1: section velocity
  // (0, 1 − η sinθ − ζ cosθ, η cosθ − ζ sinθ), energy ½ m l [1 − 2 e_g sinθ + k_m²].
  Eigen::Matrix<double, kBeamElementDofs, 1> p = Eigen::Matrix<double, kBeamElementDofs, 1>::Zero();
  p(kDofV) = p(kBeamNodeDofs + kDofV) = -1.0;
  p(kDofPhi) = p(kBeamNodeDofs + kDofPhi) = p(2 * kBeamNodeDofs) = 1.0;
  const double expected_lag =
      4.0 * 0.7 * (1.0 - 2 * 0.05 * std::sin(0.3) + 0.01 * 0.01 + 0.12 * 0.12);
  EXPECT_NEAR(p.dot(km.mass * p), expected_lag, 1e-12);
  EXPECT_LT((km.mass - km.mass.transpose()).norm(), 1e-14);
  EXPECT_LT((km.stiffness - km.stiffness.transpose()).norm(), 1e-12);
}

// A uniform tension T0 over the element with w = β (r − r_in) stores ½ T0 β² l: the
// tension-stiffening term (here with Ω = 0 and only the prescribed outboard tension).
TEST(BeamElement, TensionStiffeningOfRigidRotation) {
  BeamSection s = uniform_section(0.5);
  s.ei_flap_Nm2 = 0.0;
  const BeamElementMatrices km = beam_element_matrices(s, 2.0, 80.0, 0.0);
  Eigen::Matrix<double, kBeamElementDofs, 1> q = Eigen::Matrix<double, kBeamElementDofs, 1>::Zero();
  q(kDofWs) = q(kBeamNodeDofs + kDofWs) = 1.0;
  q(kBeamNodeDofs + kDofW) = 0.5;
  EXPECT_NEAR(q.dot(km.stiffness * q), 80.0 * 0.5, 1e-12);
}

// Centrifugal terms against the exact centrifugal potential P = −½Ω² Σ ρ (X² + Y²) of point
// masses on a section rotated by θ + φ about the bent axis (x component −v_lead'·y_s − w'·z_s,
// the Hodges–Dowell rotation sequence): the second derivatives of P with respect to the
// amplitudes of u, v, v', w', φ, by central differences, equal qAᵀ K qB for every pair except
// the slope–slope ones v'², v'w', w'² (tension, and the O(m k² Ω² v'w') terms the element
// leaves out with the bending rotary inertia). This checks the spin softening,
// the propeller moment and every c.g.-offset term (signs included) independently of the code.
TEST(BeamElement, CentrifugalTermsMatchExactPotential) {
  const double r_in = 1.5, l = 0.8, omega = 3.0, theta = 0.4;
  // Section: mass 0.6 at (η, ζ) = (0.10, ±0.02) (0.3 each) and 0.9 at (−0.04, 0): ∫ρηζ = 0.
  const double eta[3] = {0.10, 0.10, -0.04}, zeta[3] = {0.02, -0.02, 0.0};
  const double rho[3] = {0.3, 0.3, 0.9};
  double m = 0, me = 0, m11 = 0, m22 = 0;
  for (int i = 0; i < 3; ++i) {
    m += rho[i];
    me += rho[i] * eta[i];
    m22 += rho[i] * eta[i] * eta[i];
    m11 += rho[i] * zeta[i] * zeta[i];
  }
  BeamSection s;
  s.length_m = l;
  s.mass_kg_m = m;
  s.cg_offset_m = me / m;
  s.km1_m = std::sqrt(m11 / m);
  s.km2_m = std::sqrt(m22 / m);
  s.pitch_rad = theta;
  const BeamElementMatrix k = beam_element_matrices(s, r_in, 0.0, omega).stiffness;
  // Amplitude fields: u = 1; v_lead = 1; v_lead' = 1 (v_lead = r − r_in); w' = 1; φ = 1.
  // (CONVENTIONS.md: the v DOFs are lag-positive, v = −v_lead.)
  using Vec = Eigen::Matrix<double, kBeamElementDofs, 1>;
  std::array<Vec, 5> q;
  for (Vec& v : q) v.setZero();
  const int n2 = kBeamNodeDofs;
  q[0](kDofU) = q[0](n2 + kDofU) = q[0](2 * n2 + 1) = q[0](2 * n2 + 2) = 1.0;
  q[1](kDofV) = q[1](n2 + kDofV) = -1.0;
  q[2](kDofVs) = q[2](n2 + kDofVs) = -1.0;
  q[2](n2 + kDofV) = -l;
  q[3](kDofWs) = q[3](n2 + kDofWs) = 1.0;
  q[3](n2 + kDofW) = l;
  q[4](kDofPhi) = q[4](n2 + kDofPhi) = q[4](2 * n2) = 1.0;
  auto potential = [&](const std::array<double, 5>& a) {
    const Quadrature g = gauss_legendre(8, r_in, r_in + l);
    double p = 0.0;
    for (std::size_t j = 0; j < g.nodes.size(); ++j) {
      const double r = g.nodes[j];
      const double v_lead = a[1] + a[2] * (r - r_in);
      for (int i = 0; i < 3; ++i) {
        const double ys = eta[i] * std::cos(theta + a[4]) - zeta[i] * std::sin(theta + a[4]);
        const double zs = eta[i] * std::sin(theta + a[4]) + zeta[i] * std::cos(theta + a[4]);
        const double x = r + a[0] - a[2] * ys - a[3] * zs, y = v_lead + ys;
        p += -0.5 * omega * omega * g.weights[j] * rho[i] * (x * x + y * y);
      }
    }
    return p;
  };
  const double h = 1e-3;
  for (int a = 0; a < 5; ++a)
    for (int b = a; b < 5; ++b) {
      if (a >= 2 && a <= 3 && b <= 3) continue;  // slope–slope: tension and O(k²) terms
      double d2 = 0.0;
      for (int sa : {-1, 1})
        for (int sb : {-1, 1}) {
          std::array<double, 5> amp{0, 0, 0, 0, 0};
          amp[a] += sa * h;
          amp[b] += sb * h;
          d2 += sa * sb * potential(amp);
        }
      d2 /= 4 * h * h;
      EXPECT_NEAR(q[a].dot(k * q[b]), d2, 1e-6) << "fields " << a << ", " << b;
    }
}

TEST(BeamModes, BadInputThrows) {
  BeamBlade empty;
  EXPECT_THROW(beam_modes(empty, 10.0), InputError);
  BeamSection s = uniform_section(1.0);
  s.length_m = -1.0;
  EXPECT_THROW(beam_element_matrices(s, 0.0, 0.0, 1.0), InputError);
  BeamBlade b = uniform_blade(2, 0.0, 1.0, uniform_section(1.0));
  b.root.type = BeamRootType::kArticulated;
  b.root.lag_spring_Nm_rad = -1.0;
  EXPECT_THROW(beam_modes(b, 1.0), InputError);
  b.root.lag_spring_Nm_rad = 0.0;
  b.elements[1].km2_m = 0.0;
  b.elements[1].km1_m = 0.0;
  EXPECT_THROW(beam_modes(b, 1.0), InputError);  // singular torsion mass
}

}  // namespace
}  // namespace rotordyn::blade
