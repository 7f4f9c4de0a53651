// The `rotordyn` command line (docs/results.md and INTERFACE.md): parses arguments,
// dispatches to the commands, maps exceptions to exit statuses.
#pragma once

namespace rotordyn::app {

/// Runs the program; returns the process exit status (0 ok, 1 not converged, 2 bad input,
/// 3 internal error).
int run_cli(int argc, char** argv);

}  // namespace rotordyn::app
