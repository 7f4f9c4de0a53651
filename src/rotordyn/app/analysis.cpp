#include "rotordyn/app/analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <ostream>

#include <fmt/format.h>

#include "rotordyn/app/trim_json.hpp"
#include "rotordyn/trim/first_harmonic.hpp"
#include "rotordyn/trim/seed001.hpp"

namespace rotordyn::app {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;

bool has_analysis(const spec::CaseSpec& s, const char* name) {
  return std::find(s.analyses.begin(), s.analyses.end(), name) != s.analyses.end();
}

nlohmann::json loads_json(const rotor::HubLoads& h) {
  return {{"Fx_N", h.Fx_N},   {"Fy_N", h.Fy_N},   {"Fz_N", h.Fz_N},
          {"Mx_Nm", h.Mx_Nm}, {"My_Nm", h.My_Nm}, {"Mz_Nm", h.Mz_Nm}};
}

const char* kComponents[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
const char* kComponentUnits[6] = {"N", "N", "N", "N m", "N m", "N m"};

// Harmonic list {n, component, cos, sin, magnitude}, n ≥ 1 (docs/results.md).
nlohmann::json harmonics_json(const std::array<std::vector<rotor::Harmonic>, 6>& h,
                              double relative_floor) {
  nlohmann::json list = nlohmann::json::array();
  for (int c = 0; c < 6; ++c) {
    double scale = 0.0;
    for (const rotor::Harmonic& x : h[c]) scale = std::max(scale, std::hypot(x.cos, x.sin));
    for (const rotor::Harmonic& x : h[c]) {
      if (x.n == 0) continue;
      const double mag = std::hypot(x.cos, x.sin);
      if (relative_floor > 0.0 && mag <= relative_floor * scale) continue;
      list.push_back({{"n", x.n},
                      {"component", kComponents[c]},
                      {"cos", x.cos},
                      {"sin", x.sin},
                      {"magnitude", mag}});
    }
  }
  return list;
}

}  // namespace

namespace {

const char* kFieldNames[6] = {"u", "v", "v_slope", "w", "w_slope", "phi"};
const char* kFieldUnits[6] = {"m/kg^0.5", "m/kg^0.5", "1/kg^0.5",
                              "m/kg^0.5", "1/kg^0.5", "rad/kg^0.5"};

// results.json `modes` and the mode-shape and fan-plot CSV tables (docs/results.md).
void record_modes(const spec::CaseSpec& s, const CaseOutcome& o, io::ResultsDirectory& dir) {
  const double omega = s.rotor.rotor_speed_rad_s, R = s.rotor.radius_m;
  nlohmann::json mj;
  mj["method"] = s.modes.method;
  mj["rotor_speed_rad_s"] = omega;
  mj["rotor_speed_rpm"] = omega * 30.0 / kPi;
  mj["about"] =
      s.modes.method == "myklestad"
          ? "undamped rotating modes about the undeformed blade by Myklestad transfer matrices "
            "(no Coriolis, no damper, no axial field); shapes mass-normalised (sum m (w^2 + "
            "v^2) + I phi^2 = 1, SI), one CSV per mode at the Myklestad stations"
          : "undamped rotating modes about the undeformed blade (no Coriolis, no damper in the "
            "eigenproblem); shapes mass-normalised (x^T M x = 1, SI), one CSV per mode at the "
            "element end nodes";
  if (s.modes.method == "myklestad") mj["segments"] = s.modes.stations;
  nlohmann::json blades = nlohmann::json::array();
  for (const BladeModesOutcome& b : o.modes) {
    const int ne = static_cast<int>(b.beam.elements.size());
    std::vector<double> r_nodes = {b.beam.root_radius_m};
    for (const blade::BeamSection& e : b.beam.elements)
      r_nodes.push_back(r_nodes.back() + e.length_m);
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t m = 0; m < b.modes.size(); ++m) {
      const blade::BeamMode& x = b.modes[m];
      nlohmann::json mode = {{"index", m + 1},
                             {"frequency_per_rev", x.frequency_per_rev},
                             {"frequency_Hz", x.frequency_Hz},
                             {"frequency_rad_s", x.frequency_rad_s},
                             {"eigenvalue_rad2_s2", x.eigenvalue_rad2_s2},
                             {"type", blade::to_string(x.kind)},
                             {"energy_fractions",
                              {{"flap", x.flap_fraction},
                               {"lag", x.lag_fraction},
                               {"torsion", x.torsion_fraction},
                               {"axial", x.axial_fraction}}},
                             {"lag_damper_damping_ratio", x.lag_damper_damping_ratio},
                             {"selected", bool(b.selected[m])}};
      if (x.symmetry != blade::BeamModeSymmetry::kSingleBlade)
        mode["symmetry"] = blade::to_string(x.symmetry);
      if (s.modes.shapes && b.myklestad) {
        // Myklestad: the fields it has (no u) at its stations, root to tip.
        const blade::MyklestadMode& y = b.myklestad->modes[m];
        const std::string name = fmt::format("mode_shape_blade{}_mode{:02d}.csv", b.blade, m + 1);
        std::vector<io::CsvColumn> cols = {{"r/R", "-"}, {"r", "m"}};
        for (int f = 1; f < 6; ++f) cols.push_back({kFieldNames[f], kFieldUnits[f]});
        io::CsvTable t(cols);
        for (Eigen::Index i = 0; i < b.myklestad->radius_m.size(); ++i) {
          const double r = b.myklestad->radius_m(i);
          t.add_row(
              {r / R, r, y.lag_m(i), y.lag_slope(i), y.flap_m(i), y.flap_slope(i), y.twist_rad(i)});
        }
        dir.add_table(name, t);
        mode["shape_file"] = name;
      } else if (s.modes.shapes) {
        const std::string name = fmt::format("mode_shape_blade{}_mode{:02d}.csv", b.blade, m + 1);
        std::vector<io::CsvColumn> cols = {{"r/R", "-"}, {"r", "m"}};
        for (int f = 0; f < 6; ++f) cols.push_back({kFieldNames[f], kFieldUnits[f]});
        io::CsvTable t(cols);
        for (int i = 0; i <= ne; ++i) {
          std::vector<double> row = {r_nodes[i] / R, r_nodes[i]};
          for (int f = 0; f < 6; ++f)
            row.push_back(x.shape(blade::beam_node_dof(i, static_cast<blade::BeamNodeDof>(f))));
          t.add_row(row);
        }
        dir.add_table(name, t);
        mode["shape_file"] = name;
      }
      list.push_back(mode);
    }
    nlohmann::json bj = {{"blade", b.blade},
                         {"modified", b.modified},
                         {"elements", ne},
                         {"root_radius_m", b.beam.root_radius_m},
                         {"modes", list}};
    if (b.myklestad) bj["stations"] = b.myklestad->radius_m.size();  // segments + 1
    if (!b.modified) {
      std::vector<int> same;
      for (int k = 1; k <= s.rotor.num_blades; ++k)
        if (!s.structure.blade_modified(k - 1)) same.push_back(k);
      bj["blades_identical"] = same;
    }
    if (b.fan) {
      const blade::FanPlot& fan = *b.fan;
      std::size_t nm = 0;
      for (const auto& f : fan.frequency_Hz) nm = std::max(nm, f.size());
      // Excitation lines up to the highest mode at the top speed (at least N/rev).
      double top_per_rev = 0.0;
      const double top_rev_s = fan.rotor_speed_rad_s.back() / (2.0 * kPi);
      if (top_rev_s > 0.0 && !fan.frequency_Hz.back().empty())
        top_per_rev = fan.frequency_Hz.back().back() / top_rev_s;
      const int lines =
          s.modes.fan_per_rev_lines > 0
              ? s.modes.fan_per_rev_lines
              : std::max(s.rotor.num_blades, static_cast<int>(std::ceil(top_per_rev)));
      std::vector<io::CsvColumn> cols = {{"speed_ratio", "-"}, {"rotor_speed", "rpm"}};
      for (std::size_t m = 0; m < nm; ++m) cols.push_back({fmt::format("mode{}", m + 1), "Hz"});
      for (int n = 1; n <= lines; ++n) cols.push_back({fmt::format("{}P", n), "Hz"});
      io::CsvTable t(cols);
      for (std::size_t i = 0; i < fan.speed_ratio.size(); ++i) {
        std::vector<double> row = {fan.speed_ratio[i], fan.rotor_speed_rad_s[i] * 30.0 / kPi};
        for (std::size_t m = 0; m < nm; ++m)
          row.push_back(m < fan.frequency_Hz[i].size() ? fan.frequency_Hz[i][m]
                                                       : std::numeric_limits<double>::quiet_NaN());
        for (int n = 1; n <= lines; ++n) row.push_back(n * fan.rotor_speed_rad_s[i] / (2.0 * kPi));
        t.add_row(row);
      }
      const std::string name = fmt::format("fan_plot_blade{}.csv", b.blade);
      dir.add_table(name, t);
      bj["fan_plot"] = {{"file", name},
                        {"speeds", fan.speed_ratio.size()},
                        {"max_speed_ratio", fan.speed_ratio.back()},
                        {"per_rev_lines", lines},
                        {"mode_order", "by frequency at each speed (no tracking)"}};
    }
    blades.push_back(bj);
  }
  mj["blades"] = blades;
  dir.json()["modes"] = mj;
}

// Myklestad's frequencies as BeamMode summaries (no FE shape; no axial field). The lag-damper
// damping ratio has the FE's definition c θ^E(root)² / (2ω) on the unit-modal-mass shape.
blade::BeamMode myklestad_summary(const blade::MyklestadMode& m, double lag_damper_Nms_rad) {
  blade::BeamMode x;
  x.frequency_rad_s = m.frequency_rad_s;
  x.eigenvalue_rad2_s2 = m.frequency_rad_s * m.frequency_rad_s;
  x.frequency_Hz = m.frequency_Hz;
  x.frequency_per_rev = m.frequency_per_rev;
  x.flap_fraction = m.flap_fraction;
  x.lag_fraction = m.lag_fraction;
  x.torsion_fraction = m.torsion_fraction;
  x.kind = m.kind;
  x.symmetry = m.symmetry;
  if (m.frequency_rad_s > 0.0 && m.lag_slope.size() > 0) {
    x.lag_damper_damping_ratio =
        lag_damper_Nms_rad * m.lag_slope(0) * m.lag_slope(0) / (2.0 * m.frequency_rad_s);
  }
  return x;
}

// `modes: {method: myklestad}` (docs/theory/myklestad.md): the blade lumped into
// s.modes.stations segments; the inputs the transfer matrices do not model are refused here,
// naming the key, before anything is computed or written.
void run_myklestad(const spec::CaseSpec& s, BladeModesOutcome& b) {
  const std::string why =
      "; use modes.method: finite_element, or set it to zero (examples/gazelle/"
      "modes-myklestad.yaml)";
  if (b.beam.root.pitch_flap_coupling != 0.0) {
    throw InputError(s.modes.method_location,
                     "method myklestad does not model pitch-flap coupling, but "
                     "rotor.structure.root 'delta3' / 'pitch_flap_coupling' is " +
                         fmt::format("{:g}", b.beam.root.pitch_flap_coupling) + " (tan delta3)" +
                         why);
  }
  for (std::size_t e = 0; e < b.beam.elements.size(); ++e) {
    if (b.beam.elements[e].tension_axis_offset_m != 0.0) {
      throw InputError(s.modes.method_location,
                       fmt::format("method myklestad does not model a tension-axis "
                                   "offset, but element {} (from the root) of blade {} has "
                                   "'tension_axis_offset' {:g} m",
                                   e + 1, b.blade, b.beam.elements[e].tension_axis_offset_m) +
                           why);
    }
  }
  const int segments = s.modes.stations;
  const int ne = static_cast<int>(b.beam.elements.size());
  if (segments < ne) {
    throw InputError(s.modes.stations_location,
                     fmt::format("modes.stations >= the number of beam elements of blade {} ({}), "
                                 "got {}",
                                 b.blade, ne, segments));
  }
  // Too few segments for the centrifugal tension (myklestad.hpp) is an input error too.
  auto solve = [&](double omega_rad_s) {
    try {
      return blade::myklestad_modes(b.beam, omega_rad_s, segments, s.modes.count);
    } catch (const InputError& e) {
      throw InputError(s.modes.stations_location,
                       fmt::format("modes (method myklestad, {} stations) at {:.1f} rpm: {}",
                                   segments, omega_rad_s * 30.0 / kPi, e.detail()));
    }
  };
  const double omega = s.rotor.rotor_speed_rad_s;
  b.myklestad = solve(omega);
  for (const blade::MyklestadMode& m : b.myklestad->modes)
    b.modes.push_back(myklestad_summary(m, b.beam.root.lag_damper_Nms_rad));
  if (!s.modes.fan_plot) return;
  // Fan plot as blade::fan_plot does it: equal steps 0 … max ratio, modes by frequency order.
  blade::FanPlot fan;
  const int n = s.modes.fan_speeds;
  for (int i = 0; i < n; ++i) {
    const double ratio = s.modes.fan_max_speed_ratio * i / (n - 1);
    const blade::MyklestadModes at = solve(ratio * omega);
    fan.speed_ratio.push_back(ratio);
    fan.rotor_speed_rad_s.push_back(ratio * omega);
    fan.frequency_Hz.emplace_back();
    fan.kind.emplace_back();
    for (const blade::MyklestadMode& m : at.modes) {
      fan.frequency_Hz.back().push_back(m.frequency_Hz);
      fan.kind.back().push_back(m.kind);
    }
  }
  b.fan = std::move(fan);
}

// The `modes` analysis: blade 1 and every modified blade (identical blades share blade 1's).
std::vector<BladeModesOutcome> run_modes(const spec::CaseSpec& s, std::ostream* progress) {
  std::vector<BladeModesOutcome> out;
  const double omega = s.rotor.rotor_speed_rad_s;
  blade::ModeSelectionRule rule;
  rule.kind = s.modes.selection == spec::ModesSpec::Selection::kCount
                  ? blade::ModeSelectionRule::Kind::kCount
                  : (s.modes.selection == spec::ModesSpec::Selection::kMaxFrequency
                         ? blade::ModeSelectionRule::Kind::kMaxFrequency
                         : blade::ModeSelectionRule::Kind::kByType);
  rule.count = s.modes.select_count;
  rule.max_frequency_per_rev = s.modes.select_max_per_rev;
  rule.per_type = s.modes.select_by_type;
  bool baseline_done = false;  // the first unmodified blade stands for all unmodified ones
  for (int k = 0; k < s.rotor.num_blades; ++k) {
    if (!s.structure.blade_modified(k)) {
      if (baseline_done) continue;
      baseline_done = true;
    }
    BladeModesOutcome b;
    b.blade = k + 1;
    b.modified = s.structure.blade_modified(k);
    b.beam = s.structure.blade_for(k);
    if (progress) {
      *progress << fmt::format("rotordyn: modes of blade {} ({} elements, {})\n", b.blade,
                               b.beam.elements.size(), s.modes.method);
    }
    if (s.modes.method == "myklestad") {
      run_myklestad(s, b);
    } else {
      b.modes = blade::beam_modes(b.beam, omega, s.modes.count);
      if (s.modes.fan_plot) {
        b.fan = blade::fan_plot(b.beam, omega, s.modes.fan_max_speed_ratio, s.modes.fan_speeds,
                                s.modes.count);
      }
    }
    b.selected = blade::select_modes(b.modes, rule);
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace

// One wind-tunnel trim method of `trim.compare` from the same start, in its own workspace
// (docs/theory/trim.md, "Comparing trim methods"). Wall time by steady_clock: a report, not a
// benchmark (bench/ has those).
TrimComparison compare_trim_method(const std::string& name, const rotor::RotorModel& model,
                                   const spec::CaseSpec& s, const trim::WindTunnelTrimSpec& w,
                                   const trim::TrimOptions& base) {
  rotor::ResponseOptions ro = s.response;
  trim::TrimOptions o = base;
  o.method = name;
  if (name == "conventional" || name == "autopilot")
    ro.method = rotor::ResponseMethod::kTimeIntegration;
  else if (name == "sequential-shooting")
    ro.method = rotor::ResponseMethod::kShooting;
  else
    ro.method = rotor::ResponseMethod::kHarmonicBalance;
  if (name == "conventional" || name == "sequential-shooting") o.method = "newton-broyden";
  rotor::Workspace ws(model);
  const trim::RotorEvaluator ev = [&](const rotor::OperatingPoint& op, const rotor::Controls& c) {
    return rotor::evaluate(model, op, c, ro, ws);
  };
  const trim::CoupledTrimSolver cp = [&](const rotor::OperatingPoint& op, const rotor::Controls& c0,
                                         const rotor::CoupledTrimTargets& t) {
    return rotor::solve_coupled_trim(model, op, c0, t, ro, ws);
  };
  TrimComparison c;
  c.name = name;
  const auto t0 = std::chrono::steady_clock::now();
  c.result = trim::trim_wind_tunnel(ev, w, o, cp);
  c.wall_time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  c.azimuth_evaluations = ws.azimuth_evaluations();
  const int steps =
      s.response.steps_per_rev > 0 ? s.response.steps_per_rev : 10 * s.rotor.aero.azimuth_steps;
  c.revolution_equivalents = static_cast<double>(c.azimuth_evaluations) / (4.0 * steps);
  return c;
}

CaseOutcome run_case(const spec::CaseSpec& s, std::ostream* progress) {
  CaseOutcome out;
  if (s.vehicle) {
    out.flight = run_flight_case(s, progress);
    out.converged = out.flight->converged;
    return out;
  }
  if (has_analysis(s, "modes")) out.modes = run_modes(s, progress);
  if (!has_analysis(s, "trim") && !has_analysis(s, "response") && !has_analysis(s, "stability"))
    return out;
  if (s.aeroelastic.present) {  // the elastic-blade rotor (read_case refuses `stability`)
    out.aeroelastic = run_aeroelastic_case(s, progress);
    out.converged = out.aeroelastic->converged;
    return out;
  }
  out.rotor_ran = true;
  const rotor::RotorModel model(s.rotor);
  rotor::Workspace workspace(model);
  out.solidity = model.solidity();
  out.operating_point = spec::operating_point(s);
  rotor::Controls controls = s.controls;

  if (has_analysis(s, "trim")) {
    rotor::ResponseOptions fast = s.response;
    const trim::RotorEvaluator evaluator = [&](const rotor::OperatingPoint& op,
                                               const rotor::Controls& c) {
      return rotor::evaluate(model, op, c, fast, workspace);
    };
    const double R = s.rotor.radius_m, tip = model.tip_speed_m_s();
    if (progress) *progress << "rotordyn: trimming (" << s.trim.options.method << ")...\n";
    // The first-harmonic approximation of this rotor starts the trim and gives its initial
    // Jacobian (docs/theory/trim.md, "Solver cost"); the answer is the full model's.
    trim::TrimOptions trim_options = s.trim.options;
    trim_options.approximation = trim::first_harmonic_approximation(
        model, s.atmosphere.density_kg_m3, s.atmosphere.speed_of_sound_m_s);
    const long evaluations_before = workspace.azimuth_evaluations();
    if (s.trim.kind == spec::TrimSpec::Kind::kWindTunnel) {
      trim::WindTunnelTrimSpec w;
      w.operating_point = out.operating_point;
      w.radius_m = R;
      w.tip_speed_m_s = tip;
      w.thrust_target = s.trim.thrust_target;
      w.thrust_value = s.trim.thrust_value;
      w.solidity = model.solidity();
      w.moment_target = s.trim.moment_target;
      w.pitch_moment_Nm = s.trim.pitch_moment_Nm;
      w.roll_moment_Nm = s.trim.roll_moment_Nm;
      w.initial = s.trim.initial;
      if (s.trim.options.method == "seed001-thrust-moment") {
        const double CT = s.trim.thrust_target == trim::ThrustTarget::kCT
                              ? s.trim.thrust_value
                              : s.trim.thrust_value * model.solidity();
        const double thrust_N =
            CT * out.operating_point.density_kg_m3 * model.disk_area_m2() * tip * tip;
        w.seed001 = trim::seed001_problem(model, out.operating_point, thrust_N);
      }
      const trim::CoupledTrimSolver coupled = [&](const rotor::OperatingPoint& op,
                                                  const rotor::Controls& c0,
                                                  const rotor::CoupledTrimTargets& targets) {
        return rotor::solve_coupled_trim(model, op, c0, targets, fast, workspace);
      };
      // (read_case refuses method harmonic-balance with a time-integration response; `auto`
      // uses the coupled harmonic balance only with the harmonic-balance response.)
      const bool hb = s.response.method == rotor::ResponseMethod::kHarmonicBalance;
      out.trim = trim::trim_wind_tunnel(
          evaluator, w, trim_options,
          hb || trim_options.method != "auto" ? coupled : trim::CoupledTrimSolver{});
      for (const std::string& name : s.trim.compare)
        out.trim_comparison.push_back(compare_trim_method(name, model, s, w, trim_options));
    } else {
      trim::FreeFlightTrimSpec f;
      f.helicopter = s.airframe.helicopter;
      f.airspeed_m_s = s.flight.airspeed_m_s;
      f.density_kg_m3 = s.atmosphere.density_kg_m3;
      f.speed_of_sound_m_s = s.atmosphere.speed_of_sound_m_s;
      f.radius_m = R;
      f.tip_speed_m_s = tip;
      f.lateral = s.trim.lateral;
      f.initial = s.trim.initial;
      f.initial_alpha_shaft_rad = s.trim.initial_alpha_shaft_rad.value_or(0.0);
      out.trim = trim::trim_free_flight(evaluator, f, trim_options);
      out.operating_point.alpha_shaft_rad = out.trim->alpha_shaft_rad;
      out.operating_point.phi_shaft_rad = out.trim->phi_shaft_rad;
    }
    out.trim->azimuth_evaluations = workspace.azimuth_evaluations() - evaluations_before;
    controls = out.trim->controls;
    out.converged = out.trim->converged;
    if (progress) {
      *progress << fmt::format(
          "rotordyn: trim {} after {} iterations ({} rotor evaluations), "
          "residual {:.3g}\n",
          out.trim->converged ? "converged" : "DID NOT CONVERGE", out.trim->iterations,
          out.trim->evaluations, out.trim->residual_norm);
    }
  }
  // Full response (histories, maps, harmonics) at the final controls.
  rotor::ResponseOptions full = s.response;
  out.response = rotor::solve_response(model, out.operating_point, controls, full, workspace);
  out.converged = out.converged && out.response.converged;
  if (has_analysis(s, "stability")) {
    // Floquet analysis of the blade about this periodic response (docs/theory/floquet.md).
    if (progress) *progress << "rotordyn: stability (" << s.stability.method << ")...\n";
    periodic::FloquetOptions fo;
    if (s.stability.method == "hsu") {
      fo.method = periodic::FloquetMethod::kHsu;
      fo.hsu.steps = s.stability.steps;
      fo.hsu.series_order = s.stability.series_order;
    } else {
      fo.variational.tolerance = s.stability.tolerance;
    }
    out.stability =
        rotor::blade_stability(model, out.operating_point, controls, out.response, full, fo);
    out.converged = out.converged && out.stability->floquet.converged;
  }
  return out;
}

namespace {

nlohmann::json stability_modes_json(const periodic::StabilityResult& r) {
  nlohmann::json list = nlohmann::json::array();
  for (const periodic::FloquetMode& m : r.modes) {
    list.push_back({{"real_per_rev", io::json_number(m.exponent.real())},
                    {"imag_per_rev", io::json_number(m.exponent.imag())},
                    {"frequency_per_rev", io::json_number(m.frequency)},
                    {"damping_ratio", io::json_number(m.damping_ratio)},
                    {"type", m.dominant_label},
                    {"multiplier_real", io::json_number(m.multiplier.real())},
                    {"multiplier_imag", io::json_number(m.multiplier.imag())},
                    {"harmonic_shift", m.harmonic_shift}});
  }
  return list;
}

}  // namespace

void record_outcome(const spec::CaseSpec& s, const CaseOutcome& o, io::ResultsDirectory& dir) {
  nlohmann::json& j = dir.json();
  j["case"] = s.understood;
  j["converged"] = o.converged;
  if (o.flight) {
    record_flight_outcome(s, *o.flight, dir);
    return;
  }
  if (!o.modes.empty()) record_modes(s, o, dir);
  if (o.aeroelastic) record_aeroelastic_outcome(s, *o.aeroelastic, dir);
  if (!o.rotor_ran) return;
  const rotor::RotorResponse& r = o.response;
  if (!o.trim_comparison.empty()) {
    nlohmann::json list = nlohmann::json::array();
    // trim_methods.csv: a header with units as the other tables, the method name in column 1.
    std::string csv =
        "method [-],converged [-],iterations [-],rotor_evaluations [-],airload_sweeps [-],"
        "revolution_equivalents [-],wall_time [ms],theta0 [deg],theta1c [deg],theta1s [deg],"
        "residual_norm [-]\n";
    for (const TrimComparison& c : o.trim_comparison) {
      const trim::TrimResult& t = c.result;
      const double sweeps = static_cast<double>(c.azimuth_evaluations) / s.rotor.aero.azimuth_steps;
      list.push_back({{"method", c.name},
                      {"solver", t.method},
                      {"converged", t.converged},
                      {"iterations", t.iterations},
                      {"rotor_evaluations", t.evaluations},
                      {"trim_revolutions", t.revolutions},
                      {"airload_sweeps", io::json_number(sweeps)},
                      {"revolution_equivalents", io::json_number(c.revolution_equivalents)},
                      {"wall_time_ms", io::json_number(c.wall_time_ms)},
                      {"residual_norm", io::json_number(t.residual_norm)},
                      {"controls_deg",
                       {{"theta0", t.controls.theta0_rad * kDeg},
                        {"theta1c", t.controls.theta1c_rad * kDeg},
                        {"theta1s", t.controls.theta1s_rad * kDeg}}},
                      {"message", t.message}});
      csv += fmt::format("{},{},{},{},{:.1f},{:.2f},{:.3f},{:.9f},{:.9f},{:.9f},{:.3e}\n", c.name,
                         t.converged ? 1 : 0, t.iterations, t.evaluations, sweeps,
                         c.revolution_equivalents, c.wall_time_ms, t.controls.theta0_rad * kDeg,
                         t.controls.theta1c_rad * kDeg, t.controls.theta1s_rad * kDeg,
                         t.residual_norm);
    }
    j["trim_comparison"] = list;
    dir.add_file("trim_methods.csv", csv);
  }
  if (o.stability) {
    const rotor::BladeStability& b = *o.stability;
    nlohmann::json st;
    st["method"] = s.stability.method;
    st["frame"] = "rotating (blade 1; identical blades, fixed hub, inflow frozen)";
    if (s.stability.method == "hsu") {
      st["steps"] = s.stability.steps;
      st["series_order"] = s.stability.series_order;
    }
    st["converged"] = b.floquet.converged;
    st["error_estimate"] = io::json_number(b.floquet.error_estimate);
    if (b.hsu_fallback) {  // the integrated monodromy did not converge (rotor/stability.hpp)
      st["hsu_fallback"] = {
          {"steps", b.floquet.steps},
          {"exponent_change_per_rev", io::json_number(b.floquet.error_estimate)},
          {"integrated_error_estimate", io::json_number(b.integrated_error_estimate)}};
    }
    st["stable"] = b.floquet.stable;
    st["max_real_per_rev"] = io::json_number(b.floquet.max_decay_rate);
    st["time_invariant"] = b.time_invariant;
    st["exponents"] = stability_modes_json(b.floquet);
    if (b.constant) st["constant_coefficient"] = stability_modes_json(*b.constant);
    j["stability"] = st;
  }

  const rotor::Controls& c = o.trim ? o.trim->controls : s.controls;
  nlohmann::json controls_deg = {{"theta0", c.theta0_rad * kDeg},
                                 {"theta1c", c.theta1c_rad * kDeg},
                                 {"theta1s", c.theta1s_rad * kDeg}};
  nlohmann::json flapping_deg = {{"beta0", r.beta0_rad * kDeg},
                                 {"beta1c", r.beta1c_rad * kDeg},
                                 {"beta1s", r.beta1s_rad * kDeg}};
  nlohmann::json inflow = {{"lambda", r.lambda}, {"lambda_i", r.lambda_i}, {"mu", r.mu}};
  if (s.rotor.inflow_model == rotor::InflowModel::kDrees) {
    inflow["drees_kx"] = r.drees_kx;
    inflow["drees_ky"] = r.drees_ky;
  }

  if (o.trim) {
    const trim::TrimResult& t = *o.trim;
    nlohmann::json tj;
    tj["converged"] = t.converged;
    tj["method"] = t.method;
    tj["type"] = s.trim.kind == spec::TrimSpec::Kind::kWindTunnel ? "wind-tunnel" : "free-flight";
    tj["iterations"] = t.iterations;
    tj["rotor_evaluations"] = t.evaluations;
    // Solver cost in rotor-disk sweeps: blade-equation evaluations / azimuth steps.
    tj["airload_sweeps"] =
        io::json_number(static_cast<double>(t.azimuth_evaluations) / s.rotor.aero.azimuth_steps);
    tj["revolutions"] = r.revolutions;
    tj["trim_revolutions"] = t.revolutions;  // integrated by the trim itself (autopilot)
    tj["residual_norm"] = io::json_number(t.residual_norm);
    tj["residuals"] = trim_residuals_json(t);
    tj["message"] = t.message;
    tj["history"] = trim_history_json(t);  // also trim_convergence.csv, with the unknowns
    tj["controls_deg"] = controls_deg;
    if (t.has_tail_rotor) {
      tj["tail_rotor"] = {{"thrust_N", t.tail_rotor_thrust_N}};
      if (t.tail_rotor_collective_rad) {
        tj["controls_deg"]["tail_rotor"] = *t.tail_rotor_collective_rad * kDeg;
      }
    }
    tj["flapping_deg"] = flapping_deg;
    tj["inflow"] = inflow;
    if (s.trim.kind == spec::TrimSpec::Kind::kFreeFlight) {
      tj["vehicle"] = {{"alpha_shaft_deg", t.alpha_shaft_rad * kDeg},
                       {"phi_shaft_deg", t.phi_shaft_rad * kDeg}};
    }
    tj["power_W"] = r.power_W;
    tj["torque_Nm"] = r.torque_Nm;
    tj["thrust_N"] = r.thrust_N;
    tj["CT"] = r.CT;
    tj["CT_over_sigma"] = r.CT / o.solidity;
    j["trim"] = tj;

    const io::CsvTable hist = trim_convergence_table(t, {"theta0", "theta1c", "theta1s"});
    dir.add_table("trim_convergence.csv", hist);
  }

  nlohmann::json resp;
  resp["converged"] = r.converged;
  resp["newton_iterations"] = r.newton_iterations;
  resp["revolutions"] = r.revolutions;
  resp["inflow_iterations"] = r.inflow_iterations;
  resp["residual_norm"] = io::json_number(r.residual_norm);
  resp["controls_deg"] = controls_deg;
  resp["flapping_deg"] = flapping_deg;
  resp["inflow"] = inflow;
  resp["power_W"] = r.power_W;
  resp["thrust_N"] = r.thrust_N;
  resp["CT"] = r.CT;
  resp["rotation"] = r.mirrored ? "cw (mirrored at the model boundary)" : "ccw";
  j["response"] = resp;

  nlohmann::json hub;
  hub["mean"] = loads_json(r.hub_mean);
  hub["named"] = {{"thrust_N", r.thrust_N},
                  {"H_force_N", r.h_force_N},
                  {"side_force_N", r.side_force_N},
                  {"pitch_moment_Nm", r.pitch_moment_Nm},
                  {"roll_moment_Nm", r.roll_moment_Nm},
                  {"torque_Nm", r.torque_Nm},
                  {"power_W", r.power_W}};
  // Harmonics below 1e-12 of the component's largest are numerical noise of identical blades.
  hub["harmonics"] = harmonics_json(r.hub_harmonics, 1e-12);
  nlohmann::json blades = nlohmann::json::array();
  const int N = s.rotor.num_blades;
  for (int k = 0; k < N; ++k) {
    // Identical blades: blade k+1 sees ψ_k = ψ + 2πk/N, so its n-th harmonic is blade 1's
    // rotated by n·2πk/N (docs/conventions.md, "Harmonics").
    const double shift = 2.0 * kPi * k / N;
    std::array<std::vector<rotor::Harmonic>, 6> hk = r.blade_root_harmonics;
    nlohmann::json mean;
    for (int comp = 0; comp < 6; ++comp) {
      for (rotor::Harmonic& h : hk[comp]) {
        const double a = h.n * shift;
        const double cc = h.cos * std::cos(a) + h.sin * std::sin(a);
        const double ss = -h.cos * std::sin(a) + h.sin * std::cos(a);
        h.cos = cc;
        h.sin = ss;
        if (h.n == 0) mean[std::string(kComponents[comp]) + "_" + (comp < 3 ? "N" : "Nm")] = h.cos;
      }
    }
    blades.push_back(
        {{"blade", k + 1},
         {"frame", "rotating blade frame (x radial, y in the direction of rotation, z up)"},
         {"mean", mean},
         {"harmonics", harmonics_json(hk, 0.0)}});
  }
  hub["blade_root"] = blades;
  j["hub_loads"] = hub;

  // ---- CSV tables
  if (s.output.histories && !r.psi_rad.empty()) {
    std::vector<io::CsvColumn> cols = {{"psi", "deg"}};
    for (const std::string& name : r.dof_names) cols.push_back({name, "deg"});
    for (const std::string& name : r.dof_names) cols.push_back({name + "_rate", "deg/rad"});
    io::CsvTable motion(cols);
    for (std::size_t jj = 0; jj < r.psi_rad.size(); ++jj) {
      std::vector<double> row = {r.psi_rad[jj] * kDeg};
      for (const auto& d : r.dof_rad) row.push_back(d[jj] * kDeg);
      for (const auto& d : r.dof_rate) row.push_back(d[jj] * kDeg);
      motion.add_row(row);
    }
    dir.add_table("blade_motion.csv", motion);

    std::vector<io::CsvColumn> hc = {{"psi", "deg"}};
    for (int comp = 0; comp < 6; ++comp) hc.push_back({kComponents[comp], kComponentUnits[comp]});
    io::CsvTable hubt(hc), roott(hc);
    for (std::size_t jj = 0; jj < r.hub_history.size(); ++jj) {
      const rotor::HubLoads& h = r.hub_history[jj];
      hubt.add_row({r.psi_rad[jj] * kDeg, h.Fx_N, h.Fy_N, h.Fz_N, h.Mx_Nm, h.My_Nm, h.Mz_Nm});
      const rotor::BladeRootLoads& b = r.blade_root[jj];
      roott.add_row({r.psi_rad[jj] * kDeg, b.Fx_N, b.Fy_N, b.Fz_N, b.Mx_Nm, b.My_Nm, b.Mz_Nm});
    }
    dir.add_table("hub_loads.csv", hubt);
    dir.add_table("blade_root_loads.csv", roott);

    io::CsvTable harm({{"n", "-"},
                       {"Fx_cos", "N"},
                       {"Fx_sin", "N"},
                       {"Fy_cos", "N"},
                       {"Fy_sin", "N"},
                       {"Fz_cos", "N"},
                       {"Fz_sin", "N"},
                       {"Mx_cos", "N m"},
                       {"Mx_sin", "N m"},
                       {"My_cos", "N m"},
                       {"My_sin", "N m"},
                       {"Mz_cos", "N m"},
                       {"Mz_sin", "N m"}});
    const std::size_t nh = r.hub_harmonics[0].size();
    for (std::size_t n = 0; n < nh; ++n) {
      std::vector<double> row = {double(r.hub_harmonics[0][n].n)};
      for (int comp = 0; comp < 6; ++comp) {
        row.push_back(r.hub_harmonics[comp][n].cos);
        row.push_back(r.hub_harmonics[comp][n].sin);
      }
      harm.add_row(row);
    }
    dir.add_table("hub_harmonics.csv", harm);
  }
  const rotor::AirloadMap& m = r.airloads;
  if (s.output.airload_map && m.radial > 0) {
    io::CsvTable map({{"r/R", "-"},
                      {"psi", "deg"},
                      {"alpha", "deg"},
                      {"mach", "-"},
                      {"cl", "-"},
                      {"cd", "-"},
                      {"cm", "-"},
                      {"Fz", "N/m"},
                      {"Fx", "N/m"},
                      {"M", "N m/m"}});
    for (int jj = 0; jj < m.azimuthal; ++jj) {
      for (int i = 0; i < m.radial; ++i) {
        const std::size_t k = static_cast<std::size_t>(jj) * m.radial + i;
        map.add_row({m.r_over_R[i], m.psi_rad[jj] * kDeg, m.alpha_rad[k] * kDeg, m.mach[k], m.cl[k],
                     m.cd[k], m.cm[k], m.fz_N_m[k], m.fx_N_m[k], m.m_Nm_m[k]});
      }
    }
    dir.add_table("airload_map.csv", map);
  }
  if (s.output.spanwise && m.radial > 0 && m.azimuthal >= 4) {
    // Spanwise lift and angle of attack at ψ = 0°, 90°, 180°, 270° (nearest samples).
    std::vector<io::CsvColumn> cols = {{"r/R", "-"}};
    std::vector<int> js;
    for (int q = 0; q < 4; ++q) {
      const int jj = (q * m.azimuthal) / 4;
      js.push_back(jj);
      const int deg = static_cast<int>(std::lround(m.psi_rad[jj] * kDeg));
      cols.push_back({fmt::format("Fz_psi{}", deg), "N/m"});
    }
    for (int q = 0; q < 4; ++q) {
      const int deg = static_cast<int>(std::lround(m.psi_rad[js[q]] * kDeg));
      cols.push_back({fmt::format("alpha_psi{}", deg), "deg"});
    }
    io::CsvTable span(cols);
    for (int i = 0; i < m.radial; ++i) {
      std::vector<double> row = {m.r_over_R[i]};
      for (int jj : js) row.push_back(m.fz_N_m[static_cast<std::size_t>(jj) * m.radial + i]);
      for (int jj : js)
        row.push_back(m.alpha_rad[static_cast<std::size_t>(jj) * m.radial + i] * kDeg);
      span.add_row(row);
    }
    dir.add_table("spanwise.csv", span);
  }
}

void print_summary(const spec::CaseSpec& s, const CaseOutcome& o, std::ostream& out) {
  if (o.flight) {
    print_flight_summary(s, *o.flight, out);
    return;
  }
  const rotor::RotorResponse& r = o.response;
  const rotor::Controls& c = o.trim ? o.trim->controls : s.controls;
  out << fmt::format("rotordyn {}: case '{}'\n", ROTORDYN_VERSION, s.name);
  for (const BladeModesOutcome& b : o.modes) {
    std::string which;
    if (b.modified) {
      which = " (modified)";
    } else if (s.rotor.num_blades > 1) {
      std::string list;
      for (int k = 1; k <= s.rotor.num_blades; ++k)
        if (!s.structure.blade_modified(k - 1))
          list += (list.empty() ? "" : ", ") + std::to_string(k);
      which = " (blades " + list + ")";
    }
    out << fmt::format("  modes       blade {}{} ({}), per rev at {:.1f} rpm:\n", b.blade, which,
                       s.modes.method, s.rotor.rotor_speed_rad_s * 30.0 / kPi);
    for (std::size_t m = 0; m < b.modes.size(); ++m) {
      const blade::BeamMode& x = b.modes[m];
      out << fmt::format("    {:>2}  {:8.4f}/rev {:9.3f} Hz  {:<7} {}\n", m + 1,
                         x.frequency_per_rev, x.frequency_Hz, blade::to_string(x.kind),
                         b.selected[m] ? "selected" : "");
    }
  }
  if (o.aeroelastic) print_aeroelastic_summary(s, *o.aeroelastic, out);
  if (!o.rotor_ran) return;
  if (o.trim) {
    const trim::TrimResult& t = *o.trim;
    out << fmt::format(
        "  trim        {} ({}), {} iterations, {} rotor evaluations, residual {:.2e}\n",
        t.converged ? "converged" : "NOT CONVERGED", t.method, t.iterations, t.evaluations,
        t.residual_norm);
    if (!t.converged) out << "  " << t.message << "\n";
    if (s.trim.kind == spec::TrimSpec::Kind::kFreeFlight) {
      out << fmt::format("  attitude    alpha_shaft {:.3f} deg   phi_shaft {:.3f} deg\n",
                         t.alpha_shaft_rad * kDeg, t.phi_shaft_rad * kDeg);
    }
    if (t.has_tail_rotor)
      out << fmt::format("  tail rotor  thrust {:.1f} N\n", t.tail_rotor_thrust_N);
  }
  out << fmt::format("  controls    theta0 {:.3f} deg   theta1c {:.3f} deg   theta1s {:.3f} deg\n",
                     c.theta0_rad * kDeg, c.theta1c_rad * kDeg, c.theta1s_rad * kDeg);
  out << fmt::format("  flapping    beta0 {:.3f} deg    beta1c {:.3f} deg    beta1s {:.3f} deg\n",
                     r.beta0_rad * kDeg, r.beta1c_rad * kDeg, r.beta1s_rad * kDeg);
  out << fmt::format("  inflow      mu {:.4f}   lambda {:.5f}   lambda_i {:.5f}\n", r.mu, r.lambda,
                     r.lambda_i);
  out << fmt::format(
      "  rotor       thrust {:.1f} N   CT {:.6f}   torque {:.1f} N m   power {:.1f} kW\n",
      r.thrust_N, r.CT, r.torque_Nm, r.power_W / 1000.0);
  if (o.stability) {
    const periodic::StabilityResult& f = o.stability->floquet;
    out << fmt::format("  stability   {} ({}), exponents per rev (rotating frame):\n",
                       f.stable ? "stable" : "UNSTABLE", s.stability.method);
    for (const periodic::FloquetMode& m : f.modes)
      out << fmt::format("    {:+.5f} {:+.5f}i   damping {:.4f}  {}\n", m.exponent.real(),
                         m.exponent.imag(), m.damping_ratio, m.dominant_label);
  }
  const int N = s.rotor.num_blades;
  out << fmt::format("  hub loads at {}/rev (hub frame; magnitude of cos/sin pair):\n", N);
  for (int k = 1; k <= 2; ++k) {
    std::string line = fmt::format("    {:>2}/rev  ", k * N);
    for (int comp = 0; comp < 6; ++comp) {
      double mag = 0.0;
      for (const rotor::Harmonic& h : r.hub_harmonics[comp]) {
        if (h.n == k * N) mag = std::hypot(h.cos, h.sin);
      }
      line += fmt::format("{} {:.4g} {}  ", kComponents[comp], mag, kComponentUnits[comp]);
    }
    out << line << "\n";
  }
}

}  // namespace rotordyn::app
