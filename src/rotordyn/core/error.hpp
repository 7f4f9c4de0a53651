// Error types shared by the whole library and the exit statuses they map to
// (docs/results.md, "Exit status"): InputError -> 2, ConvergenceError -> 1, others -> 3.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rotordyn {

/// Where in an input a problem was found. Any field may be empty/zero when unknown.
struct SourceLocation {
  std::string file;      ///< file name as the user gave it, or "--set" for command-line overrides
  int line = 0;          ///< 1-based; 0 = unknown
  int column = 0;        ///< 1-based; 0 = unknown
  std::string key_path;  ///< dotted key path, e.g. "rotor.radius"
};

/// Bad input: the message says where and what was expected. Exit status 2.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& what_expected);
  const SourceLocation& where() const noexcept { return where_; }
  /// The bare description, without the location prefix.
  const std::string& detail() const noexcept { return detail_; }

 private:
  SourceLocation where_;
  std::string detail_;
};

/// Formats "file:line:column: key 'a.b': detail" (parts that are unknown are left out).
std::string format_location_message(const SourceLocation& where, const std::string& detail);

/// `text` in double quotes for an error message: quotes and backslashes escaped, control
/// characters as \xNN, cut after `max_shown` characters with "...".
std::string quote_for_message(std::string_view text,
                              std::size_t max_shown = static_cast<std::size_t>(-1));

/// A numerical analysis ran but did not converge. Exit status 1. Analyses that can return
/// a best iterate prefer to return it flagged `converged = false`; this exception is for
/// callers that cannot.
class ConvergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Exit statuses of the command-line program (INTERFACE.md).
enum ExitStatus : int { kExitOk = 0, kExitNotConverged = 1, kExitBadInput = 2, kExitInternal = 3 };

}  // namespace rotordyn
