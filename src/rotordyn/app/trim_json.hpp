// results.json and CSV pieces of a trim shared by the rigid-rotor (analysis.cpp) and elastic-rotor
// (aeroelastic_analysis.cpp) drivers (docs/results.md): the residual list, the convergence history
// and the trim_convergence.csv table.
#pragma once

#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rotordyn/io/results.hpp"
#include "rotordyn/trim/trim.hpp"

namespace rotordyn::app {

/// [{name, value, unit, scaled, converged}] of a trim's residuals.
inline nlohmann::json trim_residuals_json(const trim::TrimResult& t) {
  nlohmann::json res = nlohmann::json::array();
  for (const trim::NamedResidual& n : t.residuals)
    res.push_back({{"name", n.name},
                   {"value", io::json_number(n.value)},
                   {"unit", n.unit},
                   {"scaled", io::json_number(n.scaled)},
                   {"converged", n.converged}});
  return res;
}

/// [{iteration, residual_norm}] of a trim's accepted steps.
inline nlohmann::json trim_history_json(const trim::TrimResult& t) {
  nlohmann::json history = nlohmann::json::array();
  for (const trim::TrimIteration& it : t.history)
    history.push_back(
        {{"iteration", it.iteration}, {"residual_norm", io::json_number(it.residual_norm)}});
  return history;
}

/// trim_convergence.csv: iteration, residual norm and the first unknowns of each step in
/// degrees, one column per name in `angle_unknowns` (angles in rad in the history).
inline io::CsvTable trim_convergence_table(const trim::TrimResult& t,
                                           const std::vector<std::string>& angle_unknowns) {
  std::vector<io::CsvColumn> cols = {{"iteration", "-"}, {"residual_norm", "-"}};
  for (const std::string& n : angle_unknowns) cols.push_back({n, "deg"});
  io::CsvTable table(cols);
  constexpr double kDeg = 180.0 / std::numbers::pi;
  for (const trim::TrimIteration& it : t.history) {
    std::vector<double> row = {double(it.iteration), it.residual_norm};
    for (std::size_t k = 0; k < angle_unknowns.size(); ++k)
      row.push_back(k < it.unknowns.size() ? it.unknowns[k] * kDeg : 0.0);
    table.add_row(row);
  }
  return table;
}

}  // namespace rotordyn::app
