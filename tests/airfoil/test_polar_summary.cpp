// Polar import, summary and convert (the logic behind `rotordyn airfoil show|convert`).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "rotordyn/airfoil/summary.hpp"
#include "rotordyn/airfoil/table_airfoil.hpp"
#include "rotordyn/core/error.hpp"
#include "test_util.hpp"

namespace rotordyn::airfoil {
namespace {

using testing::kMbdynC81;
using testing::kTestData;

TEST(Polar, CsvWithHeaderAndMach) {
  const C81Data d = read_airfoil_table_file(kTestData + "/polar-csv.csv");
  EXPECT_EQ(d.format, TableFormat::kPolar);
  EXPECT_EQ(d.name, "polar-csv");
  EXPECT_EQ(d.cl.mach, std::vector<double>{0.2});
  EXPECT_EQ(d.cl.alpha_deg, (std::vector<double>{-180, -10, 0, 10, 180}));
  EXPECT_EQ(d.cl.values, (std::vector<double>{0, -1, 0, 1, 0}));
  EXPECT_EQ(d.cd.values, (std::vector<double>{0.02, 0.02, 0.01, 0.02, 0.02}));
  EXPECT_EQ(d.cm.values, (std::vector<double>{0, 0.01, 0, -0.01, 0}));
  const TableAirfoil foil(d);
  EXPECT_DOUBLE_EQ(foil.evaluate(deg_to_rad(5.0), 0.7).cl, 0.5);  // Mach-independent
}

TEST(Polar, AeroDynLayout) {
  const C81Data d = read_airfoil_table_file(kTestData + "/polar-aerodyn.dat");
  EXPECT_EQ(d.cl.alpha_deg, (std::vector<double>{-180, 0, 10, 180}));
  EXPECT_EQ(d.cl.values, (std::vector<double>{0, 0, 1, 0}));
  EXPECT_EQ(d.cm.values, (std::vector<double>{0, 0, -0.01, 0}));
  EXPECT_EQ(d.cl.mach, std::vector<double>{0.0});
  ASSERT_FALSE(d.notes.empty());
  EXPECT_EQ(d.notes.front(), "no Mach number given: the polar is tabulated at Mach 0");
}

TEST(Polar, ThreeColumnsAndErrors) {
  const C81Data d = parse_polar("0 0 0.01\n10 1 0.02\n", "p.txt");
  EXPECT_EQ(d.cm.values, (std::vector<double>{0, 0}));
  try {
    parse_polar("alpha cl cd cm\n0 0 0.01 0\n-1 0 0.01 0\n", "p.txt");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "p.txt:3:1: angles of attack must increase strictly: -1 after 0");
  }
  try {
    parse_polar("# nothing\n", "p.txt");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "p.txt: expected a polar table with at least 2 rows of alpha_deg, cl, cd[, cm]");
  }
  try {
    parse_polar("0 0 0.01\n10 1 0.02\nEOT\n20 1 0.1\n", "p.txt");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "p.txt:4:1: found a second data table (the first ended at line 2); "
                 "expected a single-Mach polar");
  }
}

TEST(Summary, MbdynTable) {
  const C81Data d = read_c81_file(kMbdynC81);
  const TableSummary s = summarize(d);
  ASSERT_EQ(s.lift.size(), 11u);
  // M = 0 column: cl_max 1.334 at 13 deg (the 14 deg row has 1.333); α0 = 0.
  EXPECT_EQ(s.lift[0].cl_max, 1.334);
  EXPECT_EQ(s.lift[0].alpha_cl_max_deg, 13.0);
  EXPECT_EQ(s.lift[0].alpha0_deg, 0.0);
  EXPECT_NEAR(s.lift[0].lift_slope_per_rad, 6.044704738630185, 1e-12);
  // M = .7 column: .98 at 15 deg.
  EXPECT_EQ(s.lift[6].cl_max, .98);
  EXPECT_EQ(s.lift[6].alpha_cl_max_deg, 15.0);
  // CD within |α| <= 30 deg at M = 0: minimum .008 at 0 deg; at M = 1: .095 at 0 deg (the
  // reverse-flow rows at ±180 deg have .022 but lie outside the search range).
  EXPECT_EQ(s.drag[0].cd_min, .008);
  EXPECT_EQ(s.drag[0].alpha_cd_min_deg, 0.0);
  EXPECT_EQ(s.drag[10].cd_min, .095);
  std::ostringstream out;
  EXPECT_EQ(show_airfoil_file(kMbdynC81, false, "", out), 0);
  EXPECT_NE(out.str().find("airfoil: PROFILO NACA 0012\nformat: C81 fixed-width\n"),
            std::string::npos);
  EXPECT_NE(out.str().find("CM block: 9 Mach numbers [0.2 0.3 0.4 0.5 0.6 0.7 0.75 0.8 0.9], 47 "
                           "angles from -180 to 180 deg"),
            std::string::npos);
}

TEST(Convert, PolarToC81RoundTrip) {
  const auto dir = std::filesystem::temp_directory_path() / "rotordyn_airfoil_test_convert";
  std::filesystem::create_directories(dir);
  const std::string out_path = (dir / "polar.c81").string();
  std::ostringstream out;
  EXPECT_EQ(convert_airfoil_file(kTestData + "/polar-csv.csv", out_path, out), 0);
  const C81Data a = read_airfoil_table_file(kTestData + "/polar-csv.csv");
  const C81Data b = read_c81_file(out_path);
  EXPECT_EQ(b.name, "polar-csv");
  EXPECT_EQ(a.cl.values, b.cl.values);
  EXPECT_EQ(a.cd.values, b.cd.values);
  EXPECT_EQ(a.cm.alpha_deg, b.cm.alpha_deg);
  EXPECT_NE(out.str().find("(single-Mach polar), wrote"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Convert, UnreadableFile) {
  std::ostringstream out;
  try {
    convert_airfoil_file("/nonexistent/x.c81", "/tmp/never.c81", out);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.c81: cannot open the file for reading");
  }
}

}  // namespace
}  // namespace rotordyn::airfoil
