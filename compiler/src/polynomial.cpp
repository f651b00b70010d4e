#include "taskgrasp/compiler/polynomial.h"

#include <algorithm>
#include <cmath>

namespace taskgrasp::compiler {

Monomial multiply(const Monomial& a, const Monomial& b) {
  Monomial out;
  out.reserve(a.size() + b.size());
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].first < b[j].first)) out.push_back(a[i++]);
    else if (i == a.size() || b[j].first < a[i].first) out.push_back(b[j++]);
    else {
      out.emplace_back(a[i].first, a[i].second + b[j].second);
      ++i;
      ++j;
    }
  }
  return out;
}

Polynomial Polynomial::constant(double c) {
  Polynomial p;
  p.add_term({}, c);
  return p;
}

Polynomial Polynomial::variable(int index, double coefficient) {
  Polynomial p;
  p.add_term({{index, 1}}, coefficient);
  return p;
}

int Polynomial::degree() const {
  int d = -1;
  for (const auto& [m, c] : terms_) {
    int k = 0;
    for (const auto& f : m) k += f.second;
    d = std::max(d, k);
  }
  return d;
}

double Polynomial::coefficient(const Monomial& m) const {
  auto it = terms_.find(m);
  return it == terms_.end() ? 0.0 : it->second;
}

double Polynomial::linear_coefficient(int index) const {
  double c = 0.0;
  for (const auto& [m, k] : terms_) {
    for (const auto& f : m) {
      if (f.first != index) continue;
      if (m.size() != 1 || f.second != 1) return 0.0;
      c = k;
    }
  }
  return c;
}

bool Polynomial::contains(int index) const {
  for (const auto& [m, k] : terms_)
    for (const auto& f : m)
      if (f.first == index) return true;
  return false;
}

void Polynomial::add_term(const Monomial& m, double c) {
  if (c == 0.0) return;
  auto [it, fresh] = terms_.emplace(m, c);
  if (!fresh) {
    it->second += c;
    if (it->second == 0.0) terms_.erase(it);
  }
}

Polynomial& Polynomial::operator+=(const Polynomial& o) {
  for (const auto& [m, c] : o.terms_) add_term(m, c);
  return *this;
}

Polynomial& Polynomial::operator-=(const Polynomial& o) {
  for (const auto& [m, c] : o.terms_) add_term(m, -c);
  return *this;
}

Polynomial& Polynomial::operator*=(double c) {
  if (c == 0.0) {
    terms_.clear();
    return *this;
  }
  for (auto& [m, k] : terms_) k *= c;
  return *this;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  Polynomial out;
  for (const auto& [ma, ca] : a.terms_)
    for (const auto& [mb, cb] : b.terms_) out.add_term(multiply(ma, mb), ca * cb);
  return out;
}

Polynomial Polynomial::substituted(int index, const Polynomial& value) const {
  Polynomial out;
  for (const auto& [m, c] : terms_) {
    Monomial rest;
    int power = 0;
    for (const auto& f : m) {
      if (f.first == index) power = f.second;
      else rest.push_back(f);
    }
    Polynomial term;
    term.add_term(rest, c);
    for (int k = 0; k < power; ++k) term = term * value;
    out += term;
  }
  return out;
}

Polynomial Polynomial::renumbered(const std::vector<int>& map) const {
  Polynomial out;
  for (const auto& [m, c] : terms_) {
    Monomial r;
    for (const auto& f : m) r.emplace_back(map[static_cast<std::size_t>(f.first)], f.second);
    std::sort(r.begin(), r.end());
    out.add_term(r, c);
  }
  return out;
}

double Polynomial::evaluate(const std::vector<double>& x) const {
  double s = 0.0;
  for (const auto& [m, c] : terms_) {
    double t = c;
    for (const auto& f : m) t *= f.second == 1 ? x[static_cast<std::size_t>(f.first)] : std::pow(x[static_cast<std::size_t>(f.first)], f.second);
    s += t;
  }
  return s;
}

double Polynomial::derivative(int index, const std::vector<double>& x) const {
  double s = 0.0;
  for (const auto& [m, c] : terms_) {
    double t = c;
    bool has = false;
    for (const auto& f : m) {
      const double xv = x[static_cast<std::size_t>(f.first)];
      if (f.first == index) {
        has = true;
        t *= f.second * std::pow(xv, f.second - 1);
      } else {
        t *= std::pow(xv, f.second);
      }
    }
    if (has) s += t;
  }
  return s;
}

}  // namespace taskgrasp::compiler
