// Periodic response of the elastic rotor (seed 002 §II.3: finite elements in time, 8 elements
// of 5th order; or harmonic balance), the inflow made consistent with the thrust, and hub loads
// by force summation at every harmonic (notes 002 §1.8; docs/theory/aeroelastic-rotor.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rotordyn/aeroelastic/elastic_rotor.hpp"
#include "rotordyn/periodic/solvers.hpp"
#include "rotordyn/periodic/time_fem.hpp"

namespace rotordyn::aeroelastic {

enum class ResponseMethod {
  kTimeFiniteElement,  ///< periodic/time_fem (seed 002 default)
  kHarmonicBalance,    ///< periodic/solvers solve_harmonic_balance
};

/// How the blades are solved. With a fixed inflow the blades are coupled only through the
/// hub-load sum, so the per-blade and stacked systems have the same solution.
enum class BladeSolve {
  kAuto,       ///< identical blades: blade 0 only, others by phase shift; dissimilar: each blade
  kEachBlade,  ///< every blade's own ElasticBladeSystem, even when identical
  kStacked,    ///< one ElasticRotorSystem with all N blades (multi-blade formulation)
};

/// What a converged response leaves for starting a nearby one (ElasticResponseOptions::
/// warm_start; docs/theory/time-finite-element.md "Warm starts and frozen Jacobians"): each
/// blade's periodic state, its λ_i-slope, the stored time-FEM Jacobians and the inflow.
struct ElasticResponseWarmStart {
  /// [k] blade k's state [q; q'] in the reference azimuth. From the FEM in time: the
  /// trigonometric interpolant (H = Nt·p/2, minimum norm) through the nodal unknowns, so that a
  /// solve with the same elements restarts from exactly those unknowns; from harmonic balance:
  /// its harmonics.
  std::vector<periodic::FourierSeries> blade_states;
  /// [k] d(blade_states)/dλ_i from the last two inflow passes (empty: unknown); the first
  /// λ_i correction of a warm-started response extrapolates the periodic state with it.
  std::vector<periodic::FourierSeries> blade_state_slopes;
  /// [unit][point] (ψ, ∂f/∂x) of each solved periodic system at its time-FEM Gauss points
  /// (forward differences at the last Newton iterate), for the frozen-Jacobian (modified
  /// Newton) passes of ElasticResponseOptions::reuse_jacobians; `jacobian_layout` is the number
  /// of solved systems they belong to (1: identical blades by phase shift or stacked, N: each).
  std::vector<std::vector<std::pair<double, Eigen::MatrixXd>>> jacobians;
  int jacobian_layout = 0;
  double lambda_i = 0.0;      ///< mean induced inflow (the Drees gradients follow from it)
  double inflow_slope = 0.0;  ///< dg/dλ_i, g = λ_i − λ_mom(C_T(λ_i)), last secant; 0: unknown
};

struct ElasticResponseOptions {
  ResponseMethod method = ResponseMethod::kTimeFiniteElement;
  BladeSolve blades = BladeSolve::kAuto;
  periodic::TimeFiniteElementOptions time_fem;  ///< default 8 elements, order 5
  periodic::HarmonicBalanceOptions harmonic_balance;
  /// Azimuth samples for loads and their harmonics; rounded up to a multiple of N; 0 → the
  /// smallest multiple of N ≥ 72.
  int azimuth_samples = 0;
  double inflow_tolerance = 1e-11;  ///< on |Δλ_i| (momentum inflow)
  int max_inflow_iterations = 40;
  /// Start from a previous response (ElasticRotorResponse::warm_start) of a rotor with the same
  /// blade and mode counts: its periodic state and λ_i (and secant slope) instead of zero and
  /// the blade-element estimate. The result agrees with the cold start to the solver tolerances.
  std::optional<ElasticResponseWarmStart> warm_start;
  /// FEM in time: after the first Newton iteration of a response (or from the warm start's
  /// Jacobians), periodic solves first iterate with the stored ∂f/∂x (modified Newton, at most
  /// 12 iterations; the residual and its tolerance are unchanged, so is the solution), then
  /// with fresh Jacobians if that has not converged.
  bool reuse_jacobians = true;
};

/// One blade's periodic response, sampled at the reference azimuths ψ_j (the blade itself is
/// at ψ_j + 2πk/N).
struct ElasticBladeResponse {
  Eigen::MatrixXd q, qd, qdd;               ///< modal coordinates and d/dψ, d²/dψ² (n × M)
  std::vector<rotor::BladeRootLoads> root;  ///< [j] loads on the hub, rotating frame
  std::array<std::vector<rotor::Harmonic>, 6> root_harmonics;  ///< in the reference azimuth
  std::vector<double> tip_flap_m, tip_lag_m, tip_twist_rad;    ///< [j] elastic-axis tip motion
  /// Tip flap angle w_tip/(R − r_root) harmonics in the blade's OWN azimuth [rad].
  double beta0_rad = 0.0, beta1c_rad = 0.0, beta1s_rad = 0.0;
  double aerodynamic_power_W = 0.0;  ///< mean power of the airloads on this blade
  double damper_power_W = 0.0;       ///< mean power dissipated by its dampers (≥ 0)
  /// Mean power of the inertial pitch forcing (Eq. A10) on the blade's twist: supplied through
  /// the pitch bearing by the prescribed control pitch (0 without cyclic pitch).
  double pitch_inertia_power_W = 0.0;
};

struct ElasticRotorResponse {
  bool converged = false;
  std::string message;  ///< why not, when not converged
  int inflow_iterations = 0;
  /// Newton iterations (frozen-Jacobian ones included) of the last periodic solve, summed over
  /// the solved systems; total_…: of all inflow passes.
  int solver_iterations = 0;
  int total_solver_iterations = 0;
  int periodic_solves = 0;  ///< periodic solves (inflow passes × solved systems)
  double residual_norm = 0.0;
  bool mirrored = false;  ///< clockwise rotor: hub loads mirrored to the physical frame
  double mu = 0.0, lambda = 0.0, lambda_i = 0.0, drees_kx = 0.0, drees_ky = 0.0;

  std::vector<double> psi_rad;                                ///< M reference azimuths 2πj/M
  std::vector<ElasticBladeResponse> blades;                   ///< N
  std::vector<rotor::HubLoads> hub_history;                   ///< [j], hub frame, all blades
  std::array<std::vector<rotor::Harmonic>, 6> hub_harmonics;  ///< Fx..Mz, n = 0..M/2 − 1
  rotor::HubLoads hub_mean;
  double thrust_N = 0.0, CT = 0.0, torque_Nm = 0.0, power_W = 0.0;  ///< T = Fz, Q = −Mz, P = ΩQ
  double aerodynamic_power_W = 0.0;     ///< Σ blades: mean power of the airloads (< 0: absorbed)
  double damper_power_W = 0.0;          ///< Σ blades: mean dissipation in dampers
  double pitch_inertia_power_W = 0.0;   ///< Σ blades: ElasticBladeResponse::pitch_inertia_power_W
  ElasticResponseWarmStart warm_start;  ///< to start a nearby response from this one
};

/// Periodic response at fixed controls and operating point with the inflow from
/// RotorSpec::inflow_model (prescribed, uniform momentum, Drees). Bad input throws
/// InputError; non-convergence returns converged = false with the last iterate.
ElasticRotorResponse solve_elastic_response(const ElasticRotor& rotor,
                                            const rotor::OperatingPoint& op,
                                            const rotor::Controls& controls,
                                            const ElasticResponseOptions& options = {});

/// Integrated loads (hub or root) nondimensional as seed 002 Figs 13–15 (line 249, "m Ω² R²"):
/// forces / (m0 Ω² R²), moments / (m0 Ω² R³), order Fx, Fy, Fz, Mx, My, Mz; m0 =
/// rotor.reference_mass_kg_m(). (m0Ω²R² is a force: the issue's "m0Ω²R (forces), m0Ω²R²
/// (moments)" is the basis of loads per unit span, section_nondimensional_loads.)
std::array<double, 6> nondimensional_loads(const ElasticRotor& rotor,
                                           const std::array<double, 6>& loads);
/// Section loads per unit span: forces [N/m] / (m0 Ω² R), moments [N m/m] / (m0 Ω² R²).
std::array<double, 6> section_nondimensional_loads(const ElasticRotor& rotor,
                                                   const std::array<double, 6>& loads_per_m);

}  // namespace rotordyn::aeroelastic
