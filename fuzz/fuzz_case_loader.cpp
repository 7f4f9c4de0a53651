// fuzz-module: io
// libFuzzer target for the case loader (src/rotordyn/io/case_reader.hpp).
//
// Input: YAML text; an optional first line "--set key.path=value" is applied as an override.
// The case is walked with accessors of every kind, on fixed keys and on whatever keys the
// input has (the accessor is picked from the key's length). Only rotordyn::InputError may
// escape the loader: anything else (another exception, a crash, a sanitizer report, a leak)
// is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rotordyn/io/case_reader.hpp"

namespace {

using rotordyn::InputError;
using rotordyn::io::Range;
using rotordyn::io::Section;

template <class F>
void guarded(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

void walk(const Section& s, int depth) {
  guarded([&] { s.quantity("radius", "m", Range::positive()); });
  guarded([&] { s.quantity("omega", "rad/s", Range::positive(), 27.0); });
  guarded([&] { s.quantity("speed", "m/s", Range::non_negative(), 0.0); });
  guarded([&] { s.optional_quantity("mass", "kg"); });
  guarded([&] { s.quantity("lineic", "kg/m", {}, 1.0); });
  guarded([&] { s.quantity("temperature", "K", {}, 288.15); });
  guarded([&] { s.angle("twist", Range::closed(-1.0, 1.0), 0.0); });
  guarded([&] { s.optional_angle("pitch"); });
  guarded([&] { s.number("solidity", Range::closed(0.0, 1.0), 0.1); });
  guarded([&] { s.integer("blades", 1, 20, 4); });
  guarded([&] { s.boolean("enabled", false); });
  guarded([&] { s.string("name", std::string("x")); });
  guarded([&] { s.choice("mode", {"hover", "forward", "climb"}, std::string("hover")); });
  guarded([&] { s.string_list("tags"); });
  guarded([&] { s.quantity_list("stations", "m", Range::non_negative(), false); });
  guarded([&] { s.path_to_file("file", false); });
  guarded([&] { s.location("radius"); });
  if (depth < 4) {
    guarded([&] {
      for (const Section& e : s.section_list("airfoils")) walk(e, depth + 1);
    });
    std::vector<std::string> keys;
    guarded([&] { keys = s.keys(); });
    for (const std::string& k : keys) {
      switch (k.size() % 6) {
        case 0:
          guarded([&] { walk(s.section(k), depth + 1); });
          break;
        case 1:
          guarded([&] { s.quantity(k, "N"); });
          break;
        case 2:
          guarded([&] { s.angle(k); });
          break;
        case 3:
          guarded([&] {
            for (const Section& e : s.section_list(k, true)) walk(e, depth + 1);
          });
          break;
        case 4:
          guarded([&] { s.quantity_list(k, "rad"); });
          break;
        default:
          guarded([&] { s.number(k); });
          break;
      }
    }
  }
  guarded([&] { s.finish(); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<rotordyn::io::Override> overrides;
  const std::string prefix = "--set ";
  if (text.compare(0, prefix.size(), prefix) == 0) {
    const std::size_t nl = text.find('\n');
    const std::string line = text.substr(
        prefix.size(), nl == std::string::npos ? std::string::npos : nl - prefix.size());
    text = nl == std::string::npos ? std::string() : text.substr(nl + 1);
    try {
      overrides.push_back(rotordyn::io::parse_override(line));
    } catch (const InputError&) {
    }
  }
  try {
    auto cf = rotordyn::io::CaseFile::load_string(text, "fuzz.yaml", overrides, "/nonexistent");
    walk(cf->root(), 0);
    guarded([&] { cf->finish_all(); });
    (void)cf->understood().dump();
  } catch (const InputError&) {
  }
  return 0;
}
