// Trim speed with the real rotor model (issue 3, "Speed"; docs/theory/trim.md, "Validation with
// the rotor model"): wind-tunnel trim of 4 rigid flapping blades with the C81 NACA 0012 table,
// uniform inflow, 24 × 36 stations (target ≤ 1 ms); free-flight trim (target ≤ 3 ms); and one
// rotor evaluation in the same conditions, so that the cost per trim can be read as
// (evaluations per trim) × (cost of one evaluation). Each trim starts cold (Workspace reset,
// fixed initial guess), as a single `rotordyn run` does.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "rotordyn/airfoil/c81.hpp"
#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/airfoil/table_airfoil.hpp"
#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/trim/trim.hpp"

namespace {

using namespace rotordyn;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;  // degrees → radians
constexpr double kRho = 1.225;
constexpr double kKnot = 1852.0 / 3600.0;

// Counts section evaluations (not used in the timed loops): the number of airload sweeps of
// Nr × Nψ sections a rotor evaluation or a trim needs is calls / (Nr Nψ).
class CountingAirfoil final : public airfoil::Airfoil {
 public:
  explicit CountingAirfoil(airfoil::AirfoilPtr inner) : inner_(std::move(inner)) {}
  airfoil::Coefficients evaluate(double alpha_rad, double mach) const override {
    ++calls_;
    return inner_->evaluate(alpha_rad, mach);
  }
  double lift_slope_per_rad(double mach) const override { return inner_->lift_slope_per_rad(mach); }
  std::string name() const override { return inner_->name(); }
  long calls() const { return calls_; }

 private:
  airfoil::AirfoilPtr inner_;
  mutable long calls_ = 0;
};

// The generic articulated rotor of examples/generic/articulated.yaml: 4 blades, R = 7.5 m,
// Ω = 27 rad/s, root cut-out 0.15R, chord 0.53 m, −10° twist, NACA 0012 C81 table, e = 0.30 m,
// 9 kg/m, flap DOF, uniform momentum inflow, lift fade 0.97R → R, 24 × 36 stations.
rotor::RotorSpec articulated_spec() {
  rotor::RotorSpec s;
  s.num_blades = 4;
  s.radius_m = 7.5;
  s.rotor_speed_rad_s = 27.0;
  s.root_cutout_m = 0.15 * 7.5;
  s.chord_root_m = 0.53;
  s.linear_twist_rad = -10.0 * kDeg;
  s.airfoils = airfoil::SpanwiseAirfoils(
      std::make_shared<airfoil::TableAirfoil>(airfoil::read_airfoil_table_file(
          std::string(ROTORDYN_SOURCE_DIR) + "/data/airfoils/naca0012.c81")));
  s.hinge_offset_m = 0.30;
  s.mass_input = rotor::MassInput::kMassPerLength;
  s.mass_per_length_kg_m = 9.0;
  s.blade_model = rotor::BladeModel::kRigidFlap;
  s.inflow_model = rotor::InflowModel::kUniformMomentum;
  s.aero.radial_stations = 24;
  s.aero.azimuth_steps = 36;
  s.aero.tip_loss = rotor::TipLoss::kLiftFade;
  return s;
}

// Seed 004 Table 1 baseline as examples/seed004/baseline.yaml (R = 5 m, ΩR = 200 m/s).
rotor::RotorSpec seed004_spec() {
  rotor::RotorSpec s;
  s.num_blades = 4;
  s.radius_m = 5.0;
  s.rotor_speed_rad_s = 40.0;
  s.chord_root_m = 0.1 * kPi * 5.0 / 4.0;
  airfoil::LinearAirfoilParams p;
  p.lift_slope_per_rad = 2.0 * kPi;
  p.cd0 = 0.0079;
  s.airfoils = airfoil::SpanwiseAirfoils(std::make_shared<airfoil::LinearAirfoil>(p));
  s.mass_input = rotor::MassInput::kLockNumber;
  s.lock_number = 12.0;
  s.lock_density_kg_m3 = kRho;
  s.flap_frequency_per_rev = 1.1;
  s.aero.linear_lift = true;
  return s;
}

// Wind-tunnel trim of the articulated rotor at 100 kt, shaft 3° forward, C_T/σ = 0.09 (about
// its weight of 73.5 kN), zero first-harmonic flapping.
trim::WindTunnelTrimSpec wind_tunnel_spec(const rotor::RotorModel& m) {
  trim::WindTunnelTrimSpec w;
  w.operating_point.airspeed_m_s = 100.0 * kKnot;
  w.operating_point.alpha_shaft_rad = 3.0 * kDeg;
  w.operating_point.density_kg_m3 = kRho;
  w.radius_m = m.radius_m();
  w.tip_speed_m_s = m.tip_speed_m_s();
  w.thrust_target = trim::ThrustTarget::kCTOverSigma;
  w.thrust_value = 0.09;
  w.solidity = m.solidity();
  w.moment_target = trim::MomentTarget::kZeroFlapping;
  w.initial = {8.0 * kDeg, 0.0, 0.0};
  return w;
}

// Free-flight trim of the articulated helicopter of the example (73.5 kN, f = 2 m², hub 1.8 m
// above the c.g., tail rotor 9 m aft and 1.5 m up), 100 kt, with side force (5 × 5).
trim::FreeFlightTrimSpec articulated_free_flight(const rotor::RotorModel& m) {
  trim::FreeFlightTrimSpec f;
  f.helicopter.weight_N = 73500.0;
  f.helicopter.drag_area_m2 = 2.0;
  f.helicopter.hub_height_m = 1.8;
  trim::TailRotor tr;
  tr.arm_m = 9.0;
  tr.height_m = 1.5;
  tr.model = trim::TailRotorModel{1.4, 200.0, 0.15, 2.0 * kPi};
  f.helicopter.tail_rotor = tr;
  f.airspeed_m_s = 100.0 * kKnot;
  f.density_kg_m3 = kRho;
  f.radius_m = m.radius_m();
  f.tip_speed_m_s = m.tip_speed_m_s();
  f.lateral = true;
  f.initial = {8.0 * kDeg, 0.0, 0.0};
  return f;
}

// Seed 004 vehicle (C_W = 0.0032, f = 0.037R², h = 0.426R), μ = 0.3, 4 × 4 (no side force).
trim::FreeFlightTrimSpec seed004_free_flight(const rotor::RotorModel& m) {
  trim::FreeFlightTrimSpec f;
  const double R = m.radius_m(), tip = m.tip_speed_m_s();
  f.helicopter.weight_N = 0.0032 * kRho * kPi * R * R * tip * tip;
  f.helicopter.drag_area_m2 = 0.037 * R * R;
  f.helicopter.hub_height_m = 0.426 * R;
  f.airspeed_m_s = 0.3 * tip;
  f.density_kg_m3 = kRho;
  f.radius_m = R;
  f.tip_speed_m_s = tip;
  f.lateral = false;
  f.initial = {0.09, 0.0, 0.0};
  return f;
}

void report(benchmark::State& state, const trim::TrimResult& t) {
  state.counters["evaluations"] = t.evaluations;
  state.counters["iterations"] = t.iterations;
  state.counters["converged"] = t.converged ? 1.0 : 0.0;
}

// Airload sweeps (Nr × Nψ section evaluations) that `run` needs with the articulated rotor,
// counted once outside the timed loop.
template <class Run>
double airload_sweeps(Run run) {
  rotor::RotorSpec spec = articulated_spec();
  auto counter = std::make_shared<CountingAirfoil>(spec.airfoils.stations().front().airfoil);
  spec.airfoils = airfoil::SpanwiseAirfoils(counter);
  const rotor::RotorModel model(spec);
  rotor::Workspace ws(model);
  run(model, ws);
  return static_cast<double>(counter->calls()) / (model.radial_stations() * model.azimuth_steps());
}

// The trim options the program uses (src/rotordyn/app/analysis.cpp): the first-harmonic
// approximation of the rotor gives the starting controls and the initial Jacobian.
trim::TrimOptions program_options(const rotor::RotorModel& model, double density_kg_m3,
                                  double speed_of_sound_m_s) {
  trim::TrimOptions o;
  o.approximation = trim::first_harmonic_approximation(model, density_kg_m3, speed_of_sound_m_s);
  return o;
}

void BM_WindTunnelTrim_C81_4Blades_24x36(benchmark::State& state) {
  const rotor::RotorModel model(articulated_spec());
  rotor::Workspace ws(model);
  const rotor::ResponseOptions ro;
  const trim::RotorEvaluator eval = [&](const rotor::OperatingPoint& op, const rotor::Controls& c) {
    return rotor::evaluate(model, op, c, ro, ws);
  };
  const trim::WindTunnelTrimSpec spec = wind_tunnel_spec(model);
  trim::TrimResult t;
  for (auto _ : state) {
    ws.reset();
    t = trim::trim_wind_tunnel(eval, spec,
                               program_options(model, spec.operating_point.density_kg_m3,
                                               spec.operating_point.speed_of_sound_m_s));
    benchmark::DoNotOptimize(t.controls);
  }
  report(state, t);
  state.counters["airload_sweeps"] =
      airload_sweeps([&](const rotor::RotorModel& m, rotor::Workspace& w) {
        trim::trim_wind_tunnel(
            [&](const rotor::OperatingPoint& op, const rotor::Controls& c) {
              return rotor::evaluate(m, op, c, ro, w);
            },
            wind_tunnel_spec(m),
            program_options(m, wind_tunnel_spec(m).operating_point.density_kg_m3,
                            wind_tunnel_spec(m).operating_point.speed_of_sound_m_s));
      });
}
BENCHMARK(BM_WindTunnelTrim_C81_4Blades_24x36)->Unit(benchmark::kMillisecond);

// The same wind-tunnel trim by the simultaneous harmonic-balance method (controls, inflow and
// blade harmonics in one Newton iteration; docs/theory/trim.md), as `trim.method:
// harmonic-balance` runs it. Issue 5 target: ≤ 0.5 ms.
void BM_WindTunnelTrim_HarmonicBalance_C81_4Blades_24x36(benchmark::State& state) {
  const rotor::RotorModel model(articulated_spec());
  rotor::Workspace ws(model);
  const rotor::ResponseOptions ro;
  const trim::RotorEvaluator eval = [&](const rotor::OperatingPoint& op, const rotor::Controls& c) {
    return rotor::evaluate(model, op, c, ro, ws);
  };
  const trim::CoupledTrimSolver coupled = [&](const rotor::OperatingPoint& op,
                                              const rotor::Controls& c0,
                                              const rotor::CoupledTrimTargets& targets) {
    return rotor::solve_coupled_trim(model, op, c0, targets, ro, ws);
  };
  const trim::WindTunnelTrimSpec spec = wind_tunnel_spec(model);
  trim::TrimOptions options = program_options(model, spec.operating_point.density_kg_m3,
                                              spec.operating_point.speed_of_sound_m_s);
  options.method = "harmonic-balance";
  trim::TrimResult t;
  long evaluations = 0;
  for (auto _ : state) {
    ws.reset();
    const long before = ws.azimuth_evaluations();
    t = trim::trim_wind_tunnel(eval, spec, options, coupled);
    evaluations = ws.azimuth_evaluations() - before;
    benchmark::DoNotOptimize(t.controls);
  }
  report(state, t);
  state.counters["airload_sweeps"] = static_cast<double>(evaluations) / model.azimuth_steps();
}
BENCHMARK(BM_WindTunnelTrim_HarmonicBalance_C81_4Blades_24x36)->Unit(benchmark::kMillisecond);

void BM_FreeFlightTrim_C81_Articulated_24x36(benchmark::State& state) {
  const rotor::RotorModel model(articulated_spec());
  rotor::Workspace ws(model);
  const rotor::ResponseOptions ro;
  const trim::RotorEvaluator eval = [&](const rotor::OperatingPoint& op, const rotor::Controls& c) {
    return rotor::evaluate(model, op, c, ro, ws);
  };
  const trim::FreeFlightTrimSpec spec = articulated_free_flight(model);
  trim::TrimResult t;
  for (auto _ : state) {
    ws.reset();
    t = trim::trim_free_flight(eval, spec,
                               program_options(model, spec.density_kg_m3, spec.speed_of_sound_m_s));
    benchmark::DoNotOptimize(t.controls);
  }
  report(state, t);
  state.counters["airload_sweeps"] =
      airload_sweeps([&](const rotor::RotorModel& m, rotor::Workspace& w) {
        trim::trim_free_flight(
            [&](const rotor::OperatingPoint& op, const rotor::Controls& c) {
              return rotor::evaluate(m, op, c, ro, w);
            },
            articulated_free_flight(m),
            program_options(m, articulated_free_flight(m).density_kg_m3,
                            articulated_free_flight(m).speed_of_sound_m_s));
      });
}
BENCHMARK(BM_FreeFlightTrim_C81_Articulated_24x36)->Unit(benchmark::kMillisecond);

void BM_FreeFlightTrim_Seed004_Mu03_24x36(benchmark::State& state) {
  const rotor::RotorModel model(seed004_spec());
  rotor::Workspace ws(model);
  const rotor::ResponseOptions ro;
  const trim::RotorEvaluator eval = [&](const rotor::OperatingPoint& op, const rotor::Controls& c) {
    return rotor::evaluate(model, op, c, ro, ws);
  };
  const trim::FreeFlightTrimSpec spec = seed004_free_flight(model);
  trim::TrimResult t;
  for (auto _ : state) {
    ws.reset();
    t = trim::trim_free_flight(eval, spec,
                               program_options(model, spec.density_kg_m3, spec.speed_of_sound_m_s));
    benchmark::DoNotOptimize(t.controls);
  }
  report(state, t);
}
BENCHMARK(BM_FreeFlightTrim_Seed004_Mu03_24x36)->Unit(benchmark::kMillisecond);

// One rotor evaluation of the wind-tunnel case at its trimmed controls. Arg 0: cold (Workspace
// reset, start from the first-harmonic closed form) — the first evaluation of a trim. Arg 1:
// warm, alternating between the trimmed controls and a 1e-6 rad collective step — a
// finite-difference or Broyden evaluation inside a trim.
void BM_RotorEvaluation_C81_4Blades_24x36(benchmark::State& state) {
  const rotor::RotorModel model(articulated_spec());
  rotor::Workspace ws(model);
  const rotor::ResponseOptions ro;
  const trim::RotorEvaluator eval = [&](const rotor::OperatingPoint& op, const rotor::Controls& c) {
    return rotor::evaluate(model, op, c, ro, ws);
  };
  const trim::WindTunnelTrimSpec spec = wind_tunnel_spec(model);
  const trim::TrimResult t = trim::trim_wind_tunnel(eval, spec);
  const bool cold = state.range(0) == 0;
  rotor::Controls c = t.controls;
  int k = 0;
  for (auto _ : state) {
    if (cold) ws.reset();
    c.theta0_rad = t.controls.theta0_rad + ((k++ & 1) != 0 ? 1e-6 : 0.0);
    rotor::RotorEvaluation e = rotor::evaluate(model, spec.operating_point, c, ro, ws);
    benchmark::DoNotOptimize(e);
  }
  state.counters["trim_converged"] = t.converged ? 1.0 : 0.0;
  // Airload sweeps and harmonic-balance Newton iterations of one evaluation in the same mode
  // (warm: after an evaluation at the trimmed controls; the sweeps of that one are subtracted).
  rotor::Controls c2 = t.controls;
  c2.theta0_rad += 1e-6;
  const auto one = [&](const rotor::RotorModel& m, rotor::Workspace& w) {
    if (!cold) rotor::evaluate(m, spec.operating_point, t.controls, ro, w);
    rotor::evaluate(m, spec.operating_point, c2, ro, w);
  };
  const auto first = [&](const rotor::RotorModel& m, rotor::Workspace& w) {
    if (!cold) rotor::evaluate(m, spec.operating_point, t.controls, ro, w);
  };
  state.counters["airload_sweeps"] = airload_sweeps(one) - airload_sweeps(first);
  ws.reset();
  if (!cold) rotor::evaluate(model, spec.operating_point, t.controls, ro, ws);
  const rotor::RotorResponse r = rotor::solve_response(model, spec.operating_point, c2, ro, ws);
  state.counters["hb_newton_iterations"] = r.newton_iterations;
}
BENCHMARK(BM_RotorEvaluation_C81_4Blades_24x36)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("warm")
    ->Unit(benchmark::kMicrosecond);

}  // namespace
