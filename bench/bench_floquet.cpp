// Floquet analysis speed (issue 5, "Speed"): a 6-state rigid flap–lag–torsion blade by Hsu's
// method with 52 steps (seed 004), target ≤ 50 µs; the monodromy of a 20-state periodic system
// by accurate integration, target ≤ 5 ms.
#include <benchmark/benchmark.h>

#include <cmath>

#include <Eigen/Dense>

#include "rotordyn/periodic/floquet.hpp"

namespace {

using rotordyn::periodic::CoefficientMatrixFunction;

// The 6-state test blade of tests/periodic/test_floquet.cpp (γ = 6, μ = 0.3, ν_β = 1.1,
// ν_ζ = 0.7, ν_φ = 3.5): M q'' + C(ψ) q' + K(ψ) q = 0, state {q', q}.
CoefficientMatrixFunction flap_lag_torsion() {
  return [](double psi, Eigen::Ref<Eigen::MatrixXd> a) {
    const double g = 6.0, mu = 0.3, s = std::sin(psi), c = std::cos(psi);
    Eigen::Matrix3d M, C, K;
    M << 1.0, 0.0, 0.02, 0.0, 1.0, 0.0, 0.02, 0.0, 0.1;
    C << g / 8 * (1 + 4.0 / 3 * mu * s), -0.12, 0.0, 0.12 + 0.05 * mu * c, 0.25 + 0.1 * mu * s, 0.0,
        0.0, 0.0, 0.08;
    K << 1.21 + g / 8 * (4.0 / 3 * mu * c + mu * mu * std::sin(2 * psi)), 0.0,
        -g / 8 * (1 + 8.0 / 3 * mu * s + 2 * mu * mu * s * s), 0.05 * mu * s, 0.49, 0.1 * mu * c,
        0.01 * mu * c, 0.0, 0.1 * 12.25;
    const Eigen::Matrix3d Mi = M.inverse();
    a.topLeftCorner(3, 3) = -Mi * C;
    a.topRightCorner(3, 3) = -Mi * K;
    a.bottomLeftCorner(3, 3).setIdentity();
  };
}

void BM_FloquetHsu6StateBlade(benchmark::State& state) {
  const auto A = flap_lag_torsion();
  rotordyn::periodic::FloquetOptions o;
  o.method = rotordyn::periodic::FloquetMethod::kHsu;  // 52 steps, 4th-order series
  for (auto _ : state) {
    auto r = rotordyn::periodic::floquet_stability(6, A, o);
    benchmark::DoNotOptimize(r.max_decay_rate);
  }
}
BENCHMARK(BM_FloquetHsu6StateBlade)->Unit(benchmark::kMicrosecond);

// 20 states: a chain of 10 oscillators with frequencies 0.6 … 4.2 /rev, 2 % … 10 % damping,
// nearest-neighbour coupling and 1/rev and 2/rev periodic stiffness and damping terms.
CoefficientMatrixFunction twenty_states() {
  const int q = 10;
  Eigen::MatrixXd K0 = Eigen::MatrixXd::Zero(q, q), C0 = Eigen::MatrixXd::Zero(q, q);
  Eigen::MatrixXd K1 = Eigen::MatrixXd::Zero(q, q), K2 = Eigen::MatrixXd::Zero(q, q);
  Eigen::MatrixXd C1 = Eigen::MatrixXd::Zero(q, q);
  for (int i = 0; i < q; ++i) {
    const double w = 0.6 + 0.4 * i;
    K0(i, i) = w * w;
    C0(i, i) = 2.0 * (0.02 + 0.008 * i) * w;
    K1(i, i) = 0.3 * w;
    K2(i, i) = 0.1 * w;
    C1(i, i) = 0.05;
    if (i + 1 < q) {
      K0(i, i + 1) = K0(i + 1, i) = 0.1;
      K1(i, i + 1) = 0.05;
      K1(i + 1, i) = -0.05;
    }
  }
  return [=](double psi, Eigen::Ref<Eigen::MatrixXd> a) {
    const double c = std::cos(psi), s = std::sin(psi), c2 = std::cos(2 * psi);
    a.topRightCorner(q, q).setIdentity();
    a.bottomLeftCorner(q, q) = -(K0 + c * K1 + c2 * K2);
    a.bottomRightCorner(q, q) = -(C0 + s * C1);
  };
}

void BM_Monodromy20StatesIntegrated(benchmark::State& state) {
  const auto A = twenty_states();
  rotordyn::periodic::VariationalOptions o;  // tolerance 1e-10
  int steps = 0;
  for (auto _ : state) {
    auto tm = rotordyn::periodic::transition_matrix_integrated(20, A, o);
    steps = tm.steps;
    benchmark::DoNotOptimize(tm.monodromy.data());
  }
  state.counters["macro_steps"] = steps;
}
BENCHMARK(BM_Monodromy20StatesIntegrated)->Unit(benchmark::kMillisecond);

void BM_FloquetStability20StatesIntegrated(benchmark::State& state) {
  const auto A = twenty_states();
  rotordyn::periodic::FloquetOptions o;
  for (auto _ : state) {
    auto r = rotordyn::periodic::floquet_stability(20, A, o);
    benchmark::DoNotOptimize(r.max_decay_rate);
  }
}
BENCHMARK(BM_FloquetStability20StatesIntegrated)->Unit(benchmark::kMillisecond);

}  // namespace
