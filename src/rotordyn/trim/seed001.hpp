// The azimuth-wise thrust-moment trim of seed 001 (Gerstenberger & Wood 1963, Eqs 14–19,
// notes §1.6) and the blade-element thrust moment M_ψ(θ) it iterates on (seed 001 Eqs 6–13),
// plus the start-up estimates of seed 001 Eqs 1, 2 and 5 (docs/theory/trim.md).
#pragma once

#include "rotordyn/airfoil/airfoil.hpp"
#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/trim/trim.hpp"

namespace rotordyn::trim {

/// Blade-element thrust and flap-hinge thrust moment of one blade at azimuth ψ and pitch θ
/// (at the reference radius), coning β0 fixed, constant inflow (seed 001 Eqs 6–13):
///   U_P = v_i cos β0 + V sin α_T cos β0 + V cos α_T cos ψ sin β0          (7)
///   U_T = Ω r + V cos α_T sin ψ                                           (8)
///   α = θ + θ_x(r) − φ, φ = atan2(U_P, U_T) (full quadrant: reverse flow)  (9, 10)
///   M = √(U_P² + U_T²)/V_s                                                (13)
///   M_ψ = Σ_n (ρ/2) c r̄_n Δr (U_P² + U_T²) (C_L cos φ − C_D sin φ)        (6)
/// over `elements` equal elements from the hinge e to R (midpoints), r̄ = r − e.
struct Seed001Blade {
  int elements = 24;
  double radius_m = 0.0;
  double hinge_offset_m = 0.0;
  double chord_m = 0.0;
  double linear_twist_rad = 0.0;     ///< θ_x(r) = θ_tw (r/R − reference_r_over_R)
  double reference_r_over_R = 0.75;  ///< where θ is quoted (seed 001: 0.7; rotordyn: 0.75)
  airfoil::AirfoilPtr airfoil;
  double omega_rad_s = 0.0;
  double airspeed_m_s = 0.0;
  double alpha_tpp_rad = 0.0;         ///< α_T, positive forward tilt
  double induced_velocity_m_s = 0.0;  ///< v_i (seed 001 Eq. 4)
  double coning_rad = 0.0;            ///< β0
  double density_kg_m3 = 1.225;
  double speed_of_sound_m_s = 340.294;

  /// Validates (throws InputError) and returns the loads function for Seed001Problem.
  ThrustMomentFunction function() const;
};

/// Seed 001 Eqs (1)–(2): α_T = atan((D_F + D_R)/(W − L_F)), T = (W − L_F)/cos α_T.
struct Seed001StartUp {
  double alpha_tpp_rad = 0.0;
  double thrust_N = 0.0;
};
Seed001StartUp seed001_start_up(double weight_N, double fuselage_lift_N, double fuselage_drag_N,
                                double rotor_drag_N);

/// The thrust-moment iteration on its own (seed 001 Eqs 14–19 with the outer r̄_T loop):
/// targets mean thrust moment (T/b) r̄_T and zero first-harmonic thrust moment. Returns the
/// controls; `rotor` in the result is left default (trim_wind_tunnel fills it).
TrimResult trim_thrust_moment_seed001(const Seed001Problem& problem, double thrust_target_N,
                                      const rotor::Controls& initial, const TrimOptions& options);

/// Seed 001 Eq. 5 coning estimate for a rotor model: sin β0 = (T/b) r̄_T / (Ω² ∫(e + r̄) r̄ dm)
/// = (T/b) r̄_T / (Ω² (e S_b + I_b)), with the thrust at 0.7R (r̄_T = 0.7R − e).
double seed001_coning_rad(const rotor::RotorModel& model, double thrust_N);

/// The seed 001 problem for a rotor model at an operating point (seed 001 Eqs 3–5): constant
/// Wheatley inflow at the target thrust, coning from Eq. 5, α_T = the shaft angle, 24 elements,
/// 36 azimuths. Throws InputError unless the blade is rectangular with linear twist and one
/// airfoil (what the seed models).
Seed001Problem seed001_problem(const rotor::RotorModel& model, const rotor::OperatingPoint& op,
                               double thrust_N);

}  // namespace rotordyn::trim
