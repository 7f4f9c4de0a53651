// Noncirculatory (apparent-mass) section loads (AeroOptions::noncirculatory;
// docs/theory/blade-element.md, "Noncirculatory loads"): thin-airfoil theory, Theodorsen's
// noncirculatory part with the pitch axis at the quarter chord,
//   L_nc = ρπ(c²/4)(U_T θ̇ − U̇_P + (c/4) θ̈),
// the blade-acceleration part treated as apparent mass (Johnson, Rotorcraft Aeromechanics
// ch. 7; Leishman, Principles of Helicopter Aerodynamics §8.4).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "rotor_test_util.hpp"
#include "rotordyn/periodic/solvers.hpp"

namespace rotordyn::rotor {
namespace {

constexpr double kPi = std::numbers::pi;

// (a) Hover, uniform (prescribed) inflow, textbook aerodynamics: U_T θ̇ = 0 and U̇_P = s β'', so
// the only noncirculatory term is the apparent mass −ρπ(c²/4)(r − e)β̈ per unit span. The flap
// equation becomes (I_b + I_nc) β'' + I_b (γ/8) β' + I_b ν² β = const with
// I_nc = ∫ρπ(c²/4)(r − e)² dr = ρπc²(R − e)³/12 (rectangular blade, computed here in closed
// form), so the released blade has s = −γ*/16 ± i√(ν*² − (γ*/16)²) with γ* = γ I_b/(I_b + I_nc),
// ν*² = ν² I_b/(I_b + I_nc) (issue 3 transient, with I_b + I_nc in place of I_b). Prony fit of
// the RK4 history as in test_dynamics.cpp.
void check_apparent_mass_transient(double gamma, double nu) {
  RotorSpec s = test::seed004_spec(true);
  s.lock_number = gamma;
  s.flap_frequency_per_rev = nu;
  s.inflow_model = InflowModel::kPrescribed;
  s.prescribed_lambda_i = 0.04;
  s.aero.noncirculatory = true;
  const RotorModel m(s);
  Workspace ws(m);
  const OperatingPoint op = test::flight(m, 0.0);
  const Controls c{0.1, 0.0, 0.0};
  const RotorResponse eq = solve_response(m, op, c, {}, ws);
  ASSERT_TRUE(eq.converged);
  const BladeSystem sys(m, op, c, 0.04, {});
  Eigen::VectorXd x0(2);
  x0 << eq.beta0_rad + 0.05, 0.0;
  const int steps = 1440;
  const double h = 2.0 * kPi / 360.0;
  const Eigen::MatrixXd hist = periodic::integrate_rk4(sys, x0, 0.0, h, steps);
  Eigen::MatrixXd A(steps - 1, 2);
  Eigen::VectorXd b(steps - 1);
  for (int k = 0; k + 2 <= steps; ++k) {
    A(k, 0) = hist(0, k + 1) - eq.beta0_rad;
    A(k, 1) = hist(0, k) - eq.beta0_rad;
    b(k) = hist(0, k + 2) - eq.beta0_rad;
  }
  const Eigen::Vector2d cc = A.colPivHouseholderQr().solve(b);
  const std::complex<double> disc = std::sqrt(std::complex<double>(cc(0) * cc(0) + 4.0 * cc(1)));
  const std::complex<double> sfit = std::log(0.5 * (cc(0) + disc)) / h;

  const double Ib = m.hinge_inertia().flap_inertia_kg_m2;
  const double Inc =
      op.density_kg_m3 * kPi * s.chord_root_m * s.chord_root_m * std::pow(s.radius_m, 3) / 12.0;
  const double ratio = Ib / (Ib + Inc);
  const double g16 = gamma * ratio / 16.0;
  EXPECT_NEAR(sfit.real(), -g16, 1e-6) << "γ = " << gamma;
  EXPECT_NEAR(std::abs(sfit.imag()), std::sqrt(nu * nu * ratio - g16 * g16), 1e-6);
  // The apparent mass is not negligible here (I_nc/I_b = 3.9 % for γ = 12): without it the decay
  // rate would be γ/16, which the fit must not match.
  EXPECT_GT(std::abs(sfit.real() + gamma / 16.0), 1e-3);
}

TEST(RotorNoncirculatory, HoverTransientWithApparentMassFlapInertia) {
  check_apparent_mass_transient(12.0, 1.1);
  check_apparent_mass_transient(8.0, 1.0);
}

// (c) Trimmed 1/rev response. Textbook model (e = 0, linear lift, small angles, no twist,
// prescribed uniform λ), one harmonic, cyclic trimmed to β1c = β1s = 0 at fixed θ0. With the
// noncirculatory lift, the H = 1 Galerkin projection of the flap equation gains
// (γ/8)(c/R) ∫x [U_T θ' − U_P' + (c/4R) θ''] dx (the ρπc²R³/(4I_b) = γ c/(8R) factor is
// a = 2π), i.e. with θ' = −θ1c sin ψ + θ1s cos ψ, U_P' = −μβ0 sin ψ when β1c = β1s = 0:
//   mean:  −(γ/8)(c/R) μ θ1c/4
//   cos ψ: (γ/8)(c/R) [θ1s/3 − (c/8R) θ1c]
//   sin ψ: (γ/8)(c/R) [−θ1c/3 + μβ0/2 − (c/8R) θ1s]
// added to the right-hand sides of the first-harmonic equations of rotor.hpp (Johnson,
// Helicopter Theory §5.4). Solved here for (β0, θ1c, θ1s) and compared with a numerical trim.
// Physically: the pitch-rate term U_T θ̇ acts like a 90°-advanced cyclic of relative size
// (c/R)/3, so the trimmed θ1c changes by ≈ −(c/R) θ1s/3 ≈ +0.11° here (c/R = 0.0785); the
// β0 and θ1s changes are an order smaller.
Eigen::Vector3d closed_form_trim(double g, double nu, double mu, double lam, double t0,
                                 double c_R) {
  const double m2 = mu * mu, k = g / 8.0 * c_R, c8 = c_R / 8.0;
  Eigen::Matrix3d A;
  Eigen::Vector3d b;
  // unknowns (β0, θ1c, θ1s)
  A << nu * nu, k * mu / 4.0, -g * mu / 6.0,                         //
      g * mu / 6.0, -g / 8.0 * (1.0 + m2 / 2.0) + k * c8, -k / 3.0,  //
      k * mu / 2.0, -k / 3.0, g / 8.0 * (1.0 + 1.5 * m2) - k * c8;
  b << g * (t0 * (1.0 + m2) / 8.0 - lam / 6.0), 0.0, -(g * mu / 3.0 * t0 - g * mu / 4.0 * lam);
  return A.fullPivLu().solve(b);
}

Eigen::Vector3d numerical_trim(bool nc, double mu, double lam, double t0) {
  RotorSpec s = test::seed004_spec(true);
  s.inflow_model = InflowModel::kPrescribed;
  s.prescribed_lambda_i = lam;
  s.aero.noncirculatory = nc;
  const RotorModel m(s);
  Workspace ws(m);
  const OperatingPoint op = test::flight(m, mu);
  ResponseOptions o;
  o.harmonics = 1;
  o.tolerance = 1e-13;
  Eigen::Vector2d u(0.0, 0.0);
  RotorEvaluation e;
  auto res = [&](const Eigen::Vector2d& v) {
    e = evaluate(m, op, {t0, v(0), v(1)}, o, ws);
    EXPECT_TRUE(e.converged);
    return Eigen::Vector2d(e.beta1c_rad, e.beta1s_rad);
  };
  for (int it = 0; it < 3; ++it) {  // the map is linear: Newton converges in one step
    const Eigen::Vector2d r0 = res(u);
    Eigen::Matrix2d J;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d up = u;
      up(k) += 1e-4;
      J.col(k) = (res(up) - r0) / 1e-4;
    }
    u -= J.lu().solve(r0);
  }
  const Eigen::Vector2d rf = res(u);
  EXPECT_LT(rf.norm(), 1e-11);
  return {e.beta0_rad, u(0), u(1)};
}

TEST(RotorNoncirculatory, TrimmedCyclicMatchesFirstHarmonicClosedForm) {
  const RotorSpec s = test::seed004_spec(true);
  const double c_R = s.chord_root_m / s.radius_m;
  const double lam = 0.04, t0 = 8.0 * kPi / 180.0;
  for (double mu : {0.1, 0.3}) {
    const Eigen::Vector3d ref0 = closed_form_trim(12.0, 1.1, mu, lam, t0, 0.0);
    const Eigen::Vector3d ref1 = closed_form_trim(12.0, 1.1, mu, lam, t0, c_R);
    const Eigen::Vector3d num0 = numerical_trim(false, mu, lam, t0);
    const Eigen::Vector3d num1 = numerical_trim(true, mu, lam, t0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(num0(k), ref0(k), 1e-8) << "μ = " << mu << " k = " << k;
      EXPECT_NEAR(num1(k), ref1(k), 1e-8) << "μ = " << mu << " k = " << k;
    }
    // Small and of the expected size: Δθ1c ≈ −(c/R) θ1s/3 / (1 + μ²/2) to leading order.
    const double dt1c = num1(1) - num0(1);
    const double estimate = -c_R * num0(2) / 3.0 / (1.0 + 0.5 * mu * mu);
    EXPECT_NEAR(dt1c, estimate, 0.1 * std::abs(estimate)) << "μ = " << mu;
    EXPECT_LT(std::abs(dt1c), 0.3 * kPi / 180.0);
  }
}

// Hub loads include the apparent-mass forces (force summation). Full model at μ = 0.3 with
// the flap-only blade, central hinge, no spring, small angles: per unit Ω² the flap equation
// of the blade as a whole is Σ s R F_z dr = I_b Ω² (β'' + β) with F_z the total section force
// of the airload map (circulatory + noncirculatory with the solved β''), and the vertical root
// shear is Σ F_z dr − S_b Ω² β'' (seed 003 Eqs 5.11–5.15). β'' is taken from the harmonics of
// the response. Both fail if the apparent-mass force is missing from the map or the hub loads.
TEST(RotorNoncirculatory, ForceSummationIncludesApparentMass) {
  RotorSpec s = test::seed004_spec(true);
  s.flap_frequency_per_rev.reset();
  s.inflow_model = InflowModel::kUniformMomentum;
  s.aero.noncirculatory = true;
  const RotorModel m(s);
  Workspace ws(m);
  const OperatingPoint op = test::flight(m, 0.3, 0.05);
  ResponseOptions o;
  o.tolerance = 1e-12;
  const RotorResponse r = solve_response(m, op, {0.14, 0.02, -0.06}, o, ws);
  ASSERT_TRUE(r.converged);
  const auto& map = r.airloads;
  const auto& h = m.hinge_inertia();
  const double R = m.radius_m(), Om2 = m.omega_rad_s() * m.omega_rad_s();
  double max_inc = 0.0;
  for (int j = 0; j < map.azimuthal; ++j) {
    const double psi = map.psi_rad[static_cast<std::size_t>(j)];
    double b = 0.0, b2 = 0.0;
    for (const Harmonic& hh : r.dof_harmonics[0]) {
      const double cs = std::cos(hh.n * psi), sn = std::sin(hh.n * psi);
      b += hh.n == 0 ? hh.cos : hh.cos * cs + hh.sin * sn;
      b2 -= hh.n * hh.n * (hh.cos * cs + hh.sin * sn);
    }
    double fz = 0.0, mflap = 0.0;
    for (int i = 0; i < map.radial; ++i) {
      const double x = map.r_over_R[static_cast<std::size_t>(i)];
      const double dr = m.station_weight()[static_cast<std::size_t>(i)] * R;
      const double f = map.fz_N_m[static_cast<std::size_t>(j * map.radial + i)];
      fz += f * dr;
      mflap += x * R * f * dr;
    }
    const double scale = h.flap_inertia_kg_m2 * Om2 * 0.1;
    EXPECT_NEAR(mflap, h.flap_inertia_kg_m2 * Om2 * (b2 + b), 1e-7 * scale) << "j " << j;
    const double shear = fz - h.first_moment_kg_m * Om2 * b2;
    EXPECT_NEAR(r.blade_root[static_cast<std::size_t>(j)].Fz_N, shear, 1e-7 * std::abs(fz))
        << "j " << j;
    const double Inc = op.density_kg_m3 * kPi * s.chord_root_m * s.chord_root_m * R * R * R / 12.0;
    max_inc = std::max(max_inc, std::abs(Inc * Om2 * b2));
  }
  // the apparent-mass moment is well above the tolerance of the identities above
  EXPECT_GT(max_inc, 1e-3 * m.hinge_inertia().flap_inertia_kg_m2 * Om2 * 0.1);
}

}  // namespace
}  // namespace rotordyn::rotor
