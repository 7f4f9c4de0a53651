// Trim with the real rotor model (rotor::evaluate as the evaluator), docs/theory/trim.md,
// "Validation with the rotor model": the seed 004 baseline trimmed in free flight with the
// first-harmonic analytic rotor and with the full rotor model (seed 004 Fig. 5 and conclusion
// 2), the seed 001 hsh 150-kt case with both trim methods, and a trim that cannot converge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "rotordyn/airfoil/c81.hpp"
#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/airfoil/table_airfoil.hpp"
#include "rotordyn/inflow/inflow.hpp"
#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/trim/first_harmonic.hpp"
#include "rotordyn/trim/seed001.hpp"
#include "rotordyn/trim/trim.hpp"

namespace rotordyn::trim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;
constexpr double kRho = 1.225;  // sea level ISA [kg/m³]

// ---- seed 004 baseline (Table 1, seed 004 L324–341), as examples/seed004/baseline.yaml ------
// N = 4, γ = 12, ν_β = 1.1, σ = 0.1, a = 2π, C_d0 = 0.0079, e = 0, no twist; the seed is
// nondimensional, R = 5 m and ΩR = 200 m/s give it a size (as the example file).
constexpr double kR004 = 5.0, kTip004 = 200.0;

rotor::RotorSpec seed004_rotor_spec() {
  rotor::RotorSpec s;
  s.num_blades = 4;
  s.radius_m = kR004;
  s.rotor_speed_rad_s = kTip004 / kR004;
  s.chord_root_m = 0.1 * kPi * kR004 / 4.0;  // σ = N c / (π R)
  airfoil::LinearAirfoilParams p;
  p.lift_slope_per_rad = 2.0 * kPi;
  p.cd0 = 0.0079;
  s.airfoils = airfoil::SpanwiseAirfoils(std::make_shared<airfoil::LinearAirfoil>(p));
  s.mass_input = rotor::MassInput::kLockNumber;
  s.lock_number = 12.0;
  s.lock_density_kg_m3 = kRho;
  s.flap_frequency_per_rev = 1.1;
  s.blade_model = rotor::BladeModel::kRigidFlap;
  s.inflow_model = rotor::InflowModel::kUniformMomentum;
  s.aero.radial_stations = 24;
  s.aero.azimuth_steps = 36;
  // Full model: linear lift (seed 004 assumption 3), exact angles, reverse flow, radial flow.
  s.aero.linear_lift = true;
  s.aero.small_angles = false;
  s.aero.reverse_flow = true;
  return s;
}

FirstHarmonicRotor seed004_first_harmonic() {
  FirstHarmonicRotor r;
  r.num_blades = 4;
  r.radius_m = kR004;
  r.tip_speed_m_s = kTip004;
  r.solidity = 0.1;
  r.lift_slope = 2.0 * kPi;
  r.cd0 = 0.0079;
  r.lock_number = 12.0;
  r.flap_frequency_per_rev = 1.1;
  return r;
}

// Seed 004 vehicle: C_W = 0.0032, f = A/R² · R² = 0.037 R², h2 = 0.426 R, h1 = 0, C_M = 0;
// 4 × 4 problem without side force (seed 004 Eqs 6–9). Level flight at V = μ ΩR.
FreeFlightTrimSpec seed004_vehicle(double mu) {
  FreeFlightTrimSpec f;
  f.helicopter.weight_N = 0.0032 * kRho * kPi * kR004 * kR004 * kTip004 * kTip004;
  f.helicopter.drag_area_m2 = 0.037 * kR004 * kR004;
  f.helicopter.hub_height_m = 0.426 * kR004;
  f.airspeed_m_s = mu * kTip004;
  f.density_kg_m3 = kRho;
  f.radius_m = kR004;
  f.tip_speed_m_s = kTip004;
  f.lateral = false;
  f.initial = {0.09, 0.0, 0.0};
  return f;
}

struct TrimPoint {
  double mu = 0.0;
  TrimResult fh, full, full1;     // analytic, rotor model (17 flap harmonics), rotor model (1)
  rotor::RotorResponse response;  // full response at the full-model trim
};

// μ sweep over 0, 0.05, …, 0.35 with both evaluators, each point started from the previous
// trim; computed once for the tests below.
const std::vector<TrimPoint>& seed004_sweep() {
  static const std::vector<TrimPoint> sweep = [] {
    const FirstHarmonicRotor fh = seed004_first_harmonic();
    const rotor::RotorModel model(seed004_rotor_spec());
    rotor::Workspace ws(model);
    const rotor::ResponseOptions ro;  // harmonic balance, (Nψ − 1)/2 = 17 harmonics
    const RotorEvaluator analytic = [&](const rotor::OperatingPoint& op, const rotor::Controls& u) {
      return evaluate_first_harmonic(fh, op, u);
    };
    const RotorEvaluator full = [&](const rotor::OperatingPoint& op, const rotor::Controls& u) {
      return rotor::evaluate(model, op, u, ro, ws);
    };
    rotor::Workspace ws1(model);
    rotor::ResponseOptions ro1;
    ro1.harmonics = 1;  // first-harmonic flap response, same aerodynamics
    const RotorEvaluator full1 = [&](const rotor::OperatingPoint& op, const rotor::Controls& u) {
      return rotor::evaluate(model, op, u, ro1, ws1);
    };
    std::vector<TrimPoint> out;
    rotor::Controls g_fh{0.09, 0.0, 0.0}, g_full{0.09, 0.0, 0.0};
    double a_fh = 0.0, a_full = 0.0;
    for (int k = 0; k <= 7; ++k) {
      TrimPoint p;
      p.mu = 0.05 * k;
      FreeFlightTrimSpec spec = seed004_vehicle(p.mu);
      spec.initial = g_fh;
      spec.initial_alpha_shaft_rad = a_fh;
      p.fh = trim_free_flight(analytic, spec);
      spec.initial = g_full;
      spec.initial_alpha_shaft_rad = a_full;
      p.full = trim_free_flight(full, spec);
      p.full1 = trim_free_flight(full1, spec);
      rotor::OperatingPoint op;
      op.airspeed_m_s = spec.airspeed_m_s;
      op.alpha_shaft_rad = p.full.alpha_shaft_rad;
      op.density_kg_m3 = kRho;
      p.response = rotor::solve_response(model, op, p.full.controls, ro, ws);
      if (p.fh.converged) g_fh = p.fh.controls, a_fh = p.fh.alpha_shaft_rad;
      if (p.full.converged) g_full = p.full.controls, a_full = p.full.alpha_shaft_rad;
      out.push_back(std::move(p));
    }
    std::printf(
        "  mu   | first harmonic: th0 th1c th1s alpha | full (17 flap harmonics) | "
        "full (1 flap harmonic) [deg] | evaluations\n");
    for (const TrimPoint& p : out) {
      std::printf("  %.2f |", p.mu);
      for (const TrimResult* t : {&p.fh, &p.full, &p.full1}) {
        std::printf(" %6.3f %6.3f %6.3f %6.3f |", t->controls.theta0_rad * kDeg,
                    t->controls.theta1c_rad * kDeg, t->controls.theta1s_rad * kDeg,
                    t->alpha_shaft_rad * kDeg);
      }
      std::printf(" %d %d %d\n", p.fh.evaluations, p.full.evaluations, p.full1.evaluations);
    }
    return out;
  }();
  return sweep;
}

// Largest control difference (θ0, θ1c, θ1s) and shaft-angle difference between the trims [deg].
double control_difference_deg(const TrimPoint& p) {
  const rotor::Controls& a = p.fh.controls;
  const rotor::Controls& b = p.full.controls;
  return kDeg *
         std::max({std::abs(a.theta0_rad - b.theta0_rad), std::abs(a.theta1c_rad - b.theta1c_rad),
                   std::abs(a.theta1s_rad - b.theta1s_rad)});
}

// Seed 004 Fig. 5 (L322, L343; notes §3.1) over μ = 0–0.35: θ0 falls then rises (interior
// minimum), the fuselage attitude α grows monotonically, θ1c and θ1s grow in magnitude.
// Hover (notes §1.4 [DERIVED]): θ0 = 6C_T/(σa) + (3/2)√(C_T/2) = 0.0906 rad for the
// first-harmonic rotor; the full model (tip at U = ΩR, exact angles) within 0.1° of it.
void expect_figure5_trends(const std::vector<TrimPoint>& sweep, bool full) {
  std::vector<double> th0, th1c, th1s, alpha;
  for (const TrimPoint& p : sweep) {
    const TrimResult& t = full ? p.full : p.fh;
    ASSERT_TRUE(t.converged) << "mu = " << p.mu << ": " << t.message;
    th0.push_back(t.controls.theta0_rad);
    th1c.push_back(t.controls.theta1c_rad);
    th1s.push_back(t.controls.theta1s_rad);
    alpha.push_back(t.alpha_shaft_rad);
  }
  const double hover = 6.0 * 0.0032 / (0.1 * 2.0 * kPi) + 1.5 * std::sqrt(0.0016);
  EXPECT_NEAR(th0[0], hover, full ? 0.1 / kDeg : 1e-8);
  const auto imin = std::min_element(th0.begin(), th0.end()) - th0.begin();
  EXPECT_GT(imin, 0);
  EXPECT_LT(imin, static_cast<long>(th0.size()) - 1);
  for (std::size_t i = 1; i < th0.size(); ++i) {
    EXPECT_GT(alpha[i], alpha[i - 1]) << "mu = " << sweep[i].mu;
    EXPECT_GT(std::abs(th1c[i]), std::abs(th1c[i - 1])) << "mu = " << sweep[i].mu;
    EXPECT_GT(std::abs(th1s[i]), std::abs(th1s[i - 1])) << "mu = " << sweep[i].mu;
  }
  // Forward flight: forward cyclic (θ1s < 0) against the advancing-side lift, lateral cyclic
  // θ1c > 0 against the coning-induced longitudinal asymmetry (Johnson ch. 5 signs).
  EXPECT_LT(th1s.back(), 0.0);
  EXPECT_GT(th1c.back(), 0.0);
}

TEST(TrimRotorSeed004, Figure5TrendsFirstHarmonic) {
  expect_figure5_trends(seed004_sweep(), false);
}

TEST(TrimRotorSeed004, Figure5TrendsFullModel) {
  expect_figure5_trends(seed004_sweep(), true);
}

// Physical bound on the free-flight shaft angle at μ = 0.3. The aft force balance (seed 004
// Eq. 7) gives tan α_s = (D + H)/W with D/W = ½ μ² (f/R²)/(π C_W) = 0.166 (atan = 9.4°). The
// rotor H-force of a trimmed rotor is a small part of D: its profile part is σ c_d0 μ/4
// (Johnson ch. 5; 3σ c_d0 μ/8 with the radial drag) = 0.11–0.17 D, and the flapping-tilt part
// is held small by the pitch-moment balance (seed 004 Eq. 8). With |H| < D/2, α_s lies in
// [atan(D/2W), atan(3D/2W)] = [4.7°, 14.0°]. (Measured, docs/theory/trim.md: 12.0° first
// harmonic, 9.0° with the corrected reverse-flow lift — reverse-flow lift at λ ≈ 0.06 makes
// H slightly negative, so α_s > atan(D/W) is not a law of this model.) Linear reverse-flow
// lift that does not reverse with U_T (α near ±180° in c_l = a α) gives 26°.
TEST(TrimRotorSeed004, ShaftAngleBoundAtMu03) {
  const auto& sweep = seed004_sweep();
  const TrimPoint& p = sweep[6];
  ASSERT_NEAR(p.mu, 0.3, 1e-12);
  const double d_over_w = 0.5 * 0.09 * 0.037 / (kPi * 0.0032);
  ASSERT_NEAR(std::atan(d_over_w) * kDeg, 9.4, 0.05);
  const double W = 0.0032 * kRho * kPi * kR004 * kR004 * kTip004 * kTip004;
  for (const TrimResult* t : {&p.fh, &p.full}) {
    ASSERT_TRUE(t->converged) << t->message;
    EXPECT_GT(t->alpha_shaft_rad, std::atan(0.5 * d_over_w)) << t->method;
    EXPECT_LT(t->alpha_shaft_rad, std::atan(1.5 * d_over_w)) << t->method;
    EXPECT_LT(std::abs(t->rotor.hub_mean.Fx_N), 0.5 * d_over_w * W) << t->method;
    // Shaft force balance T = W cos α + D sin α (seed 004 Eq. 6).
    EXPECT_NEAR(t->rotor.thrust_N /
                    (W * (std::cos(t->alpha_shaft_rad) + d_over_w * std::sin(t->alpha_shaft_rad))),
                1.0, 1e-6);
  }
}

// The reverse-flow lift of AeroOptions::linear_lift must be thin-airfoil lift: with the flow
// from the trailing edge the section acts as a plate at α ∓ π, so that the lift reverses with
// U_T (Johnson, Helicopter Theory §5.2). The LinearAirfoil (no stall, no compressibility, c_d =
// C_d0) does the same through the airfoil path (docs/theory/airfoil.md, "Linear airfoil"), so
// the two rotors must agree at μ = 0.3 (reverse-flow circle of diameter 0.3R) up to where they
// decide that the flow is reversed: U_T < 0 (rotor linear lift) or |α| > 90° (LinearAirfoil).
// Those differ only in the thin band where |U_P| ≳ |U_T|, whose loads are bounded by
// ½ρcU_P²·aπ/2 over a band a few hundredths of R wide at λ ≈ 0.06: a thrust change below 1e-3
// of the thrust and an H-force change below 1e-2 of it. Lift that does not reverse (c_l = a α
// with α near ±180°) changes the thrust by about 50 % here.
TEST(TrimRotorSeed004, LinearLiftReverseFlowMatchesLinearAirfoil) {
  rotor::RotorSpec lin = seed004_rotor_spec();
  rotor::RotorSpec af = lin;
  af.aero.linear_lift = false;
  const rotor::RotorModel m_lin(lin), m_af(af);
  rotor::Workspace w_lin(m_lin), w_af(m_af);
  rotor::OperatingPoint op;
  op.airspeed_m_s = 0.3 * kTip004;
  op.alpha_shaft_rad = 9.0 / kDeg;
  op.density_kg_m3 = kRho;
  const rotor::Controls c{7.1 / kDeg, 1.1 / kDeg, -3.3 / kDeg};
  const rotor::RotorEvaluation a = rotor::evaluate(m_lin, op, c, {}, w_lin);
  const rotor::RotorEvaluation b = rotor::evaluate(m_af, op, c, {}, w_af);
  ASSERT_TRUE(a.converged && b.converged);
  EXPECT_NEAR(a.thrust_N / b.thrust_N, 1.0, 1e-3);
  EXPECT_NEAR(a.hub_mean.Fx_N, b.hub_mean.Fx_N, 1e-2 * b.thrust_N);
  EXPECT_NEAR(a.beta1c_rad, b.beta1c_rad, 1e-3);
  EXPECT_NEAR(a.beta1s_rad, b.beta1s_rad, 1e-3);
}

// Seed 004 conclusion 2 (L412–413; Fig. 6, L347, L370; notes §3.2): a first-harmonic flap
// response in trim is a very good approximation for μ ≤ 0.2, higher flap harmonics are needed
// at higher μ. Compared: the first-harmonic analytic trim against the full model (harmonic
// balance with 17 flap harmonics, exact angles, reverse and radial flow). Thresholds
// (docs/theory/trim.md, from the measured sweep and the scaling of the neglected terms, which
// grow like μ² and faster): for μ ≤ 0.2 every control within 0.15°, α_s within 0.25°, the
// trimmed flap β(ψ) of the two within 0.3° at every azimuth, and the n ≥ 2 flap content of the
// full response below 0.15° — differences below what the seed's plots resolve. At μ = 0.3 a
// visible difference: some control and the flap response differ by more than 0.5°, and the
// n ≥ 2 flap content exceeds 0.25°.
TEST(TrimRotorSeed004, FirstHarmonicAgreesBelowMu02DiffersAt03) {
  const auto& sweep = seed004_sweep();
  std::vector<double> flap_diff_deg(sweep.size(), 0.0), higher_deg(sweep.size(), 0.0);
  for (std::size_t k = 0; k < sweep.size(); ++k) {
    const TrimPoint& p = sweep[k];
    ASSERT_TRUE(p.fh.converged && p.full.converged) << "mu = " << p.mu;
    ASSERT_TRUE(p.response.converged);
    const rotor::RotorEvaluation& e = p.fh.rotor;
    const rotor::RotorResponse& r = p.response;
    double d = 0.0, hh = 0.0;
    for (std::size_t j = 0; j < r.psi_rad.size(); ++j) {
      const double cp = std::cos(r.psi_rad[j]), sp = std::sin(r.psi_rad[j]);
      const double beta = r.dof_rad[0][j];
      d = std::max(d, std::abs(beta - (e.beta0_rad + e.beta1c_rad * cp + e.beta1s_rad * sp)));
      hh = std::max(hh, std::abs(beta - (r.beta0_rad + r.beta1c_rad * cp + r.beta1s_rad * sp)));
    }
    flap_diff_deg[k] = d * kDeg;
    higher_deg[k] = hh * kDeg;
    const double dalpha = std::abs(p.fh.alpha_shaft_rad - p.full.alpha_shaft_rad) * kDeg;
    std::printf(
        "  mu %.2f: control diff %.3f deg, alpha diff %.3f deg, flap diff %.3f deg, "
        "n>=2 flap %.3f deg\n",
        p.mu, control_difference_deg(p), dalpha, flap_diff_deg[k], higher_deg[k]);
    if (p.mu <= 0.2 + 1e-12) {
      EXPECT_LT(control_difference_deg(p), 0.15) << "mu = " << p.mu;
      EXPECT_LT(dalpha, 0.25) << "mu = " << p.mu;
      EXPECT_LT(flap_diff_deg[k], 0.3) << "mu = " << p.mu;
      EXPECT_LT(higher_deg[k], 0.15) << "mu = " << p.mu;
    }
  }
  ASSERT_NEAR(sweep[6].mu, 0.3, 1e-12);
  EXPECT_GT(control_difference_deg(sweep[6]), 0.5);
  EXPECT_GT(flap_diff_deg[6], 0.5);
  EXPECT_GT(higher_deg[6], 0.25);
}

// The higher flap harmonics alone (full aerodynamics, 1 against 17 flap harmonics in the
// harmonic balance) move the trim little: below 0.05° for μ ≤ 0.2 and below 0.2° at μ = 0.3
// (their effect on the mean and first-harmonic loads is second order in the n ≥ 2 flap
// amplitude, itself under 0.35° here); the trim difference of the test above comes mostly
// from the aerodynamics the first-harmonic model drops (exact angles, reverse flow).
TEST(TrimRotorSeed004, HigherFlapHarmonicsMoveTheTrimLittle) {
  for (const TrimPoint& p : seed004_sweep()) {
    ASSERT_TRUE(p.full1.converged) << "mu = " << p.mu;
    const double d =
        kDeg * std::max({std::abs(p.full1.controls.theta0_rad - p.full.controls.theta0_rad),
                         std::abs(p.full1.controls.theta1c_rad - p.full.controls.theta1c_rad),
                         std::abs(p.full1.controls.theta1s_rad - p.full.controls.theta1s_rad)});
    if (p.mu <= 0.2 + 1e-12) {
      EXPECT_LT(d, 0.05) << "mu = " << p.mu;
    }
    if (p.mu <= 0.3 + 1e-12) {
      EXPECT_LT(d, 0.2) << "mu = " << p.mu;
    }
  }
}

// ---- seed 001 hsh helicopter at 150 kt (seed 001 §2, L319–349; examples/hsh/150kt.yaml) ---
constexpr double kFt = 0.3048, kIn = 0.0254, kLbf = 4.4482216152605;

airfoil::AirfoilPtr naca0012_table() {
  return std::make_shared<airfoil::TableAirfoil>(airfoil::read_airfoil_table_file(
      std::string(ROTORDYN_SOURCE_DIR) + "/data/airfoils/naca0012.c81"));
}

// R = 28 ft, 222 rpm, e = 12.625 in, σ = 0.086, −4° linear twist, 5 blades, NACA 0012 table,
// uniform 0.5 lb/in, flap DOF, uniform momentum inflow, 24 × 36 stations
// (examples/hsh/aircraft.yaml).
rotor::RotorSpec hsh_rotor_spec() {
  rotor::RotorSpec s;
  s.num_blades = 5;
  s.radius_m = 28.0 * kFt;
  s.rotor_speed_rad_s = 222.0 * 2.0 * kPi / 60.0;
  s.chord_root_m = 0.086 * kPi * s.radius_m / 5.0;
  s.linear_twist_rad = -4.0 / kDeg;
  s.airfoils = airfoil::SpanwiseAirfoils(naca0012_table());
  s.hinge_offset_m = 12.625 * kIn;
  s.mass_input = rotor::MassInput::kMassPerLength;
  s.mass_per_length_kg_m = 0.5 * 0.45359237 / kIn;
  s.blade_model = rotor::BladeModel::kRigidFlap;
  s.inflow_model = rotor::InflowModel::kUniformMomentum;
  s.aero.radial_stations = 24;
  s.aero.azimuth_steps = 36;
  return s;
}

rotor::OperatingPoint hsh_150kt() {
  rotor::OperatingPoint op;
  op.airspeed_m_s = 150.0 * 1852.0 / 3600.0;
  op.alpha_shaft_rad = 4.585 / kDeg;  // α_T of seed 001 Eq. 1
  op.density_kg_m3 = kRho;
  op.speed_of_sound_m_s = 340.294;
  return op;
}

// Seed 001 150-kt case (seed 001 Eqs 1–2: α_T = 4.585°, T = 13 644 lb) trimmed to that thrust
// and zero first-harmonic flapping with the seed's thrust-moment method (Eqs 14–19) and with
// Newton–Broyden on the rotor model. Both must converge to 13 644 lb within 0.5 % (the tolerance
// of the seed 001 checks), each in its own blade model. The blade models differ: seed
// 001 fixes the coning at the Eq. 5 estimate, holds v_i constant and has no flap dynamics; the
// rotor model solves the flap response (its coning comes out larger) and its inflow follows its
// thrust. With zero first-harmonic flapping about an articulated hinge the first-harmonic
// aerodynamic hinge moment vanishes in both, so the controls differ by what the coning and
// thrust differences move them: θ1c ≈ (4/3) μ β0/(1 + μ²/2) (Johnson ch. 5) changes by
// (4/3) μ Δβ0, and a few per cent of thrust moves θ0 by ~0.1°. Bounds: θ0 within 0.4°, cyclic
// within twice the first-order estimate 2 ((4/3) μ |Δβ0| + 0.1°); the rotor-model thrust at the
// seed 001 controls within 5 % of the target (measured values in docs/theory/trim.md).
TEST(TrimRotorSeed001, Hsh150ktBothMethodsAgree) {
  const rotor::RotorModel model(hsh_rotor_spec());
  rotor::Workspace ws(model);
  const rotor::ResponseOptions ro;
  const RotorEvaluator eval = [&](const rotor::OperatingPoint& o, const rotor::Controls& u) {
    return rotor::evaluate(model, o, u, ro, ws);
  };
  const rotor::OperatingPoint op = hsh_150kt();
  const double thrust_N = 13644.0 * kLbf;
  const double tip = model.tip_speed_m_s();
  WindTunnelTrimSpec w;
  w.operating_point = op;
  w.radius_m = model.radius_m();
  w.tip_speed_m_s = tip;
  w.thrust_target = ThrustTarget::kCT;
  w.thrust_value = thrust_N / (kRho * model.disk_area_m2() * tip * tip);
  w.solidity = model.solidity();
  w.moment_target = MomentTarget::kZeroFlapping;
  w.initial = {10.0 / kDeg, 0.0, -8.0 / kDeg};
  w.seed001 = seed001_problem(model, op, thrust_N);

  TrimOptions s_opt;
  s_opt.method = "seed001-thrust-moment";
  const TrimResult s = trim_wind_tunnel(eval, w, s_opt);
  const TrimResult n = trim_wind_tunnel(eval, w, {});
  ASSERT_TRUE(s.converged) << s.message;
  ASSERT_TRUE(n.converged) << n.message;
  EXPECT_EQ(s.method, "seed001-thrust-moment");
  EXPECT_EQ(n.method, "newton-broyden");
  std::printf(
      "  hsh 150 kt  seed001: th0 %.3f th1c %.3f th1s %.3f deg, T %.1f lb, beta0 %.3f "
      "beta1c %.3f beta1s %.3f deg (%d evals)\n",
      s.controls.theta0_rad * kDeg, s.controls.theta1c_rad * kDeg, s.controls.theta1s_rad * kDeg,
      s.rotor.thrust_N / kLbf, s.rotor.beta0_rad * kDeg, s.rotor.beta1c_rad * kDeg,
      s.rotor.beta1s_rad * kDeg, s.evaluations);
  std::printf(
      "  hsh 150 kt  newton : th0 %.3f th1c %.3f th1s %.3f deg, T %.1f lb, beta0 %.3f "
      "beta1c %.3f beta1s %.3f deg (%d evals), seed coning %.3f deg\n",
      n.controls.theta0_rad * kDeg, n.controls.theta1c_rad * kDeg, n.controls.theta1s_rad * kDeg,
      n.rotor.thrust_N / kLbf, n.rotor.beta0_rad * kDeg, n.rotor.beta1c_rad * kDeg,
      n.rotor.beta1s_rad * kDeg, n.evaluations, seed001_coning_rad(model, thrust_N) * kDeg);
  // Seed 001 method: its own thrust b·T̄ on target (residual "thrust", scaled by the target).
  const auto thrust_res = std::find_if(s.residuals.begin(), s.residuals.end(),
                                       [](const NamedResidual& r) { return r.name == "thrust"; });
  ASSERT_NE(thrust_res, s.residuals.end());
  EXPECT_LT(std::abs(thrust_res->scaled), 0.005);
  EXPECT_NEAR(n.rotor.thrust_N / thrust_N, 1.0, 0.005);
  EXPECT_NEAR(s.rotor.thrust_N / thrust_N, 1.0, 0.05);
  // Newton–Broyden zeroes the rotor model's own flapping.
  EXPECT_LT(std::abs(n.rotor.beta1c_rad), 1e-7);
  EXPECT_LT(std::abs(n.rotor.beta1s_rad), 1e-7);
  const double seed_coning_rad = seed001_coning_rad(model, thrust_N);
  const double mu = n.rotor.mu;
  const double cyclic_bound_deg =
      2.0 * (4.0 / 3.0 * mu * std::abs(n.rotor.beta0_rad - seed_coning_rad) * kDeg + 0.1);
  EXPECT_NEAR(s.controls.theta0_rad * kDeg, n.controls.theta0_rad * kDeg, 0.4);
  EXPECT_NEAR(s.controls.theta1c_rad * kDeg, n.controls.theta1c_rad * kDeg, cyclic_bound_deg);
  EXPECT_NEAR(s.controls.theta1s_rad * kDeg, n.controls.theta1s_rad * kDeg, cyclic_bound_deg);
  std::printf("  hsh 150 kt: mu %.4f, coning difference %.3f deg, cyclic bound %.3f deg\n", mu,
              (n.rotor.beta0_rad - seed_coning_rad) * kDeg, cyclic_bound_deg);
  // Forward flight with the tip-path plane at α_T: forward cyclic θ1s < 0 and the flapping the
  // seed 001 controls leave in the rotor model is small (both below 1°).
  EXPECT_LT(n.controls.theta1s_rad, 0.0);
  EXPECT_LT(std::abs(s.rotor.beta1c_rad) * kDeg, 1.0);
  EXPECT_LT(std::abs(s.rotor.beta1s_rad) * kDeg, 1.0);
}

// A wind-tunnel trim far beyond stall (issue 3, "Bad input and failure"): the hsh rotor with
// the NACA 0012 table at 150 kt asked for C_T/σ = 0.3 — the section c_l max of about 1.3–1.5
// bounds C_T/σ near c_l,max/6 ≈ 0.25 even in hover, less at μ = 0.36. The trim must end with
// converged = false, finite controls and residuals, and name CT_over_sigma as unconverged.
TEST(TrimRotorFailure, BeyondStallDoesNotConverge) {
  const rotor::RotorModel model(hsh_rotor_spec());
  rotor::Workspace ws(model);
  rotor::ResponseOptions ro;
  const RotorEvaluator eval = [&](const rotor::OperatingPoint& o, const rotor::Controls& u) {
    return rotor::evaluate(model, o, u, ro, ws);
  };
  WindTunnelTrimSpec w;
  w.operating_point = hsh_150kt();
  w.radius_m = model.radius_m();
  w.tip_speed_m_s = model.tip_speed_m_s();
  w.thrust_target = ThrustTarget::kCTOverSigma;
  w.thrust_value = 0.3;
  w.solidity = model.solidity();
  w.initial = {10.0 / kDeg, 0.0, -8.0 / kDeg};
  TrimOptions opt;
  opt.max_iterations = 15;
  const TrimResult t = trim_wind_tunnel(eval, w, opt);
  EXPECT_FALSE(t.converged);
  EXPECT_TRUE(std::isfinite(t.controls.theta0_rad));
  EXPECT_TRUE(std::isfinite(t.controls.theta1c_rad));
  EXPECT_TRUE(std::isfinite(t.controls.theta1s_rad));
  EXPECT_TRUE(std::isfinite(t.residual_norm));
  for (const NamedResidual& r : t.residuals) EXPECT_TRUE(std::isfinite(r.value)) << r.name;
  const std::vector<std::string> bad = t.unconverged();
  EXPECT_NE(std::find(bad.begin(), bad.end(), "CT_over_sigma"), bad.end());
  EXPECT_NE(t.message.find("CT_over_sigma"), std::string::npos) << t.message;
  // The best iterate falls well short of the target.
  EXPECT_LT(t.rotor.CT / model.solidity(), 0.25);
  std::printf("  beyond stall: best C_T/sigma %.4f at th0 %.2f deg after %d evals; %s\n",
              t.rotor.CT / model.solidity(), t.controls.theta0_rad * kDeg, t.evaluations,
              t.message.c_str());
}

// ---- simultaneous harmonic-balance trim (docs/theory/trim.md) --------------------------------

TrimResult trim_with(const rotor::RotorModel& model, rotor::Workspace& ws,
                     const rotor::ResponseOptions& ro, const WindTunnelTrimSpec& w,
                     const std::string& method, long* azimuth_evaluations,
                     int max_iterations = 50) {
  const RotorEvaluator eval = [&](const rotor::OperatingPoint& o, const rotor::Controls& u) {
    return rotor::evaluate(model, o, u, ro, ws);
  };
  const CoupledTrimSolver coupled = [&](const rotor::OperatingPoint& o, const rotor::Controls& c0,
                                        const rotor::CoupledTrimTargets& t) {
    return rotor::solve_coupled_trim(model, o, c0, t, ro, ws);
  };
  TrimOptions opt;
  opt.method = method;
  opt.max_iterations = max_iterations;
  opt.approximation = first_harmonic_approximation(model, w.operating_point.density_kg_m3,
                                                   w.operating_point.speed_of_sound_m_s);
  ws.reset();
  const long before = ws.azimuth_evaluations();
  TrimResult t = trim_wind_tunnel(eval, w, opt, coupled);
  *azimuth_evaluations = ws.azimuth_evaluations() - before;
  return t;
}

WindTunnelTrimSpec hsh_wind_tunnel(const rotor::RotorModel& model, MomentTarget target) {
  WindTunnelTrimSpec w;
  w.operating_point = hsh_150kt();
  w.radius_m = model.radius_m();
  w.tip_speed_m_s = model.tip_speed_m_s();
  w.thrust_target = ThrustTarget::kCTOverSigma;
  w.thrust_value = 0.08;
  w.solidity = model.solidity();
  w.moment_target = target;
  if (target == MomentTarget::kHubMoments) {
    w.pitch_moment_Nm = 2000.0;  // nose up
    w.roll_moment_Nm = -1500.0;
  }
  w.initial = {10.0 / kDeg, 0.0, -8.0 / kDeg};
  return w;
}

// The simultaneous trim solves the same equations as Newton–Broyden on converged responses, so
// both must land on the same controls (to the trim tolerance 1e-8 on the scaled residuals →
// about 1e-7 rad) for both moment targets and both rotation directions (the clockwise rotor is
// solved mirrored, docs/conventions.md); and it must need fewer blade-equation evaluations
// (the reason it exists: issue 3 speed, issue 5 "harmonic-balance trim").
TEST(TrimRotorHarmonicBalance, AgreesWithNewtonBroydenAndIsCheaper) {
  for (const auto rotation :
       {rotor::RotationDirection::kCounterClockwise, rotor::RotationDirection::kClockwise}) {
    rotor::RotorSpec spec = hsh_rotor_spec();
    spec.rotation = rotation;
    const rotor::RotorModel model(spec);
    rotor::Workspace ws(model);
    const rotor::ResponseOptions ro;
    for (const MomentTarget target : {MomentTarget::kZeroFlapping, MomentTarget::kHubMoments}) {
      const WindTunnelTrimSpec w = hsh_wind_tunnel(model, target);
      long n_cost = 0, h_cost = 0;
      const TrimResult n = trim_with(model, ws, ro, w, "newton-broyden", &n_cost);
      const TrimResult h = trim_with(model, ws, ro, w, "harmonic-balance", &h_cost);
      ASSERT_TRUE(n.converged) << n.message;
      ASSERT_TRUE(h.converged) << h.message;
      EXPECT_EQ(h.method, "harmonic-balance");
      EXPECT_NEAR(h.controls.theta0_rad, n.controls.theta0_rad, 2e-7);
      EXPECT_NEAR(h.controls.theta1c_rad, n.controls.theta1c_rad, 2e-7);
      EXPECT_NEAR(h.controls.theta1s_rad, n.controls.theta1s_rad, 2e-7);
      EXPECT_NEAR(h.rotor.CT / model.solidity(), 0.08, 1e-9);
      if (target == MomentTarget::kZeroFlapping) {
        EXPECT_LT(std::abs(h.rotor.beta1c_rad), 1e-9);
        EXPECT_LT(std::abs(h.rotor.beta1s_rad), 1e-9);
      } else {
        EXPECT_NEAR(h.rotor.hub_mean.My_Nm, 2000.0, 1e-3);
        EXPECT_NEAR(-h.rotor.hub_mean.Mx_Nm, -1500.0, 1e-3);
      }
      for (const NamedResidual& r : h.residuals) EXPECT_TRUE(r.converged) << r.name;
      EXPECT_LT(h_cost, n_cost);
      ASSERT_FALSE(h.history.empty());
      EXPECT_LT(h.history.back().residual_norm, h.history.front().residual_norm);
      std::printf("  hsh C_T/s 0.08 %s %s: newton-broyden %.1f sweeps, harmonic-balance %.1f\n",
                  rotation == rotor::RotationDirection::kClockwise ? "cw" : "ccw",
                  target == MomentTarget::kZeroFlapping ? "zero-flapping" : "hub-moments",
                  n_cost / 36.0, h_cost / 36.0);
    }
  }
}

// Autopilot trim (seed 000: integration + automatic pilot, "rotor trim ... in only five rotor
// revolutions" to engineering accuracy): controls driven once per revolution by the inverse
// first-harmonic control derivatives, gain 0.7, must converge to the conventional trim
// (Newton–Broyden on time-marched responses, the same RK4 physics) to 1e-7 rad, and to the
// harmonic-balance trim to within the difference of the two periodic solutions (RK4 at
// 360 steps/rev against 17 harmonics: 2.5e-6 rad here, bound 5e-6). It must need far fewer
// revolutions than the conventional method, and reach a 1e-3 scaled residual within 8.
TEST(TrimRotorAutopilot, ConvergesToTheConventionalTrim) {
  const rotor::RotorModel model(hsh_rotor_spec());
  rotor::Workspace ws(model);
  rotor::ResponseOptions ro;
  const WindTunnelTrimSpec w = hsh_wind_tunnel(model, MomentTarget::kZeroFlapping);
  long h_cost = 0, c_cost = 0, a_cost = 0;
  const TrimResult h = trim_with(model, ws, ro, w, "harmonic-balance", &h_cost);
  ro.method = rotor::ResponseMethod::kTimeIntegration;
  const TrimResult c = trim_with(model, ws, ro, w, "newton-broyden", &c_cost);
  const TrimResult a = trim_with(model, ws, ro, w, "autopilot", &a_cost);
  ASSERT_TRUE(h.converged) << h.message;
  ASSERT_TRUE(c.converged) << c.message;
  ASSERT_TRUE(a.converged) << a.message;
  EXPECT_EQ(a.method, "autopilot");
  EXPECT_NEAR(a.controls.theta0_rad, c.controls.theta0_rad, 1e-7);
  EXPECT_NEAR(a.controls.theta1c_rad, c.controls.theta1c_rad, 1e-7);
  EXPECT_NEAR(a.controls.theta1s_rad, c.controls.theta1s_rad, 1e-7);
  EXPECT_NEAR(a.controls.theta0_rad, h.controls.theta0_rad, 5e-6);
  EXPECT_NEAR(a.controls.theta1c_rad, h.controls.theta1c_rad, 5e-6);
  EXPECT_NEAR(a.controls.theta1s_rad, h.controls.theta1s_rad, 5e-6);
  EXPECT_NEAR(a.rotor.CT / model.solidity(), 0.08, 1e-9);
  EXPECT_LT(std::abs(a.rotor.beta1c_rad), 1e-8);
  EXPECT_LT(std::abs(a.rotor.beta1s_rad), 1e-8);
  EXPECT_EQ(a.revolutions, static_cast<int>(a.history.size()));
  EXPECT_LT(a_cost, c_cost / 2);
  int engineering = -1;  // first revolution whose scaled trim residual is below 1e-3
  for (std::size_t k = 0; k < a.history.size(); ++k)
    if (engineering < 0 && a.history[k].residual_norm < 1e-3) engineering = static_cast<int>(k) + 1;
  EXPECT_GT(engineering, 0);
  EXPECT_LE(engineering, 8);
  std::printf(
      "  autopilot: %d revolutions to 1e-8 (%d to 1e-3), %.0f sweeps; conventional %.0f sweeps "
      "(%.0f revolution-equivalents); harmonic balance %.0f sweeps\n",
      a.revolutions, engineering, a_cost / 36.0, c_cost / 36.0, c_cost / (4.0 * 360.0),
      h_cost / 36.0);
}

// Beyond stall (as TrimRotorFailure.BeyondStallDoesNotConverge): the simultaneous trim ends
// with converged = false, its best finite iterate with the rotor solved there, finite
// residuals; "auto" then falls back to Newton–Broyden, which fails too, and says both.
TEST(TrimRotorHarmonicBalance, BeyondStallReportsBestIterate) {
  const rotor::RotorModel model(hsh_rotor_spec());
  rotor::Workspace ws(model);
  const rotor::ResponseOptions ro;
  WindTunnelTrimSpec w = hsh_wind_tunnel(model, MomentTarget::kZeroFlapping);
  w.thrust_value = 0.3;
  long cost = 0;
  const TrimResult h = trim_with(model, ws, ro, w, "harmonic-balance", &cost, 15);
  EXPECT_FALSE(h.converged);
  EXPECT_TRUE(std::isfinite(h.controls.theta0_rad) && std::abs(h.controls.theta0_rad) < 1.0);
  EXPECT_TRUE(std::isfinite(h.controls.theta1c_rad) && std::isfinite(h.controls.theta1s_rad));
  for (const NamedResidual& r : h.residuals) EXPECT_TRUE(std::isfinite(r.value)) << r.name;
  EXPECT_LT(h.rotor.CT / model.solidity(), 0.25);
  EXPECT_GT(h.rotor.CT, 0.0);  // the rotor was solved at the reported controls
  EXPECT_NE(h.message.find("did not converge"), std::string::npos) << h.message;
  const TrimResult a = trim_with(model, ws, ro, w, "auto", &cost, 15);
  EXPECT_FALSE(a.converged);
  EXPECT_EQ(a.method, "newton-broyden");
  EXPECT_NE(a.message.find("harmonic-balance did not converge"), std::string::npos) << a.message;
  EXPECT_NE(a.message.find("CT_over_sigma"), std::string::npos) << a.message;
}

}  // namespace
}  // namespace rotordyn::trim
