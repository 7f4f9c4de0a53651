// Inertial forcing of the undeformed blade (Eq. A10, docs/theory/aeroelastic-rotor.md §1). A10a:
// the propeller moment −Ω²(I_η − I_ζ) sin θ cos θ at the total pitch θ = θ_s + θ_c and the pitch
// inertia −I_cg Ω² θ_c'' force the blade's twist. Reference: the rigid feathering blade on a
// pitch spring K_φ (Johnson, Helicopter Theory §9.3 "pitch dynamics"; Bramwell, Helicopter
// Dynamics §8.3, the "tennis-racket" propeller moment), per unit Ω² with ψ = Ωt:
//   I_f (θ_c + φ)'' + (K_φ/Ω²) φ + I_p sin(θ_s + θ_c + φ) cos(θ_s + θ_c + φ) = M_aero/Ω²,
// I_f = ∫ (I_η + I_ζ) dr, I_p = ∫ (I_η − I_ζ) dr (no chordwise c.g. offset). With the rotating
// modes linear about θ_s (= 0 here): (I_f d²/dψ² + K_φ/Ω² + I_p) φ = −I_p ½ sin 2θ_c − I_f θ_c''.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "aero_test_util.hpp"
#include "rotordyn/aeroelastic/response.hpp"

namespace rotordyn::aeroelastic {
namespace {

using test::kDeg;

constexpr double kPitchSpring = 100.0;  // N m/rad: soft, so the propeller moment twists the blade

// The uniform beam (aero_test_util.hpp: m = 10 kg/m, k_m1 = 0.005 m, k_m2 = 0.02 m, no c.g.
// offset) stiff in bending and torsion (× 1e4), on a soft pitch spring: its torsion mode is the
// rigid feathering motion. In near vacuum (ρ = 1e-9 kg/m³, prescribed zero inflow) the airloads
// vanish.
// The untwisted uniform rotor with no inflow and one stiff (× 1e4) blade of the given modes.
ElasticRotorSpec stiff_vacuum_spec(const BladeStructureSpec& blade_with_modes) {
  ElasticRotorSpec s;
  s.rotor = test::uniform_rotor_spec();
  s.rotor.linear_twist_rad = 0.0;
  s.rotor.inflow_model = rotor::InflowModel::kPrescribed;
  s.rotor.prescribed_lambda_i = 0.0;
  s.blades = {blade_with_modes};
  return s;
}
BladeStructureSpec stiff_blade(std::array<int, 4> modes_per_type) {
  BladeStructureSpec b;
  b.beam = test::uniform_beam(1e4);
  b.modes.kind = blade::ModeSelectionRule::Kind::kByType;
  b.modes.per_type = modes_per_type;
  return b;
}

struct Feathering {
  ElasticRotor rotor;
  double I_f = 0.0, I_p = 0.0;
  Feathering()
      : rotor([] {
          BladeStructureSpec b = stiff_blade({1, 0, 1, 0});
          b.beam.root.pitch_spring_Nm_rad = kPitchSpring;
          return stiff_vacuum_spec(b);
        }()) {
    for (const blade::BeamSection& e : rotor.spec().blades[0].beam.elements) {
      const double i_eta = e.mass_kg_m * e.km2_m * e.km2_m,
                   i_zeta = e.mass_kg_m * e.km1_m * e.km1_m;
      I_f += (i_eta + i_zeta) * e.length_m;
      I_p += (i_eta - i_zeta) * e.length_m;
    }
  }
  ElasticRotorResponse respond(const rotor::Controls& c) const {
    rotor::OperatingPoint op;
    op.density_kg_m3 = 1e-9;
    ElasticResponseOptions o;
    o.method = ResponseMethod::kHarmonicBalance;
    o.harmonic_balance.harmonics = 8;
    return solve_elastic_response(rotor, op, c, o);
  }
};

// Mean and first harmonics of blade 1's tip twist in its own azimuth.
void tip_twist_harmonics(const ElasticRotorResponse& s, double& mean, double& c1, double& s1) {
  const auto& t = s.blades[0].tip_twist_rad;
  const double M = static_cast<double>(t.size());
  mean = c1 = s1 = 0.0;
  for (std::size_t j = 0; j < t.size(); ++j) {
    mean += t[j] / M;
    c1 += 2.0 * t[j] * std::cos(s.psi_rad[j]) / M;
    s1 += 2.0 * t[j] * std::sin(s.psi_rad[j]) / M;
  }
}

TEST(PitchInertia, CollectivePitchTwistsTheBladeByThePropellerMoment) {
  const Feathering f;
  const double Om = f.rotor.rotor().spec().rotor_speed_rad_s;
  const double theta0 = 8.0 * kDeg;
  const ElasticRotorResponse s = f.respond({theta0, 0.0, 0.0});
  ASSERT_TRUE(s.converged) << s.message;
  double mean, c1, s1;
  tip_twist_harmonics(s, mean, c1, s1);
  // Static balance: (K_φ/Ω² + I_p) φ = −I_p ½ sin 2θ0 (nose down).
  const double expected =
      -f.I_p * 0.5 * std::sin(2.0 * theta0) / (kPitchSpring / (Om * Om) + f.I_p);
  std::printf("I_f %.5f, I_p %.5f kg m^2; twist %.6f deg, closed form %.6f deg\n", f.I_f, f.I_p,
              mean / kDeg, expected / kDeg);
  EXPECT_NEAR(mean, expected, 2e-3 * std::abs(expected));
  // Without the forcing the blade does not twist (the earlier model).
  ElasticRotorSpec off = f.rotor.spec();
  off.inertial_forcing = false;
  const ElasticRotor r_off(off);
  rotor::OperatingPoint op;
  op.density_kg_m3 = 1e-9;
  const ElasticRotorResponse s_off = solve_elastic_response(r_off, op, {theta0, 0.0, 0.0});
  double m_off, c_off, s_off1;
  tip_twist_harmonics(s_off, m_off, c_off, s_off1);
  EXPECT_LT(std::abs(m_off), 1e-3 * std::abs(expected));
}

TEST(PitchInertia, CyclicPitchForcesTheTwistThroughPropellerMomentAndPitchInertia) {
  const Feathering f;
  const double Om = f.rotor.rotor().spec().rotor_speed_rad_s;
  const double theta1s = 2.0 * kDeg;
  const ElasticRotorResponse s = f.respond({0.0, 0.0, theta1s});
  ASSERT_TRUE(s.converged) << s.message;
  double mean, c1, s1;
  tip_twist_harmonics(s, mean, c1, s1);
  // θ_c = θ1s sin ψ, θ_c'' = −θ1s sin ψ; the first harmonic of ½ sin 2θ_c is J1(2θ1s) sin ψ
  // (Abramowitz & Stegun 9.1.42), which matters: the forcing (I_f − I_p) is a small difference.
  // (K_φ/Ω² + I_p − I_f) φ1s = I_f θ1s − I_p J1(2θ1s); the rotating mode is linear about θ_s.
  const double expected = (f.I_f * theta1s - f.I_p * std::cyl_bessel_j(1.0, 2.0 * theta1s)) /
                          (kPitchSpring / (Om * Om) + f.I_p - f.I_f);
  std::printf("1/rev twist: sin %.6f deg (closed form %.6f), cos %.2e deg\n", s1 / kDeg,
              expected / kDeg, c1 / kDeg);
  EXPECT_NEAR(s1, expected, 1e-4 * std::abs(expected));
  EXPECT_LT(std::abs(c1), 1e-3 * std::abs(expected));
  // The power the prescribed pitch puts into the twist averages to zero for this undamped,
  // in-phase response (no dissipation to feed).
  EXPECT_LT(std::abs(s.pitch_inertia_power_W), 1e-6);
}

// Eq. A10b: a chordwise c.g. offset e_g ahead of the elastic axis. The centrifugal force of each
// element acts along its position vector from the rotor axis, so about the lag hinge at e it has
// the moment −e mΩ² e_g per unit span (lag-wise): the rigid articulated blade lags by
//   ζ0 = e ∫ m e_g dr / (e S_b + K_ζ/Ω²),   S_b = ∫ m (r − e) dr
// (Johnson, Helicopter Theory §9.2, the lag equation's centrifugal spring e S_b; the c.g. offset
// term from the exact potential −½Ω² Σ m |p|², docs/theory/aeroelastic-rotor.md §1). Uniform
// stiff blade, no lag spring, vacuum, zero pitch: ζ0 = 2 e_g / (R − e).
TEST(InertialForcing, ChordwiseCgOffsetLagsTheBladeByTheCentrifugalMoment) {
  BladeStructureSpec b = stiff_blade({1, 1, 0, 0});
  constexpr double kEg = 0.02;  // m, ahead of the elastic axis
  for (blade::BeamSection& e : b.beam.elements) e.cg_offset_m = kEg;
  ElasticRotorSpec s = stiff_vacuum_spec(b);
  const ElasticRotor r(s);
  rotor::OperatingPoint op;
  op.density_kg_m3 = 1e-9;
  const ElasticRotorResponse x = solve_elastic_response(r, op, {0.0, 0.0, 0.0});
  ASSERT_TRUE(x.converged) << x.message;
  const double e = b.beam.root_radius_m, L = 5.0 - e;
  const double zeta = x.blades[0].tip_lag_m[0] / L;  // lag positive
  const double expected = 2.0 * kEg / L;
  std::printf("steady lag %.6f rad, closed form %.6f rad\n", zeta, expected);
  EXPECT_NEAR(zeta, expected, 2e-3 * expected);
  // Without Eq. A10b the blade does not lag at all.
  s.inertial_forcing = false;
  const ElasticRotor r0(s);
  const ElasticRotorResponse x0 = solve_elastic_response(r0, op, {0.0, 0.0, 0.0});
  EXPECT_LT(std::abs(x0.blades[0].tip_lag_m[0] / L), 1e-3 * expected);
}

}  // namespace
}  // namespace rotordyn::aeroelastic
