// Case-file reader (src/rotordyn/io/case_reader.hpp): golden tests of the complete error
// text for typical mistakes (issue 2, "Tests that must exist"), and positive tests of
// extends, --set, understood() and section lists. Reference values: 28 ft = 8.5344 m,
// 150 kt = 77.1667 m/s, 222 rpm = 23.2478 rad/s (exact unit definitions, NIST SP 811).
#include "rotordyn/io/case_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using rotordyn::InputError;
using rotordyn::io::CaseFile;
using rotordyn::io::Override;
using rotordyn::io::Range;
using rotordyn::io::Section;

const std::string kCases = std::string(ROTORDYN_TEST_DATA) + "/cases";
constexpr double kDeg = std::numbers::pi / 180.0;

struct Airfoil {
  std::string file;
  double r_over_R = 0.0;
};

struct Spec {
  double radius_m = 0.0;
  int blades = 0;
  double twist_rad = 0.0;
  double omega_rad_s = 0.0;
  double chord_m = 0.0;
  std::vector<Airfoil> airfoils;
  double speed_m_s = 0.0;
  double altitude_m = 0.0;
  std::string mode;
};

// A small schema reader, in the style of the physics readers that use this interface.
Spec read_spec(const std::shared_ptr<CaseFile>& cf) {
  Spec s;
  Section root = cf->root();
  Section rotor = root.section("rotor", true);
  s.radius_m = rotor.quantity("radius", "m", Range::positive());
  s.blades = rotor.integer("blades", 1, 20);
  s.twist_rad = rotor.angle("twist", Range::closed(-45 * kDeg, 45 * kDeg), 0.0);
  s.omega_rad_s = rotor.quantity("omega", "rad/s", Range::positive(), 27.0);
  s.chord_m = rotor.quantity("chord", "m", Range::positive(), 0.5);
  for (const Section& a : rotor.section_list("airfoils")) {
    Airfoil af;
    af.file = a.path_to_file("file");
    af.r_over_R = a.number("r_over_R", Range::closed(0.0, 1.0));
    a.finish();
    s.airfoils.push_back(af);
  }
  rotor.finish();
  Section flight = root.section("flight");
  s.speed_m_s = flight.quantity("speed", "m/s", Range::non_negative());
  s.altitude_m = flight.quantity("altitude", "m", {}, 0.0);
  s.mode = flight.choice("mode", {"hover", "forward", "climb"}, std::string("forward"));
  flight.finish();
  root.finish();
  return s;
}

// Loads text (name "case.yaml", relative paths from tests/data/cases), reads it and returns
// the error message, or "(no error)".
std::string error_of_text(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    read_spec(CaseFile::load_string(text, "case.yaml", overrides, kCases));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string error_of_file(const std::string& path, const std::vector<Override>& overrides = {}) {
  try {
    read_spec(CaseFile::load(path, overrides));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* const kGood =
    "rotor:\n"
    "  radius: 8.5 m\n"
    "  blades: 4\n"
    "  twist: -8 deg\n"
    "flight:\n"
    "  speed: 150 kt\n";

// ---- golden error texts -------------------------------------------------------------------

TEST(CaseReaderErrors, MissingRequiredKey) {
  EXPECT_EQ(error_of_text("rotor:\n  blades: 4\nflight:\n  speed: 0\n"),
            "case.yaml:1:1: key 'rotor.radius': required key is missing (expected a length "
            "(e.g. \"8.5 m\" or \"28 ft\"))");
}

TEST(CaseReaderErrors, MissingRequiredSection) {
  EXPECT_EQ(error_of_text("flight:\n  speed: 0\n"),
            "case.yaml:1:1: key 'rotor': required section is missing");
}

TEST(CaseReaderErrors, MisspeltKeyDidYouMean) {
  EXPECT_EQ(error_of_text("rotor:\n  radius: 8 m\n  blades: 4\n  bldaes: 5\nflight:\n  speed: 0\n"),
            "case.yaml:4:3: key 'rotor.bldaes': unknown key; did you mean 'blades'?");
  EXPECT_EQ(error_of_text("rotor:\n  radius: 8 m\n  blades: 4\nflite:\n  speed: 0\n"),
            "case.yaml:1:1: key 'flight.speed': required key is missing (expected a velocity "
            "(e.g. \"77 m/s\" or \"150 kt\"))");
  EXPECT_EQ(error_of_text(std::string(kGood) + "fligth:\n  speed: 0\n"),
            "case.yaml:7:1: key 'fligth': unknown key; did you mean 'flight'?");
}

TEST(CaseReaderErrors, UnknownKeyWithoutCloseMatch) {
  EXPECT_EQ(error_of_text(std::string(kGood) + "  weather: sunny\n"),
            "case.yaml:7:3: key 'flight.weather': unknown key (known keys here: speed, "
            "altitude, mode)");
}

TEST(CaseReaderErrors, WrongType) {
  EXPECT_EQ(error_of_text("rotor:\n  radius: [8, 9]\n"),
            "case.yaml:2:11: key 'rotor.radius': expected a length (e.g. \"8.5 m\" or \"28 "
            "ft\"), got a list");
  EXPECT_EQ(error_of_text("rotor:\n  radius: 8 m\n  blades: four\n"),
            "case.yaml:3:11: key 'rotor.blades': expected a whole number from 1 to 20, got "
            "\"four\"");
  EXPECT_EQ(error_of_text("rotor: 8 m\n"),
            "case.yaml:1:8: key 'rotor': expected a section (keys with values, one per line), got "
            "\"8 m\"");
}

TEST(CaseReaderErrors, NegativeRadiusRange) {
  EXPECT_EQ(error_of_text("rotor:\n  radius: -8.5 m\n"),
            "case.yaml:2:11: key 'rotor.radius': must be > 0 m, got -8.5 m");
  EXPECT_EQ(error_of_text("rotor:\n  radius: 8 m\n  blades: 40\n"),
            "case.yaml:3:11: key 'rotor.blades': must be from 1 to 20, got \"40\"");
  EXPECT_EQ(error_of_text("rotor:\n  radius: 8 m\n  blades: 4\n  twist: 60 deg\n"),
            "case.yaml:4:10: key 'rotor.twist': must be in [-0.785398, 0.785398] rad, got "
            "1.0472 rad (60 deg)");
}

TEST(CaseReaderErrors, UnitOfWrongDimension) {
  EXPECT_EQ(error_of_text("rotor:\n  radius: 3 kg\n"),
            "case.yaml:2:11: key 'rotor.radius': expected a length (e.g. \"8.5 m\" or \"28 "
            "ft\"), got \"3 kg\" (dimension mass)");
  EXPECT_EQ(error_of_text("rotor:\n  radius: 8 m\n  blades: 4\n  twist: 3 m\n"),
            "case.yaml:4:10: key 'rotor.twist': expected an angle (e.g. \"8 deg\" or \"0.14 "
            "rad\"), got \"3 m\" (dimension length)");
}

TEST(CaseReaderErrors, UnknownUnit) {
  EXPECT_EQ(error_of_text("rotor:\n  radius: 8 furlongz\n"),
            "case.yaml:2:11: key 'rotor.radius': expected a length (e.g. \"8.5 m\" or \"28 "
            "ft\"), got \"8 furlongz\" (unknown unit \"furlongz\")");
}

TEST(CaseReaderErrors, NanAndInf) {
  EXPECT_EQ(error_of_text("rotor:\n  radius: .nan\n"),
            "case.yaml:2:11: key 'rotor.radius': must be a finite number, got \".nan\"");
  EXPECT_EQ(error_of_text("rotor:\n  radius: .inf\n"),
            "case.yaml:2:11: key 'rotor.radius': must be a finite number, got \".inf\"");
  EXPECT_EQ(error_of_text("rotor:\n  radius: 1e999 ft\n"),
            "case.yaml:2:11: key 'rotor.radius': must be a finite number, got \"1e999 ft\"");
}

TEST(CaseReaderErrors, EmptyFile) {
  const std::string empty = kCases + "/empty.yaml";
  EXPECT_EQ(error_of_file(empty), empty +
                                      ":1:1: the file is empty; expected a mapping of sections "
                                      "such as 'rotor:' and 'flight:'");
  const std::string comments = kCases + "/comments_only.yaml";
  EXPECT_EQ(error_of_file(comments), comments +
                                         ":1:1: the file is empty; expected a mapping of "
                                         "sections such as 'rotor:' and 'flight:'");
}

TEST(CaseReaderErrors, MissingOrUnreadableFile) {
  const std::string missing = kCases + "/no_such_case.yaml";
  EXPECT_EQ(error_of_file(missing), missing + ": cannot read the case file: no such file");
  // A directory cannot be read as a file (a permission test would not fail under root).
  EXPECT_EQ(error_of_file(kCases), kCases +
                                       ": cannot read the case file: it is a directory, not "
                                       "a file");
}

TEST(CaseReaderErrors, DuplicateKey) {
  const std::string f = kCases + "/duplicate.yaml";
  EXPECT_EQ(error_of_file(f),
            f + ":4:3: key 'rotor.radius': duplicate key (first given at line 2)");
}

TEST(CaseReaderErrors, TabIndentation) {
  const std::string f = kCases + "/tabs.yaml";
  EXPECT_EQ(error_of_file(f), f + ":3:1: tabs are not allowed for indentation in YAML; use spaces");
}

TEST(CaseReaderErrors, ExtendsCycle) {
  const std::string a = kCases + "/cycle_a.yaml";
  const std::string b = kCases + "/cycle_b.yaml";
  EXPECT_EQ(error_of_file(a),
            b + ":1:10: key 'extends': 'extends' cycle: " + a + " -> " + b + " -> " + a);
}

TEST(CaseReaderErrors, ExtendsMissingFile) {
  const std::string f = kCases + "/extends_missing.yaml";
  EXPECT_EQ(error_of_file(f), f + ":1:10: key 'extends': cannot read '" + kCases +
                                  "/no_such_base.yaml': no such file");
}

TEST(CaseReaderErrors, ErrorInOverlayNamesOverlayFile) {
  const std::string f = kCases + "/base_bad_unit.yaml";
  EXPECT_EQ(error_of_file(f), f + ":3:11: key 'rotor.radius': expected a length (e.g. \"8.5 m\" or "
                                  "\"28 ft\"), got \"3 kg\" (dimension mass)");
}

TEST(CaseReaderErrors, BadSetPath) {
  EXPECT_EQ(error_of_text(kGood, {{"rotor.radius.x", "3"}}),
            "--set: key 'rotor.radius.x': bad key path: 'rotor.radius' is a value, not a "
            "section, so it has no key 'x'");
  EXPECT_EQ(error_of_file(kCases + "/base.yaml", {{"rotor.airfoils.5.file", "x.c81"}}),
            "--set: key 'rotor.airfoils.5.file': bad key path: index 5 is out of range for list "
            "'rotor.airfoils' (indices 0 to 1)");
  EXPECT_EQ(error_of_file(kCases + "/base.yaml", {{"rotor.airfoils.first.file", "x.c81"}}),
            "--set: key 'rotor.airfoils.first.file': bad key path: 'rotor.airfoils' is a list, so "
            "'first' must be an element index (indices 0 to 1)");
  EXPECT_EQ(error_of_text(kGood, {{"rotor..radius", "3"}}),
            "--set: key 'rotor..radius': bad key path: empty name between dots");
  // A key created by --set that nobody reads is reported as unknown, located at --set.
  EXPECT_EQ(error_of_text(kGood, {{"rotor.radiuss", "3 m"}}),
            "--set: key 'rotor.radiuss': unknown key; did you mean 'radius'?");
  EXPECT_EQ(error_of_text(kGood, {{"rotor.radius", "3 kg"}}),
            "--set: key 'rotor.radius': expected a length (e.g. \"8.5 m\" or \"28 ft\"), got "
            "\"3 kg\" (dimension mass)");
}

TEST(CaseReaderErrors, ParseOverride) {
  try {
    rotordyn::io::parse_override("rotor.radius");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--set: expected key.path=value, got \"rotor.radius\"");
  }
  const Override o = rotordyn::io::parse_override(" flight.speed = 120 kt");
  EXPECT_EQ(o.key_path, "flight.speed");
  EXPECT_EQ(o.value, " 120 kt");
}

TEST(CaseReaderErrors, BareNumberForAngle) {
  EXPECT_EQ(error_of_text("rotor:\n  radius: 8 m\n  blades: 4\n  twist: -8\n"),
            "case.yaml:4:10: key 'rotor.twist': an angle needs a unit: write \"-8 deg\" or \"-8 "
            "rad\", or use the key 'twist_deg' or 'twist_rad' for a bare number");
  EXPECT_EQ(error_of_text("rotor:\n  radius: 8 m\n  blades: 4\n  twist_deg: -8 deg\n"),
            "case.yaml:4:14: key 'rotor.twist_deg': expected a number of degrees without a unit, "
            "got \"-8 deg\"");
  EXPECT_EQ(error_of_text("rotor:\n  radius: 8 m\n  blades: 4\n  twist: -8 deg\n  twist_deg: -8\n"),
            "case.yaml:5:3: key 'rotor.twist_deg': the angle is given twice: 'twist' and "
            "'twist_deg'; keep one");
}

TEST(CaseReaderErrors, ChoiceDidYouMean) {
  EXPECT_EQ(error_of_text(std::string(kGood) + "  mode: hovr\n"),
            "case.yaml:7:9: key 'flight.mode': expected one of 'hover', 'forward', 'climb', got "
            "\"hovr\"; did you mean 'hover'?");
}

TEST(CaseReaderErrors, YamlSyntax) {
  EXPECT_EQ(error_of_text("rotor:\n  radius: [8, 9\n"),
            "case.yaml:3:1: YAML syntax error: a '[' is not closed by ']'");
  EXPECT_EQ(error_of_text("rotor: 1\n---\nflight: 2\n"),
            "case.yaml:2:1: a case file holds one YAML document; a second one ('---') starts here");
  // Regression (found by fuzz_case_loader): yaml-cpp's LoadAll loops for ever on this.
  EXPECT_EQ(error_of_text(",\n"), "case.yaml:1:1: YAML syntax error: unexpected \",\"");
  EXPECT_EQ(error_of_text("- 1\n- 2\n"),
            "case.yaml:1:1: expected a mapping of sections such as 'rotor:' at the top level, got "
            "a list");
}

TEST(CaseReaderErrors, FileNotFoundInList) {
  EXPECT_EQ(error_of_file(kCases + "/base.yaml", {{"rotor.airfoils.1.file", "missing.c81"}}),
            "--set: key 'rotor.airfoils.1.file': file \"missing.c81\" not found (looked for "
            "'missing.c81')");
}

TEST(CaseReaderErrors, AliasCycleAndDepthAreLimited) {
  EXPECT_NE(error_of_text("rotor: &a [*a]\n").find("nested deeper than 64 levels"),
            std::string::npos);
  std::string deep = "rotor: ";
  for (int i = 0; i < 200; ++i) deep += "[";
  EXPECT_NE(error_of_text(deep).find("case.yaml:"), std::string::npos);
}

// ---- positive tests -------------------------------------------------------------------------

TEST(CaseReader, ReadsUnitsFromFile) {
  const Spec s = read_spec(CaseFile::load(kCases + "/base.yaml"));
  EXPECT_NEAR(s.radius_m, 8.5344, 1e-12);
  EXPECT_EQ(s.blades, 4);
  EXPECT_NEAR(s.twist_rad, -8 * kDeg, 1e-15);
  EXPECT_NEAR(s.omega_rad_s, 23.2478, 23.2478e-5);
  EXPECT_NEAR(s.speed_m_s, 77.1667, 77.1667e-5);
  ASSERT_EQ(s.airfoils.size(), 2u);
  EXPECT_EQ(s.airfoils[0].file, kCases + "/naca0012.c81");
  EXPECT_EQ(s.airfoils[1].r_over_R, 1.0);  // "100 %"
  EXPECT_EQ(s.mode, "forward");
}

TEST(CaseReader, ExtendsMergesDeeply) {
  const Spec s = read_spec(CaseFile::load(kCases + "/derived.yaml"));
  EXPECT_NEAR(s.radius_m, 8.5344, 1e-12);       // from base.yaml
  EXPECT_NEAR(s.twist_rad, -12 * kDeg, 1e-15);  // overlay's twist_deg wins over base twist
  EXPECT_NEAR(s.speed_m_s, 120 * 1852.0 / 3600.0, 1e-12);  // overlay
  EXPECT_NEAR(s.altitude_m, 1000.0, 0.0);                  // base, sibling of an overridden key
  EXPECT_EQ(s.airfoils.size(), 2u);
}

TEST(CaseReader, ExtendsChainReplacesListsWhole) {
  const Spec s = read_spec(CaseFile::load(kCases + "/derived_twice.yaml"));
  ASSERT_EQ(s.airfoils.size(), 1u);
  // Relative to sub/derived_list.yaml, the file that wrote it.
  EXPECT_EQ(s.airfoils[0].file, kCases + "/naca0012.c81");
  EXPECT_EQ(s.airfoils[0].r_over_R, 0.5);
  EXPECT_NEAR(s.chord_m, 1.5 * 0.3048, 1e-12);
  EXPECT_EQ(s.mode, "hover");
  EXPECT_NEAR(s.radius_m, 8.5344, 1e-12);
}

TEST(CaseReader, SetOverridesValueAndUnit) {
  const Spec s =
      read_spec(CaseFile::load(kCases + "/base.yaml", {{"flight.speed", "120 kt"},
                                                       {"rotor.blades", "5"},
                                                       {"rotor.radius", "8"},
                                                       {"rotor.airfoils.1.r_over_R", "0.9"},
                                                       {"rotor.twist_deg", "-10"}}));
  EXPECT_NEAR(s.speed_m_s, 120 * 1852.0 / 3600.0, 1e-12);
  EXPECT_EQ(s.blades, 5);
  EXPECT_EQ(s.radius_m, 8.0);  // bare number: SI
  EXPECT_EQ(s.airfoils[1].r_over_R, 0.9);
  EXPECT_NEAR(s.twist_rad, -10 * kDeg, 1e-15);  // --set layer wins over the file's "twist"
}

TEST(CaseReader, SetCreatesKeyThatIsRead) {
  const Spec s =
      read_spec(CaseFile::load_string(kGood, "case.yaml", {{"flight.altitude", "3 km"}}, kCases));
  EXPECT_EQ(s.altitude_m, 3000.0);
}

TEST(CaseReader, UnderstoodIsSi) {
  auto cf = CaseFile::load(kCases + "/base.yaml");
  read_spec(cf);
  const nlohmann::json& u = cf->understood();
  EXPECT_NEAR(u["rotor"]["radius"].get<double>(), 8.5344, 1e-12);
  EXPECT_NEAR(u["rotor"]["twist"].get<double>(), -8 * kDeg, 1e-15);
  EXPECT_EQ(u["rotor"]["blades"].get<int>(), 4);
  EXPECT_EQ(u["rotor"]["chord"].get<double>(), 0.5);  // "0.5 m"
  ASSERT_TRUE(u["rotor"]["airfoils"].is_array());
  EXPECT_EQ(u["rotor"]["airfoils"][1]["r_over_R"].get<double>(), 1.0);
  EXPECT_EQ(u["rotor"]["airfoils"][0]["file"].get<std::string>(), kCases + "/naca0012.c81");
  EXPECT_EQ(u["flight"]["altitude"].get<double>(), 1000.0);
  EXPECT_EQ(u["flight"]["mode"].get<std::string>(), "forward");
  EXPECT_FALSE(u.contains("extends"));
}

TEST(CaseReader, DefaultsAreRecorded) {
  auto cf = CaseFile::load_string(kGood, "case.yaml", {}, kCases);
  const Spec s = read_spec(cf);
  EXPECT_EQ(s.omega_rad_s, 27.0);
  EXPECT_EQ(cf->understood()["rotor"]["omega"].get<double>(), 27.0);
  EXPECT_FALSE(cf->understood()["rotor"].contains("airfoils"));  // optional list, absent
}

TEST(CaseReader, SectionListAndKeys) {
  auto cf = CaseFile::load(kCases + "/base.yaml");
  Section rotor = cf->root().section("rotor");
  const std::vector<Section> list = rotor.section_list("airfoils");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1].path(), "rotor.airfoils.1");
  EXPECT_EQ(list[1].keys(), (std::vector<std::string>{"file", "r_over_R"}));
  EXPECT_TRUE(rotor.has("radius"));
  EXPECT_FALSE(rotor.has("hinge"));
  const rotordyn::SourceLocation loc = list[1].location("r_over_R");
  EXPECT_EQ(loc.file, kCases + "/base.yaml");
  EXPECT_EQ(loc.line, 12);
  EXPECT_EQ(loc.column, 17);
  EXPECT_EQ(loc.key_path, "rotor.airfoils.1.r_over_R");
}

TEST(CaseReader, FinishAllFindsUnreadSections) {
  auto cf = CaseFile::load_string(std::string(kGood) + "airframe:\n  mass: 3 t\n", "case.yaml");
  Section root = cf->root();
  root.section("rotor").quantity("radius", "m");
  try {
    cf->finish_all();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "case.yaml:3:3: key 'rotor.blades': unknown key");
  }
}

TEST(CaseReader, OtherAccessors) {
  auto cf = CaseFile::load_string(
      "a:\n  on: yes\n  off: False\n  name: 1234\n  tags: [x, y]\n  one: z\n"
      "  ratio: 12.5 %\n  ang_rad: 0.25\n  lengths: [1 m, 2 ft, 3]\n",
      "case.yaml");
  Section a = cf->root().section("a");
  EXPECT_TRUE(a.boolean("on"));
  EXPECT_FALSE(a.boolean("off"));
  EXPECT_EQ(a.string("name"), "1234");
  EXPECT_EQ(a.string_list("tags"), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(a.string_list("one"), (std::vector<std::string>{"z"}));
  EXPECT_EQ(a.number("ratio"), 0.125);
  EXPECT_EQ(a.angle("ang"), 0.25);
  EXPECT_EQ(a.optional_angle("missing"), std::nullopt);
  EXPECT_EQ(a.optional_quantity("missing", "m"), std::nullopt);
  const std::vector<double> l = a.quantity_list("lengths", "m");
  ASSERT_EQ(l.size(), 3u);
  EXPECT_NEAR(l[1], 0.6096, 1e-12);
  EXPECT_EQ(l[2], 3.0);
  a.finish();
}

}  // namespace
