// C81 airfoil tables: reader (fixed-width and free-format), writer (fixed-width) and the
// single-Mach polar import (docs/theory/airfoil.md, "C81 format" and "Polar import").
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace rotordyn::airfoil {

/// One coefficient block: values on an (α, Mach) grid, α-major: value(i, j) at α_i, M_j.
struct C81Table {
  std::vector<double> mach;       ///< strictly increasing, >= 0
  std::vector<double> alpha_deg;  ///< strictly increasing, span <= 360 deg
  std::vector<double> values;     ///< alpha_deg.size() * mach.size()
  double value(std::size_t i_alpha, std::size_t j_mach) const {
    return values[i_alpha * mach.size() + j_mach];
  }
};

enum class TableFormat { kC81FixedWidth, kC81FreeFormat, kPolar };
const char* to_string(TableFormat format);

/// A whole airfoil table: lift, drag and moment blocks, each on its own grid.
struct C81Data {
  std::string name;  ///< trailing blanks removed
  TableFormat format = TableFormat::kC81FixedWidth;
  C81Table cl, cd, cm;
  std::vector<std::string> notes;  ///< what an import assumed (e.g. "no cm column: cm = 0")
};

/// Limits on the counts, to bound memory on hostile input (fixed-width counts are 2 digits).
inline constexpr int kC81MaxMach = 99;
inline constexpr int kC81MaxAlpha = 999;

/// True if the first non-blank line looks like a C81 header (either variant).
bool looks_like_c81(std::string_view text);

/// Parses a C81 file's text; `file_name` is used in error messages. Detects the fixed-width
/// layout (name in columns 1-30, six I2 counts in 31-42, 7-column fields) or the free-format
/// variant (name then six whitespace-separated counts, whitespace-separated numbers).
/// Throws rotordyn::InputError with file, line and column on any error.
C81Data parse_c81(std::string_view text, const std::string& file_name);
/// Reads and parses a file; unreadable files throw rotordyn::InputError.
C81Data read_c81_file(const std::string& path);

/// Validates a table (grid monotonic, sizes, finite values); throws rotordyn::InputError
/// naming `what` (e.g. "CL block").
void validate_table(const C81Table& table, const std::string& what);

/// Formats one value into at most 7 characters: the shortest decimal text that reads back
/// as exactly `value` if one fits, otherwise the nearest value with as many significant digits
/// as fit (then `*exact` is set false). Throws InputError for non-finite values.
std::string format_c81_field(double value, bool* exact = nullptr);

/// Writes the fixed-width layout (name padded to 30 columns, I2 counts, 7-column fields,
/// 9 per line). Returns the number of values that did not fit exactly in 7 characters.
/// Throws rotordyn::InputError if the name exceeds 30 characters or a count exceeds 99.
std::size_t write_c81(const C81Data& data, std::ostream& out);
std::size_t write_c81_file(const C81Data& data, const std::string& path);

/// Imports a single-Mach α–cl–cd–cm polar (whitespace or comma separated; comment lines
/// starting with '#', '!', '%' or '//'; optional header naming the columns; AeroDyn-style
/// key/value lines are skipped). The Mach number is taken from a "Mach"/"Ma" line if any,
/// else 0. The three blocks share the single Mach column.
C81Data parse_polar(std::string_view text, const std::string& file_name);

/// Reads a C81 file or a polar, detected by content (looks_like_c81).
C81Data read_airfoil_table_file(const std::string& path);

}  // namespace rotordyn::airfoil
