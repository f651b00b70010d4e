#include "taskgrasp/solver/interval.h"

namespace taskgrasp::solver {

namespace {

// x^n for x >= 0, rounded down / up at every multiplication (monotone for nonnegative factors).
double pow_down(double x, int n) {
  double r = x;
  for (int k = 1; k < n; ++k) r = std::max(0.0, down(r * x));
  return r;
}
double pow_up(double x, int n) {
  double r = x;
  for (int k = 1; k < n; ++k) r = up(r * x);
  return r;
}

// 1 - t: exact when the subtraction is (TwoSum error term zero), else rounded outwards.
Interval one_minus(double t) {
  const double s = 1.0 - t;
  const double bb = s - 1.0;
  const double err = (1.0 - (s - bb)) + (-t - bb);
  if (err == 0.0) return point_interval(s);
  return {down(s), up(s)};
}

// One de Casteljau level with parameter t on w[0..count-1] (in place; count-1 results).
void level(Interval* w, int count, double t, const Interval& omt) {
  if (t == 0.0) return;  // w_i stays (the last entry is dropped by the caller's count)
  if (t == 1.0) {
    for (int i = 0; i + 1 < count; ++i) w[i] = w[i + 1];
    return;
  }
  if (omt.lo == omt.hi) {  // 1 - t exact: two scalar products per step
    const double s = omt.lo;
    for (int i = 0; i + 1 < count; ++i) w[i] = add(scale(s, w[i]), scale(t, w[i + 1]));
  } else {
    for (int i = 0; i + 1 < count; ++i) w[i] = add(mul(omt, w[i]), scale(t, w[i + 1]));
  }
}

// Restriction of the degree-n coefficients in[0], in[stride], ... to [a, b] (blossom values
// P(a^(n-k), b^k)), written to out[0], out[stride], ...
void restrict_line(const Interval* in, Interval* out, int n, std::size_t stride, double a, double b) {
  if (n == 0 || (a == 0.0 && b == 1.0)) {
    for (int k = 0; k <= n; ++k) out[static_cast<std::size_t>(k) * stride] = in[static_cast<std::size_t>(k) * stride];
    return;
  }
  Interval cur[16], tmp[16];
  for (int k = 0; k <= n; ++k) cur[k] = in[static_cast<std::size_t>(k) * stride];
  const Interval omt_a = one_minus(a), omt_b = one_minus(b);
  for (int j = 0; j <= n; ++j) {
    const int k = n - j;  // cur has k + 1 entries
    for (int i = 0; i <= k; ++i) tmp[i] = cur[i];
    for (int l = 0; l < k; ++l) level(tmp, k + 1 - l, b, omt_b);
    out[static_cast<std::size_t>(k) * stride] = tmp[0];
    if (j < n) level(cur, k + 1, a, omt_a);
  }
}

// The same in floating point (for point coefficients and parameters in [0,1]: every step is a
// convex combination, so errors do not grow beyond the count of steps; see bernstein_restrict).
void level_d(double* w, int count, double t) {
  if (t == 0.0) return;
  if (t == 1.0) {
    for (int i = 0; i + 1 < count; ++i) w[i] = w[i + 1];
    return;
  }
  const double omt = 1.0 - t;
  for (int i = 0; i + 1 < count; ++i) w[i] = omt * w[i] + t * w[i + 1];
}

void restrict_line_d(const double* in, double* out, int n, std::size_t stride, double a, double b) {
  if (n == 0 || (a == 0.0 && b == 1.0)) {
    for (int k = 0; k <= n; ++k) out[static_cast<std::size_t>(k) * stride] = in[static_cast<std::size_t>(k) * stride];
    return;
  }
  double cur[16], tmp[16];
  for (int k = 0; k <= n; ++k) cur[k] = in[static_cast<std::size_t>(k) * stride];
  for (int j = 0; j <= n; ++j) {
    const int k = n - j;
    for (int i = 0; i <= k; ++i) tmp[i] = cur[i];
    for (int l = 0; l < k; ++l) level_d(tmp, k + 1 - l, b);
    out[static_cast<std::size_t>(k) * stride] = tmp[0];
    if (j < n) level_d(cur, k + 1, a);
  }
}

}  // namespace

Interval divide(const Interval& a, const Interval& b) {
  if (is_empty(a) || is_empty(b)) return empty_interval();
  if (contains_zero(b)) return entire_interval();
  const double q1 = a.lo / b.lo, q2 = a.lo / b.hi, q3 = a.hi / b.lo, q4 = a.hi / b.hi;
  return {down(std::min(std::min(q1, q2), std::min(q3, q4))), up(std::max(std::max(q1, q2), std::max(q3, q4)))};
}

Interval divide(const Interval& a, double c) {
  if (c == 1.0) return a;
  if (c == -1.0) return neg(a);
  if (c > 0.0) return {down(a.lo / c), up(a.hi / c)};
  if (c < 0.0) return {down(a.hi / c), up(a.lo / c)};
  return entire_interval();
}

Interval power(const Interval& a, int n) {
  if (is_empty(a)) return a;
  if (n == 0) return {1.0, 1.0};
  if (n == 1) return a;
  if (n == 2) return sqr(a);
  if (n % 2 == 0) {
    if (a.lo >= 0.0) return {pow_down(a.lo, n), pow_up(a.hi, n)};
    if (a.hi <= 0.0) return {pow_down(-a.hi, n), pow_up(-a.lo, n)};
    return {0.0, pow_up(magnitude(a), n)};
  }
  const double lo = a.lo >= 0.0 ? pow_down(a.lo, n) : -pow_up(-a.lo, n);
  const double hi = a.hi >= 0.0 ? pow_up(a.hi, n) : -pow_down(-a.hi, n);
  return {lo, hi};
}

Interval square_root(const Interval& a) {
  if (is_empty(a) || a.hi < 0.0) return empty_interval();
  const double lo = a.lo <= 0.0 ? 0.0 : std::max(0.0, down(std::sqrt(a.lo)));
  const double hi = a.hi == 0.0 ? 0.0 : up(std::sqrt(a.hi));
  return {lo, hi};
}

Interval sqrt_intersect(const Interval& x, const Interval& sq) {
  const Interval r = square_root(sq);
  if (is_empty(r) || is_empty(x)) return empty_interval();
  return hull(intersect(x, r), intersect(x, neg(r)));
}

Interval div_intersect(const Interval& x, const Interval& num, const Interval& den) {
  if (is_empty(x) || is_empty(num) || is_empty(den)) return empty_interval();
  if (!contains_zero(den)) return intersect(x, divide(num, den));
  if (contains_zero(num)) return x;
  // 0 in den, 0 not in num: the quotients form (at most) two half-lines.
  Interval r = empty_interval();
  if (num.lo > 0.0) {
    if (den.hi > 0.0) r = hull(r, intersect(x, {down(num.lo / den.hi), kInf}));
    if (den.lo < 0.0) r = hull(r, intersect(x, {-kInf, up(num.lo / den.lo)}));
  } else {
    if (den.hi > 0.0) r = hull(r, intersect(x, {-kInf, up(num.hi / den.hi)}));
    if (den.lo < 0.0) r = hull(r, intersect(x, {down(num.hi / den.lo), kInf}));
  }
  return r;
}

IntervalBernstein to_interval(const grammar::BernsteinPoly& f) {
  IntervalBernstein g;
  g.degree_u = f.degree_u;
  g.degree_v = f.degree_v;
  g.c.reserve(f.coefficients.size());
  for (double c : f.coefficients) g.c.push_back(point_interval(c));
  return g;
}

IntervalBernstein derivative_u(const IntervalBernstein& f) {
  IntervalBernstein d;
  const int m = f.degree_u, n = f.degree_v;
  d.degree_v = n;
  if (m == 0) {
    d.degree_u = 0;
    d.c.assign(static_cast<std::size_t>(n + 1), point_interval(0.0));
    return d;
  }
  d.degree_u = m - 1;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j <= n; ++j)
      d.c.push_back(scale(static_cast<double>(m), sub(f.coefficient(i + 1, j), f.coefficient(i, j))));
  return d;
}

IntervalBernstein derivative_v(const IntervalBernstein& f) {
  IntervalBernstein d;
  const int m = f.degree_u, n = f.degree_v;
  d.degree_u = m;
  if (n == 0) {
    d.degree_v = 0;
    d.c.assign(static_cast<std::size_t>(m + 1), point_interval(0.0));
    return d;
  }
  d.degree_v = n - 1;
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j < n; ++j)
      d.c.push_back(scale(static_cast<double>(n), sub(f.coefficient(i, j + 1), f.coefficient(i, j))));
  return d;
}

void bernstein_restrict(const IntervalBernstein& f, const Interval& u, const Interval& v, std::vector<Interval>& out) {
  const int m = f.degree_u, n = f.degree_v;
  const std::size_t cols = static_cast<std::size_t>(n + 1);
  out.resize(f.c.size());
  static_assert(kMaxRestrictDegree < 16, "restrict_line's work arrays hold 16 coefficients");
  if (m > kMaxRestrictDegree || n > kMaxRestrictDegree) {  // beyond the fixed work arrays: no information
    std::fill(out.begin(), out.end(), entire_interval());
    return;
  }
  // Fast path: point coefficients and parameters within [0,1]. Each restricted coefficient is
  // then m + n de Casteljau steps w <- fl(fl(fl(1 - t) w_i) + fl(t w_{i+1})), t in [0,1], each a
  // convex combination with relative error <= gamma_3 = 3u/(1-3u) of the magnitudes combined
  // (u = 2^-53), while earlier errors are carried along without growth. So the floating-point
  // result is within (m + n) gamma_3 (M + E) of the exact one, M = max |c| and E the error
  // itself (<< M); 4 (m + n + 1) u M plus an underflow allowance bounds that, and every computed
  // coefficient is widened by it and rounded outwards.
  const bool params_in_unit = 0.0 <= u.lo && u.lo <= u.hi && u.hi <= 1.0 && 0.0 <= v.lo && v.lo <= v.hi && v.hi <= 1.0;
  bool points = params_in_unit && f.c.size() <= 256;
  double big = 0.0;
  for (std::size_t k = 0; points && k < f.c.size(); ++k) {
    if (!(f.c[k].lo == f.c[k].hi) || !std::isfinite(f.c[k].lo)) points = false;
    else big = std::max(big, std::abs(f.c[k].lo));
  }
  if (points) {
    double in[256], res[256];
    for (std::size_t k = 0; k < f.c.size(); ++k) in[k] = f.c[k].lo;
    for (std::size_t j = 0; j < cols; ++j) restrict_line_d(in + j, res + j, m, cols, u.lo, u.hi);
    for (int i = 0; i <= m; ++i) {
      double* row = res + static_cast<std::size_t>(i) * cols;
      restrict_line_d(row, row, n, 1, v.lo, v.hi);
    }
    const bool exact = (u.lo == 0.0 && u.hi == 1.0) && (v.lo == 0.0 && v.hi == 1.0);
    const double delta = exact ? 0.0 : up(4.0 * (m + n + 1) * 0x1p-53 * big) + 8 * std::numeric_limits<double>::denorm_min();
    for (std::size_t k = 0; k < f.c.size(); ++k)
      out[k] = delta == 0.0 ? point_interval(res[k]) : Interval{down(res[k] - delta), up(res[k] + delta)};
    return;
  }
  for (std::size_t j = 0; j < cols; ++j) restrict_line(f.c.data() + j, out.data() + j, m, cols, u.lo, u.hi);
  for (int i = 0; i <= m; ++i) {
    Interval* row = out.data() + static_cast<std::size_t>(i) * cols;
    restrict_line(row, row, n, 1, v.lo, v.hi);  // restrict_line copies its input first
  }
}

Interval coefficient_hull(const std::vector<Interval>& coefficients) {
  Interval r = empty_interval();
  for (const auto& c : coefficients) {
    r.lo = std::min(r.lo, c.lo);
    r.hi = std::max(r.hi, c.hi);
  }
  return r;
}

Interval bernstein_range(const IntervalBernstein& f, const Interval& u, const Interval& v) {
  if (is_empty(u) || is_empty(v)) return empty_interval();
  if (!std::isfinite(u.lo) || !std::isfinite(u.hi) || !std::isfinite(v.lo) || !std::isfinite(v.hi)) {
    const bool constant_u = f.degree_u == 0, constant_v = f.degree_v == 0;
    if (!(constant_u || (std::isfinite(u.lo) && std::isfinite(u.hi))) ||
        !(constant_v || (std::isfinite(v.lo) && std::isfinite(v.hi))))
      return entire_interval();
  }
  std::vector<Interval> out;
  bernstein_restrict(f, u, v, out);
  return coefficient_hull(out);
}

Interval bernstein_range(const grammar::BernsteinPoly& f, const Interval& u, const Interval& v) {
  return bernstein_range(to_interval(f), u, v);
}

}  // namespace taskgrasp::solver
