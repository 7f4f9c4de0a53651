// Tests of the results writers (docs/results.md): atomic files, CSV tables with units,
// JSON helpers, the staged results directory, and the plot tool run on a written directory.
#include "rotordyn/io/results.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rotordyn/core/error.hpp"

namespace fs = std::filesystem;
using rotordyn::io::CsvColumn;
using rotordyn::io::CsvTable;
using rotordyn::io::OutputError;
using rotordyn::io::ResultsDirectory;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::vector<std::string> directory_entries(const fs::path& directory) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A fresh scratch directory per test, removed afterwards.
class ResultsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    scratch_ = fs::temp_directory_path() / (std::string("rotordyn_test_results_") +
                                            std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(scratch_, ignored);
  }
  fs::path scratch_;
};

struct SimulatedFailure : std::runtime_error {
  SimulatedFailure() : std::runtime_error("analysis failed midway") {}
};

}  // namespace

// ---- atomic files ------------------------------------------------------------------------

TEST_F(ResultsTest, AtomicWriteLeavesOnlyTheFinalFile) {
  const fs::path target = scratch_ / "table.csv";
  rotordyn::io::write_file_atomic(target, std::string_view("a [-]\n1\n"));
  EXPECT_EQ(read_text(target), "a [-]\n1\n");
  EXPECT_EQ(directory_entries(scratch_), std::vector<std::string>{"table.csv"});
  EXPECT_EQ(rotordyn::io::temporary_path_for(target).filename().string(),
            "table.csv.tmp." + std::to_string(::getpid()));
  // Overwriting replaces the contents, still without leftovers.
  rotordyn::io::write_file_atomic(target, std::string_view("b [-]\n2\n"));
  EXPECT_EQ(read_text(target), "b [-]\n2\n");
  EXPECT_EQ(directory_entries(scratch_), std::vector<std::string>{"table.csv"});
}

TEST_F(ResultsTest, AtomicWriteWhoseWriterThrowsKeepsTheOldFile) {
  const fs::path target = scratch_ / "results.json";
  rotordyn::io::write_file_atomic(target, std::string_view("{\"old\": true}\n"));
  EXPECT_THROW(rotordyn::io::write_file_atomic(target,
                                               [](std::ostream& out) {
                                                 out << "{\"half\": ";
                                                 throw SimulatedFailure();
                                               }),
               SimulatedFailure);
  EXPECT_EQ(read_text(target), "{\"old\": true}\n");
  EXPECT_EQ(directory_entries(scratch_), std::vector<std::string>{"results.json"});
}

TEST_F(ResultsTest, AtomicWriteIntoMissingDirectoryIsAClearError) {
  const fs::path target = scratch_ / "no_such_dir" / "x.csv";
  try {
    rotordyn::io::write_file_atomic(target, std::string_view("x"));
    FAIL() << "no exception";
  } catch (const OutputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("cannot write '" + target.string() + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  }
  EXPECT_TRUE(directory_entries(scratch_).empty());
}

// ---- CSV tables --------------------------------------------------------------------------

TEST(CsvTable, HeaderCarriesUnitsInBrackets) {
  CsvTable table({{"psi", "deg"}, {"Fz", "N"}, {"Mx", "N m"}, {"CT", "-"}});
  table.add_row({0.0, 60000.0, -12.5, 0.0065});
  table.add_row({5.0, 60010.25, 3.0, 0.0066});
  EXPECT_EQ(table.to_csv(),
            "psi [deg],Fz [N],Mx [N m],CT [-]\n"
            "0,60000,-12.5,0.0065\n"
            "5,60010.25,3,0.0066\n");
  EXPECT_EQ(table.row_count(), 2u);
  EXPECT_EQ(table.column_index("Mx"), 2u);
  EXPECT_DOUBLE_EQ(table.at(1, 1), 60010.25);
  EXPECT_THROW(table.at(2, 0), std::out_of_range);
  EXPECT_THROW(table.add_row({1.0, 2.0}), std::invalid_argument);
}

TEST(CsvTable, MalformedColumnsAreRejected) {
  EXPECT_THROW(CsvTable({}), std::invalid_argument);
  EXPECT_THROW(CsvTable({{"Fz", ""}}), std::invalid_argument);
  EXPECT_THROW(CsvTable({{"F,z", "N"}}), std::invalid_argument);
  EXPECT_THROW(CsvTable({{"Fz", "[N]"}}), std::invalid_argument);
  EXPECT_THROW(CsvTable({{"", "N"}}), std::invalid_argument);
}

// Every double, including subnormals, extremes and -0, reads back bit for bit.
TEST(CsvTable, NumbersRoundTripExactly) {
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      -2.0 / 7.0,
                                      std::numbers::pi,
                                      6.02214076e23,
                                      1e-300,
                                      std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::lowest(),
                                      std::numeric_limits<double>::epsilon(),
                                      -0.0,
                                      123456789012345678.0};
  CsvTable table({{"x", "-"}});
  for (double v : values) table.add_row({v});
  const CsvTable back = CsvTable::from_csv(table.to_csv(), "roundtrip.csv");
  ASSERT_EQ(back.row_count(), values.size());
  ASSERT_EQ(back.columns().size(), 1u);
  EXPECT_EQ(back.columns()[0].name, "x");
  EXPECT_EQ(back.columns()[0].unit, "-");
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double got = back.at(i, 0);
    EXPECT_EQ(std::memcmp(&got, &values[i], sizeof(double)), 0)
        << "row " << i << ": wrote " << values[i] << " read " << got;
  }
}

TEST(CsvTable, NonFiniteValuesAreWrittenAsNanAndInf) {
  CsvTable table({{"a", "-"}, {"b", "-"}, {"c", "-"}});
  table.add_row({std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                 -std::numeric_limits<double>::infinity()});
  table.add_row({-std::numeric_limits<double>::quiet_NaN(), 1.0, 2.0});
  EXPECT_EQ(table.to_csv(), "a [-],b [-],c [-]\nnan,inf,-inf\nnan,1,2\n");
  const CsvTable back = CsvTable::from_csv(table.to_csv(), "nonfinite.csv");
  EXPECT_TRUE(std::isnan(back.at(0, 0)));
  EXPECT_EQ(back.at(0, 1), std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.at(0, 2), -std::numeric_limits<double>::infinity());
}

TEST(CsvTable, ReaderAcceptsHandWrittenVariants) {
  const CsvTable table =
      CsvTable::from_csv("r/R [-] , dT/dr [N/m]\r\n0.5, +1.5e3\r\n1,  -2\r\n\r\n", "hand.csv");
  EXPECT_EQ(table.columns()[0].name, "r/R");
  EXPECT_EQ(table.columns()[1].unit, "N/m");
  EXPECT_EQ(table.row_count(), 2u);
  EXPECT_DOUBLE_EQ(table.at(0, 1), 1500.0);
  EXPECT_DOUBLE_EQ(table.at(1, 1), -2.0);
}

TEST(CsvTable, ReaderErrorsSayWhereAndWhatWasExpected) {
  auto message_of = [](const std::string& text) -> std::string {
    try {
      CsvTable::from_csv(text, "bad.csv");
    } catch (const rotordyn::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(message_of("psi [deg],Fz [N]\n0,1\n5,x1\n"),
            "bad.csv:3:3: expected a number in column \"Fz [N]\", got \"x1\"");
  EXPECT_EQ(message_of("psi [deg],Fz\n"),
            "bad.csv:1:11: expected a header cell of the form \"name [unit]\", got \"Fz\"");
  EXPECT_EQ(message_of("psi [deg],Fz [N]\n0,1,2\n"),
            "bad.csv:2:1: expected 2 comma-separated values (one per header column), got 3");
  EXPECT_NE(message_of("").find("bad.csv"), std::string::npos);
  EXPECT_NE(message_of("").find("empty"), std::string::npos);
}

// ---- JSON helpers ------------------------------------------------------------------------

TEST(JsonHelpers, NonFiniteNumbersBecomeNull) {
  EXPECT_TRUE(rotordyn::io::json_number(std::numeric_limits<double>::quiet_NaN()).is_null());
  EXPECT_TRUE(rotordyn::io::json_number(std::numeric_limits<double>::infinity()).is_null());
  EXPECT_TRUE(rotordyn::io::json_number(-std::numeric_limits<double>::infinity()).is_null());
  EXPECT_EQ(rotordyn::io::json_number(2.5).get<double>(), 2.5);
  EXPECT_TRUE(std::isnan(rotordyn::io::number_from_json(nullptr)));
  EXPECT_EQ(rotordyn::io::number_from_json(3.25), 3.25);
  EXPECT_THROW(rotordyn::io::number_from_json("3"), std::invalid_argument);
}

TEST(JsonHelpers, MatricesAreRowMajorNestedLists) {
  Eigen::MatrixXd a(2, 3);
  a << 1, 2, 3, 4, std::numeric_limits<double>::quiet_NaN(), 6;
  const nlohmann::json j = rotordyn::io::matrix_to_json(a);
  EXPECT_EQ(j.dump(), "[[1.0,2.0,3.0],[4.0,null,6.0]]");
  const Eigen::MatrixXd back = rotordyn::io::matrix_from_json(j);
  ASSERT_EQ(back.rows(), 2);
  ASSERT_EQ(back.cols(), 3);
  EXPECT_EQ(back(1, 2), 6.0);
  EXPECT_EQ(back(0, 1), 2.0);
  EXPECT_TRUE(std::isnan(back(1, 1)));
  Eigen::VectorXd v(3);
  v << 0.5, -std::numeric_limits<double>::infinity(), 7;
  EXPECT_EQ(rotordyn::io::vector_to_json(v).dump(), "[0.5,null,7.0]");
  EXPECT_EQ(rotordyn::io::matrix_to_json(Eigen::MatrixXd(0, 4)).dump(), "[]");
  EXPECT_THROW(rotordyn::io::matrix_from_json(nlohmann::json::parse("[[1,2],[3]]")),
               std::invalid_argument);
  EXPECT_THROW(rotordyn::io::matrix_from_json(nlohmann::json::parse("{\"a\":1}")),
               std::invalid_argument);
}

// ---- results directory -------------------------------------------------------------------

TEST_F(ResultsTest, DirectoryIsCreatedAndCommitPublishesEverything) {
  const fs::path out = scratch_ / "nested" / "rotordyn-out";
  {
    ResultsDirectory results(out);
    EXPECT_TRUE(fs::is_directory(out));
    CsvTable history({{"psi", "deg"}, {"Fz", "N"}});
    history.add_row({0.0, 1.0});
    results.add_table("hub_loads.csv", history);
    results.add_file("notes.txt", "text");
    results.json()["trim"]["converged"] = true;
    results.json()["trim"]["residual_norm"] = rotordyn::io::json_number(std::nan(""));
    results.json()["raw_nan"] = std::numeric_limits<double>::quiet_NaN();  // not via json_number
    // Nothing is visible before commit.
    EXPECT_FALSE(fs::exists(out / "hub_loads.csv"));
    EXPECT_FALSE(fs::exists(out / "results.json"));
    results.commit();
    EXPECT_TRUE(results.committed());
    EXPECT_THROW(results.commit(), std::logic_error);
    EXPECT_THROW(results.add_file("late.txt", "x"), std::logic_error);
  }
  EXPECT_EQ(directory_entries(out),
            (std::vector<std::string>{"hub_loads.csv", "notes.txt", "results.json"}));
  EXPECT_EQ(read_text(out / "hub_loads.csv"), "psi [deg],Fz [N]\n0,1\n");
  const std::string text = read_text(out / "results.json");
  const nlohmann::json j = nlohmann::json::parse(text);  // throws if invalid JSON
  EXPECT_EQ(j.at("rotordyn_version").get<std::string>(), ROTORDYN_VERSION);
  EXPECT_EQ(j.at("trim").at("converged").get<bool>(), true);
  EXPECT_TRUE(j.at("trim").at("residual_norm").is_null());
  EXPECT_TRUE(j.at("raw_nan").is_null());
  EXPECT_EQ(j.at("files"), nlohmann::json({"hub_loads.csv", "notes.txt"}));
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_NE(text.find("\n  \"rotordyn_version\": \"" ROTORDYN_VERSION "\""), std::string::npos)
      << "pretty-printed with two-space indent";
}

TEST_F(ResultsTest, ExceptionMidwayLeavesNothingBehind) {
  const fs::path out = scratch_ / "out";
  try {
    ResultsDirectory results(out);
    CsvTable table({{"iteration", "-"}, {"residual", "-"}});
    table.add_row({1.0, 0.5});
    results.add_table("convergence.csv", table);
    results.json()["trim"]["converged"] = false;
    throw SimulatedFailure();
  } catch (const SimulatedFailure&) {
  }
  ASSERT_TRUE(fs::is_directory(out));
  EXPECT_TRUE(directory_entries(out).empty()) << "staging directory and files must be removed";
}

TEST_F(ResultsTest, NewCommitReplacesEarlierResults) {
  const fs::path out = scratch_ / "out";
  {
    ResultsDirectory first(out);
    first.json()["run"] = 1;
    CsvTable t({{"mu", "-"}});
    t.add_row({0.1});
    first.add_table("sweep.csv", t);
    first.commit();
  }
  {
    ResultsDirectory second(out);
    second.json()["run"] = 2;
    CsvTable t({{"mu", "-"}});
    t.add_row({0.2});
    second.add_table("sweep.csv", t);
    second.add_table("sweep.csv", t);  // staging the same name twice keeps one entry
    EXPECT_EQ(second.staged_files(), std::vector<std::string>{"sweep.csv"});
    // The earlier, complete set stays visible until this one is committed.
    EXPECT_EQ(nlohmann::json::parse(read_text(out / "results.json")).at("run"), 1);
    second.commit();
  }
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "results.json")).at("run"), 2);
  EXPECT_EQ(read_text(out / "sweep.csv"), "mu [-]\n0.2\n");
  EXPECT_EQ(directory_entries(out), (std::vector<std::string>{"results.json", "sweep.csv"}));
}

TEST_F(ResultsTest, BadFileNamesAreRejected) {
  ResultsDirectory results(scratch_ / "out");
  CsvTable t({{"x", "-"}});
  EXPECT_THROW(results.add_table("hub_loads.txt", t), std::invalid_argument);
  EXPECT_THROW(results.add_table("../escape.csv", t), std::invalid_argument);
  EXPECT_THROW(results.add_file("results.json", "{}"), std::invalid_argument);
  EXPECT_THROW(results.add_file(".hidden", "x"), std::invalid_argument);
  EXPECT_THROW(results.add_file("", "x"), std::invalid_argument);
}

TEST_F(ResultsTest, UnusableDirectoryIsAClearError) {
  // A file where the directory should be.
  const fs::path file = scratch_ / "occupied";
  std::ofstream(file) << "x";
  try {
    ResultsDirectory results(file);
    FAIL() << "no exception";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create results directory '" + file.string()),
              std::string::npos)
        << e.what();
  }
  // A path below a regular file.
  EXPECT_THROW(ResultsDirectory(file / "sub"), OutputError);
  // /proc refuses new directories even to root.
  EXPECT_THROW(ResultsDirectory("/proc/rotordyn-results-test"), OutputError);
  EXPECT_THROW(ResultsDirectory(""), OutputError);
}

TEST_F(ResultsTest, ReadOnlyDirectoryIsAClearError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  const fs::path locked = scratch_ / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  try {
    ResultsDirectory results(locked);
    FAIL() << "no exception";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ResultsDirectory(locked / "sub"), OutputError);
  fs::permissions(locked, fs::perms::owner_all);
}

// ---- plot tool (tools/rotordyn_plot.py) ---------------------------------------------------

namespace {
bool python_has_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0;
}

int run_plot_tool(const fs::path& dir, const fs::path& log) {
  const std::string command = std::string("/usr/bin/python3 '") + ROTORDYN_SOURCE_DIR +
                              "/tools/rotordyn_plot.py' '" + dir.string() + "' >'" + log.string() +
                              "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

// Writes one table of every kind the tool recognises and checks a non-empty PNG for each.
TEST_F(ResultsTest, PlotToolRendersEveryKindOfTable) {
  if (!python_has_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib";
  const fs::path out = scratch_ / "out";
  {
    ResultsDirectory results(out);
    CsvTable azimuth({{"psi", "deg"}, {"Fx", "N"}, {"Fz", "N"}, {"My", "N m"}});
    for (int i = 0; i <= 72; ++i) {
      const double psi = 5.0 * i, r = psi * std::numbers::pi / 180.0;
      azimuth.add_row({psi, 100 * std::cos(4 * r), 6e4 + 500 * std::cos(4 * r), std::sin(4 * r)});
    }
    results.add_table("hub_loads.csv", azimuth);
    CsvTable span({{"r/R", "-"}, {"dT/dr", "N/m"}});
    for (int i = 0; i <= 10; ++i) span.add_row({0.1 * i, 1000.0 * 0.01 * i * i});
    results.add_table("spanwise.csv", span);
    CsvTable map({{"r/R", "-"}, {"psi", "deg"}, {"dL/dr", "N/m"}});
    for (int i = 0; i <= 8; ++i) {
      for (int j = 0; j < 24; ++j) {
        const double x = 0.2 + 0.1 * i, psi = 15.0 * j;
        map.add_row(
            {x, psi, 3000 * x * x * (1 + 0.3 * x * std::sin(psi * std::numbers::pi / 180))});
      }
    }
    results.add_table("airload_map.csv", map);
    CsvTable sweep({{"mu", "-"}, {"theta0", "deg"}, {"power", "W"}});
    for (int i = 0; i < 6; ++i) sweep.add_row({0.05 * i, 8.0 + i, 1e6 - 1e5 * i});
    results.add_table("sweep.csv", sweep);
    CsvTable convergence({{"iteration", "-"}, {"residual_norm", "-"}});
    for (int i = 0; i < 8; ++i) convergence.add_row({double(i), std::pow(10.0, -i)});
    results.add_table("convergence.csv", convergence);
    CsvTable airfoil({{"alpha", "deg"}, {"Mach", "-"}, {"cl", "-"}, {"cd", "-"}});
    for (double mach : {0.3, 0.6}) {
      for (int a = -180; a <= 180; a += 10) {
        airfoil.add_row(
            {double(a), mach, std::sin(2 * a * std::numbers::pi / 180), 0.01 + mach * 0.01});
      }
    }
    results.add_table("airfoil.csv", airfoil);
    results.commit();
  }
  const int status = run_plot_tool(out, scratch_ / "plot.log");
  ASSERT_EQ(status, 0) << read_text(scratch_ / "plot.log");
  for (const char* png : {"hub_loads.png", "spanwise.png", "airload_map_dL_dr.png", "sweep.png",
                          "convergence.png", "airfoil.png"}) {
    const fs::path path = out / "plots" / png;
    ASSERT_TRUE(fs::exists(path)) << path << "\n" << read_text(scratch_ / "plot.log");
    EXPECT_GT(fs::file_size(path), 1000u) << path;
    EXPECT_EQ(read_text(path).substr(1, 3), "PNG") << path;
  }
  const std::string log = read_text(scratch_ / "plot.log");
  EXPECT_NE(log.find("(disk map)"), std::string::npos) << log;
  EXPECT_NE(log.find("(azimuth)"), std::string::npos) << log;
}

TEST_F(ResultsTest, PlotToolFailsOnADirectoryWithoutResults) {
  if (!python_has_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib";
  const fs::path empty = scratch_ / "empty";
  fs::create_directories(empty);
  EXPECT_EQ(run_plot_tool(empty, scratch_ / "plot.log"), 2);
  EXPECT_NE(read_text(scratch_ / "plot.log").find("no results to plot"), std::string::npos);
  EXPECT_EQ(run_plot_tool(scratch_ / "missing", scratch_ / "plot.log"), 2);
  EXPECT_NE(read_text(scratch_ / "plot.log").find("is not a directory"), std::string::npos);
}
