// Results writers (docs/results.md): atomic file writing, CSV tables with units in the
// header, JSON helpers for Eigen matrices and non-finite numbers, and the ResultsDirectory
// that stages every file of an analysis and publishes them together on commit().
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace rotordyn::io {

/// A file or directory of the results could not be written (permissions, disk full, a file
/// where a directory is expected...). The message names the path and the system's reason.
/// Not an InputError: the command line maps it to exit status 3 unless it checked the
/// output directory before running (ResultsDirectory's constructor does exactly that).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- atomic files ------------------------------------------------------------------------

/// Writes `contents` to `path` so that `path` is either absent/unchanged or complete: the
/// bytes go to "<path>.tmp.<pid>" in the same directory, are fsync'ed, then renamed over
/// `path` (rename is atomic on POSIX file systems), and the directory is fsync'ed. On any
/// failure the temporary file is removed and OutputError is thrown. The directory must exist.
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

/// Same, with the contents produced by `writer` into a stream. If `writer` throws, nothing is
/// written, no temporary file remains and the exception propagates unchanged.
void write_file_atomic(const std::filesystem::path& path,
                       const std::function<void(std::ostream&)>& writer);

/// The name of the temporary file write_file_atomic uses for `path` in this process.
std::filesystem::path temporary_path_for(const std::filesystem::path& path);

// ---- CSV tables --------------------------------------------------------------------------

/// One column of a CSV table: header cell "name [unit]". Dimensionless: unit "-".
struct CsvColumn {
  std::string name;  ///< e.g. "psi", "Fz", "r/R"; no commas, quotes, brackets or line breaks
  std::string unit;  ///< e.g. "deg", "N", "N m", "-"; same character restrictions
};

/// A table of doubles with named, unit-carrying columns (docs/results.md, "CSV tables").
/// Numbers are written in the shortest form that reads back to the same double; NaN and
/// infinities are written as "nan", "inf", "-inf" (read by numpy, pandas, Excel as text).
class CsvTable {
 public:
  /// Throws std::invalid_argument for an empty column list or a malformed name/unit.
  explicit CsvTable(std::vector<CsvColumn> columns);
  /// CsvTable({{"psi", "deg"}, {"Fz", "N"}}); also unambiguous for a single column.
  CsvTable(std::initializer_list<CsvColumn> columns) : CsvTable(std::vector<CsvColumn>(columns)) {}

  /// Appends one row; throws std::invalid_argument if its length differs from columns().
  void add_row(std::span<const double> values);
  void add_row(std::initializer_list<double> values);

  const std::vector<CsvColumn>& columns() const { return columns_; }
  std::size_t column_count() const { return columns_.size(); }
  std::size_t row_count() const {
    return column_count() == 0 ? 0 : values_.size() / column_count();
  }
  /// Value at (row, column), bounds-checked (std::out_of_range).
  double at(std::size_t row, std::size_t column) const;
  /// Index of the column called `name` (without unit); std::out_of_range if absent.
  std::size_t column_index(std::string_view name) const;

  /// The header cell of a column, "name [unit]".
  static std::string header_cell(const CsvColumn& column);
  /// The whole table as CSV text: header row, then one line per row, '\n' line ends.
  std::string to_csv() const;
  void write_csv(std::ostream& out) const;

  /// Parses CSV text written by to_csv (or by hand in the same form: "name [unit]" header
  /// cells, numeric cells, optional blank trailing lines, '\r\n' accepted). Errors throw
  /// InputError with `source_name` as file, the line and column, and what was expected.
  static CsvTable from_csv(std::string_view text, const std::string& source_name);

 private:
  std::vector<CsvColumn> columns_;
  std::vector<double> values_;  // row-major
};

// ---- JSON helpers ------------------------------------------------------------------------

/// A number for JSON: finite values unchanged, NaN and +-inf as null (JSON has no
/// non-finite numbers; docs/results.md). nlohmann::json would also dump them as null; this
/// makes the choice explicit at the call site and in the in-memory tree.
nlohmann::json json_number(double value);
/// The inverse when reading results back: null -> NaN, numbers -> their value.
double number_from_json(const nlohmann::json& value);

/// An Eigen matrix as a row-major nested list [[a00, a01, ...], [a10, ...], ...]; a 0xN
/// matrix gives [], an Mx0 matrix gives M empty lists. Non-finite entries are null.
nlohmann::json matrix_to_json(const Eigen::Ref<const Eigen::MatrixXd>& matrix);
/// A vector as a flat list [v0, v1, ...]. Non-finite entries are null.
nlohmann::json vector_to_json(const Eigen::Ref<const Eigen::VectorXd>& vector);
/// Reads a row-major nested list back (null -> NaN). Throws std::invalid_argument for a
/// ragged or non-numeric list.
Eigen::MatrixXd matrix_from_json(const nlohmann::json& rows);

// ---- the results directory ---------------------------------------------------------------

/// One analysis' output directory. Files are staged in a hidden subdirectory
/// "<dir>/.staging.<pid>" and moved into <dir> by commit(); results.json is moved last, so a
/// directory whose results.json is present holds a complete set. If the object is destroyed
/// without commit() (an exception during the analysis) the staging directory is removed and
/// <dir> is left as it was.
class ResultsDirectory {
 public:
  static constexpr const char* kResultsFileName = "results.json";

  /// Creates `directory` (and parents) if needed and the staging directory inside it.
  /// Throws OutputError naming the path if it cannot (not a directory, no permission...).
  explicit ResultsDirectory(std::filesystem::path directory);
  ~ResultsDirectory();
  ResultsDirectory(const ResultsDirectory&) = delete;
  ResultsDirectory& operator=(const ResultsDirectory&) = delete;

  const std::filesystem::path& directory() const { return directory_; }

  /// The results.json object. Starts as {"rotordyn_version": ROTORDYN_VERSION}; analyses
  /// add their sections ("case", "trim", "hub_loads", ...).
  nlohmann::json& json() { return json_; }
  const nlohmann::json& json() const { return json_; }

  /// Stages `<file_name>` (a plain file name ending in ".csv", no directories) holding the
  /// table. Staging the same name twice replaces the first version.
  void add_table(const std::string& file_name, const CsvTable& table);
  /// Stages any other file (e.g. "linear_model.mat"); `file_name` is a plain file name.
  void add_file(const std::string& file_name, std::string_view contents);

  /// Files staged so far, in order of first staging (results.json not included).
  const std::vector<std::string>& staged_files() const { return staged_; }

  /// Publishes: writes results.json (pretty, 2-space indent, with a "files" list of the
  /// staged files) into staging, removes any earlier <dir>/results.json, renames every staged
  /// file into <dir>, results.json last, and removes the staging directory. Throws
  /// OutputError on failure, or std::logic_error if called twice.
  void commit();
  bool committed() const { return committed_; }

 private:
  void stage_name_check(const std::string& file_name) const;
  void discard_staging() noexcept;

  std::filesystem::path directory_;
  std::filesystem::path staging_;
  nlohmann::json json_;
  std::vector<std::string> staged_;
  bool committed_ = false;
};

}  // namespace rotordyn::io
