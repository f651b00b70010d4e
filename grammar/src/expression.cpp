#include "taskgrasp/grammar/expression.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace taskgrasp::grammar {

std::string format_number(double x) {
  if (x == 0.0) return "0";  // also folds -0
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

std::string format_significant(double x, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string format_degrees(double rad) { return format_significant(rad * 180.0 / std::numbers::pi, 6); }

std::optional<double> parse_number(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  if (text.empty()) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  double x = 0.0;
  auto res = std::from_chars(text.data(), text.data() + text.size(), x);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size()) return std::nullopt;
  if (!std::isfinite(x)) return std::nullopt;
  return x;
}

namespace {

// Recursive-descent parser: sum := term (('+'|'-') term)*; term := unary (('*'|'/') unary)*;
// unary := '-' unary | power; power := atom ('^' unary)?; atom := number | name | name(args) | (sum).
class Parser {
 public:
  Parser(std::string_view s, const NumberLookup& lookup, const SourceLocation& where, const KnownNames& known)
      : s_(s), lookup_(lookup), where_(where), known_(known) {}

  double parse() {
    const double v = sum();
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw SpecError(where_, "in expression '${" + std::string(s_) + "}': " + what);
  }
  void skip() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double sum() {
    double v = term();
    for (;;) {
      if (eat('+')) v += term();
      else if (eat('-')) v -= term();
      else return v;
    }
  }
  double term() {
    double v = unary();
    for (;;) {
      if (eat('*')) v *= unary();
      else if (eat('/')) {
        const double d = unary();
        if (d == 0.0) fail("division by zero");
        v /= d;
      } else return v;
    }
  }
  double unary() {
    // Every recursion (parentheses, arguments, signs, powers) passes through here.
    struct Depth {
      int& d;
      explicit Depth(int& x) : d(++x) {}
      ~Depth() { --d; }
    } guard(depth_);
    if (depth_ > kMaxDepth) fail("nested too deeply");
    if (eat('-')) return -unary();
    if (eat('+')) return unary();
    return power();
  }
  double power() {
    const double base = atom();
    if (eat('^')) return std::pow(base, unary());
    return base;
  }
  double atom() {
    skip();
    if (pos_ >= s_.size()) fail("unexpected end");
    const char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      const double v = sum();
      if (!eat(')')) fail("missing ')'");
      return v;
    }
    if ((c >= '0' && c <= '9') || c == '.') {
      double x = 0.0;
      auto res = std::from_chars(s_.data() + pos_, s_.data() + s_.size(), x);
      if (res.ec != std::errc()) fail("bad number");
      pos_ = static_cast<std::size_t>(res.ptr - s_.data());
      return x;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_' ||
                                  s_[pos_] == '.'))
        ++pos_;
      const std::string name(s_.substr(start, pos_ - start));
      if (eat('(')) return call(name);
      if (name == "pi") return std::numbers::pi;
      if (auto v = lookup_(name)) return *v;
      std::string hint;
      if (known_)
        if (const std::string close = closest_match(name, known_()); !close.empty()) hint = " (did you mean '" + close + "'?)";
      fail("unknown parameter '" + name + "'" + hint);
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }
  double call(const std::string& f) {
    std::vector<double> args;
    if (!eat(')')) {
      do args.push_back(sum());
      while (eat(','));
      if (!eat(')')) fail("missing ')' after arguments of " + f);
    }
    auto need = [&](std::size_t n) {
      if (args.size() != n) fail(f + " takes " + std::to_string(n) + " argument(s)");
    };
    if (f == "min" || f == "max") {
      if (args.empty()) fail(f + " needs arguments");
      double v = args[0];
      for (double a : args) v = f == "min" ? std::min(v, a) : std::max(v, a);
      return v;
    }
    if (f == "atan2") { need(2); return std::atan2(args[0], args[1]); }
    need(1);
    const double x = args[0];
    if (f == "sin") return std::sin(x);
    if (f == "cos") return std::cos(x);
    if (f == "tan") return std::tan(x);
    if (f == "asin") { if (x < -1 || x > 1) fail("asin outside [-1,1]"); return std::asin(x); }
    if (f == "acos") { if (x < -1 || x > 1) fail("acos outside [-1,1]"); return std::acos(x); }
    if (f == "atan") return std::atan(x);
    if (f == "sqrt") { if (x < 0) fail("sqrt of a negative number"); return std::sqrt(x); }
    if (f == "abs") return std::abs(x);
    if (f == "floor") return std::floor(x);
    if (f == "ceil") return std::ceil(x);
    if (f == "round") return std::round(x);
    fail("unknown function '" + f + "'");
  }

  std::string_view s_;
  const NumberLookup& lookup_;
  const SourceLocation& where_;
  const KnownNames& known_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  static constexpr int kMaxDepth = 200;
};

}  // namespace

double evaluate_expression(std::string_view expression, const NumberLookup& lookup, const SourceLocation& where,
                           const KnownNames& known) {
  const double v = Parser(expression, lookup, where, known).parse();
  if (!std::isfinite(v)) throw SpecError(where, "expression '${" + std::string(expression) + "}' is not finite");
  return v;
}

}  // namespace taskgrasp::grammar
