#include "polytope.h"

#include "taskgrasp/solver/box.h"

#include <algorithm>
#include <stdexcept>

namespace taskgrasp::solver::polytope {

namespace {

using compiler::Equation;
using compiler::Interval;

bool finite(Interval x) { return std::isfinite(x.lo) && std::isfinite(x.hi) && x.lo <= x.hi; }

Iv whole() { return {-kInf, kInf}; }

}  // namespace

Iv operator+(Iv a, Iv b) { return {down(a.lo + b.lo), up(a.hi + b.hi)}; }
Iv operator-(Iv a, Iv b) { return {down(a.lo - b.hi), up(a.hi - b.lo)}; }
Iv operator*(Iv a, Iv b) {
  const double p0 = a.lo * b.lo, p1 = a.lo * b.hi, p2 = a.hi * b.lo, p3 = a.hi * b.hi;
  if (std::isnan(p0) || std::isnan(p1) || std::isnan(p2) || std::isnan(p3)) return whole();
  return {down(std::min(std::min(p0, p1), std::min(p2, p3))), up(std::max(std::max(p0, p1), std::max(p2, p3)))};
}
Iv hull(Iv a, Iv b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

namespace {

// Coefficient k of the restriction to [a0, a1] is the blossom b(a0^(n-k), a1^k): de Casteljau
// with the parameter a1 on the first k levels and a0 on the others. Exact in real arithmetic
// for any a0, a1; here enclosed.
std::vector<Iv> restrict_1d(const std::vector<Iv>& c, double a0, double a1) {
  const std::size_t n = c.size() - 1;
  if (n == 0) return c;
  std::vector<Iv> out(n + 1), w;
  for (std::size_t k = 0; k <= n; ++k) {
    w = c;
    for (std::size_t level = 1; level <= n; ++level) {
      const double t = level <= k ? a1 : a0;
      const Iv tau = Iv::point(t);
      if (t >= 0.0 && t <= 1.0) {
        // Convex combination (1 - t) w_i + t w_{i+1}: widths add up instead of multiplying.
        const Iv om = Iv::point(1.0) - tau;
        for (std::size_t i = 0; i + level <= n; ++i) w[i] = om * w[i] + tau * w[i + 1];
      } else {
        for (std::size_t i = 0; i + level <= n; ++i) w[i] = w[i] + tau * (w[i + 1] - w[i]);
      }
    }
    out[k] = w[0];
  }
  return out;
}

}  // namespace

std::vector<Iv> restricted_enclosure(const grammar::BernsteinPoly& f, double a0, double a1, double b0, double b1) {
  const std::size_t rows = static_cast<std::size_t>(f.degree_u + 1), cols = static_cast<std::size_t>(f.degree_v + 1);
  std::vector<Iv> out(rows * cols);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = Iv::point(f.coefficients[k]);
  std::vector<Iv> line;
  for (std::size_t j = 0; j < cols; ++j) {  // along u
    line.resize(rows);
    for (std::size_t i = 0; i < rows; ++i) line[i] = out[i * cols + j];
    line = restrict_1d(line, a0, a1);
    for (std::size_t i = 0; i < rows; ++i) out[i * cols + j] = line[i];
  }
  for (std::size_t i = 0; i < rows; ++i) {  // along v
    line.assign(out.begin() + static_cast<std::ptrdiff_t>(i * cols), out.begin() + static_cast<std::ptrdiff_t>((i + 1) * cols));
    line = restrict_1d(line, b0, b1);
    std::copy(line.begin(), line.end(), out.begin() + static_cast<std::ptrdiff_t>(i * cols));
  }
  return out;
}

void square_rows(int t, int a, Interval xa, std::span<Row> out) {
  for (auto& r : out) r.clear();
  if (!finite(xa) || out.size() < kSquareRows) return;
  const double l = xa.lo, u = xa.hi;
  // Secant: x_t - s x_a <= max_{x in {l,u}} (x^2 - s x)  (x^2 - s x is convex, for any s).
  const double s = l + u;
  const Iv S = Iv::point(s), L = Iv::point(l), U = Iv::point(u);
  const double r = std::max((L * L - S * L).hi, (U * U - S * U).hi);
  Row& sec = out[0];
  sec.add(t, 1.0);
  sec.add(a, -s);
  sec.hi = r;
  // Tangents at p in {l, u, mid}: x_t >= 2p x_a - p^2, since x^2 - 2p x + p^2 = (x-p)^2 >= 0
  // for every real x. 2p is exact; -p^2 is rounded down.
  const double mid = 0.5 * (l + u);
  const double ps[3] = {l, u, std::clamp(mid, l, u)};
  for (int k = 0; k < 3; ++k) {
    const double p = ps[k];
    if (!std::isfinite(2.0 * p)) continue;
    Row& tan = out[static_cast<std::size_t>(k + 1)];
    tan.add(t, 1.0);
    tan.add(a, -2.0 * p);
    tan.lo = -up(p * p);
  }
}

void product_rows(int t, int a, int b, Interval xa, Interval xb, std::span<Row> out) {
  for (auto& r : out) r.clear();
  if (!finite(xa) || !finite(xb) || out.size() < kProductRows) return;
  const double la = xa.lo, ua = xa.hi, lb = xb.lo, ub = xb.hi;
  auto make = [&](Row& r, double ca, double cb) {
    r.add(t, 1.0);
    r.add(a, -ca);
    r.add(b, -cb);
  };
  // (x_a - la)(x_b - lb) >= 0:  x_t - lb x_a - la x_b >= -la lb
  make(out[0], lb, la);
  out[0].lo = -up(la * lb);
  // (x_a - ua)(x_b - ub) >= 0:  x_t - ub x_a - ua x_b >= -ua ub
  make(out[1], ub, ua);
  out[1].lo = -up(ua * ub);
  // (x_a - la)(x_b - ub) <= 0:  x_t - ub x_a - la x_b <= -la ub
  make(out[2], ub, la);
  out[2].hi = -down(la * ub);
  // (x_a - ua)(x_b - lb) <= 0:  x_t - lb x_a - ua x_b <= -ua lb
  make(out[3], lb, ua);
  out[3].hi = -down(ua * lb);
}

namespace {

struct Shape {
  bool has_a = false, has_b = false;
  int du = 0, dv = 0;  // effective degrees (>= 1 along a present variable)
};

Shape shape_of(const Equation& e) {
  Shape s;
  s.has_a = e.a >= 0;
  s.has_b = e.b >= 0 && s.has_a;
  s.du = s.has_a ? std::max(e.f.degree_u, 1) : 0;
  s.dv = s.has_b ? std::max(e.f.degree_v, 1) : e.f.degree_v;
  return s;
}

// Degree elevation 0 -> 1 along a present variable (the constant polynomial's two control values).
grammar::BernsteinPoly elevated(const grammar::BernsteinPoly& f, const Shape& s) {
  grammar::BernsteinPoly g = f;
  if (s.has_a && f.degree_u == 0) {
    grammar::BernsteinPoly h;
    h.degree_u = 1;
    h.degree_v = g.degree_v;
    h.coefficients = g.coefficients;
    h.coefficients.insert(h.coefficients.end(), g.coefficients.begin(), g.coefficients.end());
    g = h;
  }
  if (s.has_b && f.degree_v == 0) {
    grammar::BernsteinPoly h;
    h.degree_u = g.degree_u;
    h.degree_v = 1;
    for (double c : g.coefficients) {
      h.coefficients.push_back(c);
      h.coefficients.push_back(c);
    }
    g = h;
  }
  return g;
}

// Abscissae of the control points: a0 + p (a1 - a0) / d, enclosed and clipped to [a0, a1]
// (they are convex combinations of a0 and a1).
std::vector<Iv> abscissae(double a0, double a1, int d) {
  std::vector<Iv> x(static_cast<std::size_t>(d + 1));
  const Iv w = Iv::point(a1) - Iv::point(a0);
  for (int p = 0; p <= d; ++p) {
    Iv v;
    if (p == 0) v = Iv::point(a0);
    else if (p == d) v = Iv::point(a1);
    else {
      const Iv frac = {down(static_cast<double>(p) / d), up(static_cast<double>(p) / d)};
      v = Iv::point(a0) + w * frac;
      v.lo = std::max(v.lo, a0);
      v.hi = std::min(v.hi, a1);
    }
    x[static_cast<std::size_t>(p)] = v;
  }
  return x;
}

struct Facet {
  double au, av;
  bool upper, lower;
};

}  // namespace

int bernstein_slots(const Equation& e) {
  const Shape s = shape_of(e);
  if (!s.has_a) return 1;
  if (!s.has_b) return 1 + 2 * s.du;
  return 1 + 4 * s.du * s.dv;
}

int bernstein_rows(const Equation& e, Interval xa, Interval xb, std::span<Row> out, const HullOptions& options) {
  for (auto& r : out) r.clear();
  const Shape s = shape_of(e);
  const int t = e.target;
  if (out.empty()) return 0;
  if (!s.has_a) {  // a constant: x_t within the range of the coefficients (exact for degree 0)
    double lo = kInf, hi = -kInf;
    for (double c : e.f.coefficients) lo = std::min(lo, c), hi = std::max(hi, c);
    out[0].add(t, 1.0);
    out[0].lo = lo;
    out[0].hi = hi;
    return 1;
  }
  if (!finite(xa) || (s.has_b && !finite(xb))) return 0;
  const grammar::BernsteinPoly f = elevated(e.f, s);
  const double a0 = xa.lo, a1 = xa.hi;
  const double b0 = s.has_b ? xb.lo : 0.0, b1 = s.has_b ? xb.hi : 1.0;
  const std::vector<Iv> E = restricted_enclosure(f, a0, a1, b0, b1);
  const int du = f.degree_u, dv = f.degree_v;
  const std::size_t cols = static_cast<std::size_t>(dv + 1);
  const std::vector<Iv> X = abscissae(a0, a1, du);
  const std::vector<Iv> Y = s.has_b ? abscissae(b0, b1, dv) : std::vector<Iv>(cols, Iv::point(0.0));

  // The range row (convex-hull property of the control values).
  double elo = kInf, ehi = -kInf, mlo = kInf, mhi = -kInf;
  std::vector<double> mid(E.size());
  for (std::size_t k = 0; k < E.size(); ++k) {
    elo = std::min(elo, E[k].lo);
    ehi = std::max(ehi, E[k].hi);
    mid[k] = 0.5 * E[k].lo + 0.5 * E[k].hi;
    mlo = std::min(mlo, mid[k]);
    mhi = std::max(mhi, mid[k]);
  }
  if (!std::isfinite(elo) || !std::isfinite(ehi)) return 0;
  out[0].add(t, 1.0);
  out[0].lo = elo;
  out[0].hi = ehi;
  int used = 1;
  const double bscale = mhi - mlo;
  if (!(bscale > 1e-14 * std::max(1.0, std::max(std::abs(mlo), std::abs(mhi)))) || out.size() <= 1) return used;

  // Facet directions on the normalised grid (p/du, q/dv, (b_pq - min)/scale).
  const std::size_t n = E.size();
  std::vector<double> pu(n), pv(n), pb(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t p = k / cols, q = k % cols;
    pu[k] = static_cast<double>(p) / du;
    pv[k] = s.has_b ? static_cast<double>(q) / dv : 0.0;
    pb[k] = (mid[k] - mlo) / bscale;
  }
  const double tol = 1e-10;
  const std::size_t cap = s.has_b ? static_cast<std::size_t>(2 * du * dv) : static_cast<std::size_t>(du);
  std::vector<Facet> facets;
  std::size_t n_upper = 0, n_lower = 0;
  auto consider = [&](double au, double av, double g) {
    double smax = -kInf, smin = kInf;
    for (std::size_t k = 0; k < n; ++k) {
      const double d = pb[k] - (au * pu[k] + av * pv[k] + g);
      smax = std::max(smax, d);
      smin = std::min(smin, d);
      if (smax > tol && smin < -tol) return;
    }
    const bool upper = smax <= tol, lower = smin >= -tol;
    for (auto& fc : facets)
      if (std::abs(fc.au - au) + std::abs(fc.av - av) < 1e-9) {
        if (upper && !fc.upper && n_upper < cap) fc.upper = true, ++n_upper;
        if (lower && !fc.lower && n_lower < cap) fc.lower = true, ++n_lower;
        return;
      }
    Facet fc{au, av, upper && n_upper < cap, lower && n_lower < cap};
    if (!fc.upper && !fc.lower) return;
    n_upper += fc.upper ? 1 : 0;
    n_lower += fc.lower ? 1 : 0;
    facets.push_back(fc);
  };
  if (s.has_b) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        for (std::size_t k = j + 1; k < n; ++k) {
          const double du1 = pu[j] - pu[i], dv1 = pv[j] - pv[i], du2 = pu[k] - pu[i], dv2 = pv[k] - pv[i];
          const double det = du1 * dv2 - du2 * dv1;
          if (std::abs(det) < 1e-12) continue;
          const double d1 = pb[j] - pb[i], d2 = pb[k] - pb[i];
          const double au = (d1 * dv2 - d2 * dv1) / det, av = (du1 * d2 - du2 * d1) / det;
          consider(au, av, pb[i] - au * pu[i] - av * pv[i]);
        }
  } else {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const double dd = pu[j] - pu[i];
        if (std::abs(dd) < 1e-12) continue;
        const double au = (pb[j] - pb[i]) / dd;
        consider(au, 0.0, pb[i] - au * pu[i]);
      }
  }

  // Back to the variables: x_t - ca x_a - cb x_b, offsets over the enclosed control points.
  const double wa = a1 - a0, wb = b1 - b0;
  const bool slope_a = wa > options.rel_width_floor * (1.0 + std::max(std::abs(a0), std::abs(a1)));
  const bool slope_b = s.has_b && wb > options.rel_width_floor * (1.0 + std::max(std::abs(b0), std::abs(b1)));
  for (const auto& fc : facets) {
    if (static_cast<std::size_t>(used) >= out.size()) break;
    const double ca = slope_a ? bscale * fc.au / wa : 0.0;
    const double cb = slope_b ? bscale * fc.av / wb : 0.0;
    if (!std::isfinite(ca) || !std::isfinite(cb)) continue;
    const Iv CA = Iv::point(ca), CB = Iv::point(cb);
    double glo = kInf, ghi = -kInf;
    for (std::size_t k = 0; k < n; ++k) {
      const Iv g = E[k] - CA * X[k / cols] - CB * Y[k % cols];
      glo = std::min(glo, g.lo);
      ghi = std::max(ghi, g.hi);
    }
    if (!std::isfinite(glo) || !std::isfinite(ghi)) continue;
    Row& r = out[static_cast<std::size_t>(used++)];
    r.add(t, 1.0);
    r.add(e.a, -ca);
    if (s.has_b) r.add(e.b, -cb);
    if (fc.upper) r.hi = ghi;
    if (fc.lower) r.lo = glo;
  }
  return used;
}

int slots(const Equation& e) {
  switch (e.kind) {
    case Equation::Kind::kSquare: return kSquareRows;
    case Equation::Kind::kProduct: return kProductRows;
    case Equation::Kind::kBernstein: return bernstein_slots(e);
    default: return 0;
  }
}

void relaxation_rows(const Equation& e, const std::vector<Interval>& box, std::span<Row> out,
                     const HullOptions& options) {
  for (auto& r : out) r.clear();
  auto iv = [&](int k) { return box[static_cast<std::size_t>(k)]; };
  switch (e.kind) {
    case Equation::Kind::kSquare:
      if (e.target != e.a) square_rows(e.target, e.a, iv(e.a), out);
      break;
    case Equation::Kind::kProduct:
      if (e.target == e.a || e.target == e.b) break;
      if (e.a == e.b) square_rows(e.target, e.a, iv(e.a), out);
      else product_rows(e.target, e.a, e.b, iv(e.a), iv(e.b), out);
      break;
    case Equation::Kind::kBernstein: {
      const bool dup = e.target == e.a || (e.b >= 0 && (e.target == e.b || e.a == e.b));
      if (!dup) bernstein_rows(e, e.a >= 0 ? iv(e.a) : Interval{}, e.b >= 0 ? iv(e.b) : Interval{}, out, options);
      break;
    }
    default: break;
  }
}

}  // namespace taskgrasp::solver::polytope
