// C81 table lookup (TableAirfoil::evaluate) on the MBDyn NACA 0012 table
// (../shared/data/airfoils/naca0012-mbdyn.c81: CL, CD and CM on three different grids) and on
// the shipped table data/airfoils/naca0012.c81 (one grid shared by the three blocks), with
// random α in [-400°, 400°] and Mach in [0, 1]; and SpanwiseAirfoils::evaluate for one station.
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rotordyn/airfoil/airfoil.hpp"
#include "rotordyn/airfoil/c81.hpp"
#include "rotordyn/airfoil/table_airfoil.hpp"

namespace {
using namespace rotordyn::airfoil;

const std::string kMbdyn =
    std::string(ROTORDYN_SOURCE_DIR) + "/../shared/data/airfoils/naca0012-mbdyn.c81";
const std::string kShipped = std::string(ROTORDYN_SOURCE_DIR) + "/data/airfoils/naca0012.c81";

struct Inputs {
  std::vector<double> alpha_rad, mach;
};

Inputs random_inputs(std::size_t n) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> alpha(deg_to_rad(-400.0), deg_to_rad(400.0));
  std::uniform_real_distribution<double> mach(0.0, 1.0);
  Inputs in;
  for (std::size_t k = 0; k < n; ++k) {
    in.alpha_rad.push_back(alpha(rng));
    in.mach.push_back(mach(rng));
  }
  return in;
}

void run_table(benchmark::State& state, const std::string& path) {
  const TableAirfoil foil(read_c81_file(path));
  const Inputs in = random_inputs(4096);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(foil.evaluate(in.alpha_rad[k], in.mach[k]));
    k = (k + 1) & 4095;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_TableAirfoilMbdyn(benchmark::State& state) {
  run_table(state, kMbdyn);
}
BENCHMARK(BM_TableAirfoilMbdyn);

void BM_TableAirfoilShipped(benchmark::State& state) {
  run_table(state, kShipped);
}
BENCHMARK(BM_TableAirfoilShipped);

// Small-α inputs (|α| < 15°, attached flow), the common case of a rotor sweep.
void BM_TableAirfoilMbdynAttached(benchmark::State& state) {
  const TableAirfoil foil(read_c81_file(kMbdyn));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> alpha(deg_to_rad(-15.0), deg_to_rad(15.0));
  std::uniform_real_distribution<double> mach(0.2, 0.8);
  std::vector<double> a(4096), m(4096);
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = alpha(rng), m[k] = mach(rng);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(foil.evaluate(a[k], m[k]));
    k = (k + 1) & 4095;
  }
}
BENCHMARK(BM_TableAirfoilMbdynAttached);

void BM_SpanwiseSingleMbdyn(benchmark::State& state) {
  const SpanwiseAirfoils foils(std::make_shared<TableAirfoil>(read_c81_file(kMbdyn)));
  const Inputs in = random_inputs(4096);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(foils.evaluate(0.75, in.alpha_rad[k], in.mach[k]));
    k = (k + 1) & 4095;
  }
}
BENCHMARK(BM_SpanwiseSingleMbdyn);

}  // namespace
