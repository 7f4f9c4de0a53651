// Rotating blade modes (issue 4 speed targets): Gazelle SA349/2 modes with 8 elements <= 2 ms,
// a 20-element blade <= 10 ms, a 25-speed fan plot (0-120% Ω) <= 100 ms. Run with
// --benchmark_repetitions=5 --benchmark_report_aggregates_only=true for medians.
#include <benchmark/benchmark.h>

#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/blade/gazelle_sa349.hpp"
#include "rotordyn/blade/modal_analysis.hpp"

namespace {

using namespace rotordyn::blade;

// Seed 002 Gazelle blade, 8 elements (78 DOFs), the first 8 modes with shapes.
void BM_GazelleModes8Elements(benchmark::State& state) {
  const BeamBlade blade = gazelle_sa349_blade();
  for (auto _ : state) benchmark::DoNotOptimize(beam_modes(blade, 1.0, 8));
}
BENCHMARK(BM_GazelleModes8Elements)->Unit(benchmark::kMillisecond);

// The Gazelle blade with every element split in three parts less 4: 20 elements (183 DOFs).
BeamBlade twenty_element_blade() {
  const BeamBlade g = gazelle_sa349_blade();
  BeamBlade b = g;
  b.elements.clear();
  for (std::size_t e = 0; e < g.elements.size(); ++e) {
    const int parts = e < 4 ? 2 : 3;  // 4 × 2 + 4 × 3 = 20
    BeamSection s = g.elements[e];
    s.length_m /= parts;
    for (int k = 0; k < parts; ++k) b.elements.push_back(s);
  }
  return b;
}

void BM_Blade20Elements(benchmark::State& state) {
  const BeamBlade blade = twenty_element_blade();
  for (auto _ : state) benchmark::DoNotOptimize(beam_modes(blade, 1.0, 10));
}
BENCHMARK(BM_Blade20Elements)->Unit(benchmark::kMillisecond);

// Fan plot: 25 speeds 0-120% Ω, 8 modes each, Gazelle 8 elements.
void BM_GazelleFanPlot25Speeds(benchmark::State& state) {
  const BeamBlade blade = gazelle_sa349_blade();
  for (auto _ : state) benchmark::DoNotOptimize(fan_plot(blade, 1.0, 1.2, 25, 8));
}
BENCHMARK(BM_GazelleFanPlot25Speeds)->Unit(benchmark::kMillisecond);

}  // namespace
