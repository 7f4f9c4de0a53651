// Case-file sections of the elastic-blade aeroelastic analyses (issue 6; docs/case-files.md,
// "aeroelastic", "helicopter", "damage"): the rotor model built from `rotor:` and
// `rotor.structure:`, its response options, the seed 002 damage cases and the helicopter of the
// coupled propulsive trim (seed 002 Eqs 2–6).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rotordyn/aeroelastic/elastic_rotor.hpp"
#include "rotordyn/aeroelastic/propulsive_trim.hpp"
#include "rotordyn/aeroelastic/response.hpp"
#include "rotordyn/blade/modal_analysis.hpp"
#include "rotordyn/blade/section_modifiers.hpp"
#include "rotordyn/io/case_reader.hpp"

namespace rotordyn::spec {

/// `damage:` — seed 002's ballistic damage on one blade (lines 219, 241; Table 3).
struct DamageCaseSpec {
  std::string name = "none";  ///< none, damage1 (outboard 10 % of R), damage2 (outboard 20 %)
  int blade = 1;              ///< 1-based
  double outboard_fraction = 0.0;
  bool aerodynamic = true;  ///< Table 3 deficiency functions on the damaged span
  double mach_blend_width = 0.0;
  blade::CentrifugalMass centrifugal_mass = blade::CentrifugalMass::kModified;
  /// With damage: also trim the undamaged rotor at the same flight condition and write the
  /// side-by-side tables (docs/results.md, "aeroelastic").
  bool compare_baseline = true;
  bool active() const { return outboard_fraction > 0.0; }
};

/// `aeroelastic:` — the elastic rotor and its periodic response.
struct AeroelasticSpec {
  bool present = false;
  blade::ModeSelectionRule modes;  ///< modal basis of every blade
  double modal_damping_ratio = 0.0;
  aeroelastic::RootMoments root_moments = aeroelastic::RootMoments::kIntegrated;
  bool foreshortening = true;
  bool inertial_forcing = true;  ///< Eq. A10: propeller moment and pitch inertia of θ_c
  aeroelastic::ElasticResponseOptions response;
  /// Stations (r/R) of the spanwise moment tables.
  std::vector<double> spanwise_r_over_R;
  DamageCaseSpec damage;
  /// `helicopter:` — for trim.type propulsive.
  std::optional<aeroelastic::PropulsiveHelicopter> helicopter;
  aeroelastic::PropulsiveTrimOptions propulsive;
  double flight_path_rad = 0.0;  ///< flight.flight_path (propulsive trim, climb positive)
  std::vector<double> sweep_mu;  ///< trim.sweep_mu: propulsive trims at these μ, chained
};

/// Reads `aeroelastic:` (and `damage:`) from the case root. `num_blades` bounds damage.blade;
/// `root_r_over_R` (the beam root) is the first spanwise station.
void read_aeroelastic(const io::Section& root, int num_blades, double root_r_over_R,
                      AeroelasticSpec& a);
/// Reads `helicopter:` (propulsive trim data).
aeroelastic::PropulsiveHelicopter read_helicopter(const io::Section& s, double radius_m);
/// Reads the propulsive keys of `trim:` (tolerance, max_iterations, jacobian, perturbation,
/// sweep_mu) into `a`.
void read_propulsive_trim(const io::Section& s, AeroelasticSpec& a);

}  // namespace rotordyn::spec
