#include "rotordyn/app/aeroelastic_analysis.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <ostream>

#include <fmt/format.h>

#include "rotordyn/aeroelastic/trim.hpp"
#include "rotordyn/app/trim_json.hpp"

namespace rotordyn::app {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;
const char* kComponents[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

std::array<double, 6> as_array(const rotor::HubLoads& h) {
  return {h.Fx_N, h.Fy_N, h.Fz_N, h.Mx_Nm, h.My_Nm, h.Mz_Nm};
}
std::array<double, 6> as_array(const rotor::BladeRootLoads& h) {
  return {h.Fx_N, h.Fy_N, h.Fz_N, h.Mx_Nm, h.My_Nm, h.Mz_Nm};
}

double elapsed_ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Blade 1 and, for dissimilar blades, every other blade (0-based).
std::vector<int> distinct_blades(const aeroelastic::ElasticRotor& r) {
  std::vector<int> k = {0};
  if (!r.identical_blades())
    for (int b = 1; b < r.num_blades(); ++b) k.push_back(b);
  return k;
}

aeroelastic::PropulsiveTrimSpec propulsive_spec(const spec::CaseSpec& s, double airspeed_m_s) {
  aeroelastic::PropulsiveTrimSpec p;
  p.helicopter = *s.aeroelastic.helicopter;
  p.airspeed_m_s = airspeed_m_s;
  p.flight_path_rad = s.flight.flight_path_rad;
  p.density_kg_m3 = s.atmosphere.density_kg_m3;
  p.speed_of_sound_m_s = s.atmosphere.speed_of_sound_m_s;
  return p;
}

// Trim (or respond) one rotor at the case's flight condition. `start`: a converged trim of a
// nearby rotor or speed to start from (unknowns, Jacobian and response).
ElasticCaseResult analyse(const spec::CaseSpec& s, bool baseline,
                          const aeroelastic::PropulsiveTrimResult* start, std::ostream* progress) {
  const auto t0 = std::chrono::steady_clock::now();
  ElasticCaseResult out;
  auto model = std::make_shared<aeroelastic::ElasticRotor>(spec::elastic_rotor_spec(s, baseline));
  if (s.structure.nondimensional) model->set_reference_mass_kg_m(s.structure.reference_mass_kg_m);
  out.rotor = model;
  const aeroelastic::ElasticRotor& r = *model;
  const aeroelastic::ElasticResponseOptions& ro = s.aeroelastic.response;
  const char* which = baseline ? "undamaged rotor" : "rotor";
  if (s.trim.kind == spec::TrimSpec::Kind::kPropulsive) {
    if (progress) *progress << "rotordyn: propulsive trim of the elastic " << which << "...\n";
    aeroelastic::PropulsiveTrimSpec p = propulsive_spec(s, s.flight.airspeed_m_s);
    if (start && start->trim.converged) {
      p.initial = start->unknowns;
      p.initial_jacobian = start->jacobian;
      p.initial_response = start->response.warm_start;
    }
    out.propulsive = aeroelastic::trim_propulsive(r, p, s.aeroelastic.propulsive);
    const aeroelastic::PropulsiveTrimResult& t = *out.propulsive;
    out.response = t.response;
    out.controls = t.trim.controls;
    out.operating_point = spec::operating_point(s);
    out.operating_point.alpha_shaft_rad = t.unknowns[0] + s.flight.flight_path_rad;  // Eq. 3
    out.operating_point.phi_shaft_rad = 0.0;
  } else {
    out.operating_point = spec::operating_point(s);
    out.controls = s.controls;
    if (s.trim.kind == spec::TrimSpec::Kind::kWindTunnel) {
      if (progress) *progress << "rotordyn: wind-tunnel trim of the elastic " << which << "...\n";
      trim::WindTunnelTrimSpec w;
      w.operating_point = out.operating_point;
      w.thrust_target = s.trim.thrust_target;
      w.thrust_value = s.trim.thrust_value;
      w.moment_target = trim::MomentTarget::kZeroFlapping;
      w.initial = s.trim.initial;
      trim::TrimOptions to = s.trim.options;
      if (to.method == "auto") to.method = "newton-broyden";
      out.wind_tunnel = aeroelastic::trim_elastic_wind_tunnel(r, w, ro, to);
      out.controls = out.wind_tunnel->controls;
    }
    if (progress) *progress << "rotordyn: periodic response of the elastic " << which << "...\n";
    out.response = aeroelastic::solve_elastic_response(r, out.operating_point, out.controls, ro);
  }
  if (out.response.converged && s.output.spanwise) {
    for (int k : distinct_blades(r))
      out.spanwise.emplace_back(
          k, aeroelastic::spanwise_moments(r, out.operating_point, out.controls, out.response, k,
                                           s.aeroelastic.spanwise_r_over_R));
  }
  out.wall_time_ms = elapsed_ms(t0);
  return out;
}

nlohmann::json unknowns_json(const Eigen::Matrix<double, 6, 1>& u) {
  return {{"alpha_shaft_deg", u[0] * kDeg}, {"phi_shaft_deg", u[1] * kDeg},
          {"theta75_deg", u[2] * kDeg},     {"theta1c_deg", u[3] * kDeg},
          {"theta1s_deg", u[4] * kDeg},     {"tail_rotor_thrust_N", u[5]}};
}

nlohmann::json trim_json(const trim::TrimResult& t) {
  nlohmann::json tj;
  tj["converged"] = t.converged;
  tj["method"] = t.method;
  tj["iterations"] = t.iterations;
  tj["rotor_evaluations"] = t.evaluations;
  tj["residual_norm"] = io::json_number(t.residual_norm);
  tj["residuals"] = trim_residuals_json(t);
  tj["history"] = trim_history_json(t);
  tj["message"] = t.message;
  tj["controls_deg"] = {{"theta0", t.controls.theta0_rad * kDeg},
                        {"theta1c", t.controls.theta1c_rad * kDeg},
                        {"theta1s", t.controls.theta1s_rad * kDeg}};
  return tj;
}

nlohmann::json harmonics_json(const aeroelastic::ElasticRotor& r,
                              const std::array<std::vector<rotor::Harmonic>, 6>& h) {
  nlohmann::json list = nlohmann::json::array();
  const std::size_t n_max = h[0].size();
  for (std::size_t n = 0; n < n_max; ++n) {
    std::array<double, 6> mag{};
    for (std::size_t c = 0; c < 6; ++c) mag[c] = std::hypot(h[c][n].cos, h[c][n].sin);
    const std::array<double, 6> nd = aeroelastic::nondimensional_loads(r, mag);
    for (std::size_t c = 0; c < 6; ++c)
      list.push_back({{"n", h[c][n].n},
                      {"component", kComponents[c]},
                      {"cos", h[c][n].cos},
                      {"sin", h[c][n].sin},
                      {"magnitude", mag[c]},
                      {"magnitude_nondimensional", nd[c]}});
  }
  return list;
}

nlohmann::json case_json(const spec::CaseSpec& s, const ElasticCaseResult& c) {
  const aeroelastic::ElasticRotor& r = *c.rotor;
  const aeroelastic::ElasticRotorResponse& x = c.response;
  nlohmann::json j;
  if (c.propulsive) {
    const aeroelastic::PropulsiveTrimResult& p = *c.propulsive;
    nlohmann::json tj = trim_json(p.trim);
    tj["type"] = "propulsive";
    tj["unknowns"] = unknowns_json(p.unknowns);
    tj["rigid_start"] = unknowns_json(p.rigid_start);
    tj["rigid_start_converged"] = p.rigid_start_converged;
    tj["jacobian_evaluations"] = p.jacobian_evaluations;
    tj["tolerance"] = s.aeroelastic.propulsive.tolerance;
    tj["tail_rotor"] = {{"thrust_N", p.tail_rotor.thrust_N},
                        {"collective_deg", p.tail_rotor.collective_rad * kDeg},
                        {"power_W", p.tail_rotor.power_W},
                        {"CT", p.tail_rotor.CT}};
    j["trim"] = tj;
    j["power"] = {{"main_rotor_W", p.main_rotor_power_W},
                  {"tail_rotor_W", p.tail_rotor.power_W},
                  {"total_W", p.total_power_W}};
  } else if (c.wind_tunnel) {
    nlohmann::json tj = trim_json(*c.wind_tunnel);
    tj["type"] = "wind-tunnel";
    j["trim"] = tj;
  }
  j["operating_point"] = {{"airspeed_m_s", c.operating_point.airspeed_m_s},
                          {"alpha_shaft_deg", c.operating_point.alpha_shaft_rad * kDeg},
                          {"mu", x.mu},
                          {"lambda", x.lambda},
                          {"lambda_i", x.lambda_i}};
  j["controls_deg"] = {{"theta0", c.controls.theta0_rad * kDeg},
                       {"theta1c", c.controls.theta1c_rad * kDeg},
                       {"theta1s", c.controls.theta1s_rad * kDeg}};
  j["response"] = {{"converged", x.converged},
                   {"message", x.message},
                   {"inflow_iterations", x.inflow_iterations},
                   {"solver_iterations", x.total_solver_iterations},
                   {"periodic_solves", x.periodic_solves},
                   {"residual_norm", io::json_number(x.residual_norm)},
                   {"thrust_N", x.thrust_N},
                   {"CT", x.CT},
                   {"torque_Nm", x.torque_Nm},
                   {"power_W", x.power_W},
                   {"aerodynamic_power_W", x.aerodynamic_power_W},
                   {"damper_power_W", x.damper_power_W},
                   {"pitch_inertia_power_W", x.pitch_inertia_power_W},
                   {"rotation", x.mirrored ? "cw (mirrored at the model boundary)" : "ccw"}};
  nlohmann::json blades = nlohmann::json::array();
  for (std::size_t k = 0; k < x.blades.size(); ++k) {
    const aeroelastic::ElasticBladeResponse& b = x.blades[k];
    const aeroelastic::ModalBlade& mb = r.blade(static_cast<int>(k));
    nlohmann::json modes = nlohmann::json::array();
    for (int m = 0; m < mb.mode_count(); ++m)
      modes.push_back({{"frequency_per_rev", mb.frequency_per_rev[m]},
                       {"kind", blade::to_string(mb.modes[static_cast<std::size_t>(m)].kind)}});
    blades.push_back({{"blade", k + 1},
                      {"modes", modes},
                      {"tip_flap_deg",
                       {{"beta0", b.beta0_rad * kDeg},
                        {"beta1c", b.beta1c_rad * kDeg},
                        {"beta1s", b.beta1s_rad * kDeg}}},
                      {"aerodynamic_power_W", b.aerodynamic_power_W},
                      {"damper_power_W", b.damper_power_W}});
  }
  j["blades"] = blades;
  const std::array<double, 6> mean = as_array(x.hub_mean);
  const std::array<double, 6> mean_nd = aeroelastic::nondimensional_loads(r, mean);
  nlohmann::json hm, hmn;
  for (std::size_t comp = 0; comp < 6; ++comp) {
    hm[std::string(kComponents[comp]) + (comp < 3 ? "_N" : "_Nm")] = mean[comp];
    hmn[kComponents[comp]] = mean_nd[comp];
  }
  j["hub_loads"] = {{"mean", hm},
                    {"mean_nondimensional", hmn},
                    {"harmonics", harmonics_json(r, x.hub_harmonics)}};
  j["wall_time_ms"] = c.wall_time_ms;
  return j;
}

// Columns "<component>" nondimensional (seed 002 Figs 13–15: m0Ω²R², m0Ω²R³).
std::vector<io::CsvColumn> load_columns(const char* first, const char* first_unit,
                                        const std::string& suffix) {
  std::vector<io::CsvColumn> cols = {{first, first_unit}};
  for (const char* c : kComponents) cols.push_back({std::string(c) + suffix, "-"});
  return cols;
}

void add_row(io::CsvTable& t, double first, const std::array<double, 6>& v) {
  t.add_row({first, v[0], v[1], v[2], v[3], v[4], v[5]});
}

void record_tables(const spec::CaseSpec& s, const ElasticCaseResult& c, const std::string& prefix,
                   io::ResultsDirectory& dir) {
  const aeroelastic::ElasticRotor& r = *c.rotor;
  const aeroelastic::ElasticRotorResponse& x = c.response;
  const std::size_t M = x.psi_rad.size();
  if (s.output.histories && M > 0) {
    io::CsvTable hub(load_columns("psi", "deg", ""));
    io::CsvTable hub_si({{"psi", "deg"},
                         {"Fx", "N"},
                         {"Fy", "N"},
                         {"Fz", "N"},
                         {"Mx", "N m"},
                         {"My", "N m"},
                         {"Mz", "N m"}});
    for (std::size_t j = 0; j < M; ++j) {
      const std::array<double, 6> h = as_array(x.hub_history[j]);
      add_row(hub, x.psi_rad[j] * kDeg, aeroelastic::nondimensional_loads(r, h));
      add_row(hub_si, x.psi_rad[j] * kDeg, h);
    }
    dir.add_table(prefix + "hub_loads_nondimensional.csv", hub);
    dir.add_table(prefix + "hub_loads.csv", hub_si);
    const int N = r.num_blades();
    for (int k = 0; k < N; ++k) {
      if (k > 0 && r.identical_blades()) break;  // identical blades: blade 1, shifted by 2πk/N
      const aeroelastic::ElasticBladeResponse& b = x.blades[static_cast<std::size_t>(k)];
      io::CsvTable root(load_columns("psi", "deg", ""));
      io::CsvTable tip({{"psi", "deg"}, {"tip_flap", "m"}, {"tip_lag", "m"}, {"tip_twist", "deg"}});
      // Rows in the blade's own azimuth ψ_k = ψ + 2πk/N, from 0 to 360°.
      const std::size_t shift = static_cast<std::size_t>(k) * M / static_cast<std::size_t>(N);
      for (std::size_t jj = 0; jj < M; ++jj) {
        const std::size_t j = (jj + M - shift) % M;
        add_row(root, x.psi_rad[jj] * kDeg,
                aeroelastic::nondimensional_loads(r, as_array(b.root[j])));
        tip.add_row(
            {x.psi_rad[jj] * kDeg, b.tip_flap_m[j], b.tip_lag_m[j], b.tip_twist_rad[j] * kDeg});
      }
      dir.add_table(fmt::format("{}root_loads_blade{}.csv", prefix, k + 1), root);
      dir.add_table(fmt::format("{}tip_motion_blade{}.csv", prefix, k + 1), tip);
    }
  }
  // Harmonic table of the hub loads (nondimensional amplitudes).
  io::CsvTable harm(load_columns("harmonic", "-", ""));
  for (std::size_t n = 0; n < x.hub_harmonics[0].size(); ++n) {
    std::array<double, 6> mag{};
    for (std::size_t comp = 0; comp < 6; ++comp)
      mag[comp] = std::hypot(x.hub_harmonics[comp][n].cos, x.hub_harmonics[comp][n].sin);
    add_row(harm, double(x.hub_harmonics[0][n].n), aeroelastic::nondimensional_loads(r, mag));
  }
  dir.add_table(prefix + "hub_harmonic_amplitudes.csv", harm);
  // Spanwise flap, lag and torsion moments over the disk, (r/R, ψ) map per distinct blade.
  for (const auto& [k, sm] : c.spanwise) {
    const double unit = r.reference_mass_kg_m() * std::pow(r.rotor().spec().rotor_speed_rad_s, 2) *
                        std::pow(r.rotor().spec().radius_m, 3);
    io::CsvTable t({{"r/R", "-"},
                    {"psi", "deg"},
                    {"flap_moment", "-"},
                    {"lag_moment", "-"},
                    {"torsion_moment", "-"}});
    const std::size_t nr = sm.r_over_R.size();
    const std::size_t np = sm.psi_rad.size();
    const std::size_t shift =
        static_cast<std::size_t>(k) * np / static_cast<std::size_t>(r.num_blades());
    for (std::size_t jj = 0; jj < np; ++jj) {
      const std::size_t j = (jj + np - shift) % np;  // the blade's own azimuth
      for (std::size_t i = 0; i < nr; ++i)
        t.add_row(
            {sm.r_over_R[i], sm.psi_rad[jj] * kDeg,
             sm.flap_Nm(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) / unit,
             sm.lag_Nm(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) / unit,
             sm.torsion_Nm(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) / unit});
    }
    dir.add_table(fmt::format("{}spanwise_moments_blade{}.csv", prefix, k + 1), t);
  }
  if (c.propulsive) {
    const io::CsvTable hist = trim_convergence_table(
        c.propulsive->trim, {"alpha_shaft", "phi_shaft", "theta75", "theta1c", "theta1s"});
    dir.add_table(prefix + "trim_convergence.csv", hist);
  }
}

// Baseline and damaged side by side over azimuth (forces, moments; nondimensional).
void record_comparison(const ElasticCaseResult& damaged, const ElasticCaseResult& base,
                       io::ResultsDirectory& dir) {
  const aeroelastic::ElasticRotorResponse& d = damaged.response;
  const aeroelastic::ElasticRotorResponse& b = base.response;
  if (d.psi_rad.size() != b.psi_rad.size() || d.psi_rad.empty()) return;
  for (int part = 0; part < 2; ++part) {
    std::vector<io::CsvColumn> cols = {{"psi", "deg"}};
    for (int q = 0; q < 3; ++q) {
      cols.push_back({std::string(kComponents[3 * part + q]) + "_baseline", "-"});
      cols.push_back({std::string(kComponents[3 * part + q]) + "_damaged", "-"});
    }
    io::CsvTable t(cols);
    for (std::size_t j = 0; j < d.psi_rad.size(); ++j) {
      const std::array<double, 6> hd =
          aeroelastic::nondimensional_loads(*damaged.rotor, as_array(d.hub_history[j]));
      const std::array<double, 6> hb =
          aeroelastic::nondimensional_loads(*base.rotor, as_array(b.hub_history[j]));
      std::vector<double> row = {d.psi_rad[j] * kDeg};
      for (std::size_t q = 0; q < 3; ++q) {
        row.push_back(hb[3 * static_cast<std::size_t>(part) + q]);
        row.push_back(hd[3 * static_cast<std::size_t>(part) + q]);
      }
      t.add_row(row);
    }
    dir.add_table(part == 0 ? "hub_forces_vs_baseline.csv" : "hub_moments_vs_baseline.csv", t);
  }
  io::CsvTable h({{"harmonic", "-"},
                  {"Fz_baseline", "-"},
                  {"Fz_damaged", "-"},
                  {"Fx_baseline", "-"},
                  {"Fx_damaged", "-"},
                  {"Fy_baseline", "-"},
                  {"Fy_damaged", "-"}});
  const std::size_t n_max = std::min(d.hub_harmonics[0].size(), b.hub_harmonics[0].size());
  for (std::size_t n = 0; n < n_max; ++n) {
    std::array<double, 6> md{}, mb{};
    for (std::size_t c = 0; c < 6; ++c) {
      md[c] = std::hypot(d.hub_harmonics[c][n].cos, d.hub_harmonics[c][n].sin);
      mb[c] = std::hypot(b.hub_harmonics[c][n].cos, b.hub_harmonics[c][n].sin);
    }
    md = aeroelastic::nondimensional_loads(*damaged.rotor, md);
    mb = aeroelastic::nondimensional_loads(*base.rotor, mb);
    h.add_row({double(n), mb[2], md[2], mb[0], md[0], mb[1], md[1]});
  }
  dir.add_table("hub_harmonics_vs_baseline.csv", h);
}

}  // namespace

bool ElasticCaseResult::converged() const {
  if (propulsive && !propulsive->trim.converged) return false;
  if (wind_tunnel && !wind_tunnel->converged) return false;
  return response.converged;
}

AeroelasticOutcome run_aeroelastic_case(const spec::CaseSpec& s, std::ostream* progress) {
  AeroelasticOutcome out;
  const bool damaged = s.aeroelastic.damage.active();
  const bool propulsive = s.trim.kind == spec::TrimSpec::Kind::kPropulsive;
  if (damaged && s.aeroelastic.damage.compare_baseline) {
    out.baseline = analyse(s, true, nullptr, progress);
    out.converged = out.baseline->converged();
  }
  // The damaged rotor's trim starts from the undamaged one (seed 002: the damaged aircraft is
  // re-trimmed).
  out.main = analyse(s, false, propulsive && out.baseline ? &*out.baseline->propulsive : nullptr,
                     progress);
  out.converged = out.converged && out.main.converged();
  if (propulsive && !s.aeroelastic.sweep_mu.empty()) {
    const aeroelastic::ElasticRotor& r = *out.main.rotor;
    const double tip = r.rotor().spec().radius_m * r.rotor().spec().rotor_speed_rad_s;
    const aeroelastic::PropulsiveTrimResult* previous = nullptr;
    for (double mu : s.aeroelastic.sweep_mu) {
      if (progress) *progress << fmt::format("rotordyn: propulsive trim at mu = {:.4g}...\n", mu);
      aeroelastic::PropulsiveTrimSpec p = propulsive_spec(s, mu * tip);
      if (previous && previous->trim.converged) {  // chained speeds (warm starts)
        p.initial = previous->unknowns;
        p.initial_jacobian = previous->jacobian;
        p.initial_response = previous->response.warm_start;
      }
      out.sweep.push_back({mu, aeroelastic::trim_propulsive(r, p, s.aeroelastic.propulsive)});
      out.converged = out.converged && out.sweep.back().trim.trim.converged;
      previous = &out.sweep.back().trim;
    }
  }
  return out;
}

void record_aeroelastic_outcome(const spec::CaseSpec& s, const AeroelasticOutcome& o,
                                io::ResultsDirectory& dir) {
  const aeroelastic::ElasticRotor& r = *o.main.rotor;
  nlohmann::json j = case_json(s, o.main);
  const double m0 = r.reference_mass_kg_m();
  const double Om = r.rotor().spec().rotor_speed_rad_s, R = r.rotor().spec().radius_m;
  j["converged"] = o.converged;
  j["nondimensional"] = {{"reference_mass_kg_m", m0},
                         {"force_unit_N", m0 * Om * Om * R * R},
                         {"moment_unit_Nm", m0 * Om * Om * R * R * R}};
  const aeroelastic::ElasticResponseOptions& ro = s.aeroelastic.response;
  nlohmann::json model = {
      {"blades", r.num_blades()},
      {"identical_blades", r.identical_blades()},
      {"inflow", s.rotor.inflow_model == rotor::InflowModel::kDrees        ? "drees"
                 : s.rotor.inflow_model == rotor::InflowModel::kPrescribed ? "prescribed"
                                                                           : "uniform"}};
  if (ro.method == aeroelastic::ResponseMethod::kTimeFiniteElement)
    model["response"] = {{"method", "time-finite-element"},
                         {"elements", ro.time_fem.elements},
                         {"order", ro.time_fem.order}};
  else
    model["response"] = {{"method", "harmonic-balance"},
                         {"harmonics", ro.harmonic_balance.harmonics}};
  j["model"] = model;
  const spec::DamageCaseSpec& d = s.aeroelastic.damage;
  j["damage"] = {{"case", d.name}};
  if (d.active())
    j["damage"].update({{"blade", d.blade},
                        {"span_r_over_R", {1.0 - d.outboard_fraction, 1.0}},
                        {"structural_scale", 0.5},
                        {"aerodynamic", d.aerodynamic},
                        {"mach_blend_width", d.mach_blend_width}});
  if (o.baseline) {
    j["baseline"] = case_json(s, *o.baseline);
    record_comparison(o.main, *o.baseline, dir);
  }
  if (!o.sweep.empty()) {
    nlohmann::json sw = nlohmann::json::array();
    io::CsvTable t({{"mu", "-"},
                    {"total_power", "kW"},
                    {"main_rotor_power", "kW"},
                    {"tail_rotor_power", "kW"},
                    {"beta0", "deg"},
                    {"beta1c", "deg"},
                    {"beta1s", "deg"},
                    {"theta75", "deg"},
                    {"theta1c", "deg"},
                    {"theta1s", "deg"},
                    {"alpha_shaft", "deg"},
                    {"phi_shaft", "deg"}});
    for (const SweepPointResult& p : o.sweep) {
      const aeroelastic::PropulsiveTrimResult& t0 = p.trim;
      const aeroelastic::ElasticBladeResponse& b = t0.response.blades.at(0);
      nlohmann::json pj = {{"mu", p.mu},
                           {"converged", t0.trim.converged},
                           {"iterations", t0.trim.iterations},
                           {"residual_norm", io::json_number(t0.trim.residual_norm)},
                           {"unknowns", unknowns_json(t0.unknowns)},
                           {"main_rotor_power_W", t0.main_rotor_power_W},
                           {"tail_rotor_power_W", t0.tail_rotor.power_W},
                           {"total_power_W", t0.total_power_W},
                           {"tip_flap_deg",
                            {{"beta0", b.beta0_rad * kDeg},
                             {"beta1c", b.beta1c_rad * kDeg},
                             {"beta1s", b.beta1s_rad * kDeg}}}};
      sw.push_back(pj);
      if (!t0.trim.converged) continue;  // the table holds trimmed points only
      const auto& u = t0.unknowns;
      t.add_row({p.mu, t0.total_power_W / 1e3, t0.main_rotor_power_W / 1e3,
                 t0.tail_rotor.power_W / 1e3, b.beta0_rad * kDeg, b.beta1c_rad * kDeg,
                 b.beta1s_rad * kDeg, u[2] * kDeg, u[3] * kDeg, u[4] * kDeg, u[0] * kDeg,
                 u[1] * kDeg});
    }
    j["sweep"] = sw;
    dir.add_table("aeroelastic_sweep.csv", t);
  }
  dir.json()["aeroelastic"] = j;
  record_tables(s, o.main, "", dir);
  if (o.baseline) record_tables(s, *o.baseline, "baseline_", dir);
}

void print_aeroelastic_summary(const spec::CaseSpec& s, const AeroelasticOutcome& o,
                               std::ostream& out) {
  const auto print_case = [&](const char* label, const ElasticCaseResult& c) {
    const aeroelastic::ElasticRotorResponse& x = c.response;
    out << fmt::format("{} (mu = {:.4f}):\n", label, x.mu);
    if (c.propulsive) {
      const aeroelastic::PropulsiveTrimResult& p = *c.propulsive;
      const auto& u = p.unknowns;
      out << fmt::format(
          "  propulsive trim {} in {} iterations, residual {:.2e} (tolerance {:.1e} of W, WR)\n",
          p.trim.converged ? "converged" : "DID NOT CONVERGE", p.trim.iterations,
          p.trim.residual_norm, s.aeroelastic.propulsive.tolerance);
      out << fmt::format(
          "  alpha_s {:.3f} deg, phi_s {:.3f} deg, theta.75 {:.3f} deg, theta1c {:.3f} deg, "
          "theta1s {:.3f} deg\n  tail rotor: thrust {:.1f} N, collective {:.2f} deg\n",
          u[0] * kDeg, u[1] * kDeg, u[2] * kDeg, u[3] * kDeg, u[4] * kDeg, u[5],
          p.tail_rotor.collective_rad * kDeg);
      out << fmt::format("  power: main rotor {:.1f} kW, tail rotor {:.1f} kW, total {:.1f} kW\n",
                         p.main_rotor_power_W / 1e3, p.tail_rotor.power_W / 1e3,
                         p.total_power_W / 1e3);
    } else {
      if (c.wind_tunnel)
        out << fmt::format("  wind-tunnel trim {} in {} iterations\n",
                           c.wind_tunnel->converged ? "converged" : "DID NOT CONVERGE",
                           c.wind_tunnel->iterations);
      out << fmt::format(
          "  controls: theta0 {:.3f} deg, theta1c {:.3f} deg, theta1s {:.3f} deg; "
          "thrust {:.1f} N, power {:.1f} kW\n",
          c.controls.theta0_rad * kDeg, c.controls.theta1c_rad * kDeg,
          c.controls.theta1s_rad * kDeg, x.thrust_N, x.power_W / 1e3);
    }
    if (!x.converged) out << "  response DID NOT CONVERGE: " << x.message << "\n";
    if (x.blades.empty()) return;
    const aeroelastic::ElasticBladeResponse& b = x.blades[0];
    out << fmt::format(
        "  blade 1 tip flap: beta0 {:.3f} deg, beta1c {:.3f} deg, beta1s {:.3f} deg\n",
        b.beta0_rad * kDeg, b.beta1c_rad * kDeg, b.beta1s_rad * kDeg);
    const int N = c.rotor->num_blades();
    for (int n : {1, N}) {
      if (static_cast<std::size_t>(n) >= x.hub_harmonics[2].size()) continue;
      std::array<double, 6> mag{};
      for (std::size_t q = 0; q < 6; ++q)
        mag[q] = std::hypot(x.hub_harmonics[q][static_cast<std::size_t>(n)].cos,
                            x.hub_harmonics[q][static_cast<std::size_t>(n)].sin);
      const std::array<double, 6> nd = aeroelastic::nondimensional_loads(*c.rotor, mag);
      out << fmt::format(
          "  {}/rev hub loads / m0 Om^2 R^2 (R^3): Fx {:.3e} Fy {:.3e} Fz {:.3e} Mx {:.3e} My "
          "{:.3e} Mz {:.3e}\n",
          n, nd[0], nd[1], nd[2], nd[3], nd[4], nd[5]);
    }
  };
  if (o.baseline) print_case("undamaged rotor", *o.baseline);
  print_case(s.aeroelastic.damage.active() ? "damaged rotor" : "elastic rotor", o.main);
  for (const SweepPointResult& p : o.sweep)
    out << fmt::format("  sweep mu {:.3f}: {} power {:.1f} kW\n", p.mu,
                       p.trim.trim.converged ? "trimmed," : "NOT TRIMMED,",
                       p.trim.total_power_W / 1e3);
}

}  // namespace rotordyn::app
