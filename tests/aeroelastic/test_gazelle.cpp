// Validation (ii)–(iv) of issue 6 on the SA349/2 Gazelle rotor of seed 002 (Table 1, Table 2,
// Appendix B; aeroelastic/gazelle.hpp): finite elements in time against harmonic balance;
// N-per-rev filtering of identical blades and the 1/rev hub loads of a damaged blade (seed 002
// §IV line 249 and conclusion 3, line 257); the energy balance over a revolution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "aero_test_util.hpp"
#include "rotordyn/aeroelastic/gazelle.hpp"
#include "rotordyn/aeroelastic/response.hpp"

namespace rotordyn::aeroelastic {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using test::gazelle_flight;  // seed 002 μ = 0.338 flight point (aero_test_util.hpp)
const rotor::Controls kControls = test::gazelle_controls;

double max_harmonic(const ElasticRotorResponse& s, std::size_t comp, int from, int step) {
  double m = 0.0;
  for (std::size_t n = static_cast<std::size_t>(from); n < s.hub_harmonics[comp].size();
       n += static_cast<std::size_t>(step))
    m = std::max(m, std::hypot(s.hub_harmonics[comp][n].cos, s.hub_harmonics[comp][n].sin));
  return m;
}

struct Agreement {
  double modal = 0.0, force = 0.0, moment = 0.0, lambda = 0.0;
};
// FEM in time (seed 002: 8 elements of 5th order) against harmonic balance (H = 24), both with
// uniform momentum inflow: max differences over the M azimuths relative to the largest modal
// amplitude, the thrust and the torque.
Agreement fem_vs_hb(double mu) {
  const ElasticRotor r(gazelle_elastic_rotor_spec());
  const rotor::OperatingPoint op = gazelle_flight(r, mu);
  const ElasticRotorResponse a = solve_elastic_response(r, op, kControls, {});
  ElasticResponseOptions hb;
  hb.method = ResponseMethod::kHarmonicBalance;
  hb.harmonic_balance.harmonics = 24;
  const ElasticRotorResponse b = solve_elastic_response(r, op, kControls, hb);
  EXPECT_TRUE(a.converged && b.converged) << a.message << b.message;
  Agreement g;
  g.lambda = std::abs(a.lambda_i - b.lambda_i) / b.lambda_i;
  g.modal =
      (a.blades[0].q - b.blades[0].q).cwiseAbs().maxCoeff() / b.blades[0].q.cwiseAbs().maxCoeff();
  for (std::size_t j = 0; j < a.hub_history.size(); ++j) {
    const auto x = a.hub_history[j].as_array(), y = b.hub_history[j].as_array();
    for (std::size_t c = 0; c < 3; ++c)
      g.force = std::max(g.force, std::abs(x[c] - y[c]) / b.thrust_N);
    for (std::size_t c = 3; c < 6; ++c)
      g.moment = std::max(g.moment, std::abs(x[c] - y[c]) / b.torque_Nm);
  }
  std::printf("mu %.3f CT/sigma %.4f: lambda %.2e modal %.2e force %.2e moment %.2e\n", mu,
              b.CT / r.rotor().solidity(), g.lambda, g.modal, g.force, g.moment);
  return g;
}

TEST(AeroelasticGazelle, FiniteElementsInTimeAgreeWithHarmonicBalance) {
  // Below μ = root cut-out (0.1) no reverse flow reaches the lifting span, the airloads are
  // smooth in ψ and both methods converge spectrally: agreement to 1e-6 (issue 6).
  const Agreement smooth = fem_vs_hb(0.09);
  EXPECT_LT(smooth.lambda, 1e-6);
  EXPECT_LT(smooth.modal, 1e-6);
  EXPECT_LT(smooth.force, 1e-6);
  EXPECT_LT(smooth.moment, 1e-6);
}

TEST(AeroelasticGazelle, ReverseFlowLimitsTheAgreementToTheDiscretisationError) {
  // At seed 002's μ = 0.338 the reverse-flow circle (x < μ sin(−ψ)) covers x = 0.1–0.338 of the
  // span: the section loads have kinks where U_T = 0, so FEM and HB converge only
  // algebraically; measured 2.3e-4 (modal), 7.6e-4 (forces / thrust), 1.3e-3 (moments /
  // torque) (docs/theory/aeroelastic-rotor.md). Bound: 3e-3.
  const Agreement rough = fem_vs_hb(0.338);
  EXPECT_LT(rough.modal, 3e-3);
  EXPECT_LT(rough.force, 3e-3);
  EXPECT_LT(rough.moment, 3e-3);
}

void expect_only_3k(const ElasticRotorResponse& s) {
  for (std::size_t c = 0; c < 6; ++c) {
    double largest = std::abs(s.hub_harmonics[c][0].cos), other = 0.0;
    for (std::size_t n = 1; n < s.hub_harmonics[c].size(); ++n) {
      const double a = std::hypot(s.hub_harmonics[c][n].cos, s.hub_harmonics[c][n].sin);
      if (n % 3 == 0)
        largest = std::max(largest, a);
      else
        other = std::max(other, a);
    }
    std::printf("component %zu: largest %.4e, other harmonics %.3e (ratio %.2e)\n", c, largest,
                other, other / largest);
    EXPECT_LT(other, 1e-8 * largest) << "component " << c;
  }
}

TEST(AeroelasticGazelle, IdenticalBladesGiveHubLoadsOnlyAtThreePerRev) {
  // Seed 002 §IV (line 249): the baseline rotor shows only 3/rev hub loads. Blade k sits at
  // ψ + 2πk/3 with the same periodic response (phase-shift formulation), μ = 0.338.
  const ElasticRotor r(gazelle_elastic_rotor_spec());
  const ElasticRotorResponse s = solve_elastic_response(r, gazelle_flight(r, 0.338), kControls);
  ASSERT_TRUE(s.converged) << s.message;
  expect_only_3k(s);
}

TEST(AeroelasticGazelle, IdenticalBladesSolvedEachOnItsOwnGiveOnlyThreePerRev) {
  // Every blade's own PeriodicSystem solved separately (harmonic balance, smooth case μ = 0.09):
  // the per-blade azimuth offsets are consistent, so the non-3k harmonics still cancel.
  ElasticRotorSpec sp = gazelle_elastic_rotor_spec();
  sp.rotor.inflow_model = rotor::InflowModel::kPrescribed;
  sp.rotor.prescribed_lambda_i = 0.03;
  const ElasticRotor r(sp);
  ElasticResponseOptions o;
  o.blades = BladeSolve::kEachBlade;
  o.method = ResponseMethod::kHarmonicBalance;
  o.harmonic_balance.harmonics = 16;
  const ElasticRotorResponse s = solve_elastic_response(r, gazelle_flight(r, 0.09), kControls, o);
  ASSERT_TRUE(s.converged) << s.message;
  expect_only_3k(s);
}

TEST(AeroelasticGazelle, DamagedBladeGivesLargeOnePerRevHubLoads) {
  const rotor::Controls c = kControls;
  auto spec = [](double damage) {  // same prescribed inflow for all three rotors
    GazelleRotorOptions g;
    g.damage_outboard_fraction = damage;
    ElasticRotorSpec sp = gazelle_elastic_rotor_spec(g);
    sp.rotor.inflow_model = rotor::InflowModel::kPrescribed;
    sp.rotor.prescribed_lambda_i = 0.01;
    return sp;
  };
  const ElasticRotor base(spec(0.0));
  const ElasticRotor damaged1(spec(0.1));  // seed 002 Damage 1 (line 241)
  const ElasticRotor damaged(spec(0.2));   // Damage 2
  const ElasticRotorResponse sb = solve_elastic_response(base, gazelle_flight(base, 0.338), c);
  const ElasticRotorResponse s1 = solve_elastic_response(damaged1, gazelle_flight(base, 0.338), c);
  const ElasticRotorResponse s2 = solve_elastic_response(damaged, gazelle_flight(base, 0.338), c);
  ASSERT_TRUE(sb.converged && s1.converged && s2.converged);
  for (std::size_t comp = 0; comp < 3; ++comp) {
    const double b1 = max_harmonic(sb, comp, 1, 3), b3 = max_harmonic(sb, comp, 3, 3);
    const double one1 = std::hypot(s1.hub_harmonics[comp][1].cos, s1.hub_harmonics[comp][1].sin);
    const double one2 = std::hypot(s2.hub_harmonics[comp][1].cos, s2.hub_harmonics[comp][1].sin);
    const auto nd = nondimensional_loads(base, {one1, one2, b3, 0, 0, 0});
    std::printf(
        "comp %zu: base non-3k %.3e, 3/rev %.3e; 1/rev D1 %.3e D2 %.3e N (nd %.3e %.3e, 3/rev "
        "%.3e)\n",
        comp, b1, b3, one1, one2, nd[0], nd[1], nd[2]);
    EXPECT_LT(b1, 1e-8 * b3);
    // "Blade dissimilarity induces a large 1/rev variation in the hub loads" (conclusion 3),
    // growing with the damaged span (Damage 2 > Damage 1).
    EXPECT_GT(one2, one1);
    EXPECT_GT(one1, 1e4 * b1);
  }
}

// Issue 6 energy balance: in a periodic state the blades' mean energy change is zero, so the
// mean shaft power Ω Q (Q = −M_z from the summed root loads) equals minus the mean power of the
// airloads on the moving blades plus the mean power dissipated in the dampers.
void expect_energy_balance(const ElasticRotorResponse& s) {
  // − the power the prescribed control pitch puts into the twist (Eq. A10, aeroelastic-rotor.md
  // §5).
  const double balance = -s.aerodynamic_power_W + s.damper_power_W - s.pitch_inertia_power_W;
  std::printf("shaft power %.6f W, -aero + damper %.6f W (damper %.3f W), rel %.2e\n", s.power_W,
              balance, s.damper_power_W, std::abs(balance - s.power_W) / s.power_W);
  EXPECT_NEAR(s.power_W, balance, 1e-6 * std::abs(s.power_W));
}

ElasticResponseOptions accurate() {
  ElasticResponseOptions o;
  o.method = ResponseMethod::kHarmonicBalance;
  o.harmonic_balance.harmonics = 16;
  return o;
}

TEST(AeroelasticGazelle, EnergyBalanceOverARevolution) {
  GazelleRotorOptions g;
  g.modal_damping_ratio = 0.01;  // plus the deck's lag damper 0.0151 m0ΩR³
  const ElasticRotor r(gazelle_elastic_rotor_spec(g));
  const ElasticRotorResponse s =
      solve_elastic_response(r, gazelle_flight(r, 0.09), kControls, accurate());
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_GT(s.damper_power_W, 0.0);
  expect_energy_balance(s);
}

TEST(AeroelasticGazelle, EnergyBalanceOfTheDamagedRotor) {
  GazelleRotorOptions g;
  g.damage_outboard_fraction = 0.2;
  ElasticRotorSpec sp = gazelle_elastic_rotor_spec(g);
  sp.rotor.inflow_model = rotor::InflowModel::kPrescribed;
  sp.rotor.prescribed_lambda_i = 0.01;
  const ElasticRotor r(sp);
  const ElasticRotorResponse s =
      solve_elastic_response(r, gazelle_flight(r, 0.09), kControls, accurate());
  ASSERT_TRUE(s.converged) << s.message;
  expect_energy_balance(s);
}

TEST(AeroelasticGazelle, StackedMultiBladeSystemEqualsBladeByBladeSolution) {
  // Seed 002 line 245: "each blade is represented by its own set of equations". With a fixed
  // inflow the stacked N-blade system and the N separate blade systems are the same equations.
  GazelleRotorOptions g;
  g.damage_outboard_fraction = 0.1;
  ElasticRotorSpec sp = gazelle_elastic_rotor_spec(g);
  sp.rotor.inflow_model = rotor::InflowModel::kPrescribed;
  sp.rotor.prescribed_lambda_i = 0.01;
  const ElasticRotor r(sp);
  ElasticResponseOptions a = accurate(), b = accurate();
  a.harmonic_balance.harmonics = b.harmonic_balance.harmonics = 8;
  a.blades = BladeSolve::kEachBlade;
  b.blades = BladeSolve::kStacked;
  const ElasticRotorResponse sa = solve_elastic_response(r, gazelle_flight(r, 0.2), kControls, a);
  const ElasticRotorResponse sb = solve_elastic_response(r, gazelle_flight(r, 0.2), kControls, b);
  ASSERT_TRUE(sa.converged && sb.converged);
  for (int k = 0; k < 3; ++k) {
    const auto& qa = sa.blades[static_cast<std::size_t>(k)].q;
    const auto& qb = sb.blades[static_cast<std::size_t>(k)].q;
    EXPECT_LT((qa - qb).cwiseAbs().maxCoeff(), 1e-9 * qb.cwiseAbs().maxCoeff()) << "blade " << k;
  }
}

TEST(AeroelasticGazelle, ClockwiseRotorIsTheMirrorImage) {
  // The Gazelle turns clockwise; the analysis frame is counter-clockwise (docs/conventions.md):
  // the physical hub loads are the mirror image, Fy, Mx, Mz change sign, Fx, Fz, My and the
  // absorbed power do not (rotor.hpp header).
  auto solve = [](bool cw) {
    GazelleRotorOptions g;
    g.clockwise = cw;
    ElasticRotorSpec sp = gazelle_elastic_rotor_spec(g);
    sp.rotor.inflow_model = rotor::InflowModel::kPrescribed;
    sp.rotor.prescribed_lambda_i = 0.01;
    const ElasticRotor r(sp);
    ElasticResponseOptions o;
    o.method = ResponseMethod::kHarmonicBalance;
    return solve_elastic_response(r, gazelle_flight(r, 0.2), kControls, o);
  };
  const ElasticRotorResponse ccw = solve(false), cw = solve(true);
  ASSERT_TRUE(ccw.converged && cw.converged);
  EXPECT_TRUE(cw.mirrored);
  const auto a = ccw.hub_mean.as_array(), b = cw.hub_mean.as_array();
  const double sign[6] = {1, -1, 1, -1, 1, -1};
  for (std::size_t c = 0; c < 6; ++c) EXPECT_NEAR(b[c], sign[c] * a[c], 1e-9 * std::abs(a[2]));
  EXPECT_NEAR(cw.power_W, ccw.power_W, 1e-9 * ccw.power_W);
  EXPECT_GT(cw.power_W, 0.0);
}

}  // namespace
}  // namespace rotordyn::aeroelastic
