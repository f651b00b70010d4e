#include "taskgrasp/compiler/ir_text.h"

#include "taskgrasp/grammar/diagnostics.h"
#include "taskgrasp/grammar/expression.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace taskgrasp::compiler {
namespace {

using grammar::format_number;
using grammar::SpecError;

constexpr std::string_view kMagic = "taskgrasp-eqs 1";

void check_name(const std::string& n) {
  if (n.empty() || n.find_first_of(" \t*^;()") != std::string::npos || n[0] == '-' || n[0] == '+')
    throw std::invalid_argument("variable name '" + n + "' cannot be printed in the IR");
}

std::string monomial_text(const Monomial& m, const System& s) {
  std::vector<std::string> parts;
  for (const auto& [v, e] : m) parts.push_back(s.variable(v).name + (e == 1 ? "" : "^" + std::to_string(e)));
  std::sort(parts.begin(), parts.end());
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "*" : "") + parts[i];
  return out;
}

const char* kind_word(Equation::Kind k) {
  switch (k) {
    case Equation::Kind::kPolynomial: return "eq";
    case Equation::Kind::kSquare: return "sq";
    case Equation::Kind::kProduct: return "mul";
    case Equation::Kind::kBernstein: return "bern";
  }
  return "?";
}

std::string number_error(const std::string& text) {
  // A finite number's spelling whose value a double cannot hold (1e-400, 1e400) is told apart
  // from a word that is no number at all.
  double x = 0;
  const char* b = text.data() + (!text.empty() && text[0] == '+');
  const auto res = std::from_chars(b, text.data() + text.size(), x);
  if (res.ptr == text.data() + text.size() && res.ec == std::errc::result_out_of_range)
    return "the number '" + text + "' is out of the range of a double";
  return text.empty() ? "expected a number" : "expected a number, got '" + text + "'";
}

}  // namespace

// A task's name may be any text without control characters (spec-language.md): quoted unless
// plain, so that `my task: v2 # draft` reads as one name.
std::string quoted_task_name(const std::string& name) {
  const auto plain = [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '.' || c == '-'; };
  if (!name.empty() && std::all_of(name.begin(), name.end(), plain)) return name;
  std::string out = "\"";
  for (const char c : name) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string print_polynomial(const Polynomial& p, const System& s) {
  struct T {
    int degree;
    std::string mono;
    double c;
  };
  std::vector<T> terms;
  for (const auto& [m, c] : p.terms()) {
    int d = 0;
    for (const auto& f : m) d += f.second;
    terms.push_back({d, monomial_text(m, s), c});
  }
  std::sort(terms.begin(), terms.end(), [](const T& a, const T& b) {
    return a.degree != b.degree ? a.degree > b.degree : a.mono < b.mono;
  });
  if (terms.empty()) return "0";
  std::string out;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const T& t = terms[i];
    const bool negative = t.c < 0;
    const double mag = negative ? -t.c : t.c;
    if (i == 0) out += negative ? "-" : "";
    else out += negative ? " - " : " + ";
    if (t.mono.empty()) out += format_number(mag);
    else if (mag == 1.0) out += t.mono;
    else out += format_number(mag) + "*" + t.mono;
  }
  return out;
}

std::string print_system(const System& s) {
  std::ostringstream o;
  o << kMagic << "\n";
  o << "tool " << s.tool_version << "\n";
  o << "spec " << s.spec_hash << "\n";
  o << "task " << quoted_task_name(s.task) << "\n";
  o << "form " << (s.form == Form::kOriginal ? "original" : "canonical") << "\n";
  o << "redundant " << s.redundant << "\n";
  for (const auto& v : s.variables) {
    check_name(v.name);
    o << "var " << v.name << " [" << format_number(v.range.lo) << ", " << format_number(v.range.hi) << "]\n";
  }
  for (const auto& e : s.equations) {
    o << kind_word(e.kind) << " " << e.tag << " @" << e.origin << ": ";
    auto name = [&](int i) { return s.variable(i).name; };
    switch (e.kind) {
      case Equation::Kind::kPolynomial: o << print_polynomial(e.poly, s) << " = 0"; break;
      case Equation::Kind::kSquare: o << name(e.target) << " = " << name(e.a) << "^2"; break;
      case Equation::Kind::kProduct: o << name(e.target) << " = " << name(e.a) << "*" << name(e.b); break;
      case Equation::Kind::kBernstein: {
        o << name(e.target) << " = B(" << name(e.a);
        if (e.b >= 0) o << ", " << name(e.b);
        o << "; " << e.f.degree_u;
        if (e.b >= 0) o << ", " << e.f.degree_v;
        o << ";";
        for (int i = 0; i <= e.f.degree_u; ++i) {
          if (i) o << ";";
          for (int j = 0; j <= e.f.degree_v; ++j) o << " " << format_number(e.f.coefficient(i, j));
        }
        o << ")";
        break;
      }
    }
    o << "\n";
  }
  return o.str();
}

namespace {

class LineParser {
 public:
  LineParser(std::string_view line, const std::string& file, int number) : line_(line), file_(file), number_(number) {}

  [[noreturn]] void fail(const std::string& msg) const { fail_at(pos_, msg); }
  /// An error at a byte offset of the line (its column is offset + 1).
  [[noreturn]] void fail_at(std::size_t offset, const std::string& msg) const {
    throw SpecError({file_, number_, static_cast<int>(offset) + 1}, msg);
  }
  void skip() {
    while (pos_ < line_.size() && line_[pos_] == ' ') ++pos_;
  }
  bool at_end() const { return pos_ >= line_.size(); }
  std::string word() {
    skip();
    const std::size_t start = pos_;
    while (pos_ < line_.size() && line_[pos_] != ' ') ++pos_;
    if (start == pos_) fail("expected a word");
    return std::string(line_.substr(start, pos_ - start));
  }
  /// A token up to one of the stop characters.
  std::string until(std::string_view stops) {
    skip();
    const std::size_t start = pos_;
    while (pos_ < line_.size() && stops.find(line_[pos_]) == std::string_view::npos) ++pos_;
    std::string out(line_.substr(start, pos_ - start));
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
  }
  void expect(std::string_view s) {
    skip();
    if (line_.substr(pos_, s.size()) != s) fail("expected '" + std::string(s) + "'");
    pos_ += s.size();
  }
  double number() {
    skip();
    const std::size_t start = pos_;
    const std::string w = until(" ,;])");
    auto x = grammar::parse_number(w);
    if (!x) fail_at(start, number_error(w));
    return *x;
  }
  /// The end of a line: nothing but spaces may follow what it holds.
  void expect_end() {
    skip();
    if (!at_end()) fail("unexpected text at end of line");
  }
  std::string_view rest() const { return line_.substr(pos_); }
  /// The task name after `task `: in double quotes with \" and \\ escapes, or else the rest
  /// of the line as it is (a plain name, and the unquoted names of files before quoting).
  std::string task_name() {
    if (rest().empty()) return "";
    if (pos_ + 1 >= line_.size() || line_[pos_ + 1] != '"') return std::string(rest().substr(1));
    pos_ += 2;
    std::string out;
    while (pos_ < line_.size() && line_[pos_] != '"') {
      if (line_[pos_] == '\\' && pos_ + 1 < line_.size()) ++pos_;
      out += line_[pos_++];
    }
    if (pos_ >= line_.size()) fail("the task name's closing '\"' is missing");
    ++pos_;
    if (!at_end()) fail("text after the task name's closing '\"'");
    return out;
  }
  std::size_t pos() const { return pos_; }

 private:
  std::string_view line_;
  const std::string& file_;
  int number_;
  std::size_t pos_ = 0;
};

// A whole number in [lo, hi] read as a double, before it is cast (a cast out of range is
// undefined); an error is told at the number.
int whole(LineParser& p, double lo, double hi, const std::string& what) {
  p.skip();
  const std::size_t at = p.pos();
  const double x = p.number();
  if (!(x >= lo && x <= hi) || x != std::floor(x))
    p.fail_at(at, what + " must be a whole number in [" + format_number(lo) + ", " + format_number(hi) + "]");
  return static_cast<int>(x);
}

int lookup(const System& s, const std::string& name, LineParser& p, std::size_t offset) {
  const int i = s.index_of(name);
  if (i < 0) p.fail_at(offset, "unknown variable '" + name + "'");
  return i;
}

/// The polynomial `text`, which starts at byte `base` of the line: an error is told at the
/// term or factor it is in.
Polynomial parse_polynomial(std::string_view text, std::size_t base, const System& s, LineParser& p) {
  Polynomial out;
  struct Token {
    std::string text;
    std::size_t at;  // offset in the line
  };
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ') ++i;
    if (start < i) tokens.push_back({std::string(text.substr(start, i - start)), base + start});
  }
  if (tokens.empty()) p.fail_at(base, "expected a polynomial before ' = 0'");
  if (tokens.size() == 1 && tokens[0].text == "0") return out;
  double sign = 1.0;
  bool expect_term = true;
  for (const auto& [tok, at] : tokens) {
    if (!expect_term) {
      if (tok == "+") sign = 1.0;
      else if (tok == "-") sign = -1.0;
      else p.fail_at(at, "expected '+' or '-' between terms, got '" + tok + "'");
      expect_term = true;
      continue;
    }
    std::string t = tok;
    std::size_t t_at = at;
    double c = sign;
    if (!t.empty() && t[0] == '-') {
      c = -c;
      t = t.substr(1);
      ++t_at;
    }
    Monomial m;
    std::size_t a = 0;
    bool first = true;
    while (a <= t.size()) {
      std::size_t b = t.find('*', a);
      if (b == std::string::npos) b = t.size();
      const std::string factor = t.substr(a, b - a);
      const std::size_t factor_at = t_at + a;
      if (factor.empty()) p.fail_at(factor_at, "empty factor in '" + tok + "'");
      if (const auto x = first ? grammar::parse_number(factor) : std::nullopt) {
        c *= *x;
      } else {
        // A leading factor spelt as a number but not one (1e-400) is no variable either.
        const bool numeral = std::isdigit(static_cast<unsigned char>(factor[0])) || factor[0] == '.';
        if (first && numeral && factor.find('^') == std::string::npos && s.index_of(factor) < 0)
          p.fail_at(factor_at, number_error(factor));
        int e = 1;
        std::string name = factor;
        if (auto hat = factor.rfind('^'); hat != std::string::npos) {
          auto ex = grammar::parse_number(factor.substr(hat + 1));
          if (!ex) p.fail_at(factor_at + hat + 1, "bad exponent in '" + factor + "'");
          if (!(*ex >= 1 && *ex <= 64) || *ex != std::floor(*ex))
            p.fail_at(factor_at + hat + 1, "the exponent in '" + factor + "' must be a whole number in [1, 64]");
          e = static_cast<int>(*ex);
          name = factor.substr(0, hat);
        }
        m = multiply(m, {{lookup(s, name, p, factor_at), e}});
      }
      first = false;
      a = b + 1;
    }
    out.add_term(m, c);
    expect_term = false;
  }
  if (expect_term) p.fail_at(tokens.back().at, "polynomial ends with an operator");
  return out;
}

}  // namespace

System parse_system(std::string_view text, const std::string& file) {
  System s;
  int line_no = 0;
  std::size_t pos = 0;
  bool header_done[6] = {false, false, false, false, false, false};
  std::set<std::string> tags;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // a CRLF checkout
    if (line.empty() || line[0] == '#') continue;  // blank lines and comments, anywhere
    LineParser p(line, file, line_no);
    if (!header_done[0]) {
      if (line != kMagic) p.fail("not a taskgrasp equation file (expected '" + std::string(kMagic) + "')");
      header_done[0] = true;
      continue;
    }
    const std::string kw = p.word();
    if (kw == "tool") s.tool_version = p.word(), header_done[1] = true, p.expect_end();
    else if (kw == "spec") s.spec_hash = p.word(), header_done[2] = true, p.expect_end();
    else if (kw == "task") s.task = p.task_name(), header_done[3] = true;
    else if (kw == "form") {
      const std::string f = p.word();
      if (f == "original") s.form = Form::kOriginal;
      else if (f == "canonical") s.form = Form::kCanonical;
      else p.fail("unknown form '" + f + "'");
      header_done[4] = true;
      p.expect_end();
    } else if (kw == "redundant") {
      s.redundant = whole(p, 0, 1e9, "the redundant count");
      header_done[5] = true;
      p.expect_end();
    } else if (kw == "var") {
      p.skip();
      const std::size_t name_at = p.pos();
      const std::string name = p.word();
      p.expect("[");
      const double lo = p.number();
      p.expect(",");
      const double hi = p.number();
      p.expect("]");
      p.expect_end();
      if (s.index_of(name) >= 0) p.fail_at(name_at, "duplicate variable '" + name + "'");
      if (!(lo <= hi)) p.fail_at(name_at, "variable '" + name + "' has an empty range (" + format_number(lo) + " > " + format_number(hi) + ")");
      s.add_variable(name, {lo, hi});
    } else if (kw == "eq" || kw == "sq" || kw == "mul" || kw == "bern") {
      Equation e;
      p.skip();
      const std::size_t tag_at = p.pos();
      e.tag = p.word();
      if (!tags.insert(e.tag).second) p.fail_at(tag_at, "duplicate equation tag '" + e.tag + "'");
      // A variable's name up to one of `stops`, an unknown one told at its start.
      const auto variable_until = [&](std::string_view stops) {
        p.skip();
        const std::size_t at = p.pos();
        return lookup(s, p.until(stops), p, at);
      };
      p.expect("@");
      e.origin = p.until(":");
      p.expect(":");
      if (kw == "eq") {
        e.kind = Equation::Kind::kPolynomial;
        const std::string_view rest = p.rest();
        const std::size_t eqpos = rest.rfind(" = 0");
        if (eqpos == std::string_view::npos || eqpos + 4 != rest.size()) p.fail("expected '... = 0'");
        e.poly = parse_polynomial(rest.substr(0, eqpos), p.pos(), s, p);
      } else {
        e.target = variable_until("=");
        p.expect("=");
        if (kw == "sq") {
          e.kind = Equation::Kind::kSquare;
          e.a = variable_until("^");
          p.expect("^2");
        } else if (kw == "mul") {
          e.kind = Equation::Kind::kProduct;
          e.a = variable_until("*");
          p.expect("*");
          e.b = variable_until(" ");
        } else {
          e.kind = Equation::Kind::kBernstein;
          p.expect("B(");
          e.a = variable_until(",;");
          bool bivariate = false;
          p.skip();
          if (p.rest().substr(0, 1) == ",") {
            p.expect(",");
            e.b = variable_until(";");
            bivariate = true;
          }
          p.expect(";");
          e.f.degree_u = whole(p, 0, 64, "a Bernstein degree");
          if (bivariate) {
            p.expect(",");
            e.f.degree_v = whole(p, 0, 64, "a Bernstein degree");
          }
          p.expect(";");
          for (int i = 0; i <= e.f.degree_u; ++i) {
            if (i) p.expect(";");
            for (int j = 0; j <= e.f.degree_v; ++j) e.f.coefficients.push_back(p.number());
          }
          p.expect(")");
        }
      }
      if (kw != "eq") p.expect_end();  // an eq line ends at its ' = 0'
      s.equations.push_back(std::move(e));
    } else {
      p.fail("unknown line kind '" + kw + "'");
    }
  }
  if (!header_done[0]) throw SpecError({file, 1, 1}, "not a taskgrasp equation file (empty)");
  static const char* header_names[6] = {"", "tool", "spec", "task", "form", "redundant"};
  for (int k = 1; k < 6; ++k)
    if (!header_done[k]) throw SpecError({file, 1, 1}, std::string("the header has no '") + header_names[k] + "' line");
  return s;
}

}  // namespace taskgrasp::compiler
