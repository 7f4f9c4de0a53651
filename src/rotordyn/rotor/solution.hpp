// Plain value types exchanged between the rotor model and the analyses built on it
// (trim, loads, sweeps). Frames and signs: docs/conventions.md. SI units, radians.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace rotordyn::rotor {

/// Swashplate controls: θ(ψ) = θ0 + θ1c cos ψ + θ1s sin ψ, θ0 quoted at r = 0.75R.
struct Controls {
  double theta0_rad = 0.0;
  double theta1c_rad = 0.0;
  double theta1s_rad = 0.0;
};

/// Flight condition seen by the rotor (hub frame).
struct OperatingPoint {
  double airspeed_m_s = 0.0;     ///< free-stream speed V relative to the air
  double alpha_shaft_rad = 0.0;  ///< shaft (disk) angle of attack, positive forward tilt
  double phi_shaft_rad = 0.0;    ///< lateral shaft tilt (advancing side down positive)
  double climb_speed_m_s = 0.0;  ///< vertical climb speed (axial flight); used when V = 0
  double density_kg_m3 = 1.225;
  double speed_of_sound_m_s = 340.294;
};

/// Six hub-frame load components: Fx (aft), Fy (advancing side), Fz (up the shaft),
/// Mx, My, Mz right-handed about those axes.
struct HubLoads {
  double Fx_N = 0.0, Fy_N = 0.0, Fz_N = 0.0;
  double Mx_Nm = 0.0, My_Nm = 0.0, Mz_Nm = 0.0;
  std::array<double, 6> as_array() const { return {Fx_N, Fy_N, Fz_N, Mx_Nm, My_Nm, Mz_Nm}; }
};

/// Fourier coefficients x(ψ) = x0 + Σ (cos_n cos nψ + sin_n sin nψ) of one signal.
struct Harmonic {
  int n = 0;
  double cos = 0.0;
  double sin = 0.0;
};

/// What one rotor evaluation (periodic response at fixed controls and operating point, with
/// the inflow made consistent with the thrust) reports to the trim solvers. The rotor
/// module may carry much more in its own solution type; trim needs only this.
struct RotorEvaluation {
  bool converged = false;  ///< periodic response and inflow iteration converged
  HubLoads hub_mean;       ///< 1/rev-averaged hub loads, hub frame, all blades
  double thrust_N = 0.0;   ///< = hub_mean.Fz_N
  double CT = 0.0;         ///< T / (ρ A (ΩR)²)
  double power_W = 0.0;    ///< shaft power absorbed (> 0 for a helicopter rotor)
  double torque_Nm = 0.0;  ///< Q = −Mz
  double mu = 0.0;         ///< advance ratio μ = V cos α / (ΩR)
  double lambda = 0.0;     ///< mean inflow ratio λ (positive down), incl. μ tan α
  double lambda_i = 0.0;   ///< mean induced inflow ratio
  double beta0_rad = 0.0, beta1c_rad = 0.0, beta1s_rad = 0.0;  ///< first-harmonic flap
};

/// Targets of a simultaneous trim (docs/theory/trim.md, "Simultaneous harmonic-balance trim"):
/// three residuals of the mean rotor quantities, r(e) = 0, solved together with the blade
/// motion and the inflow. The trim converges when every |r_k| / scale_k ≤ tolerance.
enum class CoupledTrimMethod {
  kHarmonicBalance,  ///< controls, inflow and harmonics in one Newton iteration
  kAutopilot,  ///< time integration, controls updated every revolution by −G K⁻¹ r (seed 000)
  kParallelShooting  ///< initial conditions, inflow and controls in one Newton (seed 000C)
};

struct CoupledTrimTargets {
  /// Writes r[0..2] for the rotor state `e` (hub loads in the analysis frame, as evaluate()).
  std::function<void(const RotorEvaluation& e, double* r)> residual;
  std::array<double, 3> scale{1.0, 1.0, 1.0};
  double tolerance = 1e-8;
  int max_iterations = 40;  ///< Newton iterations (harmonic balance) or revolutions (autopilot)
  CoupledTrimMethod method = CoupledTrimMethod::kHarmonicBalance;
  /// Autopilot: control derivative K = ∂r/∂(θ0, θ1c, θ1s) [residual units per rad], row-major
  /// (e.g. from the first-harmonic approximation); required for kAutopilot.
  std::array<double, 9> control_derivative{};
  double autopilot_gain = 0.7;  ///< G (0 < G ≤ 1.5)
};

/// One iterate of a simultaneous trim: controls at the start of a Newton iteration and the
/// max-norm of the scaled coupled residual there (blade equations, inflow and trim rows).
struct CoupledTrimIterate {
  Controls controls;
  double residual_norm = 0.0;
};

struct CoupledTrimOutcome {
  bool converged = false;
  Controls controls;                  ///< the last iterate
  RotorEvaluation evaluation;         ///< the rotor at `controls`
  std::array<double, 3> residuals{};  ///< r(evaluation), unscaled
  int iterations = 0;                 ///< Newton iterations or autopilot revolutions
  int revolutions = 0;                ///< rotor revolutions integrated (autopilot)
  long azimuth_evaluations = 0;       ///< blade-equation evaluations at one azimuth
  std::vector<CoupledTrimIterate> history;
  std::string message;  ///< why it stopped, when not converged
};

}  // namespace rotordyn::rotor
