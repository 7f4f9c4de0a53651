// fuzz-module: airfoil
// libFuzzer entry for the C81 reader and the polar import: any bytes must either parse
// (and then build a TableAirfoil, evaluate it and write/read it back) or throw InputError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string_view>

#include "rotordyn/airfoil/c81.hpp"
#include "rotordyn/airfoil/table_airfoil.hpp"
#include "rotordyn/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotordyn::airfoil;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const C81Data d =
        looks_like_c81(text) ? parse_c81(text, "fuzz.c81") : parse_polar(text, "fuzz.txt");
    const TableAirfoil foil(d);
    for (double a_deg : {-540.0, -180.0, -7.3, 0.0, 91.0, 179.999, 180.0, 1e6})
      for (double m : {-1.0, 0.0, 0.5, 3.0}) (void)foil.evaluate(deg_to_rad(a_deg), m);
    (void)foil.lift_slope_per_rad(0.3);
    std::ostringstream out;
    C81Data named = d;
    if (named.name.size() > 30) named.name.resize(30);
    write_c81(named, out);
    (void)parse_c81(out.str(), "rewritten.c81");
  } catch (const rotordyn::InputError&) {
  }
  return 0;
}
