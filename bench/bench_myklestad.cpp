// Myklestad transfer matrices (src/rotordyn/blade/myklestad.hpp): first five natural modes of
// the seed 001 sample blade (hsh: R = 28 ft, e = 12.625 in, 222 rpm, 0.5 lb/in, EI from 2.5 and
// 27 in⁴ aluminium, −4° twist, articulated) lumped into 20 and 50 segments, the lumping from the
// finite-element blade included; and one complex forced response at 5/rev on 50 segments.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "rotordyn/blade/myklestad.hpp"

namespace {
using namespace rotordyn::blade;

constexpr double kIn = 0.0254, kLbf = 4.4482216152605, kLbm = 0.45359237;
constexpr double kRadius = 336 * kIn, kHinge = 12.625 * kIn;
const double kOmega = 222.0 * 2 * std::numbers::pi / 60;

BeamBlade seed_blade() {
  const int ne = 10;
  BeamBlade b;
  b.root_radius_m = kHinge;
  b.root.type = BeamRootType::kArticulated;
  b.root.pitch_spring_Nm_rad = 1e7;
  for (int k = 0; k < ne; ++k) {
    BeamSection s;
    s.length_m = (kRadius - kHinge) / ne;
    s.mass_kg_m = 0.5 * kLbm / kIn;
    s.ei_flap_Nm2 = 10.0e6 * 2.5 * kLbf * kIn * kIn;
    s.ei_lag_Nm2 = 10.0e6 * 27 * kLbf * kIn * kIn;
    s.gj_Nm2 = 1e7;
    s.ea_N = 1e9;
    s.km2_m = 0.1;
    const double r = kHinge + (k + 0.5) * s.length_m;
    s.pitch_rad = -4.0 * std::numbers::pi / 180 * (r / kRadius - 0.75) / (1 - kHinge / kRadius);
    b.elements.push_back(s);
  }
  return b;
}

void BM_MyklestadFiveModes(benchmark::State& state) {
  const BeamBlade blade = seed_blade();
  const int n_segments = static_cast<int>(state.range(0));
  for (auto _ : state) {
    MyklestadModes modes = myklestad_modes(blade, kOmega, n_segments, 5);
    benchmark::DoNotOptimize(modes);
  }
}
BENCHMARK(BM_MyklestadFiveModes)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_MyklestadForcedResponse5PerRev(benchmark::State& state) {
  MyklestadBlade blade = myklestad_blade(seed_blade(), 50);
  blade.root.lag_damper_Nms_rad = 32506.0 * kLbf * kIn;  // seed 001 L337
  MyklestadAirloads loads;
  const Eigen::Index ns = static_cast<Eigen::Index>(blade.stations.size());
  loads.flap_force_N = Eigen::VectorXcd::Constant(ns, {50.0, -20.0});
  loads.lag_force_N = Eigen::VectorXcd::Constant(ns, {5.0, 2.0});
  loads.chord_m = Eigen::VectorXd::Constant(ns, 18.25 * kIn);
  loads.air_density_kg_m3 = 1.225;
  for (auto _ : state) {
    MyklestadForcedResponse r = myklestad_forced_response(blade, kOmega, 5, loads);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_MyklestadForcedResponse5PerRev)->Unit(benchmark::kMicrosecond);

}  // namespace
