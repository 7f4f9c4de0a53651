// `aeroelastic:`, `damage:`, `helicopter:` and the propulsive `trim:` keys (docs/case-files.md).
#include "rotordyn/spec/aeroelastic_spec.hpp"

#include <fmt/format.h>

namespace rotordyn::spec {

using io::Range;
using io::Section;

namespace {

blade::ModeSelectionRule read_mode_rule(const Section& s) {
  blade::ModeSelectionRule rule;  // default: the lowest 5 modes
  if (s.keys().empty()) return rule;
  const bool by_type = s.has("flap") || s.has("lag") || s.has("torsion") || s.has("axial");
  const int forms = int(s.has("count")) + int(s.has("max_frequency_per_rev")) + int(by_type);
  if (forms != 1) {
    s.fail("count",
           "exactly one selection: 'count' (lowest n modes), 'max_frequency_per_rev', or per "
           "type 'flap', 'lag', 'torsion', 'axial' (lowest n of each)");
  }
  if (s.has("count")) {
    rule.kind = blade::ModeSelectionRule::Kind::kCount;
    rule.count = s.integer("count", 1, 40);
  } else if (s.has("max_frequency_per_rev")) {
    rule.kind = blade::ModeSelectionRule::Kind::kMaxFrequency;
    rule.max_frequency_per_rev = s.number("max_frequency_per_rev", Range::closed(0.1, 100.0));
  } else {
    rule.kind = blade::ModeSelectionRule::Kind::kByType;
    const char* names[4] = {"flap", "lag", "torsion", "axial"};
    int total = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      rule.per_type[k] = s.integer(names[k], 0, 20, 0);
      total += rule.per_type[k];
    }
    if (total == 0) s.fail("flap", "at least one mode (flap, lag, torsion or axial > 0)");
  }
  s.finish();
  return rule;
}

void read_response_options(const Section& s, aeroelastic::ElasticResponseOptions& o) {
  const std::string m =
      s.choice("method", {"time-finite-element", "harmonic-balance"}, "time-finite-element");
  o.method = m == "harmonic-balance" ? aeroelastic::ResponseMethod::kHarmonicBalance
                                     : aeroelastic::ResponseMethod::kTimeFiniteElement;
  const bool fem = o.method == aeroelastic::ResponseMethod::kTimeFiniteElement;
  const auto only = [&](const char* key, bool allowed, const char* method) {
    if (s.has(key) && !allowed) s.fail(key, fmt::format("'{}' only with method: {}", key, method));
  };
  only("elements", fem, "time-finite-element");
  only("order", fem, "time-finite-element");
  only("harmonics", !fem, "harmonic-balance");
  o.time_fem.elements = s.integer("elements", 1, 200, 8);  // seed 002: 8 elements
  o.time_fem.order = s.integer("order", 1, 12, 5);         // of 5th order
  o.harmonic_balance.harmonics = s.integer("harmonics", 1, 200, 16);
  const double tol = s.number("tolerance", Range{0.0, 1e-3, true, false}, 1e-8);
  o.time_fem.tolerance = tol;
  o.harmonic_balance.tolerance = tol;
  o.time_fem.max_iterations = s.integer("max_iterations", 1, 500, 30);
  o.harmonic_balance.max_iterations = o.time_fem.max_iterations;
  const std::string b = s.choice("blades", {"auto", "each", "stacked"}, "auto");
  o.blades = b == "each"      ? aeroelastic::BladeSolve::kEachBlade
             : b == "stacked" ? aeroelastic::BladeSolve::kStacked
                              : aeroelastic::BladeSolve::kAuto;
  o.azimuth_samples = s.integer("azimuth_samples", 0, 3600, 0);
  o.inflow_tolerance = s.number("inflow_tolerance", Range{0.0, 1e-3, true, false}, 1e-11);
  o.max_inflow_iterations = s.integer("max_inflow_iterations", 1, 500, 40);
  s.finish();
}

void read_damage_case(const Section& s, int num_blades, DamageCaseSpec& d) {
  d.name = s.choice("case", {"none", "damage1", "damage2"}, "none");
  d.outboard_fraction = d.name == "damage1" ? 0.1 : d.name == "damage2" ? 0.2 : 0.0;
  d.blade = s.integer("blade", 1, num_blades, 1);
  d.aerodynamic = s.boolean("aerodynamic", true);
  d.mach_blend_width = s.number("mach_blend_width", Range::closed(0.0, 0.5), 0.0);
  d.centrifugal_mass =
      s.choice("centrifugal_mass", {"modified", "undamaged"}, "modified") == "undamaged"
          ? blade::CentrifugalMass::kUndamaged
          : blade::CentrifugalMass::kModified;
  d.compare_baseline = s.boolean("compare_baseline", true);
  s.finish();
}

// A length given as `key` (a quantity) or `key_r` (a fraction of the rotor radius).
double length_or_ratio(const Section& s, const std::string& key, double R, Range ratio_range,
                       std::optional<double> default_r = std::nullopt) {
  const std::string kr = key + "_r";
  if (s.has(key) && s.has(kr))
    s.fail(kr, fmt::format("give either '{}' or '{}', not both", key, kr));
  if (s.has(key)) {
    return s.quantity(key, "m", Range::closed(ratio_range.min * R, ratio_range.max * R));
  }
  if (!default_r && !s.has(kr))
    s.fail(kr, fmt::format("'{}' (a fraction of the rotor radius) or '{}' (a length)", kr, key));
  return s.number(kr, ratio_range, default_r) * R;
}

}  // namespace

void read_aeroelastic(const Section& root, int num_blades, double root_r_over_R,
                      AeroelasticSpec& a) {
  const Section s = root.section("aeroelastic");
  a.present = true;
  a.modes = read_mode_rule(s.section("modes"));
  a.modal_damping_ratio = s.number("modal_damping", Range::closed(0.0, 1.0), 0.0);
  a.root_moments =
      s.choice("root_moments", {"integrated", "hinge-reaction"}, "integrated") == "hinge-reaction"
          ? aeroelastic::RootMoments::kHingeReaction
          : aeroelastic::RootMoments::kIntegrated;
  a.foreshortening = s.boolean("foreshortening", true);
  a.inertial_forcing = s.boolean("inertial_forcing", true);
  a.response = aeroelastic::propulsive_trim_response_options();
  read_response_options(s.section("response"), a.response);
  if (s.has("spanwise_stations")) {
    a.spanwise_r_over_R = s.quantity_list("spanwise_stations", "1", Range::closed(0.0, 1.0));
    for (std::size_t i = 0; i < a.spanwise_r_over_R.size(); ++i) {
      if (a.spanwise_r_over_R[i] < root_r_over_R - 1e-12 ||
          (i > 0 && !(a.spanwise_r_over_R[i] > a.spanwise_r_over_R[i - 1])))
        s.fail("spanwise_stations",
               fmt::format("increasing r/R from the blade root {:.4g} to 1", root_r_over_R));
    }
  } else {
    // 20 equal strips from the blade root to the tip.
    for (int i = 0; i <= 20; ++i)
      a.spanwise_r_over_R.push_back(root_r_over_R + (1.0 - root_r_over_R) * i / 20.0);
  }
  s.finish();
  if (root.has("damage")) read_damage_case(root.section("damage"), num_blades, a.damage);
}

aeroelastic::PropulsiveHelicopter read_helicopter(const Section& s, double R) {
  aeroelastic::PropulsiveHelicopter h;
  h.weight_N = s.quantity("weight", "N", Range::positive());
  // Fuselage coefficients on ½ρV²πR² (forces) and ½ρV²πR²·R (moments), seed 002 Table 1.
  const Section f = s.section("fuselage");
  h.fuselage.lift = f.number("lift", Range::closed(-1.0, 1.0), 0.0);
  h.fuselage.drag = f.number("drag", Range::closed(0.0, 1.0), 0.0);
  h.fuselage.side = f.number("side", Range::closed(-1.0, 1.0), 0.0);
  h.fuselage.roll = f.number("roll", Range::closed(-1.0, 1.0), 0.0);
  h.fuselage.pitch = f.number("pitch", Range::closed(-1.0, 1.0), 0.0);
  h.fuselage.yaw = f.number("yaw", Range::closed(-1.0, 1.0), 0.0);
  f.finish();
  h.hub_aft_of_cg_m = length_or_ratio(s, "hub_aft_of_cg", R, Range::closed(-1.0, 1.0), 0.0);
  h.hub_starboard_of_cg_m =
      length_or_ratio(s, "hub_starboard_of_cg", R, Range::closed(-1.0, 1.0), 0.0);
  h.hub_above_cg_m = length_or_ratio(s, "hub_above_cg", R, Range::closed(-2.0, 2.0), 0.0);
  const Section t = s.section("tail_rotor", true);
  aeroelastic::TailRotorSpec& tr = h.tail_rotor;
  tr.radius_m = length_or_ratio(t, "radius", R, Range{0.0, 1.0, true, false});
  tr.gear_ratio = t.number("gear_ratio", Range{0.0, 100.0, true, false});
  tr.solidity = t.number("solidity", Range{0.0, 1.0, true, false});
  tr.lift_slope = t.number("lift_slope", Range::positive(), 5.7);
  tr.cd0 = t.number("cd0", Range::closed(0.0, 0.2), 0.01);
  tr.twist_rad = t.angle("twist", Range::closed(-0.8, 0.8), 0.0);
  tr.induced_power_factor = t.number("induced_power_factor", Range::closed(1.0, 2.0), 1.0);
  tr.aft_of_cg_m = length_or_ratio(t, "aft_of_cg", R, Range{0.0, 5.0, true, false});
  tr.above_cg_m = length_or_ratio(t, "above_cg", R, Range::closed(-2.0, 2.0), 0.0);
  tr.radial_points = t.integer("radial_points", 2, 64, 8);
  tr.azimuths = t.integer("azimuths", 4, 720, 24);
  t.finish();
  s.finish();
  return h;
}

void read_propulsive_trim(const Section& s, AeroelasticSpec& a) {
  aeroelastic::PropulsiveTrimOptions& o = a.propulsive;
  o.response = a.response;
  o.tolerance = s.number("tolerance", Range{0.0, 1e-2, true, false}, 1e-4);
  o.max_iterations = s.integer("max_iterations", 1, 1000, 50);
  o.perturbation = s.number("perturbation", Range{0.0, 0.5, true, false}, 0.05);
  o.jacobian =
      s.choice("jacobian", {"finite-difference", "rigid-flap"}, "finite-difference") == "rigid-flap"
          ? aeroelastic::TrimJacobian::kRigidFlap
          : aeroelastic::TrimJacobian::kFiniteDifference;
  o.flap_frequency_per_rev = s.number("rigid_flap_frequency", Range::closed(0.5, 3.0), 1.016);
  o.warm_start_responses = s.boolean("warm_start", true);
  if (s.has("sweep_mu")) {
    a.sweep_mu = s.quantity_list("sweep_mu", "1", Range::closed(0.0, 0.6));
    for (std::size_t i = 1; i < a.sweep_mu.size(); ++i)
      if (!(a.sweep_mu[i] > a.sweep_mu[i - 1])) s.fail("sweep_mu", "increasing advance ratios");
  }
}

}  // namespace rotordyn::spec
