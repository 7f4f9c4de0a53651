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

std::string quote_for_message(std::string_view text, std::size_t max_shown) {
  std::string out = "\"";
  std::size_t shown = 0;
  for (char c : text) {
    if (++shown > max_shown) {
      out += "...";
      break;
    }
    const auto uc = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (uc < 0x20 || uc == 0x7f) {
      out += fmt::format("\\x{:02x}", uc);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

InputError::InputError(SourceLocation where, const std::string& what_expected)
    : std::runtime_error(format_location_message(where, what_expected)),
      where_(std::move(where)),
      detail_(what_expected) {}

}  // namespace rotordyn
