// fuzz-module: spec
// libFuzzer target for the elastic-rotor case schema (src/rotordyn/spec/aeroelastic_spec.hpp:
// `aeroelastic:`, `damage:`, `helicopter:`, trim type propulsive): YAML text read as a whole case
// (spec::read_case), relative paths resolved in examples/gazelle (so `extends: helicopter.yaml`
// works), then the elastic rotor the case describes is built (its modes computed). Only
// rotordyn::InputError may escape: any other exception (a physics constructor meeting a value the
// reader let through), a crash, a sanitizer report or a leak is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rotordyn/aeroelastic/elastic_rotor.hpp"
#include "rotordyn/core/error.hpp"
#include "rotordyn/io/case_reader.hpp"
#include "rotordyn/spec/aeroelastic_model.hpp"
#include "rotordyn/spec/case_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto file = rotordyn::io::CaseFile::load_string(
        text, "fuzz.yaml", {}, std::string(ROTORDYN_SOURCE_DIR) + "/examples/gazelle");
    const rotordyn::spec::CaseSpec spec = rotordyn::spec::read_case(*file);
    if (spec.aeroelastic.present) {
      for (bool baseline : {false, true}) {
        const rotordyn::aeroelastic::ElasticRotor rotor(
            rotordyn::spec::elastic_rotor_spec(spec, baseline));
        (void)rotor;
        if (!spec.aeroelastic.damage.active()) break;
      }
    }
  } catch (const rotordyn::InputError&) {
  }
  return 0;
}
