#include "rotordyn/app/cli.hpp"

#include <iostream>

#include <CLI/CLI.hpp>

#include "rotordyn/core/error.hpp"

namespace rotordyn::app {

int run_cli(int argc, char** argv) {
  CLI::App app{"rotordyn: rotorcraft aeromechanics"};
  app.set_version_flag("--version", std::string("rotordyn ") + ROTORDYN_VERSION);
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  return kExitOk;
}

}  // namespace rotordyn::app
