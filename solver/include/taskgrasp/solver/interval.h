// Interval arithmetic with outward rounding, for the contractors and the certification.
//
// Intervals are compiler::Interval {lo, hi}; one is empty when !(lo <= hi) (empty_interval()
// is {+inf, -inf}). Every operation below returns an enclosure of the exact real result: each
// computed bound is a floating-point operation (IEEE round-to-nearest, so within half an ulp of
// the exact value) followed by one step of box.h's down()/up(), which moves it outwards past the
// exact value. Operations that cannot lose precision (negation, multiplication by +-1, the
// square root's clamping at 0, exact 0 results) are not widened.
//
// Bernstein enclosures: a polynomial f over [0,1]^2 in Bernstein form, restricted to a sub-box
// [u0,u1] x [v0,v1], has Bernstein coefficients c'_k = blossom(u0^(m-k), u1^k) (per direction);
// bernstein_restrict() computes them by de Casteljau steps with the endpoint values as
// parameters (no division, valid for any u0 <= u1, also outside [0,1]) in interval arithmetic,
// and by the convex-hull property the range of f over the sub-box lies in [min c'.lo, max c'.hi].
// The result is the rigorous counterpart of grammar::BernsteinPoly::restricted(). For point
// coefficients and a sub-box of [0,1]^2 (the propagation's case) the steps run in plain floating
// point and each coefficient is widened by an a-priori bound of the rounding error instead
// (every step is a convex combination: error <= 4 (m + n + 1) 2^-53 max|c|), ~5x faster.
#pragma once

#include "taskgrasp/grammar/bezier.h"
#include "taskgrasp/solver/box.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace taskgrasp::solver {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline Interval point_interval(double x) { return {x, x}; }
inline Interval empty_interval() { return {kInf, -kInf}; }
inline Interval entire_interval() { return {-kInf, kInf}; }
inline bool is_empty(const Interval& a) { return !(a.lo <= a.hi); }
inline bool contains_zero(const Interval& a) { return a.lo <= 0.0 && 0.0 <= a.hi; }
/// a is a subset of b.
inline bool subset(const Interval& a, const Interval& b) { return is_empty(a) || (b.lo <= a.lo && a.hi <= b.hi); }
/// a lies in the interior of b (strictly inside both bounds).
inline bool interior_subset(const Interval& a, const Interval& b) { return b.lo < a.lo && a.hi < b.hi; }
inline double width(const Interval& a) { return a.hi - a.lo; }
inline double midpoint(const Interval& a) { return 0.5 * a.lo + 0.5 * a.hi; }
/// Largest |x| over a (magnitude).
inline double magnitude(const Interval& a) { return std::max(std::abs(a.lo), std::abs(a.hi)); }
/// Smallest |x| over a (mignitude).
inline double mignitude(const Interval& a) { return contains_zero(a) ? 0.0 : std::min(std::abs(a.lo), std::abs(a.hi)); }

inline Interval intersect(const Interval& a, const Interval& b) {
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}
/// Convex hull; the empty interval is its unit.
inline Interval hull(const Interval& a, const Interval& b) {
  if (is_empty(a)) return b;
  if (is_empty(b)) return a;
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}
/// [x - r, x + r] rounded outwards (r >= 0).
inline Interval inflate(double x, double r) { return {down(x - r), up(x + r)}; }

inline Interval neg(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval add(const Interval& a, const Interval& b) { return {down(a.lo + b.lo), up(a.hi + b.hi)}; }
inline Interval sub(const Interval& a, const Interval& b) { return {down(a.lo - b.hi), up(a.hi - b.lo)}; }
inline Interval add(const Interval& a, double c) { return {down(a.lo + c), up(a.hi + c)}; }

namespace detail {
/// 0 * inf is 0 in interval arithmetic (the bounds are limits of finite products).
inline double product(double x, double y) {
  const double p = x * y;
  return p == p ? p : 0.0;
}
}  // namespace detail

/// c * a for a scalar c (exact for c = 0, +-1).
inline Interval scale(double c, const Interval& a) {
  if (c == 1.0) return a;
  if (c == -1.0) return neg(a);
  if (c == 0.0) return {0.0, 0.0};
  if (c > 0.0) return {down(detail::product(c, a.lo)), up(detail::product(c, a.hi))};
  return {down(detail::product(c, a.hi)), up(detail::product(c, a.lo))};
}

inline Interval mul(const Interval& a, const Interval& b) {
  if (is_empty(a) || is_empty(b)) return empty_interval();
  const double p1 = detail::product(a.lo, b.lo), p2 = detail::product(a.lo, b.hi);
  const double p3 = detail::product(a.hi, b.lo), p4 = detail::product(a.hi, b.hi);
  return {down(std::min(std::min(p1, p2), std::min(p3, p4))), up(std::max(std::max(p1, p2), std::max(p3, p4)))};
}

/// a^2 (tighter than mul(a, a): never negative).
inline Interval sqr(const Interval& a) {
  if (is_empty(a)) return a;
  if (a.lo >= 0.0) return {std::max(0.0, down(a.lo * a.lo)), up(a.hi * a.hi)};
  if (a.hi <= 0.0) return {std::max(0.0, down(a.hi * a.hi)), up(a.lo * a.lo)};
  return {0.0, up(std::max(a.lo * a.lo, a.hi * a.hi))};
}

/// a / b; the entire line when 0 is in b (see div_intersect() for the extended division).
Interval divide(const Interval& a, const Interval& b);
/// a / c for a nonzero scalar c (exact for c = +-1).
Interval divide(const Interval& a, double c);
/// a^n for n >= 0 (monotone bounds, rounded outwards at every multiplication).
Interval power(const Interval& a, int n);
/// sqrt of a intersected with [0, inf); empty when a < 0.
Interval square_root(const Interval& a);
/// x intersected with { p / q : p in num, q in den, q != 0 } (extended division: when 0 is in den
/// and not in num the quotient is a union of two half-lines, and the result is the hull of
/// their intersections with x). Used to narrow a factor of x_t = x_a x_b.
Interval div_intersect(const Interval& x, const Interval& num, const Interval& den);
/// x intersected with { y : y^2 in sq } (both signs; the hull of the two branches).
Interval sqrt_intersect(const Interval& x, const Interval& sq);

// ---- Bernstein polynomials --------------------------------------------------------------

/// A bivariate Bernstein polynomial over [0,1]^2 with interval coefficients, row-major
/// (degree_u+1) x (degree_v+1) like grammar::BernsteinPoly.
struct IntervalBernstein {
  int degree_u = 0;
  int degree_v = 0;
  std::vector<Interval> c;
  const Interval& coefficient(int i, int j) const { return c[static_cast<std::size_t>(i * (degree_v + 1) + j)]; }
};

/// The exact coefficients as point intervals.
IntervalBernstein to_interval(const grammar::BernsteinPoly& f);
/// Enclosures of the coefficients of df/du (degree (m-1) x n: m (c_{i+1,j} - c_{i,j})) and
/// df/dv; the zero polynomial of degree 0 when the degree in that direction is 0.
IntervalBernstein derivative_u(const IntervalBernstein& f);
IntervalBernstein derivative_v(const IntervalBernstein& f);

/// Largest degree (in u or in v) that bernstein_restrict handles; beyond it every coefficient
/// is the entire line (no information, still an enclosure). The normal of a degree-12 patch
/// has degree 23 in each parameter, so its equations fall beyond.
inline constexpr int kMaxRestrictDegree = 15;

/// Coefficients (enclosures) of f restricted to u x v, reparametrised to [0,1]^2, into `out`
/// (row-major, same degrees). u and v must be nonempty and bounded; a point interval gives
/// enclosures of the value at that point.
void bernstein_restrict(const IntervalBernstein& f, const Interval& u, const Interval& v, std::vector<Interval>& out);
/// Enclosure of { f(u, v) : u in U, v in V } from the restricted coefficients.
Interval bernstein_range(const IntervalBernstein& f, const Interval& u, const Interval& v);
Interval bernstein_range(const grammar::BernsteinPoly& f, const Interval& u, const Interval& v);
/// Hull of a set of coefficient enclosures.
Interval coefficient_hull(const std::vector<Interval>& coefficients);

}  // namespace taskgrasp::solver
