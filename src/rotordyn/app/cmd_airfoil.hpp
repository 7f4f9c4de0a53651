// `rotordyn airfoil show|convert` (INTERFACE.md); thin wrappers over rotordyn/airfoil/summary.hpp.
#pragma once

#include <iosfwd>
#include <string>

namespace rotordyn::app {

/// Prints the table summary; with `plots`, writes CSV + PNG into `out_dir`. Returns the exit
/// status (0); bad input throws rotordyn::InputError (exit 2 in the CLI).
int airfoil_show(const std::string& path, bool plots, const std::string& out_dir,
                 std::ostream& out);
/// Converts a C81 file or a polar (CSV / whitespace, AeroDyn-style) to fixed-width C81.
int airfoil_convert(const std::string& in_path, const std::string& out_path, std::ostream& out);

}  // namespace rotordyn::app
