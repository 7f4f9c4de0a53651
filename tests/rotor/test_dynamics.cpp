// Blade dynamics: hover flap transient and harmonic balance against time integration.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>
#include <string>

#include "rotor_test_util.hpp"
#include "rotordyn/periodic/solvers.hpp"

namespace rotordyn::rotor {
namespace {

// Hover flap transient (issue 3; Johnson, Helicopter Theory §5.2 / Bramwell): with textbook
// aerodynamics the released blade obeys β'' + (γ/8) β' + ν² β = const, eigenvalues
// s = −γ/16 ± i √(ν² − (γ/16)²) per rev. The RK4 history of β − β_eq is fitted with the
// two-term linear recurrence y_{k+2} = c1 y_{k+1} + c0 y_k (Prony), whose roots are e^{s h}.
void check_transient(double gamma, double nu) {
  RotorSpec s = test::seed004_spec(true);
  s.lock_number = gamma;
  s.flap_frequency_per_rev = nu;
  s.inflow_model = InflowModel::kPrescribed;
  s.prescribed_lambda_i = 0.04;
  const RotorModel m(s);
  Workspace ws(m);
  const OperatingPoint op = test::flight(m, 0.0);
  const Controls c{0.1, 0.0, 0.0};
  const RotorResponse eq = solve_response(m, op, c, {}, ws);
  ASSERT_TRUE(eq.converged);
  const BladeSystem sys(m, op, c, 0.04, {});
  Eigen::VectorXd x0(2);
  x0 << eq.beta0_rad + 0.05, 0.0;  // released 0.05 rad above equilibrium
  const int steps = 1440;
  const double h = 2.0 * std::numbers::pi / 360.0;
  const Eigen::MatrixXd hist = periodic::integrate_rk4(sys, x0, 0.0, h, steps);
  Eigen::MatrixXd A(steps - 1, 2);
  Eigen::VectorXd b(steps - 1);
  for (int k = 0; k + 2 <= steps; ++k) {
    A(k, 0) = hist(0, k + 1) - eq.beta0_rad;
    A(k, 1) = hist(0, k) - eq.beta0_rad;
    b(k) = hist(0, k + 2) - eq.beta0_rad;
  }
  const Eigen::Vector2d cc = A.colPivHouseholderQr().solve(b);
  // z² − c1 z − c0 = 0
  const std::complex<double> disc = std::sqrt(std::complex<double>(cc(0) * cc(0) + 4.0 * cc(1)));
  const std::complex<double> z = 0.5 * (cc(0) + disc);
  const std::complex<double> sfit = std::log(z) / h;
  const double g16 = gamma / 16.0;
  EXPECT_NEAR(sfit.real(), -g16, 1e-6) << "γ = " << gamma << ", ν = " << nu;
  EXPECT_NEAR(std::abs(sfit.imag()), std::sqrt(nu * nu - g16 * g16), 1e-6);
}

TEST(RotorFlapTransient, HoverDecayAndFrequencyArticulatedLike) {
  check_transient(8.0, 1.0);
}
TEST(RotorFlapTransient, HoverDecayAndFrequencySeed004) {
  check_transient(12.0, 1.1);
}

// A smooth airfoil over the full circle: c_l = (a/2) sin 2α (≈ aα), c_d = c_d0 + (1 − cos 2α),
// c_m = −0.01 cos 2α. Table and linear airfoils with reverse flow jump or kink at |α| = 90° and
// at stall; a non-smooth forcing limits both the spectral accuracy of harmonic balance and the
// order of RK4, so the comparison of the two solvers uses this one.
class SmoothAirfoil final : public airfoil::Airfoil {
 public:
  airfoil::Coefficients evaluate(double a, double) const override {
    return {std::numbers::pi * std::sin(2.0 * a), 0.0079 + (1.0 - std::cos(2.0 * a)),
            -0.01 * std::cos(2.0 * a)};
  }
  double lift_slope_per_rad(double) const override { return 2.0 * std::numbers::pi; }
  std::string name() const override { return "smooth"; }
};

// Harmonic balance and RK4 time marching give the same periodic response to 1e-6 (issue 3),
// full (nonlinear) kinematics and aerodynamics at μ = 0.3 with reverse flow and an offset hinge.
void check_hb_vs_marching(BladeModel bm, bool noncirculatory = false) {
  RotorSpec s = test::seed004_spec(false);
  s.aero.noncirculatory = noncirculatory;
  s.blade_model = bm;
  s.hinge_offset_m = 0.04 * s.radius_m;
  s.linear_twist_rad = -8.0 * std::numbers::pi / 180.0;
  s.inflow_model = InflowModel::kUniformMomentum;
  if (bm == BladeModel::kRigidFlapLagTorsion) {
    s.pitch_inertia_kg_m2 = 0.5;
    s.lag_frequency_per_rev = 0.7;
    s.pitch_frequency_per_rev = 4.0;
    s.lag_damper_Nms_rad = 3000.0;
    s.pitch_damper_Nms_rad = 5.0;
  }
  s.airfoils = airfoil::SpanwiseAirfoils(std::make_shared<SmoothAirfoil>());
  s.aero.azimuth_steps = 72;
  const RotorModel m(s);
  Workspace w1(m), w2(m);
  const OperatingPoint op = test::flight(m, 0.3, 0.06);
  const Controls c{0.13, 0.03, -0.08};
  ResponseOptions hb;
  hb.tolerance = 1e-12;
  ResponseOptions ti = hb;
  ti.method = ResponseMethod::kTimeIntegration;
  ti.steps_per_rev = 720;
  ti.tolerance = 1e-12;
  const RotorResponse a = solve_response(m, op, c, hb, w1);
  const RotorResponse b = solve_response(m, op, c, ti, w2);
  ASSERT_TRUE(a.converged);
  ASSERT_TRUE(b.converged);
  EXPECT_GE(b.revolutions, 1);
  EXPECT_NEAR(a.lambda_i, b.lambda_i, 1e-6);
  for (int d = 0; d < m.num_dofs(); ++d)
    for (std::size_t j = 0; j < a.psi_rad.size(); ++j) {
      EXPECT_NEAR(a.dof_rad[static_cast<std::size_t>(d)][j],
                  b.dof_rad[static_cast<std::size_t>(d)][j], 1e-6)
          << "dof " << d << " j " << j;
      EXPECT_NEAR(a.dof_rate[static_cast<std::size_t>(d)][j],
                  b.dof_rate[static_cast<std::size_t>(d)][j], 1e-6)
          << "dof " << d << " j " << j;
    }
  EXPECT_NEAR(a.CT, b.CT, 1e-6 * a.CT);
}

TEST(RotorPeriodicResponse, HarmonicBalanceEqualsTimeMarchingFlap) {
  check_hb_vs_marching(BladeModel::kRigidFlap);
}
TEST(RotorPeriodicResponse, HarmonicBalanceEqualsTimeMarchingFlapLagTorsion) {
  check_hb_vs_marching(BladeModel::kRigidFlapLagTorsion);
}
// The same with the noncirculatory (apparent-mass) loads on (AeroOptions::noncirculatory):
// both solvers see the apparent mass in the mass matrix of the blade equations.
TEST(RotorPeriodicResponse, HarmonicBalanceEqualsTimeMarchingFlapNoncirculatory) {
  check_hb_vs_marching(BladeModel::kRigidFlap, true);
}
TEST(RotorPeriodicResponse, HarmonicBalanceEqualsTimeMarchingFlapLagTorsionNoncirculatory) {
  check_hb_vs_marching(BladeModel::kRigidFlapLagTorsion, true);
}

}  // namespace
}  // namespace rotordyn::rotor

namespace rotordyn::rotor {
namespace {

// The warm start with the secant predictor (periodic-response.md, "Warm start and predictor")
// changes only the starting point of the Newton iteration: a trim-like sequence of controls and
// shaft angles evaluated with one Workspace (warm, predicted) gives the same results as cold
// solves with a fresh Workspace each, to the solver tolerance. Full model, C81-like stall is
// not needed; the linear airfoil with reverse flow, offset hinge and twist.
TEST(RotorWarmStart, PredictedWarmStartsMatchColdSolves) {
  RotorSpec s = test::seed004_spec(false);
  s.hinge_offset_m = 0.04 * s.radius_m;
  s.linear_twist_rad = -8.0 * std::numbers::pi / 180.0;
  const RotorModel m(s);
  Workspace warm(m);
  ResponseOptions o;
  o.tolerance = 1e-11;
  ResponseOptions cold = o;
  cold.warm_start = false;
  Controls c{0.13, 0.03, -0.08};
  double alpha = 0.05;
  for (int k = 0; k < 12; ++k) {
    const int q = k % 4;  // base point, then one perturbation per control
    Controls ck = c;
    if (q == 1) ck.theta0_rad += 1e-6;
    if (q == 2) ck.theta1c_rad += 1e-6;
    if (q == 3) ck.theta1s_rad += 1e-6;
    const OperatingPoint op = test::flight(m, 0.25, alpha);
    const RotorEvaluation a = evaluate(m, op, ck, o, warm);
    Workspace fresh(m);
    const RotorEvaluation b = evaluate(m, op, ck, cold, fresh);
    ASSERT_TRUE(a.converged && b.converged) << k;
    EXPECT_NEAR(a.lambda_i, b.lambda_i, 1e-10) << k;
    EXPECT_NEAR(a.beta0_rad, b.beta0_rad, 1e-10) << k;
    EXPECT_NEAR(a.beta1c_rad, b.beta1c_rad, 1e-10) << k;
    EXPECT_NEAR(a.beta1s_rad, b.beta1s_rad, 1e-10) << k;
    EXPECT_NEAR(a.CT, b.CT, 1e-9 * b.CT) << k;
    EXPECT_NEAR(a.power_W, b.power_W, 1e-8 * std::abs(b.power_W)) << k;
    if (q == 3) {  // next base point: a Newton-like step in controls and shaft angle
      c.theta0_rad += 2e-3;
      c.theta1c_rad -= 1e-3;
      c.theta1s_rad += 1.5e-3;
      alpha += 4e-3;
    }
  }
}

// Vertical hub motion z_H = Z cos ψ (seed 004 Eq. 15: the blade forcing depends on R̈_H) with
// negligible air: (R1) becomes I_b (β'' + ν² β) = −S_b z_H'' = S_b Z cos ψ, so
// β = S_b Z cos ψ / (I_b (ν² − 1)); the vertical root shear is −M_b z̈_H − S_b Ω² β'' (rigid
// blade, small β), i.e. Ω² Z (M_b + S_b β1c/Z) cos ψ with β'' = −β1c cos ψ.
TEST(RotorHubMotion, VerticalHubOscillationInertialResponse) {
  RotorSpec s = test::seed004_spec(true);
  s.inflow_model = InflowModel::kPrescribed;
  const RotorModel m(s);
  Workspace ws(m);
  OperatingPoint op = test::flight(m, 0.0);
  op.density_kg_m3 = 1e-12;
  ResponseOptions o;
  const double Z = 0.01;
  o.hub_motion.z_m = {Harmonic{1, Z, 0.0}};
  const RotorResponse r = solve_response(m, op, {0.0, 0.0, 0.0}, o, ws);
  ASSERT_TRUE(r.converged);
  const auto& h = m.hinge_inertia();
  const double nu2 = 1.21;
  const double b1c = h.first_moment_kg_m * Z / (h.flap_inertia_kg_m2 * (nu2 - 1.0));
  EXPECT_NEAR(r.beta1c_rad, b1c, 1e-9);
  EXPECT_NEAR(r.beta1s_rad, 0.0, 1e-9);
  const double Om2 = m.omega_rad_s() * m.omega_rad_s();
  const double shear = Om2 * (h.mass_kg * Z + h.first_moment_kg_m * b1c);
  EXPECT_NEAR(r.blade_root_harmonics[2][1].cos, shear, 1e-6 * shear);
}

}  // namespace
}  // namespace rotordyn::rotor
