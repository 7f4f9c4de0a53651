// Case-file loading and validated access (case_reader.hpp, docs/case-files.md).
//
// The YAML text is parsed with yaml-cpp and copied at once into a small tree of our own
// (CaseNode) that keeps, for every key and value, the file, line and column it came from.
// `extends:` merging and `--set` overrides work on that tree, so every error can name the
// file that really holds the offending text. Limits that keep broken or hostile input from
// exhausting the stack or memory: nesting depth 64, 20000 values after alias expansion, files
// of at most 16 MiB, `extends` chains of at most 32 files.
#include "rotordyn/io/case_reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <unordered_set>

#include <fmt/format.h>

#include "rotordyn/core/units.hpp"
#include "rotordyn/io/suggest.hpp"

namespace rotordyn::io {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kMaxDepth = 64;
constexpr std::size_t kMaxNodes = 20000;
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;
constexpr std::size_t kMaxExtendsChain = 32;
const char* const kSetFile = "--set";

struct Loc {
  std::string file;
  int line = 0;  // 1-based, 0 = unknown
  int column = 0;
};

struct CaseNode;
using NodePtr = std::shared_ptr<CaseNode>;

struct Entry {
  std::string key;
  Loc key_loc;
  NodePtr value;
  bool read = false;
};

struct CaseNode {
  enum class Kind { kNull, kScalar, kMap, kSeq };
  Kind kind = Kind::kNull;
  std::string scalar;
  Loc loc;
  std::string base_dir;  // directory that relative file paths in this node are relative to
  int layer = 1;         // 0: --set, 1: the case file, 2: the file it extends, ...
  std::vector<Entry> map;
  std::vector<NodePtr> seq;

  Entry* find(std::string_view key) {
    for (auto& e : map)
      if (e.key == key) return &e;
    return nullptr;
  }
};

[[noreturn]] void fail_at(const Loc& loc, const std::string& key_path, const std::string& detail) {
  throw InputError(SourceLocation{loc.file, loc.line, loc.column, key_path}, detail);
}

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string quote(std::string_view text) {
  return quote_for_message(text, 80);
}

std::string what_is(const CaseNode& n) {
  switch (n.kind) {
    case CaseNode::Kind::kNull:
      return "nothing (an empty value)";
    case CaseNode::Kind::kScalar:
      return quote(n.scalar);
    case CaseNode::Kind::kMap:
      return "a mapping (keys with values)";
    case CaseNode::Kind::kSeq:
      return "a list";
  }
  return "?";
}

std::string num(double v) {
  return fmt::format("{:.6g}", v);
}

std::string with_article(const std::string& noun) {
  if (noun.empty()) return noun;
  const char c = noun.front();
  const bool vowel = c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u';
  return (vowel ? "an " : "a ") + noun;
}

// "a length (e.g. "8.5 m" or "28 ft")" for si "m".
std::string describe_quantity(std::string_view si_unit) {
  const std::string si(si_unit);
  if (si == "1" || si.empty()) return "a number (e.g. \"0.3\" or \"30 %\")";
  const std::string name = units::dimension_name(si);
  const std::string first = name.substr(0, name.find_first_of(" ^"));
  static const std::vector<std::string> kBase = {"m", "kg", "s", "A", "K", "mol", "cd", "rad"};
  if (std::find(kBase.begin(), kBase.end(), first) != kBase.end())
    return fmt::format("a quantity in {} (e.g. {})", si, units::examples(si));
  return fmt::format("{} (e.g. {})", with_article(name), units::examples(si));
}

std::string range_text(const Range& r, const std::string& unit_suffix) {
  const bool lo = std::isfinite(r.min);
  const bool hi = std::isfinite(r.max);
  if (lo && hi)
    return fmt::format("in {}{}, {}{}{}", r.min_exclusive ? "(" : "[", num(r.min), num(r.max),
                       r.max_exclusive ? ")" : "]", unit_suffix);
  if (lo) return fmt::format("{} {}{}", r.min_exclusive ? ">" : ">=", num(r.min), unit_suffix);
  return fmt::format("{} {}{}", r.max_exclusive ? "<" : "<=", num(r.max), unit_suffix);
}

bool in_range(double v, const Range& r) {
  if (r.min_exclusive ? !(v > r.min) : !(v >= r.min)) return false;
  if (r.max_exclusive ? !(v < r.max) : !(v <= r.max)) return false;
  return true;
}

// SI unit text appended to numbers in messages ("" for dimensionless).
std::string unit_suffix(std::string_view si_unit) {
  if (si_unit.empty() || si_unit == "1") return "";
  return " " + std::string(si_unit);
}

void check_range(double v, const Range& r, std::string_view si_unit, const Loc& loc,
                 const std::string& key_path) {
  if (in_range(v, r)) return;
  const std::string suffix = unit_suffix(si_unit);
  std::string got = num(v) + suffix;
  if (si_unit == "rad") got += fmt::format(" ({} deg)", num(v * 180.0 / std::numbers::pi));
  fail_at(loc, key_path, fmt::format("must be {}, got {}", range_text(r, suffix), got));
}

// Well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF). Text
// that is not cannot be stored in the JSON of the case as understood.
bool valid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF;
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return false;
    }
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return false;
      const auto d = static_cast<unsigned char>(s[i + k]);
      if (d < (k == 1 ? lo : 0x80) || d > (k == 1 ? hi : 0xBF)) return false;
    }
    i += n + 1;
  }
  return true;
}

// ---- YAML -> CaseNode ----------------------------------------------------------------------

Loc loc_of(const YAML::Mark& m, const std::string& file, const Loc& fallback) {
  if (m.line < 0 || m.column < 0) return fallback;
  return Loc{file, m.line + 1, m.column + 1};
}

struct Converter {
  std::string file;
  std::string base_dir;
  int layer = 1;
  std::size_t count = 0;

  NodePtr convert(const YAML::Node& y, const Loc& fallback, int depth, const std::string& path) {
    if (++count > kMaxNodes)
      fail_at(fallback, path,
              fmt::format("the case is too large (more than {} values after expanding aliases)",
                          kMaxNodes));
    if (depth > kMaxDepth)
      fail_at(fallback, path, fmt::format("nested deeper than {} levels", kMaxDepth));
    auto n = std::make_shared<CaseNode>();
    n->base_dir = base_dir;
    n->layer = layer;
    switch (y.Type()) {
      case YAML::NodeType::Scalar:
        n->kind = CaseNode::Kind::kScalar;
        n->scalar = y.Scalar();
        n->loc = loc_of(y.Mark(), file, fallback);
        if (!valid_utf8(n->scalar)) fail_at(n->loc, path, "the text is not valid UTF-8");
        break;
      case YAML::NodeType::Sequence: {
        n->kind = CaseNode::Kind::kSeq;
        n->loc = loc_of(y.Mark(), file, fallback);
        std::size_t i = 0;
        for (const auto& child : y) {
          n->seq.push_back(convert(child, n->loc, depth + 1, child_path(path, std::to_string(i))));
          ++i;
        }
        break;
      }
      case YAML::NodeType::Map: {
        n->kind = CaseNode::Kind::kMap;
        n->loc = loc_of(y.Mark(), file, fallback);
        std::unordered_set<std::string> seen;
        for (auto it = y.begin(); it != y.end(); ++it) {
          // Copies: yaml-cpp's iterator hands out a temporary pair.
          const YAML::Node k = it->first;
          const YAML::Node val = it->second;
          const Loc key_loc = loc_of(k.Mark(), file, n->loc);
          if (k.Type() != YAML::NodeType::Scalar || k.Scalar().empty())
            fail_at(key_loc, path,
                    fmt::format("a key must be a plain name, got {}",
                                k.Type() == YAML::NodeType::Sequence ? "a list"
                                : k.Type() == YAML::NodeType::Map    ? "a mapping"
                                                                     : "an empty key"));
          const std::string key = k.Scalar();
          if (!valid_utf8(key)) fail_at(key_loc, path, "the key is not valid UTF-8");
          const std::string kp = child_path(path, key);
          if (!seen.insert(key).second) {
            const Entry* first = n->find(key);
            fail_at(key_loc, kp,
                    fmt::format("duplicate key (first given at line {})", first->key_loc.line));
          }
          Entry e;
          e.key = key;
          e.key_loc = key_loc;
          // An empty value has no reliable mark in yaml-cpp: point at its key instead.
          const Loc value_fallback = key_loc;
          e.value = convert(val, value_fallback, depth + 1, kp);
          if (e.value->kind == CaseNode::Kind::kNull) e.value->loc = key_loc;
          n->map.push_back(std::move(e));
        }
        break;
      }
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined:
        n->kind = CaseNode::Kind::kNull;
        n->loc = fallback;
        break;
    }
    return n;
  }
};

// Line (0-based) and column of the first tab in the indentation of a line at or before
// `last_line`, if any.
std::optional<std::pair<int, int>> find_indent_tab(const std::string& text, int last_line) {
  int line = 0;
  std::size_t i = 0;
  while (i < text.size() && line <= last_line) {
    int col = 0;
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) {
      if (text[i] == '\t') {
        // Only indentation counts: the tab must precede content on this line.
        std::size_t j = i;
        while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
        if (j < text.size() && text[j] != '\n' && text[j] != '\r' && text[j] != '#')
          return std::make_pair(line, col);
        break;
      }
      ++i;
      ++col;
    }
    while (i < text.size() && text[i] != '\n') ++i;
    ++i;
    ++line;
  }
  return std::nullopt;
}

std::string explain_yaml_error(const std::string& msg) {
  static const std::map<std::string, std::string> kHuman = {
      {YAML::ErrorMsg::TAB_IN_INDENTATION,
       "tabs are not allowed for indentation in YAML; use spaces"},
      {YAML::ErrorMsg::MAP_VALUE,
       "YAML syntax error: unexpected ':' (check the indentation, and quote text that "
       "contains \": \")"},
      {YAML::ErrorMsg::END_OF_MAP_FLOW, "YAML syntax error: a '{' is not closed by '}'"},
      {YAML::ErrorMsg::END_OF_SEQ_FLOW, "YAML syntax error: a '[' is not closed by ']'"},
      {YAML::ErrorMsg::END_OF_MAP, "YAML syntax error: badly indented mapping"},
      {YAML::ErrorMsg::END_OF_SEQ, "YAML syntax error: badly indented list"},
      {YAML::ErrorMsg::EOF_IN_SCALAR, "YAML syntax error: a quoted text is not closed"},
      {YAML::ErrorMsg::UNKNOWN_ANCHOR,
       "YAML syntax error: alias '*name' refers to an anchor '&name' that is not defined"},
      {YAML::ErrorMsg::BLOCK_ENTRY,
       "YAML syntax error: unexpected list entry '-' (check the indentation)"},
  };
  const auto it = kHuman.find(msg);
  if (it != kHuman.end()) return it->second;
  return "YAML syntax error: " + msg;
}

// Records where a YAML document starts, and ignores its content.
class DocumentStart : public YAML::EventHandler {
 public:
  YAML::Mark mark = YAML::Mark::null_mark();
  void OnDocumentStart(const YAML::Mark& m) override { mark = m; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Parses one YAML document into a mapping node. Only ever throws InputError.
//
// YAML::LoadAll is not used: yaml-cpp 0.7 loops for ever, creating empty documents, on a ','
// that starts a document (found by fuzz/fuzz_case_loader). Instead the first document is
// loaded with YAML::Load and a second parse looks at most two documents ahead; a second
// document that starts where the first one did is that same stuck token.
NodePtr parse_yaml(const std::string& text, const std::string& file, const std::string& base_dir,
                   int layer) {
  const Loc start{file, 1, 1};
  std::vector<YAML::Node> docs;
  YAML::Mark second = YAML::Mark::null_mark();
  bool stuck = false;
  try {
    docs.push_back(YAML::Load(text));
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStart first_doc, second_doc;
    if (parser.HandleNextDocument(first_doc) && parser.HandleNextDocument(second_doc)) {
      second = second_doc.mark;
      stuck = second.pos == first_doc.mark.pos;
    }
  } catch (const YAML::Exception& e) {
    const bool has_mark = e.mark.line >= 0;
    const int err_line = has_mark ? e.mark.line : std::numeric_limits<int>::max();
    if (auto tab = find_indent_tab(text, err_line))
      fail_at(Loc{file, tab->first + 1, tab->second + 1}, "",
              explain_yaml_error(YAML::ErrorMsg::TAB_IN_INDENTATION));
    fail_at(has_mark ? Loc{file, e.mark.line + 1, e.mark.column + 1} : Loc{file, 0, 0}, "",
            explain_yaml_error(e.msg));
  } catch (const std::exception& e) {
    fail_at(Loc{file, 0, 0}, "", fmt::format("cannot parse the YAML: {}", e.what()));
  }
  if (stuck) {
    const std::size_t pos = second.pos >= 0 ? static_cast<std::size_t>(second.pos) : 0;
    fail_at(loc_of(second, file, start), "",
            fmt::format("YAML syntax error: unexpected {}",
                        pos < text.size() ? quote(text.substr(pos, 1)) : "end of file"));
  }
  if (second.line >= 0)
    fail_at(loc_of(second, file, start), "",
            "a case file holds one YAML document; a second one ('---') starts here");
  const std::string empty_msg =
      "the file is empty; expected a mapping of sections such as 'rotor:' and 'flight:'";
  if (docs.empty() || docs[0].IsNull()) fail_at(start, "", empty_msg);
  Converter conv{file, base_dir, layer, 0};
  NodePtr root;
  try {
    root = conv.convert(docs[0], start, 0, "");
  } catch (const YAML::Exception& e) {
    fail_at(start, "", fmt::format("cannot read the YAML: {}", e.msg));
  }
  if (root->kind != CaseNode::Kind::kMap)
    fail_at(root->loc, "",
            fmt::format("expected a mapping of sections such as 'rotor:' at the top level, got {}",
                        what_is(*root)));
  return root;
}

// Reads a whole file; `where` locates the request (empty file name for the main case).
std::string read_file(const std::string& path, const Loc& where, const std::string& key_path,
                      const std::string& display) {
  const auto fail_read = [&](const std::string& why) {
    if (where.file.empty())
      fail_at(Loc{display, 0, 0}, "", fmt::format("cannot read the case file: {}", why));
    fail_at(where, key_path, fmt::format("cannot read '{}': {}", display, why));
  };
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) fail_read("no such file");
  if (fs::is_directory(status)) fail_read("it is a directory, not a file");
  if (!fs::is_regular_file(status)) fail_read("not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) fail_read(ec.message());
  if (size > kMaxFileBytes)
    fail_read(fmt::format("larger than {} MiB, too large for a case file", kMaxFileBytes >> 20));
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_read(std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) fail_read("read error");
  return ss.str();
}

NodePtr merge(NodePtr base, NodePtr over) {
  if (base->kind != CaseNode::Kind::kMap || over->kind != CaseNode::Kind::kMap) return over;
  for (auto& oe : over->map) {
    Entry* be = base->find(oe.key);
    if (!be) {
      base->map.push_back(oe);
    } else {
      be->value = merge(be->value, oe.value);
      be->key_loc = oe.key_loc;
    }
  }
  return base;
}

struct ChainLink {
  std::string display;
  std::string identity;  // canonical path, for cycle detection
};

std::string identity_of(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return fs::path(path).lexically_normal().string();
  return p.string();
}

// Parses `text` and resolves its `extends:` chain.
NodePtr load_tree(const std::string& text, const std::string& display, const std::string& base_dir,
                  std::vector<ChainLink>& chain) {
  NodePtr root = parse_yaml(text, display, base_dir, static_cast<int>(chain.size()));
  Entry* ext = root->find("extends");
  if (!ext) return root;
  const NodePtr v = ext->value;
  if (v->kind != CaseNode::Kind::kScalar || v->scalar.empty())
    fail_at(v->loc, "extends",
            fmt::format("expected the name of a case file to extend, got {}", what_is(*v)));
  const fs::path target(v->scalar);
  const std::string resolved = target.is_absolute()
                                   ? target.lexically_normal().string()
                                   : (fs::path(base_dir) / target).lexically_normal().string();
  const std::string id = identity_of(resolved);
  for (const auto& link : chain) {
    if (link.identity == id) {
      std::string names;
      for (const auto& l : chain) names += l.display + " -> ";
      fail_at(v->loc, "extends", fmt::format("'extends' cycle: {}{}", names, resolved));
    }
  }
  if (chain.size() >= kMaxExtendsChain)
    fail_at(v->loc, "extends",
            fmt::format("'extends' chain longer than {} files", kMaxExtendsChain));
  const std::string base_text = read_file(resolved, v->loc, "extends", resolved);
  chain.push_back({resolved, id});
  std::string parent = fs::path(resolved).parent_path().string();
  if (parent.empty()) parent = ".";
  NodePtr base = load_tree(base_text, resolved, parent, chain);
  chain.pop_back();
  root->map.erase(root->map.begin() + (ext - root->map.data()));
  return merge(base, root);
}

std::vector<std::string> split_path(const std::string& key_path) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key_path.find('.', start);
    out.push_back(
        key_path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return out;
}

NodePtr override_value(const Override& o) {
  const Loc set_loc{kSetFile, 0, 0};
  const auto as_string = [&](const std::string& s) {
    auto n = std::make_shared<CaseNode>();
    n->kind = CaseNode::Kind::kScalar;
    n->scalar = s;
    n->loc = set_loc;
    n->base_dir = ".";
    n->layer = 0;
    return n;
  };
  std::string trimmed = o.value;
  while (!trimmed.empty() && (trimmed.back() == ' ' || trimmed.back() == '\t')) trimmed.pop_back();
  while (!trimmed.empty() && (trimmed.front() == ' ' || trimmed.front() == '\t'))
    trimmed.erase(0, 1);
  if (trimmed.empty())
    fail_at(set_loc, o.key_path, fmt::format("empty value; write --set {}=VALUE", o.key_path));
  if (!valid_utf8(o.key_path) || !valid_utf8(trimmed))
    fail_at(set_loc, "", "the override is not valid UTF-8");
  YAML::Node y;
  try {
    y = YAML::Load(trimmed);
  } catch (const std::exception&) {
    return as_string(trimmed);  // not valid YAML: take the text literally
  }
  // A scalar, or a flow list "[a, b]"; anything else (e.g. "a: b") is taken as text.
  if (y.IsScalar()) return as_string(y.Scalar());
  if (y.IsNull())
    fail_at(set_loc, o.key_path, fmt::format("empty value; write --set {}=VALUE", o.key_path));
  if (y.IsSequence() && trimmed.front() == '[') {
    Converter conv{kSetFile, ".", 0, 0};
    try {
      NodePtr n = conv.convert(y, set_loc, 0, o.key_path);
      std::vector<CaseNode*> stack{n.get()};
      while (!stack.empty()) {  // command-line values have no line numbers
        CaseNode* c = stack.back();
        stack.pop_back();
        c->loc = set_loc;
        for (auto& e : c->map) {
          e.key_loc = set_loc;
          stack.push_back(e.value.get());
        }
        for (auto& s : c->seq) stack.push_back(s.get());
      }
      return n;
    } catch (const YAML::Exception&) {
      return as_string(trimmed);
    }
  }
  return as_string(trimmed);
}

void apply_override(const NodePtr& root, const Override& o) {
  const Loc set_loc{kSetFile, 0, 0};
  const std::vector<std::string> segs = split_path(o.key_path);
  for (const auto& s : segs)
    if (s.empty()) fail_at(set_loc, o.key_path, "bad key path: empty name between dots");
  NodePtr value = override_value(o);
  CaseNode* cur = root.get();
  std::string prefix;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const bool last = i + 1 == segs.size();
    const std::string& seg = segs[i];
    if (cur->kind == CaseNode::Kind::kNull) cur->kind = CaseNode::Kind::kMap;  // "rotor:" empty
    if (cur->kind == CaseNode::Kind::kMap) {
      Entry* e = cur->find(seg);
      if (!e) {
        Entry ne;
        ne.key = seg;
        ne.key_loc = set_loc;
        if (last) {
          ne.value = value;
        } else {
          ne.value = std::make_shared<CaseNode>();
          ne.value->kind = CaseNode::Kind::kMap;
          ne.value->loc = set_loc;
          ne.value->base_dir = ".";
          ne.value->layer = 0;
        }
        cur->map.push_back(std::move(ne));
        e = &cur->map.back();
      } else if (last) {
        e->value = value;
      }
      cur = e->value.get();
    } else if (cur->kind == CaseNode::Kind::kSeq) {
      const std::size_t n = cur->seq.size();
      const std::string span = n == 0 ? "the list is empty" : fmt::format("indices 0 to {}", n - 1);
      std::size_t idx = 0;
      const auto [p, ec] = std::from_chars(seg.data(), seg.data() + seg.size(), idx);
      if (ec != std::errc() || p != seg.data() + seg.size())
        fail_at(set_loc, o.key_path,
                fmt::format("bad key path: '{}' is a list, so '{}' must be an element index ({})",
                            prefix, seg, span));
      if (idx >= n)
        fail_at(set_loc, o.key_path,
                fmt::format("bad key path: index {} is out of range for list '{}' ({})", idx,
                            prefix, span));
      if (last) cur->seq[idx] = value;
      cur = cur->seq[idx].get();
    } else {
      fail_at(set_loc, o.key_path,
              fmt::format("bad key path: '{}' is a value, not a section, so it has no key '{}'",
                          prefix, seg));
    }
    prefix = child_path(prefix, seg);
  }
}

}  // namespace

// ---- CaseFile ------------------------------------------------------------------------------

namespace {

// A step in the `understood` tree: an object key or a list index. (A json_pointer would turn
// a numeric key such as "99999999" into a huge array.)
struct Token {
  std::string key;
  std::size_t index = 0;
  bool is_index = false;
};

json& slot_at(json& root, const std::vector<Token>& path) {
  json* j = &root;
  for (const Token& t : path) {
    if (t.is_index) {
      if (!j->is_array()) *j = json::array();
      while (j->size() <= t.index) j->push_back(json::object());
      j = &(*j)[t.index];
    } else {
      if (!j->is_object()) *j = json::object();
      j = &(*j)[t.key];
    }
  }
  return *j;
}

std::vector<Token> plus(std::vector<Token> path, std::string_view key) {
  path.push_back(Token{std::string(key), 0, false});
  return path;
}

std::vector<Token> plus(std::vector<Token> path, std::size_t index) {
  path.push_back(Token{{}, index, true});
  return path;
}

}  // namespace

struct CaseFile::Impl {
  NodePtr root;
  Loc root_loc;
  json understood = json::object();

  struct SectionState {
    CaseNode* node = nullptr;  // null: the section is absent (all defaults apply)
    Loc anchor;                // where "missing key" errors point
    std::vector<Token> ptr;    // where values go in `understood`
    std::vector<std::string> asked;
  };
  std::map<std::string, SectionState> sections;

  SectionState& state(const std::string& path) { return sections.at(path); }
};

CaseFile::CaseFile() : impl_(std::make_unique<Impl>()) {}
CaseFile::~CaseFile() = default;

namespace {

std::shared_ptr<CaseFile> finish_load(std::shared_ptr<CaseFile> cf, NodePtr root, const Loc& start,
                                      const std::vector<Override>& overrides) {
  for (const auto& o : overrides) apply_override(root, o);
  auto& impl = cf->impl();
  impl.root = std::move(root);
  impl.root_loc = start;
  auto& st = impl.sections[""];
  st.node = impl.root.get();
  st.anchor = start;
  return cf;
}

}  // namespace

std::shared_ptr<CaseFile> CaseFile::load(const std::string& path,
                                         const std::vector<Override>& overrides) {
  const std::string text = read_file(path, Loc{}, "", path);
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  std::vector<ChainLink> chain{{path, identity_of(path)}};
  NodePtr root = load_tree(text, path, dir, chain);
  return finish_load(std::shared_ptr<CaseFile>(new CaseFile()), std::move(root), Loc{path, 1, 1},
                     overrides);
}

std::shared_ptr<CaseFile> CaseFile::load_string(const std::string& text, const std::string& name,
                                                const std::vector<Override>& overrides,
                                                const std::string& base_dir) {
  if (text.size() > kMaxFileBytes)
    fail_at(Loc{name, 0, 0}, "",
            fmt::format("larger than {} MiB, too large for a case file", kMaxFileBytes >> 20));
  // A name that is not a file cannot take part in a cycle; keep it distinct from real paths.
  std::vector<ChainLink> chain{{name, "\x01" + name}};
  NodePtr root = load_tree(text, name, base_dir.empty() ? "." : base_dir, chain);
  return finish_load(std::shared_ptr<CaseFile>(new CaseFile()), std::move(root), Loc{name, 1, 1},
                     overrides);
}

Section CaseFile::root() {
  return Section(shared_from_this(), "");
}

const json& CaseFile::understood() const {
  return impl_->understood;
}

namespace {

// Depth first, in file order (depth is bounded by kMaxDepth).
void check_read(const CaseFile::Impl& impl, const CaseNode& node, const std::string& path) {
  for (const auto& e : node.map) {
    const std::string p = child_path(path, e.key);
    if (!e.read && e.value->kind != CaseNode::Kind::kNull) {
      const auto sit = impl.sections.find(path);
      const auto hint =
          sit == impl.sections.end() ? std::nullopt : closest_match(e.key, sit->second.asked);
      fail_at(e.key_loc, p,
              hint ? fmt::format("unknown key; did you mean '{}'?", *hint) : "unknown key");
    }
    if (e.value->kind == CaseNode::Kind::kMap) check_read(impl, *e.value, p);
    if (e.value->kind == CaseNode::Kind::kSeq)
      for (std::size_t i = 0; i < e.value->seq.size(); ++i)
        if (e.value->seq[i]->kind == CaseNode::Kind::kMap)
          check_read(impl, *e.value->seq[i], child_path(p, std::to_string(i)));
  }
}

}  // namespace

void CaseFile::finish_all() const {
  check_read(*impl_, *impl_->root, "");
}

// ---- Section -------------------------------------------------------------------------------

namespace {

struct Lookup {
  CaseFile::Impl::SectionState* st;
  Entry* entry;  // null when the key is absent
  std::string key_path;
};

}  // namespace

Section::Section(std::shared_ptr<CaseFile> file, std::string path)
    : file_(std::move(file)), path_(std::move(path)) {}

const std::string& Section::path() const {
  return path_;
}

namespace {

Lookup look(CaseFile& cf, const std::string& path, std::string_view key) {
  auto& st = cf.impl().state(path);
  const std::string k(key);
  if (std::find(st.asked.begin(), st.asked.end(), k) == st.asked.end()) st.asked.push_back(k);
  Entry* e = st.node && st.node->kind == CaseNode::Kind::kMap ? st.node->find(key) : nullptr;
  if (e) e->read = true;
  return Lookup{&st, e, child_path(path, key)};
}

bool given(const Lookup& l) {
  return l.entry && l.entry->value->kind != CaseNode::Kind::kNull;
}

[[noreturn]] void fail_missing(const Lookup& l, const std::string& expected) {
  if (l.entry)  // "key:" with nothing after it
    fail_at(l.entry->value->loc, l.key_path,
            fmt::format("required key has no value (expected {})", expected));
  fail_at(l.st->anchor, l.key_path, fmt::format("required key is missing (expected {})", expected));
}

void record(CaseFile& cf, const Lookup& l, std::string_view key, json value) {
  json& section = slot_at(cf.impl().understood, l.st->ptr);
  if (!section.is_object()) section = json::object();
  section[std::string(key)] = std::move(value);
}

const CaseNode& scalar_or_fail(const Lookup& l, const std::string& expected) {
  const CaseNode& v = *l.entry->value;
  if (v.kind != CaseNode::Kind::kScalar)
    fail_at(v.loc, l.key_path, fmt::format("expected {}, got {}", expected, what_is(v)));
  return v;
}

// Converts one scalar node to SI, turning UnitError into located messages.
double quantity_of(const CaseNode& v, const std::string& key_path, std::string_view si_unit,
                   const std::string& expected) {
  if (v.kind != CaseNode::Kind::kScalar)
    fail_at(v.loc, key_path, fmt::format("expected {}, got {}", expected, what_is(v)));
  try {
    return units::to_si(v.scalar, si_unit);
  } catch (const UnitError& e) {
    switch (e.kind()) {
      case UnitError::Kind::kNotFinite:
        fail_at(v.loc, key_path, fmt::format("must be a finite number, got {}", quote(v.scalar)));
      case UnitError::Kind::kWrongDimension:
        fail_at(v.loc, key_path,
                fmt::format("expected {}, got {} (dimension {})", expected, quote(v.scalar),
                            e.got_dimension()));
      case UnitError::Kind::kUnknownUnit:
        fail_at(v.loc, key_path,
                fmt::format("expected {}, got {} (unknown unit {})", expected, quote(v.scalar),
                            quote(units::split(v.scalar).unit)));
      case UnitError::Kind::kSyntax:
        fail_at(v.loc, key_path, fmt::format("expected {}, got {}", expected, quote(v.scalar)));
      case UnitError::Kind::kBadTarget:
        break;
    }
    fail_at(v.loc, key_path, e.detail());
  }
}

// A bare number (no unit) from a scalar node; `expected` describes what was wanted.
double bare_number_of(const CaseNode& v, const std::string& key_path, const std::string& expected,
                      bool allow_percent) {
  if (v.kind != CaseNode::Kind::kScalar)
    fail_at(v.loc, key_path, fmt::format("expected {}, got {}", expected, what_is(v)));
  units::SplitQuantity q;
  try {
    q = units::split(v.scalar);
  } catch (const UnitError& e) {
    if (e.kind() == UnitError::Kind::kNotFinite)
      fail_at(v.loc, key_path, fmt::format("must be a finite number, got {}", quote(v.scalar)));
    fail_at(v.loc, key_path, fmt::format("expected {}, got {}", expected, quote(v.scalar)));
  }
  if (q.unit.empty()) return q.value;
  if (allow_percent && q.unit == "%") return q.value / 100.0;
  fail_at(v.loc, key_path,
          fmt::format("expected {} without a unit, got {}", expected, quote(v.scalar)));
}

const std::string kAngleExpected = "an angle (e.g. \"8 deg\" or \"0.14 rad\")";

}  // namespace

// A key written with no value ("mu:" or "mu: null") counts as absent, so that an overlay
// can remove a value it inherits through `extends` (docs/case-files.md).
bool Section::has(std::string_view key) const {
  return given(look(*file_, path_, key));
}

std::vector<std::string> Section::keys() const {
  auto& st = file_->impl().state(path_);
  std::vector<std::string> out;
  if (st.node)
    for (const auto& e : st.node->map) out.push_back(e.key);
  return out;
}

Section Section::section(std::string_view key, bool required) const {
  Lookup l = look(*file_, path_, key);
  CaseNode* node = nullptr;
  Loc anchor = l.st->anchor;
  if (l.entry) {
    anchor = l.entry->key_loc;
    CaseNode& v = *l.entry->value;
    if (v.kind == CaseNode::Kind::kMap) {
      node = &v;
    } else if (v.kind != CaseNode::Kind::kNull) {
      fail_at(
          v.loc, l.key_path,
          fmt::format("expected a section (keys with values, one per line), got {}", what_is(v)));
    }
  }
  if (!node && required) {
    if (l.entry) fail_at(anchor, l.key_path, "required section is empty");
    fail_at(anchor, l.key_path, "required section is missing");
  }
  auto& impl = file_->impl();
  std::vector<Token> ptr = plus(l.st->ptr, key);
  auto& st = impl.sections[l.key_path];
  st.node = node;
  st.anchor = anchor;
  st.ptr = ptr;
  json& slot = slot_at(impl.understood, ptr);
  if (!slot.is_object()) slot = json::object();
  return Section(file_, l.key_path);
}

std::vector<Section> Section::section_list(std::string_view key, bool required) const {
  Lookup l = look(*file_, path_, key);
  std::vector<Section> out;
  if (!given(l)) {
    if (required) fail_missing(l, "a list of sections");
    return out;
  }
  CaseNode& v = *l.entry->value;
  if (v.kind != CaseNode::Kind::kSeq)
    fail_at(v.loc, l.key_path,
            fmt::format("expected a list of sections (each entry starting with '- '), got {}",
                        what_is(v)));
  auto& impl = file_->impl();
  const std::vector<Token> list_ptr = plus(l.st->ptr, key);
  slot_at(impl.understood, list_ptr) = json::array();
  for (std::size_t i = 0; i < v.seq.size(); ++i) {
    CaseNode& el = *v.seq[i];
    const std::string p = child_path(l.key_path, std::to_string(i));
    if (el.kind != CaseNode::Kind::kMap && el.kind != CaseNode::Kind::kNull)
      fail_at(el.loc, p, fmt::format("expected a section (keys with values), got {}", what_is(el)));
    auto& st = impl.sections[p];
    st.node = el.kind == CaseNode::Kind::kMap ? &el : nullptr;
    st.anchor = el.loc;
    st.ptr = plus(list_ptr, i);
    slot_at(impl.understood, st.ptr) = json::object();
    out.push_back(Section(file_, p));
  }
  return out;
}

double Section::quantity(std::string_view key, std::string_view si_unit, Range range,
                         std::optional<double> default_si) const {
  Lookup l = look(*file_, path_, key);
  const std::string expected = describe_quantity(si_unit);
  double v = 0.0;
  if (!given(l)) {
    if (!default_si) fail_missing(l, expected);
    v = *default_si;
  } else {
    const CaseNode& n = *l.entry->value;
    v = quantity_of(n, l.key_path, si_unit, expected);
    check_range(v, range, si_unit, n.loc, l.key_path);
  }
  record(*file_, l, key, v);
  return v;
}

std::optional<double> Section::optional_quantity(std::string_view key, std::string_view si_unit,
                                                 Range range) const {
  if (!given(look(*file_, path_, key))) return std::nullopt;
  return quantity(key, si_unit, range);
}

std::vector<double> Section::quantity_list(std::string_view key, std::string_view si_unit,
                                           Range range, bool required) const {
  Lookup l = look(*file_, path_, key);
  const std::string expected = describe_quantity(si_unit);
  std::vector<double> out;
  if (!given(l)) {
    if (required) fail_missing(l, "a list of values, each " + expected);
    return out;
  }
  const CaseNode& v = *l.entry->value;
  if (v.kind != CaseNode::Kind::kSeq)
    fail_at(v.loc, l.key_path,
            fmt::format("expected a list (e.g. [1, 2, 3]) of values, each {}, got {}", expected,
                        what_is(v)));
  json arr = json::array();
  for (std::size_t i = 0; i < v.seq.size(); ++i) {
    const std::string p = child_path(l.key_path, std::to_string(i));
    const double x = quantity_of(*v.seq[i], p, si_unit, expected);
    check_range(x, range, si_unit, v.seq[i]->loc, p);
    out.push_back(x);
    arr.push_back(x);
  }
  record(*file_, l, key, std::move(arr));
  return out;
}

double Section::angle(std::string_view key, Range range_rad,
                      std::optional<double> default_rad) const {
  const std::string k(key);
  const Lookup plain = look(*file_, path_, k);
  const Lookup deg = look(*file_, path_, k + "_deg");
  const Lookup rad = look(*file_, path_, k + "_rad");
  const Lookup* forms[] = {&plain, &deg, &rad};
  // The most derived layer wins (--set over the case file over the file it extends), so an
  // overlay may write `twist_deg:` where its base wrote `twist:`; two forms in one layer are
  // an error.
  const Lookup* chosen = nullptr;
  for (const Lookup* f : forms) {
    if (!given(*f)) continue;
    if (chosen && chosen->entry->value->layer == f->entry->value->layer)
      fail_at(f->entry->key_loc, f->key_path,
              fmt::format("the angle is given twice: '{}' and '{}'; keep one", chosen->entry->key,
                          f->entry->key));
    if (!chosen || f->entry->value->layer < chosen->entry->value->layer) chosen = f;
  }
  double v = 0.0;
  if (!chosen) {
    if (!default_rad) {
      const Lookup& where = plain.entry ? plain : deg.entry ? deg : rad.entry ? rad : plain;
      fail_missing(where, fmt::format("{}, or a bare number under '{}_deg' or '{}_rad'",
                                      kAngleExpected, k, k));
    }
    v = *default_rad;
  } else {
    const CaseNode& n = *chosen->entry->value;
    if (chosen == &plain) {
      const CaseNode& s = scalar_or_fail(plain, kAngleExpected);
      bool bare = false;
      try {
        bare = !units::has_unit(s.scalar);
      } catch (const UnitError&) {
        bare = false;  // malformed: quantity_of reports it
      }
      if (bare)
        fail_at(s.loc, plain.key_path,
                fmt::format("an angle needs a unit: write \"{0} deg\" or \"{0} rad\", or use the "
                            "key '{1}_deg' or '{1}_rad' for a bare number",
                            s.scalar, k));
      v = quantity_of(s, plain.key_path, "rad", kAngleExpected);
    } else if (chosen == &deg) {
      v = bare_number_of(n, deg.key_path, "a number of degrees", false) * std::numbers::pi / 180.0;
    } else {
      v = bare_number_of(n, rad.key_path, "a number of radians", false);
    }
    check_range(v, range_rad, "rad", n.loc, chosen->key_path);
  }
  record(*file_, plain, key, v);
  return v;
}

std::optional<double> Section::optional_angle(std::string_view key, Range range_rad) const {
  const std::string k(key);
  const bool any = given(look(*file_, path_, k)) || given(look(*file_, path_, k + "_deg")) ||
                   given(look(*file_, path_, k + "_rad"));
  if (!any) return std::nullopt;
  return angle(key, range_rad);
}

double Section::number(std::string_view key, Range range,
                       std::optional<double> default_value) const {
  Lookup l = look(*file_, path_, key);
  const std::string expected = "a number (e.g. \"0.3\" or \"30 %\")";
  double v = 0.0;
  if (!given(l)) {
    if (!default_value) fail_missing(l, expected);
    v = *default_value;
  } else {
    const CaseNode& n = *l.entry->value;
    v = bare_number_of(n, l.key_path, "a number", true);
    check_range(v, range, "1", n.loc, l.key_path);
  }
  record(*file_, l, key, v);
  return v;
}

int Section::integer(std::string_view key, int min, int max,
                     std::optional<int> default_value) const {
  Lookup l = look(*file_, path_, key);
  const std::string expected = fmt::format("a whole number from {} to {}", min, max);
  int v = 0;
  if (!given(l)) {
    if (!default_value) fail_missing(l, expected);
    v = *default_value;
  } else {
    const CaseNode& n = scalar_or_fail(l, expected);
    std::string_view t = n.scalar;
    while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
    while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    long long x = 0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
    if (ec == std::errc::result_out_of_range ||
        (ec == std::errc() && p == t.data() + t.size() && (x < min || x > max)))
      fail_at(n.loc, l.key_path,
              fmt::format("must be from {} to {}, got {}", min, max, quote(n.scalar)));
    if (ec != std::errc() || p != t.data() + t.size())
      fail_at(n.loc, l.key_path, fmt::format("expected {}, got {}", expected, quote(n.scalar)));
    v = static_cast<int>(x);
  }
  record(*file_, l, key, v);
  return v;
}

bool Section::boolean(std::string_view key, std::optional<bool> default_value) const {
  Lookup l = look(*file_, path_, key);
  const std::string expected = "true or false";
  bool v = false;
  if (!given(l)) {
    if (!default_value) fail_missing(l, expected);
    v = *default_value;
  } else {
    const CaseNode& n = scalar_or_fail(l, expected);
    std::string t = n.scalar;
    for (char& c : t)
      if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (t == "true" || t == "yes" || t == "on") {
      v = true;
    } else if (t == "false" || t == "no" || t == "off") {
      v = false;
    } else {
      fail_at(n.loc, l.key_path, fmt::format("expected {}, got {}", expected, quote(n.scalar)));
    }
  }
  record(*file_, l, key, v);
  return v;
}

std::string Section::string(std::string_view key, std::optional<std::string> default_value) const {
  Lookup l = look(*file_, path_, key);
  std::string v;
  if (!given(l)) {
    if (!default_value) fail_missing(l, "a text");
    v = *default_value;
  } else {
    v = scalar_or_fail(l, "a text").scalar;
  }
  record(*file_, l, key, v);
  return v;
}

std::string Section::choice(std::string_view key, const std::vector<std::string>& allowed,
                            std::optional<std::string> default_value) const {
  Lookup l = look(*file_, path_, key);
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "'" : ", '") + a + "'";
  const std::string expected = "one of " + list;
  std::string v;
  if (!given(l)) {
    if (!default_value) fail_missing(l, expected);
    v = *default_value;
  } else {
    const CaseNode& n = scalar_or_fail(l, expected);
    v = n.scalar;
    if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      const auto hint = closest_match(v, allowed);
      fail_at(n.loc, l.key_path,
              fmt::format("expected {}, got {}{}", expected, quote(v),
                          hint ? fmt::format("; did you mean '{}'?", *hint) : ""));
    }
  }
  record(*file_, l, key, v);
  return v;
}

std::vector<std::string> Section::string_list(std::string_view key, bool required) const {
  Lookup l = look(*file_, path_, key);
  std::vector<std::string> out;
  if (!given(l)) {
    if (required) fail_missing(l, "a list of texts");
    return out;
  }
  const CaseNode& v = *l.entry->value;
  if (v.kind == CaseNode::Kind::kScalar) {
    out.push_back(v.scalar);
  } else if (v.kind == CaseNode::Kind::kSeq) {
    for (std::size_t i = 0; i < v.seq.size(); ++i) {
      const CaseNode& el = *v.seq[i];
      if (el.kind != CaseNode::Kind::kScalar)
        fail_at(el.loc, child_path(l.key_path, std::to_string(i)),
                fmt::format("expected a text, got {}", what_is(el)));
      out.push_back(el.scalar);
    }
  } else {
    fail_at(v.loc, l.key_path, fmt::format("expected a list of texts, got {}", what_is(v)));
  }
  record(*file_, l, key, out);
  return out;
}

std::string Section::path_to_file(std::string_view key, bool required) const {
  Lookup l = look(*file_, path_, key);
  if (!given(l)) {
    if (required) fail_missing(l, "a file name");
    return {};
  }
  const CaseNode& n = scalar_or_fail(l, "a file name");
  const fs::path p(n.scalar);
  const std::string resolved = p.is_absolute()
                                   ? p.lexically_normal().string()
                                   : (fs::path(n.base_dir) / p).lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec))
    fail_at(n.loc, l.key_path,
            fmt::format("file {} not found (looked for '{}')", quote(n.scalar), resolved));
  record(*file_, l, key, resolved);
  return resolved;
}

SourceLocation Section::location(std::string_view key) const {
  auto& st = file_->impl().state(path_);
  Loc loc = st.anchor;
  if (!key.empty() && st.node && st.node->kind == CaseNode::Kind::kMap) {
    if (Entry* e = st.node->find(key)) loc = e->value->loc;
  }
  return SourceLocation{loc.file, loc.line, loc.column,
                        key.empty() ? path_ : child_path(path_, key)};
}

void Section::fail(std::string_view key, const std::string& what_expected) const {
  throw InputError(location(key), what_expected);
}

void Section::finish() const {
  auto& st = file_->impl().state(path_);
  if (!st.node) return;
  for (const auto& e : st.node->map) {
    // A key with no value removes a value (usually an inherited one): it is absent, not
    // unknown (docs/case-files.md, "Removing an inherited value").
    if (e.read || e.value->kind == CaseNode::Kind::kNull) continue;
    const auto hint = closest_match(e.key, st.asked);
    std::string detail;
    if (hint) {
      detail = fmt::format("unknown key; did you mean '{}'?", *hint);
    } else if (st.asked.empty()) {
      detail = "unknown key (this section takes no keys)";
    } else {
      std::string known;
      for (const auto& a : st.asked) known += (known.empty() ? "" : ", ") + a;
      detail = fmt::format("unknown key (known keys here: {})", known);
    }
    fail_at(e.key_loc, child_path(path_, e.key), detail);
  }
}

Override parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  const Loc set_loc{kSetFile, 0, 0};
  if (eq == std::string::npos)
    fail_at(set_loc, "", fmt::format("expected key.path=value, got {}", quote(text)));
  std::string key = text.substr(0, eq);
  while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.pop_back();
  while (!key.empty() && (key.front() == ' ' || key.front() == '\t')) key.erase(0, 1);
  if (key.empty())
    fail_at(set_loc, "", fmt::format("expected key.path=value, got {} (no key)", quote(text)));
  return Override{key, text.substr(eq + 1)};
}

}  // namespace rotordyn::io
