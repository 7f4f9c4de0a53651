// C81 reader/writer tests. Reference file: /work/shared/data/airfoils/naca0012-mbdyn.c81
// (MBDyn var/, NACA 0012); its layout and counts are documented in the README beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "rotordyn/airfoil/c81.hpp"
#include "rotordyn/core/error.hpp"
#include "test_util.hpp"

namespace rotordyn::airfoil {
namespace {

using testing::join;
using testing::kMbdynC81;
using testing::kTestData;
using testing::lines_of;
using testing::slurp;

std::string error_of(const std::string& text, const std::string& name = "t.c81") {
  try {
    parse_c81(text, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(C81Read, MbdynFileCountsAndName) {
  const C81Data d = read_c81_file(kMbdynC81);
  EXPECT_EQ(d.format, TableFormat::kC81FixedWidth);
  EXPECT_EQ(d.name, "PROFILO NACA 0012");
  // Header "11391165 947": 11 39 11 65 9 47 (README of the data folder).
  EXPECT_EQ(d.cl.mach.size(), 11u);
  EXPECT_EQ(d.cl.alpha_deg.size(), 39u);
  EXPECT_EQ(d.cd.mach.size(), 11u);
  EXPECT_EQ(d.cd.alpha_deg.size(), 65u);
  EXPECT_EQ(d.cm.mach.size(), 9u);
  EXPECT_EQ(d.cm.alpha_deg.size(), 47u);
  EXPECT_EQ(d.cl.mach, (std::vector<double>{0.0, .2, .3, .4, .5, .6, .7, .75, .8, .9, 1.0}));
  EXPECT_EQ(d.cm.mach, (std::vector<double>{.2, .3, .4, .5, .6, .7, .75, .8, .9}));
  EXPECT_EQ(d.cl.alpha_deg.front(), -180.0);
  EXPECT_EQ(d.cl.alpha_deg[1], -172.5);
  EXPECT_EQ(d.cl.alpha_deg.back(), 180.0);
}

TEST(C81Read, RunTogetherFieldsAreCutByColumn) {
  // Row "-11.    -1.161-1.161 -1.19  -1.12  -.994  -.93   -.923  -.85   -.81" + ".74 .74" line.
  const C81Data d = read_c81_file(kMbdynC81);
  std::size_t i = 0;
  while (d.cl.alpha_deg[i] != -11.0) ++i;
  const std::vector<double> expected = {-1.161, -1.161, -1.19, -1.12, -.994, -.93,
                                        -.923,  -.85,   -.81,  -.74,  -.74};
  for (std::size_t j = 0; j < expected.size(); ++j) EXPECT_EQ(d.cl.value(i, j), expected[j]) << j;
  // A field with a leading blank: CD row 16 deg, M = .9 column is " .305" (columns 64-70).
  std::size_t k = 0;
  while (d.cd.alpha_deg[k] != 16.0) ++k;
  EXPECT_EQ(d.cd.value(k, 8), .305);
  EXPECT_EQ(d.cd.value(k, 10), .342);
  // Last row of the file has no trailing newline: CM 180 deg, all zero.
  EXPECT_EQ(d.cm.alpha_deg.back(), 180.0);
  EXPECT_EQ(d.cm.value(46, 8), 0.0);
  EXPECT_EQ(d.cm.value(45, 0), -.4);  // 170 deg row
}

TEST(C81Read, FreeFormatVariant) {
  const C81Data d = read_c81_file(kTestData + "/free-format.c81");
  EXPECT_EQ(d.format, TableFormat::kC81FreeFormat);
  EXPECT_EQ(d.name, "TEST FREE");
  EXPECT_EQ(d.cl.mach, (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(d.cl.alpha_deg, (std::vector<double>{-180, -10, 0, 10, 180}));
  EXPECT_EQ(d.cl.value(3, 1), 0.9);
  EXPECT_EQ(d.cd.mach, (std::vector<double>{0.3}));
  EXPECT_EQ(d.cd.value(1, 0), 0.01);
  EXPECT_EQ(d.cm.mach, (std::vector<double>{0.0, 0.5}));  // Mach record over two lines
  EXPECT_EQ(d.cm.value(1, 1), -0.01);
}

TEST(C81Read, DetectsFormat) {
  EXPECT_TRUE(looks_like_c81(slurp(kMbdynC81)));
  EXPECT_TRUE(looks_like_c81("\n\nX 1 2 1 2 1 2\n"));
  EXPECT_FALSE(looks_like_c81("alpha_deg,cl,cd,cm\n0,0,0.01,0\n"));
  EXPECT_FALSE(looks_like_c81(""));
}

TEST(C81Errors, TruncatedFile) {
  const auto lines = lines_of(slurp(kMbdynC81));
  // 100 lines end with the first line of CD row 9 (-100 deg); its continuation is missing.
  EXPECT_EQ(error_of(join(lines, 100)),
            "t.c81:101: unexpected end of file: expected a continuation line with values 10-11 "
            "of row 9 of 65 of the CD block");
  EXPECT_EQ(error_of(join(lines, 1)),
            "t.c81:2: unexpected end of file: expected the Mach numbers of the CL block");
}

TEST(C81Errors, NonNumericField) {
  auto lines = lines_of(slurp(kMbdynC81));
  ASSERT_EQ(lines[29].substr(0, 4), "-11.");
  lines[29].replace(21, 7, "abc    ");  // columns 22-28 (M = .3)
  EXPECT_EQ(error_of(join(lines, lines.size())),
            "t.c81:30:22: expected value 3 of 11 of row 14 of 39 of the CL block in columns "
            "22-28, found 'abc'");
  auto blank = lines_of(slurp(kMbdynC81));
  blank[29].replace(21, 7, "       ");
  EXPECT_EQ(error_of(join(blank, blank.size())),
            "t.c81:30:22: expected value 3 of 11 of row 14 of 39 of the CL block in columns "
            "22-28, found blank");
  auto inf = lines_of(slurp(kMbdynC81));
  inf[29].replace(21, 7, "inf    ");
  EXPECT_EQ(error_of(join(inf, inf.size())),
            "t.c81:30:22: expected value 3 of 11 of row 14 of 39 of the CL block in columns "
            "22-28, found 'inf', which is not finite");
}

TEST(C81Errors, WrongCounts) {
  auto fewer = lines_of(slurp(kMbdynC81));
  fewer[0].replace(32, 2, "38");  // CL: 38 angles, file has 39
  EXPECT_EQ(error_of(join(fewer, fewer.size())),
            "t.c81:80:1: expected the Mach-number line of the CD block (columns 1-7 blank), "
            "found '180.' in columns 1-7");
  auto more = lines_of(slurp(kMbdynC81));
  more[0].replace(32, 2, "40");
  EXPECT_EQ(error_of(join(more, more.size())),
            "t.c81:82:1: expected the angle of attack of row 40 of 40 of the CL block in "
            "columns 1-7, found blank");
  auto mach = lines_of(slurp(kMbdynC81));
  mach[0].replace(30, 2, "10");  // CL: 10 Mach numbers, file has 11
  EXPECT_EQ(error_of(join(mach, mach.size())),
            "t.c81:3:15: unexpected text '1.' after the last of the 10 values of the Mach "
            "numbers of the CL block");
  auto zero = lines_of(slurp(kMbdynC81));
  zero[0].replace(30, 2, " 0");
  EXPECT_EQ(error_of(join(zero, zero.size())),
            "t.c81:1:31: expected the number of Mach numbers of the CL block in 1..99, found 0");
  auto extra = lines_of(slurp(kMbdynC81));
  extra.push_back("999.   1.");
  EXPECT_EQ(error_of(join(extra, extra.size())),
            "t.c81:262:1: unexpected text '999.   1.' after the CM block: the header counts 11 "
            "39 11 65 9 47 are complete");
}

TEST(C81Errors, NonMonotonicAlphaAndMach) {
  auto lines = lines_of(slurp(kMbdynC81));
  lines[29].replace(0, 7, "-13.   ");
  EXPECT_EQ(error_of(join(lines, lines.size())),
            "t.c81:30:1: angles of attack of the CL block must increase strictly: -13 after -12");
  auto mach = lines_of(slurp(kMbdynC81));
  mach[1].replace(14, 7, ".10    ");  // .20 -> .10 is fine (0 < .1), .30 -> .10 is not
  mach[1].replace(21, 7, ".10    ");
  EXPECT_EQ(error_of(join(mach, mach.size())),
            "t.c81:2:22: Mach numbers of the CL block must increase strictly: 0.1 after 0.1");
}

TEST(C81Errors, HeaderTabsAndEmpty) {
  EXPECT_EQ(error_of(""), "t.c81:1: empty file: expected a C81 header line");
  EXPECT_EQ(error_of("just a name\n"),
            "t.c81:1:1: expected a C81 header: the airfoil name in columns 1-30 and six 2-digit "
            "counts in columns 31-42 (Mach and angle counts of the CL, CD and CM blocks), or a "
            "name followed by six whitespace-separated counts");
  auto lines = lines_of(slurp(kMbdynC81));
  lines[3][6] = '\t';
  EXPECT_EQ(error_of(join(lines, lines.size())),
            "t.c81:4:7: tab character in a fixed-width C81 file: fields are found by column, so "
            "use spaces");
}

TEST(C81Errors, FreeFormatRecords) {
  EXPECT_EQ(error_of("F 1 2 1 2 1 2\n0.3\n0 1 2\n"),
            "t.c81:3:5: expected 1 values for row 1 of 2 of the CL block, found more: '2'");
  EXPECT_EQ(error_of("F 1 2 1 2 1 2\n0.3\n0 x\n"),
            "t.c81:3:3: expected value 1 of 1 of row 1 of 2 of the CL block as a number, found "
            "'x'");
  EXPECT_EQ(error_of("F 1 2 1 2 1 2\n0.3\n0 1\n"),
            "t.c81:4: unexpected end of file: expected row 2 of 2 of the CL block");
  EXPECT_EQ(error_of("F 1 2000 1 2 1 2\n"),
            "t.c81:1:5: expected the number of angles of the CL block in 1..999, found 2000");
}

TEST(C81Write, FieldFormatting) {
  bool exact = false;
  EXPECT_EQ(format_c81_field(0.2, &exact), ".2");
  EXPECT_TRUE(exact);
  EXPECT_EQ(format_c81_field(-180.0), "-180.");
  EXPECT_EQ(format_c81_field(0.0), "0.");
  EXPECT_EQ(format_c81_field(-1.161), "-1.161");
  EXPECT_EQ(format_c81_field(1e-5), ".00001");
  EXPECT_EQ(format_c81_field(1.5e-10), "15E-11");  // shortest of 15E-11 / 1.5E-10
  EXPECT_EQ(format_c81_field(1234567.0), "1234567");
  EXPECT_EQ(format_c81_field(-0.0012345, &exact), "-.00123");
  EXPECT_FALSE(exact);
  EXPECT_EQ(format_c81_field(0.123456789, &exact), ".123457");
  EXPECT_FALSE(exact);
  EXPECT_THROW(format_c81_field(std::nan("")), InputError);
}

TEST(C81Write, RoundTripIsExact) {
  const C81Data d = read_c81_file(kMbdynC81);
  std::ostringstream out;
  EXPECT_EQ(write_c81(d, out), 0u);
  const C81Data back = parse_c81(out.str(), "written.c81");
  EXPECT_EQ(back.name, d.name);
  EXPECT_EQ(back.format, TableFormat::kC81FixedWidth);
  for (auto [a, b] : {std::pair{&d.cl, &back.cl}, {&d.cd, &back.cd}, {&d.cm, &back.cm}}) {
    EXPECT_EQ(a->mach, b->mach);
    EXPECT_EQ(a->alpha_deg, b->alpha_deg);
    EXPECT_EQ(a->values, b->values);
  }
  std::ostringstream again;
  write_c81(back, again);
  EXPECT_EQ(again.str(), out.str());
}

TEST(C81Write, RoundTripOfSevenCharacterValuesAndContinuations) {
  C81Data d;
  d.name = "ROUND TRIP 123456789012345678";  // 29 characters
  // 12 Mach numbers: two continuation layouts (9 + 3).
  d.cl.mach = {0.0, .05, .1, .15, .2, .25, .3, .35, .4, .45, .5, .55};
  d.cl.alpha_deg = {-180.0, -12.345, 0.0, 1.5e-3, 179.999};
  const double samples[] = {-1.2345, 1.5e-10, -1.5E-9, 12345.6, 0.0, -0.00123, 9.8765e12, 1.0};
  for (std::size_t i = 0; i < d.cl.alpha_deg.size() * d.cl.mach.size(); ++i)
    d.cl.values.push_back(samples[i % 8]);
  d.cd = d.cl;
  d.cm = d.cl;
  std::ostringstream out;
  EXPECT_EQ(write_c81(d, out), 0u);
  const C81Data back = parse_c81(out.str(), "w.c81");
  EXPECT_EQ(back.name, d.name);
  EXPECT_EQ(back.cl.mach, d.cl.mach);
  EXPECT_EQ(back.cl.alpha_deg, d.cl.alpha_deg);
  EXPECT_EQ(back.cl.values, d.cl.values);
  EXPECT_EQ(back.cm.values, d.cm.values);
  // Values that need more than 7 characters are counted, and read back rounded.
  d.cl.values[0] = -1.23456;  // 8 characters
  d.cl.mach[3] = 0.05 * 3;    // 0.15000000000000002
  std::ostringstream rounded;
  EXPECT_EQ(write_c81(d, rounded), 2u);
  const C81Data r = parse_c81(rounded.str(), "r.c81");
  EXPECT_EQ(r.cl.values[0], -1.2346);
  EXPECT_EQ(r.cl.mach[3], 0.15);
}

TEST(C81Write, RejectsWhatTheFormatCannotHold) {
  C81Data d = read_c81_file(kMbdynC81);
  d.name = std::string(31, 'N');
  std::ostringstream out;
  EXPECT_THROW(write_c81(d, out), InputError);
  d.name = "X";
  d.cl.alpha_deg.clear();
  d.cl.values.clear();
  for (int i = 0; i < 100; ++i) {
    d.cl.alpha_deg.push_back(-180.0 + 3.0 * i);
    for (std::size_t j = 0; j < d.cl.mach.size(); ++j) d.cl.values.push_back(0.0);
  }
  try {
    write_c81(d, out);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "C81 writer: the fixed-width header holds counts of at most 99; the CL block has "
                 "11 Mach numbers and 100 angles");
  }
}

}  // namespace
}  // namespace rotordyn::airfoil
