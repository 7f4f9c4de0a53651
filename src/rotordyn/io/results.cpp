// Results writers: atomic files, CSV tables, JSON helpers, staged results directory
// (docs/results.md).
#include "rotordyn/io/results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "rotordyn/core/error.hpp"

#ifndef ROTORDYN_VERSION
#error "ROTORDYN_VERSION must be defined by the build (CMakeLists.txt)"
#endif

namespace rotordyn::io {
namespace fs = std::filesystem;

namespace {

std::string errno_message(int error) {
  return std::error_code(error, std::generic_category()).message();
}

// Closes a POSIX file descriptor on scope exit unless released.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  // Closes now and reports the error (close can report delayed write errors).
  int close_checked() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }

 private:
  int fd_;
};

// fsync of a directory makes a rename in it durable; failure to open it is not fatal
// (some file systems refuse O_RDONLY on directories), failure to sync is ignored the same way.
void sync_directory(const fs::path& directory) {
  const int fd = ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

void rename_or_throw(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) {
    throw OutputError(
        fmt::format("cannot rename '{}' to '{}': {}", from.string(), to.string(), ec.message()));
  }
}

bool valid_header_text(std::string_view text) {
  if (text.empty()) return false;
  if (text.front() == ' ' || text.back() == ' ') return false;
  return text.find_first_of(",\"[]\r\n") == std::string_view::npos;
}

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";  // not "-nan"
  return fmt::format("{}", value);      // shortest representation that round-trips
}

// Splits text into lines, dropping a trailing '\r' from each.
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

// Splits one CSV line on commas, returning each cell with the 1-based column where it starts.
std::vector<std::pair<std::string_view, int>> split_cells(std::string_view line) {
  std::vector<std::pair<std::string_view, int>> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    cells.emplace_back(line.substr(start, end - start), static_cast<int>(start) + 1);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

// ---- atomic files ------------------------------------------------------------------------

fs::path temporary_path_for(const fs::path& path) {
  fs::path temp = path;
  temp += fmt::format(".tmp.{}", static_cast<long>(::getpid()));
  return temp;
}

void write_file_atomic(const fs::path& path, std::string_view contents) {
  const fs::path temp = temporary_path_for(path);
  const int raw_fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (raw_fd < 0) {
    const int error = errno;
    throw OutputError(fmt::format("cannot write '{}': {} (creating temporary file '{}')",
                                  path.string(), errno_message(error), temp.string()));
  }
  FileDescriptor fd(raw_fd);
  auto fail = [&](const char* step, int error) {
    fd.close_checked();
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw OutputError(fmt::format("cannot write '{}': {} ({} temporary file '{}')", path.string(),
                                  errno_message(error), step, temp.string()));
  };
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd.get(), contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("writing", errno);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd.get()) != 0) fail("syncing", errno);
  if (fd.close_checked() != 0) {
    const int error = errno;
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw OutputError(fmt::format("cannot write '{}': {} (closing temporary file '{}')",
                                  path.string(), errno_message(error), temp.string()));
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw OutputError(fmt::format("cannot write '{}': {} (renaming temporary file '{}')",
                                  path.string(), errno_message(error), temp.string()));
  }
  sync_directory(path.parent_path());
}

void write_file_atomic(const fs::path& path, const std::function<void(std::ostream&)>& writer) {
  std::ostringstream buffer;
  writer(buffer);  // an exception here leaves nothing on disk
  write_file_atomic(path, buffer.view());
}

// ---- CSV tables --------------------------------------------------------------------------

CsvTable::CsvTable(std::vector<CsvColumn> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("CsvTable: at least one column is needed");
  for (const CsvColumn& column : columns_) {
    if (!valid_header_text(column.name) || !valid_header_text(column.unit)) {
      throw std::invalid_argument(fmt::format(
          "CsvTable: column '{}' with unit '{}': name and unit must be non-empty, without "
          "surrounding blanks, commas, quotes, brackets or line breaks (use unit \"-\" for "
          "dimensionless columns)",
          column.name, column.unit));
    }
  }
}

void CsvTable::add_row(std::span<const double> values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument(
        fmt::format("CsvTable::add_row: {} values for {} columns", values.size(), columns_.size()));
  }
  values_.insert(values_.end(), values.begin(), values.end());
}

void CsvTable::add_row(std::initializer_list<double> values) {
  add_row(std::span<const double>(values.begin(), values.size()));
}

double CsvTable::at(std::size_t row, std::size_t column) const {
  if (row >= row_count() || column >= column_count()) {
    throw std::out_of_range(fmt::format("CsvTable::at({}, {}) in a {}x{} table", row, column,
                                        row_count(), column_count()));
  }
  return values_[row * column_count() + column];
}

std::size_t CsvTable::column_index(std::string_view name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i].name == name) return i;
  }
  throw std::out_of_range(fmt::format("CsvTable: no column named '{}'", name));
}

std::string CsvTable::header_cell(const CsvColumn& column) {
  return fmt::format("{} [{}]", column.name, column.unit);
}

void CsvTable::write_csv(std::ostream& out) const {
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    out << (c ? "," : "") << header_cell(columns_[c]);
  }
  out << '\n';
  for (std::size_t r = 0; r < row_count(); ++r) {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      out << (c ? "," : "") << format_number(values_[r * columns_.size() + c]);
    }
    out << '\n';
  }
}

std::string CsvTable::to_csv() const {
  std::ostringstream out;
  write_csv(out);
  return std::move(out).str();
}

CsvTable CsvTable::from_csv(std::string_view text, const std::string& source_name) {
  std::vector<std::string_view> lines = split_lines(text);
  while (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();
  if (lines.empty()) {
    throw InputError({source_name, 0, 0, ""},
                     "expected a CSV table: a header row of \"name [unit]\" cells, then rows "
                     "of numbers (the file is empty)");
  }
  std::vector<CsvColumn> columns;
  for (const auto& [cell_raw, column_no] : split_cells(lines[0])) {
    const std::string_view cell = trim(cell_raw);
    const std::size_t open = cell.rfind('[');
    if (cell.empty() || cell.back() != ']' || open == std::string_view::npos || open == 0) {
      throw InputError(
          {source_name, 1, column_no, ""},
          fmt::format("expected a header cell of the form \"name [unit]\", got \"{}\"", cell));
    }
    CsvColumn column{std::string(trim(cell.substr(0, open))),
                     std::string(trim(cell.substr(open + 1, cell.size() - open - 2)))};
    if (!valid_header_text(column.name) || !valid_header_text(column.unit)) {
      throw InputError(
          {source_name, 1, column_no, ""},
          fmt::format("expected a non-empty name and unit in \"name [unit]\", got \"{}\"", cell));
    }
    columns.push_back(std::move(column));
  }
  CsvTable table(std::move(columns));
  std::vector<double> row(table.column_count());
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const int line_no = static_cast<int>(l) + 1;
    const auto cells = split_cells(lines[l]);
    if (cells.size() != table.column_count()) {
      throw InputError(
          {source_name, line_no, 1, ""},
          fmt::format("expected {} comma-separated values (one per header column), got {}",
                      table.column_count(), cells.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string_view cell = trim(cells[c].first);
      double value = 0.0;
      const char* begin = cell.data();
      const char* end = cell.data() + cell.size();
      if (!cell.empty() && *begin == '+') ++begin;  // from_chars rejects a leading '+'
      const auto [ptr, ec] = std::from_chars(begin, end, value);
      if (cell.empty() || ec != std::errc() || ptr != end) {
        throw InputError({source_name, line_no, cells[c].second, ""},
                         fmt::format("expected a number in column \"{}\", got \"{}\"",
                                     header_cell(table.columns_[c]), cell));
      }
      row[c] = value;
    }
    table.add_row(row);
  }
  return table;
}

// ---- JSON helpers ------------------------------------------------------------------------

nlohmann::json json_number(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

double number_from_json(const nlohmann::json& value) {
  if (value.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!value.is_number()) {
    throw std::invalid_argument(
        fmt::format("number_from_json: expected a number or null, got {}", value.dump()));
  }
  return value.get<double>();
}

nlohmann::json matrix_to_json(const Eigen::Ref<const Eigen::MatrixXd>& matrix) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) row.push_back(json_number(matrix(i, j)));
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json vector_to_json(const Eigen::Ref<const Eigen::VectorXd>& vector) {
  nlohmann::json list = nlohmann::json::array();
  for (Eigen::Index i = 0; i < vector.size(); ++i) list.push_back(json_number(vector(i)));
  return list;
}

Eigen::MatrixXd matrix_from_json(const nlohmann::json& rows) {
  if (!rows.is_array()) {
    throw std::invalid_argument("matrix_from_json: expected a list of rows");
  }
  if (rows.empty()) return Eigen::MatrixXd(0, 0);
  std::size_t cols = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].is_array() || (i > 0 && rows[i].size() != cols)) {
      throw std::invalid_argument(
          fmt::format("matrix_from_json: row {} is not a list of the same length as row 0", i));
    }
    cols = rows[i].size();
  }
  Eigen::MatrixXd matrix(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < cols; ++j) {
      matrix(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          number_from_json(rows[i][j]);
    }
  }
  return matrix;
}

// ---- the results directory ---------------------------------------------------------------

ResultsDirectory::ResultsDirectory(fs::path directory)
    : directory_(std::move(directory)), json_({{"rotordyn_version", ROTORDYN_VERSION}}) {
  if (directory_.empty()) throw OutputError("results directory: an empty path was given");
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec || !fs::is_directory(directory_)) {
    throw OutputError(fmt::format(
        "cannot create results directory '{}': {}", directory_.string(),
        ec ? ec.message() : std::string("a file of that name exists and is not a directory")));
  }
  staging_ = directory_ / fmt::format(".staging.{}", static_cast<long>(::getpid()));
  fs::remove_all(staging_, ec);  // left over by a crashed process with the same pid
  if (!fs::create_directory(staging_, ec) || ec) {
    throw OutputError(fmt::format("cannot write in results directory '{}': {}", directory_.string(),
                                  ec ? ec.message() : std::string("staging directory exists")));
  }
}

ResultsDirectory::~ResultsDirectory() {
  if (!committed_) discard_staging();
}

void ResultsDirectory::discard_staging() noexcept {
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void ResultsDirectory::stage_name_check(const std::string& file_name) const {
  if (committed_) {
    throw std::logic_error(fmt::format("ResultsDirectory: '{}' added after commit()", file_name));
  }
  const bool plain = !file_name.empty() && file_name.find('/') == std::string::npos &&
                     file_name != "." && file_name != ".." && file_name.front() != '.' &&
                     file_name != kResultsFileName;
  if (!plain) {
    throw std::invalid_argument(
        fmt::format("ResultsDirectory: '{}' must be a plain file name (no '/', not hidden, not {})",
                    file_name, kResultsFileName));
  }
}

void ResultsDirectory::add_table(const std::string& file_name, const CsvTable& table) {
  if (!file_name.ends_with(".csv")) {
    throw std::invalid_argument(
        fmt::format("ResultsDirectory::add_table: '{}' must end in .csv", file_name));
  }
  add_file(file_name, table.to_csv());
}

void ResultsDirectory::add_file(const std::string& file_name, std::string_view contents) {
  stage_name_check(file_name);
  write_file_atomic(staging_ / file_name, contents);
  if (std::find(staged_.begin(), staged_.end(), file_name) == staged_.end()) {
    staged_.push_back(file_name);
  }
}

void ResultsDirectory::commit() {
  if (committed_) throw std::logic_error("ResultsDirectory::commit() called twice");
  json_["files"] = staged_;
  // dump(indent 2); non-finite numbers that escaped json_number are written as null by
  // nlohmann::json, so the file is always valid JSON.
  write_file_atomic(staging_ / kResultsFileName, json_.dump(2) + "\n");
  // From here on the directory shows no results.json until the new set is complete.
  std::error_code ec;
  fs::remove(directory_ / kResultsFileName, ec);
  if (ec) {
    throw OutputError(fmt::format("cannot replace '{}': {}",
                                  (directory_ / kResultsFileName).string(), ec.message()));
  }
  for (const std::string& name : staged_) rename_or_throw(staging_ / name, directory_ / name);
  rename_or_throw(staging_ / kResultsFileName, directory_ / kResultsFileName);
  sync_directory(directory_);
  committed_ = true;
  discard_staging();
}

}  // namespace rotordyn::io
