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

// ---- rotor.structure: the elastic blade -------------------------------------------------

// Reads dimensional (SI, units allowed) or seed 002 nondimensional numbers (× factor).
struct StructureUnits {
  bool nondimensional = false;
  double R = 1.0, omega = 1.0, m0 = 1.0;
  double length() const { return R; }
  double mass() const { return m0; }
  double bending() const { return m0 * omega * omega * R * R * R * R; }  // m0 Ω² R⁴
  double axial() const { return m0 * omega * omega * R * R; }            // m0 Ω² R²
  double spring() const { return m0 * omega * omega * R * R * R; }       // m0 Ω² R³
  double damper() const { return m0 * omega * R * R * R; }               // m0 Ω R³

  std::optional<double> get(const Section& s, std::string_view key, std::string_view si_unit,
                            double factor, Range range) const {
    if (!s.has(key)) return std::nullopt;
    if (nondimensional) return s.number(key, range) * factor;
    return s.quantity(key, si_unit, range);
  }
  double need(const Section& s, std::string_view key, std::string_view si_unit, double factor,
              Range range) const {
    if (!s.has(key)) {
      s.fail(key, nondimensional
                      ? fmt::format("'{}' (a nondimensional number, {})", key, hint(si_unit))
                      : fmt::format("'{}' (a quantity in {} or with a unit)", key, si_unit));
    }
    return *get(s, key, si_unit, factor, range);
  }
  static std::string hint(std::string_view si_unit) {
    if (si_unit == "kg/m") return "mass per length / m0";
    if (si_unit == "N m^2") return "stiffness / (m0 Ω² R⁴)";
    if (si_unit == "N") return "EA / (m0 Ω² R²)";
    if (si_unit == "m") return "length / R";
    if (si_unit == "m^2") return "length² / R²";
    return "see docs/case-files.md";
  }
};

// One chordwise offset: `key` (a length, positive toward the leading edge) or `key_chord`
// (a fraction of the section chord).
double read_offset(const Section& s, const StructureUnits& u, const std::string& key,
                   std::optional<double> chord_m) {
  const std::string kc = key + "_chord";
  at_most_one(s, s.has(key), key, s.has(kc), kc);
  if (s.has(kc)) {
    if (!chord_m) s.fail(kc, "a 'chord' on this row for an offset given as a fraction of chord");
    return s.number(kc, Range::closed(-1.0, 1.0)) * *chord_m;
  }
  return u.get(s, key, "m", u.length(), {}).value_or(0.0);
}

// A radius of gyration `key` (length) or `key_sq` (its square).
double read_gyration(const Section& s, const StructureUnits& u, const std::string& key) {
  const std::string ks = key + "_sq";
  at_most_one(s, s.has(key), key, s.has(ks), ks);
  if (s.has(ks))
    return std::sqrt(*u.get(s, ks, "m^2", u.length() * u.length(), Range::non_negative()));
  return u.get(s, key, "m", u.length(), Range::non_negative()).value_or(0.0);
}

// Section properties of one element or station row (length/r are read by the caller).
blade::BeamSection read_section_row(const Section& s, const StructureUnits& u) {
  blade::BeamSection b;
  b.mass_kg_m = u.need(s, "mass", "kg/m", u.mass(), Range::positive());
  b.ei_flap_Nm2 = u.need(s, "ei_flap", "N m^2", u.bending(), Range::positive());
  b.ei_lag_Nm2 = u.need(s, "ei_lag", "N m^2", u.bending(), Range::positive());
  b.gj_Nm2 = u.need(s, "gj", "N m^2", u.bending(), Range::positive());
  b.ea_N = u.need(s, "ea", "N", u.axial(), Range::positive());
  const std::optional<double> chord = u.get(s, "chord", "m", u.length(), Range::positive());
  b.cg_offset_m = read_offset(s, u, "cg_offset", chord);
  b.tension_axis_offset_m = read_offset(s, u, "tension_axis_offset", chord);
  b.ac_offset_m = read_offset(s, u, "ac_offset", chord);
  b.km1_m = read_gyration(s, u, "km1");
  b.km2_m = read_gyration(s, u, "km2");
  if (b.km2_m * b.km2_m < b.cg_offset_m * b.cg_offset_m) {
    s.fail(s.has("km2_sq") ? "km2_sq" : "km2",
           fmt::format("k_m2 >= |c.g. offset| (radii of gyration are about the elastic axis; "
                       "here k_m2 = {:.6g} m < |e_g| = {:.6g} m; data about the c.g. need "
                       "e_g² added to k_m2²)",
                       b.km2_m, std::abs(b.cg_offset_m)));
  }
  if (b.km1_m * b.km1_m + b.km2_m * b.km2_m <= 0.0)
    s.fail("km2", "a radius of gyration k_m1 or k_m2 > 0 (torsional inertia m k_m²)");
  b.pitch_rad = s.angle("twist", Range::closed(-kPi / 2, kPi / 2), 0.0);
  return b;
}

double lerp_section_value(double a, double b, double t) {
  return a + (b - a) * t;
}

blade::BeamSection interpolate_sections(const blade::BeamSection& a, const blade::BeamSection& b,
                                        double t) {
  blade::BeamSection o = a;
  o.mass_kg_m = lerp_section_value(a.mass_kg_m, b.mass_kg_m, t);
  o.ei_flap_Nm2 = lerp_section_value(a.ei_flap_Nm2, b.ei_flap_Nm2, t);
  o.ei_lag_Nm2 = lerp_section_value(a.ei_lag_Nm2, b.ei_lag_Nm2, t);
  o.gj_Nm2 = lerp_section_value(a.gj_Nm2, b.gj_Nm2, t);
  o.ea_N = lerp_section_value(a.ea_N, b.ea_N, t);
  o.cg_offset_m = lerp_section_value(a.cg_offset_m, b.cg_offset_m, t);
  o.tension_axis_offset_m = lerp_section_value(a.tension_axis_offset_m, b.tension_axis_offset_m, t);
  o.ac_offset_m = lerp_section_value(a.ac_offset_m, b.ac_offset_m, t);
  o.km1_m = lerp_section_value(a.km1_m, b.km1_m, t);
  o.km2_m = lerp_section_value(a.km2_m, b.km2_m, t);
  o.km2_m = std::max(o.km2_m, std::abs(o.cg_offset_m));  // k_m2 ≥ |e_g| holds at both ends
  o.pitch_rad = lerp_section_value(a.pitch_rad, b.pitch_rad, t);
  return o;
}

void read_structure_root(const Section& s, const StructureUnits& u, double R, blade::BeamBlade& b) {
  const std::string type = s.choice("type", {"hingeless", "articulated", "teetering"});
  b.root.type = type == "hingeless"     ? blade::BeamRootType::kHingeless
                : type == "articulated" ? blade::BeamRootType::kArticulated
                                        : blade::BeamRootType::kTeetering;
  at_most_one(s, s.has("radius"), "radius", s.has("radius_r"), "radius_r");
  b.root_radius_m = s.has("radius_r") ? s.number("radius_r", Range{0.0, 0.5, false, false}) * R
                                      : u.get(s, "radius", "m", u.length(),
                                              u.nondimensional ? Range::closed(0.0, 0.5)
                                                               : Range::closed(0.0, 0.5 * R))
                                            .value_or(0.0);
  const bool articulated = b.root.type == blade::BeamRootType::kArticulated;
  const bool hingeless = b.root.type == blade::BeamRootType::kHingeless;
  auto only_if = [&](const char* key, bool allowed, const char* what) {
    if (s.has(key) && !allowed)
      s.fail(key, fmt::format("no '{}' on a {} root ({})", key, type, what));
  };
  only_if("flap_spring", !hingeless, "it acts on the flap hinge or teeter hinge");
  only_if("lag_spring", articulated, "only an articulated root has a lag hinge");
  only_if("lag_damper", articulated, "only an articulated root has a lag hinge");
  only_if("pitch_spring", !hingeless, "a hingeless root is clamped in pitch");
  only_if("pitch_flap_coupling", !hingeless, "it needs a flap hinge and a pitch link");
  only_if("delta3", !hingeless, "it needs a flap hinge and a pitch link");
  b.root.flap_spring_Nm_rad =
      u.get(s, "flap_spring", "N m/rad", u.spring(), Range::non_negative()).value_or(0.0);
  b.root.lag_spring_Nm_rad =
      u.get(s, "lag_spring", "N m/rad", u.spring(), Range::non_negative()).value_or(0.0);
  b.root.pitch_spring_Nm_rad =
      u.get(s, "pitch_spring", "N m/rad", u.spring(), Range::non_negative()).value_or(0.0);
  b.root.lag_damper_Nms_rad =
      u.get(s, "lag_damper", "N m s/rad", u.damper(), Range::non_negative()).value_or(0.0);
  at_most_one(s, s.has("pitch_flap_coupling"), "pitch_flap_coupling", has_angle(s, "delta3"),
              "delta3");
  if (has_angle(s, "delta3")) {
    b.root.pitch_flap_coupling = std::tan(s.angle("delta3", Range::closed(-1.3, 1.3)));
  } else {
    b.root.pitch_flap_coupling = s.number("pitch_flap_coupling", Range::closed(-5.0, 5.0), 0.0);
  }
  if (!hingeless && b.root.pitch_spring_Nm_rad <= 0.0) {
    s.fail("pitch_spring",
           fmt::format("a pitch_spring > 0 on a {} root (the pitch bearing is otherwise free and "
                       "the blade has a zero-frequency rigid pitch mode)",
                       type));
  }
  s.finish();
}

void read_damage(const Section& st, int num_blades, double R, StructureSpec& spec) {
  spec.modifiers.assign(num_blades, {});
  for (const Section& d : st.section_list("damage")) {
    const int k = d.integer("blade", 1, num_blades, 1);
    blade::SpanModifier m;
    m.r_start_m = d.number("r_start", Range::closed(0.0, 1.0)) * R;
    m.r_end_m = d.number("r_end", Range::closed(0.0, 1.0), 1.0) * R;
    if (!(m.r_end_m > m.r_start_m)) d.fail("r_end", "r_end > r_start (both r/R)");
    if (m.r_start_m < spec.blade.root_radius_m - 1e-9 * R) {
      d.fail("r_start",
             fmt::format("r_start >= the blade root r/R = {:.6g}", spec.blade.root_radius_m / R));
    }
    const Section sc = d.section("scale", true);
    const Range f = Range::non_negative();
    m.scale.mass = sc.number("mass", Range::positive(), 1.0);
    m.scale.ei_flap = sc.number("ei_flap", Range::positive(), 1.0);
    m.scale.ei_lag = sc.number("ei_lag", Range::positive(), 1.0);
    m.scale.gj = sc.number("gj", Range::positive(), 1.0);
    m.scale.ea = sc.number("ea", Range::positive(), 1.0);
    m.scale.cg_offset = sc.number("cg_offset", f, 1.0);
    m.scale.tension_axis_offset = sc.number("tension_axis_offset", f, 1.0);
    m.scale.ac_offset = sc.number("ac_offset", f, 1.0);
    m.scale.km1 = sc.number("km1", f, 1.0);
    m.scale.km2 = sc.number("km2", f, 1.0);
    sc.finish();
    m.centrifugal_mass =
        d.choice("centrifugal_mass", {"modified", "undamaged"}, "modified") == "undamaged"
            ? blade::CentrifugalMass::kUndamaged
            : blade::CentrifugalMass::kModified;
    spec.modifiers[k - 1].push_back(m);
    d.finish();
  }
}

// Precone, sweep and droop of the elastic axis (docs/theory/beam-element.md, "Precone, sweep
// and droop"): `precone` (angle), `sweep: {radius | radius_r, angle}`, `droop: {…}`; a kink
// radius is the spanwise coordinate of an element boundary strictly inside the blade.
void read_structure_geometry(const Section& s, const StructureUnits& u, double R,
                             blade::BeamBlade& b) {
  const bool teetering = b.root.type == blade::BeamRootType::kTeetering;
  const Range half_pi = Range::closed(-kPi / 2 + 1e-9, kPi / 2 - 1e-9);
  if (has_angle(s, "precone")) {
    if (teetering)
      s.fail("precone", "no precone on a teetering root (hingeless or articulated only)");
    b.precone_rad = s.angle("precone", half_pi);
  }
  std::vector<double> nodes;  // element boundaries strictly between root and tip
  double r_node = b.root_radius_m;
  for (std::size_t e = 0; e + 1 < b.elements.size(); ++e) {
    r_node += b.elements[e].length_m;
    nodes.push_back(r_node);
  }
  for (const char* key : {"sweep", "droop"}) {
    if (!s.has(key)) continue;
    if (teetering)
      s.fail(key, fmt::format("no {} on a teetering root (hingeless or articulated only)", key));
    const Section k = s.section(key);
    at_most_one(k, k.has("radius"), "radius", k.has("radius_r"), "radius_r");
    if (!k.has("radius") && !k.has("radius_r"))
      k.fail("radius", "'radius' (quantity, spanwise coordinate of the kink) or 'radius_r' (r/R)");
    const double radius_m = k.has("radius_r")
                                ? k.number("radius_r", Range{0.0, 1.0, false, false}) * R
                                : *u.get(k, "radius", "m", u.length(), Range::positive());
    const auto at = std::find_if(nodes.begin(), nodes.end(),
                                 [&](double x) { return std::abs(x - radius_m) <= 1e-6 * R; });
    if (at == nodes.end()) {
      std::string list;
      for (double x : nodes) list += fmt::format("{}{:.6g}", list.empty() ? "" : ", ", x / R);
      k.fail(k.has("radius_r") ? "radius_r" : "radius",
             fmt::format("a kink radius at an element boundary inside the blade (r/R = {:.6g} "
                         "given; boundaries at r/R = {})",
                         radius_m / R, list.empty() ? "none" : list));
    }
    blade::BeamKink kink;
    kink.radius_m = *at;
    const double angle = k.angle("angle", half_pi);
    (std::string_view(key) == "sweep" ? kink.sweep_rad : kink.droop_rad) = angle;
    b.kinks.push_back(kink);
    k.finish();
  }
}

void read_structure(const Section& s, const rotor::RotorSpec& r, StructureSpec& spec) {
  spec.present = true;
  const double R = r.radius_m;
  StructureUnits u;
  u.nondimensional = s.choice("units", {"si", "nondimensional"}, "si") == "nondimensional";
  u.R = R;
  u.omega = r.rotor_speed_rad_s;
  spec.nondimensional = u.nondimensional;
  if (u.nondimensional) {
    u.m0 = s.quantity("reference_mass_per_length", "kg/m", Range::positive());
    spec.reference_mass_kg_m = u.m0;
  } else if (s.has("reference_mass_per_length")) {
    s.fail("reference_mass_per_length",
           "no reference mass with units: si (m0 scales nondimensional input only)");
  }
  blade::BeamBlade& b = spec.blade;
  read_structure_root(s.section("root", true), u, R, b);
  const double collective = s.angle("collective", Range::closed(-0.6, 0.8), 0.0);
  at_most_one(s, s.has("elements"), "elements", s.has("stations"), "stations");
  if (s.has("elements")) {
    const bool tip_first =
        s.choice("order", {"root-to-tip", "tip-to-root"}, "root-to-tip") == "tip-to-root";
    double total = 0.0;
    for (const Section& row : s.section_list("elements", true)) {
      blade::BeamSection e = read_section_row(row, u);
      e.length_m = u.need(row, "length", "m", u.length(), Range::positive());
      total += e.length_m;
      b.elements.push_back(e);
      row.finish();
    }
    if (tip_first) std::reverse(b.elements.begin(), b.elements.end());
    if (std::abs(b.root_radius_m + total - R) > 1e-6 * R) {
      s.fail("elements",
             fmt::format("element lengths that reach the tip: root at r/R = {:.6g} plus lengths "
                         "{:.6g} R gives r/R = {:.6g}, not 1 (shorten or lengthen the root "
                         "element when moving the hinge)",
                         b.root_radius_m / R, total / R, (b.root_radius_m + total) / R));
    }
  } else if (s.has("stations")) {
    std::vector<double> rs;
    std::vector<blade::BeamSection> rows;
    for (const Section& row : s.section_list("stations", true)) {
      const double x = row.number("r", Range::closed(0.0, 1.0));
      if (!rs.empty() && !(x > rs.back())) row.fail("r", "stations r/R increasing strictly");
      rs.push_back(x);
      rows.push_back(read_section_row(row, u));
      row.finish();
    }
    const int n = s.integer("element_count", 1, 200, 10);
    const double r0 = b.root_radius_m / R, dl = (1.0 - r0) / n;
    for (int e = 0; e < n; ++e) {
      // Properties at the element midpoint, linear between stations, constant beyond the ends.
      const double x = r0 + (e + 0.5) * dl;
      std::size_t j = 0;
      while (j + 1 < rs.size() && rs[j + 1] < x) ++j;
      blade::BeamSection sec;
      if (rs.size() == 1 || x <= rs.front()) {
        sec = rows.front();
      } else if (x >= rs.back()) {
        sec = rows.back();
      } else {
        sec = interpolate_sections(rows[j], rows[j + 1], (x - rs[j]) / (rs[j + 1] - rs[j]));
      }
      sec.length_m = dl * R;
      b.elements.push_back(sec);
    }
  } else {
    s.fail("elements",
           "'elements' (list of {length, mass, ei_flap, ...}) or 'stations' "
           "(list of {r, mass, ei_flap, ...}) describing the blade sections");
  }
  if (s.has("element_count") && !s.has("stations"))
    s.fail("element_count", "element_count only with 'stations' (elements are listed)");
  for (blade::BeamSection& e : b.elements) e.pitch_rad += collective;
  read_structure_geometry(s, u, R, b);
  read_damage(s, r.num_blades, R, spec);
  s.finish();
}

void read_modes(const Section& s, ModesSpec& m) {
  m.method = s.choice("method", {"finite_element", "myklestad"}, "finite_element");
  m.method_location = s.location(s.has("method") ? "method" : "");
  if (m.method == "myklestad") {
    m.stations = s.integer("stations", 2, 5000, 60);  // segments; each element gets >= 1
    m.stations_location = s.location(s.has("stations") ? "stations" : "");
  } else if (s.has("stations")) {
    s.fail("stations", "'stations' only with method: myklestad (the number of segments)");
  }
  m.count = s.integer("count", 1, 200, 10);
  if (s.has("select")) {
    const Section sel = s.section("select");
    const bool by_type =
        sel.has("flap") || sel.has("lag") || sel.has("torsion") || sel.has("axial");
    const int forms = int(sel.has("count")) + int(sel.has("max_frequency_per_rev")) + int(by_type);
    if (forms != 1) {
      sel.fail("count",
               "exactly one selection: 'count' (lowest n modes), 'max_frequency_per_rev', or "
               "per type 'flap', 'lag', 'torsion', 'axial' (lowest n of each)");
    }
    if (sel.has("count")) {
      m.selection = ModesSpec::Selection::kCount;
      m.select_count = sel.integer("count", 1, m.count);
    } else if (sel.has("max_frequency_per_rev")) {
      m.selection = ModesSpec::Selection::kMaxFrequency;
      m.select_max_per_rev = sel.number("max_frequency_per_rev", Range::positive());
    } else {
      m.selection = ModesSpec::Selection::kByType;
      const char* names[4] = {"flap", "lag", "torsion", "axial"};
      for (int k = 0; k < 4; ++k) m.select_by_type[k] = sel.integer(names[k], 0, m.count, 0);
    }
    sel.finish();
  } else {
    m.select_count = std::min(5, m.count);
  }
  m.shapes = s.boolean("shapes", true);
  const Section fan = s.section("fan_plot");
  m.fan_plot = fan.boolean("enabled", true);
  m.fan_max_speed_ratio = fan.number("max_speed_ratio", Range{0.0, 3.0, true, false}, 1.2);
  m.fan_speeds = fan.integer("speeds", 2, 1000, 25);
  m.fan_per_rev_lines = fan.integer("per_rev_lines", 0, 100, 0);
  fan.finish();
  s.finish();
}

void read_rotor(const Section& s, const AtmosphereSpec& atm, rotor::RotorSpec& r,
                StructureSpec& structure) {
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
  if (s.has("structure")) read_structure(s.section("structure"), r, structure);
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

void read_flight(const Section& s, const rotor::RotorSpec& r, bool free_flight, bool propulsive,
                 FlightSpec& f) {
  f.alpha_shaft_rad = s.angle("shaft_angle", Range::closed(-kPi / 2, kPi / 2), 0.0);
  if (propulsive) {
    f.flight_path_rad = s.angle("flight_path", Range::closed(-kPi / 6, kPi / 6), 0.0);
  } else if (has_angle(s, "flight_path")) {
    s.fail("flight_path", "a flight-path angle only with trim.type: propulsive");
  }
  f.phi_shaft_rad = s.angle("shaft_roll", Range::closed(-kPi / 4, kPi / 4), 0.0);
  if (free_flight && (has_angle(s, "shaft_angle"))) {
    s.fail("shaft_angle", propulsive ? "no shaft angle in propulsive trim (alpha_s is one of its "
                                       "unknowns, seed 002 Eq. 4)"
                                     : "no shaft angle in free-flight trim (it is an unknown); use "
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
  const std::string type = s.choice("type", {"wind-tunnel", "free-flight", "propulsive"});
  t.kind = type == "wind-tunnel" ? TrimSpec::Kind::kWindTunnel : TrimSpec::Kind::kFreeFlight;
  t.options.method = s.choice("method",
                              {"auto", "newton-broyden", "harmonic-balance", "parallel-shooting",
                               "autopilot", "seed001-thrust-moment"},
                              "auto");
  t.options.tolerance = s.number("tolerance", Range{0.0, 1e-2, true, false}, 1e-8);
  t.options.max_iterations = s.integer("max_iterations", 1, 1000, 50);
  t.options.max_revolutions = s.integer("max_revolutions", 1, 100000, 200);
  t.compare = s.string_list("compare");
  for (const std::string& m : t.compare) {
    static const std::vector<std::string> known = {"conventional",      "sequential-shooting",
                                                   "parallel-shooting", "harmonic-balance",
                                                   "autopilot",         "newton-broyden"};
    if (std::find(known.begin(), known.end(), m) == known.end())
      s.fail("compare", fmt::format("trim methods from [conventional, sequential-shooting, "
                                    "parallel-shooting, harmonic-balance, autopilot, "
                                    "newton-broyden], got '{}'",
                                    m));
  }
  t.options.autopilot_gain = s.number("autopilot_gain", Range{0.0, 1.5, false, true}, 0.7);
  // Continuation in airspeed when the direct wind-tunnel solve fails (docs/theory/trim.md).
  t.options.airspeed_continuation = s.boolean("airspeed_continuation", true);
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
    if (!t.compare.empty())
      s.fail("compare", "'compare' with wind-tunnel trim (the methods it compares trim a rotor)");
    t.lateral = s.boolean("lateral", true);
    if (t.options.method != "newton-broyden" && t.options.method != "auto") {
      s.fail("method",
             "free-flight trim uses method 'newton-broyden' or 'auto' (harmonic-balance, "
             "parallel-shooting, autopilot and the seed 001 thrust-moment iteration are "
             "wind-tunnel methods)");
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
      s.choice("method", {"harmonic-balance", "time-integration", "shooting"}, "harmonic-balance");
  o.method = m == "harmonic-balance"   ? rotor::ResponseMethod::kHarmonicBalance
             : m == "time-integration" ? rotor::ResponseMethod::kTimeIntegration
                                       : rotor::ResponseMethod::kShooting;
  o.harmonics = s.integer("harmonics", 0, 64, 0);
  o.tolerance = s.number("tolerance", Range{0.0, 1e-3, true, false}, 1e-10);
  o.max_iterations = s.integer("max_iterations", 1, 500, 40);
  o.steps_per_rev = s.integer("steps_per_rev", 0, 100000, 0);
  o.max_revolutions = s.integer("max_revolutions", 1, 100000, 400);
  // Anderson acceleration of time marching (docs/theory/periodic-response.md); 0 = plain.
  // Default 5, as rotor::ResponseOptions (docs/theory/trim.md, the method study).
  o.anderson_depth = s.integer("anderson_depth", 0, 20, 5);
  s.finish();
}

void read_output(const Section& s, OutputSpec& o) {
  o.histories = s.boolean("histories", true);
  o.airload_map = s.boolean("airload_map", true);
  o.spanwise = s.boolean("spanwise", true);
  s.finish();
}

}  // namespace

blade::BeamBlade StructureSpec::blade_for(int k) const {
  if (!blade_modified(k)) return blade;
  return blade::apply_modifiers(blade, modifiers[k]);
}

bool StructureSpec::blade_modified(int k) const {
  return k >= 0 && k < static_cast<int>(modifiers.size()) && !modifiers[k].empty();
}

void read_stability(const Section& s, StabilitySpec& o) {
  o.method = s.choice("method", {"integrated", "hsu"}, "integrated");
  o.steps = s.integer("steps", 4, 100000, 52);
  o.series_order = s.integer("series_order", 0, 20, 4);
  o.tolerance = s.number("tolerance", Range{0.0, 1e-3, false, true}, 1e-10);
  s.finish();
}

namespace {

// A flight-dynamics case (issue 7): `vehicle:` instead of `rotor:`. Each analysis needs the
// ones before it in flight_analysis_names() that produce its input.
// `aeroelastic:`, `damage:`, `helicopter:` and a propulsive `trim:` (docs/case-files.md). The
// seed 002 damage of `damage.case` is added to the blade's structural modifiers, so the `modes`
// analysis sees it too; its aerodynamic part is applied by the elastic rotor.
void read_aeroelastic_sections(const Section& root, CaseSpec& c) {
  const bool propulsive =
      root.has("trim") && root.section("trim").choice(
                              "type", {"wind-tunnel", "free-flight", "propulsive"}) == "propulsive";
  if (!root.has("aeroelastic")) {
    for (const char* key : {"damage", "helicopter"})
      if (root.has(key))
        root.fail(key, fmt::format("a '{}:' section only with an 'aeroelastic:' section (the "
                                   "elastic-blade rotor)",
                                   key));
    if (propulsive)
      root.section("trim").fail("type",
                                "trim type 'propulsive' with an 'aeroelastic:' section (the "
                                "coupled trim of the elastic rotor, seed 002)");
    return;
  }
  if (!c.structure.present) {
    root.section("rotor", true)
        .fail("structure",
              "a 'rotor.structure:' section (the elastic blade) for the 'aeroelastic:' model");
  }
  const double R = c.rotor.radius_m;
  read_aeroelastic(root, c.rotor.num_blades, c.structure.blade.root_radius_m / R, c.aeroelastic);
  if (propulsive) {
    c.trim.kind = TrimSpec::Kind::kPropulsive;
    const Section t = root.section("trim");
    read_propulsive_trim(t, c.aeroelastic);  // starts from the rigid-flap trim (seed 002 step 1)
    t.finish();
    if (!root.has("helicopter"))
      root.fail("helicopter",
                "a 'helicopter:' section (weight, fuselage, hub position, tail_rotor) for "
                "trim type 'propulsive'");
    c.aeroelastic.helicopter = read_helicopter(root.section("helicopter"), R);
  } else if (root.has("helicopter")) {
    root.fail("helicopter", "a 'helicopter:' section only with trim type 'propulsive'");
  }
  const DamageCaseSpec& d = c.aeroelastic.damage;
  if (d.active()) {
    c.structure.modifiers.resize(static_cast<std::size_t>(c.rotor.num_blades));
    c.structure.modifiers[static_cast<std::size_t>(d.blade - 1)].push_back(
        blade::seed002_damage(R, d.outboard_fraction, d.centrifugal_mass));
  }
}

// What the elastic rotor does not do (each refused with the key to change).
void check_aeroelastic_case(const Section& root, const CaseSpec& c) {
  if (std::find(c.analyses.begin(), c.analyses.end(), "stability") != c.analyses.end())
    root.fail("analysis",
              "no 'stability' analysis with 'aeroelastic:' (Floquet analysis is of the "
              "rigid-blade model: remove the aeroelastic section or the analysis)");
  if (c.trim.kind == TrimSpec::Kind::kFreeFlight)
    root.section("trim").fail("type",
                              "with 'aeroelastic:', trim type 'propulsive' (seed 002 coupled "
                              "trim) or 'wind-tunnel'");
  if (c.trim.kind == TrimSpec::Kind::kWindTunnel) {
    const Section t = root.section("trim");
    if (c.trim.moment_target != trim::MomentTarget::kZeroFlapping)
      t.fail("moments", "'zero-flapping' for the elastic rotor's wind-tunnel trim");
    if (c.trim.options.method != "auto" && c.trim.options.method != "newton-broyden")
      t.fail("method", "'auto' or 'newton-broyden' for the elastic rotor's wind-tunnel trim");
    if (!c.trim.compare.empty())
      t.fail("compare", "no trim-method comparison with the elastic rotor (rigid rotor only)");
  }
}

void read_flight_case(const Section& root, CaseSpec& c) {
  const auto& allowed = flight_analysis_names();
  if (c.analyses.empty()) c.analyses = {"trim"};
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  const auto wants = [&](const char* a) {
    return std::find(c.analyses.begin(), c.analyses.end(), a) != c.analyses.end();
  };
  for (const std::string& a : c.analyses) {
    if (std::find(allowed.begin(), allowed.end(), a) == allowed.end())
      root.fail("analysis", fmt::format("flight-dynamics analyses from [{}], got '{}'", list, a));
  }
  const std::pair<const char*, const char*> needs[] = {{"linear-model", "trim"},
                                                       {"reduction", "linear-model"},
                                                       {"split", "linear-model"},
                                                       {"lqr", "linear-model"},
                                                       {"simulation", "trim"}};
  for (const auto& [a, b] : needs) {
    if (wants(a) && !wants(b))
      root.fail("analysis", fmt::format("'{}' together with '{}' (it works on its result)", b, a));
  }
  for (const char* rotor_key :
       {"rotor", "controls", "response", "airframe", "modes", "stability"}) {
    if (root.has(rotor_key)) {
      root.fail(rotor_key, fmt::format("no '{}:' in a flight-dynamics case (the 'vehicle:' "
                                       "section describes the helicopter)",
                                       rotor_key));
    }
  }
  c.atmosphere = read_atmosphere(root.section("atmosphere"));
  c.vehicle = read_vehicle_case(root, c.analyses, c.atmosphere.density_kg_m3,
                                c.atmosphere.speed_of_sound_m_s);
  root.finish();
}

}  // namespace

rotor::OperatingPoint operating_point(const CaseSpec& s) {
  rotor::OperatingPoint op;
  op.airspeed_m_s = s.flight.airspeed_m_s;
  op.alpha_shaft_rad = s.flight.alpha_shaft_rad;
  op.phi_shaft_rad = s.flight.phi_shaft_rad;
  op.climb_speed_m_s = s.flight.climb_speed_m_s;
  op.density_kg_m3 = s.atmosphere.density_kg_m3;
  op.speed_of_sound_m_s = s.atmosphere.speed_of_sound_m_s;
  return op;
}

CaseSpec read_case(io::CaseFile& file) {
  const Section root = file.root();
  CaseSpec c;
  c.name = root.string("name", std::string("case"));
  c.description = root.string("description", std::string());
  c.analyses = root.string_list("analysis");
  if (root.has("vehicle")) {
    read_flight_case(root, c);
    file.finish_all();
    c.understood = file.understood();
    return c;
  }
  if (c.analyses.empty()) c.analyses = {root.has("trim") ? "trim" : "response"};
  for (const std::string& a : c.analyses) {
    if (a != "trim" && a != "response" && a != "modes" && a != "stability") {
      root.fail("analysis",
                fmt::format("analyses from [trim, response, modes, stability], got '{}'", a));
    }
  }
  const bool wants_trim =
      std::find(c.analyses.begin(), c.analyses.end(), "trim") != c.analyses.end();
  if (wants_trim && !root.has("trim")) {
    root.fail("trim", "a 'trim:' section (type wind-tunnel or free-flight) for analysis 'trim'");
  }

  c.atmosphere = read_atmosphere(root.section("atmosphere"));
  read_rotor(root.section("rotor", true), c.atmosphere, c.rotor, c.structure);
  const bool wants_modes =
      std::find(c.analyses.begin(), c.analyses.end(), "modes") != c.analyses.end();
  if (wants_modes && !c.structure.present) {
    root.section("rotor", true)
        .fail("structure",
              "a 'rotor.structure:' section (root, elements or stations) for analysis 'modes'");
  }
  if (root.has("modes") && !wants_modes)
    root.fail("modes", "a 'modes:' section only with 'modes' in 'analysis:'");
  read_modes(root.section("modes"), c.modes);
  const bool wants_stability =
      std::find(c.analyses.begin(), c.analyses.end(), "stability") != c.analyses.end();
  if (root.has("stability") && !wants_stability)
    root.fail("stability", "a 'stability:' section only with 'stability' in 'analysis:'");
  read_stability(root.section("stability"), c.stability);
  read_aerodynamics(root.section("aerodynamics"), c.rotor.aero);
  read_inflow(root.section("inflow"), c.rotor);
  read_aeroelastic_sections(root, c);
  const bool propulsive = c.trim.kind == TrimSpec::Kind::kPropulsive;
  if (root.has("trim") && !propulsive)
    read_trim(root.section("trim"), c.atmosphere, c.rotor, c.trim);
  const bool free_flight = c.trim.kind == TrimSpec::Kind::kFreeFlight || propulsive;
  read_flight(root.section("flight"), c.rotor, free_flight, propulsive, c.flight);
  if (c.aeroelastic.present) check_aeroelastic_case(root, c);
  if (root.has("airframe"))
    read_airframe(root.section("airframe"), c.atmosphere, c.rotor, c.airframe);
  if (c.trim.kind == TrimSpec::Kind::kFreeFlight && !c.airframe.present) {
    root.fail("airframe",
              "an 'airframe:' section (weight, drag_area, hub_height) for free-flight trim");
  }
  {
    const Section controls = root.section("controls");
    read_controls(controls, c.controls);
    controls.finish();
  }
  if (!root.has("trim") || !root.section("trim").has("initial")) c.trim.initial = c.controls;
  if (c.aeroelastic.present && root.has("response"))
    root.fail("response",
              "no 'response:' section with 'aeroelastic:' (the elastic rotor's response options "
              "are aeroelastic.response)");
  read_response(root.section("response"), c.response);
  if (c.trim.options.method == "harmonic-balance" &&
      c.response.method != rotor::ResponseMethod::kHarmonicBalance)
    root.section("trim").fail("method",
                              "'harmonic-balance' trim with the harmonic-balance response method "
                              "(response.method: harmonic-balance); with time integration use "
                              "newton-broyden or auto");
  read_output(root.section("output"), c.output);
  root.finish();
  file.finish_all();  // sections present in the file that no reader opened

  // Physics-level validation (RotorModel checks the rest and names the field).
  if (c.flight.airspeed_m_s < 0.0) root.fail("flight", "a non-negative speed");
  c.understood = file.understood();
  return c;
}

}  // namespace rotordyn::spec
