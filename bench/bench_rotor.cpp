// One rotor evaluation (periodic flap response + uniform inflow + mean hub loads) for 4 rigid
// flapping blades, 24 radial × 36 azimuth stations: hover and μ = 0.3, linear airfoil and the
// NACA 0012 C81 table (data/airfoils/naca0012.c81). "Warm" is how trim calls it (workspace
// reused, controls changing slightly between calls); "Cold" starts from the closed form.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "rotordyn/airfoil/c81.hpp"
#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/airfoil/table_airfoil.hpp"
#include "rotordyn/rotor/blade_element.hpp"
#include "rotordyn/rotor/rotor.hpp"

namespace {
using namespace rotordyn;

rotor::RotorSpec spec(bool table) {
  rotor::RotorSpec s;
  s.num_blades = 4;
  s.radius_m = 5.5;
  s.rotor_speed_rad_s = 200.0 / 5.5;
  s.chord_root_m = 0.1 * std::numbers::pi * 5.5 / 4.0;
  s.hinge_offset_m = 0.2;
  s.linear_twist_rad = -8.0 * std::numbers::pi / 180.0;
  s.mass_input = rotor::MassInput::kLockNumber;
  s.lock_number = 8.0;
  if (table) {
    s.airfoils = airfoil::SpanwiseAirfoils(std::make_shared<airfoil::TableAirfoil>(
        airfoil::read_c81_file(std::string(ROTORDYN_SOURCE_DIR) + "/data/airfoils/naca0012.c81")));
  } else {
    airfoil::LinearAirfoilParams p;
    p.cd0 = 0.0079;
    s.airfoils = airfoil::SpanwiseAirfoils(std::make_shared<airfoil::LinearAirfoil>(p));
  }
  s.aero.radial_stations = 24;
  s.aero.azimuth_steps = 36;
  s.inflow_model = rotor::InflowModel::kUniformMomentum;
  return s;
}

void run(benchmark::State& state, bool table, double mu, bool warm) {
  const rotor::RotorModel m(spec(table));
  rotor::Workspace ws(m);
  rotor::OperatingPoint op;
  op.airspeed_m_s = mu * m.tip_speed_m_s();
  op.alpha_shaft_rad = mu > 0 ? 0.05 : 0.0;
  rotor::Controls c{0.14, 0.02, -0.05 * mu / 0.3};
  rotor::ResponseOptions o;
  o.warm_start = warm;
  o.tolerance = 1e-9;
  o.inflow_tolerance = 1e-9;
  benchmark::DoNotOptimize(rotor::evaluate(m, op, c, o, ws));
  int k = 0;
  bool ok = true;
  for (auto _ : state) {
    rotor::Controls ck = c;
    ck.theta0_rad += 1e-4 * ((k++ % 2) ? 1.0 : -1.0);  // trim-like small changes
    const rotor::RotorEvaluation e = rotor::evaluate(m, op, ck, o, ws);
    ok = ok && e.converged;
    benchmark::DoNotOptimize(e);
  }
  state.counters["converged"] = ok ? 1.0 : 0.0;
}

// A trim-like call sequence that never repeats a point: a base point, three forward-difference
// perturbations of 1e-7 rad (one per control, as the trim's Jacobian), then a Newton-like step
// of 1e-3 … 1e-7 rad to the next base point; five base points, then the cycle starts again.
// Reported per evaluation.
void trim_like(benchmark::State& state, bool table, double mu) {
  const rotor::RotorModel m(spec(table));
  rotor::Workspace ws(m);
  rotor::OperatingPoint op;
  op.airspeed_m_s = mu * m.tip_speed_m_s();
  op.alpha_shaft_rad = mu > 0 ? 0.05 : 0.0;
  const rotor::Controls c0{0.14, 0.02, -0.05 * mu / 0.3};
  std::vector<rotor::Controls> seq;
  rotor::Controls c = c0;
  double d = 1e-3;
  for (int k = 0; k < 5; ++k) {
    seq.push_back(c);
    for (int q = 0; q < 3; ++q) {
      rotor::Controls cp = c;
      (q == 0 ? cp.theta0_rad : q == 1 ? cp.theta1c_rad : cp.theta1s_rad) += 1e-7;
      seq.push_back(cp);
    }
    c.theta0_rad += d;
    c.theta1c_rad += 0.5 * d;
    c.theta1s_rad -= 0.8 * d;
    d *= 0.1;
  }
  rotor::ResponseOptions o;
  o.tolerance = 1e-9;
  benchmark::DoNotOptimize(rotor::evaluate(m, op, c0, o, ws));
  std::size_t k = 1;
  bool ok = true;
  for (auto _ : state) {
    const rotor::RotorEvaluation e = rotor::evaluate(m, op, seq[k++ % seq.size()], o, ws);
    ok = ok && e.converged;
    benchmark::DoNotOptimize(e);
  }
  state.counters["converged"] = ok ? 1.0 : 0.0;
}

// The lower bound: one blade-element sweep over 24 × 36 stations.
void sweep(benchmark::State& state, bool table) {
  const rotor::RotorModel m(spec(table));
  rotor::detail::AeroContext ctx;
  ctx.mu = 0.3;
  ctx.lambda_i0 = 0.03;
  ctx.controls = {0.14, 0.02, -0.05};
  rotor::detail::BladeMotion q;
  q.beta = 0.05;
  for (auto _ : state) {
    double sum = 0.0;
    for (int j = 0; j < 36; ++j)
      sum += rotor::detail::azimuth_aero(m, ctx, 2.0 * std::numbers::pi * j / 36, q).fn_N;
    benchmark::DoNotOptimize(sum);
  }
}

BENCHMARK_CAPTURE(run, hover_linear_warm, false, 0.0, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run, mu03_linear_warm, false, 0.3, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run, hover_table_warm, true, 0.0, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run, mu03_table_warm, true, 0.3, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run, mu03_table_cold, true, 0.3, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(trim_like, mu03_table, true, 0.3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(trim_like, hover_table, true, 0.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(sweep, linear, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(sweep, table, true)->Unit(benchmark::kMicrosecond);

}  // namespace
