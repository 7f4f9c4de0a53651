// Validated reading of YAML case files (docs/case-files.md).
//
// A case file is loaded once (with `extends:` inheritance and `--set` overrides applied) into
// a CaseFile; physics-specific readers then walk it through Section objects, asking for each
// key with its type, SI unit, range and default. Every problem raises rotordyn::InputError
// naming file, line, column, key path and what was expected. Section::finish() rejects keys
// that nobody asked for ("did you mean ...?"). Everything read is recorded, in SI, in the
// "understood" JSON tree that `rotordyn check` prints and results.json stores as `case`.
//
// Parsing knows nothing of physics: the readers that build physics specs live next to this
// file (case_*.cpp) and only use this interface.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rotordyn/core/error.hpp"

namespace rotordyn::io {

/// Allowed interval for a value, in SI. Bounds are inclusive unless marked exclusive.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;

  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() {
    return {0.0, std::numeric_limits<double>::infinity(), false, false};
  }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
};

/// One `--set key.path=value` override from the command line.
struct Override {
  std::string key_path;  ///< dotted path, list elements by index: "rotor.airfoils.0.file"
  std::string value;     ///< YAML scalar text, e.g. "120 kt" or "0.3"
};

class CaseFile;

/// A view of one YAML mapping in a loaded case. Cheap to copy.
class Section {
 public:
  /// Dotted path of this section ("" for the root).
  const std::string& path() const;
  /// True when the key is present with a value. A key written with no value ("mu:" or
  /// "mu: null") counts as absent, so an overlay can remove an inherited value.
  bool has(std::string_view key) const;
  /// Keys present in the file for this section, in file order.
  std::vector<std::string> keys() const;

  /// Nested mapping. Absent and not required -> an empty section (all defaults apply).
  Section section(std::string_view key, bool required = false) const;
  /// A YAML sequence of mappings.
  std::vector<Section> section_list(std::string_view key, bool required = false) const;

  /// A physical quantity converted to `si_unit` ("m", "rad/s", "N", "kg/m", "m^4", "Pa",
  /// "K", "1" for dimensionless). The value may be a bare number (taken as SI) or a string
  /// with a unit ("28 ft"); a unit of the wrong dimension is an error that names the
  /// dimension expected. Without a default the key is required.
  double quantity(std::string_view key, std::string_view si_unit, Range range = {},
                  std::optional<double> default_si = std::nullopt) const;
  std::optional<double> optional_quantity(std::string_view key, std::string_view si_unit,
                                          Range range = {}) const;
  /// A list of quantities, each with or without a unit (a single unit string for the whole
  /// list is also accepted: {values: [..], unit: "deg"} is NOT supported; write "8 deg").
  std::vector<double> quantity_list(std::string_view key, std::string_view si_unit,
                                    Range range = {}, bool required = true) const;

  /// An angle in radians. Written as `key: "8 deg"` (unit required), or as a bare number
  /// under `key_deg:` or `key_rad:`. A bare number under `key` is an error. Two forms in one
  /// file are an error; across layers the most derived wins (--set, then the case file, then
  /// the file it extends). Recorded in understood() under `key`, in radians.
  double angle(std::string_view key, Range range_rad = {},
               std::optional<double> default_rad = std::nullopt) const;
  std::optional<double> optional_angle(std::string_view key, Range range_rad = {}) const;

  /// A dimensionless number (no unit string allowed, except "%" which divides by 100).
  double number(std::string_view key, Range range = {},
                std::optional<double> default_value = std::nullopt) const;
  int integer(std::string_view key, int min, int max,
              std::optional<int> default_value = std::nullopt) const;
  bool boolean(std::string_view key, std::optional<bool> default_value = std::nullopt) const;
  std::string string(std::string_view key,
                     std::optional<std::string> default_value = std::nullopt) const;
  /// One of `allowed`; anything else is an error listing them (with "did you mean").
  std::string choice(std::string_view key, const std::vector<std::string>& allowed,
                     std::optional<std::string> default_value = std::nullopt) const;
  /// A list of strings (a single string is accepted as a one-element list).
  std::vector<std::string> string_list(std::string_view key, bool required = false) const;
  /// A file path, resolved relative to the file that wrote it; must exist.
  std::string path_to_file(std::string_view key, bool required = true) const;

  /// Location of a key (or of the section itself when key is empty), for custom errors.
  SourceLocation location(std::string_view key = {}) const;
  [[noreturn]] void fail(std::string_view key, const std::string& what_expected) const;

  /// Errors on any key of this section that no accessor asked for, suggesting the closest
  /// known key. Call once after reading every key of the section.
  void finish() const;

 private:
  friend class CaseFile;
  Section(std::shared_ptr<CaseFile> file, std::string path);
  std::shared_ptr<CaseFile> file_;
  std::string path_;
};

/// A loaded case file: the merged YAML tree with the provenance of every node.
class CaseFile : public std::enable_shared_from_this<CaseFile> {
 public:
  /// Loads `path`, resolves `extends:` chains (cycles are errors), applies overrides.
  static std::shared_ptr<CaseFile> load(const std::string& path,
                                        const std::vector<Override>& overrides = {});
  /// Same from text (for the embedded demo case, tests and fuzzing); `name` is used in
  /// messages in place of a file name. `base_dir` resolves relative paths.
  static std::shared_ptr<CaseFile> load_string(const std::string& text, const std::string& name,
                                               const std::vector<Override>& overrides = {},
                                               const std::string& base_dir = ".");
  Section root();
  /// Everything read so far, in SI, as nested JSON (the "case as understood").
  const nlohmann::json& understood() const;
  /// Errors on the first key anywhere in the case (in file order) that no accessor read,
  /// as Section::finish() does for one section; covers sections no reader opened and keys
  /// created by `--set`. Call once after the whole case has been read.
  void finish_all() const;

  struct Impl;
  ~CaseFile();
  Impl& impl() { return *impl_; }

 private:
  CaseFile();
  std::unique_ptr<Impl> impl_;
};

/// Parses "a.b.c=value" from the command line (error: InputError with file "--set").
Override parse_override(const std::string& text);

}  // namespace rotordyn::io
