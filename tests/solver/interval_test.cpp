// Interval arithmetic: every operation encloses the real results at sampled points (computed in
// long double, whose error is far below the one-ulp outward rounding), the enclosures are tight,
// and the Bernstein range enclosures contain the polynomial's values on the sub-box.
#include "taskgrasp/solver/evaluator.h"
#include "taskgrasp/solver/interval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace taskgrasp::solver {
namespace {

using LD = long double;

bool encloses(const Interval& a, LD x) { return static_cast<LD>(a.lo) <= x && x <= static_cast<LD>(a.hi); }

class Sampler {
 public:
  explicit Sampler(unsigned seed) : rng_(seed) {}
  // Intervals of several kinds: positive, negative, straddling 0, points, with endpoints at 0.
  Interval interval() {
    const int kind = std::uniform_int_distribution<int>(0, 6)(rng_);
    const double a = std::uniform_real_distribution<double>(-10, 10)(rng_), b = std::uniform_real_distribution<double>(-10, 10)(rng_);
    switch (kind) {
      case 0: return point_interval(a);
      case 1: return {0.0, std::abs(a)};
      case 2: return {-std::abs(a), 0.0};
      case 3: return {std::min(a, b) * 1e-3, std::max(a, b) * 1e-3};
      default: return {std::min(a, b), std::max(a, b)};
    }
  }
  double in(const Interval& a) {
    const int k = std::uniform_int_distribution<int>(0, 4)(rng_);
    if (a.lo == a.hi || k == 0) return a.lo;
    if (k == 1) return a.hi;
    return std::uniform_real_distribution<double>(a.lo, a.hi)(rng_);
  }
  std::mt19937& rng() { return rng_; }

 private:
  std::mt19937 rng_;
};

TEST(Interval, BinaryOperationsEncloseSampledResults) {
  Sampler s(1);
  for (int trial = 0; trial < 4000; ++trial) {
    const Interval a = s.interval(), b = s.interval();
    const Interval sum = add(a, b), diff = sub(a, b), prod = mul(a, b), quo = divide(a, b);
    const double c = std::uniform_real_distribution<double>(-3, 3)(s.rng());
    const Interval sc = scale(c, a);
    for (int k = 0; k < 20; ++k) {
      const double x = s.in(a), y = s.in(b);
      ASSERT_TRUE(encloses(sum, static_cast<LD>(x) + y)) << x << " + " << y;
      ASSERT_TRUE(encloses(diff, static_cast<LD>(x) - y)) << x << " - " << y;
      ASSERT_TRUE(encloses(prod, static_cast<LD>(x) * y)) << x << " * " << y;
      ASSERT_TRUE(encloses(sc, static_cast<LD>(c) * x)) << c << " * " << x;
      if (y != 0.0) {
        ASSERT_TRUE(encloses(quo, static_cast<LD>(x) / y)) << x << " / " << y;
      }
    }
  }
}

TEST(Interval, UnaryOperationsEncloseSampledResults) {
  Sampler s(2);
  for (int trial = 0; trial < 4000; ++trial) {
    const Interval a = s.interval();
    const Interval sq = sqr(a), rt = square_root(a);
    EXPECT_GE(sq.lo, 0.0);
    for (int n = 0; n <= 6; ++n) {
      const Interval p = power(a, n);
      for (int k = 0; k < 10; ++k) {
        const double x = s.in(a);
        LD e = 1;
        for (int i = 0; i < n; ++i) e *= x;
        ASSERT_TRUE(encloses(p, e)) << x << "^" << n << " not in [" << p.lo << ", " << p.hi << "]";
      }
    }
    for (int k = 0; k < 20; ++k) {
      const double x = s.in(a);
      ASSERT_TRUE(encloses(sq, static_cast<LD>(x) * x));
      if (x >= 0) {
        ASSERT_TRUE(encloses(rt, std::sqrt(static_cast<LD>(x))));
      }
    }
  }
  EXPECT_TRUE(is_empty(square_root({-2.0, -1.0})));
  EXPECT_EQ(square_root({-1.0, 4.0}).lo, 0.0);
}

TEST(Interval, EnclosuresAreTight) {
  // Exact endpoints give widths within a few ulps of the true range.
  const Interval a{1.0, 2.0}, b{-3.0, 0.5};
  const Interval p = mul(a, b);
  EXPECT_LE(-6.0 - p.lo, 1e-15);
  EXPECT_LE(p.hi - 1.0, 1e-15);
  EXPECT_LE(p.lo, -6.0);
  EXPECT_GE(p.hi, 1.0);
  const Interval q = sqr(b);
  EXPECT_EQ(q.lo, 0.0);
  EXPECT_NEAR(q.hi, 9.0, 1e-14);
  // Exact operations are not widened.
  EXPECT_EQ(scale(-1.0, a).lo, -2.0);
  EXPECT_EQ(divide(a, 1.0).hi, 2.0);
  // Outward: 0.1 + 0.2 is not representable; the enclosure brackets the real sum.
  const Interval s = add(point_interval(0.1), point_interval(0.2));
  EXPECT_TRUE(encloses(s, static_cast<LD>(0.1) + static_cast<LD>(0.2)));
  EXPECT_LT(s.lo, s.hi);
}

TEST(Interval, ExtendedDivisionAndSquareRootBackward) {
  Sampler s(3);
  for (int trial = 0; trial < 3000; ++trial) {
    const Interval x = s.interval(), num = s.interval(), den = s.interval();
    const Interval r = div_intersect(x, num, den);
    // Any q in x with q * d = p for some p in num, d in den must stay.
    for (int k = 0; k < 20; ++k) {
      const double q = s.in(x), d = s.in(den);
      const LD p = static_cast<LD>(q) * d;
      if (static_cast<LD>(num.lo) <= p && p <= static_cast<LD>(num.hi) && d != 0.0) {
        ASSERT_TRUE(encloses(r, q)) << "q " << q << " d " << d << " x [" << x.lo << "," << x.hi << "] num [" << num.lo << ","
                                    << num.hi << "] den [" << den.lo << "," << den.hi << "]";
      }
    }
    const Interval t = s.interval();
    const Interval ra = sqrt_intersect(x, t);
    for (int k = 0; k < 20; ++k) {
      const double q = s.in(x);
      const LD sq = static_cast<LD>(q) * q;
      if (static_cast<LD>(t.lo) <= sq && sq <= static_cast<LD>(t.hi)) {
        ASSERT_TRUE(encloses(ra, q));
      }
    }
  }
  // The hull of the two branches, clipped to x.
  const Interval both = sqrt_intersect({-3.0, 3.0}, {1.0, 4.0});
  EXPECT_NEAR(both.lo, -2.0, 1e-15);
  EXPECT_NEAR(both.hi, 2.0, 1e-15);
  const Interval pos = sqrt_intersect({0.5, 3.0}, {1.0, 4.0});
  EXPECT_NEAR(pos.lo, 1.0, 1e-15);
  // 1 / [-1, 1] with x = [-0.5, 0.5]: no quotient in x (|1/d| >= 1).
  EXPECT_TRUE(is_empty(div_intersect({-0.5, 0.5}, {1.0, 1.0}, {-1.0, 1.0})));
  EXPECT_TRUE(is_empty(div_intersect({-5.0, 5.0}, {1.0, 2.0}, {0.0, 0.0})));
}

grammar::BernsteinPoly random_poly(std::mt19937& rng, int m, int n) {
  grammar::BernsteinPoly f;
  f.degree_u = m;
  f.degree_v = n;
  for (int k = 0; k < (m + 1) * (n + 1); ++k) f.coefficients.push_back(std::uniform_real_distribution<double>(-50, 50)(rng));
  return f;
}

TEST(Interval, BernsteinRangeEnclosesTheValuesOnTheSubBox) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 400; ++trial) {
    const int m = trial % 4, n = (trial / 4) % 4;
    const auto f = random_poly(rng, m, n);
    double a = U(rng), b = U(rng), c = U(rng), d = U(rng);
    if (a > b) std::swap(a, b);
    if (c > d) std::swap(c, d);
    if (trial % 7 == 0) b = a;  // point intervals
    const Interval u{a, b}, v{c, d};
    const Interval range = bernstein_range(f, u, v);
    for (int k = 0; k < 50; ++k) {
      const double x = a + (b - a) * U(rng), y = c + (d - c) * U(rng);
      const double val = f.evaluate(x, y);
      ASSERT_GE(val, range.lo - 1e-12 * (1 + std::abs(val)));
      ASSERT_LE(val, range.hi + 1e-12 * (1 + std::abs(val)));
    }
    // Tight against the floating-point restriction of grammar::BernsteinPoly::restricted().
    const auto sub = f.restricted(a, b, c, d);
    std::vector<Interval> out;
    bernstein_restrict(to_interval(f), u, v, out);
    for (std::size_t k = 0; k < out.size(); ++k) {
      EXPECT_NEAR(midpoint(out[k]), sub.coefficients[k], 1e-9 * (1 + std::abs(sub.coefficients[k])));
      EXPECT_LE(width(out[k]), 1e-11 * (1 + magnitude(out[k])));
    }
    // The range lies within the hull of all coefficients (convex hull property on [0,1]^2).
    const Interval all = coefficient_hull(to_interval(f).c);
    EXPECT_GE(range.lo, all.lo - 1e-9);
    EXPECT_LE(range.hi, all.hi + 1e-9);
  }
}

TEST(Interval, BernsteinPointEnclosureIsRigorous) {
  // At a point the restriction is an evaluation enclosure: check with long double de Casteljau.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const auto f = random_poly(rng, 1 + trial % 3, 1 + (trial / 3) % 3);
    const double u = U(rng), v = U(rng);
    const Interval r = bernstein_range(f, point_interval(u), point_interval(v));
    LD col[8];
    for (int i = 0; i <= f.degree_u; ++i) {
      LD row[8];
      for (int j = 0; j <= f.degree_v; ++j) row[j] = f.coefficient(i, j);
      for (int l = 0; l < f.degree_v; ++l)
        for (int j = 0; j < f.degree_v - l; ++j) row[j] = (1 - static_cast<LD>(v)) * row[j] + static_cast<LD>(v) * row[j + 1];
      col[i] = row[0];
    }
    for (int l = 0; l < f.degree_u; ++l)
      for (int i = 0; i < f.degree_u - l; ++i) col[i] = (1 - static_cast<LD>(u)) * col[i] + static_cast<LD>(u) * col[i + 1];
    ASSERT_TRUE(encloses(r, col[0])) << "trial " << trial;
    EXPECT_LT(width(r), 1e-12);
  }
}

// Long double de Casteljau value of f at (u, v).
LD reference_value(const grammar::BernsteinPoly& f, double u, double v) {
  LD col[16];
  for (int i = 0; i <= f.degree_u; ++i) {
    LD row[16];
    for (int j = 0; j <= f.degree_v; ++j) row[j] = f.coefficient(i, j);
    for (int l = 0; l < f.degree_v; ++l)
      for (int j = 0; j < f.degree_v - l; ++j) row[j] = (1 - static_cast<LD>(v)) * row[j] + static_cast<LD>(v) * row[j + 1];
    col[i] = row[0];
  }
  for (int l = 0; l < f.degree_u; ++l)
    for (int i = 0; i < f.degree_u - l; ++i) col[i] = (1 - static_cast<LD>(u)) * col[i] + static_cast<LD>(u) * col[i + 1];
  return col[0];
}

TEST(Interval, BernsteinFastAndIntervalPathsAreBothRigorous) {
  // Point coefficients with parameters in [0,1] take the floating-point path with an a-priori
  // error bound; interval coefficients (here widened by one ulp) or parameters outside [0,1] take
  // the interval de Casteljau path. Both must enclose the long double values, at high degree
  // and with large coefficients too.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int m = trial % 9, n = (trial / 9) % 9;
    auto f = random_poly(rng, m, n);
    for (auto& c : f.coefficients) c *= (trial % 3 == 0 ? 1e6 : 1.0);
    const IntervalBernstein fast = to_interval(f);
    LD big = 0;
    for (double c : f.coefficients) big = std::max(big, static_cast<LD>(std::abs(c)));
    IntervalBernstein slow = fast;
    for (auto& c : slow.c) c.hi = std::nextafter(c.hi, kInf);
    double a = U(rng), b = U(rng);
    if (a > b) std::swap(a, b);
    const bool outside = trial % 5 == 0;  // a sub-box reaching beyond [0,1]: interval path
    const Interval u = outside ? Interval{a - 0.2, b + 0.1} : Interval{a, b};
    const Interval v = trial % 4 == 0 ? point_interval(a) : Interval{a * 0.5, b};
    const Interval rf = bernstein_range(fast, u, v), rs = bernstein_range(slow, u, v);
    for (int k = 0; k < 20; ++k) {
      const double x = u.lo + (u.hi - u.lo) * U(rng), y = v.lo + (v.hi - v.lo) * U(rng);
      const LD val = reference_value(f, x, y);
      const LD slack = 1e-18L * (m + n + 1) * big;  // the long double reference's own error
      ASSERT_TRUE(static_cast<LD>(rf.lo) <= val + slack && val - slack <= static_cast<LD>(rf.hi)) << "fast, trial " << trial;
      ASSERT_TRUE(static_cast<LD>(rs.lo) <= val + slack && val - slack <= static_cast<LD>(rs.hi)) << "interval, trial " << trial;
    }
    std::vector<Interval> cf, cs;
    bernstein_restrict(fast, u, v, cf);
    bernstein_restrict(slow, u, v, cs);
    for (std::size_t k = 0; k < cf.size(); ++k) EXPECT_FALSE(is_empty(intersect(cf[k], cs[k])));
  }
}

TEST(Interval, BernsteinDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> U(0.05, 0.95);
  for (int trial = 0; trial < 100; ++trial) {
    const auto f = random_poly(rng, trial % 4, (trial / 4) % 4);
    const auto fu = bernstein_derivative_u(f), fv = bernstein_derivative_v(f);
    const auto fi = to_interval(f);
    const auto fui = derivative_u(fi), fvi = derivative_v(fi);
    const double u = U(rng), v = U(rng), h = 1e-6;
    const double du = (f.evaluate(u + h, v) - f.evaluate(u - h, v)) / (2 * h);
    const double dv = (f.evaluate(u, v + h) - f.evaluate(u, v - h)) / (2 * h);
    EXPECT_NEAR(bernstein_value(fu, u, v), du, 1e-5 * (1 + std::abs(du)));
    EXPECT_NEAR(bernstein_value(fv, u, v), dv, 1e-5 * (1 + std::abs(dv)));
    EXPECT_NEAR(bernstein_value(f, u, v), f.evaluate(u, v), 1e-11 * (1 + std::abs(du)));
    const Interval ru = bernstein_range(fui, point_interval(u), point_interval(v));
    EXPECT_NEAR(midpoint(ru), bernstein_value(fu, u, v), 1e-9 * (1 + std::abs(du)));
    const Interval rv = bernstein_range(fvi, {u - 0.01, u + 0.01}, {v - 0.01, v + 0.01});
    EXPECT_TRUE(contains_zero(sub(rv, point_interval(bernstein_value(fv, u, v)))));
  }
}

}  // namespace
}  // namespace taskgrasp::solver
