// Extended Myklestad transfer matrices (seed 001 Eqs 21–32, 45–50, Appendix B): validation
// against closed forms, the validated 15-DOF finite element (beam_modes) on the same blades, and
// the seed 001 sample-blade frequency placement (docs/theory/myklestad.md).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/blade/myklestad.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {
namespace {

constexpr double kPi = std::numbers::pi;
using cd = std::complex<double>;

BeamSection section(double m, double ei_flap, double ei_lag, double gj, double km2) {
  BeamSection s;
  s.mass_kg_m = m;
  s.ei_flap_Nm2 = ei_flap;
  s.ei_lag_Nm2 = ei_lag;
  s.gj_Nm2 = gj;
  s.ea_N = 1e9;  // the FE carries extension; keep it far above the compared modes
  s.km2_m = km2;
  return s;
}

BeamBlade uniform_blade(int n_elements, double root_m, double length_m, BeamSection s) {
  BeamBlade b;
  b.root_radius_m = root_m;
  s.length_m = length_m / n_elements;
  b.elements.assign(n_elements, s);
  return b;
}

MyklestadStation station(double radius_m, double mass_kg, double inertia_kg_m2) {
  MyklestadStation st;
  st.radius_m = radius_m;
  st.mass_kg = mass_kg;
  st.torsion_inertia_kg_m2 = inertia_kg_m2;
  return st;
}

std::vector<double> frequencies_of(const MyklestadModes& modes, BeamModeKind kind) {
  std::vector<double> out;
  for (const MyklestadMode& m : modes.modes)
    if (m.kind == kind) out.push_back(m.frequency_rad_s);
  return out;
}

// Non-rotating uniform cantilever, Euler–Bernoulli: ω √(m L⁴/EI) = 3.5160, 22.0345, 61.6972
// (Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-1; issue 4). The lumped-mass
// model converges as 1/N² (error ratio ≈ 4 when N doubles) from below; checked in flap and in
// lag (EI_lag = 4 EI_flap, so lag frequencies are exactly twice the flap ones).
TEST(Myklestad, NonRotatingCantileverConvergesAsInverseSquare) {
  const double length = 2.0, m = 3.0, ei = 50.0;
  const double published[3] = {3.5160, 22.0345, 61.6972};
  // Roots β_k L of cos βL cosh βL = −1 to 16 digits, for the convergence ratios (the 5-digit
  // published values are too coarse at 1e-5 errors).
  const double beta_l[3] = {1.875104068711961, 4.694091132974175, 7.854757438237613};
  const double scale = std::sqrt(m * std::pow(length, 4) / ei);
  const BeamBlade blade = uniform_blade(1, 0.4, length, section(m, ei, 4.0 * ei, 1e6, 0.01));
  double prev_err[3] = {0, 0, 0};
  for (int n : {10, 20, 40, 80, 160}) {
    const MyklestadModes modes = myklestad_modes(blade, 0.0, n, 6);
    const auto flap = frequencies_of(modes, BeamModeKind::kFlap);
    const auto lag = frequencies_of(modes, BeamModeKind::kLag);
    ASSERT_GE(flap.size(), 3u);
    ASSERT_GE(lag.size(), 1u);
    EXPECT_NEAR(lag[0] / flap[0], 2.0, 1e-9);
    for (int k = 0; k < 3; ++k) {
      const double err = flap[k] * scale / (beta_l[k] * beta_l[k]) - 1.0;
      EXPECT_LT(err, 0.0) << n << " segments, mode " << k + 1;
      if (n > 10) {
        EXPECT_GT(prev_err[k] / err, 3.5) << n << " segments, mode " << k + 1;
        EXPECT_LT(prev_err[k] / err, 4.5) << n << " segments, mode " << k + 1;
      }
      prev_err[k] = err;
    }
    if (n == 160) {  // converged to the 5-digit published values
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(flap[k] * scale / published[k], 1.0, 2e-4) << "mode " << k + 1;
    }
  }
}

// Rotating uniform blade, hingeless and articulated (with pitch 0.3 rad and a pitch spring, so
// that a torsion mode is among the first five): Myklestad vs the validated 15-DOF finite element
// beam_modes on the very same blade (issue 4: agree to 0.5% on the first five modes), kind by
// kind; and closer with more stations (1/N² convergence to the FE answer).
TEST(Myklestad, RotatingUniformBladeMatchesFiniteElement) {
  for (int articulated = 0; articulated < 2; ++articulated) {
    const double root = articulated ? 0.05 : 0.0;
    BeamSection s = section(1.0, 1.0, 4.0, 2.0, 0.05);
    s.pitch_rad = 0.3;
    BeamBlade blade = uniform_blade(16, root, 1.0 - root, s);
    if (articulated) {
      blade.root.type = BeamRootType::kArticulated;
      blade.root.pitch_spring_Nm_rad = 0.5;
      blade.root.lag_spring_Nm_rad = 0.2;
    }
    const double omega = 6.0;
    const std::vector<BeamMode> fe = beam_modes(blade, omega, 5);
    for (int n : {40, 128}) {
      const MyklestadModes mk = myklestad_modes(blade, omega, n, 5);
      ASSERT_EQ(mk.modes.size(), 5u);
      for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(mk.modes[k].kind, fe[k].kind) << "mode " << k + 1;
        EXPECT_NEAR(mk.modes[k].frequency_rad_s / fe[k].frequency_rad_s, 1.0, n == 40 ? 5e-3 : 5e-4)
            << (articulated ? "articulated" : "hingeless") << ", " << n << " segments, mode "
            << k + 1;
        EXPECT_NEAR(mk.modes[k].frequency_per_rev, mk.modes[k].frequency_rad_s / omega, 1e-12);
        EXPECT_NEAR(mk.modes[k].frequency_Hz, mk.modes[k].frequency_rad_s / (2 * kPi), 1e-12);
      }
    }
  }
}

// Twisted blade (pitch varying element by element, 0.5 → −0.2 rad): the rotated flexibilities
// of Eqs B4–B12 against the FE's rotated stiffnesses, first five modes, and the first flap mode
// shape against the FE nodal values (every 8th station is an FE node).
TEST(Myklestad, TwistedBladeFrequenciesAndShapeMatchFiniteElement) {
  BeamBlade blade = uniform_blade(16, 0.1, 0.9, section(1.0, 1.0, 10.0, 1.0, 0.06));
  for (int e = 0; e < 16; ++e) blade.elements[e].pitch_rad = 0.5 - 0.7 * (e + 0.5) / 16.0;
  const double omega = 4.0;
  const std::vector<BeamMode> fe = beam_modes(blade, omega, 5);
  const MyklestadModes mk = myklestad_modes(blade, omega, 128, 5);
  ASSERT_EQ(mk.modes.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(mk.modes[k].kind, fe[k].kind) << "mode " << k + 1;
    EXPECT_NEAR(mk.modes[k].frequency_rad_s / fe[k].frequency_rad_s, 1.0, 5e-4) << k + 1;
  }
  const int first_flap = fe[0].kind == BeamModeKind::kFlap ? 0 : 1;
  const Eigen::VectorXd w_fe = beam_nodal_values(fe[first_flap].shape, 16, kDofW);
  const Eigen::VectorXd v_fe = beam_nodal_values(fe[first_flap].shape, 16, kDofV);
  const MyklestadMode& m = mk.modes[first_flap];
  for (int i = 0; i <= 16; ++i) {
    EXPECT_NEAR(m.flap_m(8 * i) / m.flap_m(128), w_fe(i) / w_fe(16), 2e-3) << "node " << i;
    EXPECT_NEAR(m.lag_m(8 * i) / m.flap_m(128), v_fe(i) / w_fe(16), 2e-3) << "node " << i;
  }
}

// Sign of the twist coupling from geometry alone: at constant pitch θ (leading edge up) a beam
// with a weak flatwise axis bends along the section normal, which points to (−sinθ, cosθ) in
// (lead, up); so the weak-axis mode has lag deflection X = +tanθ · Z (CONVENTIONS.md: lag
// positive backwards), and the frequencies are those of EI_flap and EI_lag alone.
TEST(Myklestad, ConstantPitchWeakAxisModeLagsUnderPositivePitch) {
  const double theta = 30.0 * kPi / 180.0;
  BeamSection s = section(1.0, 1.0, 9.0, 1e6, 0.01);
  s.pitch_rad = theta;
  const MyklestadModes mk = myklestad_modes(uniform_blade(1, 0.0, 1.0, s), 0.0, 100, 2);
  ASSERT_EQ(mk.modes.size(), 2u);
  EXPECT_NEAR(mk.modes[1].frequency_rad_s / mk.modes[0].frequency_rad_s, 3.0, 1e-9);
  EXPECT_NEAR(mk.modes[0].lag_m(100) / mk.modes[0].flap_m(100), std::tan(theta), 1e-9);
  EXPECT_NEAR(mk.modes[0].flap_fraction, std::cos(theta) * std::cos(theta), 1e-9);
}

// C.g. offset ahead of the elastic axis (e_g = 0.04, k_m2 = 0.07, twisted 0.4 → 0 rad): the
// inertial and centrifugal flap–lag–torsion couplings of the lumped stations against the FE,
// whose c.g. terms are checked against the exact centrifugal potential in test_beam_modes.cpp
// (CentrifugalTermsMatchExactPotential). Hingeless and articulated, first five modes.
TEST(Myklestad, CgOffsetCouplingMatchesFiniteElement) {
  for (int articulated = 0; articulated < 2; ++articulated) {
    BeamSection s = section(1.0, 1.0, 6.0, 0.8, 0.07);
    s.cg_offset_m = 0.04;
    s.km1_m = 0.01;
    BeamBlade blade = uniform_blade(16, 0.06, 0.94, s);
    for (int e = 0; e < 16; ++e) blade.elements[e].pitch_rad = 0.4 * (1.0 - (e + 0.5) / 16.0);
    if (articulated) {
      blade.root.type = BeamRootType::kArticulated;
      blade.root.pitch_spring_Nm_rad = 0.3;
    }
    const double omega = 5.0;
    const std::vector<BeamMode> fe = beam_modes(blade, omega, 5);
    const MyklestadModes mk = myklestad_modes(blade, omega, 80, 5);
    ASSERT_EQ(mk.modes.size(), 5u);
    for (int k = 0; k < 5; ++k) {
      EXPECT_EQ(mk.modes[k].kind, fe[k].kind) << "mode " << k + 1;
      EXPECT_NEAR(mk.modes[k].frequency_rad_s / fe[k].frequency_rad_s, 1.0, 5e-4)
          << (articulated ? "articulated" : "hingeless") << ", mode " << k + 1;
      EXPECT_NEAR(mk.modes[k].torsion_fraction, fe[k].torsion_fraction, 2e-3) << k + 1;
    }
  }
  // Forced response with the offsets: a static flap load at Ω = 0 twists the blade only
  // through the c.g. inertia, which is zero at ω = 0, so φ = 0 exactly; at ω > 0 it is not.
  BeamSection s = section(1.0, 1.0, 6.0, 0.8, 0.07);
  s.cg_offset_m = 0.04;
  const MyklestadBlade mb = myklestad_blade(uniform_blade(1, 0.0, 1.0, s), 20);
  MyklestadAirloads loads;
  loads.flap_force_N = Eigen::VectorXcd::Constant(21, 1.0);
  EXPECT_EQ(std::abs(myklestad_forced_response(mb, 0.0, 0, loads).twist_rad(20)), 0.0);
  EXPECT_GT(std::abs(myklestad_forced_response(mb, 1.0, 1, loads).twist_rad(20)), 1e-6);
}

// The centrifugal-mass option (BeamSection::centrifugal_mass_kg_m, seed 002 damage study): the
// Ω² terms come from m_cf, the inertia from m; Myklestad against the FE with the same option on
// the outboard quarter of the blade.
TEST(Myklestad, CentrifugalMassOptionMatchesFiniteElement) {
  BeamSection s = section(1.0, 1.0, 5.0, 1.0, 0.05);
  s.cg_offset_m = 0.02;
  BeamBlade blade = uniform_blade(16, 0.05, 0.95, s);
  for (int e = 12; e < 16; ++e) {
    blade.elements[e].mass_kg_m = 0.5;
    blade.elements[e].centrifugal_mass_kg_m = 1.0;
  }
  blade.root.type = BeamRootType::kArticulated;
  blade.root.pitch_spring_Nm_rad = 0.4;
  const std::vector<BeamMode> fe = beam_modes(blade, 6.0, 5);
  const MyklestadModes mk = myklestad_modes(blade, 6.0, 80, 5);
  ASSERT_EQ(mk.modes.size(), 5u);
  for (int k = 0; k < 5; ++k)
    EXPECT_NEAR(mk.modes[k].frequency_rad_s / fe[k].frequency_rad_s, 1.0, 5e-4) << k + 1;
}

// Teetering rotor (seed 001 Eqs 45, 46). A stiff blade teetering about the rotor centre is a
// rigid body turning about an axis through the centre of rotation: ν = 1 exactly for any hub arm
// r_0 (the arm's foreshortening under the tension is Eq. 25 over the arm), plus K/(I_c Ω²) with
// a teeter spring, I_c = Σ m r². The FE teetering root (rigid hub arm to r_0) and Myklestad
// agree on the first five modes of an elastic blade, teeter and collective families both.
TEST(Myklestad, TeeteringRoot) {
  const double radius = 4.0, omega = 30.0, m = 5.0;
  const double big = 1e4 * m * omega * omega * std::pow(radius, 4);
  for (double r0 : {0.0, 0.4}) {
    BeamBlade stiff = uniform_blade(4, r0, radius - r0, section(m, big, big, 1e12, 0.1));
    stiff.root.type = BeamRootType::kTeetering;
    stiff.root.pitch_spring_Nm_rad = 1e12;
    MyklestadBlade mb = myklestad_blade(stiff, 60);
    double i_c = 0;
    for (const MyklestadStation& st : mb.stations) i_c += st.mass_kg * st.radius_m * st.radius_m;
    mb.root.flap_spring_Nm_rad = 0.25 * i_c * omega * omega;
    const MyklestadModes mk = myklestad_modes(mb, omega, 1);
    ASSERT_EQ(mk.modes.size(), 1u);
    EXPECT_NEAR(std::pow(mk.modes[0].frequency_per_rev, 2), 1.25, 1e-6) << "r0 " << r0;
    EXPECT_NEAR(mk.modes[0].flap_m(60) / mk.modes[0].flap_m(30), radius / mb.stations[30].radius_m,
                1e-5);  // rigid rotation about the centre
  }
  for (double r0 : {0.0, 0.1}) {
    BeamBlade blade = uniform_blade(16, r0, 1.0 - r0, section(1.0, 1.0, 4.0, 2.0, 0.05));
    blade.root.type = BeamRootType::kTeetering;
    blade.root.pitch_spring_Nm_rad = 0.5;
    const std::vector<BeamMode> fe = beam_modes(blade, 6.0, 5);
    const MyklestadModes mk = myklestad_modes(blade, 6.0, 80, 5);
    ASSERT_EQ(mk.modes.size(), 5u);
    for (int k = 0; k < 5; ++k) {
      EXPECT_EQ(mk.modes[k].kind, fe[k].kind) << k + 1;
      // Lag and torsion have the same root in both families (a degenerate pair, either order).
      if (fe[k].kind == BeamModeKind::kFlap) {
        EXPECT_EQ(mk.modes[k].symmetry, fe[k].symmetry) << k + 1;
      }
      EXPECT_NEAR(mk.modes[k].frequency_rad_s / fe[k].frequency_rad_s, 1.0, 5e-4)
          << "r0 " << r0 << ", mode " << k + 1;
    }
  }
}

// Close roots: an untwisted blade has D(ω) = D_flap(ω) · D_lag(ω); with EI_lag = 1.004² EI_flap
// every lag frequency is 1.004 × the flap one (exactly, non-rotating), closer than the 2% scan
// step, so the pair shows no sign change between samples. The local-minimum test must still
// find both roots of each pair.
TEST(Myklestad, ClosePairsInsideOneScanStepAreFound) {
  const double ratio = 1.004;
  const BeamBlade blade = uniform_blade(1, 0.0, 1.0, section(1.0, 1.0, ratio * ratio, 1e6, 0.01));
  const MyklestadModes mk = myklestad_modes(blade, 0.0, 40, 6);
  const auto flap = frequencies_of(mk, BeamModeKind::kFlap);
  const auto lag = frequencies_of(mk, BeamModeKind::kLag);
  ASSERT_EQ(flap.size(), 3u);
  ASSERT_EQ(lag.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(lag[k] / flap[k], ratio, 1e-9) << "pair " << k + 1;
  // The determinant vanishes at each root found and is finite (no poles) in between.
  const MyklestadBlade mb = myklestad_blade(blade, 40);
  for (double w : flap) {
    const double d0 = myklestad_bending_determinant(mb, 0.0, w);
    const double d1 = myklestad_bending_determinant(mb, 0.0, w * 1.001);
    EXPECT_LT(std::abs(d0), 1e-6 * std::abs(d1));
  }
}

// Rigid-blade limit (seed 003 Eq. 2.8, seed 004 notes §1.2; issue 4): a very stiff uniform
// articulated blade with hinge offset e: ν_flap² = 1 + 1.5 (e/R)/(1 − e/R),
// ν_lag² = 1.5 (e/R)/(1 − e/R). The lumped sums carry an O(1/N²) error (≈ 1e-5 at N = 100).
TEST(Myklestad, RigidBladeLimitArticulated) {
  const double radius = 5.0, omega = 40.0, m = 10.0;
  for (double e_over_r : {0.03, 0.08, 0.15}) {
    const double big = 1e4 * m * omega * omega * std::pow(radius, 4);
    const double e = e_over_r * radius;
    BeamBlade blade = uniform_blade(4, e, radius - e, section(m, big, big, 1e12, 0.1));
    blade.root.type = BeamRootType::kArticulated;
    blade.root.pitch_spring_Nm_rad = 1e12;
    const MyklestadModes mk = myklestad_modes(blade, omega, 100, 2);
    const auto flap = frequencies_of(mk, BeamModeKind::kFlap);
    const auto lag = frequencies_of(mk, BeamModeKind::kLag);
    ASSERT_EQ(flap.size(), 1u);
    ASSERT_EQ(lag.size(), 1u);
    const double x = 1.5 * e_over_r / (1.0 - e_over_r);
    EXPECT_NEAR(std::pow(flap[0] / omega, 2), 1.0 + x, 1e-4) << "e/R " << e_over_r;
    EXPECT_NEAR(std::pow(lag[0] / omega, 2), x, 1e-4) << "e/R " << e_over_r;
  }
}

// Root springs and the other boundary-condition sets on a stiff (rigid) blade, against the
// rigid-body equations written from the lumped masses (Σ over the stations, computed here):
// I = Σ m (r−e)², S = Σ m (r−e); flap ν² = 1 + eS/I + K_β/(IΩ²), lag ν² = eS/I + K_ζ/(IΩ²)
// (seed 003 Eq. 2.8), Eq. 49 chordwise restraint removes the lag mode, and Eq. 50 (vertical
// spring K_v at the hinge) couples heave z and flap β:
//   det [[K_v − ω² M, −ω² S], [−ω² S, Ω²(I + eS) − ω² I]] = 0, M = Σ m.
TEST(Myklestad, RootConditionSetsOnRigidBlade) {
  const double radius = 4.0, omega = 30.0, m = 5.0, e = 0.3;
  const double big = 1e4 * m * omega * omega * std::pow(radius, 4);
  const BeamBlade fe_blade = uniform_blade(4, e, radius - e, section(m, big, big, 1e12, 0.1));
  MyklestadBlade blade = myklestad_blade(fe_blade, 80);
  double i_b = 0, s_b = 0, m_b = 0;
  for (const MyklestadStation& st : blade.stations) {
    i_b += st.mass_kg * std::pow(st.radius_m - e, 2);
    s_b += st.mass_kg * (st.radius_m - e);
    m_b += st.mass_kg;
  }
  EXPECT_NEAR(m_b, m * (radius - e), 1e-9);  // lumping conserves mass
  blade.root.type = MyklestadRootType::kArticulated;
  blade.root.pitch_spring_Nm_rad = 1e12;
  blade.root.flap_spring_Nm_rad = 0.2 * i_b * omega * omega;
  blade.root.lag_spring_Nm_rad = 0.05 * i_b * omega * omega;
  {
    const MyklestadModes mk = myklestad_modes(blade, omega, 2);
    ASSERT_EQ(mk.modes.size(), 2u);
    EXPECT_EQ(mk.modes[0].kind, BeamModeKind::kLag);
    EXPECT_NEAR(std::pow(mk.modes[0].frequency_per_rev, 2), e * s_b / i_b + 0.05, 1e-6);
    EXPECT_NEAR(std::pow(mk.modes[1].frequency_per_rev, 2), 1.0 + e * s_b / i_b + 0.2, 1e-6);
  }
  {  // Eq. 49: the lag hinge is locked; the first mode is the flap mode
    MyklestadBlade b = blade;
    b.root.type = MyklestadRootType::kFlapHingeChordwiseClamped;
    const MyklestadModes mk = myklestad_modes(b, omega, 1);
    ASSERT_EQ(mk.modes.size(), 1u);
    EXPECT_EQ(mk.modes[0].kind, BeamModeKind::kFlap);
    EXPECT_NEAR(std::pow(mk.modes[0].frequency_per_rev, 2), 1.0 + e * s_b / i_b + 0.2, 1e-6);
  }
  {  // Eq. 50 with K_β = 0
    MyklestadBlade b = blade;
    b.root.type = MyklestadRootType::kArticulatedVerticalSpring;
    b.root.flap_spring_Nm_rad = 0.0;
    b.root.vertical_spring_N_m = 3.0 * m_b * omega * omega;
    const MyklestadModes mk = myklestad_modes(b, omega, 3);
    // Closed-form roots of the 2 × 2 rigid heave–flap problem, in λ = ω².
    const double a = m_b * i_b - s_b * s_b;
    const double kf = omega * omega * (i_b + e * s_b), kv = b.root.vertical_spring_N_m;
    const double bq = -(kv * i_b + kf * m_b), c = kv * kf;
    const double disc = std::sqrt(bq * bq - 4 * a * c);
    const double lam1 = (-bq - disc) / (2 * a), lam2 = (-bq + disc) / (2 * a);
    const auto flap = frequencies_of(mk, BeamModeKind::kFlap);
    ASSERT_EQ(flap.size(), 2u);
    EXPECT_NEAR(flap[0] * flap[0] / lam1, 1.0, 1e-6);
    EXPECT_NEAR(flap[1] * flap[1] / lam2, 1.0, 1e-5);  // elastic correction ≈ 3e-6
  }
  {  // Eq. 47 rigid rotor: a stiff cantilever has no mode below the elastic ones
    MyklestadBlade b = blade;
    b.root.type = MyklestadRootType::kCantilever;
    const MyklestadModes mk = myklestad_modes(b, omega, 1);
    ASSERT_EQ(mk.modes.size(), 1u);
    EXPECT_GT(mk.modes[0].frequency_per_rev, 50.0);
  }
  // Teetering rotor (Eqs 45, 46): collective rows at harmonics 0, b, 2b; teeter otherwise.
  EXPECT_EQ(teetering_root_type(0, 2), MyklestadRootType::kTeeteringCollective);
  EXPECT_EQ(teetering_root_type(1, 2), MyklestadRootType::kTeeteringTeeter);
  EXPECT_EQ(teetering_root_type(4, 2), MyklestadRootType::kTeeteringCollective);
  EXPECT_EQ(teetering_root_type(3, 2), MyklestadRootType::kTeeteringTeeter);
}

// Uniform torsion (Holzer transfer): cantilever ω_k = (2k−1)π/(2L) √(GJ/(m k_m²)) (Blevins
// Table 8-19), with rotation ω² = ω0² + Ω²(k_m2² − k_m1²)/k_m² (propeller moment; Bielawa §4),
// and the rigid feathering blade on a pitch spring ν² = (k_m2² − k_m1²)/k_m² + K_φ/(I_f Ω²).
TEST(Myklestad, UniformTorsionClosedForms) {
  const double length = 1.5, m = 2.0, gj = 40.0;
  BeamSection s = section(m, 1e8, 1e8, gj, 0.15);
  s.km1_m = 0.02;
  const double km_sq = s.km1_m * s.km1_m + s.km2_m * s.km2_m;
  const BeamBlade blade = uniform_blade(3, 0.2, length, s);
  for (double omega : {0.0, 7.0}) {
    const MyklestadModes mk = myklestad_modes(blade, omega, 200, 3);
    const auto tors = frequencies_of(mk, BeamModeKind::kTorsion);
    ASSERT_EQ(tors.size(), 3u);
    for (int k = 1; k <= 3; ++k) {
      const double wave = (2 * k - 1) * kPi / (2 * length);
      const double w0_sq = wave * wave * gj / (m * km_sq);
      const double expected =
          std::sqrt(w0_sq + omega * omega * (s.km2_m * s.km2_m - s.km1_m * s.km1_m) / km_sq);
      EXPECT_NEAR(tors[k - 1] / expected, 1.0, 2e-4) << "Ω " << omega << " mode " << k;
    }
  }
  // Rigid feathering on a pitch spring.
  BeamSection stiff = s;
  stiff.gj_Nm2 = 1e9;
  BeamBlade art = uniform_blade(2, 0.2, length, stiff);
  art.root.type = BeamRootType::kArticulated;
  const double omega = 10.0, i_f = m * km_sq * length;
  art.root.pitch_spring_Nm_rad = 0.3 * i_f * omega * omega;
  art.root.flap_spring_Nm_rad = art.root.lag_spring_Nm_rad = 1e9;  // bending out of the way
  const auto tors = frequencies_of(myklestad_modes(art, omega, 50, 1), BeamModeKind::kTorsion);
  ASSERT_EQ(tors.size(), 1u);
  EXPECT_NEAR(std::pow(tors[0] / omega, 2), (s.km2_m * s.km2_m - s.km1_m * s.km1_m) / km_sq + 0.3,
              1e-6);
}

// One stiffness discontinuity inside a segment (seed 001 Eqs B1–B3, η next to station n+1) is
// the same beam as two uniform segments joined by a massless station (exactly, without tension).
TEST(Myklestad, AppendixBDiscontinuityEqualsSplitSegment) {
  const SegmentFlexibility f = segment_flexibility(2.0, 0.5, 4.0, 1.0);
  // By hand: v = 0.5/1 + 1.5/4; u = ½(0.25/1 + 3.75/4); g = ⅓(0.125/1 + 7.875/4).
  // Non-rotating: with tension the seed's T·θ_{n+1} terms are evaluated at a different station
  // in the two models, so they agree only to O(T l²/EI), not exactly.
  EXPECT_NEAR(f.v, 0.875, 1e-15);
  EXPECT_NEAR(f.u, 0.59375, 1e-15);
  EXPECT_NEAR(f.g, (0.125 + 7.875 / 4.0) / 3.0, 1e-15);
  MyklestadBlade one, two;
  MyklestadSegment g;
  g.length_m = 2.0;
  g.outboard_length_m = 0.5;
  g.ei_flap_Nm2 = 40.0;
  g.ei_lag_Nm2 = 120.0;
  g.gj_Nm2 = 3.0;
  g.ei_flap_outboard_Nm2 = 10.0;
  g.ei_lag_outboard_Nm2 = 20.0;
  g.gj_outboard_Nm2 = 0.5;
  g.pitch_rad = 0.2;
  one.segments = {g, g};
  one.stations.resize(3);
  for (int n = 0; n < 3; ++n) {
    one.stations[n] = station(1.0 + 2.0 * n, n == 0 ? 0.0 : 1.0, n == 0 ? 0.0 : 0.01);
  }
  // Split: inboard 1.5 m with (EI)_n, outboard 0.5 m with (EI)_{n+1}, massless middle station.
  MyklestadSegment in = g, out = g;
  in.length_m = 1.5;
  in.outboard_length_m = 0.0;
  out.length_m = 0.5;
  out.outboard_length_m = 0.0;
  out.ei_flap_Nm2 = 10.0;
  out.ei_lag_Nm2 = 20.0;
  out.gj_Nm2 = 0.5;
  two.segments = {in, out, in, out};
  two.stations = {one.stations[0], station(2.5, 0, 0), one.stations[1], station(4.5, 0, 0),
                  one.stations[2]};
  const MyklestadModes a = myklestad_modes(one, 0.0, 4), b = myklestad_modes(two, 0.0, 4);
  ASSERT_EQ(a.modes.size(), 4u);
  ASSERT_EQ(b.modes.size(), 4u);
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(a.modes[k].frequency_rad_s / b.modes[k].frequency_rad_s, 1.0, 1e-10);
}

// Seed 001 sample blade (hsh, notes §2.1 and §3.1; seed L319–349): R = 28 ft, flap and lag
// hinges at e = 12.625 in, 222 rpm, uniform 0.5 lb/in, I_flat = 2.5 in⁴, I_edge = 27 in⁴ of
// aluminium (E not given: 10.0e6 psi chosen), −4° linear twist (zero at 0.75R), articulated,
// torsionally rigid (stiff GJ and pitch link). Seed §3.1 (L1098–1110): first flatwise elastic
// mode between 2 and 3/rev, second near 5/rev, third near 8/rev; first edgewise between 3 and
// 4/rev. Found (96 segments): flap 1.029 (rigid), 2.702, 5.128, 8.512; lag 0.242 (rigid),
// 3.753. "Near 8" is read as within 10%.
TEST(Myklestad, SeedBladeFrequencyPlacement) {
  const double in = 0.0254, lbf = 4.4482216152605, lbm = 0.45359237;
  const double radius = 336 * in, e = 12.625 * in, omega = 222.0 * 2 * kPi / 60;
  const double youngs_psi = 10.0e6;
  const double ei_flap = youngs_psi * 2.5 * lbf * in * in, ei_lag = youngs_psi * 27 * lbf * in * in;
  const double m = 0.5 * lbm / in;  // 0.5 lb/in weight, mass per metre
  BeamBlade blade = uniform_blade(24, e, radius - e, section(m, ei_flap, ei_lag, 1e7, 0.1));
  for (int k = 0; k < 24; ++k) {
    const double r = e + (k + 0.5) * (radius - e) / 24;
    blade.elements[k].pitch_rad = -4.0 * kPi / 180 * (r / radius - 0.75) / (1 - e / radius);
  }
  blade.root.type = BeamRootType::kArticulated;
  blade.root.pitch_spring_Nm_rad = 1e7;
  const MyklestadModes mk = myklestad_modes(blade, omega, 96, 7);
  std::vector<double> flap, lag;
  for (const MyklestadMode& md : mk.modes) {
    if (md.kind == BeamModeKind::kFlap) flap.push_back(md.frequency_per_rev);
    if (md.kind == BeamModeKind::kLag) lag.push_back(md.frequency_per_rev);
  }
  ASSERT_GE(flap.size(), 4u);
  ASSERT_GE(lag.size(), 2u);
  // Rigid modes: the hinge-offset closed forms of the rigid-blade test.
  const double x = 1.5 * e / (radius - e);
  EXPECT_NEAR(flap[0], std::sqrt(1 + x), 1e-3);
  EXPECT_NEAR(lag[0], std::sqrt(x), 1e-3);
  EXPECT_GT(flap[1], 2.0);
  EXPECT_LT(flap[1], 3.0);
  EXPECT_NEAR(flap[2], 5.0, 0.5);
  EXPECT_NEAR(flap[3], 8.0, 0.8);
  EXPECT_GT(lag[1], 3.0);
  EXPECT_LT(lag[1], 4.0);
}

// Quasi-static response (ω = 0, Ω = 0) of a uniform cantilever to a uniform load q lumped at the
// stations (q × tributary span): root shear qL and root moment qL²/2 exactly (the lumped loads
// have the right resultant and first moment), tip deflection qL⁴/(8EI) (Euler–Bernoulli) up to
// the O(1/N²) lumping error. At constant pitch θ a vertical load deflects the section along
// (Z, X) = qL⁴/8 (cos²θ/EI_f + sin²θ/EI_l, (1/EI_f − 1/EI_l) sinθ cosθ) (bending about the
// principal axes), which checks the rotated flexibilities independently of the code.
TEST(Myklestad, QuasiStaticUniformLoadMatchesBeamTheory) {
  const double length = 2.0, ei_f = 30.0, ei_l = 200.0, q = 1.5, theta = 0.4;
  BeamSection s = section(1.0, ei_f, ei_l, 10.0, 0.05);
  s.pitch_rad = theta;
  const int n = 200;
  const MyklestadBlade blade = myklestad_blade(uniform_blade(2, 0.5, length, s), n);
  MyklestadAirloads loads;
  loads.flap_force_N = Eigen::VectorXcd::Constant(n + 1, q * length / n);
  loads.flap_force_N(0) *= 0.5;
  loads.flap_force_N(n) *= 0.5;
  const MyklestadForcedResponse r = myklestad_forced_response(blade, 0.0, 0, loads);
  EXPECT_NEAR(r.root_flap_shear_N.real(), q * length, 1e-12);
  EXPECT_NEAR(r.root_flap_moment_Nm.real(), 0.5 * q * length * length, 1e-12);
  EXPECT_NEAR(std::abs(r.root_lag_shear_N), 0.0, 1e-12);
  const double c = std::cos(theta), sn = std::sin(theta), base = q * std::pow(length, 4) / 8;
  EXPECT_NEAR(r.flap_m(n).real() / (base * (c * c / ei_f + sn * sn / ei_l)), 1.0, 1e-4);
  EXPECT_NEAR(r.lag_m(n).real() / (base * (1 / ei_f - 1 / ei_l) * sn * c), 1.0, 1e-4);
  EXPECT_NEAR(std::abs(r.flap_m(0)), 0.0, 1e-14);  // clamped
  EXPECT_NEAR(std::abs(r.flap_slope(0)), 0.0, 1e-14);
}

// Forced response of a stiff articulated blade (e = 0) at ω = Ω, the flap resonance ν = 1: only
// the aerodynamic damping of Eq. 24 limits it. Single-DOF rigid flap equation from the lumped
// stations: β = Σ F_n r_n / (I (Ω² − ω²) + jω Σ C_n r_n²), C_n = a c l_n (ρ/2) Ω r_n, and the
// root shear S_0 = Σ F_n + Σ (m_n ω² − jωC_n) r_n β. The continuous limit of the damping is
// the Lock-number form Σ C_n r_n² → γ I Ω / 8, γ = ρ a c R⁴ / I (Bramwell, Helicopter
// Dynamics, §5), so the resonant tip response is β = −j 8 M / (γ I Ω²).
TEST(Myklestad, RigidFlapResonanceLimitedByAerodynamicDamping) {
  const double radius = 5.0, omega = 30.0, m = 8.0, chord = 0.4, rho = 1.2;
  const double big = 1e5 * m * omega * omega * std::pow(radius, 4);
  BeamBlade fe_blade = uniform_blade(1, 0.0, radius, section(m, big, big, 1e12, 0.1));
  fe_blade.root.type = BeamRootType::kArticulated;
  fe_blade.root.pitch_spring_Nm_rad = 1e12;
  const int n = 100;
  const MyklestadBlade blade = myklestad_blade(fe_blade, n);
  MyklestadAirloads loads;
  loads.chord_m = Eigen::VectorXd::Constant(n + 1, chord);
  loads.air_density_kg_m3 = rho;
  loads.flap_force_N.resize(n + 1);
  double damping = 0, inertia = 0;
  for (int k = 0; k <= n; ++k) {
    const double r = blade.stations[k].radius_m;
    loads.flap_force_N(k) = cd(20.0 * r / radius, -5.0);  // mixed cos/sin phase
    const double l_n = (k == 0 || k == n) ? 0.5 * radius / n : radius / n;
    const double c_n = 5.73 * chord * l_n * 0.5 * rho * omega * r;
    damping += c_n * r * r;
    inertia += blade.stations[k].mass_kg * r * r;
  }
  cd m_aero = 0, f_sum = 0;
  for (int k = 0; k <= n; ++k) {
    m_aero += loads.flap_force_N(k) * blade.stations[k].radius_m;
    f_sum += loads.flap_force_N(k);
  }
  const cd jw(0.0, omega);
  const cd beta = m_aero / (jw * damping);  // I(Ω² − ω²) = 0 at ω = Ω
  const MyklestadForcedResponse r = myklestad_forced_response(blade, omega, 1, loads);
  EXPECT_NEAR(std::abs(r.flap_slope(n) / beta - 1.0), 0.0, 1e-5);
  EXPECT_NEAR(std::abs(r.flap_m(n) / (beta * radius) - 1.0), 0.0, 1e-5);
  cd s0 = f_sum;
  for (int k = 0; k <= n; ++k) {
    const double rk = blade.stations[k].radius_m;
    const double l_n = (k == 0 || k == n) ? 0.5 * radius / n : radius / n;
    const double c_n = 5.73 * chord * l_n * 0.5 * rho * omega * rk;
    s0 += (blade.stations[k].mass_kg * omega * omega - jw * c_n) * rk * beta;
  }
  EXPECT_NEAR(std::abs(r.root_flap_shear_N / s0 - 1.0), 0.0, 1e-5);
  EXPECT_NEAR(std::abs(r.root_flap_moment_Nm), 0.0, 1e-6 * std::abs(m_aero));  // hinge
  // Lock-number limit of the Eq. 24 damping.
  const double lock = rho * 5.73 * chord * std::pow(radius, 4) / inertia;
  EXPECT_NEAR(damping / (lock * inertia * omega / 8.0), 1.0, 1e-3);
}

// Lag damper (seed 001 Eq. 32, M_0^E = jωC_D θ_0^E) on a stiff articulated blade, forced in lag
// at 2Ω: single-DOF rigid lag ζ = Σ D_n (r_n − e) / (I(ν²Ω² − ω²) + jωC_D), ν² = eS/I, and the
// root lag moment equals the damper moment jωC_D ζ.
TEST(Myklestad, LagDamperForcedResponse) {
  const double radius = 6.0, omega = 25.0, m = 9.0, e = 0.4;
  const double big = 1e5 * m * omega * omega * std::pow(radius, 4);
  const BeamBlade fe_blade = uniform_blade(2, e, radius - e, section(m, big, big, 1e12, 0.1));
  MyklestadBlade blade = myklestad_blade(fe_blade, 60);
  blade.root.type = MyklestadRootType::kArticulated;
  blade.root.pitch_spring_Nm_rad = 1e12;
  double i_b = 0, s_b = 0;
  for (const MyklestadStation& st : blade.stations) {
    i_b += st.mass_kg * std::pow(st.radius_m - e, 2);
    s_b += st.mass_kg * (st.radius_m - e);
  }
  blade.root.lag_damper_Nms_rad = 0.3 * i_b * omega;
  MyklestadAirloads loads;
  loads.lag_force_N = Eigen::VectorXcd::Constant(61, cd(3.0, 1.0));
  cd m_lag = 0;
  for (int k = 0; k <= 60; ++k) m_lag += loads.lag_force_N(k) * (blade.stations[k].radius_m - e);
  const double w = 2 * omega;
  const cd zeta = m_lag / (i_b * (e * s_b / i_b * omega * omega - w * w) +
                           cd(0.0, w * blade.root.lag_damper_Nms_rad));
  const MyklestadForcedResponse r = myklestad_forced_response(blade, omega, 2, loads);
  EXPECT_NEAR(std::abs(r.lag_slope(60) / zeta - 1.0), 0.0, 1e-5);
  EXPECT_NEAR(
      std::abs(r.root_lag_moment_Nm / (cd(0.0, w * blade.root.lag_damper_Nms_rad) * zeta) - 1.0),
      0.0, 1e-5);
  EXPECT_NEAR(std::abs(r.flap_m(60)), 0.0, 1e-12);  // no flap load, no flap response
}

TEST(Myklestad, BadInputThrows) {
  const BeamBlade blade = uniform_blade(4, 0.0, 1.0, section(1, 1, 1, 1, 0.1));
  EXPECT_THROW(myklestad_blade(blade, 3), InputError);  // fewer segments than elements
  BeamBlade offset = blade;
  offset.elements[2].tension_axis_offset_m = 0.01;
  EXPECT_THROW(myklestad_blade(offset, 8), InputError);
  BeamBlade delta3 = blade;
  delta3.root.type = BeamRootType::kArticulated;
  delta3.root.pitch_flap_coupling = 0.3;
  EXPECT_THROW(myklestad_blade(delta3, 8), InputError);
  EXPECT_THROW(myklestad_modes(blade, 1.0, 8, 0), InputError);
  MyklestadBlade mb = myklestad_blade(blade, 8);
  mb.root.lag_spring_Nm_rad = -1.0;
  EXPECT_THROW(myklestad_modes(mb, 1.0, 2), InputError);
  mb = myklestad_blade(blade, 8);
  mb.segments[3].ei_lag_Nm2 = 0.0;
  EXPECT_THROW(myklestad_modes(mb, 1.0, 2), InputError);
  mb = myklestad_blade(blade, 8);
  mb.stations[5].radius_m += 0.01;  // radii inconsistent with the segment lengths
  EXPECT_THROW(myklestad_modes(mb, 1.0, 2), InputError);
  mb = myklestad_blade(blade, 8);
  MyklestadAirloads loads;
  loads.flap_force_N = Eigen::VectorXcd::Zero(5);  // 9 stations expected
  EXPECT_THROW(myklestad_forced_response(mb, 1.0, 1, loads), InputError);
  EXPECT_THROW(teetering_root_type(1, 0), InputError);
  // Segments too long for the centrifugal tension (T l²/EI = 112 for 2 segments at Ω̄ = 30).
  EXPECT_THROW(myklestad_modes(uniform_blade(1, 0.0, 1.0, section(1, 1, 1, 1, 0.1)), 30.0, 2, 2),
               InputError);
}

}  // namespace
}  // namespace rotordyn::blade
