#include "taskgrasp/grammar/value.h"

#include "taskgrasp/grammar/utf8.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <optional>
#include <map>
#include <sstream>
#include <unordered_map>

namespace taskgrasp::grammar {

namespace {
// The length of the well-formed UTF-8 character at s[i], or 0 (RFC 3629, table 3-7 of Unicode).
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the second byte's range
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // overlong
    if (c == 0xED) hi = 0x9F;  // surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;  // overlong
    if (c == 0xF4) hi = 0x8F;  // past U+10FFFF
  } else
    return 0;
  if (i + n > s.size() || b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}
}  // namespace

std::size_t invalid_utf8_at(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_length(s, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

std::string escape_invalid_utf8(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    if (const std::size_t n = utf8_length(s, i)) {
      out.append(s.substr(i, n));
      i += n;
    } else {
      static const char kHex[] = "0123456789ABCDEF";
      const auto c = static_cast<unsigned char>(s[i++]);
      out += {'\\', 'x', kHex[c >> 4], kHex[c & 15]};
    }
  }
  return out;
}

const Value* Value::find(std::string_view key) const {
  for (const auto& e : entries)
    if (e.key == key) return &e.value;
  return nullptr;
}

Value* Value::find(std::string_view key) {
  for (auto& e : entries)
    if (e.key == key) return &e.value;
  return nullptr;
}

void Value::erase(std::string_view key) {
  std::erase_if(entries, [&](const Entry& e) { return e.key == key; });
}

const char* Value::kind_name() const {
  switch (kind) {
    case Kind::kNull: return "nothing";
    case Kind::kScalar: return "a scalar";
    case Kind::kSequence: return "a list";
    case Kind::kMap: return "a map";
  }
  return "?";
}

Value Value::scalar(std::string text, SourceLocation where) {
  Value v;
  v.kind = Kind::kScalar;
  v.text = std::move(text);
  v.where = std::move(where);
  return v;
}

namespace {

constexpr int kMaxDepth = 128;
constexpr long kMaxNodes = 2'000'000;  // guards against alias bombs

// An alias repeats its anchor's nodes, each with the anchor's position; a bomb repeats some
// position exponentially often. Counting expansions per position stops one long before the
// 2 million nodes (about 600 MB of values) at which kMaxNodes would.
constexpr int kMaxExpansionsPerPosition = 10'000;

std::uint64_t position_key(const YAML::Mark& m) { return static_cast<std::uint64_t>(m.line) << 32 | static_cast<std::uint32_t>(m.column); }

// The aliases of a text, from its parser events: a yaml-cpp node an alias repeats is the
// anchor's node, which knows only the anchor's place. By the position of the anchored node,
// the places of the aliases to it, in the order written.
struct AliasEvents : YAML::EventHandler {
  std::map<YAML::anchor_t, std::uint64_t> anchored;  // anchor -> position of its node
  std::map<std::uint64_t, std::deque<YAML::Mark>> aliases;
  void anchor(const YAML::Mark& m, YAML::anchor_t a) {
    if (a != YAML::NullAnchor) anchored[a] = position_key(m);
  }
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override { anchor(m, a); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t a) override {
    if (const auto it = anchored.find(a); it != anchored.end()) aliases[it->second].push_back(m);
  }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a, const std::string&) override { anchor(m, a); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override { anchor(m, a); }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override { anchor(m, a); }
  void OnMapEnd() override {}
};

struct Converter {
  const std::string& file;
  long nodes = 0;
  std::unordered_map<std::uint64_t, int> expansions;  ///< conversions per position (line << 32 | column)
  /// The aliases not yet met (AliasEvents::aliases); empty for a text without any.
  std::map<std::uint64_t, std::deque<YAML::Mark>> aliases;
  std::unordered_map<std::uint64_t, int> visits;  ///< values met per position, while aliases are tracked (not keys:
                                                  ///< a block map and its first key share a position)
  int repeating = 0;                              ///< > 0 inside a repeated node: its aliases were met with it

  SourceLocation at(const YAML::Mark& m) const {
    if (m.is_null()) return {file, 0, 0};
    return {file, m.line + 1, m.column + 1};
  }

  // A node met again is an alias of it (or inside one); the outermost such meeting is the next
  // alias written to it, whose place it returns. nullopt for a node met the first time.
  std::optional<YAML::Mark> repeated(const YAML::Node& node) {
    const YAML::Mark m = node.Mark();
    if (aliases.empty() || m.is_null() || ++visits[position_key(m)] == 1) return std::nullopt;
    YAML::Mark alias;
    if (repeating == 0)
      if (const auto it = aliases.find(position_key(m)); it != aliases.end() && !it->second.empty()) {
        alias = it->second.front();
        it->second.pop_front();
      }
    return alias;
  }

  Value convert(const YAML::Node& node, int depth) {
    if (++nodes > kMaxNodes) throw SpecError(at(node.Mark()), "document too large (alias expansion?)");
    if (const YAML::Mark m = node.Mark(); !m.is_null() && ++expansions[position_key(m)] > kMaxExpansionsPerPosition)
      throw SpecError(at(m), "document too large: aliases repeat this value more than " + std::to_string(kMaxExpansionsPerPosition) +
                                 " times");
    if (depth > kMaxDepth) throw SpecError(at(node.Mark()), "document nested too deeply");
    Value v;
    v.where = at(node.Mark());
    const std::optional<YAML::Mark> alias = repeated(node);
    if (alias && !alias->is_null()) v.alias = at(*alias);
    struct Repeating {
      int& depth;
      bool on;
      ~Repeating() { depth -= on; }
    } inside{repeating, alias.has_value()};
    repeating += inside.on;
    switch (node.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null:
        v.kind = Value::Kind::kNull;
        break;
      case YAML::NodeType::Scalar:
        v.kind = Value::Kind::kScalar;
        v.text = node.Scalar();
        v.quoted = node.Tag() == "!";
        break;
      case YAML::NodeType::Sequence:
        v.kind = Value::Kind::kSequence;
        for (const auto& item : node) v.items.push_back(convert(item, depth + 1));
        break;
      case YAML::NodeType::Map: {
        v.kind = Value::Kind::kMap;
        std::map<std::string, SourceLocation> seen;
        for (const auto& kv : node) {
          const SourceLocation kw = at(kv.first.Mark());
          if (!kv.first.IsScalar()) throw SpecError(kw, "map keys must be plain names");
          const std::string key = kv.first.Scalar();
          // yaml-cpp reads `<<: *base` as a key named "<<"; its keys would then be unknown ones,
          // and those of the base missing: one mistake, said once, here.
          if (key == "<<" && kv.first.Tag() == "?")
            throw SpecError(kw, "YAML merge keys (<<) are not supported: write the keys out (an alias may still repeat a "
                                "whole value, as in control_points: *points; or make the value a parameter, \"${points}\")");
          if (auto it = seen.find(key); it != seen.end())
            throw SpecError(kw, "duplicate key '" + key + "' (first given at " + it->second.str() + ")");
          seen.emplace(key, kw);
          v.entries.push_back({key, kw, convert(kv.second, depth + 1)});
        }
        break;
      }
    }
    return v;
  }
};

// 1-based column of a tab in the leading whitespace of 1-based line `line`, or 0.
// Line `line` (from 1) of `text`, without its line break; empty past the end.
std::string_view line_of(std::string_view text, int line) {
  std::size_t pos = 0;
  for (int l = 1; l < line; ++l) {
    pos = text.find('\n', pos);
    if (pos == std::string_view::npos) return {};
    ++pos;
  }
  return text.substr(pos, text.find('\n', pos) - pos);
}

// Byte `offset` of `text` as a place in `file`: its 1-based line and column, the column in
// characters, as an editor counts them.
SourceLocation location_of(std::string_view text, std::size_t offset, const std::string& file) {
  const std::size_t line_start = offset == 0 ? std::string_view::npos : text.rfind('\n', offset - 1);
  const std::size_t from = line_start == std::string_view::npos ? 0 : line_start + 1;
  int column = 1;
  for (std::size_t k = from; k < offset; ++k) column += (static_cast<unsigned char>(text[k]) & 0xC0) != 0x80;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
  return {file, line, column};
}

// The offset of the flow bracket `open` ('[' or '{') left unclosed at the end of `text`,
// innermost; npos if none. Quoted scalars and comments are skipped.
std::size_t unclosed_bracket(std::string_view text, char open) {
  std::vector<std::size_t> stack;  // offsets of the open brackets
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
    } else if (c == '\'' && (i == 0 || std::string_view(" \t\n[{,:").find(text[i - 1]) != std::string_view::npos)) {
      for (++i; i < text.size(); ++i) {
        if (text[i] != '\'') continue;
        if (i + 1 < text.size() && text[i + 1] == '\'') ++i;  // '' is a quote inside
        else break;
      }
    } else if (c == '[' || c == '{') {
      stack.push_back(i);
    } else if ((c == ']' || c == '}') && !stack.empty()) {
      stack.pop_back();
    }
  }
  for (auto it = stack.rbegin(); it != stack.rend(); ++it)
    if (text[*it] == open) return *it;
  return std::string_view::npos;
}

int tab_in_indentation(std::string_view text, int line) {
  const std::string_view l = line_of(text, line);
  for (std::size_t i = 0; i < l.size() && (l[i] == ' ' || l[i] == '\t'); ++i)
    if (l[i] == '\t') return static_cast<int>(i) + 1;
  return 0;
}

// Parser events of one document: where it starts, and whether it holds anything (an empty
// document, as after a trailing `---`, is a single null).
struct DocumentEvents : YAML::EventHandler {
  bool started = false;
  YAML::Mark start;
  bool null_only = true;
  void OnDocumentStart(const YAML::Mark& mark) override {
    started = true;
    start = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { content(); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override { content(); }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { content(); }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { content(); }
  void OnMapEnd() override {}
  void content() { null_only = false; }
};

// yaml-cpp's Load reads the first document of a stream and drops the rest without a word: a
// spec file holds one document, so a second one (after `---`, or after `...` and more text) is
// an error at its start, whatever it holds. A leading `---` and a trailing `...` start and end
// the one document.
void reject_second_document(std::string_view text, const std::string& file) {
  // A second document needs a line that starts with `---` or `...`; without one, the file is
  // not parsed a second time.
  bool marker = false;
  for (std::size_t pos = 0; pos < text.size() && !marker; pos = text.find('\n', pos) + 1) {
    const std::string_view l = text.substr(pos, 3);
    marker = l == "---" || l == "...";
    if (text.find('\n', pos) == std::string_view::npos) break;
  }
  if (!marker) return;
  std::istringstream in{std::string(text)};
  YAML::Parser parser(in);
  DocumentEvents first, second;
  try {
    if (!parser.HandleNextDocument(first) || !parser.HandleNextDocument(second)) return;
  } catch (const YAML::Exception&) {
    // The first document parsed already (by Load), so a syntax error here is in the second,
    // which started at second.start.
    if (!second.started) return;
  }
  const SourceLocation where{file, second.start.line + 1, second.start.column + 1};
  if (second.null_only)
    throw SpecError(where, "a spec file holds one document; a second, empty one starts here (remove this '---')");
  throw SpecError(where, "a spec file holds one document; a second one starts here (split it into its own file)");
}

}  // namespace

Value parse_yaml(std::string_view text, const std::string& file) {
  // YAML is UTF-8 (or UTF-16/32 with a byte order mark, which no editor writes unasked); any
  // other byte reached a JSON artefact and crashed it (a Latin-1 name: exit 70).
  if (const std::size_t at = invalid_utf8_at(text); at != std::string_view::npos) {
    static const char kHex[] = "0123456789ABCDEF";
    const auto c = static_cast<unsigned char>(text[at]);
    throw SpecError(location_of(text, at, file), std::string("not UTF-8: byte 0x") + kHex[c >> 4] + kHex[c & 15] +
                                              " here does not begin a UTF-8 character (a spec file is YAML, which is UTF-8; save it as UTF-8)");
  }
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    SourceLocation where{file, e.mark.is_null() ? 1 : e.mark.line + 1, e.mark.is_null() ? 1 : e.mark.column + 1};
    // yaml-cpp's messages name the parser state; add the usual cause where it is clear.
    for (int line : {where.line, where.line - 1}) {
      if (const int col = line > 0 ? tab_in_indentation(text, line) : 0) {
        throw SpecError({file, line, col}, "YAML syntax: tab character in indentation (indent with spaces)");
      }
    }
    std::string msg = e.msg;
    // An unquoted ${...} inside [...] or {...}: its braces are flow characters.
    const std::string_view bad_line = line_of(text, where.line);
    bool unquoted_template = false;  // a ${ that does not open a quoted scalar
    for (std::size_t k = bad_line.find("${"); k != std::string_view::npos; k = bad_line.find("${", k + 2))
      if (k == 0 || (bad_line[k - 1] != '"' && bad_line[k - 1] != '\'')) unquoted_template = true;
    if (unquoted_template && (msg == "end of sequence flow not found" || msg == "end of map flow not found"))
      msg += " (inside [...] and {...}, quote a template: \"${...}\", since { and } are flow characters)";
    else if (msg == "end of sequence flow not found" || msg == "end of map flow not found") {
      // Told at the bracket left open, where yaml-cpp names the place it gave up (a line on).
      const bool sequence = msg == "end of sequence flow not found";
      if (const std::size_t at = unclosed_bracket(text, sequence ? '[' : '{'); at != std::string_view::npos) where = location_of(text, at, file);
      msg = sequence ? "this '[' is not closed by ']'" : "this '{' is not closed by '}'";
    }
    else if (msg == "end of sequence not found" || msg == "end of map not found") msg += " (check the indentation)";
    throw SpecError(where, "YAML syntax: " + msg);
  }
  reject_second_document(text, file);
  Converter c{file, 0, {}, {}, {}, 0};
  // Aliases need an anchor (&) and an asterisk; only then is the text parsed for their places.
  if (text.find('&') != std::string_view::npos && text.find('*') != std::string_view::npos) {
    std::istringstream in{std::string(text)};
    YAML::Parser parser(in);
    AliasEvents events;
    try {
      parser.HandleNextDocument(events);
      c.aliases = std::move(events.aliases);
    } catch (const YAML::Exception&) {  // parsed once already: no alias places, then
    }
  }
  try {
    return c.convert(root, 0);
  } catch (const YAML::Exception& e) {
    throw SpecError({file, e.mark.line + 1, e.mark.column + 1}, "YAML: " + e.msg);
  }
}

}  // namespace taskgrasp::grammar
