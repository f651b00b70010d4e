#include "taskgrasp/compiler/ir_diff.h"

#include "taskgrasp/compiler/ir_text.h"
#include "taskgrasp/grammar/expression.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <map>
#include <sstream>
#include <stdexcept>

namespace taskgrasp::compiler {
namespace {

/// Each equation's printed line (without the kind word), keyed by tag.
std::map<std::string, std::string> equation_lines(const System& s) {
  std::map<std::string, std::string> out;
  std::istringstream in(print_system(s));
  std::string line;
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    const std::string kw = line.substr(0, sp);
    if (kw != "eq" && kw != "sq" && kw != "mul" && kw != "bern") continue;
    const auto sp2 = line.find(' ', sp + 1);
    out[line.substr(sp + 1, sp2 - sp - 1)] = line;
  }
  return out;
}

// Shortest round-trip form: a range that moved by 1e-9 must not print as unchanged.
std::string range_text(const Interval& r) { return "[" + grammar::format_number(r.lo) + ", " + grammar::format_number(r.hi) + "]"; }

std::vector<std::string> split_lines(const std::string& text, bool (*ignore)(const std::string&)) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!ignore || !ignore(l)) out.push_back(l);
  return out;
}

bool near(double a, double b, double tolerance, double scale) { return std::abs(a - b) <= tolerance * std::max(1.0, scale); }

// Two lines the same but for numbers within `tolerance` (relative, of 1 or the larger; whole
// numbers exactly).
bool lines_near(const std::string& x, const std::string& y, double tolerance) {
  if (x == y) return true;
  if (tolerance <= 0.0) return false;
  const auto is_start = [](const std::string& t, std::size_t k) {
    const char c = t[k];
    if (std::isdigit(static_cast<unsigned char>(c))) return k == 0 || !(std::isalpha(static_cast<unsigned char>(t[k - 1])) || t[k - 1] == '_' || t[k - 1] == '.');
    return (c == '-' || c == '.') && k + 1 < t.size() && std::isdigit(static_cast<unsigned char>(t[k + 1])) &&
           (k == 0 || !(std::isalnum(static_cast<unsigned char>(t[k - 1])) || t[k - 1] == '_'));
  };
  std::size_t p = 0, q = 0;
  while (p < x.size() && q < y.size()) {
    if (is_start(x, p) && is_start(y, q)) {
      std::size_t used_x = 0, used_y = 0;
      double vx = 0, vy = 0;
      try {
        vx = std::stod(x.substr(p), &used_x);
        vy = std::stod(y.substr(q), &used_y);
      } catch (const std::exception&) {
        return false;
      }
      // Whole numbers on both sides are counts and settings (a seed, max_boxes, threads, a
      // Bernstein degree), never rounding noise: equal or not.
      const auto whole = [](const std::string& t, std::size_t at, std::size_t used) {
        return t.substr(at, used).find_first_not_of("-0123456789") == std::string::npos;
      };
      if (whole(x, p, used_x) && whole(y, q, used_y) ? vx != vy : !near(vx, vy, tolerance, std::max(std::abs(vx), std::abs(vy))))
        return false;
      p += used_x, q += used_y;
    } else if (x[p] == y[q]) {
      ++p, ++q;
    } else {
      return false;
    }
  }
  return p == x.size() && q == y.size();
}

// A polynomial's terms by variable names (the two systems number their variables apart).
std::map<std::vector<std::pair<std::string, int>>, double> named_terms(const System& s, const Polynomial& p) {
  std::map<std::vector<std::pair<std::string, int>>, double> out;
  for (const auto& [m, c] : p.terms()) {
    std::vector<std::pair<std::string, int>> named;
    for (const auto& [v, power] : m) named.push_back({s.variable(v).name, power});
    std::sort(named.begin(), named.end());
    out[named] = c;
  }
  return out;
}

// Two polynomial equations the same within `tolerance`, relative to their largest coefficient.
bool polynomials_near(const System& sa, const Polynomial& a, const System& sb, const Polynomial& b, double tolerance) {
  const auto ta = named_terms(sa, a), tb = named_terms(sb, b);
  double scale = 0.0;
  for (const auto* t : {&ta, &tb})
    for (const auto& [m, c] : *t) scale = std::max(scale, std::abs(c));
  for (const auto* t : {&ta, &tb}) {
    const auto& other = t == &ta ? tb : ta;
    for (const auto& [m, c] : *t) {
      const auto it = other.find(m);
      if (!near(c, it == other.end() ? 0.0 : it->second, tolerance, scale)) return false;
    }
  }
  return true;
}

}  // namespace

SystemDiff diff_systems(const System& before, const System& after, const DiffOptions& options) {
  const double tol = options.tolerance;
  const auto same_range = [&](const Interval& a, const Interval& b) {
    if (tol <= 0.0) return a == b;
    return near(a.lo, b.lo, tol, std::max(std::abs(a.lo), std::abs(b.lo))) && near(a.hi, b.hi, tol, std::max(std::abs(a.hi), std::abs(b.hi)));
  };
  SystemDiff d;
  auto header = [&](const std::string& what, const std::string& a, const std::string& b) {
    if (a != b) {
      d.lines.push_back("~ " + what + ": " + a + " -> " + b);
      ++d.changed;
    }
  };
  header("task", quoted_task_name(before.task), quoted_task_name(after.task));
  header("form", before.form == Form::kOriginal ? "original" : "canonical", after.form == Form::kOriginal ? "original" : "canonical");
  header("redundant", std::to_string(before.redundant), std::to_string(after.redundant));
  std::map<std::string, Interval> va, vb;
  for (const auto& v : before.variables) va[v.name] = v.range;
  for (const auto& v : after.variables) vb[v.name] = v.range;
  for (const auto& v : before.variables) {
    auto it = vb.find(v.name);
    if (it == vb.end()) {
      d.lines.push_back("- var " + v.name + " " + range_text(v.range));
      ++d.removed;
    } else if (!same_range(v.range, it->second)) {
      d.lines.push_back("~ var " + v.name + ": " + range_text(v.range) + " -> " + range_text(it->second));
      ++d.changed;
    }
  }
  for (const auto& v : after.variables)
    if (!va.count(v.name)) {
      d.lines.push_back("+ var " + v.name + " " + range_text(v.range));
      ++d.added;
    }
  const auto ea = equation_lines(before), eb = equation_lines(after);
  std::map<std::string, const Equation*> by_tag;
  for (const auto& e : after.equations) by_tag[e.tag] = &e;
  for (const auto& e : before.equations) {
    auto it = eb.find(e.tag);
    if (it == eb.end()) {
      d.lines.push_back("- " + ea.at(e.tag));
      ++d.removed;
    } else if (it->second != ea.at(e.tag)) {
      const Equation& other = *by_tag.at(e.tag);
      const bool polynomials = e.kind == Equation::Kind::kPolynomial && other.kind == Equation::Kind::kPolynomial;
      if (tol > 0.0 && (polynomials ? polynomials_near(before, e.poly, after, other.poly, tol) : lines_near(ea.at(e.tag), it->second, tol)))
        continue;
      d.lines.push_back("~ " + ea.at(e.tag));
      d.lines.push_back("  " + it->second);
      ++d.changed;
    }
  }
  for (const auto& e : after.equations)
    if (!ea.count(e.tag)) {
      d.lines.push_back("+ " + eb.at(e.tag));
      ++d.added;
    }
  // The same system in another order (contacts listed the other way round, say) is a
  // different search: the branch-and-prune splits and samples in variable order, so the
  // grasp it finds first may differ. Said once, when nothing else differs.
  if (d.equal()) {
    const auto same_order = [](const auto& a, const auto& b, const auto& key) {
      return std::equal(a.begin(), a.end(), b.begin(), b.end(), [&](const auto& x, const auto& y) { return key(x) == key(y); });
    };
    if (!same_order(before.variables, after.variables, [](const Variable& v) { return v.name; }) ||
        !same_order(before.equations, after.equations, [](const Equation& e) { return e.tag; })) {
      d.lines.push_back("~ order: the same variables and equations in another order (the solver's search follows it, so the grasp it finds may differ)");
      ++d.changed;
    }
  }
  return d;
}

namespace {

// A line as diff compares it: a file's path written `KEY: "path"` whose digest stands beside it
// (`KEY_sha256: HEX` on the same line or the next) is replaced by that digest, so that the same
// file named from two tasks' directories is the same line, and an edited one is not.
std::string content_key(const std::string& line, const std::string* next) {
  std::string out;
  std::size_t from = 0;
  for (std::size_t q = line.find(": \"", from); q != std::string::npos; q = line.find(": \"", from)) {
    std::size_t k = q;
    while (k > 0 && (std::isalnum(static_cast<unsigned char>(line[k - 1])) || line[k - 1] == '_')) --k;
    std::size_t end = q + 3;  // past the closing quote of the YAML double-quoted string
    while (end < line.size() && line[end] != '"') end += line[end] == '\\' ? 2 : 1;
    if (end >= line.size()) break;
    ++end;
    const std::string digest_key = line.substr(k, q - k) + "_sha256: ";
    std::string digest;
    if (const auto d = line.find(digest_key, end); d != std::string::npos) {
      digest = line.substr(d + digest_key.size(), 64);
    } else if (next) {
      const std::size_t indent = next->find_first_not_of(' ');
      if (indent != std::string::npos && next->compare(indent, digest_key.size(), digest_key) == 0)
        digest = next->substr(indent + digest_key.size(), 64);
    }
    out += line.substr(from, q + 2 - from);
    out += digest.size() == 64 ? "sha256:" + digest : line.substr(q + 2, end - q - 2);
    from = end;
  }
  return out + line.substr(from);
}

std::vector<std::string> content_keys(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < lines.size(); ++i) out.push_back(content_key(lines[i], i + 1 < lines.size() ? &lines[i + 1] : nullptr));
  return out;
}

}  // namespace

SystemDiff diff_lines(const std::string& label, const std::string& before, const std::string& after,
                      bool (*ignore)(const std::string& line), double tolerance) {
  const std::vector<std::string> a = split_lines(before, ignore), b = split_lines(after, ignore);
  const std::vector<std::string> ka = content_keys(a), kb = content_keys(b);
  // Line i of a and line j of b: the same as written, or the same but for files named from
  // two places that the digests beside them say hold the same content.
  const auto same_at = [&](std::size_t i, std::size_t j) {
    return lines_near(a[i], b[j], tolerance) || (ka[i] != a[i] && kb[j] != b[j] && lines_near(ka[i], kb[j], tolerance));
  };
  // Each line's section: the key of the last line before it (or it) that is not indented, so
  // that "seed: 7" says whose seed it is.
  const auto sections = [](const std::vector<std::string>& lines) {
    std::vector<std::string> out;
    std::string current;
    for (const auto& l : lines) {
      if (!l.empty() && l[0] != ' ' && l[0] != '#') current = l.substr(0, l.find(':'));
      out.push_back(current);
    }
    return out;
  };
  const std::vector<std::string> sa = sections(a), sb = sections(b);
  // What both begin and end with needs no table (a one-line change in a long file).
  std::size_t head = 0;
  while (head < a.size() && head < b.size() && same_at(head, head)) ++head;
  std::size_t tail = 0;
  while (tail < a.size() - head && tail < b.size() - head && same_at(a.size() - 1 - tail, b.size() - 1 - tail)) ++tail;
  const std::size_t na = a.size() - head - tail, nb = b.size() - head - tail;
  // lcs[i][j]: longest common subsequence of the middles from i and j.
  std::vector<std::vector<int>> lcs(na + 1, std::vector<int>(nb + 1, 0));
  for (std::size_t i = na; i-- > 0;)
    for (std::size_t j = nb; j-- > 0;)
      lcs[i][j] = same_at(head + i, head + j) ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  SystemDiff d;
  const auto tag = [&](const std::string& line, const std::string& section) {
    return label + (section.empty() || line.empty() || line[0] != ' ' ? "" : " (" + section + ")") + ": ";
  };
  long minus_run = 0, plus_run = 0;  // a run of removals then additions: as many changed as pair up
  const auto close_run = [&] {
    const long changed = std::min(minus_run, plus_run);
    d.changed += static_cast<int>(changed);
    d.removed += static_cast<int>(minus_run - changed);
    d.added += static_cast<int>(plus_run - changed);
    minus_run = plus_run = 0;
  };
  std::size_t i = 0, j = 0;
  while (i < na || j < nb) {
    if (i < na && j < nb && same_at(head + i, head + j)) {
      close_run();
      ++i, ++j;
    } else if (j == nb || (i < na && lcs[i + 1][j] >= lcs[i][j + 1])) {
      if (plus_run > 0) close_run();
      d.lines.push_back("- " + tag(a[head + i], sa[head + i]) + a[head + i]);
      ++i, ++minus_run;
    } else {
      d.lines.push_back("+ " + tag(b[head + j], sb[head + j]) + b[head + j]);
      ++j, ++plus_run;
    }
  }
  close_run();
  return d;
}

}  // namespace taskgrasp::compiler
