#include "rotordyn/app/commands.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "rotordyn/app/analysis.hpp"
#include "rotordyn/app/demo_case_text.hpp"
#include "rotordyn/core/error.hpp"
#include "rotordyn/io/case_reader.hpp"
#include "rotordyn/io/results.hpp"
#include "rotordyn/spec/case_spec.hpp"

namespace rotordyn::app {

namespace {

std::vector<io::Override> parse_overrides(const std::vector<std::string>& texts) {
  std::vector<io::Override> out;
  out.reserve(texts.size());
  for (const std::string& t : texts) out.push_back(io::parse_override(t));
  return out;
}

// Shell-quotes one argument for std::system (single quotes, embedded quotes escaped).
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) {
    if (ch == '\'') {
      q += "'\\''";
    } else {
      q += ch;
    }
  }
  return q + "'";
}

// Validates the whole case before anything is written (exit 2 leaves no output), runs it,
// then writes every file at once (io::ResultsDirectory stages and commits).
int run_loaded(io::CaseFile& file, const RunOptions& options, std::ostream& out) {
  const spec::CaseSpec spec = spec::read_case(file);
  std::ostream* progress = options.quiet ? nullptr : &std::cerr;
  const CaseOutcome outcome = run_case(spec, progress);
  {
    io::ResultsDirectory results(options.out_dir);
    record_outcome(spec, outcome, results);
    results.commit();
  }
  print_summary(spec, outcome, out);
  out << fmt::format("  results     {}\n", (options.out_dir / "results.json").string());
  if (options.plots) {
    const int status = command_plot(options.out_dir, options.quiet);
    if (status != kExitOk) return status;
  }
  if (!outcome.converged) {
    std::cerr << "rotordyn: the analysis did not converge; results are written with "
                 "converged: false\n";
    return kExitNotConverged;
  }
  return kExitOk;
}

}  // namespace

std::filesystem::path tools_dir() {
  if (const char* env = std::getenv("ROTORDYN_TOOLS_DIR"); env && *env) return env;
  return std::filesystem::path(ROTORDYN_SOURCE_DIR) / "tools";
}

std::string python_interpreter() {
  if (const char* env = std::getenv("ROTORDYN_PYTHON"); env && *env) return env;
  return "/usr/bin/python3";
}

int command_run(const std::string& case_path, const RunOptions& options, std::ostream& out) {
  const auto file = io::CaseFile::load(case_path, parse_overrides(options.set_overrides));
  return run_loaded(*file, options, out);
}

int command_demo(const RunOptions& options, std::ostream& out) {
  const std::filesystem::path base =
      std::filesystem::path(ROTORDYN_SOURCE_DIR) / "examples" / "generic";
  const auto file =
      io::CaseFile::load_string(kDemoCaseText, std::string("demo:") + kDemoCasePath,
                                parse_overrides(options.set_overrides), base.string());
  return run_loaded(*file, options, out);
}

int command_check(const std::string& case_path, const std::vector<std::string>& set_overrides,
                  std::ostream& out) {
  const auto file = io::CaseFile::load(case_path, parse_overrides(set_overrides));
  const spec::CaseSpec spec = spec::read_case(*file);
  out << spec.understood.dump(2) << "\n";
  return kExitOk;
}

int command_plot(const std::filesystem::path& results_dir, bool /*quiet*/) {
  if (!std::filesystem::is_regular_file(results_dir / "results.json")) {
    throw InputError({results_dir.string(), 0, 0, ""},
                     "a results directory written by 'rotordyn run' (no results.json here)");
  }
  const std::filesystem::path script = tools_dir() / "rotordyn_plot.py";
  if (!std::filesystem::is_regular_file(script)) {
    std::cerr << "rotordyn: plot tool not found at " << script.string()
              << " (set ROTORDYN_TOOLS_DIR)\n";
    return kExitInternal;
  }
  const std::string cmd = shell_quote(python_interpreter()) + " " + shell_quote(script.string()) +
                          " " + shell_quote(results_dir.string());
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::cerr << "rotordyn: plotting failed (" << cmd << ")\n";
    return kExitInternal;
  }
  return kExitOk;
}

}  // namespace rotordyn::app
