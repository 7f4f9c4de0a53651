#include "rotordyn/core/units.hpp"

#include <udunits2.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>

#include <fmt/format.h>

namespace rotordyn {

UnitError::UnitError(Kind kind, const std::string& message, std::string got_dimension)
    : InputError(SourceLocation{}, message),
      kind_(kind),
      got_dimension_(std::move(got_dimension)) {}

namespace units {
namespace {

constexpr std::size_t kMaxUnitLength = 64;
const char* const kXmlPath = "/usr/share/xml/udunits/udunits2.xml";

// The base units of the UDUNITS-2 SI database plus the dimensionless basic unit radian
// (steradian is defined as rad^2 and so needs no slot of its own).
constexpr std::array<const char*, 8> kBasic = {"m", "kg", "s", "A", "K", "mol", "cd", "rad"};
constexpr std::size_t kRad = 7;
using Dims = std::array<int, kBasic.size()>;

struct UnitDeleter {
  void operator()(ut_unit* u) const { ut_free(u); }
};
using UnitPtr = std::unique_ptr<ut_unit, UnitDeleter>;
struct ConverterDeleter {
  void operator()(cv_converter* c) const { cv_free(c); }
};
using ConverterPtr = std::unique_ptr<cv_converter, ConverterDeleter>;

// Kept reachable for the life of the process (a static pointer, so leak checkers are quiet).
ut_system* g_system = nullptr;
std::once_flag g_once;
std::mutex g_mutex;

void map_alias(ut_system* sys, const char* alias, const char* definition, bool symbol,
               bool replace) {
  UnitPtr unit(ut_parse(sys, definition, UT_ASCII));
  if (!unit) std::abort();  // the definitions below are constants of this file
  if (symbol) {
    if (replace) ut_unmap_symbol_to_unit(sys, alias, UT_ASCII);
    ut_map_symbol_to_unit(alias, UT_ASCII, unit.get());
  } else {
    if (replace) ut_unmap_name_to_unit(sys, alias, UT_ASCII);
    ut_map_name_to_unit(alias, UT_ASCII, unit.get());
  }
}

void init_system() {
  ut_set_error_message_handler(ut_ignore);
  ut_system* sys = ut_read_xml(nullptr);
  if (!sys) sys = ut_read_xml(kXmlPath);
  if (!sys) return;  // reported by system() on every use
  map_alias(sys, "deg", "degree", true, false);
  map_alias(sys, "degs", "degree", true, false);
  map_alias(sys, "rev", "revolution", true, false);
  map_alias(sys, "lbm", "lb", true, false);
  map_alias(sys, "mph", "mile/hour", true, true);
  map_alias(sys, "nmi", "nautical_mile", true, true);
  g_system = sys;
}

ut_system* system_locked() {
  std::call_once(g_once, init_system);
  if (!g_system)
    throw UnitError(UnitError::Kind::kBadTarget,
                    fmt::format("cannot read the UDUNITS-2 unit database ({} or "
                                "$UDUNITS2_XML_PATH)",
                                kXmlPath));
  return g_system;
}

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string quoted(std::string_view text) {
  return quote_for_message(text);
}

// Only these characters reach the UDUNITS parser: ASCII letters, digits, the operators of
// its grammar except '@' (offsets and timestamps), and a few UTF-8 signs (degree, micro,
// middle dot, superscript digits and minus).
bool allowed_unit_text(std::string_view u, std::size_t* bad_pos) {
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto c = static_cast<unsigned char>(u[i]);
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) continue;
    if (c == ' ' || c == '.' || c == '*' || c == '/' || c == '^' || c == '(' || c == ')' ||
        c == '-' || c == '+' || c == '_' || c == '%')
      continue;
    if (c == 0xC2 && i + 1 < u.size()) {
      const auto d = static_cast<unsigned char>(u[i + 1]);
      if (d == 0xB0 || d == 0xB2 || d == 0xB3 || d == 0xB5 || d == 0xB7 || d == 0xB9) {
        ++i;
        continue;
      }
    }
    if (c == 0xE2 && i + 2 < u.size() && static_cast<unsigned char>(u[i + 1]) == 0x81) {
      const auto d = static_cast<unsigned char>(u[i + 2]);
      if (d == 0xB0 || (d >= 0xB4 && d <= 0xBB)) {
        i += 2;
        continue;
      }
    }
    *bad_pos = i;
    return false;
  }
  return true;
}

struct VisitResult {
  Dims dims{};
  bool unsupported = false;  // timestamp or logarithmic unit
};

ut_status visit_basic(const ut_unit* unit, void* arg);
ut_status visit_product(const ut_unit*, int count, const ut_unit* const* basic, const int* powers,
                        void* arg);
ut_status visit_galilean(const ut_unit*, double, const ut_unit* underlying, double, void* arg);
ut_status visit_timestamp(const ut_unit*, const ut_unit*, double, void* arg) {
  static_cast<VisitResult*>(arg)->unsupported = true;
  return UT_SUCCESS;
}
ut_status visit_logarithmic(const ut_unit*, double, const ut_unit*, void* arg) {
  static_cast<VisitResult*>(arg)->unsupported = true;
  return UT_SUCCESS;
}
ut_visitor g_visitor = {visit_basic, visit_product, visit_galilean, visit_timestamp,
                        visit_logarithmic};

void add_basic(const ut_unit* unit, int power, VisitResult* r) {
  const char* sym = ut_get_symbol(unit, UT_ASCII);
  if (!sym) sym = ut_get_name(unit, UT_ASCII);
  for (std::size_t i = 0; sym && i < kBasic.size(); ++i) {
    if (std::string_view(sym) == kBasic[i]) {
      r->dims[i] += power;
      return;
    }
  }
  r->unsupported = true;  // a basic unit outside the SI database (cannot happen with it)
}
ut_status visit_basic(const ut_unit* unit, void* arg) {
  add_basic(unit, 1, static_cast<VisitResult*>(arg));
  return UT_SUCCESS;
}
ut_status visit_product(const ut_unit*, int count, const ut_unit* const* basic, const int* powers,
                        void* arg) {
  for (int i = 0; i < count; ++i) add_basic(basic[i], powers[i], static_cast<VisitResult*>(arg));
  return UT_SUCCESS;
}
ut_status visit_galilean(const ut_unit*, double, const ut_unit* underlying, double, void* arg) {
  return ut_accept_visitor(underlying, &g_visitor, arg);
}

VisitResult analyse(const ut_unit* unit) {
  VisitResult r;
  if (ut_accept_visitor(unit, &g_visitor, &r) != UT_SUCCESS) r.unsupported = true;
  return r;
}

struct NamedDims {
  Dims dims;
  const char* name;
};
// Common names of dimensions (exponents of m, kg, s, A, K, mol, cd, rad).
const NamedDims kNames[] = {
    {{0, 0, 0, 0, 0, 0, 0, 0}, "dimensionless"},
    {{1, 0, 0, 0, 0, 0, 0, 0}, "length"},
    {{0, 1, 0, 0, 0, 0, 0, 0}, "mass"},
    {{0, 0, 1, 0, 0, 0, 0, 0}, "time"},
    {{0, 0, 0, 0, 1, 0, 0, 0}, "temperature"},
    {{0, 0, 0, 0, 0, 0, 0, 1}, "angle"},
    {{0, 0, -1, 0, 0, 0, 0, 1}, "angular rate"},
    {{0, 0, -2, 0, 0, 0, 0, 1}, "angular acceleration"},
    {{0, 0, -1, 0, 0, 0, 0, 0}, "frequency"},
    {{2, 0, 0, 0, 0, 0, 0, 0}, "area"},
    {{3, 0, 0, 0, 0, 0, 0, 0}, "volume"},
    {{4, 0, 0, 0, 0, 0, 0, 0}, "second moment of area"},
    {{1, 0, -1, 0, 0, 0, 0, 0}, "velocity"},
    {{1, 0, -2, 0, 0, 0, 0, 0}, "acceleration"},
    {{1, 1, -2, 0, 0, 0, 0, 0}, "force"},
    {{2, 1, -2, 0, 0, 0, 0, 0}, "energy or moment"},
    {{2, 1, -3, 0, 0, 0, 0, 0}, "power"},
    {{-1, 1, -2, 0, 0, 0, 0, 0}, "pressure"},
    {{-1, 1, 0, 0, 0, 0, 0, 0}, "mass per unit length"},
    {{-2, 1, 0, 0, 0, 0, 0, 0}, "mass per unit area"},
    {{-3, 1, 0, 0, 0, 0, 0, 0}, "density"},
    {{2, 1, 0, 0, 0, 0, 0, 0}, "moment of inertia"},
    {{0, 1, -2, 0, 0, 0, 0, 0}, "stiffness (force per length)"},
    {{1, 1, -2, 0, 0, 0, 0, -1}, "torsional stiffness per angle"},
    {{2, 1, -2, 0, 0, 0, 0, -1}, "moment per angle"},
    {{3, 1, -2, 0, 0, 0, 0, 0}, "bending stiffness (EI)"},
    {{0, 1, -1, 0, 0, 0, 0, 0}, "damping (force per velocity) or mass flow"},
    {{-1, 1, -1, 0, 0, 0, 0, 0}, "dynamic viscosity"},
    {{2, 0, -1, 0, 0, 0, 0, 0}, "kinematic viscosity"},
    {{2, 0, -2, 0, 0, 0, 0, 0}, "specific energy"},
    {{2, 0, -2, 0, -1, 0, 0, 0}, "specific heat"},
    {{0, 0, 0, 0, -1, 0, 0, 0}, "inverse temperature"},
    {{1, 0, 0, 0, -1, 0, 0, 0}, "length per temperature"},
    {{-1, 0, 0, 0, 1, 0, 0, 0}, "temperature gradient"},
};

std::string dims_name(const Dims& d) {
  for (const auto& n : kNames)
    if (n.dims == d) return n.name;
  std::string out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] == 0) continue;
    if (!out.empty()) out += ' ';
    out += kBasic[i];
    if (d[i] != 1) out += fmt::format("^{}", d[i]);
  }
  return out;
}

// Parses a unit text (already checked by allowed_unit_text) under the lock.
UnitPtr parse_locked(ut_system* sys, const std::string& unit_text) {
  return UnitPtr(ut_parse(sys, unit_text.c_str(), UT_UTF8));
}

UnitPtr parse_target_locked(ut_system* sys, std::string_view si_unit) {
  std::string t(trim(si_unit));
  UnitPtr u = parse_locked(sys, t.empty() ? "1" : t);
  if (!u)
    throw UnitError(UnitError::Kind::kBadTarget,
                    fmt::format("internal error: invalid target unit {}", quoted(si_unit)));
  return u;
}

// Converts `value` in `from_text` to `to` (all under the lock). `what` is the text quoted in
// messages ("\"3 kg\"").
double convert_locked(double value, std::string_view from_text, std::string_view to,
                      const std::string& what) {
  ut_system* sys = system_locked();
  UnitPtr target = parse_target_locked(sys, to);
  const std::string from(trim(from_text));
  if (from.size() > kMaxUnitLength)
    throw UnitError(UnitError::Kind::kSyntax,
                    fmt::format("{}: unit text longer than {} characters", what, kMaxUnitLength));
  std::size_t bad = 0;
  if (!allowed_unit_text(from, &bad))
    throw UnitError(UnitError::Kind::kSyntax,
                    fmt::format("{}: character {} cannot be part of a unit", what,
                                quoted(from.substr(bad, 1))));
  UnitPtr source = parse_locked(sys, from.empty() ? std::string("1") : from);
  if (!source)
    throw UnitError(UnitError::Kind::kUnknownUnit,
                    fmt::format("{}: unknown unit {}", what, quoted(from)));
  const VisitResult vs = analyse(source.get());
  const VisitResult vt = analyse(target.get());
  const std::string expected = dims_name(vt.dims);
  const std::string target_text(trim(to).empty() ? "1" : trim(to));
  if (vs.unsupported)
    throw UnitError(UnitError::Kind::kUnknownUnit,
                    fmt::format("{}: timestamp and logarithmic units are not supported, "
                                "expected {} (unit convertible to {})",
                                what, expected, target_text));
  if (!ut_are_convertible(source.get(), target.get()) || vs.dims[kRad] != vt.dims[kRad]) {
    const std::string got = dims_name(vs.dims);
    throw UnitError(UnitError::Kind::kWrongDimension,
                    fmt::format("{} has dimension of {}, expected {} (unit convertible to {})",
                                what, got, expected, target_text),
                    got);
  }
  ConverterPtr conv(ut_get_converter(source.get(), target.get()));
  if (!conv)
    throw UnitError(UnitError::Kind::kWrongDimension,
                    fmt::format("{}: cannot convert to {}", what, target_text));
  const double out = cv_convert_double(conv.get(), value);
  if (!std::isfinite(out))
    throw UnitError(
        UnitError::Kind::kNotFinite,
        fmt::format("{}: must be a finite number (overflows in {})", what, target_text));
  return out;
}

}  // namespace

SplitQuantity split(std::string_view text) {
  const std::string_view t = trim(text);
  const std::string what = quoted(t);
  std::string lower;
  for (char c : t) lower += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  // YAML spells the special floats .inf, -.inf and .nan.
  if (lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == ".nan")
    throw UnitError(UnitError::Kind::kNotFinite, fmt::format("{}: must be a finite number", what));
  std::string_view rest = t;
  bool negative = false;
  if (!rest.empty() && (rest.front() == '+' || rest.front() == '-')) {
    negative = rest.front() == '-';
    rest.remove_prefix(1);
  }
  if (rest.empty() || rest.front() == '+' || rest.front() == '-')
    throw UnitError(UnitError::Kind::kSyntax,
                    fmt::format("{}: expected a number, optionally followed by a unit", what));
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), v);
  if (ec == std::errc::result_out_of_range)
    throw UnitError(UnitError::Kind::kNotFinite,
                    fmt::format("{}: must be a finite number (out of range)", what));
  if (ec != std::errc())
    throw UnitError(UnitError::Kind::kSyntax,
                    fmt::format("{}: expected a number, optionally followed by a unit", what));
  if (!std::isfinite(v))
    throw UnitError(UnitError::Kind::kNotFinite, fmt::format("{}: must be a finite number", what));
  SplitQuantity out;
  out.value = negative ? -v : v;
  out.unit = std::string(trim(std::string_view(ptr, rest.data() + rest.size() - ptr)));
  return out;
}

bool has_unit(std::string_view text) {
  return !split(text).unit.empty();
}

double to_si(std::string_view text, std::string_view si_unit) {
  const SplitQuantity q = split(text);
  std::lock_guard lock(g_mutex);
  if (q.unit.empty()) {
    // A bare number is SI; still check the target so a typo in the caller is caught.
    parse_target_locked(system_locked(), si_unit);
    return q.value;
  }
  return convert_locked(q.value, q.unit, si_unit, quoted(trim(text)));
}

double convert(double value, std::string_view from, std::string_view to) {
  if (!std::isfinite(value))
    throw UnitError(UnitError::Kind::kNotFinite, "value must be a finite number");
  std::lock_guard lock(g_mutex);
  return convert_locked(value, from, to, quoted(trim(from)));
}

std::string dimension_name(std::string_view unit) {
  std::lock_guard lock(g_mutex);
  ut_system* sys = system_locked();
  const std::string u(trim(unit));
  std::size_t bad = 0;
  if (u.size() > kMaxUnitLength || !allowed_unit_text(u, &bad))
    throw UnitError(UnitError::Kind::kSyntax, fmt::format("{} is not a unit", quoted(u)));
  UnitPtr p = parse_locked(sys, u.empty() ? std::string("1") : u);
  if (!p) throw UnitError(UnitError::Kind::kUnknownUnit, fmt::format("unknown unit {}", quoted(u)));
  const VisitResult r = analyse(p.get());
  if (r.unsupported)
    throw UnitError(
        UnitError::Kind::kUnknownUnit,
        fmt::format("{}: timestamp and logarithmic units are not supported", quoted(u)));
  return dims_name(r.dims);
}

std::string examples(std::string_view si_unit) {
  static const std::map<std::string, std::string, std::less<>> kExamples = {
      {"m", "\"8.5 m\" or \"28 ft\""},
      {"m/s", "\"77 m/s\" or \"150 kt\""},
      {"rad/s", "\"23.2 rad/s\" or \"222 rpm\""},
      {"rad", "\"8 deg\" or \"0.14 rad\""},
      {"N", "\"60000 N\" or \"13600 lbf\""},
      {"m^2", "\"1.06 m^2\" or \"11.4 ft^2\""},
      {"kg/m", "\"8.9 kg/m\" or \"0.5 lb/in\""},
      {"m^4", "\"1e-6 m^4\" or \"2.5 in^4\""},
      {"kg", "\"6000 kg\" or \"13000 lb\""},
      {"Pa", "\"101325 Pa\" or \"14.7 psi\""},
      {"K", "\"288.15 K\" or \"15 degC\""},
      {"W", "\"1.5e6 W\" or \"2000 hp\""},
      {"s", "\"0.1 s\" or \"2 min\""},
      {"kg/m^3", "\"1.225 kg/m^3\" or \"0.002377 slug/ft^3\""},
      {"kg m^2", "\"1500 kg m^2\" or \"1100 slug ft^2\""},
      {"N m", "\"5000 N m\" or \"3700 ft lbf\""},
      {"1/s", "\"10 Hz\" or \"10 1/s\""},
      {"Hz", "\"10 Hz\" or \"600 min^-1\""},
      {"1", "\"0.3\" or \"30 %\""},
  };
  const std::string_view t = trim(si_unit);
  const auto it = kExamples.find(t);
  if (it != kExamples.end()) return it->second;
  return fmt::format("\"1.5 {}\"", t);
}

}  // namespace units
}  // namespace rotordyn
