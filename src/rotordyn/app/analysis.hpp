// Runs the analyses a case asks for and assembles results.json and the CSV tables
// (docs/results.md). Physics lives in rotor/ and trim/; this file only drives and records.
#pragma once

#include <iosfwd>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "rotordyn/app/aeroelastic_analysis.hpp"
#include "rotordyn/app/flight_analysis.hpp"
#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/blade/modal_analysis.hpp"
#include "rotordyn/blade/myklestad.hpp"
#include "rotordyn/io/results.hpp"
#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/rotor/stability.hpp"
#include "rotordyn/spec/case_spec.hpp"
#include "rotordyn/trim/trim.hpp"

namespace rotordyn::app {

/// The `modes` analysis of one distinct blade (blade 1, and every blade with modifiers).
struct BladeModesOutcome {
  int blade = 1;          ///< 1-based blade number
  bool modified = false;  ///< has span modifiers (damage)
  blade::BeamBlade beam;  ///< the blade as analysed (modifiers applied, elements split)
  /// Frequencies, energy fractions and kinds; `shape` is empty for method myklestad, whose
  /// shapes at the stations are in `myklestad`.
  std::vector<blade::BeamMode> modes;
  std::vector<bool> selected;  ///< modal-reduction selection
  std::optional<blade::FanPlot> fan;
  std::optional<blade::MyklestadModes> myklestad;  ///< method myklestad only
};

/// What one case produced.
/// One method of `trim.compare` (docs/theory/trim.md, "Comparing trim methods").
struct TrimComparison {
  std::string name;  ///< as in the case file (conventional, sequential-shooting, ...)
  trim::TrimResult result;
  long azimuth_evaluations = 0;         ///< blade-equation evaluations at one azimuth
  double revolution_equivalents = 0.0;  ///< azimuth evaluations / (4 RK4 stages × steps/rev)
  double wall_time_ms = 0.0;
};

struct CaseOutcome {
  bool converged = true;                 ///< every analysis converged
  bool rotor_ran = false;                ///< trim and/or response ran (the fields below are set)
  std::vector<BladeModesOutcome> modes;  ///< `modes` analysis, when asked for
  std::optional<trim::TrimResult> trim;
  rotor::RotorResponse response;  ///< at the trimmed (or given) controls
  rotor::OperatingPoint operating_point;
  double solidity = 0.0;                           ///< σ of the rotor model (for C_T/σ)
  std::optional<rotor::BladeStability> stability;  ///< `stability` analysis, when asked for
  std::vector<TrimComparison> trim_comparison;     ///< `trim.compare`, in its order
  std::optional<FlightOutcome> flight;             ///< a flight-dynamics (`vehicle:`) case
  std::optional<AeroelasticOutcome> aeroelastic;   ///< an elastic-rotor (`aeroelastic:`) case
};

/// Runs the analyses of `spec` (trim, response, modes). Progress on `progress` (may be null).
CaseOutcome run_case(const spec::CaseSpec& spec, std::ostream* progress);

/// Fills results.json sections and CSV tables for an outcome.
void record_outcome(const spec::CaseSpec& spec, const CaseOutcome& outcome,
                    io::ResultsDirectory& results);

/// The human summary printed on stdout: controls, flapping, inflow, power, N/rev hub loads.
void print_summary(const spec::CaseSpec& spec, const CaseOutcome& outcome, std::ostream& out);

}  // namespace rotordyn::app
