#include "taskgrasp/solver/evaluator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace taskgrasp::solver {

using compiler::Equation;

namespace {

double ipow(double x, int n) {
  double r = 1.0;
  for (int k = 0; k < n; ++k) r *= x;
  return r;
}

// De Casteljau on one line of n+1 values (in place), returns the value at t.
double casteljau(double* w, int n, double t) {
  for (int l = 0; l < n; ++l)
    for (int i = 0; i < n - l; ++i) w[i] = (1.0 - t) * w[i] + t * w[i + 1];
  return w[0];
}

}  // namespace

double bernstein_value(const grammar::BernsteinPoly& f, double u, double v) {
  const int m = f.degree_u, n = f.degree_v;
  if (m > 31 || n > 31) return f.evaluate(u, v);
  double col[32], row[32];
  for (int i = 0; i <= m; ++i) {
    for (int j = 0; j <= n; ++j) row[j] = f.coefficient(i, j);
    col[i] = casteljau(row, n, v);
  }
  return casteljau(col, m, u);
}

grammar::BernsteinPoly bernstein_derivative_u(const grammar::BernsteinPoly& f) {
  grammar::BernsteinPoly d;
  const int m = f.degree_u, n = f.degree_v;
  d.degree_v = n;
  if (m == 0) {
    d.degree_u = 0;
    d.coefficients.assign(static_cast<std::size_t>(n + 1), 0.0);
    return d;
  }
  d.degree_u = m - 1;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j <= n; ++j) d.coefficients.push_back(m * (f.coefficient(i + 1, j) - f.coefficient(i, j)));
  return d;
}

grammar::BernsteinPoly bernstein_derivative_v(const grammar::BernsteinPoly& f) {
  grammar::BernsteinPoly d;
  const int m = f.degree_u, n = f.degree_v;
  d.degree_u = m;
  if (n == 0) {
    d.degree_v = 0;
    d.coefficients.assign(static_cast<std::size_t>(m + 1), 0.0);
    return d;
  }
  d.degree_v = n - 1;
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j < n; ++j) d.coefficients.push_back(n * (f.coefficient(i, j + 1) - f.coefficient(i, j)));
  return d;
}

Evaluator::Evaluator(const compiler::System& system) : nv_(system.nv()) {
  for (const Equation& src : system.equations) {
    Eq q;
    q.kind = src.kind;
    auto local = [&](int v) {
      return static_cast<int>(std::lower_bound(q.vars.begin(), q.vars.end(), v) - q.vars.begin());
    };
    switch (src.kind) {
      case Equation::Kind::kPolynomial: {
        for (const auto& [m, c] : src.poly.terms())
          for (const auto& f : m) q.vars.push_back(f.first);
        std::sort(q.vars.begin(), q.vars.end());
        q.vars.erase(std::unique(q.vars.begin(), q.vars.end()), q.vars.end());
        q.term_begin = static_cast<int>(terms_.size());
        for (const auto& [m, c] : src.poly.terms()) {
          Term t;
          t.coef = c;
          t.begin = static_cast<int>(factors_.size());
          for (const auto& f : m) factors_.push_back({local(f.first), f.second});
          t.end = static_cast<int>(factors_.size());
          terms_.push_back(t);
        }
        q.term_end = static_cast<int>(terms_.size());
        break;
      }
      case Equation::Kind::kSquare:
      case Equation::Kind::kProduct:
      case Equation::Kind::kBernstein: {
        q.vars.push_back(src.target);
        if (src.a >= 0) q.vars.push_back(src.a);
        if (src.kind != Equation::Kind::kSquare && src.b >= 0) q.vars.push_back(src.b);
        std::sort(q.vars.begin(), q.vars.end());
        q.vars.erase(std::unique(q.vars.begin(), q.vars.end()), q.vars.end());
        if (q.vars.size() < (src.kind == Equation::Kind::kSquare ? 2u : 1u) ||
            std::count(q.vars.begin(), q.vars.end(), src.target) != 1)
          throw std::invalid_argument("Evaluator: malformed equation '" + src.tag + "'");
        q.t = local(src.target);
        q.a = src.a >= 0 ? local(src.a) : -1;
        q.b = src.kind == Equation::Kind::kSquare ? q.a : (src.b >= 0 ? local(src.b) : -1);
        if (src.target == src.a || (src.kind != Equation::Kind::kSquare && src.target == src.b))
          throw std::invalid_argument("Evaluator: equation '" + src.tag + "' defines a variable by itself");
        if (src.kind == Equation::Kind::kBernstein) {
          Bern b;
          b.f = src.f;
          b.fu = bernstein_derivative_u(src.f);
          b.fv = bernstein_derivative_v(src.f);
          b.fi = to_interval(src.f);
          b.fui = derivative_u(b.fi);
          b.fvi = derivative_v(b.fi);
          q.bern = static_cast<int>(berns_.size());
          berns_.push_back(std::move(b));
        }
        break;
      }
    }
    for (int v : q.vars)
      if (v < 0 || v >= nv_) throw std::invalid_argument("Evaluator: equation '" + src.tag + "' uses an unknown variable");
    eqs_.push_back(std::move(q));
  }
}

double Evaluator::residual(int e, const std::vector<double>& x) const {
  const Eq& q = eqs_[static_cast<std::size_t>(e)];
  auto at = [&](int l) { return x[static_cast<std::size_t>(q.vars[static_cast<std::size_t>(l)])]; };
  switch (q.kind) {
    case Equation::Kind::kPolynomial: {
      double s = 0.0;
      for (int k = q.term_begin; k < q.term_end; ++k) {
        const Term& t = terms_[static_cast<std::size_t>(k)];
        double p = t.coef;
        for (int f = t.begin; f < t.end; ++f) p *= ipow(at(factors_[static_cast<std::size_t>(f)].local), factors_[static_cast<std::size_t>(f)].exponent);
        s += p;
      }
      return s;
    }
    case Equation::Kind::kSquare: return at(q.t) - at(q.a) * at(q.a);
    case Equation::Kind::kProduct: return at(q.t) - at(q.a) * at(q.b);
    case Equation::Kind::kBernstein: {
      const auto& b = berns_[static_cast<std::size_t>(q.bern)];
      return at(q.t) - bernstein_value(b.f, q.a >= 0 ? at(q.a) : 0.0, q.b >= 0 ? at(q.b) : 0.0);
    }
  }
  return 0.0;
}

void Evaluator::residuals(const std::vector<double>& x, Eigen::VectorXd& r) const {
  r.resize(ne());
  for (int e = 0; e < ne(); ++e) r(e) = residual(e, x);
}

double Evaluator::scale(int e, const std::vector<double>& x) const {
  const Eq& q = eqs_[static_cast<std::size_t>(e)];
  auto at = [&](int l) { return x[static_cast<std::size_t>(q.vars[static_cast<std::size_t>(l)])]; };
  double s = 1.0;
  switch (q.kind) {
    case Equation::Kind::kPolynomial:
      for (int k = q.term_begin; k < q.term_end; ++k) {
        const Term& t = terms_[static_cast<std::size_t>(k)];
        double p = t.coef;
        for (int f = t.begin; f < t.end; ++f) p *= ipow(at(factors_[static_cast<std::size_t>(f)].local), factors_[static_cast<std::size_t>(f)].exponent);
        s = std::max(s, std::abs(p));
      }
      return s;
    case Equation::Kind::kSquare: return std::max({s, std::abs(at(q.t)), at(q.a) * at(q.a)});
    case Equation::Kind::kProduct: return std::max({s, std::abs(at(q.t)), std::abs(at(q.a) * at(q.b))});
    case Equation::Kind::kBernstein: {
      const auto& b = berns_[static_cast<std::size_t>(q.bern)];
      const double f = bernstein_value(b.f, q.a >= 0 ? at(q.a) : 0.0, q.b >= 0 ? at(q.b) : 0.0);
      return std::max({s, std::abs(at(q.t)), std::abs(f)});
    }
  }
  return s;
}

double Evaluator::relative_residual(const std::vector<double>& x) const {
  double r = 0.0;
  for (int e = 0; e < ne(); ++e) r = std::max(r, std::abs(residual(e, x)) / scale(e, x));
  return r;
}

void Evaluator::gradient(int e, const std::vector<double>& x, double* g) const {
  const Eq& q = eqs_[static_cast<std::size_t>(e)];
  auto at = [&](int l) { return x[static_cast<std::size_t>(q.vars[static_cast<std::size_t>(l)])]; };
  std::fill(g, g + q.vars.size(), 0.0);
  switch (q.kind) {
    case Equation::Kind::kPolynomial:
      for (int k = q.term_begin; k < q.term_end; ++k) {
        const Term& t = terms_[static_cast<std::size_t>(k)];
        for (int f = t.begin; f < t.end; ++f) {
          const Factor& ff = factors_[static_cast<std::size_t>(f)];
          double p = t.coef * ff.exponent * ipow(at(ff.local), ff.exponent - 1);
          for (int o = t.begin; o < t.end; ++o)
            if (o != f) p *= ipow(at(factors_[static_cast<std::size_t>(o)].local), factors_[static_cast<std::size_t>(o)].exponent);
          g[ff.local] += p;
        }
      }
      return;
    case Equation::Kind::kSquare:
      g[q.t] += 1.0;
      g[q.a] -= 2.0 * at(q.a);
      return;
    case Equation::Kind::kProduct:
      g[q.t] += 1.0;
      g[q.a] -= at(q.b);
      g[q.b] -= at(q.a);
      return;
    case Equation::Kind::kBernstein: {
      const auto& b = berns_[static_cast<std::size_t>(q.bern)];
      const double u = q.a >= 0 ? at(q.a) : 0.0, v = q.b >= 0 ? at(q.b) : 0.0;
      g[q.t] += 1.0;
      if (q.a >= 0) g[q.a] -= bernstein_value(b.fu, u, v);
      if (q.b >= 0) g[q.b] -= bernstein_value(b.fv, u, v);
      return;
    }
  }
}

Eigen::SparseMatrix<double> Evaluator::jacobian(const std::vector<double>& x) const {
  std::vector<Eigen::Triplet<double>> trip;
  std::vector<double> g;
  for (int e = 0; e < ne(); ++e) {
    const auto& vars = variables(e);
    g.resize(vars.size());
    gradient(e, x, g.data());
    for (std::size_t k = 0; k < vars.size(); ++k) trip.emplace_back(e, vars[k], g[k]);
  }
  Eigen::SparseMatrix<double> j(ne(), nv_);
  j.setFromTriplets(trip.begin(), trip.end());
  return j;
}

Eigen::MatrixXd Evaluator::dense_jacobian(const std::vector<double>& x) const {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(ne(), nv_);
  std::vector<double> g;
  for (int e = 0; e < ne(); ++e) {
    const auto& vars = variables(e);
    g.resize(vars.size());
    gradient(e, x, g.data());
    for (std::size_t k = 0; k < vars.size(); ++k) j(e, vars[k]) = g[k];
  }
  return j;
}

Interval Evaluator::residual(int e, const std::vector<Interval>& box) const {
  const Eq& q = eqs_[static_cast<std::size_t>(e)];
  auto at = [&](int l) { return box[static_cast<std::size_t>(q.vars[static_cast<std::size_t>(l)])]; };
  switch (q.kind) {
    case Equation::Kind::kPolynomial: {
      Interval s = point_interval(0.0);
      for (int k = q.term_begin; k < q.term_end; ++k) {
        const Term& t = terms_[static_cast<std::size_t>(k)];
        Interval p = point_interval(t.coef);
        for (int f = t.begin; f < t.end; ++f)
          p = mul(p, power(at(factors_[static_cast<std::size_t>(f)].local), factors_[static_cast<std::size_t>(f)].exponent));
        s = k == q.term_begin ? p : add(s, p);
      }
      return s;
    }
    case Equation::Kind::kSquare: return sub(at(q.t), sqr(at(q.a)));
    case Equation::Kind::kProduct: return sub(at(q.t), mul(at(q.a), at(q.b)));
    case Equation::Kind::kBernstein: {
      const auto& b = berns_[static_cast<std::size_t>(q.bern)];
      const Interval zero = point_interval(0.0);
      return sub(at(q.t), bernstein_range(b.fi, q.a >= 0 ? at(q.a) : zero, q.b >= 0 ? at(q.b) : zero));
    }
  }
  return entire_interval();
}

void Evaluator::gradient(int e, const std::vector<Interval>& box, Interval* g) const {
  const Eq& q = eqs_[static_cast<std::size_t>(e)];
  auto at = [&](int l) { return box[static_cast<std::size_t>(q.vars[static_cast<std::size_t>(l)])]; };
  std::vector<bool> set(q.vars.size(), false);
  auto accumulate = [&](int l, const Interval& d) {
    g[l] = set[static_cast<std::size_t>(l)] ? add(g[l], d) : d;
    set[static_cast<std::size_t>(l)] = true;
  };
  for (std::size_t l = 0; l < q.vars.size(); ++l) g[l] = point_interval(0.0);
  switch (q.kind) {
    case Equation::Kind::kPolynomial:
      for (int k = q.term_begin; k < q.term_end; ++k) {
        const Term& t = terms_[static_cast<std::size_t>(k)];
        for (int f = t.begin; f < t.end; ++f) {
          const Factor& ff = factors_[static_cast<std::size_t>(f)];
          Interval p = ff.exponent == 1 ? point_interval(t.coef) : solver::scale(static_cast<double>(ff.exponent), point_interval(t.coef));
          p = mul(p, power(at(ff.local), ff.exponent - 1));
          for (int o = t.begin; o < t.end; ++o)
            if (o != f) p = mul(p, power(at(factors_[static_cast<std::size_t>(o)].local), factors_[static_cast<std::size_t>(o)].exponent));
          accumulate(ff.local, p);
        }
      }
      return;
    case Equation::Kind::kSquare:
      g[q.t] = point_interval(1.0);
      g[q.a] = solver::scale(-2.0, at(q.a));
      return;
    case Equation::Kind::kProduct:
      g[q.t] = point_interval(1.0);
      g[q.a] = neg(at(q.b));
      g[q.b] = neg(at(q.a));
      return;
    case Equation::Kind::kBernstein: {
      const auto& b = berns_[static_cast<std::size_t>(q.bern)];
      const Interval zero = point_interval(0.0);
      const Interval u = q.a >= 0 ? at(q.a) : zero, v = q.b >= 0 ? at(q.b) : zero;
      g[q.t] = point_interval(1.0);
      if (q.a >= 0) g[q.a] = neg(bernstein_range(b.fui, u, v));
      if (q.b >= 0) g[q.b] = neg(bernstein_range(b.fvi, u, v));
      return;
    }
  }
}

}  // namespace taskgrasp::solver
