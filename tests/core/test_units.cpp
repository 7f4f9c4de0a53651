// Unit conversion (src/rotordyn/core/units.hpp). Reference values are exact definitions:
// 1 kt = 1852/3600 m/s, 1 rpm = 2π/60 rad/s, 1 lbf = 4.4482216152605 N (0.45359237 kg ×
// 9.80665 m/s²), 1 ft = 0.3048 m, 1 in = 0.0254 m, 1 lb = 0.45359237 kg (NIST SP 811,
// appendix B); the five headline numbers are the ones required by issue 2.
#include "rotordyn/core/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

namespace {

using rotordyn::UnitError;
using rotordyn::units::to_si;

void expect_rel(double got, double want, double rel = 1e-5) {
  EXPECT_NEAR(got, want, rel * std::abs(want)) << "got " << got << " want " << want;
}

std::string error_of(const std::string& text, const std::string& si) {
  try {
    to_si(text, si);
  } catch (const UnitError& e) {
    return e.what();
  }
  return "(no error)";
}

UnitError::Kind kind_of(const std::string& text, const std::string& si) {
  try {
    to_si(text, si);
  } catch (const UnitError& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no error for " << text << " -> " << si;
  return UnitError::Kind::kBadTarget;
}

// Issue 2, "Tests that must exist": to 1e-5 relative.
TEST(Units, IssueReferenceValues) {
  expect_rel(to_si("150 kt", "m/s"), 77.1667);
  expect_rel(to_si("222 rpm", "rad/s"), 23.2478);
  expect_rel(to_si("13600 lbf", "N"), 60495.8);
  expect_rel(to_si("11.4 ft^2", "m^2"), 1.05909);
  expect_rel(to_si("0.5 lb/in", "kg/m"), 8.92898);
}

TEST(Units, MoreConversions) {
  // 2.5 in^4 = 2.5 × 0.0254^4 m^4 = 1.04057859e-6 m^4.
  expect_rel(to_si("2.5 in^4", "m^4"), 2.5 * std::pow(0.0254, 4), 1e-12);
  expect_rel(to_si("8 deg", "rad"), 8.0 * std::numbers::pi / 180.0, 1e-12);
  expect_rel(to_si("-4 deg", "rad"), -4.0 * std::numbers::pi / 180.0, 1e-12);
  expect_rel(to_si("28 ft", "m"), 8.5344, 1e-12);
  expect_rel(to_si("1.2e3 N", "N"), 1200.0, 1e-12);
  expect_rel(to_si("1.2e3 N", "kN"), 1.2, 1e-12);
  expect_rel(to_si("15 %", "1"), 0.15, 1e-12);
  expect_rel(to_si("1 rev", "rad"), 2.0 * std::numbers::pi, 1e-12);
  expect_rel(to_si("60 mph", "m/s"), 60.0 * 1609.344 / 3600.0, 1e-12);  // not milli-phot
  expect_rel(to_si("1 nmi", "m"), 1852.0, 1e-12);                       // not nano-mile
  expect_rel(to_si("15 degC", "K"), 288.15, 1e-12);
  expect_rel(to_si("3 kts", "m/s"), 3.0 * 1852.0 / 3600.0, 1e-12);
  expect_rel(to_si("8°", "rad"), 8.0 * std::numbers::pi / 180.0, 1e-12);
  expect_rel(to_si("+2 m", "m"), 2.0, 0.0);
}

TEST(Units, BareNumberIsSi) {
  EXPECT_EQ(to_si("8.5", "m"), 8.5);
  EXPECT_EQ(to_si(" -0.25 ", "rad"), -0.25);
  EXPECT_FALSE(rotordyn::units::has_unit("8.5"));
  EXPECT_TRUE(rotordyn::units::has_unit("8.5 m"));
}

TEST(Units, WrongDimensionMessages) {
  EXPECT_EQ(error_of("3 kg", "m"),
            "\"3 kg\" has dimension of mass, expected length (unit convertible to m)");
  EXPECT_EQ(error_of("3 m", "rad"),
            "\"3 m\" has dimension of length, expected angle (unit convertible to rad)");
  EXPECT_EQ(error_of("150 kt", "rad/s"),
            "\"150 kt\" has dimension of velocity, expected angular rate (unit convertible to "
            "rad/s)");
}

// The radian is dimensionless in UDUNITS; rotordyn still keeps angles, angular rates,
// frequencies and plain numbers apart (units.hpp).
TEST(Units, AnglesAreNotPlainNumbers) {
  EXPECT_EQ(kind_of("15 %", "rad"), UnitError::Kind::kWrongDimension);
  EXPECT_EQ(kind_of("3 m/m", "rad"), UnitError::Kind::kWrongDimension);
  EXPECT_EQ(kind_of("8 deg", "1"), UnitError::Kind::kWrongDimension);
  EXPECT_EQ(kind_of("222 rpm", "1/s"), UnitError::Kind::kWrongDimension);
  EXPECT_EQ(kind_of("3 Hz", "rad/s"), UnitError::Kind::kWrongDimension);
  EXPECT_EQ(error_of("222 rpm", "Hz"),
            "\"222 rpm\" has dimension of angular rate, expected frequency (unit convertible to "
            "Hz)");
  expect_rel(to_si("600 min^-1", "Hz"), 10.0, 1e-12);
}

TEST(Units, UnknownUnits) {
  EXPECT_EQ(error_of("3 furlongz", "m"), "\"3 furlongz\": unknown unit \"furlongz\"");
  EXPECT_EQ(kind_of("3 m^^2", "m^2"), UnitError::Kind::kUnknownUnit);
  EXPECT_EQ(kind_of("3 s since 1970-01-01", "s"), UnitError::Kind::kUnknownUnit);
}

TEST(Units, GarbageText) {
  EXPECT_EQ(error_of("", "m"), "\"\": expected a number, optionally followed by a unit");
  EXPECT_EQ(error_of("ft 28", "m"), "\"ft 28\": expected a number, optionally followed by a unit");
  EXPECT_EQ(error_of("--3 m", "m"), "\"--3 m\": expected a number, optionally followed by a unit");
  EXPECT_EQ(error_of("3 m @ 2", "m"), "\"3 m @ 2\": character \"@\" cannot be part of a unit");
  EXPECT_EQ(error_of("3 m\x01", "m"), "\"3 m\\x01\": character \"\\x01\" cannot be part of a unit");
  EXPECT_EQ(kind_of(std::string(100, '1') + " " + std::string(100, 'm'), "m"),
            UnitError::Kind::kSyntax);
}

TEST(Units, NonFinite) {
  EXPECT_EQ(error_of(".nan", "m"), "\".nan\": must be a finite number");
  EXPECT_EQ(error_of("-.inf", "m"), "\"-.inf\": must be a finite number");
  EXPECT_EQ(error_of("inf m", "m"), "\"inf m\": must be a finite number");
  EXPECT_EQ(error_of("nan", "m"), "\"nan\": must be a finite number");
  EXPECT_EQ(kind_of("1e999 m", "m"), UnitError::Kind::kNotFinite);
  EXPECT_EQ(kind_of("1e308 km^4", "m^4"), UnitError::Kind::kNotFinite);  // overflows in SI
}

TEST(Units, IsAnInputErrorWithoutLocation) {
  try {
    to_si("3 kg", "m");
    FAIL();
  } catch (const rotordyn::InputError& e) {
    EXPECT_TRUE(e.where().file.empty());
    EXPECT_EQ(e.detail(), e.what());
  }
}

TEST(Units, DimensionNamesAndExamples) {
  EXPECT_EQ(rotordyn::units::dimension_name("lbf"), "force");
  EXPECT_EQ(rotordyn::units::dimension_name("rpm"), "angular rate");
  EXPECT_EQ(rotordyn::units::dimension_name("lb/in"), "mass per unit length");
  EXPECT_EQ(rotordyn::units::dimension_name("A s"), "s A");
  EXPECT_EQ(rotordyn::units::examples("m"), "\"8.5 m\" or \"28 ft\"");
  EXPECT_EQ(rotordyn::units::examples("N/m^3"), "\"1.5 N/m^3\"");
}

TEST(Units, ConvertValue) {
  expect_rel(rotordyn::units::convert(1.0, "ft", "m"), 0.3048, 1e-12);
  EXPECT_THROW(rotordyn::units::convert(1.0, "ft", "s"), UnitError);
}

TEST(Units, ThreadSafe) {
  std::vector<std::thread> threads;
  std::vector<double> out(8, 0.0);
  for (int i = 0; i < 8; ++i) threads.emplace_back([&out, i] { out[i] = to_si("150 kt", "m/s"); });
  for (auto& t : threads) t.join();
  for (double v : out) expect_rel(v, 77.1667);
}

}  // namespace
