// HC4 propagation: exact results on small systems of every equation kind; on planted SA-hand
// problems it never removes the planted solution (boxes around it, boxes whose faces touch it,
// and -- rigorously, without tolerance -- boxes around the certified enclosure of a true
// solution), and it proves boxes far from solutions empty.
#include "solver_test_support.h"
#include "taskgrasp/solver/certify.h"
#include "taskgrasp/solver/propagation.h"

#include <gtest/gtest.h>

#include <random>

namespace taskgrasp::solver {
namespace {

using compiler::Equation;
using compiler::Polynomial;
using compiler::System;

Equation linear(std::vector<std::pair<int, double>> terms, double c0) {
  Equation e;
  e.kind = Equation::Kind::kPolynomial;
  e.tag = "lin" + std::to_string(terms.size());
  e.poly = Polynomial::constant(c0);
  for (auto [v, c] : terms) e.poly += Polynomial::variable(v, c);
  return e;
}
Equation square(int t, int a) {
  Equation e;
  e.kind = Equation::Kind::kSquare;
  e.tag = "sq";
  e.target = t;
  e.a = a;
  return e;
}
Equation product(int t, int a, int b) {
  Equation e;
  e.kind = Equation::Kind::kProduct;
  e.tag = "mul";
  e.target = t;
  e.a = a;
  e.b = b;
  return e;
}
Equation bernstein(int t, int a, int b, int m, int n, std::vector<double> c) {
  Equation e;
  e.kind = Equation::Kind::kBernstein;
  e.tag = "bern";
  e.target = t;
  e.a = a;
  e.b = b;
  e.f.degree_u = m;
// Box::initial widens every range by 1e-12 relative (box.h), hence the 1e-11 tolerances.
  e.f.degree_v = n;
  e.f.coefficients = std::move(c);
  return e;
}

TEST(Propagation, SmallSystemsOfEachKind) {
  {  // x + y = 1 with y in [0, 0.5]: x in [0.5, 1]
    System s;
    s.add_variable("x", {0, 10});
    s.add_variable("y", {0, 0.5});
    s.equations.push_back(linear({{0, 1.0}, {1, 1.0}}, -1.0));
    PropagationContractor hc4(s);
    Box b = Box::initial(s);
    EXPECT_EQ(hc4.contract(b), Contraction::kContracted);
    EXPECT_NEAR(b.x[0].lo, 0.5, 1e-11);
    EXPECT_NEAR(b.x[0].hi, 1.0, 1e-11);
    EXPECT_LE(b.x[0].lo, 0.5);
    EXPECT_GE(b.x[0].hi, 1.0);
  }
  {  // t = x^2, t in [4, 9]: x in hull(-[2,3], [2,3]) = [-3, 3]; with x >= 0: [2, 3]
    System s;
    s.add_variable("t", {4, 9});
    s.add_variable("x", {-10, 10});
    s.equations.push_back(square(0, 1));
    PropagationContractor hc4(s);
    Box b = Box::initial(s);
    hc4.contract(b);
    EXPECT_NEAR(b.x[1].lo, -3.0, 1e-11);
    EXPECT_NEAR(b.x[1].hi, 3.0, 1e-11);
    b.x[1] = {0.0, 10.0};
    hc4.contract(b);
    EXPECT_NEAR(b.x[1].lo, 2.0, 1e-11);
    EXPECT_NEAR(b.x[1].hi, 3.0, 1e-11);
    b.x[0] = {-2.0, -1.0};
    EXPECT_EQ(hc4.contract(b), Contraction::kEmpty);
    EXPECT_TRUE(b.is_empty());
  }
  {  // t = a b, t in [1, 2], b in [2, 4], a in [-1, 1]: a in [1/4, 1]; t narrowed to [1/2... ] x
    System s;
    s.add_variable("t", {1, 2});
    s.add_variable("a", {-1, 1});
    s.add_variable("b", {2, 4});
    s.equations.push_back(product(0, 1, 2));
    PropagationContractor hc4(s);
    Box b = Box::initial(s);
    hc4.contract(b);
    EXPECT_NEAR(b.x[1].lo, 0.25, 1e-11);
    EXPECT_NEAR(b.x[1].hi, 1.0, 1e-11);
    // Extended division: t in [1, 2], b in [-1, 1], a in [-10, 10]: |a| >= 1.
    b.x = {{1, 2}, {-0.5, 0.5}, {-1, 1}};
    EXPECT_EQ(hc4.contract(b), Contraction::kEmpty);  // |a b| <= 0.5 < 1
  }
  {  // t = f(u), f(u) = u^2 in Bernstein form (0, 0, 1): t in [0.25, 0.36] gives u in ~[0.5, 0.6]
    System s;
    s.add_variable("t", {0.25, 0.36});
    s.add_variable("u", {0, 1});
    s.equations.push_back(bernstein(0, 1, -1, 2, 0, {0.0, 0.0, 1.0}));
    PropagationContractor hc4(s);
    Box b = Box::initial(s);
    EXPECT_NE(hc4.contract(b), Contraction::kEmpty);
    EXPECT_LE(b.x[1].lo, 0.5);
    EXPECT_GE(b.x[1].hi, 0.6);
    EXPECT_GT(b.x[1].lo, 0.45);  // the projected control polygons converge to the root interval
    EXPECT_LT(b.x[1].hi, 0.65);
    b.x = {{0.5, 0.6}, {0.0, 0.3}};
    EXPECT_EQ(hc4.contract(b), Contraction::kEmpty);  // u^2 <= 0.09 < 0.5
  }
  {  // t = f(u, v) = u + v (bilinear coefficients 0 1; 1 2): t in [1.9, 2], v in [0, 1]: u >= 0.9
    System s;
    s.add_variable("t", {1.9, 2});
    s.add_variable("u", {0, 1});
    s.add_variable("v", {0, 1});
    s.equations.push_back(bernstein(0, 1, 2, 1, 1, {0.0, 1.0, 1.0, 2.0}));
    PropagationContractor hc4(s);
    Box b = Box::initial(s);
    hc4.contract(b);
    EXPECT_NEAR(b.x[1].lo, 0.9, 1e-11);
    EXPECT_NEAR(b.x[2].lo, 0.9, 1e-11);
    EXPECT_LE(b.x[1].lo, 0.9);
  }
}

// |x - clamp(x, I)| within a relative 1e-9: the planted point is a solution up to rounding only.
bool near_contains(const Box& b, const std::vector<double>& x, std::string* why, const System& s) {
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double tol = 1e-9 * std::max(1.0, std::abs(x[i]));
    if (!(b.x[i].lo - tol <= x[i] && x[i] <= b.x[i].hi + tol)) {
      *why = s.variables[i].name + " = " + std::to_string(x[i]) + " not in [" + std::to_string(b.x[i].lo) + ", " +
             std::to_string(b.x[i].hi) + "]";
      return false;
    }
  }
  return true;
}

// Box of relative radius up to `frac` of each range around x, clipped to the initial box.
Box box_around(const System& s, const std::vector<double>& x, double frac, std::mt19937& rng, bool touch) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Box b = Box::initial(s);
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double w = b.x[i].hi - b.x[i].lo;
    double lo = x[i] - frac * w * U(rng), hi = x[i] + frac * w * U(rng);
    if (touch) {
      // A face at the point on about half of the variables, moved out by 1e-12 relative: the
      // planted point is exact only up to rounding, and the true solutions next to it (~1e-15
      // away) may all lie just outside a face through it, making the box legitimately empty.
      const double r = U(rng), margin = 1e-12 * std::max(1.0, std::abs(x[i]));
      if (r < 0.25) lo = x[i] - margin;
      else if (r < 0.5) hi = x[i] + margin;
    }
    b.x[i] = {std::max(b.x[i].lo, lo), std::min(b.x[i].hi, hi)};
  }
  return b;
}

TEST(Propagation, NeverRemovesAPlantedSolution) {
  std::mt19937 rng(7);
  for (std::size_t set = 0; set < testing::contact_sets().size(); ++set) {
    for (unsigned seed : {1u, 2u}) {
      const auto p = testing::planted(testing::contact_sets()[set], seed);
      ASSERT_TRUE(Box::initial(p.canonical).contains(p.xc)) << "planted point outside the canonical ranges";
      PropagationContractor hc4(p.canonical);
      std::string why;
      Box b0 = Box::initial(p.canonical);
      ASSERT_NE(hc4.contract(b0), Contraction::kEmpty);
      EXPECT_TRUE(near_contains(b0, p.xc, &why, p.canonical)) << why;
      for (double frac : {0.3, 0.05, 1e-3, 1e-5, 1e-8}) {
        for (bool touch : {false, true}) {
          for (int k = 0; k < 6; ++k) {
            Box b = box_around(p.canonical, p.xc, frac, rng, touch);
            ASSERT_FALSE(b.is_empty());
            const auto r = hc4.contract(b);
            ASSERT_NE(r, Contraction::kEmpty) << "set " << set << " seed " << seed << " frac " << frac << " touch " << touch;
            ASSERT_TRUE(near_contains(b, p.xc, &why, p.canonical)) << why << " (frac " << frac << ", touch " << touch << ")";
            // Bisect the contracted box (just below) the point and propagate from the split variable
            // only. (Exactly through it would be wrong: e.g. an axis component that is 0 on the
            // solution set is 1e-32 at the planted point.)
            const int v = std::uniform_int_distribution<int>(0, p.canonical.nv() - 1)(rng);
            const double xv = p.xc[static_cast<std::size_t>(v)], cut = xv - 1e-12 * std::max(1.0, std::abs(xv));
            if (b.x[static_cast<std::size_t>(v)].lo < cut) {
              b.x[static_cast<std::size_t>(v)].lo = cut;
              ASSERT_NE(hc4.contract(b, {v}), Contraction::kEmpty) << p.canonical.variables[static_cast<std::size_t>(v)].name << " = " << p.xc[static_cast<std::size_t>(v)];
              ASSERT_TRUE(near_contains(b, p.xc, &why, p.canonical)) << why << " after bisecting " << p.canonical.variables[static_cast<std::size_t>(v)].name;
            }
          }
        }
      }
    }
  }
}

// Enclosure of the canonical point from an enclosure of the original variables (auxiliaries by
// interval squares and products, in dependency order as compiler::extend_point does).
std::vector<Interval> canonical_enclosure(const System& original, const std::vector<Interval>& e, const System& canonical) {
  std::vector<Interval> out(static_cast<std::size_t>(canonical.nv()), empty_interval());
  std::vector<bool> known(out.size(), false);
  for (int i = 0; i < canonical.nv(); ++i) {
    const int k = original.index_of(canonical.variables[static_cast<std::size_t>(i)].name);
    if (k >= 0) {
      out[static_cast<std::size_t>(i)] = e[static_cast<std::size_t>(k)];
      known[static_cast<std::size_t>(i)] = true;
    }
  }
  for (bool progress = true; progress;) {
    progress = false;
    for (const auto& q : canonical.equations) {
      if (q.kind != Equation::Kind::kSquare && q.kind != Equation::Kind::kProduct) continue;
      const auto t = static_cast<std::size_t>(q.target), a = static_cast<std::size_t>(q.a);
      const auto b = q.kind == Equation::Kind::kSquare ? a : static_cast<std::size_t>(q.b);
      if (known[t] || !known[a] || !known[b]) continue;
      out[t] = a == b ? sqr(out[a]) : mul(out[a], out[b]);
      known[t] = true;
      progress = true;
    }
  }
  return out;
}

TEST(Propagation, KeepsTheCertifiedSolutionWithoutTolerance) {
  // A true solution lies in the certificate's box E (Krawczyk). Any box B containing E -- here
  // with faces exactly on E's bounds -- contracts to a box that still meets E in every variable.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (std::size_t set = 0; set < testing::contact_sets().size(); ++set) {
    const auto p = testing::planted(testing::contact_sets()[set], 5);
    const auto cert = certify(p.original, p.x);
    ASSERT_TRUE(cert.proven) << cert.reason;
    const auto e = canonical_enclosure(p.original, cert.box, p.canonical);
    PropagationContractor hc4(p.canonical);
    const Box b0 = Box::initial(p.canonical);
    for (int k = 0; k < 30; ++k) {
      Box b = b0;
      const double frac = std::pow(10.0, -1.0 - 7.0 * U(rng));
      for (std::size_t i = 0; i < b.size(); ++i) {
        const double w = b0.x[i].hi - b0.x[i].lo;
        const double r = U(rng);
        const double lo = r < 0.4 ? e[i].lo : e[i].lo - frac * w * U(rng);
        const double hi = r > 0.6 ? e[i].hi : e[i].hi + frac * w * U(rng);
        b.x[i] = {std::max(b0.x[i].lo, lo), std::min(b0.x[i].hi, hi)};
      }
      ASSERT_NE(hc4.contract(b), Contraction::kEmpty) << "set " << set << " trial " << k;
      for (std::size_t i = 0; i < b.size(); ++i)
        ASSERT_FALSE(is_empty(intersect(b.x[i], e[i]))) << p.canonical.variables[i].name << " trial " << k;
    }
  }
}

TEST(Propagation, EmptiesBoxesFarFromSolutions) {
  const auto p = testing::planted(testing::contact_sets()[1], 3);
  PropagationContractor hc4(p.canonical);
  const Box b0 = Box::initial(p.canonical);
  {  // A rotation column with all components in [0.7, 1] is not a unit vector.
    Box b = b0;
    for (const char* c : {"index.distal.R.c.x", "index.distal.R.c.y", "index.distal.R.c.z"})
      b.x[static_cast<std::size_t>(p.canonical.index_of(c))] = {0.7, 1.0};
    EXPECT_EQ(hc4.contract(b), Contraction::kEmpty);
    EXPECT_TRUE(b.is_empty());
  }
  // Small boxes around points off the solution set: the planted point with one original
  // coordinate moved by 1e-3 (auxiliaries recomputed, so only the moved coordinate disagrees).
  std::mt19937 rng(9);
  int tried = 0, emptied = 0;
  for (int i = 0; i < p.original.nv(); ++i) {
    const auto& range = p.original.variables[static_cast<std::size_t>(i)].range;
    if (range.lo == range.hi) continue;
    std::vector<double> x = p.x;
    x[static_cast<std::size_t>(i)] += x[static_cast<std::size_t>(i)] + 1e-3 <= range.hi ? 1e-3 : -1e-3;
    const auto xc = compiler::extend_point(p.original, x, p.canonical);
    Box b = b0;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const double r = 1e-7 * std::max(1.0, std::abs(xc[k]));
      b.x[k] = {std::max(b0.x[k].lo, xc[k] - r), std::min(b0.x[k].hi, xc[k] + r)};
    }
    ++tried;
    if (hc4.contract(b) == Contraction::kEmpty) ++emptied;
    else ADD_FAILURE() << "not refuted: " << p.original.variables[static_cast<std::size_t>(i)].name << " + 1e-3";
  }
  EXPECT_EQ(emptied, tried);
  // Random boxes of 1% of the ranges around random points of the initial box hold no solution
  // (the solution set has measure zero); most must be refuted outright.
  int random_empty = 0;
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    Box b = b0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double w = b0.x[i].hi - b0.x[i].lo, c = b0.x[i].lo + w * U(rng);
      b.x[i] = {std::max(b0.x[i].lo, c - 0.005 * w), std::min(b0.x[i].hi, c + 0.005 * w)};
    }
    if (hc4.contract(b) == Contraction::kEmpty) ++random_empty;
  }
  EXPECT_GE(random_empty, 45);
}

TEST(Propagation, StatsAndIdempotence) {
  const auto p = testing::planted(testing::contact_sets()[0], 4);
  PropagationContractor hc4(p.canonical);
  Box b = Box::initial(p.canonical);
  hc4.contract(b);
  const Box once = b;
  EXPECT_EQ(hc4.stats().calls, 1);
  EXPECT_GE(hc4.stats().revisions, p.canonical.ne());
  // A second call changes little: every bound moves by less than the propagation ratio of the width.
  hc4.contract(b);
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double w = once.x[i].hi - once.x[i].lo;
    EXPECT_LE((b.x[i].lo - once.x[i].lo) + (once.x[i].hi - b.x[i].hi), 0.5 * w + 1e-12) << p.canonical.variables[i].name;
  }
}

}  // namespace
}  // namespace taskgrasp::solver
