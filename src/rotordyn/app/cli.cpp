#include "rotordyn/app/cli.hpp"

#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "rotordyn/app/cmd_airfoil.hpp"
#include "rotordyn/app/commands.hpp"
#include "rotordyn/core/error.hpp"
#include "rotordyn/io/results.hpp"

namespace rotordyn::app {

namespace {

// Maps every exception to the exit statuses of INTERFACE.md and prints one clear line.
template <class F>
int guarded(F&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "rotordyn: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ConvergenceError& e) {
    std::cerr << "rotordyn: not converged: " << e.what() << "\n";
    return kExitNotConverged;
  } catch (const io::OutputError& e) {
    std::cerr << "rotordyn: cannot write results: " << e.what() << "\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "rotordyn: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"rotordyn: rotorcraft aeromechanics (trim, airloads, blade and hub loads)"};
  app.set_version_flag("--version", std::string("rotordyn ") + ROTORDYN_VERSION);
  app.require_subcommand(1);
  app.fallthrough();
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "no progress messages on stderr");

  RunOptions run_options;
  std::string case_path;

  CLI::App* demo = app.add_subcommand("demo", "run the embedded default case (no file needed)");
  demo->add_option("-o,--out", run_options.out_dir, "results directory")->capture_default_str();
  demo->add_flag("--plots", run_options.plots, "also render PNG plots");

  CLI::App* run = app.add_subcommand("run", "run the analyses of a case file");
  run->add_option("case", case_path, "case file (YAML)")->required();
  run->add_option("-o,--out", run_options.out_dir, "results directory")->capture_default_str();
  run->add_option("--set", run_options.set_overrides,
                  "override a value: --set key.path=value (repeatable)")
      ->take_all();
  run->add_flag("--plots", run_options.plots, "also render PNG plots");

  CLI::App* check =
      app.add_subcommand("check", "validate a case file; print it as understood (SI)");
  check->add_option("case", case_path, "case file (YAML)")->required();
  check->add_option("--set", run_options.set_overrides, "override a value (repeatable)")
      ->take_all();

  std::string plot_dir;
  CLI::App* plot = app.add_subcommand("plot", "render PNG plots of results already written");
  plot->add_option("dir", plot_dir, "results directory")->required();

  CLI::App* airfoil = app.add_subcommand("airfoil", "inspect or convert airfoil tables");
  airfoil->require_subcommand(1);
  std::string airfoil_in;
  std::string airfoil_out_dir = "rotordyn-out";
  bool airfoil_plots = false;
  CLI::App* show = airfoil->add_subcommand("show", "summary of a C81 or polar table");
  show->add_option("file", airfoil_in, "airfoil table (C81, free-format C81, or polar)")
      ->required();
  show->add_flag("--plots", airfoil_plots, "write CSV and PNG plots of cl, cd, cm");
  show->add_option("-o,--out", airfoil_out_dir, "directory for the plots")->capture_default_str();
  std::string convert_out;
  CLI::App* convert = airfoil->add_subcommand("convert", "write a C81 table from CSV/polar/C81");
  convert->add_option("file", airfoil_in, "input table")->required();
  convert->add_option("-o,--out", convert_out, "output C81 file")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? kExitOk : kExitBadInput;
  }
  run_options.quiet = quiet;

  return guarded([&]() -> int {
    if (*demo) return command_demo(run_options, std::cout);
    if (*run) return command_run(case_path, run_options, std::cout);
    if (*check) return command_check(case_path, run_options.set_overrides, std::cout);
    if (*plot) return command_plot(plot_dir, quiet);
    if (*show) return airfoil_show(airfoil_in, airfoil_plots, airfoil_out_dir, std::cout);
    if (*convert) return airfoil_convert(airfoil_in, convert_out, std::cout);
    return kExitInternal;
  });
}

}  // namespace rotordyn::app
