#include "rotordyn/core/error.hpp"

#include <fmt/format.h>

namespace rotordyn {

std::string format_location_message(const SourceLocation& where, const std::string& detail) {
  std::string out;
  if (!where.file.empty()) {
    out += where.file;
    if (where.line > 0) {
      out += fmt::format(":{}", where.line);
      if (where.column > 0) out += fmt::format(":{}", where.column);
    }
    out += ": ";
  }
  if (!where.key_path.empty()) out += fmt::format("key '{}': ", where.key_path);
  out += detail;
  return out;
}

InputError::InputError(SourceLocation where, const std::string& what_expected)
    : std::runtime_error(format_location_message(where, what_expected)),
      where_(std::move(where)),
      detail_(what_expected) {}

}  // namespace rotordyn
