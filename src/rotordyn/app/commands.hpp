// The commands of the `rotordyn` program (INTERFACE.md, docs/results.md). Each returns the
// process exit status; exceptions are mapped to statuses by run_cli().
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace rotordyn::app {

/// Options shared by the commands that run analyses.
struct RunOptions {
  std::filesystem::path out_dir = "rotordyn-out";
  std::vector<std::string> set_overrides;  ///< "key.path=value" texts from --set
  bool plots = false;                      ///< render PNG plots after writing results
  bool quiet = false;                      ///< no progress on stderr
};

/// `rotordyn run CASE.yaml`: validate, run every requested analysis, write results.
int command_run(const std::string& case_path, const RunOptions& options, std::ostream& out);
/// `rotordyn demo`: the same for the embedded default case (demo_case.hpp).
int command_demo(const RunOptions& options, std::ostream& out);
/// `rotordyn check CASE.yaml`: validate only; print the case as understood, in SI, as JSON.
int command_check(const std::string& case_path, const std::vector<std::string>& set_overrides,
                  std::ostream& out);
/// `rotordyn plot DIR`: PNG plots of the CSV files in a results directory
/// (tools/rotordyn_plot.py with Debian's python3-matplotlib).
int command_plot(const std::filesystem::path& results_dir, bool quiet);

/// Where tools/rotordyn_plot.py is: $ROTORDYN_TOOLS_DIR, else <source dir>/tools.
std::filesystem::path tools_dir();
/// The Python interpreter with matplotlib: $ROTORDYN_PYTHON, else /usr/bin/python3.
std::string python_interpreter();

}  // namespace rotordyn::app
