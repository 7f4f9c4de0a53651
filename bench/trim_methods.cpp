// Trim-method study (issue 5 item 5; seed 000C §C.4, Figs 8 and 13 redone on rotordyn's
// physics): every wind-tunnel trim method of docs/theory/trim.md on a grid of advance ratio,
// thrust, shaft angle and blade configuration, reporting revolution-equivalents, wall time
// and failures. Writes trim_methods_study.csv (and a summary on stdout); plot it with
//   /usr/bin/python3 tools/plot_trim_methods.py trim_methods_study.csv
//
//   trim_methods [--quick] [--blade NAME] [--mu-min MU] [--mu-max MU] [--budget REVS] [--out FILE]
//
// Budget: 1000 revolution-equivalents per method and case (a marching response is capped at
// 400 revolutions and the rest of it). Grid (full): μ = 0, 0.05, …, 0.5; C_T/σ = 0.06, 0.10; α_s =
// −3°, +3°; blades: articulated flap (aerodynamically damped), flap–lag–torsion with a lag damper
// of 10 % critical (articulated, ν_ζ = 0.3), "hingeless" (ν_β = 1.12, ν_ζ = 0.7) with 1 % and with
// 0.1 % lag damping; torsion ν_φ = 4 with 2 % structural damping. --quick: μ = 0, 0.25, 0.5, one
// thrust and shaft angle. Each method gets 1000 revolution-equivalents per case (checked before
// each rotor evaluation, so one evaluation may overrun it); beyond that it counts as failed. A
// "physical trim" is one that at least one method converged to; a method's failure rate is counted
// over those cases. Methods: the six of docs/theory/trim.md with rotordyn's defaults (the marching
// methods "conventional" and "autopilot" with Anderson-accelerated revolution start states, window
// 5; continuation in airspeed when the direct solve fails), plus the plain marching methods of seed
// 000C as references ("conventional-plain", "autopilot-plain": anderson_depth 0); the autopilot may
// integrate up to the budget. The CSV column continuation_stages counts the continuation trims (0:
// the direct solve was returned).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "../tests/trim/study_rotor.hpp"
#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/core/error.hpp"
#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/rotor/stability.hpp"
#include "rotordyn/trim/first_harmonic.hpp"
#include "rotordyn/trim/trim.hpp"

namespace {

using namespace rotordyn;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kRho = trim::testing::kStudyDensity_kg_m3;
double budget_revs = 1000.0;        // revolution-equivalents per method and case (--budget)
constexpr int kResponseRevs = 400;  // revolutions of one marching response at most

struct Blade {
  std::string name;
  bool flap_lag_torsion = false;
  double nu_flap = 1.04, nu_lag = 0.3, lag_damping_ratio = 0.0;
};

// The study rotor (tests/trim/study_rotor.hpp: seed 004-like, linear lift, uniform momentum
// inflow, 24 × 36 stations) with the blade b.
rotor::RotorSpec spec_of(const Blade& b) {
  return trim::testing::study_rotor(b.nu_flap, b.flap_lag_torsion, b.nu_lag, b.lag_damping_ratio);
}

struct Method {
  std::string name, trim_method;
  rotor::ResponseMethod response;
  int anderson_depth = 0;  ///< marching methods: 0 plain (seed 000C), m > 0 Anderson window
};

constexpr int kAndersonDepth = 5;

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string out = "trim_methods_study.csv";
  std::string only;     // --blade NAME: one configuration only
  double mu_min = 0.0;  // --mu-min MU: advance ratios >= MU only (reruns of part of the grid)
  double mu_max = 1.0;  // --mu-max MU: advance ratios <= MU only
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--blade" && i + 1 < argc) {
      only = argv[++i];
    } else if (a == "--mu-min" && i + 1 < argc) {
      mu_min = std::stod(argv[++i]);
    } else if (a == "--mu-max" && i + 1 < argc) {
      mu_max = std::stod(argv[++i]);
    } else if (a == "--budget" && i + 1 < argc) {
      budget_revs = std::stod(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: trim_methods [--quick] [--blade NAME] [--mu-min MU] [--mu-max MU] "
                   "[--budget REVS] [--out FILE]\n");
      return 2;
    }
  }
  const std::vector<Blade> blades = {{"articulated-flap", false, 1.04, 0.0, 0.0},
                                     {"lag-damper-10pct", true, 1.04, 0.3, 0.10},
                                     {"hingeless-1pct", true, 1.12, 0.7, 0.01},
                                     {"hingeless-0.1pct", true, 1.12, 0.7, 0.001}};
  // "conventional" and "autopilot" march with Anderson-accelerated revolution start states
  // (rotordyn's default, docs/theory/periodic-response.md "Accelerated time marching"); the
  // "-plain" rows are seed 000C's unaccelerated marching methods (anderson_depth 0), kept as
  // references.
  const std::vector<Method> methods = {
      {"conventional-plain", "newton-broyden", rotor::ResponseMethod::kTimeIntegration, 0},
      {"conventional", "newton-broyden", rotor::ResponseMethod::kTimeIntegration, kAndersonDepth},
      {"sequential-shooting", "newton-broyden", rotor::ResponseMethod::kShooting},
      {"parallel-shooting", "parallel-shooting", rotor::ResponseMethod::kHarmonicBalance},
      {"harmonic-balance", "harmonic-balance", rotor::ResponseMethod::kHarmonicBalance},
      {"autopilot-plain", "autopilot", rotor::ResponseMethod::kTimeIntegration, 0},
      {"autopilot", "autopilot", rotor::ResponseMethod::kTimeIntegration, kAndersonDepth},
      {"newton-broyden", "newton-broyden", rotor::ResponseMethod::kHarmonicBalance}};
  std::vector<double> mus, thrusts = {0.06, 0.10}, alphas = {-3.0 * kDeg, 3.0 * kDeg};
  for (int k = 0; k <= 10; ++k) mus.push_back(0.05 * k);
  if (quick) {
    mus = {0.0, 0.25, 0.5};
    thrusts = {0.08};
    alphas = {2.0 * kDeg};
  }
  std::ofstream csv(out);
  csv << "blade [-],mu [-],CT_over_sigma [-],alpha_shaft [deg],method [-],converged [-],"
         "iterations [-],revolution_equivalents [-],wall_time [ms],theta0 [deg],"
         "continuation_stages [-],trim_floquet_max_decay [1/rev],message [-]\n";
  std::map<std::string, int> fails, runs;
  std::map<std::string, double> rev_sum;
  // Per blade and method: failures, physical cases and the revolution-equivalents of the
  // converged runs (for the medians).
  std::map<std::pair<std::string, std::string>, int> blade_fails, blade_runs;
  std::map<std::pair<std::string, std::string>, std::vector<double>> blade_revs;
  std::map<std::string, std::vector<double>> all_revs;
  int physical = 0;
  for (const Blade& b : blades) {
    if (!only.empty() && b.name != only) continue;
    const rotor::RotorSpec spec = spec_of(b);
    const rotor::RotorModel model(spec);
    for (double mu : mus)
      for (double ct : thrusts)
        if (mu >= mu_min - 1e-12 && mu <= mu_max + 1e-12)
          for (double alpha : alphas) {
            const trim::WindTunnelTrimSpec w = trim::testing::study_case(model, mu, ct, alpha);
            std::vector<std::pair<const Method*, trim::TrimResult>> results;
            std::vector<double> revs, wall;
            for (const Method& m : methods) {
              rotor::ResponseOptions ro;
              ro.method = m.response;
              ro.anderson_depth = m.anderson_depth;
              rotor::Workspace ws(model);
              // Budget: a method that has spent budget_revs revolution-equivalents on a case is
              // stopped at its next rotor evaluation and counted as a failure (reported in the
              // CSV message column), so one stalled method cannot stall the study.
              const long budget =
                  static_cast<long>(budget_revs * 4.0 * 10.0 * model.azimuth_steps());
              const double per_rev = 4.0 * 10.0 * model.azimuth_steps();
              const trim::RotorEvaluator ev = [&](const rotor::OperatingPoint& op,
                                                  const rotor::Controls& c) {
                if (ws.azimuth_evaluations() > budget)
                  throw std::runtime_error("revolution budget exceeded");
                // A marching response may spend at most kResponseRevs revolutions and the rest
                // of the budget (summed over its inflow iterations): a response that cannot
                // become periodic (e.g. a trial point where the blade is unstable) is rejected
                // after that, and the trim backtracks, instead of it eating the whole budget.
                ro.max_total_revolutions =
                    std::min(kResponseRevs,
                             1 + static_cast<int>((budget - ws.azimuth_evaluations()) / per_rev));
                return rotor::evaluate(model, op, c, ro, ws);
              };
              const trim::CoupledTrimSolver cp = [&](const rotor::OperatingPoint& op,
                                                     const rotor::Controls& c0,
                                                     const rotor::CoupledTrimTargets& t) {
                if (ws.azimuth_evaluations() > budget)
                  throw std::runtime_error("revolution budget exceeded");
                return rotor::solve_coupled_trim(model, op, c0, t, ro, ws);
              };
              trim::TrimOptions o;
              o.method = m.trim_method;
              o.max_revolutions = static_cast<int>(budget_revs);  // autopilot: the same budget
              o.approximation = trim::first_harmonic_approximation(model, kRho, 340.294);
              const auto t0 = std::chrono::steady_clock::now();
              trim::TrimResult r;
              try {
                r = trim::trim_wind_tunnel(ev, w, o, cp);
              } catch (const std::exception& e) {  // reported as a failure, never silent
                r.converged = false;
                r.message = e.what();
              }
              wall.push_back(
                  std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                      .count());
              revs.push_back(static_cast<double>(ws.azimuth_evaluations()) /
                             (4.0 * 10.0 * model.azimuth_steps()));
              std::fprintf(stderr, "    %-20s %s %8.1f rev-eq %9.1f ms %zu stages %s\n",
                           m.name.c_str(), r.converged ? "ok  " : "FAIL", revs.back(), wall.back(),
                           r.continuation_fractions.size(), r.converged ? "" : r.message.c_str());
              results.emplace_back(&m, r);
            }
            bool any = false;
            for (const auto& [m, r] : results) any = any || r.converged;
            // Floquet stability of the blade about the harmonic-balance trim, or where it failed
            // about the first converged trim of another method (docs/theory/floquet.md, "Rotor
            // blade stability"): max Re η per rev, > 0 = the trimmed periodic response is
            // unstable, so no marching method can converge to it.
            double max_decay = std::nan("");
            std::vector<const trim::TrimResult*> order;
            for (const auto& [m, r] : results)
              if (m->name == "harmonic-balance" && r.converged) order.push_back(&r);
            for (const auto& [m, r] : results)
              if (r.converged) order.push_back(&r);
            for (const trim::TrimResult* rp : order) {
              const trim::TrimResult& r = *rp;
              if (!std::isnan(max_decay)) break;
              try {
                rotor::Workspace ws(model);
                rotor::ResponseOptions ro;
                rotor::RotorResponse resp =
                    rotor::solve_response(model, w.operating_point, r.controls, ro, ws);
                if (!resp.converged) {  // e.g. where harmonic balance failed: by shooting
                  ro.method = rotor::ResponseMethod::kShooting;
                  resp = rotor::solve_response(model, w.operating_point, r.controls, ro, ws);
                }
                if (resp.converged) {
                  // rotor::blade_stability falls back to Hsu's method where the integrated
                  // monodromy does not converge (non-smooth A(ψ); docs/theory/floquet.md).
                  const rotor::BladeStability st =
                      rotor::blade_stability(model, w.operating_point, r.controls, resp, ro, {});
                  max_decay = st.floquet.max_decay_rate;
                }
              } catch (const std::exception& e) {
                std::fprintf(stderr, "    stability: %s\n", e.what());
              }
            }
            physical += any ? 1 : 0;
            for (std::size_t k = 0; k < results.size(); ++k) {
              const auto& [m, r] = results[k];
              std::string message = r.converged ? "" : r.message;
              for (char& ch : message)
                if (ch == ',' || ch == '\n') ch = ';';
              csv << fmt::format(
                  "{},{:.2f},{:.3f},{:.1f},{},{},{},{:.3f},{:.3f},{:.6f},{},{:.6g},{}\n", b.name,
                  mu, ct, alpha / kDeg, m->name, r.converged ? 1 : 0, r.iterations, revs[k],
                  wall[k], r.controls.theta0_rad / kDeg, r.continuation_fractions.size(), max_decay,
                  message);
              if (!any) continue;
              ++runs[m->name];
              if (!r.converged) ++fails[m->name];
              rev_sum[m->name] += revs[k];
              const auto key = std::make_pair(b.name, m->name);
              ++blade_runs[key];
              if (!r.converged) ++blade_fails[key];
              if (r.converged) {
                blade_revs[key].push_back(revs[k]);
                all_revs[m->name].push_back(revs[k]);
              }
            }
            std::fprintf(stderr,
                         "  %s mu %.2f CT/s %.2f alpha %+.0f: done (Floquet max decay %.4g)\n",
                         b.name.c_str(), mu, ct, alpha / kDeg, max_decay);
          }
  }
  std::printf("%d cases with a physical trim\n%-22s %8s %10s %14s %16s\n", physical, "method",
              "failures", "failure %", "mean rev-eq", "median (conv.)");
  for (const Method& m : methods) {
    const int n = runs[m.name];
    std::printf("%-22s %8d %9.1f%% %14.2f %16.3g\n", m.name.c_str(), fails[m.name],
                n > 0 ? 100.0 * fails[m.name] / n : 0.0, n > 0 ? rev_sum[m.name] / n : 0.0,
                median(all_revs[m.name]));
  }
  std::printf(
      "\nper blade: failures / physical cases, median revolution-equivalents of the "
      "converged runs\n");
  for (const Blade& b : blades) {
    if (!only.empty() && b.name != only) continue;
    for (const Method& m : methods) {
      const auto key = std::make_pair(b.name, m.name);
      std::printf("%-18s %-22s %3d / %3d  median %10.3g\n", b.name.c_str(), m.name.c_str(),
                  blade_fails[key], blade_runs[key], median(blade_revs[key]));
    }
  }
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
