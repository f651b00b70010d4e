// Certification: planted SA-hand solutions with 2-4 contacts are proven (Krawczyk on the
// square subsystem, redundant rows dropped and checked, reported as such); perturbed points
// (one coordinate moved by 1e-3) are not; small square and underdetermined toys.
#include "solver_test_support.h"
#include "taskgrasp/solver/certify.h"
#include "taskgrasp/solver/interval.h"

#include <gtest/gtest.h>

#include <random>

namespace taskgrasp::solver {
namespace {

using compiler::Equation;
using compiler::Polynomial;
using compiler::System;

Polynomial var(int i) { return Polynomial::variable(i); }

TEST(Certify, SquareAndUnderdeterminedToys) {
  {  // x^2 - 2 = 0: square, nothing fixed or dropped.
    System s;
    s.add_variable("x", {0, 2});
    Equation e;
    e.tag = "sqrt2";
    e.poly = var(0) * var(0) - Polynomial::constant(2.0);
    s.equations.push_back(e);
    const auto c = certify(s, {std::sqrt(2.0)});
    ASSERT_TRUE(c.proven) << c.reason;
    EXPECT_EQ(c.method, "krawczyk");
    EXPECT_EQ(c.dimension, 0);
    EXPECT_TRUE(c.dropped.empty());
    EXPECT_TRUE(c.box[0].contains(std::sqrt(2.0)));
    EXPECT_LT(width(c.box[0]), 1e-12);
    EXPECT_FALSE(certify(s, {std::sqrt(2.0) + 1e-3}).proven);
  }
  {  // x^2 + y^2 = 1 plus a redundant copy 2x^2 + 2y^2 = 2: d = 1, one row dropped.
    System s;
    s.add_variable("x", {-2, 2});
    s.add_variable("y", {-2, 2});
    Equation e;
    e.tag = "circle";
    e.poly = var(0) * var(0) + var(1) * var(1) - Polynomial::constant(1.0);
    s.equations.push_back(e);
    e.tag = "circle2";
    e.poly = e.poly * 2.0;
    s.equations.push_back(e);
    s.redundant = 1;
    const auto c = certify(s, {0.6, 0.8});
    ASSERT_TRUE(c.proven) << c.reason;
    EXPECT_EQ(c.method, "krawczyk (reduced, 1 rows dropped)");
    EXPECT_EQ(c.dimension, 1);
    EXPECT_EQ(c.predicted_dimension, 1);
    EXPECT_EQ(c.fixed.size(), 1u);
    EXPECT_EQ(c.dropped.size(), 1u);
    EXPECT_LE(c.dropped_residual, 1e-12);
    EXPECT_TRUE(c.within_ranges);
    EXPECT_FALSE(certify(s, {0.6, 0.8 + 1e-3}).proven);
  }
}

TEST(Certify, PlantedSolutionsAreProven) {
  for (std::size_t set = 0; set < testing::contact_sets().size(); ++set) {
    for (unsigned seed : {1u, 2u, 3u}) {
      const auto p = testing::planted(testing::contact_sets()[set], seed);
      const auto c = certify(p.original, p.x);
      ASSERT_TRUE(c.proven) << "set " << set << " seed " << seed << ": " << c.reason;
      EXPECT_EQ(c.dimension, p.original.predicted_dimension());
      EXPECT_EQ(static_cast<int>(c.fixed.size()), c.dimension);
      EXPECT_EQ(c.unknowns.size(), c.rows.size());
      EXPECT_EQ(c.unknowns.size() + c.fixed.size() + c.parameters.size(), static_cast<std::size_t>(p.original.nv()));
      EXPECT_EQ(c.rows.size() + c.dropped.size(), static_cast<std::size_t>(p.original.ne()));
      // Redundant rows exist (the system declares them), so the proof is for the reduced system
      // and says so.
      EXPECT_GE(static_cast<int>(c.dropped.size()), p.original.redundant);
      EXPECT_EQ(c.method, "krawczyk (reduced, " + std::to_string(c.dropped.size()) + " rows dropped)");
      EXPECT_LE(c.dropped_residual, 1e-9);
      // (within_ranges is not required: unit-vector components at 1, nu at its range's top, and
      // variables with ulp-wide ranges put the solution on the boundary of the ranges.)
      EXPECT_LT(c.contraction, 0.5);
      for (int i = 0; i < p.original.nv(); ++i) {
        const auto& b = c.box[static_cast<std::size_t>(i)];
        EXPECT_LE(width(b), 1e-5 * std::max(1.0, std::abs(p.x[static_cast<std::size_t>(i)])));
        EXPECT_TRUE(b.contains(p.x[static_cast<std::size_t>(i)]) || width(b) < 1e-8) << p.original.variables[static_cast<std::size_t>(i)].name;
      }
    }
  }
}

TEST(Certify, PerturbedPointsAreNotProven) {
  std::mt19937 rng(31);
  for (std::size_t set = 0; set < testing::contact_sets().size(); ++set) {
    const auto p = testing::planted(testing::contact_sets()[set], 4);
    const auto good = certify(p.original, p.x);
    ASSERT_TRUE(good.proven) << good.reason;
    // One coordinate moved by 1e-3: an unknown of the square subsystem, a fixed variable, a
    // parameter (zero-width range) and random ones.
    std::vector<int> coords = {good.unknowns.front(), good.unknowns.back(), good.fixed.front(), good.fixed.back()};
    if (!good.parameters.empty()) coords.push_back(good.parameters.front());
    for (int k = 0; k < 3; ++k) coords.push_back(std::uniform_int_distribution<int>(0, p.original.nv() - 1)(rng));
    for (int i : coords) {
      for (double shift : {1e-3, -1e-3}) {
        std::vector<double> x = p.x;
        x[static_cast<std::size_t>(i)] += shift;
        const auto c = certify(p.original, x);
        EXPECT_FALSE(c.proven) << "set " << set << ": " << p.original.variables[static_cast<std::size_t>(i)].name << " moved by "
                               << shift << " was certified (" << c.method << ")";
        EXPECT_EQ(c.method, "none");
        EXPECT_FALSE(c.reason.empty());
        EXPECT_EQ(c.reason.find("nan"), std::string::npos) << c.reason;
      }
    }
  }
}

// The reason a point is not proven is said in words and never shows a NaN (a probe found
// "(ring.proximal.R.c.x: -nan)" on four fingertips on a degree-12 patch, whose normal equations
// have degree 23: interval evaluation gives no enclosure of them, so the Newton correction was
// the midpoint of (-inf, inf)).
TEST(Certify, UnboundedEnclosuresAndInfiniteJacobiansAreSaidInWords) {
  // t = f(u) with f(u) = u written in degree D, and u = 0.5: square, J = [[1, -1], [0, 1]].
  auto identity_of_degree = [](int degree) {
    System s;
    s.add_variable("u", {0, 1});
    s.add_variable("t", {0, 1});
    Equation b;
    b.kind = Equation::Kind::kBernstein;
    b.tag = "t_of_u";
    b.target = 1;
    b.a = 0;
    b.b = -1;
    b.f.degree_u = degree;
    b.f.degree_v = 0;
    for (int i = 0; i <= degree; ++i) b.f.coefficients.push_back(static_cast<double>(i) / degree);
    s.equations.push_back(b);
    Equation e;
    e.tag = "u_half";
    e.poly = var(0) - Polynomial::constant(0.5);
    s.equations.push_back(e);
    return s;
  };
  {  // Within the interval evaluator's degrees: proven.
    const auto c = certify(identity_of_degree(kMaxRestrictDegree), {0.5, 0.5});
    ASSERT_TRUE(c.proven) << c.reason;
    EXPECT_EQ(c.method, "krawczyk");
  }
  {  // One degree beyond: the residual's enclosure is the whole line; said so, by equation.
    const auto c = certify(identity_of_degree(kMaxRestrictDegree + 1), {0.5, 0.5});
    EXPECT_FALSE(c.proven);
    EXPECT_EQ(c.method, "none");
    EXPECT_NE(c.reason.find("the residual of equation 't_of_u' has no bounded interval enclosure at the point"), std::string::npos)
        << c.reason;
    EXPECT_NE(c.reason.find("degree 16 x 0, beyond the 15"), std::string::npos) << c.reason;
    EXPECT_EQ(c.reason.find("nan"), std::string::npos) << c.reason;
  }
  {  // 1e308 (x^2 - 1) = 0 at x = 1: a true root, but the derivative 2e308 x overflows.
    System s;
    s.add_variable("x", {0, 2});
    Equation e;
    e.tag = "overflowing";
    e.poly = (var(0) * var(0) - Polynomial::constant(1.0)) * 1e308;
    s.equations.push_back(e);
    const auto c = certify(s, {1.0});
    EXPECT_FALSE(c.proven);
    EXPECT_NE(c.reason.find("the Jacobian at the point is not finite (equation 'overflowing'"), std::string::npos) << c.reason;
    EXPECT_EQ(c.reason.find("nan"), std::string::npos) << c.reason;
  }
}

}  // namespace
}  // namespace taskgrasp::solver
