// Elastic-rotor (Gazelle) cases end to end (issue 6): the shipped examples/gazelle cases run from
// their case files; their results satisfy checks that do not depend on the code under test
// (seed 002 §3.4 hub-load statements, the trim tolerance of the deck, the energy estimate of
// level-flight power), and the case-file rotor reproduces the library's Gazelle of
// aeroelastic::gazelle_elastic_rotor_spec built independently in C++.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_test_util.hpp"
#include "rotordyn/aeroelastic/gazelle.hpp"
#include "rotordyn/aeroelastic/propulsive_trim.hpp"
#include "rotordyn/io/results.hpp"

namespace ct = rotordyn::cli_test;
namespace ae = rotordyn::aeroelastic;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Runs an example and returns its results.json `aeroelastic` section (exit 0 expected).
nlohmann::json run_example(const std::string& file, const std::string& name,
                           const std::string& extra = "") {
  const auto dir = ct::scratch(name);
  const ct::RunResult r = ct::run("-q run " + file + " -o " + dir.string() + " " + extra);
  EXPECT_EQ(r.status, 0) << r.err << r.out;
  if (r.status != 0) return {};
  return ct::results(dir)["aeroelastic"];
}

// Amplitude of harmonic n of hub component `c` (nondimensional, seed 002 m0Ω²R² basis).
double harmonic(const nlohmann::json& a, int n, const std::string& c) {
  for (const auto& h : a["hub_loads"]["harmonics"])
    if (h["n"] == n && h["component"] == c) return h["magnitude_nondimensional"];
  ADD_FAILURE() << "no harmonic " << n << " of " << c;
  return 0.0;
}

void expect_trimmed(const nlohmann::json& a) {
  // Seed 002 deck trim_conv_crit: every residual below 1e-4 of W (forces) or W R (moments).
  ASSERT_TRUE(a["trim"]["converged"].get<bool>());
  for (const auto& r : a["trim"]["residuals"])
    EXPECT_LT(std::abs(r["scaled"].get<double>()), 1e-4) << r["name"];
}

TEST(AeroelasticCase, CaseFileGazelleIsTheLibraryGazelle) {
  // The same trim built two independent ways: from examples/gazelle/helicopter.yaml (blade.yaml
  // element table, case-file schema) and from ae::gazelle_elastic_rotor_spec/gazelle_helicopter
  // (seed 002 Table 1, Table 2 and the Appendix B deck in C++). The trim tolerance is 1e-4 of W,
  // so both use the same start and iterations only if the models agree; 1e-6 deg bound.
  const nlohmann::json a = run_example("examples/gazelle/level-mu0.256.yaml", "lib256");
  ae::GazelleRotorOptions g;
  g.clockwise = true;  // Table 1: the SA349/2 rotor turns clockwise seen from above
  const ae::ElasticRotor rotor(ae::gazelle_elastic_rotor_spec(g));
  ae::PropulsiveTrimSpec p;
  p.helicopter = ae::gazelle_helicopter();
  const auto& rs = rotor.rotor().spec();
  p.airspeed_m_s = 0.256 * rs.radius_m * rs.rotor_speed_rad_s;
  const ae::PropulsiveTrimResult t = ae::trim_propulsive(rotor, p);
  ASSERT_TRUE(t.trim.converged);
  const auto& u = a["trim"]["unknowns"];
  EXPECT_NEAR(u["alpha_shaft_deg"].get<double>(), t.unknowns[0] * kDeg, 1e-6);
  EXPECT_NEAR(u["phi_shaft_deg"].get<double>(), t.unknowns[1] * kDeg, 1e-6);
  EXPECT_NEAR(u["theta75_deg"].get<double>(), t.unknowns[2] * kDeg, 1e-6);
  EXPECT_NEAR(u["theta1c_deg"].get<double>(), t.unknowns[3] * kDeg, 1e-6);
  EXPECT_NEAR(u["theta1s_deg"].get<double>(), t.unknowns[4] * kDeg, 1e-6);
  EXPECT_NEAR(u["tail_rotor_thrust_N"].get<double>(), t.unknowns[5], 1e-4);
  EXPECT_NEAR(a["power"]["total_W"].get<double>(), t.total_power_W, 1e-7 * t.total_power_W);
}

TEST(AeroelasticCase, LevelFlightCasesTrimAndMatchTheEnergyEstimateOfPower) {
  // Seed 002 §3.2: the four level-flight conditions of Figs 3-6. Main-rotor power against the
  // energy method (Leishman, Principles of Helicopter Aerodynamics, 2nd ed., Eq. 5.59 with
  // Eq. 5.49): P = W v_i + ρA(ΩR)³ σ c_d0/8 (1 + 4.65 μ²) + ½ρV³ f, v_i from Glauert's
  // v_i² (V² + v_i²) = (W / 2ρA)² (level flight, small α), f = C_Df πR² (fuselage drag of
  // Table 1). The rotor model has uniform inflow (κ = 1) and the constant c_d0 = 0.01 of
  // blade.yaml; the estimate neglects blade flapping, the tail-rotor thrust and the root
  // cut-out. Measured 0.8-2.3 %; bound 5 %.
  const double R = 17.5 * 0.3048, Om = 387.0 * 2.0 * std::numbers::pi / 60.0, rho = 1.225;
  const double A = std::numbers::pi * R * R, W = 4400.0 * 4.4482216152605;
  const double f = 0.0092 * A, sigma = 0.064, cd0 = 0.01;
  for (const char* mu_text : {"0.14", "0.256", "0.333", "0.378"}) {
    const double mu = std::stod(mu_text);
    const nlohmann::json a =
        run_example(std::string("examples/gazelle/level-mu") + mu_text + ".yaml",
                    std::string("level") + mu_text);
    ASSERT_FALSE(a.is_null());
    expect_trimmed(a);
    const double V = mu * Om * R, vh2 = W / (2.0 * rho * A);
    double vi = vh2 / V;
    for (int k = 0; k < 50; ++k) vi = vh2 / std::sqrt(V * V + vi * vi);
    const double estimate =
        W * vi + rho * A * std::pow(Om * R, 3) * sigma * cd0 / 8.0 * (1 + 4.65 * mu * mu) +
        0.5 * rho * V * V * V * f;
    const double P = a["power"]["main_rotor_W"];
    std::printf("mu %.3f: main-rotor power %.1f kW, energy estimate %.1f kW (%+.2f %%)\n", mu,
                P / 1e3, estimate / 1e3, 100.0 * (P / estimate - 1.0));
    EXPECT_NEAR(P / estimate, 1.0, 0.05) << "mu " << mu;
    // Seed 002 §3.4 target 1: three identical blades give hub loads only at 3k/rev.
    for (const char* c : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) {
      const double h3 = harmonic(a, 3, c);
      for (int n : {1, 2, 4, 5}) EXPECT_LT(harmonic(a, n, c), 1e-8 * h3) << c << " n " << n;
    }
  }
}

TEST(AeroelasticCase, DamageCasesGiveLargeOnePerRevHubLoadsOfDifferentShape) {
  // Seed 002 §3.4 (lines 249, 327-337) at μ = 0.338: the baseline has 3/rev hub loads only;
  // blade dissimilarity induces a large 1/rev (conclusion 3) that grows with the damaged span
  // (target 2: "especially Damage 2"); the vertical-force waveforms of Damage 1 and Damage 2
  // differ in shape (target 3), i.e. not one scaled copy of the other. The damaged aircraft is
  // re-trimmed (issue 6 item 4) and every trim meets 1e-4 of W.
  const std::string file = "examples/gazelle/damage-mu0.338.yaml";
  const nlohmann::json none = run_example(file, "dnone", "--set damage.case=none");
  const nlohmann::json d1 = run_example(file, "d1", "--set damage.case=damage1");
  const nlohmann::json d2 = run_example(file, "d2", "--set damage.case=damage2");
  ASSERT_FALSE(none.is_null() || d1.is_null() || d2.is_null());
  for (const auto* a : {&none, &d1, &d2}) expect_trimmed(*a);
  EXPECT_FALSE(none.contains("baseline"));  // nothing to compare with
  ASSERT_TRUE(d1.contains("baseline"));
  expect_trimmed(d1["baseline"]);
  // The baseline beside the damaged case is the undamaged case itself.
  EXPECT_NEAR(d1["baseline"]["power"]["total_W"].get<double>(),
              none["power"]["total_W"].get<double>(), 1e-6);
  const double h1_none = std::max(harmonic(none, 1, "Fx"), harmonic(none, 1, "Fy"));
  const double h3_none = harmonic(none, 3, "Fz");
  EXPECT_LT(h1_none, 1e-8 * h3_none);
  for (const char* c : {"Fx", "Fy"}) {
    // "large": the 1/rev in-plane force exceeds the baseline's 3/rev vertical force.
    EXPECT_GT(harmonic(d1, 1, c), h3_none) << c;
    EXPECT_GT(harmonic(d2, 1, c), 2.0 * harmonic(d1, 1, c)) << c;
  }
  // Shape: the 1/rev-to-3/rev ratio of the vertical force differs by more than 2x between the
  // damage cases (measured 1.51 and 4.15).
  const double r1 = harmonic(d1, 1, "Fz") / harmonic(d1, 3, "Fz");
  const double r2 = harmonic(d2, 1, "Fz") / harmonic(d2, 3, "Fz");
  std::printf("Fz 1/rev : 3/rev  Damage 1 %.3f, Damage 2 %.3f\n", r1, r2);
  EXPECT_GT(r2 / r1, 2.0);
  // Re-trimmed: the controls change.
  EXPECT_GT(std::abs(d2["trim"]["unknowns"]["theta75_deg"].get<double>() -
                     none["trim"]["unknowns"]["theta75_deg"].get<double>()),
            0.1);
}

TEST(AeroelasticCase, DamageCaseWritesSideBySideAndSpanwiseTables) {
  const auto dir = ct::scratch("tables");
  const ct::RunResult r = ct::run("-q run examples/gazelle/damage-mu0.338.yaml -o " + dir.string() +
                                  " --set damage.case=damage2");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f :
       {"hub_forces_vs_baseline.csv", "hub_moments_vs_baseline.csv",
        "hub_harmonics_vs_baseline.csv", "hub_loads_nondimensional.csv",
        "hub_harmonic_amplitudes.csv", "root_loads_blade1.csv", "root_loads_blade2.csv",
        "spanwise_moments_blade1.csv", "spanwise_moments_blade2.csv", "tip_motion_blade1.csv",
        "baseline_hub_loads.csv", "trim_convergence.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const rotordyn::io::CsvTable hub = rotordyn::io::CsvTable::from_csv(
      ct::slurp(dir / "hub_loads_nondimensional.csv"), "hub_loads_nondimensional.csv");
  const rotordyn::io::CsvTable si =
      rotordyn::io::CsvTable::from_csv(ct::slurp(dir / "hub_loads.csv"), "hub_loads.csv");
  // Seed 002 line 249: forces / (m0 Ω² R²), m0 = 9.7 kg/m (blade.yaml).
  const double R = 17.5 * 0.3048, Om = 387.0 * 2.0 * std::numbers::pi / 60.0;
  const double unit = 9.7 * Om * Om * R * R;
  ASSERT_EQ(hub.row_count(), si.row_count());
  for (std::size_t j = 0; j < hub.row_count(); j += 7)
    EXPECT_NEAR(hub.at(j, hub.column_index("Fz")), si.at(j, si.column_index("Fz")) / unit, 1e-12);
  // The damaged blade's spanwise flap moment differs from an undamaged blade's.
  const rotordyn::io::CsvTable s1 =
      rotordyn::io::CsvTable::from_csv(ct::slurp(dir / "spanwise_moments_blade1.csv"), "s1");
  const rotordyn::io::CsvTable s2 =
      rotordyn::io::CsvTable::from_csv(ct::slurp(dir / "spanwise_moments_blade2.csv"), "s2");
  ASSERT_EQ(s1.row_count(), s2.row_count());
  double diff = 0.0, scale = 0.0;
  for (std::size_t j = 0; j < s1.row_count(); ++j) {
    diff = std::max(diff, std::abs(s1.at(j, 2) - s2.at(j, 2)));
    scale = std::max(scale, std::abs(s2.at(j, 2)));
  }
  EXPECT_GT(diff, 0.05 * scale);
}

TEST(AeroelasticCase, SpeedSweepGivesPowerAndFlappingAgainstMu) {
  // Seed 002 Figs 3-5: power and β0, β1c, β1s against μ. Past the bucket the power rises with
  // μ (parasite power ∝ μ³; Leishman Eq. 5.59).
  const auto dir = ct::scratch("sweep");
  const ct::RunResult r = ct::run("-q run examples/gazelle/speed-sweep.yaml -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const rotordyn::io::CsvTable t = rotordyn::io::CsvTable::from_csv(
      ct::slurp(dir / "aeroelastic_sweep.csv"), "aeroelastic_sweep.csv");
  ASSERT_EQ(t.row_count(), 6u);
  for (std::size_t j = 1; j < t.row_count(); ++j)
    EXPECT_GT(t.at(j, t.column_index("total_power")), t.at(j - 1, t.column_index("total_power")));
  const nlohmann::json a = ct::results(dir)["aeroelastic"];
  for (const auto& p : a["sweep"]) EXPECT_TRUE(p["converged"].get<bool>()) << p["mu"];
}

TEST(AeroelasticCase, WindTunnelTrimAndResponseFromCaseFiles) {
  // The elastic rotor's wind-tunnel trim (docs/theory/aeroelastic-rotor.md §7) from a case file:
  // the answer meets its own targets, C_T/σ = 0.07 (σ = N c/(πR) of blade.yaml) and zero
  // first-harmonic tip flap; a response at the trimmed controls reproduces the trim's C_T.
  const std::string base = std::string(ROTORDYN_SOURCE_DIR) + "/examples/gazelle/blade.yaml";
  const auto trim_case = ct::write_case(
      "wt.yaml", "extends: " + base +
                     "\nanalysis: [trim]\naeroelastic: {modes: {flap: 2, lag: 2, torsion: 1}}\n"
                     "trim: {type: wind-tunnel, CT_over_sigma: 0.07}\n"
                     "flight: {mu: 0.25, shaft_angle: \"5 deg\"}\n");
  const auto dir = ct::scratch("wt");
  const ct::RunResult r = ct::run("-q run " + trim_case.string() + " -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json a = ct::results(dir)["aeroelastic"];
  ASSERT_TRUE(a["trim"]["converged"].get<bool>());
  const double sigma = 3.0 * 1.17 / (std::numbers::pi * 17.5);
  EXPECT_NEAR(a["response"]["CT"].get<double>() / sigma, 0.07, 1e-6);
  const auto& tip = a["blades"][0]["tip_flap_deg"];
  EXPECT_LT(std::abs(tip["beta1c"].get<double>()), 1e-4);
  EXPECT_LT(std::abs(tip["beta1s"].get<double>()), 1e-4);
  // The response analysis at those controls gives the same thrust.
  const auto& c = a["controls_deg"];
  const auto resp_case = ct::write_case(
      "resp.yaml",
      "extends: " + base +
          "\nanalysis: [response]\naeroelastic: {modes: {flap: 2, lag: 2, "
          "torsion: 1}}\nflight: {mu: 0.25, shaft_angle: \"5 deg\"}\n" +
          fmt::format("controls: {{theta0_deg: {:.12g}, theta1c_deg: {:.12g}, theta1s_deg: "
                      "{:.12g}}}\n",
                      c["theta0"].get<double>(), c["theta1c"].get<double>(),
                      c["theta1s"].get<double>()));
  const auto dir2 = ct::scratch("resp");
  const ct::RunResult r2 = ct::run("-q run " + resp_case.string() + " -o " + dir2.string());
  ASSERT_EQ(r2.status, 0) << r2.err;
  const nlohmann::json b = ct::results(dir2)["aeroelastic"];
  EXPECT_FALSE(b.contains("trim"));
  EXPECT_NEAR(b["response"]["CT"].get<double>(), a["response"]["CT"].get<double>(),
              1e-6 * a["response"]["CT"].get<double>());
}

TEST(AeroelasticCase, NonConvergenceExitsOne) {
  const auto dir = ct::scratch("noconv");
  const ct::RunResult r = ct::run("run examples/gazelle/level-mu0.14.yaml -o " + dir.string() +
                                  " --set trim.max_iterations=1 --set trim.tolerance=1e-9");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.out.find("DID NOT CONVERGE"), std::string::npos) << r.out;
}

TEST(AeroelasticCase, BadInputNamesFileKeyAndExpectation) {
  struct Bad {
    std::string set, key, expect;
  };
  const std::vector<Bad> cases = {
      {"--set damage.case=damage3", "damage.case", "damage1"},
      {"--set damage.blade=4", "damage.blade", ""},
      {"--set trim.jacobian=broyden", "trim.jacobian", "finite-difference"},
      {"--set aeroelastic.response.harmonics=8", "aeroelastic.response.harmonics",
       "harmonic-balance"},
      {"--set aeroelastic.modes.flap=0 --set aeroelastic.modes.lag=0 "
       "--set aeroelastic.modes.torsion=0",
       "aeroelastic.modes.flap", "at least one mode"},
      {"--set 'aeroelastic.spanwise_stations=[0.01, 0.5]'", "aeroelastic.spanwise_stations",
       "increasing r/R"},
      {"--set 'analysis=[trim, stability]'", "analysis", "stability"},
      {"--set helicopter.tail_rotor.gear_ratio=-1", "helicopter.tail_rotor.gear_ratio", ""},
      {"--set flight.shaft_angle='2 deg'", "flight.shaft_angle", "unknowns"},
  };
  for (const Bad& b : cases) {
    const auto dir = ct::scratch("bad");
    const ct::RunResult r =
        ct::run("run examples/gazelle/level-mu0.14.yaml -o " + dir.string() + " " + b.set);
    EXPECT_EQ(r.status, 2) << b.set << "\n" << r.err;
    EXPECT_NE(r.err.find("--set"), std::string::npos) << r.err;  // the source of the value
    EXPECT_NE(r.err.find(b.key), std::string::npos) << b.set << "\n" << r.err;
    EXPECT_NE(r.err.find(b.expect), std::string::npos) << b.set << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir)) << "nothing half-written: " << b.set;
  }
  // Sections that need the elastic rotor.
  const auto p =
      ct::write_case("rigid-helicopter.yaml", "extends: " + std::string(ROTORDYN_SOURCE_DIR) +
                                                  "/examples/generic/articulated.yaml\n"
                                                  "damage: {case: damage1}\n");
  const ct::RunResult r = ct::run("check " + p.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("aeroelastic"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rigid-helicopter.yaml"), std::string::npos) << r.err;
}

}  // namespace
