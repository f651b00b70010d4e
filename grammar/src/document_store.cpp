#include "document_store.h"

#include "taskgrasp/grammar/expression.h"
#include "taskgrasp/grammar/file_digest.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

namespace taskgrasp::grammar::detail {
namespace fs = std::filesystem;

namespace {

bool all_named_maps(const Value& seq) {
  if (!seq.is_sequence() || seq.items.empty()) return false;
  for (const auto& item : seq.items) {
    const Value* n = item.is_map() ? item.find("name") : nullptr;
    if (!n || !n->is_scalar()) return false;
  }
  return true;
}

}  // namespace

Units read_units(const Value& doc) {
  Units u;
  const Value* units = doc.find("units");
  if (!units) return u;
  if (!units->is_map()) throw SpecError(units->where, "'units' must be a map like {length: mm, angle: deg}");
  for (const auto& e : units->entries) {
    if (!e.value.is_scalar()) throw SpecError(e.value.where, "unit must be a name");
    const std::string& t = e.value.text;
    if (e.key == "length") {
      if (t == "mm") u.to_mm = 1.0;
      else if (t == "cm") u.to_mm = 10.0;
      else if (t == "m") u.to_mm = 1000.0;
      else throw SpecError(e.value.where, "unknown length unit '" + t + "' (use mm, cm or m)");
    } else if (e.key == "angle") {
      if (t == "deg") u.to_rad = 3.14159265358979323846 / 180.0;
      else if (t == "rad") u.to_rad = 1.0;
      else throw SpecError(e.value.where, "unknown angle unit '" + t + "' (use deg or rad)");
    } else {
      std::string hint = closest_match(e.key, {"length", "angle"});
      throw SpecError(e.key_where, "unknown unit kind '" + e.key + "'" +
                                       (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
  }
  return u;
}

namespace {

// ---- templates ------------------------------------------------------------------------------

// Upper bound on the values that template expansion may create (`for:` copies and whole-value
// `${path}` replacements), so that small inputs cannot expand into gigabytes.
constexpr long kMaxExpandedNodes = 2'000'000;
// Upper bound on files open at once through `use:` and references (a stack of recursive loads).
constexpr std::size_t kMaxReferenceDepth = 200;

long node_count(const Value& v) {
  long n = 1;
  for (const auto& item : v.items) n += node_count(item);
  for (const auto& e : v.entries) n += node_count(e.value);
  return n;
}

struct Scope;
void substitute(Value& v, Scope& scope);

bool contains_template(const Value& v) {
  if (v.is_scalar()) return v.text.find("${") != std::string::npos;
  for (const auto& item : v.items)
    if (contains_template(item)) return true;
  for (const auto& e : v.entries)
    if (contains_template(e.value)) return true;
  return false;
}

struct Scope {
  const Value* parameters = nullptr;  // map
  std::vector<std::pair<std::string, double>> loop;
  long expanded = 0;                  // nodes created by expansion so far
  std::vector<std::string> resolving;  // parameters whose own templates are being expanded
  std::map<std::string, Value> resolved_cache;  // expanded parameter values (parameters never change)

  void charge(long nodes, const SourceLocation& where) {
    expanded += nodes;
    if (expanded > kMaxExpandedNodes)
      throw SpecError(where, "template expansion creates too many values (more than " +
                                 std::to_string(kMaxExpandedNodes) + ")");
  }
  bool is_loop(const std::string& name) const {
    for (const auto& l : loop)
      if (l.first == name) return true;
    return false;
  }

  const Value* find_value(const std::string& path) const {
    if (!parameters) return nullptr;
    const Value* v = parameters;
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = path.find('.', start);
      const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (!v->is_map()) return nullptr;
      v = v->find(part);
      if (!v) return nullptr;
      if (dot == std::string::npos) return v;
      start = dot + 1;
    }
  }
  /// The parameter at `path` (not a loop variable) with the templates in its own value expanded:
  /// defaults and `with:` arguments may be expressions of other parameters. Errors in them are
  /// reported where they were written; `use` is where the parameter is used, for cycles.
  std::optional<Value> resolved(const std::string& path, const SourceLocation& use) {
    if (is_loop(path)) return std::nullopt;
    const Value* p = find_value(path);
    if (!p) return std::nullopt;
    if (!contains_template(*p)) return *p;
    // Memoised: a chain of parameters each using the previous one twice would otherwise take
    // exponential time.
    if (const auto hit = resolved_cache.find(path); hit != resolved_cache.end()) return hit->second;
    // A cycle is reported at the value of the parameter it names, where it starts: the message
    // and its place then agree (not at the use that closes it, in another parameter's value).
    if (const auto it = std::find(resolving.begin(), resolving.end(), path); it != resolving.end()) {
      std::string cycle;
      for (auto c = it; c != resolving.end(); ++c) cycle += *c + " -> ";
      throw SpecError(p->where, "parameter '" + path + "' is defined in terms of itself (" + cycle + path + ")");
    }
    if (resolving.size() > 64) throw SpecError(use, "parameters refer to each other too deeply");
    Value copy = *p;
    // A parameter's value sees the parameters, not the loop variables around the place of use.
    // Restored however the expansion ends: the scope is used again after an error.
    struct Inside {
      Scope& scope;
      std::vector<std::pair<std::string, double>> outer_loop;
      Inside(Scope& s, const std::string& path) : scope(s) {
        outer_loop.swap(scope.loop);
        scope.resolving.push_back(path);
      }
      ~Inside() {
        scope.resolving.pop_back();
        scope.loop.swap(outer_loop);
      }
    };
    {
      Inside inside(*this, path);
      substitute(copy, *this);
    }
    resolved_cache.emplace(path, copy);
    return copy;
  }
  /// The names an expression here may use, for a "did you mean": the loop variables and every
  /// parameter's dotted path.
  std::vector<std::string> known_names() const {
    std::vector<std::string> out;
    for (const auto& l : loop) out.push_back(l.first);
    constexpr std::size_t kMaxNames = 10'000;  // a hint, not a cost: huge parameter maps are cut
    const std::function<void(const Value&, const std::string&)> add = [&](const Value& m, const std::string& prefix) {
      for (const auto& e : m.entries) {
        if (out.size() >= kMaxNames) return;
        out.push_back(prefix + e.key);
        if (e.value.is_map()) add(e.value, prefix + e.key + ".");
      }
    };
    if (parameters) add(*parameters, "");
    return out;
  }
  std::optional<double> number(const std::string& name, const SourceLocation& use) {
    for (auto it = loop.rbegin(); it != loop.rend(); ++it)
      if (it->first == name) return it->second;
    const auto v = resolved(name, use);
    if (!v || !v->is_scalar()) return std::nullopt;
    return parse_number(v->text);
  }
};

bool is_identifier_path(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
  return !std::isdigit(static_cast<unsigned char>(s[0]));
}

void substitute(Value& v, Scope& scope);

void substitute_scalar(Value& v, Scope& scope) {
  const std::string t = v.text;  // a copy: v may be replaced below
  if (t.find("${") == std::string::npos) return;
  // Whole-value reference to a structured parameter.
  if (t.size() > 3 && t.rfind("${", 0) == 0 && t.back() == '}' && t.find("${", 2) == std::string::npos) {
    const std::string inner = t.substr(2, t.size() - 3);
    if (is_identifier_path(inner)) {
      auto p = scope.resolved(inner, v.where);
      if (p && !p->is_scalar()) {
        scope.charge(node_count(*p), v.where);
        v = std::move(*p);
        return;
      }
    }
  }
  std::string out;
  std::size_t pos = 0;
  while (pos < t.size()) {
    const std::size_t open = t.find("${", pos);
    if (open == std::string::npos) {
      out += t.substr(pos);
      break;
    }
    out += t.substr(pos, open - pos);
    const std::size_t close = t.find('}', open + 2);
    if (close == std::string::npos) throw SpecError(v.where, "unterminated '${' in '" + t + "'");
    const std::string expr = t.substr(open + 2, close - open - 2);
    const auto p = is_identifier_path(expr) ? scope.resolved(expr, v.where) : std::nullopt;
    if (p && p->is_scalar() && !parse_number(p->text)) {
      out += p->text;  // a name-valued parameter
    } else {
      if (p && !p->is_scalar())
        throw SpecError(v.where, "parameter '" + expr + "' is " + p->kind_name() + ", not a number");
      const auto lookup = [&](const std::string& n) -> std::optional<double> {
        if (auto x = scope.number(n, v.where)) return x;
        // Exists, but is not a number: say so rather than "unknown parameter".
        if (const auto q = scope.resolved(n, v.where))
          throw SpecError(v.where, "in expression '${" + expr + "}': parameter '" + n + "' is " +
                                       (q->is_scalar() ? "'" + q->text + "'" : std::string(q->kind_name())) +
                                       ", not a number");
        return std::nullopt;
      };
      out += format_number(evaluate_expression(expr, lookup, v.where, [&] { return scope.known_names(); }));
    }
    pos = close + 1;
  }
  v.text = out;
  // A value that is one expression and nothing else ("${i - 1}", quoted as YAML's flow syntax
  // needs) is the number it computes, not text: a count or a seed takes it.
  if (t.rfind("${", 0) == 0 && t.find('}') == t.size() - 1 && parse_number(out)) v.quoted = false;
}

std::vector<Value> expand_for(const Value& item, Scope& scope) {
  const Value* spec = item.find("for");
  const Value* body = item.find("item");
  if (!spec->is_map() || spec->entries.empty())
    throw SpecError(spec->where, "'for' needs a map of loop variables, e.g. {i: [1, 6]}");
  struct Loop {
    std::string name;
    std::vector<double> values;
  };
  std::vector<Loop> loops;
  for (const auto& e : spec->entries) {
    Loop l{e.key, {}};
    Value range = e.value;
    substitute(range, scope);
    if (range.is_sequence() && range.items.size() == 2 && range.items[0].is_scalar() && range.items[1].is_scalar()) {
      auto a = parse_number(range.items[0].text), b = parse_number(range.items[1].text);
      if (!a || !b || *a != std::floor(*a) || *b != std::floor(*b) || std::abs(*a) > 1e9 || std::abs(*b) > 1e9)
        throw SpecError(range.where, "loop variable '" + e.key + "' needs two integers [first, last]");
      if (*b < *a)
        throw SpecError(range.where, "loop variable '" + e.key + "' has an empty range [" + format_number(*a) + ", " +
                                         format_number(*b) + "] (first > last)");
      if (*b - *a > 10000) throw SpecError(range.where, "loop variable '" + e.key + "' has a range longer than 10000");
      // Count in integers: with doubles, x += 1 stalls at large magnitudes.
      const long first = static_cast<long>(*a), count = static_cast<long>(*b - *a) + 1;
      for (long k = 0; k < count; ++k) l.values.push_back(static_cast<double>(first + k));
    } else if (const Value* vals = range.is_map() ? range.find("values") : nullptr; vals && vals->is_sequence()) {
      for (const auto& x : vals->items) {
        auto n = x.is_scalar() ? parse_number(x.text) : std::nullopt;
        if (!n) throw SpecError(x.where, "loop values must be numbers");
        l.values.push_back(*n);
      }
      if (l.values.empty()) throw SpecError(vals->where, "loop variable '" + e.key + "' has no values");
      if (l.values.size() > 10000) throw SpecError(vals->where, "loop variable '" + e.key + "' has more than 10000 values");
    } else {
      throw SpecError(range.where, "loop variable '" + e.key + "' needs [first, last] or {values: [...]}");
    }
    loops.push_back(std::move(l));
  }
  std::vector<Value> out;
  std::vector<std::size_t> idx(loops.size(), 0);
  const long body_nodes = node_count(*body);
  for (;;) {
    scope.charge(body_nodes, item.where);
    const std::size_t mark = scope.loop.size();
    for (std::size_t k = 0; k < loops.size(); ++k) scope.loop.emplace_back(loops[k].name, loops[k].values[idx[k]]);
    Value copy = *body;
    substitute(copy, scope);
    out.push_back(std::move(copy));
    scope.loop.resize(mark);
    std::size_t k = loops.size();
    while (k > 0) {
      --k;
      if (++idx[k] < loops[k].values.size()) break;
      idx[k] = 0;
      if (k == 0) return out;
    }
    if (loops.empty()) return out;
  }
}

void substitute(Value& v, Scope& scope) {
  switch (v.kind) {
    case Value::Kind::kNull: return;
    case Value::Kind::kScalar: substitute_scalar(v, scope); return;
    case Value::Kind::kMap:
      for (auto& e : v.entries) substitute(e.value, scope);
      return;
    case Value::Kind::kSequence: {
      std::vector<Value> items;
      for (auto& item : v.items) {
        if (item.is_map() && item.entries.size() == 2 && item.find("for") && item.find("item")) {
          for (auto& x : expand_for(item, scope)) items.push_back(std::move(x));
        } else if (item.is_map() && item.find("for")) {
          throw SpecError(item.where, "a 'for' item must have exactly the keys 'for' and 'item'");
        } else {
          substitute(item, scope);
          items.push_back(std::move(item));
        }
      }
      v.items = std::move(items);
      return;
    }
  }
}

}  // namespace

std::string read_text_file(const fs::path& path, const SourceLocation& use_site) {
  // open(2) and read(2): a file the user may not read said "empty document" through ifstream.
  const auto fail = [&](int err) -> SpecError {
    const std::string why = std::strerror(err);
    if (use_site.file.empty()) return SpecError({path.string(), 0, 0}, "cannot read: " + why);
    return SpecError(use_site, "cannot read '" + path.string() + "': " + why);
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw fail(errno);
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw fail(err);
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

void deep_merge(Value& base, const Value& over, std::vector<AppendedNearMiss>* near_misses) {
  if (base.is_map() && over.is_map()) {
    // The merged map is where it was last written: a mistake in what the override gives (a
    // plan goal's palm out of reach) is reported there, not at the base's untouched map.
    base.where = over.where;
    for (const auto& e : over.entries) {
      if (Value* b = base.find(e.key)) deep_merge(*b, e.value, near_misses);
      else base.entries.push_back(e);
    }
    return;
  }
  if (all_named_maps(base) && all_named_maps(over)) {
    std::vector<std::string> names;  // the base's, for near misses
    if (near_misses)
      for (const auto& b : base.items) names.push_back(b.find("name")->text);
    for (const auto& item : over.items) {
      const Value& name = *item.find("name");
      bool merged = false;
      for (auto& b : base.items) {
        if (b.find("name")->text == name.text) {
          deep_merge(b, item, near_misses);
          merged = true;
          break;
        }
      }
      if (!merged) {
        if (near_misses && !names.empty()) near_misses->push_back({name.text, closest_match(name.text, names), names, name.where, base.where});
        base.items.push_back(item);
      }
    }
    return;
  }
  base = over;
}

namespace {
bool is_file(const fs::path& p) {
  std::error_code ec;  // e.g. ENAMETOOLONG, EACCES: treat as "not there" rather than throw
  return fs::is_regular_file(p, ec);
}
bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}
fs::path canonical_or_self(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p : c;
}
// "did you mean" for a misspelt file name: the closest file of the directories tried. Not a
// directory (a reference names a file), and never the name written itself.
std::string file_hint(const fs::path& ref, const std::vector<fs::path>& tried) {
  const std::string leaf = ref.filename().string();
  if (leaf.empty()) return "";  // "meshes/": a directory, no file name to be close to
  for (const auto& candidate : tried) {
    std::error_code ec;
    std::vector<std::string> names;
    fs::directory_iterator it(candidate.parent_path(), ec), end;
    for (int n = 0; !ec && it != end && n < 2000; it.increment(ec), ++n) {
      const std::string name = it->path().filename().string();
      std::error_code type_ec;
      if (name != leaf && it->is_regular_file(type_ec)) names.push_back(name);
    }
    const std::string best = closest_match(leaf, names);
    if (!best.empty()) return " (did you mean '" + (ref.parent_path() / best).generic_string() + "'?)";
  }
  return "";
}

// For a reference that names a directory: a file beside it of the same name and an extension
// ("meshes/can" for meshes/can.off), never a merely similar name (the directory is what was
// meant to be named, or a file of its name).
std::string directory_hint(const fs::path& ref, const std::vector<fs::path>& tried) {
  const std::string leaf = ref.filename().string();
  if (leaf.empty()) return "";
  for (const auto& candidate : tried) {
    std::error_code ec;
    std::vector<std::string> names;
    fs::directory_iterator it(candidate.parent_path(), ec), end;
    for (int n = 0; !ec && it != end && n < 2000; it.increment(ec), ++n) {
      std::error_code type_ec;
      if (it->path().stem().string() == leaf && it->is_regular_file(type_ec)) names.push_back(it->path().filename().string());
    }
    std::sort(names.begin(), names.end());
    if (!names.empty()) return " (did you mean '" + (ref.parent_path() / names.front()).generic_string() + "'?)";
  }
  return "";
}
}  // namespace

fs::path DocumentStore::resolve(const std::string& name, const std::string& from_file, const SourceLocation& where) const {
  if (name.empty()) throw SpecError(where, "empty file reference");
  const fs::path ref(name);
  std::vector<fs::path> tried;
  if (ref.is_absolute()) {
    if (is_file(ref)) return canonical_or_self(ref);
    if (is_dir(ref)) throw SpecError(where, "'" + name + "' is a directory, not a file" + directory_hint(ref, {ref}));
    throw SpecError(where, "no such file '" + name + "'" + file_hint(ref, {ref}));
  }
  std::error_code ec;
  // A file with no directory (standard input, "<stdin>"): from the working directory.
  const fs::path parent = fs::path(from_file).parent_path();
  const fs::path start = parent.empty() ? fs::current_path(ec) : parent;
  fs::path dir = start;
  const bool explicit_relative = name.rfind("./", 0) == 0 || name.rfind("../", 0) == 0;
  for (;;) {
    const fs::path candidate = dir / ref;
    if (is_file(candidate)) return canonical_or_self(candidate);
    tried.push_back(candidate);
    if (explicit_relative || !dir.has_parent_path() || dir.parent_path() == dir) break;
    dir = dir.parent_path();
  }
  for (const auto& inc : options_.include_dirs) {
    const fs::path candidate = inc / ref;
    if (is_file(candidate)) return canonical_or_self(candidate);
    tried.push_back(candidate);
  }
  // Only a directory of that name: the reference names it, not a misspelt file.
  for (const auto& candidate : tried)
    if (is_dir(candidate))
      throw SpecError(where, "'" + name + "' is a directory (" + display_path(canonical_or_self(candidate).string()) + "), not a file" +
                                 directory_hint(ref, tried));
  std::string msg = "cannot find '" + name + "'";
  const std::string shown = display_path(start.string());
  msg += explicit_relative ? " relative to " + shown : " in " + shown + " or its ancestors";
  if (!options_.include_dirs.empty()) msg += " or the -I directories";
  std::string hint = file_hint(ref, tried);
  if (hint.empty() && options_.include_dirs.empty()) hint = " (-I DIR searches another directory too)";
  throw SpecError(where, msg + hint);
}

void DocumentStore::rethrow_with_chain(const SpecError& e, const std::string& doc_file) const { throw chained(e, doc_file); }

void DocumentStore::collect(const SpecError& e) {
  // A YAML alias or a `for:` item holds the same values again: one report. (Repeats are met in
  // the same document, so they have the same chain, given on the way out of it.)
  const auto same = [&](const SpecError& c) { return c.where() == e.where() && c.message() == e.message() && c.chain() == e.chain(); };
  if (std::any_of(collected_.begin(), collected_.end(), same)) return;
  // Reading order is not the file's: collect a margin beyond the limit, so that the first
  // max_errors by place are among them.
  if (static_cast<int>(collected_.size()) >= std::max(5 * options_.max_errors, 100)) throw ErrorLimitReached{};
  collected_.push_back(e);
}

SpecError DocumentStore::chained(const SpecError& e, const std::string& doc_file) const {
  // An error already given its chain by an inner document has this level's use sites as its
  // prefix; what may be missing are the `use:` lines by which doc_file inherits the document
  // where the inner chain starts.
  const bool has_chain = !e.chain().empty();
  const auto inner = e.chain().begin() + static_cast<std::ptrdiff_t>(has_chain ? std::min(chain_.size(), e.chain().size()) : 0);
  const std::string& reached = inner != e.chain().end() ? inner->file : e.where().file;
  IncludeChain chain = has_chain ? IncludeChain(e.chain().begin(), inner) : chain_;
  // An error in a document that doc_file inherits from (its values were merged into doc_file's):
  // add the `use:` lines from doc_file down to the error's file.
  IncludeChain inherited;
  for (std::string at = doc_file; at != reached;) {
    const auto it = base_of_.find(at);
    if (it == base_of_.end() || inherited.size() > base_of_.size()) {
      inherited.clear();  // not reached through inheritance (e.g. an override written elsewhere)
      break;
    }
    inherited.push_back(it->second.second);
    at = it->second.first;
  }
  chain.insert(chain.end(), inherited.begin(), inherited.end());
  chain.insert(chain.end(), inner, e.chain().end());
  if (chain.empty() || chain == e.chain()) return e;
  return SpecError(e.where(), e.message(), chain);
}

void DocumentStore::within(const SourceLocation& use_site, const std::string& doc_file, const std::function<void()>& fn) {
  // On the way out, however fn ends: errors recorded inside get this level's chain, as an
  // exception passing through gets it below, and then the level is left.
  struct Level {
    DocumentStore& store;
    const std::string& doc_file;
    std::size_t first;
    bool pushed;
    ~Level() {
      for (std::size_t i = first; i < store.collected_.size(); ++i) store.collected_[i] = store.chained(store.collected_[i], doc_file);
      if (pushed) store.chain_.pop_back();
    }
  } level{*this, doc_file, collected_.size(), !use_site.file.empty()};
  if (level.pushed) chain_.push_back(use_site);
  try {
    fn();
  } catch (const SpecError& e) {
    throw chained(e, doc_file);
  }
}

Value DocumentStore::raw(const fs::path& path, std::string_view text, Value* with_out) {
  const std::string file = path.string();
  files_.push_back(file);
  hashed_.append(text);
  hashed_.push_back('\0');
  Value doc = parse_yaml(text, file);
  if (doc.is_null()) throw SpecError({file, 1, 1}, "empty document");
  if (!doc.is_map()) throw SpecError(doc.where, "a spec document must be a map (kind: ..., name: ...)");
  Units units = read_units(doc);
  Value* use = doc.find("use");
  if (!use) {
    units_[file] = units;
    return doc;
  }
  if (!use->is_scalar()) throw SpecError(use->where, "'use' must name a file");
  // Copies: `use` points into doc.entries, which the erase below shifts.
  const std::string use_text = use->text;
  const SourceLocation use_where = use->where;
  const fs::path base_path = resolve(use_text, file, use_where);
  Value base_with;
  Value base = raw_file(base_path, use_where, &base_with);
  base_of_[file] = {base_path.string(), use_where};
  const Units& base_units = units_[base_path.string()];
  if (units.to_mm == 0.0) units.to_mm = base_units.to_mm;
  if (units.to_rad == 0.0) units.to_rad = base_units.to_rad;
  units_[file] = units;
  // Arguments this document passes to its base become defaults for the merged parameters.
  Value args;
  if (const Value* w = doc.find("with")) {
    if (!w->is_map()) throw SpecError(w->where, "'with' must be a map of parameter values");
    args = *w;
  }
  doc.erase("use");
  doc.erase("with");
  deep_merge(base, doc);
  if (args.is_map()) {
    const Value* params = base.find("parameters");
    for (const auto& e : args.entries) {
      if (!params || !params->is_map() || !params->find(e.key)) {
        std::vector<std::string> names;
        if (params && params->is_map())
          for (const auto& p : params->entries) names.push_back(p.key);
        const std::string hint = closest_match(e.key, names);
        throw SpecError(e.key_where, "'" + use_text + "' has no parameter '" + e.key + "'" +
                                         (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
    }
    Value& p = *base.find("parameters");
    deep_merge(p, args);
  }
  if (with_out) *with_out = Value{};
  return base;
}

Value DocumentStore::raw_file(const fs::path& path, const SourceLocation& use_site, Value* with_out) {
  const std::string file = path.string();
  for (const auto& open : open_) {
    if (open == file) {
      std::string cycle;
      for (const auto& f : open_) cycle += fs::path(f).filename().string() + " -> ";
      throw SpecError(use_site, "include cycle: " + cycle + path.filename().string());
    }
  }
  if (!is_file(path)) throw SpecError(use_site, "no such file '" + file + "'");
  // Each level of references costs stack; 5000 levels overflowed it. No real spec comes near.
  if (open_.size() >= kMaxReferenceDepth)
    throw SpecError(use_site, "references nest deeper than " + std::to_string(kMaxReferenceDepth) + " files");
  open_.push_back(file);
  if (!use_site.file.empty()) chain_.push_back(use_site);
  Value v;
  try {
    v = raw(path, read_text_file(path, use_site), with_out);
  } catch (const SpecError& e) {
    const auto saved = e;
    open_.pop_back();
    try {
      rethrow_with_chain(saved, file);
    } catch (...) {
      if (!use_site.file.empty()) chain_.pop_back();
      throw;
    }
  }
  open_.pop_back();
  if (!use_site.file.empty()) chain_.pop_back();
  return v;
}

Value DocumentStore::finish(Value tree, const Value* with, const SourceLocation& use_site) {
  Value params;
  if (const Value* p = tree.find("parameters")) {
    if (!p->is_map()) throw SpecError(p->where, "'parameters' must be a map of names to default values");
    params = *p;
  } else {
    params.kind = Value::Kind::kMap;
  }
  if (with) {
    if (!with->is_map()) throw SpecError(with->where, "'with' must be a map of parameter values");
    for (const auto& e : with->entries) {
      if (!params.find(e.key)) {
        std::vector<std::string> names;
        for (const auto& p : params.entries) names.push_back(p.key);
        const std::string hint = closest_match(e.key, names);
        throw SpecError(e.key_where, "no parameter '" + e.key + "' to set" +
                                         (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
    }
    deep_merge(params, *with);
  }
  (void)use_site;
  tree.erase("parameters");
  Scope scope;
  scope.parameters = &params;
  // A parameter no value uses is still checked: a cycle or a bad expression in it is a
  // mistake whether or not anything uses it yet. A template error stops the document, so the
  // one reported is the first in the file: the parameters' own, unless a value before them in
  // the same file has one. A parameter written in another file (a base's, a `with:` argument)
  // comes before the values, as its `use:` or reference does.
  std::optional<SpecError> in_parameters;
  try {
    for (const auto& e : params.entries) scope.resolved(e.key, e.value.where);
  } catch (const SpecError& e) {
    in_parameters = e;
  }
  try {
    substitute(tree, scope);
  } catch (const SpecError& e) {
    const auto before = [](const SourceLocation& a, const SourceLocation& b) {
      return a.file == b.file && std::pair(a.line, a.column) < std::pair(b.line, b.column);
    };
    if (!in_parameters || before(e.where(), in_parameters->where())) throw;
  }
  if (in_parameters) throw *in_parameters;
  return tree;
}

Value DocumentStore::load(const fs::path& path, const Value* with, const SourceLocation& use_site) {
  Value tree = raw_file(path, use_site, nullptr);
  if (!use_site.file.empty()) chain_.push_back(use_site);
  Value out;
  try {
    out = finish(std::move(tree), with, use_site);
  } catch (const SpecError& e) {
    const auto saved = e;
    try {
      rethrow_with_chain(saved, path.string());
    } catch (...) {
      if (!use_site.file.empty()) chain_.pop_back();
      throw;
    }
  }
  if (!use_site.file.empty()) chain_.pop_back();
  return out;
}

Value DocumentStore::load_text(std::string_view text, const fs::path& virtual_path) {
  const std::string file = virtual_path.string();
  open_.push_back(file);
  Value tree;
  try {
    tree = raw(virtual_path, text, nullptr);
  } catch (...) {
    open_.pop_back();
    throw;
  }
  open_.pop_back();
  Value out;
  within({}, file, [&] { out = finish(std::move(tree), nullptr, {}); });
  return out;
}

const Units& DocumentStore::units(const std::string& file) const {
  static const Units none;
  auto it = units_.find(file);
  return it == units_.end() ? none : it->second;
}

void DocumentStore::hash_data_file(const fs::path& file, const SourceLocation& where) {
  try {
    hashed_ += "data " + file_sha256(file);  // a record of its own: each document's text ends in '\0'
    hashed_.push_back('\0');
  } catch (const std::runtime_error& e) {
    throw SpecError(where, e.what());
  }
}

std::string DocumentStore::content_hash() const { return sha256_hex(hashed_); }

}  // namespace taskgrasp::grammar::detail
