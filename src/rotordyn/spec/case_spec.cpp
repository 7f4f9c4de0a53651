#include "rotordyn/spec/case_spec.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "rotordyn/airfoil/c81.hpp"
#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/airfoil/table_airfoil.hpp"
#include "rotordyn/atmosphere/isa.hpp"

namespace rotordyn::spec {

namespace {

using io::Range;
using io::Section;

constexpr double kPi = std::numbers::pi;

bool has_angle(const Section& s, std::string_view key) {
  const std::string k(key);
  return s.has(k) || s.has(k + "_deg") || s.has(k + "_rad");
}

// Exactly one of two alternative keys may be given.
void at_most_one(const Section& s, bool a, std::string_view key_a, bool b, std::string_view key_b) {
  if (a && b) {
    s.fail(key_b, fmt::format("give either '{}' or '{}', not both", key_a, key_b));
  }
}

// A piecewise-linear radial law written as a list of {r: r/R, <value_key>: quantity}.
blade::RadialTable read_radial_table(const Section& s, std::string_view key,
                                     std::string_view value_key, std::string_view si_unit,
                                     bool value_is_angle, Range value_range) {
  blade::RadialTable table;
  for (const Section& row : s.section_list(key)) {
    table.r_over_R.push_back(row.number("r", Range::closed(0.0, 1.0)));
    table.value.push_back(value_is_angle ? row.angle(value_key, value_range)
                                         : row.quantity(value_key, si_unit, value_range));
    row.finish();
  }
  for (std::size_t i = 1; i < table.r_over_R.size(); ++i) {
    if (!(table.r_over_R[i] > table.r_over_R[i - 1])) {
      s.fail(key, fmt::format("stations r must increase strictly (row {} has r = {} after {})", i,
                              table.r_over_R[i], table.r_over_R[i - 1]));
    }
  }
  if (table.r_over_R.empty())
    s.fail(key, "a list of at least one {r: ..., " + std::string(value_key) + ": ...} row");
  return table;
}

AtmosphereSpec read_atmosphere(const Section& s) {
  AtmosphereSpec a;
  a.altitude_m = s.quantity(
      "altitude", "m", Range::closed(atmosphere::kMinAltitude_m, atmosphere::kMaxAltitude_m), 0.0);
  a.temperature_offset_K = s.quantity(
      "temperature_offset", "K",
      Range::closed(-atmosphere::kMaxTemperatureOffset_K, atmosphere::kMaxTemperatureOffset_K),
      0.0);
  const atmosphere::AirState air = atmosphere::isa(a.altitude_m, a.temperature_offset_K);
  a.density_kg_m3 = air.density_kg_per_m3;
  a.temperature_K = air.temperature_K;
  a.speed_of_sound_m_s = air.speed_of_sound_m_per_s;
  if (const auto rho = s.optional_quantity("density", "kg/m^3", Range::positive())) {
    a.density_kg_m3 = *rho;  // given density; speed of sound stays that of the ISA day
  }
  s.finish();
  return a;
}

}  // namespace

airfoil::AirfoilPtr read_airfoil(const Section& s) {
  const bool has_table = s.has("table");
  const std::string model = s.choice("model", {"table", "linear"}, has_table ? "table" : "linear");
  if (model == "table") {
    const std::string path = s.path_to_file("table", true);
    airfoil::C81Data data = airfoil::read_airfoil_table_file(path);
    s.finish();
    return std::make_shared<airfoil::TableAirfoil>(std::move(data));
  }
  airfoil::LinearAirfoilParams p;
  p.name = s.string("name", std::string("linear"));
  p.lift_slope_per_rad = s.number("lift_slope", Range::positive(), 2.0 * kPi);
  p.alpha0_rad = s.angle("alpha0", Range::closed(-0.5, 0.5), 0.0);
  p.cd0 = s.number("cd0", Range::non_negative(), 0.0);
  p.cd1_per_rad = s.number("cd1", {}, 0.0);
  p.cd2_per_rad2 = s.number("cd2", Range::non_negative(), 0.0);
  p.cm0 = s.number("cm0", {}, 0.0);
  p.stall = s.boolean("stall", false);
  p.alpha_stall_pos_rad =
      s.angle("stall_angle", Range::closed(0.0, kPi / 2), p.alpha_stall_pos_rad);
  p.alpha_stall_neg_rad =
      s.angle("negative_stall_angle", Range::closed(-kPi / 2, 0.0), -p.alpha_stall_pos_rad);
  const std::string post = s.choice("post_stall", {"hold-lift", "flat-plate"}, "hold-lift");
  p.post_stall =
      post == "flat-plate" ? airfoil::PostStall::kFlatPlate : airfoil::PostStall::kHoldLift;
  p.prandtl_glauert = s.boolean("prandtl_glauert", false);
  s.finish();
  return std::make_shared<airfoil::LinearAirfoil>(p);
}

namespace {

void read_rotor(const Section& s, const AtmosphereSpec& atm, rotor::RotorSpec& r) {
  r.num_blades = s.integer("blades", 1, 12);
  r.radius_m = s.quantity("radius", "m", Range::positive());
  const double R = r.radius_m;

  // rotor speed
  const bool has_speed = s.has("speed"), has_tip = s.has("tip_speed");
  at_most_one(s, has_speed, "speed", has_tip, "tip_speed");
  if (has_tip) {
    r.rotor_speed_rad_s = s.quantity("tip_speed", "m/s", Range::positive()) / R;
  } else {
    r.rotor_speed_rad_s = s.quantity("speed", "rad/s", Range::positive());
  }
  r.rotation = s.choice("rotation", {"ccw", "cw"}, "ccw") == "cw"
                   ? rotor::RotationDirection::kClockwise
                   : rotor::RotationDirection::kCounterClockwise;

  // root cut-out: a length, or a fraction of R
  const bool has_rc = s.has("root_cutout"), has_rc_r = s.has("root_cutout_r");
  at_most_one(s, has_rc, "root_cutout", has_rc_r, "root_cutout_r");
  r.root_cutout_m = has_rc_r ? s.number("root_cutout_r", Range{0.0, 1.0, false, true}) * R
                             : s.quantity("root_cutout", "m", Range{0.0, R, false, true}, 0.0);

  // chord: root chord, solidity, or a table
  r.taper_ratio = s.number("taper_ratio", Range::positive(), 1.0);
  const bool has_chord = s.has("chord"), has_sigma = s.has("solidity"),
             has_chord_table = s.has("chord_table");
  if (int(has_chord) + int(has_sigma) + int(has_chord_table) != 1) {
    s.fail(has_chord ? "chord" : (has_sigma ? "solidity" : ""),
           "exactly one of 'chord' (root chord, a length), 'solidity' (σ = N c / (π R), "
           "rectangular-equivalent) or 'chord_table' (list of {r, chord})");
  }
  if (has_chord) {
    r.chord_root_m = s.quantity("chord", "m", Range::positive());
  } else if (has_sigma) {
    // σ = N c̄ / (π R) with c̄ the mean geometric chord over 0..R of the linear law
    // c(r) = c_root (1 + (τ − 1) r/R): c̄ = c_root (1 + τ)/2.
    const double sigma = s.number("solidity", Range{0.0, 1.0, true, false});
    const double mean_chord = sigma * kPi * R / r.num_blades;
    r.chord_root_m = 2.0 * mean_chord / (1.0 + r.taper_ratio);
  } else {
    r.chord_table = read_radial_table(s, "chord_table", "chord", "m", false, Range::positive());
  }

  // twist: linear (root to tip over r/R = 0..1) or a table
  const bool has_twist = has_angle(s, "twist"), has_twist_table = s.has("twist_table");
  at_most_one(s, has_twist, "twist", has_twist_table, "twist_table");
  if (has_twist_table) {
    r.twist_table =
        read_radial_table(s, "twist_table", "twist", "rad", true, Range::closed(-kPi / 2, kPi / 2));
  } else {
    r.linear_twist_rad = s.angle("twist", Range::closed(-kPi / 2, kPi / 2), 0.0);
  }

  // airfoils
  const bool has_af = s.has("airfoil"), has_afs = s.has("airfoils");
  at_most_one(s, has_af, "airfoil", has_afs, "airfoils");
  if (!has_af && !has_afs)
    s.fail("airfoil", "an 'airfoil:' mapping or an 'airfoils:' list is required");
  if (has_af) {
    r.airfoils = airfoil::SpanwiseAirfoils(read_airfoil(s.section("airfoil", true)));
  } else {
    std::vector<airfoil::SpanwiseAirfoils::Station> stations;
    double last = -1.0;
    for (const Section& st : s.section_list("airfoils", true)) {
      const double x = st.number("r", Range::closed(0.0, 1.0));
      if (!(x > last)) st.fail("r", "stations r must increase strictly along the list");
      last = x;
      stations.push_back({x, read_airfoil(st.section("airfoil", true))});
      st.finish();
    }
    r.airfoils = airfoil::SpanwiseAirfoils(std::move(stations));
  }

  // hub and structure
  const bool has_e = s.has("hinge_offset"), has_e_r = s.has("hinge_offset_r");
  at_most_one(s, has_e, "hinge_offset", has_e_r, "hinge_offset_r");
  r.hinge_offset_m = has_e_r
                         ? s.number("hinge_offset_r", Range{0.0, 0.5, false, false}) * R
                         : s.quantity("hinge_offset", "m", Range{0.0, 0.5 * R, false, false}, 0.0);
  r.precone_rad = s.angle("precone", Range::closed(-0.3, 0.3), 0.0);
  r.delta3_rad = s.angle("delta3", Range::closed(-1.3, 1.3), 0.0);

  auto spring_or_frequency = [&](const char* spring_key, const char* freq_key, double& spring,
                                 std::optional<double>& freq) {
    at_most_one(s, s.has(spring_key), spring_key, s.has(freq_key), freq_key);
    if (s.has(freq_key)) {
      freq = s.number(freq_key, Range::closed(0.0, 50.0));
    } else {
      spring = s.quantity(spring_key, "N m/rad", Range::non_negative(), 0.0);
    }
  };
  spring_or_frequency("flap_spring", "flap_frequency", r.flap_spring_Nm_rad,
                      r.flap_frequency_per_rev);
  spring_or_frequency("lag_spring", "lag_frequency", r.lag_spring_Nm_rad, r.lag_frequency_per_rev);
  spring_or_frequency("pitch_spring", "pitch_frequency", r.pitch_spring_Nm_rad,
                      r.pitch_frequency_per_rev);
  r.flap_damper_Nms_rad = s.quantity("flap_damper", "N m s/rad", Range::non_negative(), 0.0);
  r.lag_damper_Nms_rad = s.quantity("lag_damper", "N m s/rad", Range::non_negative(), 0.0);
  r.pitch_damper_Nms_rad = s.quantity("pitch_damper", "N m s/rad", Range::non_negative(), 0.0);

  // inertia: exactly one of mass_per_length, mass_table, flap_inertia, lock_number
  const int n_mass = int(s.has("mass_per_length")) + int(s.has("mass_table")) +
                     int(s.has("flap_inertia")) + int(s.has("lock_number"));
  if (n_mass != 1) {
    s.fail(s.has("mass_table") ? "mass_table" : "mass_per_length",
           "exactly one of 'mass_per_length' (e.g. \"0.5 lb/in\"), 'mass_table' (list of {r, "
           "mass}), 'flap_inertia' (about the flap hinge, kg m^2) or 'lock_number'");
  }
  if (s.has("mass_per_length")) {
    r.mass_input = rotor::MassInput::kMassPerLength;
    r.mass_per_length_kg_m = s.quantity("mass_per_length", "kg/m", Range::positive());
  } else if (s.has("mass_table")) {
    r.mass_input = rotor::MassInput::kMassPerLength;
    r.mass_table = read_radial_table(s, "mass_table", "mass", "kg/m", false, Range::positive());
  } else if (s.has("flap_inertia")) {
    r.mass_input = rotor::MassInput::kFlapInertia;
    r.flap_inertia_kg_m2 = s.quantity("flap_inertia", "kg m^2", Range::positive());
  } else {
    r.mass_input = rotor::MassInput::kLockNumber;
    r.lock_number = s.number("lock_number", Range{0.0, 50.0, true, false});
    r.lock_density_kg_m3 = atm.density_kg_m3;  // γ refers to the flight density
  }
  r.pitch_inertia_kg_m2 = s.quantity("pitch_inertia", "kg m^2", Range::non_negative(), 0.0);
  r.shaft_tilt_rad = s.angle("shaft_tilt", Range::closed(-0.5, 0.5), 0.0);

  const std::string bm = s.choice("blade_model", {"flap", "flap-lag-torsion"}, "flap");
  r.blade_model =
      bm == "flap" ? rotor::BladeModel::kRigidFlap : rotor::BladeModel::kRigidFlapLagTorsion;
  if (r.blade_model == rotor::BladeModel::kRigidFlapLagTorsion && r.pitch_inertia_kg_m2 <= 0.0) {
    s.fail("pitch_inertia",
           "a positive feathering inertia (kg m^2) for blade_model flap-lag-torsion");
  }
  s.finish();
}

void read_aerodynamics(const Section& s, rotor::AeroOptions& a) {
  a.radial_stations = s.integer("radial_stations", 2, 200, 24);
  if (s.has("stations")) {
    a.user_stations_r_over_R = s.quantity_list("stations", "1", Range{0.0, 1.0, true, false});
  }
  a.azimuth_steps = s.integer("azimuth_steps", 8, 1440, 36);
  const std::string tl = s.choice("tip_loss", {"none", "prandtl", "lift-fade"}, "none");
  a.tip_loss = tl == "prandtl"
                   ? rotor::TipLoss::kPrandtl
                   : (tl == "lift-fade" ? rotor::TipLoss::kLiftFade : rotor::TipLoss::kNone);
  a.lift_fade_start_r_over_R = s.number("lift_fade_start", Range{0.5, 1.0, false, true}, 0.97);
  a.reverse_flow = s.boolean("reverse_flow", true);
  a.radial_flow = s.boolean("radial_flow", true);
  a.linear_lift = s.boolean("linear_lift", false);
  a.small_angles = s.boolean("small_angles", false);
  a.noncirculatory = s.boolean("noncirculatory", false);
  s.finish();
}

void read_inflow(const Section& s, rotor::RotorSpec& r) {
  const std::string m = s.choice("model", {"uniform", "drees", "prescribed"}, "uniform");
  r.inflow_model = m == "uniform" ? rotor::InflowModel::kUniformMomentum
                                  : (m == "drees" ? rotor::InflowModel::kDrees
                                                  : rotor::InflowModel::kPrescribed);
  if (r.inflow_model == rotor::InflowModel::kPrescribed) {
    r.prescribed_lambda_i = s.number("lambda_i", Range::closed(-0.5, 0.5));
  }
  r.induced_power_factor = s.number("induced_power_factor", Range::closed(0.5, 3.0), 1.0);
  s.finish();
}

void read_flight(const Section& s, const rotor::RotorSpec& r, bool free_flight, FlightSpec& f) {
  f.alpha_shaft_rad = s.angle("shaft_angle", Range::closed(-kPi / 2, kPi / 2), 0.0);
  f.phi_shaft_rad = s.angle("shaft_roll", Range::closed(-kPi / 4, kPi / 4), 0.0);
  if (free_flight && (has_angle(s, "shaft_angle"))) {
    s.fail("shaft_angle",
           "no shaft angle in free-flight trim (it is an unknown); use "
           "trim.initial.alpha_shaft for the starting value");
  }
  const bool has_speed = s.has("speed"), has_mu = s.has("mu");
  at_most_one(s, has_speed, "speed", has_mu, "mu");
  const double tip_speed = r.radius_m * r.rotor_speed_rad_s;
  if (has_mu) {
    const double mu = s.number("mu", Range::closed(0.0, 1.0));
    f.mu_given = mu;
    f.airspeed_m_s = free_flight ? mu * tip_speed : mu * tip_speed / std::cos(f.alpha_shaft_rad);
  } else {
    f.airspeed_m_s = s.quantity("speed", "m/s", Range::closed(0.0, 0.8 * 340.294), 0.0);
  }
  f.climb_speed_m_s =
      s.quantity("climb_speed", "m/s", Range::closed(-0.5 * tip_speed, 0.5 * tip_speed), 0.0);
  if (f.climb_speed_m_s != 0.0 && f.airspeed_m_s != 0.0) {
    s.fail("climb_speed",
           "a climb speed only in axial flight (speed 0); in forward flight the "
           "shaft angle sets the flow through the disk");
  }
  s.finish();
}

void read_airframe(const Section& s, const AtmosphereSpec& atm, const rotor::RotorSpec& r,
                   AirframeSpec& a) {
  a.present = true;
  trim::Helicopter& h = a.helicopter;
  const double R = r.radius_m, tip = R * r.rotor_speed_rad_s;
  const double disk = kPi * R * R;
  at_most_one(s, s.has("weight"), "weight", s.has("weight_coefficient"), "weight_coefficient");
  if (s.has("weight_coefficient")) {
    // C_W = W / (ρ A (ΩR)²) (seed 004 Table 1)
    h.weight_N = s.number("weight_coefficient", Range{0.0, 0.05, true, false}) * atm.density_kg_m3 *
                 disk * tip * tip;
  } else {
    h.weight_N = s.quantity("weight", "N", Range::positive());
  }
  at_most_one(s, s.has("drag_area"), "drag_area", s.has("drag_area_ratio"), "drag_area_ratio");
  h.drag_area_m2 = s.has("drag_area_ratio")
                       ? s.number("drag_area_ratio", Range::non_negative()) * R * R  // f / R²
                       : s.quantity("drag_area", "m^2", Range::non_negative(), 0.0);
  at_most_one(s, s.has("hub_height"), "hub_height", s.has("hub_height_ratio"), "hub_height_ratio");
  h.hub_height_m = s.has("hub_height_ratio")
                       ? s.number("hub_height_ratio", Range::closed(-2.0, 2.0)) * R  // h / R
                       : s.quantity("hub_height", "m", Range::closed(-2.0 * R, 2.0 * R), 0.0);
  h.hub_offset_aft_m = s.quantity("hub_offset_aft", "m", Range::closed(-R, R), 0.0);
  h.fuselage_CMx = s.number("fuselage_CMx", {}, 0.0);
  h.fuselage_CMy = s.number("fuselage_CMy", {}, 0.0);
  if (s.has("tail_rotor")) {
    const Section t = s.section("tail_rotor");
    trim::TailRotor tr;
    tr.arm_m = t.quantity("arm", "m", Range::positive());
    tr.height_m = t.quantity("height", "m", Range::closed(-R, R), 0.0);
    if (t.has("radius")) {
      trim::TailRotorModel m;
      m.radius_m = t.quantity("radius", "m", Range::positive());
      m.tip_speed_m_s = t.quantity("tip_speed", "m/s", Range::positive());
      m.solidity = t.number("solidity", Range{0.0, 1.0, true, false});
      m.lift_slope = t.number("lift_slope", Range::positive(), 2.0 * kPi);
      tr.model = m;
    }
    t.finish();
    h.tail_rotor = tr;
  }
  s.finish();
}

void read_controls(const Section& s, rotor::Controls& c) {
  c.theta0_rad = s.angle("theta0", Range::closed(-0.6, 0.8), c.theta0_rad);
  c.theta1c_rad = s.angle("theta1c", Range::closed(-0.6, 0.6), c.theta1c_rad);
  c.theta1s_rad = s.angle("theta1s", Range::closed(-0.6, 0.6), c.theta1s_rad);
}

void read_trim(const Section& s, const AtmosphereSpec& atm, const rotor::RotorSpec& r,
               TrimSpec& t) {
  const std::string type = s.choice("type", {"wind-tunnel", "free-flight"});
  t.kind = type == "wind-tunnel" ? TrimSpec::Kind::kWindTunnel : TrimSpec::Kind::kFreeFlight;
  t.options.method =
      s.choice("method", {"newton-broyden", "seed001-thrust-moment"}, "newton-broyden");
  t.options.tolerance = s.number("tolerance", Range{0.0, 1e-2, true, false}, 1e-8);
  t.options.max_iterations = s.integer("max_iterations", 1, 1000, 50);
  if (t.kind == TrimSpec::Kind::kWindTunnel) {
    const int n = int(s.has("CT")) + int(s.has("CT_over_sigma")) + int(s.has("thrust"));
    if (n != 1)
      s.fail("CT", "exactly one thrust target: 'CT', 'CT_over_sigma' or 'thrust' (a force)");
    if (s.has("CT")) {
      t.thrust_target = trim::ThrustTarget::kCT;
      t.thrust_value = s.number("CT", Range::closed(-0.05, 0.05));
    } else if (s.has("CT_over_sigma")) {
      t.thrust_target = trim::ThrustTarget::kCTOverSigma;
      t.thrust_value = s.number("CT_over_sigma", Range::closed(-0.3, 0.3));
    } else {
      const double tip = r.radius_m * r.rotor_speed_rad_s;
      t.thrust_target = trim::ThrustTarget::kCT;
      t.thrust_value = s.quantity("thrust", "N") /
                       (atm.density_kg_m3 * kPi * r.radius_m * r.radius_m * tip * tip);
    }
    const std::string mt = s.choice("moments", {"zero-flapping", "hub-moments"}, "zero-flapping");
    t.moment_target =
        mt == "zero-flapping" ? trim::MomentTarget::kZeroFlapping : trim::MomentTarget::kHubMoments;
    if (t.moment_target == trim::MomentTarget::kHubMoments) {
      t.pitch_moment_Nm = s.quantity("pitch_moment", "N m", {}, 0.0);
      t.roll_moment_Nm = s.quantity("roll_moment", "N m", {}, 0.0);
    }
  } else {
    t.lateral = s.boolean("lateral", true);
    if (t.options.method != "newton-broyden") {
      s.fail("method",
             "free-flight trim uses method 'newton-broyden' (the seed 001 "
             "thrust-moment iteration is a wind-tunnel method)");
    }
  }
  if (s.has("initial")) {
    const Section init = s.section("initial");
    read_controls(init, t.initial);
    t.initial_alpha_shaft_rad = init.optional_angle("alpha_shaft", Range::closed(-0.6, 0.6));
    init.finish();
  }
  s.finish();
}

void read_response(const Section& s, rotor::ResponseOptions& o) {
  const std::string m =
      s.choice("method", {"harmonic-balance", "time-integration"}, "harmonic-balance");
  o.method = m == "harmonic-balance" ? rotor::ResponseMethod::kHarmonicBalance
                                     : rotor::ResponseMethod::kTimeIntegration;
  o.harmonics = s.integer("harmonics", 0, 64, 0);
  o.tolerance = s.number("tolerance", Range{0.0, 1e-3, true, false}, 1e-10);
  o.max_iterations = s.integer("max_iterations", 1, 500, 40);
  o.steps_per_rev = s.integer("steps_per_rev", 0, 100000, 0);
  o.max_revolutions = s.integer("max_revolutions", 1, 100000, 400);
  s.finish();
}

void read_output(const Section& s, OutputSpec& o) {
  o.histories = s.boolean("histories", true);
  o.airload_map = s.boolean("airload_map", true);
  o.spanwise = s.boolean("spanwise", true);
  s.finish();
}

}  // namespace

CaseSpec read_case(io::CaseFile& file) {
  const Section root = file.root();
  CaseSpec c;
  c.name = root.string("name", std::string("case"));
  c.description = root.string("description", std::string());
  c.analyses = root.string_list("analysis");
  if (c.analyses.empty()) c.analyses = {root.has("trim") ? "trim" : "response"};
  for (const std::string& a : c.analyses) {
    if (a != "trim" && a != "response") {
      root.fail("analysis", fmt::format("analyses from [trim, response], got '{}'", a));
    }
  }
  const bool wants_trim =
      std::find(c.analyses.begin(), c.analyses.end(), "trim") != c.analyses.end();
  if (wants_trim && !root.has("trim")) {
    root.fail("trim", "a 'trim:' section (type wind-tunnel or free-flight) for analysis 'trim'");
  }

  c.atmosphere = read_atmosphere(root.section("atmosphere"));
  read_rotor(root.section("rotor", true), c.atmosphere, c.rotor);
  read_aerodynamics(root.section("aerodynamics"), c.rotor.aero);
  read_inflow(root.section("inflow"), c.rotor);
  if (root.has("trim")) read_trim(root.section("trim"), c.atmosphere, c.rotor, c.trim);
  const bool free_flight = c.trim.kind == TrimSpec::Kind::kFreeFlight;
  read_flight(root.section("flight"), c.rotor, free_flight, c.flight);
  if (root.has("airframe"))
    read_airframe(root.section("airframe"), c.atmosphere, c.rotor, c.airframe);
  if (free_flight && !c.airframe.present) {
    root.fail("airframe",
              "an 'airframe:' section (weight, drag_area, hub_height) for free-flight trim");
  }
  {
    const Section controls = root.section("controls");
    read_controls(controls, c.controls);
    controls.finish();
  }
  if (!root.has("trim") || !root.section("trim").has("initial")) c.trim.initial = c.controls;
  read_response(root.section("response"), c.response);
  read_output(root.section("output"), c.output);
  root.finish();
  file.finish_all();  // sections present in the file that no reader opened

  // Physics-level validation (RotorModel checks the rest and names the field).
  if (c.flight.airspeed_m_s < 0.0) root.fail("flight", "a non-negative speed");
  c.understood = file.understood();
  return c;
}

}  // namespace rotordyn::spec
