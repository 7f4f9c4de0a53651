// Multiblade (Coleman) coordinates for N identical blades with q states per blade
// (docs/theory/floquet.md, "Multiblade coordinates"; Johnson, Helicopter Theory, 1980, ch. 8;
// Hohenemser & Yin 1972 for the transform). Generic: no rotor dependency.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace rotordyn::periodic {

/// Blade k (k = 1..N) sits at ψ_k = ψ + 2π(k−1)/N (CONVENTIONS.md). Individual-blade vector:
/// blade-major, x_ind = [x⁽¹⁾; …; x⁽ᴺ⁾], each of size q. Multiblade vector, coordinate-major:
/// x_mb = [x_0; x_1c; x_1s; …; x_Lc; x_Ls; (x_{N/2} if N even)], each of size q, L = ⌊(N−1)/2⌋:
///   x⁽ᵏ⁾ = x_0 + Σ_{n=1..L} (x_nc cos nψ_k + x_ns sin nψ_k) + x_{N/2} (−1)^(k−1),
///   x_0 = (1/N)Σ_k x⁽ᵏ⁾, x_nc = (2/N)Σ_k x⁽ᵏ⁾ cos nψ_k, x_ns = (2/N)Σ_k x⁽ᵏ⁾ sin nψ_k,
///   x_{N/2} = (1/N)Σ_k x⁽ᵏ⁾ (−1)^(k−1).
class MultibladeTransform {
 public:
  /// N ≥ 1 blades, q ≥ 1 states per blade.
  MultibladeTransform(int blades, int states_per_blade);
  int blades() const { return blades_; }
  int states_per_blade() const { return q_; }
  int dimension() const { return blades_ * q_; }
  /// Highest cyclic harmonic L = ⌊(N − 1)/2⌋.
  int cyclic_harmonics() const { return (blades_ - 1) / 2; }
  bool has_differential() const { return blades_ % 2 == 0 && blades_ > 1; }

  /// T(ψ): x_ind = T(ψ) x_mb (Nq × Nq).
  Eigen::MatrixXd to_individual(double psi_rad) const;
  /// dT/dψ.
  Eigen::MatrixXd to_individual_derivative(double psi_rad) const;
  /// T⁻¹(ψ): x_mb = T⁻¹(ψ) x_ind (the sums above, no matrix inversion).
  Eigen::MatrixXd to_multiblade(double psi_rad) const;

  /// The first-order system x_ind' = A_ind(ψ) x_ind in multiblade coordinates:
  /// x_mb' = T⁻¹(A_ind T − T') x_mb (A_ind: Nq × Nq).
  Eigen::MatrixXd fixed_frame_matrix(const Eigen::MatrixXd& a_individual, double psi_rad) const;
  /// Identical, uncoupled blades with constant A_blade (q × q, e.g. hover): the constant
  /// fixed-frame matrix, block-diagonal: A_blade for x_0 and x_{N/2}, and
  /// [[A_blade, −n I], [n I, A_blade]] for (x_nc, x_ns).
  Eigen::MatrixXd fixed_frame_from_blade(const Eigen::MatrixXd& a_blade) const;
  /// Period mean of fixed_frame_matrix (trapezoidal rule on `samples` azimuths): the
  /// constant-coefficient approximation of a periodic multiblade system.
  Eigen::MatrixXd averaged_fixed_frame_matrix(
      const std::vector<Eigen::MatrixXd>& a_individual_samples) const;

  /// Names of the multiblade coordinates: "0", "1c", "1s", …, "N/2".
  std::vector<std::string> coordinate_names() const;
  /// Labels for every multiblade state: "<coordinate>:<per-blade label>", for FloquetOptions.
  std::vector<std::string> state_labels(const std::vector<std::string>& per_blade_labels) const;

 private:
  int blades_, q_;
};

}  // namespace rotordyn::periodic
