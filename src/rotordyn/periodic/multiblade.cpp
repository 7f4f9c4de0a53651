// Multiblade (Coleman) coordinates (docs/theory/floquet.md, "Multiblade coordinates";
// Johnson, Helicopter Theory, 1980, ch. 8).
#include "rotordyn/periodic/multiblade.hpp"

#include <cmath>
#include <numbers>

#include "rotordyn/core/error.hpp"

namespace rotordyn::periodic {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

MultibladeTransform::MultibladeTransform(int blades, int states_per_blade)
    : blades_(blades), q_(states_per_blade) {
  if (blades < 1 || states_per_blade < 1)
    throw InputError({}, "multiblade transform needs blades >= 1 and states_per_blade >= 1, got " +
                             std::to_string(blades) + " and " + std::to_string(states_per_blade));
}

// Column c (multiblade coordinate) of blade row k: the factor t_kc(ψ) of x⁽ᵏ⁾ = Σ_c t_kc x_c.
Eigen::MatrixXd MultibladeTransform::to_individual(double psi_rad) const {
  const int N = blades_, L = cyclic_harmonics();
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(N * q_, N * q_);
  const auto I = Eigen::MatrixXd::Identity(q_, q_);
  for (int k = 0; k < N; ++k) {
    const double psik = psi_rad + kTwoPi * k / N;
    t.block(k * q_, 0, q_, q_) = I;
    for (int n = 1; n <= L; ++n) {
      t.block(k * q_, (2 * n - 1) * q_, q_, q_) = std::cos(n * psik) * I;
      t.block(k * q_, 2 * n * q_, q_, q_) = std::sin(n * psik) * I;
    }
    if (has_differential()) t.block(k * q_, (N - 1) * q_, q_, q_) = (k % 2 == 0 ? 1.0 : -1.0) * I;
  }
  return t;
}

Eigen::MatrixXd MultibladeTransform::to_individual_derivative(double psi_rad) const {
  const int N = blades_, L = cyclic_harmonics();
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(N * q_, N * q_);
  const auto I = Eigen::MatrixXd::Identity(q_, q_);
  for (int k = 0; k < N; ++k) {
    const double psik = psi_rad + kTwoPi * k / N;
    for (int n = 1; n <= L; ++n) {
      t.block(k * q_, (2 * n - 1) * q_, q_, q_) = -n * std::sin(n * psik) * I;
      t.block(k * q_, 2 * n * q_, q_, q_) = n * std::cos(n * psik) * I;
    }
  }
  return t;
}

Eigen::MatrixXd MultibladeTransform::to_multiblade(double psi_rad) const {
  const int N = blades_, L = cyclic_harmonics();
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(N * q_, N * q_);
  const auto I = Eigen::MatrixXd::Identity(q_, q_);
  for (int k = 0; k < N; ++k) {
    const double psik = psi_rad + kTwoPi * k / N;
    t.block(0, k * q_, q_, q_) = I / N;
    for (int n = 1; n <= L; ++n) {
      t.block((2 * n - 1) * q_, k * q_, q_, q_) = (2.0 / N) * std::cos(n * psik) * I;
      t.block(2 * n * q_, k * q_, q_, q_) = (2.0 / N) * std::sin(n * psik) * I;
    }
    if (has_differential())
      t.block((N - 1) * q_, k * q_, q_, q_) = ((k % 2 == 0 ? 1.0 : -1.0) / N) * I;
  }
  return t;
}

Eigen::MatrixXd MultibladeTransform::fixed_frame_matrix(const Eigen::MatrixXd& a_individual,
                                                        double psi_rad) const {
  if (a_individual.rows() != dimension() || a_individual.cols() != dimension())
    throw InputError({}, "multiblade transform: A_individual must be " +
                             std::to_string(dimension()) + " x " + std::to_string(dimension()));
  // x_ind = T x_mb ⇒ T x_mb' + T' x_mb = A T x_mb ⇒ x_mb' = T⁻¹(A T − T') x_mb.
  return to_multiblade(psi_rad) *
         (a_individual * to_individual(psi_rad) - to_individual_derivative(psi_rad));
}

Eigen::MatrixXd MultibladeTransform::fixed_frame_from_blade(const Eigen::MatrixXd& a_blade) const {
  if (a_blade.rows() != q_ || a_blade.cols() != q_)
    throw InputError({}, "multiblade transform: A_blade must be " + std::to_string(q_) + " x " +
                             std::to_string(q_));
  const int N = blades_;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(N * q_, N * q_);
  const auto I = Eigen::MatrixXd::Identity(q_, q_);
  for (int c = 0; c < N; ++c) a.block(c * q_, c * q_, q_, q_) = a_blade;
  for (int n = 1; n <= cyclic_harmonics(); ++n) {
    // x_nc' = A x_nc − n x_ns, x_ns' = A x_ns + n x_nc (cos/sin balance of x⁽ᵏ⁾' = A x⁽ᵏ⁾).
    a.block((2 * n - 1) * q_, 2 * n * q_, q_, q_) = -n * I;
    a.block(2 * n * q_, (2 * n - 1) * q_, q_, q_) = n * I;
  }
  return a;
}

Eigen::MatrixXd MultibladeTransform::averaged_fixed_frame_matrix(
    const std::vector<Eigen::MatrixXd>& a_individual_samples) const {
  const int M = static_cast<int>(a_individual_samples.size());
  if (M < 1) throw InputError({}, "multiblade averaging needs at least one sample of A_individual");
  Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(dimension(), dimension());
  for (int j = 0; j < M; ++j)
    mean += fixed_frame_matrix(a_individual_samples[static_cast<std::size_t>(j)], kTwoPi * j / M);
  return mean / M;
}

std::vector<std::string> MultibladeTransform::coordinate_names() const {
  std::vector<std::string> names{"0"};
  for (int n = 1; n <= cyclic_harmonics(); ++n) {
    names.push_back(std::to_string(n) + "c");
    names.push_back(std::to_string(n) + "s");
  }
  if (has_differential()) names.push_back("N/2");
  return names;
}

std::vector<std::string> MultibladeTransform::state_labels(
    const std::vector<std::string>& per_blade_labels) const {
  if (static_cast<int>(per_blade_labels.size()) != q_)
    throw InputError({}, "multiblade labels: expected " + std::to_string(q_) +
                             " per-blade labels, got " + std::to_string(per_blade_labels.size()));
  std::vector<std::string> out;
  for (const auto& c : coordinate_names())
    for (const auto& l : per_blade_labels) out.push_back(c + ":" + l);
  return out;
}

}  // namespace rotordyn::periodic
