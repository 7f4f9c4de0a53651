// Analytic first-harmonic rotor (docs/theory/trim.md, "Analytic evaluator"): the textbook
// rotor of Johnson, Helicopter Theory ch. 5 — hinge offset 0, flap spring (frequency ν),
// linear lift, small angles, uniform inflow, no reverse flow, no tip loss — with flapping from
// the first-harmonic balance (seed 004 Eqs 10–12; closed forms in the seed 004 notes §1.4
// [DERIVED]) and uniform momentum inflow (seed 004 Eqs 13–14). It is the "first-harmonic trim"
// model of seed 004 and an exact evaluator for testing the trim algorithms.
#pragma once

#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/rotor/solution.hpp"

namespace rotordyn::trim {

struct FirstHarmonicRotor {
  int num_blades = 4;
  double radius_m = 0.0;
  double tip_speed_m_s = 0.0;
  double solidity = 0.1;
  double lift_slope = 6.283185307179586;  ///< a [1/rad]
  double cd0 = 0.0;                       ///< profile drag coefficient
  double lock_number = 8.0;               ///< γ at the operating-point density
  double flap_frequency_per_rev = 1.0;    ///< ν_β (spring K_β = (ν² − 1) I_b Ω²)
  double twist_rad = 0.0;                 ///< linear twist θ_tw (θ = θ0 + θ_tw (r − 0.75))
  double kappa = 1.0;                     ///< induced-power factor
};

/// Nondimensional first-harmonic solution (forces on ρπR²(ΩR)², moments on ρπR²(ΩR)²R,
/// hub frame of docs/conventions.md).
struct FirstHarmonicState {
  double mu = 0.0, lambda_c = 0.0, lambda = 0.0;
  double beta0 = 0.0, beta1c = 0.0, beta1s = 0.0;
  double CT = 0.0;             ///< closed form
  double CT_quadrature = 0.0;  ///< the same by quadrature of the strip loads (check)
  double CH = 0.0, CY = 0.0, CQ = 0.0;
  double CMx = 0.0, CMy = 0.0;  ///< hub moments from the flap springs
  bool converged = false;       ///< inflow iteration
};

/// Solves the inflow–thrust balance and the flapping for advance ratio μ and free-stream
/// inflow λ_c (positive down, μ tan α). Throws InputError for invalid rotor data.
FirstHarmonicState first_harmonic_state(const FirstHarmonicRotor& rotor, double mu, double lambda_c,
                                        const rotor::Controls& controls);

/// The same as a RotorEvaluation (SI), for use as a trim::RotorEvaluator. The lateral shaft
/// tilt φ_s enters only through the vehicle balance, not the rotor aerodynamics (its effect on
/// the hub-plane velocity is of order α φ_s).
rotor::RotorEvaluation evaluate_first_harmonic(const FirstHarmonicRotor& rotor,
                                               const rotor::OperatingPoint& op,
                                               const rotor::Controls& controls);

/// First-harmonic approximation of a blade-element rotor, for the trim's first guess and initial
/// Jacobian (TrimOptions::approximation; docs/theory/trim.md, "Solver cost"): N, R, ΩR, σ of
/// the model; a and C_d0 of the airfoil at 0.75R (α = 0, the Mach number of 0.75ΩR at
/// `speed_of_sound_m_s`); γ at `density_kg_m3`; ν_β of the model (hinge offset and spring);
/// twist θ_tw = slope of the station twist between the first and last station; κ of the model.
FirstHarmonicRotor first_harmonic_approximation(const rotor::RotorModel& model,
                                                double density_kg_m3,
                                                double speed_of_sound_m_s = 340.294);

}  // namespace rotordyn::trim
