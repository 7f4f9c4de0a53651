// Shared set-up for the rotor tests: the seed 004 rotor (Table 1: N = 4, γ = 12, ν_β = 1.1,
// σ = 0.1, a = 2π, C_d0 = 0.0079) with a dimensional size chosen here (R = 5.5 m, ΩR = 200
// m/s; the seed gives only nondimensional data).
#pragma once

#include <cmath>
#include <memory>
#include <numbers>

#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/rotor/rotor.hpp"

namespace rotordyn::rotor::test {

inline airfoil::AirfoilPtr linear_airfoil(double a = 2.0 * std::numbers::pi, double cd0 = 0.0079,
                                          double cm0 = 0.0) {
  airfoil::LinearAirfoilParams p;
  p.lift_slope_per_rad = a;
  p.cd0 = cd0;
  p.cm0 = cm0;
  return std::make_shared<airfoil::LinearAirfoil>(p);
}

/// Seed 004 Table 1 rotor; textbook switches on when `textbook`.
inline RotorSpec seed004_spec(bool textbook) {
  RotorSpec s;
  s.num_blades = 4;
  s.radius_m = 5.5;
  s.rotor_speed_rad_s = 200.0 / 5.5;
  s.chord_root_m = 0.1 * std::numbers::pi * s.radius_m / 4.0;  // σ = Nc/(πR) = 0.1
  s.airfoils = airfoil::SpanwiseAirfoils(linear_airfoil());
  s.mass_input = MassInput::kLockNumber;
  s.lock_number = 12.0;
  s.lock_density_kg_m3 = 1.225;
  s.flap_frequency_per_rev = 1.1;
  s.aero.radial_stations = 24;
  s.aero.azimuth_steps = 36;
  if (textbook) {
    s.aero.linear_lift = true;
    s.aero.small_angles = true;
    s.aero.reverse_flow = false;
    s.aero.radial_flow = false;
    s.aero.tip_loss = TipLoss::kNone;
  }
  return s;
}

inline OperatingPoint flight(const RotorModel& m, double mu, double alpha_rad = 0.0) {
  OperatingPoint op;
  op.airspeed_m_s = mu * m.tip_speed_m_s() / std::cos(alpha_rad);
  op.alpha_shaft_rad = alpha_rad;
  op.density_kg_m3 = 1.225;
  return op;
}

}  // namespace rotordyn::rotor::test
