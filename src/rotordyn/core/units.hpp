// Physical quantities written with a unit ("28 ft", "222 rpm", "8 deg") converted to SI with
// UDUNITS-2 (docs/case-files.md, "Quantities and units").
//
// Angles. UDUNITS treats the radian as a dimensionless unit, so on its own it would accept
// "3" or "15 %" for an angle and "222 rpm" for a plain frequency in 1/s. rotordyn adds one
// rule on top: the power of the radian in the given unit must equal its power in the target
// unit. Hence, with target "rad" only angle units are accepted ("8 deg", "0.1 rad", "1 rev");
// with target "rad/s" only angular rates ("222 rpm", "23 rad/s", "2 rev/s"), not "3 Hz"; with
// target "1/s" or "Hz" only frequencies, not "222 rpm"; and a dimensionless target ("1")
// accepts no angle. A bare number (no unit) is taken as already in `si_unit`, whatever it
// is; callers that want to forbid bare angles (the case reader does) check has_unit().
//
// Units added to the UDUNITS-2 database: deg, degs (degree), rev (revolution), lbm (pound
// mass); redefined because UDUNITS reads them with an SI prefix: mph (mile/hour, not
// milli-phot) and nmi (nautical mile, not nano-mile). Affine units (degC, degF) convert as
// absolute temperatures; timestamp ("s since ...") and logarithmic units are rejected.
//
// The unit system is read once (std::call_once) and stays allocated until exit; every
// UDUNITS call is serialised by a mutex (its parser is not reentrant).
#pragma once

#include <string>
#include <string_view>

#include "rotordyn/core/error.hpp"

namespace rotordyn {

/// A quantity text that cannot be converted. Derives from InputError (with no location), so
/// it maps to exit status 2; the case reader re-throws it with file, line and key path.
class UnitError : public InputError {
 public:
  enum class Kind {
    kSyntax,          ///< no number at the start, or characters that cannot be a unit
    kNotFinite,       ///< NaN, infinity or a number out of double range
    kUnknownUnit,     ///< UDUNITS does not know the unit
    kWrongDimension,  ///< unit known but not convertible to the target
    kBadTarget,       ///< the target SI unit itself is invalid (a programming error)
  };
  UnitError(Kind kind, const std::string& message, std::string got_dimension = {});
  Kind kind() const noexcept { return kind_; }
  /// For kWrongDimension: the dimension of the unit given ("mass"), else empty.
  const std::string& got_dimension() const noexcept { return got_dimension_; }

 private:
  Kind kind_;
  std::string got_dimension_;
};

namespace units {

/// A quantity text split into its number and its unit text (both trimmed).
struct SplitQuantity {
  double value = 0.0;
  std::string unit;  ///< empty for a bare number
};

/// Splits "  -4.5e1 deg " into {-45, "deg"}. Throws UnitError (kSyntax, kNotFinite).
SplitQuantity split(std::string_view text);

/// True when the text has a unit after its number ("8 deg"), false for a bare number ("8").
/// Throws UnitError like split().
bool has_unit(std::string_view text);

/// Converts a quantity text such as "28 ft" to `si_unit` (any UDUNITS expression: "m",
/// "rad/s", "kg/m", "m^4", "1"). A bare number is returned unchanged (taken as SI). Throws
/// UnitError, e.g. `"3 kg" has dimension of mass, expected length (unit convertible to m)`.
double to_si(std::string_view text, std::string_view si_unit);

/// Converts `value` from unit `from` to unit `to`, with the same rules as to_si().
double convert(double value, std::string_view from, std::string_view to);

/// A human name of the dimension of a unit: "length", "velocity", "angular rate", "force",
/// "mass per unit length", "dimensionless", ...; falls back to the SI base-unit expression
/// ("m^2 kg s^-3 A^-1") when it has no common name. Throws UnitError for an unknown unit.
std::string dimension_name(std::string_view unit);

/// Two example texts for a quantity in `si_unit`, for error messages:
/// "\"8.5 m\" or \"28 ft\"" for "m"; "\"1.5 <si_unit>\"" when there is no stock example.
std::string examples(std::string_view si_unit);

}  // namespace units
}  // namespace rotordyn
