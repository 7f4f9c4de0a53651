// Force summation and hub-load checks (issue 3 validation list; seed 001 Eqs 33–34).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "rotor_test_util.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::rotor {
namespace {

RotorResponse full_model_at(int blades, double mu, RotorSpec* out_spec = nullptr,
                            BladeModel bm = BladeModel::kRigidFlap) {
  RotorSpec s = test::seed004_spec(false);
  s.num_blades = blades;
  s.hinge_offset_m = 0.05 * s.radius_m;
  s.flap_frequency_per_rev.reset();
  s.flap_spring_Nm_rad = 2.0e4;
  s.blade_model = bm;
  if (bm == BladeModel::kRigidFlapLagTorsion) {
    s.pitch_inertia_kg_m2 = 0.5;
    s.lag_frequency_per_rev = 0.7;
    s.pitch_frequency_per_rev = 4.0;
    s.lag_damper_Nms_rad = 2000.0;
  }
  s.aero.azimuth_steps = 60;  // divisible by 3, 4 and 5
  if (out_spec) *out_spec = s;
  const RotorModel m(s);
  Workspace ws(m);
  return solve_response(m, test::flight(m, mu, 0.08), {0.12, 0.02, -0.06}, {}, ws);
}

// Seed 001 Eq. 34: Σ_i F sin n(Ωt + 2πi/b) = bF for n = kb, 0 otherwise — the vertical hub force
// of N identical blades has only kN/rev harmonics (issue 3: others below 1e-10 of the mean).
TEST(RotorHubLoads, VerticalForceOnlyAtMultiplesOfBladeNumber) {
  for (int N : {3, 4, 5}) {
    const RotorResponse r = full_model_at(N, 0.3);
    ASSERT_TRUE(r.converged);
    const auto& fz = r.hub_harmonics[2];
    const double mean = fz[0].cos;
    EXPECT_GT(mean, 0.0);
    for (std::size_t n = 1; n < fz.size(); ++n) {
      const double mag = std::hypot(fz[n].cos, fz[n].sin);
      if (n % static_cast<std::size_t>(N) == 0) continue;
      EXPECT_LT(mag, 1e-10 * mean) << "N = " << N << ", n = " << n;
    }
    // ...and the N/rev vertical force is N times the blade's N/rev root shear (Eq. 34).
    const auto& bz = r.blade_root_harmonics[2];
    EXPECT_NEAR(fz[static_cast<std::size_t>(N)].cos, N * bz[static_cast<std::size_t>(N)].cos,
                1e-9 * mean);
    EXPECT_NEAR(fz[static_cast<std::size_t>(N)].sin, N * bz[static_cast<std::size_t>(N)].sin,
                1e-9 * mean);
  }
}

// Seed 001 Eq. 33: in-plane root forces shift by ±1/rev into the fixed frame, so the kN/rev
// in-plane hub force comes from the blade's kN−1 and kN+1 harmonics. With F_r = a_n cos nψ +
// b_n sin nψ (radial) and F_t = c_n cos nψ + d_n sin nψ (direction of rotation),
// Fx = Σ (F_r cos ψ_k − F_t sin ψ_k) has, at m = kN,
//   cos: N/2 [(a_{m+1} − d_{m+1}) + (a_{m−1} + d_{m−1})],
//   sin: N/2 [(b_{m+1} + c_{m+1}) + (b_{m−1} − c_{m−1})]   (trigonometric identities).
TEST(RotorHubLoads, InPlaneHubForceFromBladeHarmonicsKNPlusMinusOne) {
  const int N = 4;
  const RotorResponse r = full_model_at(N, 0.3, nullptr, BladeModel::kRigidFlapLagTorsion);
  ASSERT_TRUE(r.converged);
  const auto& Fr = r.blade_root_harmonics[0];
  const auto& Ft = r.blade_root_harmonics[1];
  const auto& hx = r.hub_harmonics[0];
  const auto& hy = r.hub_harmonics[1];
  for (int k = 1; k * N + 1 < static_cast<int>(Fr.size()); ++k) {
    const auto m = static_cast<std::size_t>(k * N);
    const double a1 = Fr[m + 1].cos, b1 = Fr[m + 1].sin, c1 = Ft[m + 1].cos, d1 = Ft[m + 1].sin;
    const double a0 = Fr[m - 1].cos, b0 = Fr[m - 1].sin, c0 = Ft[m - 1].cos, d0 = Ft[m - 1].sin;
    const double scale = std::abs(r.thrust_N);
    EXPECT_NEAR(hx[m].cos, N / 2.0 * ((a1 - d1) + (a0 + d0)), 1e-9 * scale) << "k = " << k;
    EXPECT_NEAR(hx[m].sin, N / 2.0 * ((b1 + c1) + (b0 - c0)), 1e-9 * scale) << "k = " << k;
    // Fy = Σ (F_r sin ψ_k + F_t cos ψ_k):
    //   cos: N/2 [(b_{m+1} + c_{m+1}) + (c_{m−1} − b_{m−1})],
    //   sin: N/2 [(d_{m+1} − a_{m+1}) + (a_{m−1} + d_{m−1})].
    EXPECT_NEAR(hy[m].cos, N / 2.0 * ((b1 + c1) + (c0 - b0)), 1e-9 * scale) << "k = " << k;
    EXPECT_NEAR(hy[m].sin, N / 2.0 * ((d1 - a1) + (d0 + a0)), 1e-9 * scale) << "k = " << k;
    // The vibratory in-plane load is not trivially zero.
    if (k == 1) {
      EXPECT_GT(std::hypot(hx[m].cos, hx[m].sin), 1e-6 * scale);
    }
  }
}

// A rotor with zero flap spring and e = 0 transmits no flap moment to the hub (Johnson,
// Helicopter Theory §5.9: the hub moment of a spring-free rotor is (N/2) e S_b Ω² β1). What
// remains at the hub is the reaction of the in-plane (torque) moment about the blade normal n̂,
// tilted by the flapping: per blade M = M_n n̂, n̂ = (−β, 0, 1) (first order). Textbook
// kinematics (small angles), so the predicted hub moment is built here from the airload map:
// M_n = −Σ (r − e) F_x dr, blade moment (−β M_n, 0, M_n) in the rotating frame, rotated to the
// hub and averaged over N blades.
// Tilted-torque hub moment predicted from the airload map (see the test below).
std::array<double, 2> tilted_torque_hub_moment(const RotorModel& m, const RotorResponse& r) {
  const auto& map = r.airloads;
  const auto& w = m.station_weight();
  const double R = m.radius_m();
  double Mx = 0.0, My = 0.0;
  for (int j = 0; j < map.azimuthal; ++j) {
    double lag = 0.0;
    for (int i = 0; i < map.radial; ++i)
      lag += map.r_over_R[static_cast<std::size_t>(i)] * R *
             map.fx_N_m[static_cast<std::size_t>(j * map.radial + i)] *
             w[static_cast<std::size_t>(i)] * R;
    const double Mn = -lag, beta = r.dof_rad[0][static_cast<std::size_t>(j)];
    const double psi = map.psi_rad[static_cast<std::size_t>(j)];
    const double mr = -beta * Mn;  // radial component of M_n n̂
    Mx += mr * std::cos(psi);
    My += mr * std::sin(psi);
  }
  const double f = static_cast<double>(m.num_blades()) / map.azimuthal;
  return {Mx * f, My * f};
}

TEST(RotorHubLoads, CentralHingeWithoutSpringTransmitsNoFlapMoment) {
  RotorSpec s = test::seed004_spec(true);
  s.flap_frequency_per_rev.reset();
  s.flap_spring_Nm_rad = 0.0;
  s.hinge_offset_m = 0.0;
  const RotorModel m(s);
  Workspace ws(m);
  const OperatingPoint op = test::flight(m, 0.25, 0.05);
  const Controls c{0.12, 0.03, -0.07};
  const RotorResponse r = solve_response(m, op, c, {}, ws);
  ASSERT_TRUE(r.converged);
  EXPECT_GT(std::abs(r.beta1c_rad) + std::abs(r.beta1s_rad), 1e-3);  // flapping is present
  for (const BladeRootLoads& b : r.blade_root)  // nothing about the flap hinge axis (rotating y)
    EXPECT_NEAR(b.My_Nm, 0.0, 1e-9 * std::abs(r.torque_Nm));
  const auto tilt = tilted_torque_hub_moment(m, r);
  const double scale = std::abs(r.torque_Nm);
  EXPECT_NEAR(r.hub_mean.Mx_Nm, tilt[0], 1e-9 * scale);
  EXPECT_NEAR(r.hub_mean.My_Nm, tilt[1], 1e-9 * scale);
  EXPECT_LT(std::hypot(tilt[0], tilt[1]), 0.05 * scale);  // small compared with the torque

  // With a spring, the flap part of the hub moment is (N/2) K_β β1 (Johnson §5.9; seed 004
  // notes §1.4): My = −(N/2) K β1c (disk forward → nose-down), Mx = (N/2) K β1s.
  RotorSpec s2 = s;
  s2.flap_spring_Nm_rad = 3.0e4;
  const RotorModel m2(s2);
  Workspace ws2(m2);
  const RotorResponse r2 = solve_response(m2, op, c, {}, ws2);
  ASSERT_TRUE(r2.converged);
  const auto tilt2 = tilted_torque_hub_moment(m2, r2);
  EXPECT_NEAR(r2.hub_mean.My_Nm - tilt2[1], -2.0 * 3.0e4 * r2.beta1c_rad, 1e-9 * scale);
  EXPECT_NEAR(r2.hub_mean.Mx_Nm - tilt2[0], 2.0 * 3.0e4 * r2.beta1s_rad, 1e-9 * scale);
}

// Power = Ω·Q, with the torque recomputed here from the section loads of the airload map:
// Q = N·mean_ψ Σ_i [(e + s_i cos β) F_x − sin β M] dr — in-plane forces times their lever arm,
// less the z-component of the pitching moment carried about the coned span axis (reverse flow
// gives c_m = −c_l/2 there); the mean inertial torque of a periodic motion vanishes
// (flap-only blade, ζ = 0).
TEST(RotorHubLoads, PowerEqualsOmegaTimesAerodynamicTorque) {
  RotorSpec s;
  const RotorResponse r = full_model_at(4, 0.2, &s);
  ASSERT_TRUE(r.converged);
  const RotorModel m(s);
  const auto& map = r.airloads;
  const auto& w = m.station_weight();
  double Q = 0.0;
  for (int j = 0; j < map.azimuthal; ++j) {
    const double beta = r.dof_rad[0][static_cast<std::size_t>(j)];
    for (int i = 0; i < map.radial; ++i) {
      const double x = map.r_over_R[static_cast<std::size_t>(i)];
      const double e = s.hinge_offset_m, srad = x * s.radius_m - e;
      const auto k = static_cast<std::size_t>(j * map.radial + i);
      Q += ((e + srad * std::cos(beta)) * map.fx_N_m[k] - std::sin(beta) * map.m_Nm_m[k]) *
           w[static_cast<std::size_t>(i)] * s.radius_m;
    }
  }
  Q *= 4.0 / map.azimuthal;
  EXPECT_NEAR(r.torque_Nm, Q, 1e-9 * std::abs(Q));
  EXPECT_NEAR(r.power_W, s.rotor_speed_rad_s * Q, 1e-9 * std::abs(s.rotor_speed_rad_s * Q));
}

// Clockwise rotor: solved as the mirror image; Fy, Mx, Mz change sign, the rest does not.
TEST(RotorHubLoads, ClockwiseRotorIsMirrored) {
  RotorSpec s = test::seed004_spec(false);
  s.hinge_offset_m = 0.2;
  const RotorModel ccw(s);
  s.rotation = RotationDirection::kClockwise;
  const RotorModel cw(s);
  Workspace w1(ccw), w2(cw);
  const Controls c{0.1, 0.02, -0.05};
  const RotorResponse a = solve_response(ccw, test::flight(ccw, 0.2, 0.05), c, {}, w1);
  const RotorResponse b = solve_response(cw, test::flight(cw, 0.2, 0.05), c, {}, w2);
  EXPECT_TRUE(b.mirrored);
  EXPECT_DOUBLE_EQ(a.hub_mean.Fx_N, b.hub_mean.Fx_N);
  EXPECT_DOUBLE_EQ(a.hub_mean.Fy_N, -b.hub_mean.Fy_N);
  EXPECT_DOUBLE_EQ(a.hub_mean.Mx_Nm, -b.hub_mean.Mx_Nm);
  EXPECT_DOUBLE_EQ(a.hub_mean.Mz_Nm, -b.hub_mean.Mz_Nm);
  EXPECT_DOUBLE_EQ(a.torque_Nm, b.torque_Nm);
  EXPECT_GT(b.torque_Nm, 0.0);
}

}  // namespace
}  // namespace rotordyn::rotor

namespace rotordyn::rotor {
namespace {

// Drees linear inflow (Johnson, Helicopter Theory §4.2): λ = λ_c + λ_i0 (1 + k_x r cos ψ +
// k_y r sin ψ), k_x = (4/3)(1 − cos χ − 1.8 μ²)/sin χ, k_y = −2μ, tan χ = μ/λ, λ_i0 the momentum
// value. Recovered here from the airload map of the textbook model: λ = U_P − sβ' − μβ cos ψ.
TEST(RotorInflow, DreesDistributionSeenByTheBladeElements) {
  RotorSpec s = test::seed004_spec(true);
  s.inflow_model = InflowModel::kDrees;
  const RotorModel m(s);
  Workspace ws(m);
  const double mu = 0.2, alpha = 0.04;
  const RotorResponse r = solve_response(m, test::flight(m, mu, alpha), {0.1, 0.02, -0.05}, {}, ws);
  ASSERT_TRUE(r.converged);
  // λ_i0 is the uniform momentum value for the rotor's thrust (Glauert): λ_i = C_T/(2√(μ² + λ²)).
  EXPECT_NEAR(r.lambda_i, r.CT / (2.0 * std::hypot(r.mu, r.lambda)), 1e-9);
  const double chi = std::atan2(r.mu, r.lambda);
  const double kx = 4.0 / 3.0 * (1.0 - std::cos(chi) - 1.8 * r.mu * r.mu) / std::sin(chi);
  const double ky = -2.0 * r.mu;
  const double lc = r.mu * std::tan(alpha);
  const auto& map = r.airloads;
  for (int j = 0; j < map.azimuthal; j += 7)
    for (int i = 0; i < map.radial; i += 5) {
      const double x = map.r_over_R[static_cast<std::size_t>(i)];
      const double psi = map.psi_rad[static_cast<std::size_t>(j)];
      const double beta = r.dof_rad[0][static_cast<std::size_t>(j)];
      const double dbeta = r.dof_rate[0][static_cast<std::size_t>(j)];
      const double lam = map.up[static_cast<std::size_t>(j * map.radial + i)] - x * dbeta -
                         r.mu * beta * std::cos(psi);
      EXPECT_NEAR(lam, lc + r.lambda_i * (1.0 + kx * x * std::cos(psi) + ky * x * std::sin(psi)),
                  1e-12);
    }
}

}  // namespace
}  // namespace rotordyn::rotor

namespace rotordyn::rotor {
namespace {

// Bad input ends with a clear message (issue 3, "Bad input and failure").
TEST(RotorInput, NonPhysicalRequestsAreRejected) {
  RotorSpec s = test::seed004_spec(false);
  s.num_blades = 0;
  EXPECT_THROW(RotorModel{s}, InputError);
  s = test::seed004_spec(false);
  s.hinge_offset_m = s.radius_m;
  EXPECT_THROW(RotorModel{s}, InputError);
  s = test::seed004_spec(false);
  const RotorModel m(s);
  Workspace ws(m);
  OperatingPoint op = test::flight(m, 0.1);
  op.airspeed_m_s = -10.0;
  EXPECT_THROW(solve_response(m, op, {0.1, 0, 0}, {}, ws), InputError);
  // Forward descent at λ_c/λ_h ≈ −1, μ/λ_h ≈ 0.2: vortex-ring state, momentum theory invalid
  // (axial descent uses the vortex-ring fit instead: test_vortex_ring.cpp).
  OperatingPoint d;
  d.airspeed_m_s = 0.05 * m.tip_speed_m_s();
  d.alpha_shaft_rad = -80.0 * std::numbers::pi / 180.0;
  try {
    solve_response(m, d, {0.1, 0, 0}, {}, ws);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vortex-ring"), std::string::npos) << e.what();
  }
  Workspace other(m);
  const RotorModel m2(s);
  EXPECT_THROW(solve_response(m2, test::flight(m2, 0.1), {0.1, 0, 0}, {}, other), InputError);
}

}  // namespace
}  // namespace rotordyn::rotor
