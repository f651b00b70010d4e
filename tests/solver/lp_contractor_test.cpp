// The LP box-shrinking contractor (thesis §3.3.3): it never removes a solution (random boxes
// around planted and exact solutions, boxes touching them on faces and corners), it does
// remove what is far from solutions, its certified bounds are as tight as the floating-point
// LP optima up to a tiny epsilon, and the polytope relaxations contain their surfaces.
#include "taskgrasp/solver/lp_contractor.h"

#include "polytope.h"
#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/compiler/ir_text.h"
#include "taskgrasp/compiler/transforms.h"
#include "taskgrasp/solver/grasp_solver.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

namespace taskgrasp {
namespace {

using compiler::Equation;
using compiler::Interval;
using compiler::Polynomial;
using compiler::System;
using solver::Box;
using solver::Contraction;
using solver::LpContractor;
using solver::LpContractorOptions;
using Quad = __float128;  // products of doubles are exact in its 113-bit significand

// ---- systems -------------------------------------------------------------------------------

struct Planted {
  System canonical;
  std::vector<double> point;
};

Planted planted(unsigned seed) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  compiler::Configuration cfg;
  const auto task = testing::planted_task(hand, {"index.tip", "thumb.tip"}, compiler::random_angles(hand, seed), cfg);
  const auto built = compiler::build_system(task, {}, &cfg);
  Planted p;
  p.canonical = compiler::to_canonical(built.system);
  p.point = compiler::extend_point(built.system, *built.point, p.canonical);
  return p;
}

System golden_canonical(const std::string& task) {
  std::ifstream in(testing::source_path("tests/golden/" + task + ".canonical.eqs"));
  std::ostringstream ss;
  ss << in.rdbuf();
  return compiler::parse_system(ss.str());
}

Equation linear(std::vector<std::pair<int, double>> terms, double c0, const std::string& tag) {
  Equation e;
  e.kind = Equation::Kind::kPolynomial;
  e.tag = tag;
  e.poly = Polynomial::constant(c0);
  for (auto [v, c] : terms) e.poly += Polynomial::variable(v, c);
  return e;
}

Equation nonlinear(Equation::Kind kind, int t, int a, int b, const std::string& tag) {
  Equation e;
  e.kind = kind;
  e.tag = tag;
  e.target = t;
  e.a = a;
  e.b = b;
  return e;
}

// A small canonical system with an exactly representable solution (dyadic values, every
// equation's residual exactly 0): x, y, u, v, p = x^2, q = x y, h = f(u, v), g = f1(u), z.
struct Exact {
  System system;
  std::vector<double> point;
};

Exact exact_system() {
  Exact ex;
  System& s = ex.system;
  s.form = compiler::Form::kCanonical;
  const int x = s.add_variable("x", {-1, 1}), y = s.add_variable("y", {-1, 1});
  const int u = s.add_variable("u", {0, 1}), v = s.add_variable("v", {0, 1});
  const int p = s.add_variable("p", {0, 1}), q = s.add_variable("q", {-1, 1});
  const int h = s.add_variable("h", {-10, 10}), g = s.add_variable("g", {-10, 10});
  const int z = s.add_variable("z", {-20, 20});
  const double x0 = 0.5, y0 = -0.25, u0 = 0.375, v0 = 0.625;
  grammar::BernsteinPoly f;
  f.degree_u = 2;
  f.degree_v = 2;
  f.coefficients = {1, -2, 3, 0.5, 4, -1, 2, 1, -3};
  grammar::BernsteinPoly f1;
  f1.degree_u = 3;
  f1.degree_v = 0;
  f1.coefficients = {-1, 2, 0.5, 3};
  s.equations.push_back(nonlinear(Equation::Kind::kSquare, p, x, -1, "sq"));
  s.equations.push_back(nonlinear(Equation::Kind::kProduct, q, x, y, "mul"));
  auto eb = nonlinear(Equation::Kind::kBernstein, h, u, v, "bern2");
  eb.f = f;
  s.equations.push_back(eb);
  auto e1 = nonlinear(Equation::Kind::kBernstein, g, u, -1, "bern1");
  e1.f = f1;
  s.equations.push_back(e1);
  const double h0 = f.evaluate(u0, v0), g0 = f1.evaluate(u0, 0.0);
  s.equations.push_back(linear({{p, 1}, {q, 1}}, -(x0 * x0 + x0 * y0), "l1"));
  s.equations.push_back(linear({{x, 1}, {u, -2}}, 2 * u0 - x0, "l2"));
  s.equations.push_back(linear({{h, 1}, {g, 1}, {z, -1}}, 0.0, "l3"));
  s.equations.push_back(linear({{y, 1}, {v, 1}}, -(y0 + v0), "l4"));
  ex.point = {x0, y0, u0, v0, x0 * x0, x0 * y0, h0, g0, h0 + g0};
  return ex;
}

// ---- boxes ---------------------------------------------------------------------------------

// A random box inside the initial one containing `pt`; with `touch`, many coordinates have pt
// on a face; with `corner`, every coordinate does (pt is a corner of the box).
Box box_around(const System& s, const std::vector<double>& pt, std::mt19937& rng, bool touch, bool corner) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double scales[] = {1e-4, 1e-2, 0.1, 0.5, 1.0};
  const double scale = scales[rng() % 5];
  Box b = Box::initial(s);
  for (std::size_t k = 0; k < b.size(); ++k) {
    const Interval r = b.x[k];
    const double w = scale * (r.hi - r.lo);
    double lo = pt[k] - U(rng) * w, hi = pt[k] + U(rng) * w;
    if (corner) {
      if (rng() % 2) lo = pt[k];
      else hi = pt[k];
    } else if (touch) {
      const auto c = rng() % 4;
      if (c == 0) lo = pt[k];
      if (c == 1) hi = pt[k];
    }
    // Within the initial box, widened to the point where rounding put it just outside (the
    // planted m.z = -320.00000000000006 of a patch normal whose exact z is -320).
    b.x[k] = {std::max(lo, std::min(r.lo, pt[k])), std::min(hi, std::max(r.hi, pt[k]))};
  }
  return b;
}

// ---- (1) solutions are never cut off --------------------------------------------------------

TEST(LpContractor, BoundsNear1e300NeverReachClp) {
  // The parallel gripper fixture, its prismatic limits +-1e300 mm (the grammar now refuses any
  // length beyond 1e6 mm; the limits are set here past it): the tree search's LPs crashed Clp
  // (a segfault in its dual simplex). Every grasp is refused, so that the tree is searched.
  auto task = std::get<grammar::TaskSpec>(grammar::load_spec_file(testing::source_path("tests/fixtures/gripper/pinch.yaml")).spec);
  for (auto& j : task.hand.joints)
    for (auto& a : j.angles) a.limits = {-1e300, 1e300};
  const auto original = compiler::build_system(task, {}).system;
  const auto canonical = compiler::to_canonical(original);
  solver::GraspSolveOptions o;
  o.search.max_boxes = 400;
  o.search.max_seconds = 20;
  o.search.threads = 1;
  o.accept = [](const compiler::Configuration&) { return std::optional<std::string>("refused"); };
  const auto r = solver::solve_grasp(task, original, canonical, o);
  EXPECT_EQ(r.status, solver::SearchStatus::kLimit);
  EXPECT_GT(r.lps, 0);
}

TEST(LpContractor, NeverCutsOffAnExactSolution) {
  const Exact ex = exact_system();
  ASSERT_EQ(compiler::max_residual(ex.system, ex.point), 0.0);
  std::mt19937 rng(11);
  LpContractor lp(ex.system);
  int contracted = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Box b = box_around(ex.system, ex.point, rng, trial % 3 == 1, trial % 3 == 2);
    ASSERT_TRUE(b.contains(ex.point));
    const Box before = b;
    const Contraction c = lp.contract(b);
    ASSERT_NE(c, Contraction::kEmpty) << "trial " << trial;
    for (std::size_t k = 0; k < b.size(); ++k)
      ASSERT_TRUE(b.x[k].lo <= ex.point[k] && ex.point[k] <= b.x[k].hi)
          << "trial " << trial << " var " << ex.system.variables[k].name << " [" << b.x[k].lo << ", " << b.x[k].hi
          << "] point " << ex.point[k] << " before [" << before.x[k].lo << ", " << before.x[k].hi << "]";
    contracted += c == Contraction::kContracted ? 1 : 0;
  }
  EXPECT_GT(contracted, 1000);
  EXPECT_EQ(lp.stats().infeasible_proved, 0);
}

TEST(LpContractor, TheDegenerateBoxOfAnExactSolutionIsKept) {
  const Exact ex = exact_system();
  LpContractor lp(ex.system);
  Box b;
  for (double v : ex.point) b.x.push_back({v, v});
  EXPECT_NE(lp.contract(b), Contraction::kEmpty);
  EXPECT_TRUE(b.contains(ex.point));
}

// The planted point satisfies the equations up to rounding only (residual ~1e-11), so a box
// with it on a corner may legitimately lose it by that much; nothing beyond a tolerance of
// 1e-9 (1 + |x|) may go, and no box around it may be declared empty.
TEST(LpContractor, NeverCutsOffAPlantedSolution) {
  int boxes = 0, contracted = 0;
  double worst = 0.0;
  for (unsigned seed : {3u, 17u}) {
    const Planted pl = planted(seed);
    ASSERT_LT(compiler::max_residual(pl.canonical, pl.point), 1e-9);
    LpContractorOptions o;
    o.selection = LpContractorOptions::Selection::kRoundRobin;  // keeps the test fast; all bounds over the trials
    o.budget = 100;
    LpContractor lp(pl.canonical, o);
    std::mt19937 rng(seed);
    for (int trial = 0; trial < 40; ++trial) {
      Box b = box_around(pl.canonical, pl.point, rng, trial % 3 == 1, trial % 3 == 2);
      ASSERT_TRUE(b.contains(pl.point));
      lp.reset_stats();
      const Contraction c = lp.contract(b);
      ++boxes;
      ASSERT_NE(c, Contraction::kEmpty) << "seed " << seed << " trial " << trial;
      contracted += c == Contraction::kContracted ? 1 : 0;
      for (std::size_t k = 0; k < b.size(); ++k) {
        const double x = pl.point[k], tol = 1e-9 * (1 + std::abs(x));
        worst = std::max({worst, (b.x[k].lo - x) / (1 + std::abs(x)), (x - b.x[k].hi) / (1 + std::abs(x))});
        ASSERT_TRUE(b.x[k].lo <= x + tol && x - tol <= b.x[k].hi)
            << "seed " << seed << " trial " << trial << " " << pl.canonical.variables[k].name << " [" << b.x[k].lo
            << ", " << b.x[k].hi << "] point " << x;
      }
    }
  }
  EXPECT_GT(contracted, boxes / 2);
  std::printf("planted: %d boxes, %d contracted, worst relative exclusion %.3g\n", boxes, contracted, worst);
}

TEST(LpContractor, FullPassesKeepThePlantedSolution) {
  const Planted pl = planted(5);
  LpContractor lp(pl.canonical);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    Box b = box_around(pl.canonical, pl.point, rng, trial == 1, trial == 2);
    ASSERT_NE(lp.contract(b), Contraction::kEmpty);
    for (std::size_t k = 0; k < b.size(); ++k) {
      const double x = pl.point[k], tol = 1e-9 * (1 + std::abs(x));
      ASSERT_TRUE(b.x[k].lo <= x + tol && x - tol <= b.x[k].hi) << pl.canonical.variables[k].name;
    }
  }
}

// The deadline, on a fake clock one second later at every reading: the contractor consults it
// before every LP, so a deadline k readings away lets at most k LPs run, and what it returns
// still holds the planted solution.
TEST(LpContractor, TheDeadlineIsConsultedBeforeEveryLp) {
  const Planted pl = planted(3);
  LpContractorOptions o;
  o.selection = LpContractorOptions::Selection::kRoundRobin;  // 60 LPs a call, as in the search
  o.budget = 60;
  o.skip_attained = false;
  std::mt19937 rng(3);
  const Box b0 = box_around(pl.canonical, pl.point, rng, false, false);
  LpContractor unlimited(pl.canonical, o);
  Box full = b0;
  ASSERT_NE(unlimited.contract(full), Contraction::kEmpty);
  ASSERT_GT(unlimited.stats().lps, 40);
  EXPECT_EQ(unlimited.stats().interrupted, 0);
  for (long k : {0L, 3L, 12L, 40L}) {
    std::atomic<long> readings{0};
    const solver::Deadline deadline(static_cast<double>(k) + 0.5, [&] { return static_cast<double>(readings++); });
    LpContractor lp(pl.canonical, o);
    Box b = b0;
    ASSERT_NE(lp.contract_until(b, deadline), Contraction::kEmpty) << k;
    EXPECT_LE(lp.stats().lps, k);
    EXPECT_LT(lp.stats().lps, unlimited.stats().lps);
    EXPECT_EQ(lp.stats().interrupted, 1);
    if (k == 0) {
      EXPECT_EQ(lp.stats().lps, 0);
    }
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double x = pl.point[i], tol = 1e-9 * (1 + std::abs(x));
      ASSERT_TRUE(b.x[i].lo <= x + tol && x - tol <= b.x[i].hi) << k << ": " << pl.canonical.variables[i].name;
      // Only bounds an LP certified moved: the box lies within the initial one.
      EXPECT_TRUE(b0.x[i].lo <= b.x[i].lo && b.x[i].hi <= b0.x[i].hi);
    }
  }
}

// A pass stops after stall_lps LPs in a row that each gain less than stall_gain of the width,
// and round robin resumes at the first LP it did not run.
TEST(LpContractor, AStallingPassStopsAndTheNextResumesWhereItStopped) {
  // x0 + x1 + x2 + x3 = 2 on [0, 1]^4: every bound is attained, no LP can move one.
  System tight;
  tight.form = compiler::Form::kCanonical;
  for (int i = 0; i < 4; ++i) tight.add_variable("x" + std::to_string(i), {0, 1});
  tight.equations.push_back(linear({{0, 1.0}, {1, 1.0}, {2, 1.0}, {3, 1.0}}, -2.0, "sum"));
  LpContractorOptions o;
  o.selection = LpContractorOptions::Selection::kRoundRobin;
  o.budget = 8;  // both bounds of the four
  o.skip_attained = false;
  o.record = true;
  {
    LpContractor lp(tight, o);
    Box b = Box::initial(tight);
    EXPECT_EQ(lp.contract(b), Contraction::kUnchanged);
    EXPECT_EQ(lp.stats().lps, 8) << "no stall rule: the whole budget";
    EXPECT_EQ(lp.stats().stalled, 0);
  }
  o.stall_lps = 3;
  LpContractor lp(tight, o);
  Box b = Box::initial(tight);
  EXPECT_EQ(lp.contract(b), Contraction::kUnchanged);
  EXPECT_EQ(lp.stats().lps, 3) << "min x0, max x0, min x1: three LPs that gained nothing";
  EXPECT_EQ(lp.stats().stalled, 1);
  EXPECT_EQ(lp.contract(b), Contraction::kUnchanged);
  ASSERT_EQ(lp.stats().records.size(), 6u);
  EXPECT_EQ(lp.stats().records[3].variable, 1) << "the second call starts at the first LP not run: max x1";
  EXPECT_TRUE(lp.stats().records[3].maximize);

  // x0 + x1 = 1 on [0, 5]^2: each minimum gains nothing, each maximum cuts 5 to 1. No three in
  // a row gain nothing, so all four run.
  System loose;
  loose.form = compiler::Form::kCanonical;
  for (int i = 0; i < 2; ++i) loose.add_variable("x" + std::to_string(i), {0, 5});
  loose.equations.push_back(linear({{0, 1.0}, {1, 1.0}}, -1.0, "sum"));
  o.budget = 4;
  o.stall_lps = 2;
  LpContractor paying(loose, o);
  Box c = Box::initial(loose);
  EXPECT_EQ(paying.contract(c), Contraction::kContracted);
  EXPECT_EQ(paying.stats().lps, 4);
  EXPECT_EQ(paying.stats().stalled, 0);
  EXPECT_LE(c.x[0].hi, 1.0 + 1e-9);
  EXPECT_LE(c.x[1].hi, 1.0 + 1e-9);
}

// ---- (2) boxes far from solutions are contracted or emptied ---------------------------------

TEST(LpContractor, EmptiesBoxesThatViolateAUnitVector) {
  const System s = golden_canonical("scalpel.upholding");
  LpContractor lp(s);
  for (const char* link : {"index.proximal", "thumb.distal"}) {
    Box b = Box::initial(s);
    for (const char* c : {"x", "y", "z"}) b.x[static_cast<std::size_t>(s.index_of(std::string(link) + ".R.c." + c))] = {0.8, 1.0};
    EXPECT_EQ(lp.contract(b), Contraction::kEmpty) << link;
  }
  EXPECT_GE(lp.stats().infeasible_proved, 1);
}

TEST(LpContractor, ContractsTheOtherComponentsOfAUnitVector) {
  const System s = golden_canonical("scalpel.upholding");
  LpContractor lp(s);
  Box b = Box::initial(s);
  const auto cx = static_cast<std::size_t>(s.index_of("index.proximal.R.c.x"));
  const auto cy = static_cast<std::size_t>(s.index_of("index.proximal.R.c.y"));
  b.x[cx] = {0.9, 1.0};
  ASSERT_EQ(lp.contract(b), Contraction::kContracted);
  // c.y^2 <= 1 - 0.81: the triangle of sq[c.y] on [-1, 1] gives |c.y| <= (1.19)/2.
  EXPECT_LE(b.x[cy].hi, 0.6);
  EXPECT_GE(b.x[cy].lo, -0.6);
  EXPECT_GE(b.x[cy].hi, std::sqrt(0.19));  // and keeps what is possible
}

// Boxes where some x_t = x_a^2 / x_a x_b / f(x_a, x_b) is impossible: always emptied.
TEST(LpContractor, EmptiesBoxesInconsistentWithOneEquation) {
  const Planted pl = planted(9);
  LpContractorOptions o;
  o.selection = LpContractorOptions::Selection::kRoundRobin;
  o.budget = 8;
  LpContractor lp(pl.canonical, o);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int tried = 0, emptied = 0;
  for (const auto& e : pl.canonical.equations) {
    if (e.kind == Equation::Kind::kPolynomial || tried >= 60 || rng() % 4) continue;
    Box b = Box::initial(pl.canonical);
    auto& t = b.x[static_cast<std::size_t>(e.target)];
    auto& a = b.x[static_cast<std::size_t>(e.a)];
    if (!(a.hi > a.lo)) continue;
    // Shrink x_a to a random sub-interval; the image of the equation on the box is then some
    // range R; put x_t strictly above it.
    const double l = a.lo + 0.5 * U(rng) * (a.hi - a.lo);
    a = {l, l + 0.25 * (a.hi - l)};
    double rmax = -1e300;
    std::vector<double> xs;
    for (int i = 0; i <= 64; ++i) xs.push_back(a.lo + (a.hi - a.lo) * i / 64.0);
    const auto bb = e.b >= 0 ? b.x[static_cast<std::size_t>(e.b)] : Interval{0, 0};
    for (double xa : xs)
      for (int j = 0; j <= 64; ++j) {
        const double xb = bb.lo + (bb.hi - bb.lo) * j / 64.0;
        double val = 0;
        if (e.kind == Equation::Kind::kSquare) val = xa * xa;
        else if (e.kind == Equation::Kind::kProduct) val = xa * xb;
        else val = e.f.evaluate(xa, e.b >= 0 ? xb : 0.0);
        rmax = std::max(rmax, val);
      }
    const double gap = 0.05 * (1 + std::abs(rmax));
    t = {rmax + gap, rmax + 2 * gap};
    ++tried;
    emptied += lp.contract(b) == Contraction::kEmpty ? 1 : 0;
  }
  ASSERT_GT(tried, 20);
  EXPECT_EQ(emptied, tried);
}

TEST(LpContractor, EmptiesOrContractsBoxesFarFromTheExactSolutionSet) {
  // The exact system's solutions have x^2 + x y = 0.125, 2u - x = 0.25, y + v = 0.375.
  const Exact ex = exact_system();
  LpContractor lp(ex.system);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int emptied = 0, contracted = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Box b = Box::initial(ex.system);
    // x, y in a small square whose (x, y) violate x^2 + x y = 0.125 by a margin.
    double x0, y0;
    do {
      x0 = U(rng), y0 = U(rng);
    } while (std::abs(x0 * x0 + x0 * y0 - 0.125) < 0.2);
    b.x[0] = {x0 - 0.02, x0 + 0.02};
    b.x[1] = {y0 - 0.02, y0 + 0.02};
    const auto c = lp.contract(b);
    emptied += c == Contraction::kEmpty;
    contracted += c == Contraction::kContracted;
  }
  EXPECT_EQ(emptied + contracted, 300);
  EXPECT_GT(emptied, 250);
}

// ---- (3) certified bounds are as tight as the float LP optima ------------------------------

TEST(LpContractor, CertifiedBoundsMatchTheFloatOptima) {
  const Planted pl = planted(21);
  LpContractorOptions o;
  o.record = true;
  o.skip_attained = false;
  o.tighten_in_pass = false;
  LpContractor lp(pl.canonical, o);
  std::mt19937 rng(21);
  double worst = 0.0;
  long checked = 0;
  for (int trial = 0; trial < 2; ++trial) {
    Box b = box_around(pl.canonical, pl.point, rng, false, false);
    const Box before = b;
    lp.reset_stats();
    ASSERT_NE(lp.contract(b), Contraction::kEmpty);
    EXPECT_EQ(lp.stats().infeasible_unproved, 0);
    EXPECT_EQ(lp.stats().failures, 0);
    for (const auto& r : lp.stats().records) {
      if (r.status != 0) continue;
      const auto k = static_cast<std::size_t>(r.variable);
      const double scale = 1 + std::abs(r.float_value);
      // loss of the certified bound against the LP optimum (positive = looser)
      const double loss = (r.maximize ? r.safe_value - r.float_value : r.float_value - r.safe_value) / scale;
      worst = std::max(worst, loss);
      EXPECT_LT(loss, 1e-6) << pl.canonical.variables[k].name;
      // the box reflects it: as tight as the optimum (or the old bound when that was tighter)
      const double target = r.maximize ? std::min(before.x[k].hi, r.float_value) : std::max(before.x[k].lo, r.float_value);
      if (r.maximize) EXPECT_LE(b.x[k].hi, target + 1e-6 * scale);
      else EXPECT_GE(b.x[k].lo, target - 1e-6 * scale);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  std::printf("certified vs float optimum: %ld LPs, worst relative loss %.3g, %ld repaired, %ld failed\n", checked, worst,
              lp.stats().repairs, lp.stats().failures);
}

TEST(LpContractor, WarmAndColdStartsAgree) {
  const Exact ex = exact_system();
  // Without the order-dependent shortcuts every LP has one optimum value, whichever vertex.
  LpContractorOptions warm;
  warm.skip_attained = false;
  warm.tighten_in_pass = false;
  LpContractorOptions cold = warm;
  cold.warm_start = false;
  LpContractor a(ex.system, warm), c(ex.system, cold);
  std::mt19937 rng(8);
  for (int trial = 0; trial < 200; ++trial) {
    Box b1 = box_around(ex.system, ex.point, rng, trial % 2 == 1, false), b2 = b1;
    a.contract(b1);
    c.contract(b2);
    for (std::size_t k = 0; k < b1.size(); ++k) {
      // Equal up to what Clp's primal and dual tolerances (1e-7) allow on these row scales.
      EXPECT_NEAR(b1.x[k].lo, b2.x[k].lo, 1e-5) << trial;
      EXPECT_NEAR(b1.x[k].hi, b2.x[k].hi, 1e-5) << trial;
    }
  }
}

TEST(LpContractor, SelectionsSpendFewerLps) {
  const System s = golden_canonical("scalpel.upholding");
  Box b0 = Box::initial(s);
  b0.x[static_cast<std::size_t>(s.index_of("index.proximal.R.c.x"))] = {0.9, 1.0};
  LpContractorOptions o;
  o.skip_attained = false;
  LpContractor all(s, o);
  Box b = b0;
  all.contract(b);
  o.skip_attained = true;
  LpContractor skip(s, o);
  Box b2 = b0;
  skip.contract(b2);
  o.selection = LpContractorOptions::Selection::kRoundRobin;
  o.budget = 40;
  LpContractor rr(s, o);
  Box b3 = b0;
  rr.contract(b3);
  EXPECT_LE(rr.stats().lps, 40);
  EXPECT_LT(skip.stats().lps, all.stats().lps);
  std::printf("LPs per pass: all %ld, skip-attained %ld (+%ld skipped), round-robin %ld\n", all.stats().lps,
              skip.stats().lps, skip.stats().skipped, rr.stats().lps);
}

// ---- (4) the relaxations contain their surfaces --------------------------------------------

Quad quad_casteljau(std::vector<Quad> c, Quad t) {
  for (std::size_t level = 1; level < c.size(); ++level)
    for (std::size_t i = 0; i + level < c.size(); ++i) c[i] = c[i] + t * (c[i + 1] - c[i]);
  return c[0];
}

Quad quad_eval(const grammar::BernsteinPoly& f, Quad u, Quad v) {
  std::vector<Quad> rows;
  for (int i = 0; i <= f.degree_u; ++i) {
    std::vector<Quad> line;
    for (int j = 0; j <= f.degree_v; ++j) line.push_back(f.coefficient(i, j));
    rows.push_back(quad_casteljau(line, v));
  }
  return quad_casteljau(rows, u);
}

// Restricted control values by blossoming, in quad precision.
std::vector<Quad> quad_restricted(const grammar::BernsteinPoly& f, double a0, double a1, double b0, double b1) {
  auto blossom_line = [](const std::vector<Quad>& c, double t0, double t1) {
    const std::size_t n = c.size() - 1;
    std::vector<Quad> out(n + 1);
    for (std::size_t k = 0; k <= n; ++k) {
      std::vector<Quad> w = c;
      for (std::size_t level = 1; level <= n; ++level) {
        const Quad t = level <= k ? t1 : t0;
        for (std::size_t i = 0; i + level <= n; ++i) w[i] = w[i] + t * (w[i + 1] - w[i]);
      }
      out[k] = w[0];
    }
    return out;
  };
  const std::size_t R = static_cast<std::size_t>(f.degree_u + 1), C = static_cast<std::size_t>(f.degree_v + 1);
  std::vector<Quad> g(f.coefficients.begin(), f.coefficients.end());
  for (std::size_t j = 0; j < C; ++j) {
    std::vector<Quad> line;
    for (std::size_t i = 0; i < R; ++i) line.push_back(g[i * C + j]);
    line = blossom_line(line, a0, a1);
    for (std::size_t i = 0; i < R; ++i) g[i * C + j] = line[i];
  }
  for (std::size_t i = 0; i < R; ++i) {
    std::vector<Quad> line(g.begin() + static_cast<std::ptrdiff_t>(i * C), g.begin() + static_cast<std::ptrdiff_t>((i + 1) * C));
    line = blossom_line(line, b0, b1);
    std::copy(line.begin(), line.end(), g.begin() + static_cast<std::ptrdiff_t>(i * C));
  }
  return g;
}

// Row value at (x_0 = xa, x_1 = xb, x_2 = xt) for rows over columns {0, 1, 2}.
Quad row_value(const solver::polytope::Row& r, const Quad* x) {
  Quad s = 0;
  for (int k = 0; k < r.size; ++k) s += Quad(r.coef[static_cast<std::size_t>(k)]) * x[r.col[static_cast<std::size_t>(k)]];
  return s;
}

bool row_holds(const solver::polytope::Row& r, const Quad* x) {
  const Quad v = row_value(r, x);
  return Quad(r.lo) <= v && v <= Quad(r.hi);
}

Interval random_subinterval(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  switch (rng() % 6) {
    case 0: return {0.0, 1.0};
    case 1: {
      const double a = U(rng);
      return {a, a};  // degenerate
    }
    case 2: {
      const double a = U(rng) * 0.999;
      return {a, a + 1e-12};  // tiny
    }
    case 3: return {0.0, U(rng)};
    default: {
      double a = U(rng), b = U(rng);
      if (a > b) std::swap(a, b);
      return {a, b};
    }
  }
}

TEST(Polytope, BernsteinHullContainsItsPatch) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> U(0.0, 1.0), C(-10.0, 10.0);
  long facets = 0, touching = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    Equation e;
    e.kind = Equation::Kind::kBernstein;
    e.target = 2;
    e.a = 0;
    const bool univariate = trial % 5 == 0;
    e.b = univariate ? -1 : 1;
    e.f.degree_u = static_cast<int>(rng() % 6);
    e.f.degree_v = univariate ? 0 : static_cast<int>(rng() % 6);
    const int kind = static_cast<int>(rng() % 4);
    for (int k = 0; k < (e.f.degree_u + 1) * (e.f.degree_v + 1); ++k) {
      double c = C(rng);
      if (kind == 1) c = std::round(c);                 // small integers (flat / repeated values)
      if (kind == 2) c = 3.0 + 1e-9 * c;                // nearly flat
      if (kind == 3 && k > 0) c = e.f.coefficients[0];  // constant
      e.f.coefficients.push_back(c);
    }
    const Interval xa = random_subinterval(rng), xb = univariate ? Interval{0, 0} : random_subinterval(rng);
    std::vector<solver::polytope::Row> rows(static_cast<std::size_t>(solver::polytope::bernstein_slots(e)));
    const int used = solver::polytope::bernstein_rows(e, xa, xb, rows);
    ASSERT_GE(used, 1);
    // Points of the surface: corners, edges, random.
    for (int sample = 0; sample < 40; ++sample) {
      double a = xa.lo + U(rng) * (xa.hi - xa.lo), b = xb.lo + U(rng) * (xb.hi - xb.lo);
      if (sample < 4) a = sample & 1 ? xa.hi : xa.lo, b = sample & 2 ? xb.hi : xb.lo;
      a = std::clamp(a, xa.lo, xa.hi);
      b = std::clamp(b, xb.lo, xb.hi);
      const Quad x[3] = {a, b, quad_eval(e.f, a, univariate ? 0.0 : b)};
      for (int r = 0; r < used; ++r)
        ASSERT_TRUE(row_holds(rows[static_cast<std::size_t>(r)], x)) << "trial " << trial << " row " << r << " at " << a << ", " << b;
    }
    // The restricted control points themselves (the hull's vertices) are inside.
    const auto cp = quad_restricted(e.f, xa.lo, xa.hi, univariate ? 0.0 : xb.lo, univariate ? 1.0 : xb.hi);
    const int du = e.f.degree_u, dv = e.f.degree_v;
    for (int p = 0; p <= du; ++p)
      for (int q = 0; q <= dv; ++q) {
        const Quad X = du ? Quad(xa.lo) + Quad(xa.hi - xa.lo) * p / du : Quad(xa.lo);  // xa.hi - xa.lo exact here? see below
        const Quad Y = univariate ? Quad(0) : (dv ? Quad(xb.lo) + Quad(xb.hi - xb.lo) * q / dv : Quad(xb.lo));
        const Quad x[3] = {X, Y, cp[static_cast<std::size_t>(p * (dv + 1) + q)]};
        for (int r = 0; r < used; ++r) {
          const auto& row = rows[static_cast<std::size_t>(r)];
          // X, Y use the rounded width; allow that rounding (|coef| * 1 ulp of the width).
          Quad slack = 0;
          for (int k = 0; k < row.size; ++k)
            if (row.col[static_cast<std::size_t>(k)] < 2)
              slack += Quad(std::abs(row.coef[static_cast<std::size_t>(k)])) * Quad(1e-16);
          const Quad v = row_value(row, x);
          ASSERT_TRUE(Quad(row.lo) - slack <= v && v <= Quad(row.hi) + slack) << "trial " << trial << " control point " << p << "," << q;
        }
      }
    // Tightness: each facet touches a control point (up to rounding) when the box is not tiny.
    if (xa.hi - xa.lo > 1e-3 && (univariate || xb.hi - xb.lo > 1e-3) && kind != 2) {
      for (int r = 1; r < used; ++r) {
        const auto& row = rows[static_cast<std::size_t>(r)];
        double best = 1e300;
        for (int p = 0; p <= du; ++p)
          for (int q = 0; q <= dv; ++q) {
            const Quad X = du ? Quad(xa.lo) + Quad(xa.hi - xa.lo) * p / du : Quad(xa.lo);
            const Quad Y = univariate ? Quad(0) : (dv ? Quad(xb.lo) + Quad(xb.hi - xb.lo) * q / dv : Quad(xb.lo));
            const Quad x[3] = {X, Y, cp[static_cast<std::size_t>(p * (dv + 1) + q)]};
            const Quad v = row_value(row, x);
            if (row.hi < 1e300) best = std::min(best, static_cast<double>(Quad(row.hi) - v));
            if (row.lo > -1e300) best = std::min(best, static_cast<double>(v - Quad(row.lo)));
          }
        ++facets;
        touching += best < 1e-9 * (1 + std::abs(row.hi < 1e300 ? row.hi : row.lo)) ? 1 : 0;
      }
    }
  }
  EXPECT_GT(facets, 1000);
  EXPECT_EQ(touching, facets);
}

TEST(Polytope, SquareAndProductRowsContainTheirSurfaces) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<solver::polytope::Row> rows(4);
  for (int trial = 0; trial < 20000; ++trial) {
    const double s1 = std::pow(10.0, static_cast<int>(rng() % 7) - 3), s2 = std::pow(10.0, static_cast<int>(rng() % 7) - 3);
    double l = U(rng) * s1, u = U(rng) * s1, lb = U(rng) * s2, ub = U(rng) * s2;
    if (l > u) std::swap(l, u);
    if (lb > ub) std::swap(lb, ub);
    if (trial % 7 == 0) u = l;
    for (int sample = 0; sample < 6; ++sample) {
      double a = sample == 0 ? l : sample == 1 ? u : l + (u - l) * (0.5 + 0.5 * U(rng));
      double b = sample == 2 ? lb : sample == 3 ? ub : lb + (ub - lb) * (0.5 + 0.5 * U(rng));
      a = std::clamp(a, l, u);
      b = std::clamp(b, lb, ub);
      solver::polytope::square_rows(2, 0, {l, u}, rows);
      const Quad xs[3] = {a, 0, Quad(a) * Quad(a)};
      for (const auto& r : rows) ASSERT_TRUE(row_holds(r, xs)) << "square " << trial;
      solver::polytope::product_rows(2, 0, 1, {l, u}, {lb, ub}, rows);
      const Quad xp[3] = {a, b, Quad(a) * Quad(b)};
      for (const auto& r : rows) ASSERT_TRUE(row_holds(r, xp)) << "product " << trial;
    }
  }
}

TEST(Polytope, RestrictedEnclosureContainsTheExactControlValues) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> U(0.0, 1.0), C(-100.0, 100.0);
  double width = 0.0;  // relative to the coefficients' magnitude
  for (int trial = 0; trial < 2000; ++trial) {
    grammar::BernsteinPoly f;
    f.degree_u = static_cast<int>(rng() % 6);
    f.degree_v = static_cast<int>(rng() % 6);
    for (int k = 0; k < (f.degree_u + 1) * (f.degree_v + 1); ++k) f.coefficients.push_back(C(rng));
    const Interval a = random_subinterval(rng), b = random_subinterval(rng);
    const auto enc = solver::polytope::restricted_enclosure(f, a.lo, a.hi, b.lo, b.hi);
    const auto exact = quad_restricted(f, a.lo, a.hi, b.lo, b.hi);
    const auto approx = f.restricted(a.lo, a.hi, b.lo, b.hi);
    for (std::size_t k = 0; k < enc.size(); ++k) {
      ASSERT_TRUE(Quad(enc[k].lo) <= exact[k] && exact[k] <= Quad(enc[k].hi)) << trial;
      width = std::max(width, (enc[k].hi - enc[k].lo) / 100.0);
      EXPECT_NEAR(approx.coefficients[k], static_cast<double>(exact[k]), 1e-9);  // matches grammar's de Casteljau
    }
  }
  EXPECT_LT(width, 1e-13);
  std::printf("widest enclosure of a restricted control value: %.3g (relative)\n", width);
}

// ---- timing (printed) -----------------------------------------------------------------------
//   lp_contractor_test --gtest_filter='LpTiming.*' --gtest_also_run_disabled_tests
// Boxes of a small depth-first branch-and-prune on scalpel.upholding (contract, bisect the
// widest variable relative to its initial width), then the same boxes through each variant.

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::vector<Box> branch_and_prune_boxes(const System& s, int nodes) {
  LpContractor lp(s);
  std::vector<Box> stack{Box::initial(s)}, seen;
  while (!stack.empty() && static_cast<int>(seen.size()) < nodes) {
    Box b = stack.back();
    stack.pop_back();
    seen.push_back(b);
    if (lp.contract(b) == Contraction::kEmpty) continue;
    std::size_t best = 0;
    double ratio = -1;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const double w0 = s.variables[k].range.hi - s.variables[k].range.lo;
      if (w0 > 0 && (b.x[k].hi - b.x[k].lo) / w0 > ratio) ratio = (b.x[k].hi - b.x[k].lo) / w0, best = k;
    }
    if (ratio < 1e-3) continue;
    Box l = b, r = b;
    const double mid = 0.5 * (b.x[best].lo + b.x[best].hi);
    l.x[best].hi = mid;
    r.x[best].lo = mid;
    stack.push_back(r);
    stack.push_back(l);
  }
  return seen;
}

struct VariantResult {
  long lps = 0, skipped = 0, iterations = 0, empties = 0, unproved = 0, repairs = 0;
  double seconds = 0, shrink = 0;  // shrink: mean over kept boxes and variables of 1 - w_after / w_before
  std::vector<double> per_lp, per_call;
};

VariantResult run_variant(const System& s, const std::vector<Box>& boxes, LpContractorOptions o) {
  o.record = true;
  LpContractor lp(s, o);
  VariantResult r;
  for (const Box& b0 : boxes) {
    Box b = b0;
    lp.reset_stats();
    const auto t0 = std::chrono::steady_clock::now();
    const auto c = lp.contract(b);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.per_call.push_back(dt);
    r.seconds += dt;
    r.lps += lp.stats().lps;
    r.skipped += lp.stats().skipped;
    r.iterations += lp.stats().iterations;
    r.unproved += lp.stats().infeasible_unproved;
    r.repairs += lp.stats().repairs;
    for (const auto& rec : lp.stats().records) r.per_lp.push_back(rec.seconds);
    if (c == Contraction::kEmpty) {
      ++r.empties;
      continue;
    }
    double sum = 0;
    int count = 0;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const double w0 = b0.x[k].hi - b0.x[k].lo, w1 = b.x[k].hi - b.x[k].lo;
      if (w0 > 0) sum += 1 - w1 / w0, ++count;
    }
    r.shrink += count ? sum / count : 0.0;
  }
  const long kept = static_cast<long>(boxes.size()) - r.empties;
  if (kept > 0) r.shrink /= static_cast<double>(kept);
  return r;
}

void print_variant(const char* name, const VariantResult& r, std::size_t boxes) {
  std::printf("%-34s %6ld LPs %6ld skipped %8ld it  LP median %6.3f ms mean %6.3f ms  call median %7.1f ms  total %6.2f s  "
              "empty %ld/%zu  shrink %.3f  (infeasible unproved %ld, repairs %ld)\n",
              name, r.lps, r.skipped, r.iterations, 1e3 * median(r.per_lp),
              1e3 * (r.per_lp.empty() ? 0.0 : r.seconds / static_cast<double>(r.per_lp.size())), 1e3 * median(r.per_call),
              r.seconds, r.empties, boxes, r.shrink, r.unproved, r.repairs);
}

TEST(LpTiming, ScalpelUpholding) {
  const System s = golden_canonical("scalpel.upholding");
  const auto boxes = branch_and_prune_boxes(s, 3);
  LpContractor probe(s);
  std::printf("scalpel.upholding canonical: %d variables, LP %d rows x %d columns, %zu boxes\n", s.nv(), probe.lp_rows(),
              probe.lp_columns(), boxes.size());
  print_variant("default (all bounds, skip attained)", run_variant(s, boxes, {}), boxes.size());
}

TEST(LpTiming, DISABLED_Variants) {
  const System s = golden_canonical("scalpel.upholding");
  const int n = std::getenv("LP_BOXES") ? std::atoi(std::getenv("LP_BOXES")) : 16;
  const auto boxes = branch_and_prune_boxes(s, n);
  std::printf("%zu boxes of a depth-first branch-and-prune on scalpel.upholding\n", boxes.size());
  using Sel = LpContractorOptions::Selection;
  struct V {
    const char* name;
    LpContractorOptions o;
  };
  std::vector<V> vs;
  auto add = [&](const char* name, auto edit) {
    LpContractorOptions o;
    edit(o);
    vs.push_back({name, o});
  };
  add("thesis: all 2n, no shortcuts", [](auto& o) { o.skip_attained = false; o.tighten_in_pass = false; });
  add("all 2n, tighten in pass", [](auto& o) { o.skip_attained = false; });
  add("default: all, skip attained", [](auto&) {});
  add("default, interleaved min/max", [](auto& o) { o.interleave = true; });
  add("default, cold (no warm start)", [](auto& o) { o.warm_start = false; });
  add("default, 3 passes", [](auto& o) { o.max_passes = 3; });
  add("wide (> 5% of initial width)", [](auto& o) { o.selection = Sel::kWide; });
  add("wide (> 20% of initial width)", [](auto& o) { o.selection = Sel::kWide; o.wide_fraction = 0.2; });
  add("round robin, 64 LPs per call", [](auto& o) { o.selection = Sel::kRoundRobin; o.budget = 64; });
  add("round robin, 200 LPs per call", [](auto& o) { o.selection = Sel::kRoundRobin; o.budget = 200; });
  add("default, scaling auto (3)", [](auto& o) { o.scaling = 3; });
  add("default, no scaling", [](auto& o) { o.scaling = 0; });
  for (const auto& v : vs) print_variant(v.name, run_variant(s, boxes, v.o), boxes.size());
}

// Warm-started and cold LPs have the same optima, so their certified bounds must agree (this
// caught duals polluted by the primal simplex's infeasibility cost, see certified_from_duals).
TEST(LpContractor, WarmAndColdCertifiedBoundsAgreeOnUpholding) {
  const System s = golden_canonical("scalpel.upholding");
  const auto boxes = branch_and_prune_boxes(s, 2);
  LpContractorOptions o;
  o.skip_attained = false;
  o.tighten_in_pass = false;
  o.record = true;
  LpContractorOptions c = o;
  c.warm_start = false;
  LpContractor warm(s, o), cold(s, c);
  long compared = 0;
  for (const auto& b0 : boxes) {
    Box x = b0, y = b0;
    warm.reset_stats();
    cold.reset_stats();
    warm.contract(x);
    cold.contract(y);
    const auto& rw = warm.stats().records;
    const auto& rc = cold.stats().records;
    ASSERT_EQ(rw.size(), rc.size());
    for (std::size_t i = 0; i < rw.size(); ++i) {
      if (rw[i].status != 0 || rc[i].status != 0) continue;
      ++compared;
      EXPECT_NEAR(rw[i].safe_value, rc[i].safe_value, 1e-6 * (1 + std::abs(rw[i].safe_value)))
          << s.variables[static_cast<std::size_t>(rw[i].variable)].name << (rw[i].maximize ? " max" : " min");
    }
  }
  EXPECT_GT(compared, 1500);
}

}  // namespace
}  // namespace taskgrasp
