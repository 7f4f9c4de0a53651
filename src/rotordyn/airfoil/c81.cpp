// C81 reader and writer (docs/theory/airfoil.md, "C81 format").
#include "rotordyn/airfoil/c81.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "rotordyn/core/error.hpp"

namespace rotordyn::airfoil {

const char* to_string(TableFormat format) {
  switch (format) {
    case TableFormat::kC81FixedWidth:
      return "C81 fixed-width";
    case TableFormat::kC81FreeFormat:
      return "C81 free-format";
    case TableFormat::kPolar:
      return "single-Mach polar";
  }
  return "unknown";
}

namespace {

constexpr int kFieldWidth = 7;
constexpr int kFieldsPerLine = 9;
constexpr int kLastDataColumn = kFieldWidth * (kFieldsPerLine + 1);  // 70

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r';
}

bool is_blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), is_space);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Printable excerpt of user text for messages (at most 20 characters, control bytes as '?').
std::string excerpt(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 20)) out += (static_cast<unsigned char>(c) < 32 || c == 127) ? '?' : c;
  if (s.size() > 20) out += "...";
  return out;
}

enum class NumberStatus { kOk, kBlank, kBad, kNonFinite };

// Parses a whole field as a number: optional sign, Fortran 'D' exponents accepted.
NumberStatus parse_number(std::string_view field, double& out) {
  std::string_view s = trim(field);
  if (s.empty()) return NumberStatus::kBlank;
  if (s.size() > 40) return NumberStatus::kBad;
  char buf[48] = {};
  std::size_t n = 0;
  for (char c : s) buf[n++] = (c == 'D' || c == 'd') ? 'E' : c;
  const char* begin = buf;
  const char* end = buf + n;
  if (*begin == '+') {
    ++begin;
    if (begin == end || *begin == '-' || *begin == '+') return NumberStatus::kBad;
  }
  double v = 0.0;
  const auto res = std::from_chars(begin, end, v, std::chars_format::general);
  if (res.ec != std::errc() || res.ptr != end) return NumberStatus::kBad;
  if (!std::isfinite(v)) return NumberStatus::kNonFinite;
  out = v;
  return NumberStatus::kOk;
}

struct Line {
  std::string_view text;
  int number;  // 1-based
};

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  int number = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back({l, number++});
    start = end + 1;
  }
  return lines;
}

class LineReader {
 public:
  LineReader(std::vector<Line> lines, std::string file)
      : lines_(std::move(lines)), file_(std::move(file)) {}
  const Line* next_nonblank() {
    while (pos_ < lines_.size()) {
      const Line* l = &lines_[pos_++];
      if (!is_blank(l->text)) return l;
    }
    return nullptr;
  }
  [[noreturn]] void fail(int line, int column, const std::string& what) const {
    throw InputError(SourceLocation{file_, line, column, ""}, what);
  }
  [[noreturn]] void fail_eof(const std::string& what) const {
    fail(static_cast<int>(lines_.size()) + 1, 0, "unexpected end of file: " + what);
  }

 private:
  std::vector<Line> lines_;
  std::string file_;
  std::size_t pos_ = 0;
};

// Columns [first, first + width) of a line, 1-based; shorter (or empty) past the line end.
std::string_view columns(std::string_view line, int first, int width) {
  const std::size_t b = static_cast<std::size_t>(first - 1);
  if (b >= line.size()) return {};
  return line.substr(b, static_cast<std::size_t>(width));
}

struct Header {
  TableFormat format;
  std::string name;
  int counts[6];        // Mach, α for CL, CD, CM
  int count_column[6];  // 1-based column of each count, for messages
};

bool parse_fixed_header(std::string_view l, Header& h) {
  if (l.size() < 42) return false;
  if (l.substr(0, 42).find('\t') != std::string_view::npos) return false;
  for (int k = 0; k < 6; ++k) {
    const std::string_view f = l.substr(30 + 2 * k, 2);
    if (!((f[0] == ' ' || (f[0] >= '0' && f[0] <= '9')) && f[1] >= '0' && f[1] <= '9'))
      return false;
    h.counts[k] = (f[0] == ' ' ? 0 : (f[0] - '0') * 10) + (f[1] - '0');
    h.count_column[k] = 31 + 2 * k;
  }
  if (!is_blank(l.substr(42))) return false;
  h.format = TableFormat::kC81FixedWidth;
  h.name = std::string(trim(l.substr(0, 30)));
  return true;
}

struct Token {
  std::string_view text;
  int column;  // 1-based
};

template <class IsSep>
std::vector<Token> tokenize(std::string_view l, IsSep is_sep) {
  std::vector<Token> toks;
  std::size_t i = 0;
  while (i < l.size()) {
    while (i < l.size() && is_sep(l[i])) ++i;
    if (i >= l.size()) break;
    const std::size_t b = i;
    while (i < l.size() && !is_sep(l[i])) ++i;
    toks.push_back({l.substr(b, i - b), static_cast<int>(b) + 1});
  }
  return toks;
}

std::vector<Token> tokenize_ws(std::string_view l) {
  return tokenize(l, is_space);
}

bool parse_free_header(std::string_view l, Header& h) {
  const std::vector<Token> toks = tokenize_ws(l);
  if (toks.size() < 6) return false;
  const std::size_t first = toks.size() - 6;
  for (std::size_t k = 0; k < 6; ++k) {
    const std::string_view t = toks[first + k].text;
    if (t.size() > 6 ||
        !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return false;
    int v = 0;
    std::from_chars(t.data(), t.data() + t.size(), v);
    h.counts[k] = v;
    h.count_column[k] = toks[first + k].column;
  }
  h.format = TableFormat::kC81FreeFormat;
  h.name = std::string(trim(l.substr(0, static_cast<std::size_t>(toks[first].column - 1))));
  return true;
}

bool parse_header(std::string_view l, Header& h) {
  return parse_fixed_header(l, h) || parse_free_header(l, h);
}

const char* const kBlockNames[3] = {"CL", "CD", "CM"};

std::string number_problem(NumberStatus st, std::string_view text) {
  if (st == NumberStatus::kBlank) return "found blank";
  if (st == NumberStatus::kNonFinite)
    return fmt::format("found '{}', which is not finite", excerpt(trim(text)));
  return fmt::format("found '{}'", excerpt(trim(text)));
}

void check_no_tab(const LineReader& r, const Line& l) {
  const std::size_t p = l.text.find('\t');
  if (p != std::string_view::npos)
    r.fail(l.number, static_cast<int>(p) + 1,
           "tab character in a fixed-width C81 file: fields are found by column, so use spaces");
}

// Reads `count` 7-column fields starting at the first line `l` (already fetched) and its
// continuation lines (columns 1-7 blank), 9 fields per line, columns 8-70.
void read_fixed_fields(LineReader& r, const Line* l, int count, const std::string& what_record,
                       std::vector<double>& out, std::vector<std::pair<int, int>>* where) {
  int got = 0;
  while (true) {
    const int on_line = std::min(kFieldsPerLine, count - got);
    for (int k = 0; k < on_line; ++k) {
      const int col = kFieldWidth + 1 + kFieldWidth * k;
      const std::string_view f = columns(l->text, col, kFieldWidth);
      double v = 0.0;
      const NumberStatus st = parse_number(f, v);
      if (st != NumberStatus::kOk)
        r.fail(l->number, col,
               fmt::format("expected value {} of {} of {} in columns {}-{}, {}", got + k + 1, count,
                           what_record, col, col + kFieldWidth - 1, number_problem(st, f)));
      out.push_back(v);
      if (where) where->push_back({l->number, col});
    }
    const int rest = kFieldWidth + 1 + kFieldWidth * on_line;
    if (rest <= kLastDataColumn) {
      const std::string_view tail = columns(l->text, rest, kLastDataColumn - rest + 1);
      if (!is_blank(tail)) {
        const std::size_t off = tail.find_first_not_of(" ");
        r.fail(l->number, rest + static_cast<int>(off),
               fmt::format("unexpected text '{}' after the last of the {} values of {}",
                           excerpt(trim(tail)), count, what_record));
      }
    }
    got += on_line;
    if (got >= count) return;
    l = r.next_nonblank();
    if (!l)
      r.fail_eof(fmt::format("expected a continuation line with values {}-{} of {}", got + 1,
                             std::min(count, got + kFieldsPerLine), what_record));
    check_no_tab(r, *l);
    const std::string_view lead = columns(l->text, 1, kFieldWidth);
    if (!is_blank(lead))
      r.fail(l->number, 1,
             fmt::format("expected a continuation line (columns 1-7 blank) with values {}-{} of "
                         "{}, found '{}' in columns 1-7",
                         got + 1, std::min(count, got + kFieldsPerLine), what_record,
                         excerpt(trim(lead))));
  }
}

// Free format: a record starts on a new line and may continue over further lines; it must
// end at the end of a line.
void read_free_record(LineReader& r, const Line* l, int count, std::size_t skip,
                      const std::string& what_record, std::vector<double>& out,
                      std::vector<std::pair<int, int>>* where) {
  int got = 0;
  std::vector<Token> toks = tokenize_ws(l->text);
  std::size_t k = skip;
  while (true) {
    for (; k < toks.size(); ++k) {
      if (got == count)
        r.fail(l->number, toks[k].column,
               fmt::format("expected {} values for {}, found more: '{}'", count, what_record,
                           excerpt(toks[k].text)));
      double v = 0.0;
      const NumberStatus st = parse_number(toks[k].text, v);
      if (st != NumberStatus::kOk)
        r.fail(l->number, toks[k].column,
               fmt::format("expected value {} of {} of {} as a number, {}", got + 1, count,
                           what_record, number_problem(st, toks[k].text)));
      out.push_back(v);
      if (where) where->push_back({l->number, toks[k].column});
      ++got;
    }
    if (got == count) return;
    l = r.next_nonblank();
    if (!l) r.fail_eof(fmt::format("expected values {}-{} of {}", got + 1, count, what_record));
    toks = tokenize_ws(l->text);
    k = 0;
  }
}

void parse_block(LineReader& r, TableFormat format, int b, int n_mach, int n_alpha, C81Table& t) {
  const std::string blk = kBlockNames[b];
  const bool fixed = format == TableFormat::kC81FixedWidth;
  std::vector<std::pair<int, int>> mach_where;
  const std::string mach_record = fmt::format("the Mach numbers of the {} block", blk);
  const Line* l = r.next_nonblank();
  if (!l) r.fail_eof("expected " + mach_record);
  if (fixed) {
    check_no_tab(r, *l);
    const std::string_view lead = columns(l->text, 1, kFieldWidth);
    if (!is_blank(lead))
      r.fail(l->number, 1,
             fmt::format("expected the Mach-number line of the {} block (columns 1-7 blank), "
                         "found '{}' in columns 1-7",
                         blk, excerpt(trim(lead))));
    read_fixed_fields(r, l, n_mach, mach_record, t.mach, &mach_where);
  } else {
    read_free_record(r, l, n_mach, 0, mach_record, t.mach, &mach_where);
  }
  for (std::size_t j = 0; j < t.mach.size(); ++j) {
    if (!(t.mach[j] >= 0.0))
      r.fail(mach_where[j].first, mach_where[j].second,
             fmt::format("expected a Mach number >= 0 in the {} block, found {}", blk, t.mach[j]));
    if (j > 0 && !(t.mach[j] > t.mach[j - 1]))
      r.fail(mach_where[j].first, mach_where[j].second,
             fmt::format("Mach numbers of the {} block must increase strictly: {} after {}", blk,
                         t.mach[j], t.mach[j - 1]));
  }
  for (int i = 0; i < n_alpha; ++i) {
    const std::string row = fmt::format("row {} of {} of the {} block", i + 1, n_alpha, blk);
    l = r.next_nonblank();
    if (!l) r.fail_eof("expected " + row);
    double a = 0.0;
    int a_col = 1;
    if (fixed) {
      check_no_tab(r, *l);
      const std::string_view f = columns(l->text, 1, kFieldWidth);
      const NumberStatus st = parse_number(f, a);
      if (st != NumberStatus::kOk)
        r.fail(l->number, 1,
               fmt::format("expected the angle of attack of {} in columns 1-7, {}", row,
                           number_problem(st, f)));
      read_fixed_fields(r, l, n_mach, row, t.values, nullptr);
    } else {
      const std::vector<Token> toks = tokenize_ws(l->text);
      a_col = toks.front().column;
      const NumberStatus st = parse_number(toks.front().text, a);
      if (st != NumberStatus::kOk)
        r.fail(l->number, a_col,
               fmt::format("expected the angle of attack of {} as a number, {}", row,
                           number_problem(st, toks.front().text)));
      read_free_record(r, l, n_mach, 1, row, t.values, nullptr);
    }
    if (!t.alpha_deg.empty() && !(a > t.alpha_deg.back()))
      r.fail(l->number, a_col,
             fmt::format("angles of attack of the {} block must increase strictly: {} after {}",
                         blk, a, t.alpha_deg.back()));
    if (a < -360.0 || a > 360.0 || (!t.alpha_deg.empty() && a - t.alpha_deg.front() > 360.0))
      r.fail(l->number, a_col,
             fmt::format("angles of attack of the {} block must lie in [-360, 360] degrees and "
                         "span at most 360 degrees, found {} (first row {})",
                         blk, a, t.alpha_deg.empty() ? a : t.alpha_deg.front()));
    t.alpha_deg.push_back(a);
  }
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0, 0, ""}, "cannot open the file for reading");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  constexpr std::streamoff kMaxBytes = 64LL << 20;
  if (size < 0) throw InputError(SourceLocation{path, 0, 0, ""}, "cannot read the file");
  if (size > kMaxBytes)
    throw InputError(SourceLocation{path, 0, 0, ""},
                     "file too large for an airfoil table (expected at most 64 MiB)");
  in.seekg(0, std::ios::beg);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (size > 0 && !in.read(text.data(), size))
    throw InputError(SourceLocation{path, 0, 0, ""}, "cannot read the file");
  return text;
}

}  // namespace

bool looks_like_c81(std::string_view text) {
  LineReader r(split_lines(text), "");
  const Line* l = r.next_nonblank();
  Header h{};
  return l && parse_header(l->text, h);
}

C81Data parse_c81(std::string_view text, const std::string& file_name) {
  LineReader r(split_lines(text), file_name);
  const Line* l = r.next_nonblank();
  if (!l) r.fail(1, 0, "empty file: expected a C81 header line");
  Header h{};
  if (!parse_header(l->text, h))
    r.fail(l->number, 1,
           "expected a C81 header: the airfoil name in columns 1-30 and six 2-digit counts in "
           "columns 31-42 (Mach and angle counts of the CL, CD and CM blocks), or a name followed "
           "by six whitespace-separated counts");
  static const char* const kCountNames[6] = {
      "Mach numbers of the CL block", "angles of the CL block",
      "Mach numbers of the CD block", "angles of the CD block",
      "Mach numbers of the CM block", "angles of the CM block"};
  for (int k = 0; k < 6; ++k) {
    const int limit = (k % 2 == 0) ? kC81MaxMach : kC81MaxAlpha;
    if (h.counts[k] < 1 || h.counts[k] > limit)
      r.fail(l->number, h.count_column[k],
             fmt::format("expected the number of {} in 1..{}, found {}", kCountNames[k], limit,
                         h.counts[k]));
  }
  C81Data d;
  d.name = h.name;
  d.format = h.format;
  C81Table* tables[3] = {&d.cl, &d.cd, &d.cm};
  for (int b = 0; b < 3; ++b)
    parse_block(r, h.format, b, h.counts[2 * b], h.counts[2 * b + 1], *tables[b]);
  if (const Line* extra = r.next_nonblank())
    r.fail(extra->number, 1,
           fmt::format("unexpected text '{}' after the CM block: the header counts {} {} {} {} {} "
                       "{} are complete",
                       excerpt(trim(extra->text)), h.counts[0], h.counts[1], h.counts[2],
                       h.counts[3], h.counts[4], h.counts[5]));
  return d;
}

C81Data read_c81_file(const std::string& path) {
  return parse_c81(read_whole_file(path), path);
}

void validate_table(const C81Table& t, const std::string& what) {
  const SourceLocation nowhere{};
  if (t.mach.empty() || t.alpha_deg.empty())
    throw InputError(nowhere, what + ": expected at least one Mach number and one angle");
  if (t.values.size() != t.mach.size() * t.alpha_deg.size())
    throw InputError(nowhere, fmt::format("{}: expected {} x {} values, found {}", what,
                                          t.alpha_deg.size(), t.mach.size(), t.values.size()));
  for (std::size_t j = 0; j < t.mach.size(); ++j) {
    if (!(std::isfinite(t.mach[j]) && t.mach[j] >= 0.0))
      throw InputError(nowhere, fmt::format("{}: expected finite Mach numbers >= 0", what));
    if (j > 0 && !(t.mach[j] > t.mach[j - 1]))
      throw InputError(nowhere, fmt::format("{}: Mach numbers must increase strictly", what));
  }
  for (std::size_t i = 0; i < t.alpha_deg.size(); ++i) {
    if (!std::isfinite(t.alpha_deg[i]))
      throw InputError(nowhere, fmt::format("{}: expected finite angles of attack", what));
    if (i > 0 && !(t.alpha_deg[i] > t.alpha_deg[i - 1]))
      throw InputError(nowhere, fmt::format("{}: angles of attack must increase strictly", what));
  }
  if (t.alpha_deg.front() < -360.0 || t.alpha_deg.back() > 360.0 ||
      t.alpha_deg.back() - t.alpha_deg.front() > 360.0)
    throw InputError(nowhere, fmt::format("{}: angles of attack must lie in [-360, 360] degrees "
                                          "and span at most 360 degrees",
                                          what));
  for (double v : t.values)
    if (!std::isfinite(v))
      throw InputError(nowhere, fmt::format("{}: expected finite values", what));
}

// ---- writer ------------------------------------------------------------------------------

namespace {

// Layouts of a decimal value 0.D × 10^p (digit string D) as text; returns the shortest,
// preferring plain decimal notation when it fits in 7 characters.
std::string layout(bool negative, std::string digits, int exp10) {
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  const int n = static_cast<int>(digits.size());
  const int p = exp10 + 1;  // digits before the decimal point
  std::string fixed;
  if (p >= n) {
    fixed = digits + std::string(static_cast<std::size_t>(p - n), '0') + ".";
  } else if (p > 0) {
    fixed = digits.substr(0, static_cast<std::size_t>(p)) + "." +
            digits.substr(static_cast<std::size_t>(p));
  } else {
    fixed = "." + std::string(static_cast<std::size_t>(-p), '0') + digits;
  }
  const std::string sign = negative ? "-" : "";
  std::vector<std::string> cands = {sign + fixed};
  if (p >= n) cands.push_back(sign + fixed.substr(0, fixed.size() - 1));  // without the '.'
  cands.push_back(sign + digits + "E" + std::to_string(exp10 - n + 1));
  if (n > 1)
    cands.push_back(sign + digits.substr(0, 1) + "." + digits.substr(1) + "E" +
                    std::to_string(exp10));
  if (cands[0].size() <= static_cast<std::size_t>(kFieldWidth)) return cands[0];
  return *std::min_element(
      cands.begin(), cands.end(),
      [](const std::string& a, const std::string& b) { return a.size() < b.size(); });
}

// Text of `v` with `precision` significant digits (0 = shortest exact).
std::string text_of(double v, int precision) {
  char buf[64];
  const auto res =
      precision > 0
          ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, precision - 1)
          : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  const std::string_view s(buf, static_cast<std::size_t>(res.ptr - buf));
  bool negative = false;
  std::size_t i = 0;
  if (s[0] == '-') {
    negative = true;
    i = 1;
  }
  const std::size_t e = s.find('e');
  std::string digits;
  for (std::size_t k = i; k < e; ++k)
    if (s[k] != '.') digits += s[k];
  int exp10 = 0;
  const char* eb = s.data() + e + 1;
  if (*eb == '+') ++eb;
  std::from_chars(eb, s.data() + s.size(), exp10);
  return layout(negative, digits, exp10);
}

}  // namespace

std::string format_c81_field(double value, bool* exact) {
  if (!std::isfinite(value)) throw InputError({}, "C81 writer: expected finite values");
  if (exact) *exact = true;
  if (value == 0.0) return std::signbit(value) ? "-0." : "0.";
  std::string s = text_of(value, 0);
  if (s.size() <= static_cast<std::size_t>(kFieldWidth)) return s;
  for (int prec = 16; prec >= 1; --prec) {
    s = text_of(value, prec);
    if (s.size() <= static_cast<std::size_t>(kFieldWidth)) break;
  }
  if (exact) {
    double back = 0.0;
    *exact = parse_number(s, back) == NumberStatus::kOk && back == value;
  }
  return s;
}

std::size_t write_c81(const C81Data& d, std::ostream& out) {
  if (d.name.size() > 30)
    throw InputError({}, fmt::format("C81 writer: the airfoil name '{}' has {} characters; the "
                                     "header holds at most 30",
                                     d.name, d.name.size()));
  if (d.name.find_first_of("\n\r") != std::string::npos)
    throw InputError({}, "C81 writer: the airfoil name must be a single line");
  const C81Table* tables[3] = {&d.cl, &d.cd, &d.cm};
  for (int b = 0; b < 3; ++b) {
    validate_table(*tables[b], std::string(kBlockNames[b]) + " block");
    if (tables[b]->mach.size() > 99 || tables[b]->alpha_deg.size() > 99)
      throw InputError(
          {}, fmt::format("C81 writer: the fixed-width header holds counts of at "
                          "most 99; the {} block has {} Mach numbers and {} angles",
                          kBlockNames[b], tables[b]->mach.size(), tables[b]->alpha_deg.size()));
  }
  std::size_t inexact = 0;
  auto field = [&](double v) {
    bool exact = true;
    std::string s = format_c81_field(v, &exact);
    if (!exact) ++inexact;
    s.resize(kFieldWidth, ' ');
    return s;
  };
  auto emit = [&out](std::string line) {
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << '\n';
  };
  std::string header = d.name;
  header.resize(30, ' ');
  for (int b = 0; b < 3; ++b)
    header += fmt::format("{:2d}{:2d}", tables[b]->mach.size(), tables[b]->alpha_deg.size());
  emit(header);
  const std::string lead(kFieldWidth, ' ');
  for (int b = 0; b < 3; ++b) {
    const C81Table& t = *tables[b];
    const std::size_t nm = t.mach.size();
    std::string line = lead;
    for (std::size_t j = 0; j < nm; ++j) {
      if (j > 0 && j % kFieldsPerLine == 0) {
        emit(line);
        line = lead;
      }
      line += field(t.mach[j]);
    }
    emit(line);
    for (std::size_t i = 0; i < t.alpha_deg.size(); ++i) {
      line = field(t.alpha_deg[i]);
      for (std::size_t j = 0; j < nm; ++j) {
        if (j > 0 && j % kFieldsPerLine == 0) {
          emit(line);
          line = lead;
        }
        line += field(t.value(i, j));
      }
      emit(line);
    }
  }
  return inexact;
}

std::size_t write_c81_file(const C81Data& data, const std::string& path) {
  std::ostringstream text;
  const std::size_t inexact = write_c81(data, text);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw InputError(SourceLocation{path, 0, 0, ""}, "cannot open the file for writing");
  f << text.str();
  f.close();
  if (!f) throw InputError(SourceLocation{path, 0, 0, ""}, "cannot write the file");
  return inexact;
}

// ---- polar import ------------------------------------------------------------------------

namespace {

bool is_polar_sep(char c) {
  return is_space(c) || c == ',' || c == ';';
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string stem_of(const std::string& path) {
  std::string s = path;
  const std::size_t slash = s.find_last_of('/');
  if (slash != std::string::npos) s = s.substr(slash + 1);
  const std::size_t dot = s.find_last_of('.');
  if (dot != std::string::npos && dot > 0) s = s.substr(0, dot);
  if (s.size() > 30) s.resize(30);
  return s;
}

}  // namespace

C81Data parse_polar(std::string_view text, const std::string& file_name) {
  const std::vector<Line> lines = split_lines(text);
  const SourceLocation where_file{file_name, 0, 0, ""};
  int col_alpha = 0, col_cl = 1, col_cd = 2, col_cm = 3;
  bool header_named = false, have_cm_column = true;
  double mach = 0.0;
  bool mach_given = false;
  std::vector<double> alpha, cl, cd, cm;
  int first_data_line = 0, data_ended_line = 0;
  for (const Line& l : lines) {
    std::string_view s = trim(l.text);
    if (s.empty()) continue;
    const bool comment =
        s[0] == '#' || s[0] == '!' || s[0] == '%' || (s.size() > 1 && s[0] == '/' && s[1] == '/');
    std::string_view body = comment ? s.substr(s[0] == '/' ? 2 : 1) : s;
    if (!comment) {
      const std::size_t c = body.find_first_of("!#");
      if (c != std::string_view::npos) body = body.substr(0, c);
    }
    const std::vector<Token> toks = tokenize(body, is_polar_sep);
    if (toks.empty()) continue;
    bool numeric = !comment;
    std::vector<double> vals;
    for (const Token& t : toks) {
      double v = 0.0;
      if (parse_number(t.text, v) != NumberStatus::kOk) {
        numeric = false;
        break;
      }
      vals.push_back(v);
    }
    if (numeric && vals.size() >= 3) {
      if (data_ended_line > 0)
        throw InputError(SourceLocation{file_name, l.number, 1, ""},
                         fmt::format("found a second data table (the first ended at line {}); "
                                     "expected a single-Mach polar",
                                     data_ended_line));
      if (first_data_line == 0) first_data_line = l.number;
      if (alpha.empty() && !header_named && vals.size() == 3) have_cm_column = false;
      const int need = std::max({col_alpha, col_cl, col_cd, have_cm_column ? col_cm : 0}) + 1;
      if (static_cast<int>(vals.size()) < need)
        throw InputError(SourceLocation{file_name, l.number, 1, ""},
                         fmt::format("expected at least {} columns (alpha_deg, cl, cd{}), found {}",
                                     need, have_cm_column ? ", cm" : "", vals.size()));
      const double a = vals[static_cast<std::size_t>(col_alpha)];
      if (!alpha.empty() && !(a > alpha.back()))
        throw InputError(
            SourceLocation{file_name, l.number, toks[static_cast<std::size_t>(col_alpha)].column,
                           ""},
            fmt::format("angles of attack must increase strictly: {} after {}", a, alpha.back()));
      if (a < -360.0 || a > 360.0 || (!alpha.empty() && a - alpha.front() > 360.0))
        throw InputError(SourceLocation{file_name, l.number, 1, ""},
                         fmt::format("angles of attack must lie in [-360, 360] degrees and span "
                                     "at most 360 degrees, found {}",
                                     a));
      if (static_cast<int>(alpha.size()) >= kC81MaxAlpha)
        throw InputError(SourceLocation{file_name, l.number, 1, ""},
                         fmt::format("expected at most {} rows in a polar", kC81MaxAlpha));
      alpha.push_back(a);
      cl.push_back(vals[static_cast<std::size_t>(col_cl)]);
      cd.push_back(vals[static_cast<std::size_t>(col_cd)]);
      cm.push_back(have_cm_column ? vals[static_cast<std::size_t>(col_cm)] : 0.0);
      continue;
    }
    if (!alpha.empty() && data_ended_line == 0) data_ended_line = l.number - 1;
    if (!alpha.empty()) continue;
    // A header naming the columns?
    int ia = -1, il = -1, id = -1, im = -1;
    for (std::size_t k = 0; k < toks.size(); ++k) {
      const std::string t = lower(toks[k].text);
      if (t == "alpha" || t == "alpha_deg" || t == "aoa" || t == "alpha(deg)" || t == "alf")
        ia = static_cast<int>(k);
      if (t == "cl") il = static_cast<int>(k);
      if (t == "cd") id = static_cast<int>(k);
      if (t == "cm") im = static_cast<int>(k);
    }
    if (ia >= 0 && il >= 0 && id >= 0) {
      col_alpha = ia;
      col_cl = il;
      col_cd = id;
      have_cm_column = im >= 0;
      col_cm = im >= 0 ? im : 0;
      header_named = true;
      continue;
    }
    // "Mach 0.3", "0.3 Ma", "mach = 0.3" style lines.
    for (std::size_t k = 0; k < toks.size(); ++k) {
      const std::string t = lower(toks[k].text);
      if (t != "mach" && t != "ma") continue;
      double v = 0.0;
      for (std::size_t n : {k + 1, k + 2, k - 1}) {
        if (n < toks.size() && parse_number(toks[n].text, v) == NumberStatus::kOk && v >= 0.0) {
          mach = v;
          mach_given = true;
          break;
        }
      }
      break;
    }
  }
  if (alpha.size() < 2)
    throw InputError(where_file,
                     "expected a polar table with at least 2 rows of alpha_deg, cl, cd[, cm]");
  C81Data d;
  d.name = stem_of(file_name);
  d.format = TableFormat::kPolar;
  auto block = [&](const std::vector<double>& v) {
    C81Table t;
    t.mach = {mach};
    t.alpha_deg = alpha;
    t.values = v;
    return t;
  };
  d.cl = block(cl);
  d.cd = block(cd);
  d.cm = block(cm);
  if (!mach_given) d.notes.push_back("no Mach number given: the polar is tabulated at Mach 0");
  if (!have_cm_column) d.notes.push_back("no cm column: cm = 0");
  if (alpha.front() > -180.0 || alpha.back() < 180.0)
    d.notes.push_back(
        fmt::format("alpha covers {} to {} deg, not -180 to 180: outside it the "
                    "table interpolates across the seam",
                    alpha.front(), alpha.back()));
  d.notes.push_back("a single Mach column: coefficients are clamped (Mach-independent)");
  return d;
}

C81Data read_airfoil_table_file(const std::string& path) {
  const std::string text = read_whole_file(path);
  return looks_like_c81(text) ? parse_c81(text, path) : parse_polar(text, path);
}

}  // namespace rotordyn::airfoil
