// Runs the analyses a case asks for and assembles results.json and the CSV tables
// (docs/results.md). Physics lives in rotor/ and trim/; this file only drives and records.
#pragma once

#include <iosfwd>
#include <optional>

#include <nlohmann/json.hpp>

#include "rotordyn/io/results.hpp"
#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/spec/case_spec.hpp"
#include "rotordyn/trim/trim.hpp"

namespace rotordyn::app {

/// What one case produced.
struct CaseOutcome {
  bool converged = true;  ///< every analysis converged
  std::optional<trim::TrimResult> trim;
  rotor::RotorResponse response;  ///< at the trimmed (or given) controls
  rotor::OperatingPoint operating_point;
  double solidity = 0.0;  ///< σ of the rotor model (for C_T/σ)
};

/// Runs the analyses of `spec` (trim and/or response). Progress on `progress` (may be null).
CaseOutcome run_case(const spec::CaseSpec& spec, std::ostream* progress);

/// Fills results.json sections and CSV tables for an outcome.
void record_outcome(const spec::CaseSpec& spec, const CaseOutcome& outcome,
                    io::ResultsDirectory& results);

/// The human summary printed on stdout: controls, flapping, inflow, power, N/rev hub loads.
void print_summary(const spec::CaseSpec& spec, const CaseOutcome& outcome, std::ostream& out);

}  // namespace rotordyn::app
