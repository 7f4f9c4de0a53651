// Spanwise (sectional) moments of an elastic blade by force summation (seed 002 line 148,
// notes 002 §1.8; Johnson, Helicopter Theory §16.2; docs/theory/aeroelastic-rotor.md,
// "Spanwise moments"): the moment that the blade outboard of station r exerts on the blade
// inboard of it, from the airloads and the inertial loads (centrifugal, Coriolis, acceleration)
// of the outboard part, about the elastic axis at r, resolved on the deflected section triad
// (first order in the slopes) of the rotating blade frame.
//
// Signs (docs/conventions.md, right-handed components like the root loads): torsion about the
// radial axis ŝ (positive nose up), flap about the lead axis ĉ (positive tip down: an upward
// lift gives a negative flap moment; M_flap = −EI w'' of a flap-bent beam), lag about the
// normal n̂ (positive toward lead; M_lag = −EI v'' with v lag-positive). Torsion = +GJ φ'.
// Intrinsic to the blade, so a clockwise rotor (solved mirrored) needs no sign change.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "rotordyn/aeroelastic/elastic_rotor.hpp"
#include "rotordyn/aeroelastic/response.hpp"

namespace rotordyn::aeroelastic {

struct SpanwiseMoments {
  std::vector<double> r_over_R;  ///< stations
  std::vector<double> psi_rad;   ///< the response's reference azimuths (ElasticRotorResponse)
  double blade_azimuth_offset_rad = 0;          ///< blade k sits at psi + 2πk/N
  Eigen::MatrixXd flap_Nm, lag_Nm, torsion_Nm;  ///< stations × azimuths
};

/// Which kinematics the force summation uses (docs/theory/aeroelastic-rotor.md, "Spanwise
/// moments", S2).
enum class SpanwiseKinematics {
  /// Linear in the deflections, as the modal equations (A1): undeformed arms × all loads plus
  /// deflection arms × the zeroth-order centrifugal force (S2); the deflected triad's slopes
  /// act on the zeroth-order moment only (S3). The moment the response's own structural model
  /// is in equilibrium with (default).
  kLinear,
  /// The kinematics of the response's root loads (A5): deflected arms (foreshortening when on),
  /// airloads on the tilted triad, resolved on the deflected first-order triad. At the beam root
  /// exactly BladeAzimuthLoads::root moved there; carries the O(w²) terms the modal equations
  /// leave out.
  kRootLoads,
};
struct SpanwiseOptions {
  SpanwiseKinematics kinematics = SpanwiseKinematics::kLinear;
};

/// Sectional moments of blade `blade` at the stations r_over_R (each in [beam root/R, 1]) over
/// the azimuths of a converged `response` of `rotor` at `op`, `controls` (the flow is
/// make_flow_state(rotor, op, controls, response.lambda_i)). Bad input (blade index, stations,
/// unconverged or empty response) throws InputError naming the argument.
SpanwiseMoments spanwise_moments(const ElasticRotor& rotor, const rotor::OperatingPoint& op,
                                 const rotor::Controls& controls,
                                 const ElasticRotorResponse& response, int blade,
                                 const std::vector<double>& r_over_R,
                                 const SpanwiseOptions& options = {});

/// The same moments nondimensional by m0 Ω² R³ (as nondimensional_loads; m0 =
/// rotor.reference_mass_kg_m()).
SpanwiseMoments nondimensional_spanwise_moments(const ElasticRotor& rotor,
                                                const SpanwiseMoments& moments);

}  // namespace rotordyn::aeroelastic
