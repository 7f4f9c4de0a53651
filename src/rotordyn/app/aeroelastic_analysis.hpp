// Runs the elastic-blade aeroelastic analyses of a case with an `aeroelastic:` section (issue 6;
// docs/results.md, "aeroelastic"): the coupled propulsive trim of seed 002 (with a speed sweep
// and, for a damaged rotor, the undamaged rotor at the same flight condition), the elastic
// wind-tunnel trim, or the response at given controls; hub and root loads with their harmonics,
// tip motion and spanwise moments, recorded in results.json and CSV tables. Physics lives in
// aeroelastic/; this file only drives and records.
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <vector>

#include "rotordyn/aeroelastic/elastic_rotor.hpp"
#include "rotordyn/aeroelastic/propulsive_trim.hpp"
#include "rotordyn/aeroelastic/response.hpp"
#include "rotordyn/aeroelastic/spanwise_loads.hpp"
#include "rotordyn/io/results.hpp"
#include "rotordyn/spec/aeroelastic_model.hpp"
#include "rotordyn/spec/case_spec.hpp"
#include "rotordyn/trim/trim.hpp"

namespace rotordyn::app {

/// One rotor's analysis at one flight condition.
struct ElasticCaseResult {
  std::shared_ptr<const aeroelastic::ElasticRotor> rotor;
  rotor::OperatingPoint operating_point;  ///< as the rotor sees it (α_HP for propulsive trim)
  rotor::Controls controls;
  std::optional<aeroelastic::PropulsiveTrimResult> propulsive;
  std::optional<trim::TrimResult> wind_tunnel;
  aeroelastic::ElasticRotorResponse response;  ///< at the returned controls
  /// Spanwise moments of blade 1 and of every blade with its own structure.
  std::vector<std::pair<int, aeroelastic::SpanwiseMoments>> spanwise;  ///< (0-based blade, …)
  double wall_time_ms = 0.0;
  bool converged() const;
};

struct SweepPointResult {
  double mu = 0.0;
  aeroelastic::PropulsiveTrimResult trim;
};

struct AeroelasticOutcome {
  bool converged = true;
  ElasticCaseResult main;                     ///< the case's rotor (damaged when damage.case)
  std::optional<ElasticCaseResult> baseline;  ///< damage with compare_baseline: undamaged rotor
  std::vector<SweepPointResult> sweep;        ///< trim.sweep_mu, chained
};

AeroelasticOutcome run_aeroelastic_case(const spec::CaseSpec& spec, std::ostream* progress);
void record_aeroelastic_outcome(const spec::CaseSpec& spec, const AeroelasticOutcome& outcome,
                                io::ResultsDirectory& results);
void print_aeroelastic_summary(const spec::CaseSpec& spec, const AeroelasticOutcome& outcome,
                               std::ostream& out);

}  // namespace rotordyn::app
