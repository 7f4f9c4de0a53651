// Finite elements in time for the periodic response of x' = f(x, ψ) (seed 002 §II.3, after
// Borri 1986 and Peters & Izadpanah 1988; docs/theory/time-finite-element.md): one revolution in
// Nt elements, on each a Lagrange polynomial of order p through p + 1 Gauss–Lobatto nodes,
// continuous across elements and closed by periodicity x(2π) = x(0); the weak form
//   ∫_e w(ψ)ᵀ [x'(ψ) − f(x(ψ), ψ)] dψ = 0   for all w of degree p − 1 on element e
// (continuous-trial / discontinuous-test Galerkin, the first-order reduction of the weak
// Hamilton form; see the theory page for why this and not the equal-space Bubnov form),
// integrated by Gauss–Legendre quadrature and solved by Newton's method with the assembled sparse
// Jacobian (banded with the periodic corner; Eigen SparseLU).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "rotordyn/periodic/periodic_system.hpp"

namespace rotordyn::periodic {

/// Settings of the time finite-element solver.
struct TimeFiniteElementOptions {
  int elements = 8;  ///< Nt ≥ 1 (seed 002: 8)
  int order = 5;     ///< p ≥ 1 polynomial order per element (seed 002: 5, i.e. 6 nodes)
  /// Gauss–Legendre points per element for the weak-form integrals; 0 → p + 1 (exact for the
  /// x' terms and for f polynomial of degree ≤ p + 2 in ψ along the element).
  int quadrature_points = 0;
  /// Newton stops when the max-norm of the residual (the element Legendre moments of x' − f,
  /// scaled as coefficients, i.e. in units of x') ≤ tolerance.
  double tolerance = 1e-11;
  int max_iterations = 30;
  double fd_step = 1e-7;  ///< relative forward-difference step for ∂f/∂x (no analytic Jacobian)
  int samples = 0;        ///< M output azimuths ψ_j = 2πj/M; 0 → 4 Nt p
  int harmonics = 8;      ///< H of the returned FourierSeries
};

/// Result of the time finite-element solve.
struct TimeFiniteElementSolution {
  /// Samples of the element interpolant at M azimuths; `series` = its Fourier coefficients by
  /// Gauss quadrature over the elements (not by sampling); iterations = Newton iterations;
  /// residual_norm = max-norm of the last residual.
  PeriodicSolution solution;
  std::vector<double> node_psi_rad;      ///< the Nt·p distinct nodes (node Nt·p ≡ node 0)
  Eigen::MatrixXd nodal_states;          ///< n × Nt·p: x at the nodes
  std::vector<double> residual_history;  ///< residual max-norm per Newton iterate
  long function_evaluations = 0;         ///< calls of f (including difference Jacobians)
  /// x(ψ) of the element interpolant at any azimuth (ψ taken modulo 2π).
  Eigen::VectorXd value(double psi_rad) const;
  int elements = 0, order = 0;
};

/// Solves the periodic response by finite elements in time from the initial guess `initial`
/// (a FourierSeries evaluated at the nodes; empty → zero). Never throws on non-convergence:
/// returns converged = false with the last iterate; bad options throw InputError.
TimeFiniteElementSolution solve_time_finite_element(const PeriodicSystem& system,
                                                    const TimeFiniteElementOptions& options,
                                                    const FourierSeries& initial);

}  // namespace rotordyn::periodic
