// Internal: contents of rotor::Workspace (scratch memory and warm-start cache).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Dense>

#include "rotordyn/periodic/solvers.hpp"
#include "rotordyn/rotor/rotor.hpp"

namespace rotordyn::rotor {

struct Workspace::Impl {
  const RotorModel* model = nullptr;
  // warm start: last converged periodic solution (Fourier series of the state) and inflow
  bool warm_valid = false;
  periodic::FourierSeries warm_series;
  double warm_lambda_i = 0.0;
  periodic::HarmonicBalanceCache hb_cache;
  // Predictor for the warm start (docs/theory/periodic-response.md, "Warm start and
  // predictor"): the last converged point z = (θ0, θ1c, θ1s, α_s, V/ΩR, V_c/ΩR) with its
  // environment, and a secant (Broyden) estimate S ≈ du/dz of the unknowns u = [X; λ_i].
  std::array<double, 6> warm_z{};
  double warm_density = 0.0, warm_sound_speed = 0.0;
  HubMotion warm_hub;
  Eigen::MatrixXd sensitivity;   ///< size(u) × 6; zero rows/columns where nothing is known yet
  int predictions = 0;           ///< counter, for diagnostics
  long azimuth_evaluations = 0;  ///< Workspace::azimuth_evaluations()
};

/// Unknowns u = [coefficients (column-major); λ_i] of a warm solution.
inline Eigen::VectorXd warm_unknowns(const periodic::FourierSeries& s, double lambda_i) {
  Eigen::VectorXd u(s.coefficients.size() + 1);
  u.head(s.coefficients.size()) =
      Eigen::Map<const Eigen::VectorXd>(s.coefficients.data(), s.coefficients.size());
  u(u.size() - 1) = lambda_i;
  return u;
}

}  // namespace rotordyn::rotor
