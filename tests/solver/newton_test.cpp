// The local solver on the original systems: analytic Jacobians (Bernstein derivatives
// included) match finite differences; from perturbed planted points it converges to points
// satisfying every original equation, inside the bounds; minimum-norm steps on an
// underdetermined toy; polish() reaches the floating-point floor.
#include "solver_test_support.h"
#include "taskgrasp/solver/evaluator.h"
#include "taskgrasp/solver/newton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace taskgrasp::solver {
namespace {

using compiler::Equation;
using compiler::Polynomial;
using compiler::System;

System circle(compiler::Interval x, compiler::Interval y) {
  System s;
  s.add_variable("x", x);
  s.add_variable("y", y);
  Equation e;
  e.tag = "circle";
  e.poly = Polynomial::variable(0) * Polynomial::variable(0) + Polynomial::variable(1) * Polynomial::variable(1) -
           Polynomial::constant(1.0);
  s.equations.push_back(e);
  return s;
}

bool within(const System& s, const std::vector<double>& x) {
  for (int i = 0; i < s.nv(); ++i)
    if (!s.variable(i).range.contains(x[static_cast<std::size_t>(i)])) return false;
  return true;
}

TEST(Newton, AnalyticJacobianMatchesFiniteDifferences) {
  const auto p = testing::planted(testing::contact_sets()[1], 2);
  const Evaluator ev(p.original);
  const Eigen::MatrixXd j = ev.dense_jacobian(p.x);
  int bernstein_rows = 0;
  for (int e = 0; e < ev.ne(); ++e) {
    if (p.original.equations[static_cast<std::size_t>(e)].kind == Equation::Kind::kBernstein) ++bernstein_rows;
    EXPECT_NEAR(ev.residual(e, p.x), p.original.equations[static_cast<std::size_t>(e)].residual(p.x), 1e-9);
    for (int v : ev.variables(e)) {
      std::vector<double> xp = p.x, xm = p.x;
      const double h = 1e-6 * std::max(1.0, std::abs(p.x[static_cast<std::size_t>(v)]));
      xp[static_cast<std::size_t>(v)] += h;
      xm[static_cast<std::size_t>(v)] -= h;
      const double fd = (ev.residual(e, xp) - ev.residual(e, xm)) / (2 * h);
      EXPECT_NEAR(j(e, v), fd, 1e-6 * std::max(1.0, std::abs(fd))) << p.original.equations[static_cast<std::size_t>(e)].tag;
    }
  }
  EXPECT_GT(bernstein_rows, 0);
  // The sparse and dense Jacobians agree.
  EXPECT_LT((Eigen::MatrixXd(ev.jacobian(p.x)) - j).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Newton, ConvergesFromPerturbedPlantedPoints) {
  std::mt19937 rng(21);
  std::normal_distribution<double> N(0.0, 1.0);
  for (std::size_t set = 0; set < testing::contact_sets().size(); ++set) {
    for (unsigned seed : {1u, 2u, 3u}) {
      const auto p = testing::planted(testing::contact_sets()[set], seed);
      const NewtonSolver newton(p.original);
      for (double eps : {1e-6, 1e-4, 1e-2}) {
        std::vector<double> start = p.x;
        for (std::size_t i = 0; i < start.size(); ++i)
          if (p.original.variables[i].range.lo < p.original.variables[i].range.hi)
            start[i] += eps * N(rng) * std::max(1.0, std::abs(start[i]));
        const auto r = newton.solve(start);
        ASSERT_TRUE(r.converged) << "set " << set << " seed " << seed << " eps " << eps << ": relative residual "
                                 << r.relative_residual << " after " << r.iterations << " iterations";
        EXPECT_LE(r.relative_residual, 1e-12);
        EXPECT_LE(compiler::max_residual(p.original, r.x), 1e-9);
        EXPECT_LE(r.iterations, 20);
        EXPECT_TRUE(within(p.original, r.x));
      }
    }
  }
}

TEST(Newton, SolvesInsideACanonicalBox) {
  // solve(Box) starts at the midpoint of the box's original entries and stays in the box.
  const auto p = testing::planted(testing::contact_sets()[0], 6);
  Box b = Box::initial(p.canonical);
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double w = b.x[i].hi - b.x[i].lo;
    b.x[i] = {std::max(b.x[i].lo, p.xc[i] - 0.002 * w), std::min(b.x[i].hi, p.xc[i] + 0.001 * w)};
  }
  const NewtonSolver newton(p.original);
  const auto r = newton.solve(b);
  ASSERT_TRUE(r.converged) << r.relative_residual;
  for (int i = 0; i < p.original.nv(); ++i) {
    EXPECT_GE(r.x[static_cast<std::size_t>(i)], b.x[static_cast<std::size_t>(i)].lo);
    EXPECT_LE(r.x[static_cast<std::size_t>(i)], b.x[static_cast<std::size_t>(i)].hi);
  }
  EXPECT_LE(compiler::max_residual(p.original, r.x), 1e-9);
}

TEST(Newton, MinimumNormStepsOnAnUnderdeterminedSystem) {
  // x^2 + y^2 = 1 from (1, 1): minimum-norm Gauss-Newton steps stay on the diagonal.
  const auto s = circle({-2, 2}, {-2, 2});
  const auto r = solve_newton(s, {1.0, 1.0});
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(r.x[1], std::sqrt(0.5), 1e-9);
  EXPECT_LE(r.max_residual, 1e-15);
  // With bounds: x in [0.9, 1], y in [0, 0.2] from (0.95, 0.1) lands on the arc inside them.
  const auto sb = circle({0.9, 1.0}, {0.0, 0.2});
  const auto rb = solve_newton(sb, {0.95, 0.1});
  ASSERT_TRUE(rb.converged);
  EXPECT_TRUE(within(sb, rb.x));
  // From (0.1, 1.9): the first steps run into y's upper region and x's bounds, and still end on the arc.
  const auto sc = circle({0.0, 0.5}, {0.5, 2.0});
  const auto rc = solve_newton(sc, {0.1, 1.9});
  ASSERT_TRUE(rc.converged);
  EXPECT_TRUE(within(sc, rc.x));
  // No solution in the bounds: not converged, and the point stays inside.
  const auto sn = circle({0.0, 0.5}, {0.0, 0.5});
  const auto rn = solve_newton(sn, {0.25, 0.25});
  EXPECT_FALSE(rn.converged);
  EXPECT_TRUE(within(sn, rn.x));
}

TEST(Newton, PolishReachesTheFloatingPointFloor) {
  std::mt19937 rng(22);
  std::normal_distribution<double> N(0.0, 1.0);
  for (std::size_t set = 0; set < testing::contact_sets().size(); ++set) {
    const auto p = testing::planted(testing::contact_sets()[set], 9);
    std::vector<double> x = p.x;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (p.original.variables[i].range.lo < p.original.variables[i].range.hi) x[i] += 1e-7 * N(rng);
    const auto r = polish(p.original, x);
    EXPECT_TRUE(r.converged);
    // Every equation at rounding level relative to its largest term (e.g. 1e-16 x 1e5 mm^2).
    EXPECT_LE(r.relative_residual, 1e-14);
    // Unit-scale equations (most of them) to ~1e-13 absolute and below.
    const Evaluator ev(p.original);
    for (int e = 0; e < ev.ne(); ++e)
      if (ev.scale(e, r.x) <= 1.0) {
        EXPECT_LE(std::abs(ev.residual(e, r.x)), 1e-13) << p.original.equations[static_cast<std::size_t>(e)].tag;
      }
  }
}

}  // namespace
}  // namespace taskgrasp::solver
