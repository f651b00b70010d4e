#include "taskgrasp/compiler/transforms.h"

#include <Eigen/SVD>

#include <algorithm>
#include <functional>
#include <cmath>
#include <map>
#include <stdexcept>

namespace taskgrasp::compiler {
namespace {

Interval mul(Interval a, Interval b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

Interval square(Interval a) {
  const double lo2 = a.lo * a.lo, hi2 = a.hi * a.hi;
  if (a.lo <= 0 && a.hi >= 0) return {0.0, std::max(lo2, hi2)};
  return {std::min(lo2, hi2), std::max(lo2, hi2)};
}

/// Removes variables flagged in `drop`, renumbering every equation.
System drop_variables(const System& s, const std::vector<bool>& drop) {
  System out = s;
  out.variables.clear();
  std::vector<int> map(s.variables.size(), -1);
  for (std::size_t i = 0; i < s.variables.size(); ++i) {
    if (drop[i]) continue;
    map[i] = static_cast<int>(out.variables.size());
    out.variables.push_back(s.variables[i]);
  }
  out.reindex();
  for (auto& e : out.equations) {
    e.poly = e.poly.renumbered(map);
    auto re = [&](int& v) {
      if (v >= 0) v = map[static_cast<std::size_t>(v)];
    };
    re(e.target);
    re(e.a);
    re(e.b);
  }
  return out;
}

}  // namespace

System eliminate_positions(const System& original) {
  System s = original;
  std::vector<bool> drop(s.variables.size(), false);
  // Solve `eq` for `v` (linear, coefficient +-1 or any nonzero) and substitute everywhere.
  auto eliminate = [&](std::size_t eq_index, int v) {
    const Equation& e = s.equations[eq_index];
    const double c = e.poly.linear_coefficient(v);
    if (c == 0.0) throw std::logic_error("cannot eliminate " + s.variable(v).name + " from " + e.tag);
    Polynomial value = e.poly - Polynomial::variable(v, c);
    value *= -1.0 / c;
    s.equations.erase(s.equations.begin() + static_cast<std::ptrdiff_t>(eq_index));
    for (auto& other : s.equations)
      if (other.kind == Equation::Kind::kPolynomial && other.poly.contains(v)) other.poly = other.poly.substituted(v, value);
    drop[static_cast<std::size_t>(v)] = true;
  };
  // Joint points, in order: each defines its child's r (coefficient -1).
  for (std::size_t i = 0; i < s.equations.size();) {
    const Equation& e = s.equations[i];
    if (e.tag.rfind("joint.point[", 0) == 0) {
      int target = -1;
      for (const auto& [m, c] : e.poly.terms())
        if (m.size() == 1 && m[0].second == 1 && c == -1.0 && s.variable(m[0].first).name.find(".r.") != std::string::npos)
          target = m[0].first;
      if (target < 0) throw std::logic_error("joint point equation without child position: " + e.tag);
      eliminate(i, target);
      continue;
    }
    ++i;
  }
  // The object position from the first contact's point equations.
  for (const char* axis : {"x", "y", "z"}) {
    const int v = s.index_of(std::string("object.r.") + axis);
    if (v < 0) continue;
    for (std::size_t i = 0; i < s.equations.size(); ++i) {
      const Equation& e = s.equations[i];
      if (e.tag.rfind("contact.point[", 0) == 0 && e.kind == Equation::Kind::kPolynomial && e.poly.linear_coefficient(v) != 0.0) {
        eliminate(i, v);
        break;
      }
    }
  }
  for (auto& e : s.equations)
    if (e.tag.rfind("contact.point[", 0) == 0) e.origin = "3.15 loop";
  return drop_variables(s, drop);
}

System to_canonical(const System& original) {
  System s = original;
  s.form = Form::kCanonical;
  struct Aux {
    Equation::Kind kind;
    int a, b;
    Interval range;
  };
  std::map<std::string, Aux> aux;  // by name
  std::map<Monomial, std::string> aux_of;
  std::map<std::string, int> index;  // aux name -> provisional index (>= nv)
  const int nv0 = s.nv();
  std::vector<Interval> ranges;
  for (const auto& v : s.variables) ranges.push_back(v.range);
  std::vector<std::string> names;
  for (const auto& v : s.variables) names.push_back(v.name);

  // Provisional variable for a monomial of degree >= 2; returns its index.
  std::function<int(const Monomial&)> define = [&](const Monomial& m) -> int {
    if (auto it = aux_of.find(m); it != aux_of.end()) return index[it->second];
    int a = -1, b = -1;
    Equation::Kind kind;
    if (m.size() == 1 && m[0].second == 2) {
      kind = Equation::Kind::kSquare;
      a = m[0].first;
    } else {
      kind = Equation::Kind::kProduct;
      // Split off the factor with the greatest name; the rest recursively.
      std::size_t last = 0;
      for (std::size_t k = 1; k < m.size(); ++k)
        if (names[static_cast<std::size_t>(m[k].first)] > names[static_cast<std::size_t>(m[last].first)]) last = k;
      Monomial rest = m;
      if (--rest[last].second == 0) rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(last));
      int degree_rest = 0;
      for (const auto& f : rest) degree_rest += f.second;
      a = degree_rest == 1 ? rest[0].first : define(rest);
      b = m[last].first;
      if (a == b) kind = Equation::Kind::kSquare;
      else if (names[static_cast<std::size_t>(a)] > names[static_cast<std::size_t>(b)]) std::swap(a, b);
    }
    const std::string name = kind == Equation::Kind::kSquare
                                 ? "sq[" + names[static_cast<std::size_t>(a)] + "]"
                                 : "mul[" + names[static_cast<std::size_t>(a)] + "," + names[static_cast<std::size_t>(b)] + "]";
    const Interval r = kind == Equation::Kind::kSquare ? square(ranges[static_cast<std::size_t>(a)])
                                                       : mul(ranges[static_cast<std::size_t>(a)], ranges[static_cast<std::size_t>(b)]);
    const int id = static_cast<int>(names.size());
    names.push_back(name);
    ranges.push_back(r);
    aux[name] = {kind, a, b, r};
    aux_of[m] = name;
    index[name] = id;
    return id;
  };

  for (auto& e : s.equations) {
    if (e.kind != Equation::Kind::kPolynomial || e.poly.degree() <= 1) continue;
    Polynomial lin;
    for (const auto& [m, c] : e.poly.terms()) {
      int d = 0;
      for (const auto& f : m) d += f.second;
      if (d <= 1) lin.add_term(m, c);
      else lin.add_term({{define(m), 1}}, c);
    }
    e.poly = lin;
  }
  // Final numbering: originals, then auxiliaries sorted by name.
  std::vector<int> map(names.size());
  for (int i = 0; i < nv0; ++i) map[static_cast<std::size_t>(i)] = i;
  int next = nv0;
  for (const auto& [name, def] : aux) map[static_cast<std::size_t>(index[name])] = next++;
  for (const auto& [name, def] : aux) s.add_variable(name, def.range);
  for (auto& e : s.equations)
    if (e.kind == Equation::Kind::kPolynomial) e.poly = e.poly.renumbered(map);
  for (const auto& [name, def] : aux) {
    Equation e;
    e.kind = def.kind;
    e.tag = "aux." + name;
    e.origin = def.kind == Equation::Kind::kSquare ? "3.27" : "3.28";
    e.target = s.index_of(name);
    e.a = map[static_cast<std::size_t>(def.a)];
    e.b = def.kind == Equation::Kind::kProduct ? map[static_cast<std::size_t>(def.b)] : -1;
    s.equations.push_back(std::move(e));
  }
  return s;
}

std::vector<double> extend_point(const System& original, const std::vector<double>& x, const System& target) {
  std::vector<double> out(target.variables.size(), 0.0);
  std::vector<bool> known(target.variables.size(), false);
  for (std::size_t i = 0; i < target.variables.size(); ++i) {
    const int k = original.index_of(target.variables[i].name);
    if (k >= 0) {
      out[i] = x[static_cast<std::size_t>(k)];
      known[i] = true;
    }
  }
  // Auxiliaries may depend on each other: repeat until all are known.
  bool progress = true;
  while (progress) {
    progress = false;
    for (const auto& e : target.equations) {
      if (e.kind != Equation::Kind::kSquare && e.kind != Equation::Kind::kProduct) continue;
      const auto t = static_cast<std::size_t>(e.target);
      if (known[t]) continue;
      const auto a = static_cast<std::size_t>(e.a);
      const std::size_t b = e.kind == Equation::Kind::kSquare ? a : static_cast<std::size_t>(e.b);
      if (!known[a] || !known[b]) continue;
      out[t] = out[a] * out[b];
      known[t] = true;
      progress = true;
    }
  }
  return out;
}

double max_residual(const System& system, const std::vector<double>& x) {
  double r = 0.0;
  for (const auto& e : system.equations) r = std::max(r, std::abs(e.residual(x)));
  return r;
}

double max_relative_residual(const System& system, const std::vector<double>& x) {
  double worst = 0.0;
  auto at = [&](int i) { return x[static_cast<std::size_t>(i)]; };
  for (const auto& e : system.equations) {
    double scale = 1.0;
    switch (e.kind) {
      case Equation::Kind::kPolynomial:
        for (const auto& [m, c] : e.poly.terms()) {
          double t = c;
          for (const auto& [var, power] : m)
            for (int k = 0; k < power; ++k) t *= at(var);
          scale = std::max(scale, std::abs(t));
        }
        break;
      case Equation::Kind::kSquare:
        scale = std::max({scale, std::abs(at(e.target)), at(e.a) * at(e.a)});
        break;
      case Equation::Kind::kProduct:
        scale = std::max({scale, std::abs(at(e.target)), std::abs(at(e.a) * at(e.b))});
        break;
      case Equation::Kind::kBernstein:
        scale = std::max(scale, std::abs(at(e.target)));
        break;
    }
    worst = std::max(worst, std::abs(e.residual(x)) / scale);
  }
  return worst;
}

int numerical_dimension(const System& system, const std::vector<double>& x, double tolerance) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(system.ne(), system.nv());
  for (int r = 0; r < system.ne(); ++r) {
    const Equation& e = system.equations[static_cast<std::size_t>(r)];
    auto at = [&](int i) { return x[static_cast<std::size_t>(i)]; };
    switch (e.kind) {
      case Equation::Kind::kPolynomial:
        for (const auto& [m, c] : e.poly.terms())
          for (const auto& f : m) j(r, f.first) = e.poly.derivative(f.first, x);
        break;
      case Equation::Kind::kSquare:
        j(r, e.target) = 1.0;
        j(r, e.a) -= 2.0 * at(e.a);
        break;
      case Equation::Kind::kProduct:
        j(r, e.target) = 1.0;
        j(r, e.a) -= at(e.b);
        j(r, e.b) -= at(e.a);
        break;
      case Equation::Kind::kBernstein: {
        j(r, e.target) = 1.0;
        const double h = 1e-6;
        const double u = e.a >= 0 ? at(e.a) : 0.0, v = e.b >= 0 ? at(e.b) : 0.0;
        if (e.a >= 0) j(r, e.a) = -(e.f.evaluate(u + h, v) - e.f.evaluate(u - h, v)) / (2 * h);
        if (e.b >= 0) j(r, e.b) = -(e.f.evaluate(u, v + h) - e.f.evaluate(u, v - h)) / (2 * h);
        break;
      }
    }
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
  const auto& sv = svd.singularValues();
  const double smax = sv.size() ? sv(0) : 0.0;
  int rank = 0;
  for (int i = 0; i < sv.size(); ++i)
    if (sv(i) > tolerance * std::max(1.0, smax)) ++rank;
  return system.nv() - rank;
}

}  // namespace taskgrasp::compiler
