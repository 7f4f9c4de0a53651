// The rotor of the trim-method study (bench/trim_methods.cpp, docs/theory/trim.md "The method
// study"), shared by the study program and the trim tests: seed 004-like, N = 4, σ = 0.1,
// γ = 8, a = 2π, C_d0 = 0.0079, R = 5 m, ΩR = 200 m/s, −8° twist, e = 0.25 m; linear lift,
// uniform momentum inflow, 24 × 36 stations.
#pragma once

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/trim/first_harmonic.hpp"
#include "rotordyn/trim/trim.hpp"

namespace rotordyn::trim::testing {

inline constexpr double kStudyDensity_kg_m3 = 1.225;

/// The study rotor with flap frequency nu_flap; with `flap_lag_torsion`, the rigid
/// flap–lag–torsion blade of lag frequency nu_lag and lag damping ratio ζ_ζ
/// (C_ζ = 2 ζ_ζ I_b Ω ν_ζ for I ζ'' + (C_ζ/Ω) ζ' + I ν_ζ² ζ, rigid-blade.md), torsion ν_φ = 4 with
/// 2 % of critical damping (C_φ = 2ζ I_f Ω ν_φ; without it the quasi-steady model leaves the
/// torsion mode undamped and no marching method could reach a periodic state).
inline rotor::RotorSpec study_rotor(double nu_flap, bool flap_lag_torsion = false,
                                    double nu_lag = 0.3, double lag_damping_ratio = 0.0) {
  constexpr double kPi = std::numbers::pi;
  rotor::RotorSpec s;
  s.num_blades = 4;
  s.radius_m = 5.0;
  s.rotor_speed_rad_s = 40.0;
  s.chord_root_m = 0.1 * kPi * 5.0 / 4.0;
  s.linear_twist_rad = -8.0 * kPi / 180.0;
  airfoil::LinearAirfoilParams p;
  p.lift_slope_per_rad = 2.0 * kPi;
  p.cd0 = 0.0079;
  s.airfoils = airfoil::SpanwiseAirfoils(std::make_shared<airfoil::LinearAirfoil>(p));
  s.mass_input = rotor::MassInput::kLockNumber;
  s.lock_number = 8.0;
  s.lock_density_kg_m3 = kStudyDensity_kg_m3;
  s.hinge_offset_m = 0.25;
  s.flap_frequency_per_rev = nu_flap;
  s.inflow_model = rotor::InflowModel::kUniformMomentum;
  s.aero.radial_stations = 24;
  s.aero.azimuth_steps = 36;
  if (flap_lag_torsion) {
    s.blade_model = rotor::BladeModel::kRigidFlapLagTorsion;
    s.lag_frequency_per_rev = nu_lag;
    s.pitch_frequency_per_rev = 4.0;
    s.pitch_inertia_kg_m2 = 0.05;
    const rotor::RotorModel probe(s);
    s.lag_damper_Nms_rad =
        2.0 * lag_damping_ratio * probe.hinge_inertia().flap_inertia_kg_m2 * 40.0 * nu_lag;
    s.pitch_damper_Nms_rad = 2.0 * 0.02 * s.pitch_inertia_kg_m2 * 40.0 * 4.0;
  }
  return s;
}

/// A study case: advance ratio μ (airspeed μΩR/cos α_s), C_T/σ target and zero flapping.
inline WindTunnelTrimSpec study_case(const rotor::RotorModel& m, double mu, double ct_sigma,
                                     double alpha_rad) {
  WindTunnelTrimSpec w;
  w.operating_point.airspeed_m_s = mu * m.tip_speed_m_s() / std::cos(alpha_rad);
  w.operating_point.alpha_shaft_rad = alpha_rad;
  w.operating_point.density_kg_m3 = kStudyDensity_kg_m3;
  w.radius_m = m.radius_m();
  w.tip_speed_m_s = m.tip_speed_m_s();
  w.thrust_target = ThrustTarget::kCTOverSigma;
  w.thrust_value = ct_sigma;
  w.solidity = m.solidity();
  return w;
}

/// A wind-tunnel trim of a study case and its cost in revolution-equivalents (blade-equation
/// evaluations / (4 RK4 stages · 10 Nψ steps), the study's unit), from the first-harmonic start.
struct StudyTrimRun {
  TrimResult result;
  double revolution_equivalents = 0.0;
};
struct StudyTrimSettings {
  int anderson_depth = 5;  ///< rotor::ResponseOptions default
  int max_revolutions = 200;
  bool continuation = true;
};
inline StudyTrimRun study_trim(const rotor::RotorModel& m, const WindTunnelTrimSpec& w,
                               rotor::ResponseMethod response, const std::string& method,
                               const StudyTrimSettings& settings = {}) {
  rotor::Workspace ws(m);
  rotor::ResponseOptions ro;
  ro.method = response;
  ro.anderson_depth = settings.anderson_depth;
  const RotorEvaluator ev = [&](const rotor::OperatingPoint& op, const rotor::Controls& c) {
    return rotor::evaluate(m, op, c, ro, ws);
  };
  const CoupledTrimSolver cp = [&](const rotor::OperatingPoint& op, const rotor::Controls& c0,
                                   const rotor::CoupledTrimTargets& t) {
    return rotor::solve_coupled_trim(m, op, c0, t, ro, ws);
  };
  TrimOptions o;
  o.method = method;
  o.max_revolutions = settings.max_revolutions;
  o.airspeed_continuation = settings.continuation;
  o.approximation = first_harmonic_approximation(m, kStudyDensity_kg_m3, 340.294);
  StudyTrimRun r;
  r.result = trim_wind_tunnel(ev, w, o, cp);
  r.revolution_equivalents =
      static_cast<double>(ws.azimuth_evaluations()) / (4.0 * 10.0 * m.azimuth_steps());
  return r;
}

}  // namespace rotordyn::trim::testing
