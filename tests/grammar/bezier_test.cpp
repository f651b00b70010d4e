// grammar/bezier.h against independent formulas: evaluation, derivatives, the exact normal
// patch n = p_u x p_v of degree (2M-1) x (2N-1) (thesis Eq. 3.19) and subdivision.
#include "taskgrasp/grammar/bezier.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using namespace taskgrasp::grammar;

namespace {

// Direct formula, written independently of bezier.cpp: C(n,k) by the multiplicative rule and
// powers by repeated multiplication.
double choose(int n, int k) {
  double c = 1.0;
  for (int i = 0; i < k; ++i) c = c * (n - i) / (i + 1);
  return c;
}
double power(double x, int e) {
  double r = 1.0;
  for (int i = 0; i < e; ++i) r *= x;
  return r;
}
double basis(int i, int n, double t) { return choose(n, i) * power(t, i) * power(1.0 - t, n - i); }

Eigen::Vector3d direct(const BezierPatch& p, double u, double v) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (int i = 0; i <= p.degree_u(); ++i)
    for (int j = 0; j <= p.degree_v(); ++j) s += basis(i, p.degree_u(), u) * basis(j, p.degree_v(), v) * p.control_point(i, j);
  return s;
}

BezierPatch random_patch(std::mt19937& rng, int m, int n) {
  std::uniform_real_distribution<double> coord(-50.0, 50.0);
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < (m + 1) * (n + 1); ++k) pts.emplace_back(coord(rng), coord(rng), coord(rng));
  return BezierPatch(m, n, pts);
}

// Relative closeness, scaled by the patch's size (its values are sums of control points).
void expect_close(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double scale, double rel, const char* what) {
  EXPECT_LE((a - b).norm(), rel * std::max(1.0, scale)) << what << ": " << a.transpose() << " vs " << b.transpose();
}

struct Degrees {
  int m, n;
};
const std::vector<Degrees> kDegrees = {{1, 1}, {1, 2}, {2, 1}, {2, 2}, {3, 2}, {2, 4}, {3, 3}, {5, 4}};

TEST(Bernstein, BinomialAndBasis) {
  EXPECT_EQ(binomial(5, 2), 10.0);
  EXPECT_EQ(binomial(12, 6), 924.0);
  EXPECT_EQ(binomial(4, 0), 1.0);
  EXPECT_EQ(binomial(4, 5), 0.0);
  EXPECT_EQ(binomial(4, -1), 0.0);
  for (int n = 0; n <= 8; ++n) {
    for (double t : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      double sum = 0.0;
      for (int i = 0; i <= n; ++i) {
        EXPECT_NEAR(bernstein(i, n, t), basis(i, n, t), 1e-15);
        sum += bernstein(i, n, t);
      }
      EXPECT_NEAR(sum, 1.0, 1e-14);  // partition of unity
    }
  }
  EXPECT_EQ(bernstein(-1, 3, 0.5), 0.0);
  EXPECT_EQ(bernstein(4, 3, 0.5), 0.0);
}

TEST(BezierPatch, EvaluationMatchesTheDirectFormula) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto [m, n] : kDegrees) {
    const BezierPatch p = random_patch(rng, m, n);
    for (int k = 0; k < 20; ++k) {
      const double u = unit(rng), v = unit(rng);
      expect_close(p.evaluate(u, v), direct(p, u, v), p.max_control_norm(), 1e-12, "evaluate");
    }
    // Corners interpolate the corner control points.
    expect_close(p.evaluate(0, 0), p.control_point(0, 0), 1, 1e-12, "corner 00");
    expect_close(p.evaluate(1, 0), p.control_point(m, 0), 1, 1e-12, "corner 10");
    expect_close(p.evaluate(0, 1), p.control_point(0, n), 1, 1e-12, "corner 01");
    expect_close(p.evaluate(1, 1), p.control_point(m, n), 1, 1e-12, "corner 11");
  }
}

TEST(BezierPatch, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(0.05, 0.95);
  const double h = 1e-6;
  for (const auto [m, n] : kDegrees) {
    const BezierPatch p = random_patch(rng, m, n);
    for (int k = 0; k < 20; ++k) {
      const double u = unit(rng), v = unit(rng);
      const Eigen::Vector3d du = (p.evaluate(u + h, v) - p.evaluate(u - h, v)) / (2 * h);
      const Eigen::Vector3d dv = (p.evaluate(u, v + h) - p.evaluate(u, v - h)) / (2 * h);
      expect_close(p.derivative_u(u, v), du, p.max_control_norm() * m, 1e-6, "p_u");
      expect_close(p.derivative_v(u, v), dv, p.max_control_norm() * n, 1e-6, "p_v");
      expect_close(p.normal(u, v), p.derivative_u(u, v).cross(p.derivative_v(u, v)), 1, 1e-12, "normal");
    }
  }
}

TEST(BezierPatch, DerivativesOfCurvesAndPoints) {
  // A curve (N = 0): p_v vanishes, p_u is the curve's tangent.
  const BezierPatch c(2, 0, {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}});
  EXPECT_TRUE(c.is_curve());
  EXPECT_FALSE(c.is_surface());
  EXPECT_EQ(c.derivative_v(0.3, 0.0), Eigen::Vector3d::Zero());
  expect_close(c.derivative_u(0.5, 0.0), Eigen::Vector3d(2, 0, 0), 1, 1e-14, "curve tangent");
  const BezierPatch pt(0, 0, {{1, 2, 3}});
  EXPECT_TRUE(pt.is_point());
  EXPECT_EQ(pt.evaluate(0.4, 0.9), Eigen::Vector3d(1, 2, 3));
  EXPECT_THROW(c.normal_patch(), std::logic_error);
  EXPECT_THROW(BezierPatch(1, 1, {{0, 0, 0}}), std::invalid_argument);
}

TEST(BezierPatch, NormalPatchEqualsTheCrossProductOfTheDerivatives) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto [m, n] : kDegrees) {
    const BezierPatch p = random_patch(rng, m, n);
    const BezierPatch np = p.normal_patch();
    EXPECT_EQ(np.degree_u(), 2 * m - 1);
    EXPECT_EQ(np.degree_v(), 2 * n - 1);
    EXPECT_EQ(np.control_points().size(), static_cast<std::size_t>(2 * m * 2 * n));
    double scale = 0.0;  // |n| is bounded by the normal patch's control points
    for (const auto& c : np.control_points()) scale = std::max(scale, c.norm());
    for (int k = 0; k < 50; ++k) {
      const double u = unit(rng), v = unit(rng);
      const Eigen::Vector3d want = p.derivative_u(u, v).cross(p.derivative_v(u, v));
      EXPECT_LE((np.evaluate(u, v) - want).norm(), 1e-9 * scale) << m << "x" << n << " at " << u << ", " << v;
    }
  }
}

TEST(BezierPatch, NormalOfAFlatPatchIsConstant) {
  // A bilinear square in z = 0 with edges of 10 and 20: p_u x p_v = (0, 0, 200) everywhere.
  const BezierPatch sq(1, 1, {{0, 0, 0}, {0, 20, 0}, {10, 0, 0}, {10, 20, 0}});
  const BezierPatch np = sq.normal_patch();
  for (const auto& c : np.control_points()) EXPECT_EQ(c, Eigen::Vector3d(0, 0, 200));
  EXPECT_EQ(sq.min_normal_norm_on_grid(8), 200.0);
}

TEST(BezierPatch, RestrictedAgreesWithEvaluationOnTheSubRectangle) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto [m, n] : kDegrees) {
    const BezierPatch p = random_patch(rng, m, n);
    for (int r = 0; r < 5; ++r) {
      double u0 = unit(rng), u1 = unit(rng), v0 = unit(rng), v1 = unit(rng);
      if (u0 > u1) std::swap(u0, u1);
      if (v0 > v1) std::swap(v0, v1);
      if (r == 0) u0 = 0.0, u1 = 1.0, v0 = 0.0, v1 = 1.0;  // the identity
      if (r == 1) u0 = 0.0, v1 = 1.0;                      // touching the borders
      const BezierPatch q = p.restricted(u0, u1, v0, v1);
      EXPECT_EQ(q.degree_u(), m);
      EXPECT_EQ(q.degree_v(), n);
      for (int k = 0; k < 20; ++k) {
        const double s = unit(rng), t = unit(rng);
        expect_close(q.evaluate(s, t), p.evaluate(u0 + s * (u1 - u0), v0 + t * (v1 - v0)), p.max_control_norm(), 1e-11,
                     "restricted");
      }
    }
  }
}

TEST(BezierPatch, ARegionOfAPatchKeepsWhatIsExact) {
  // A region of a patch is a `diff` reviewers read: the restriction makes no noise of its own.
  // The whole patch is itself, bit for bit; a coordinate the patch holds constant stays that
  // constant; and a linear edge over [0.25, 0.75] ends at its exact points (a split at 0.75
  // then at 1/3 gave -7.500000000000002 and 15.000000000000002).
  const BezierPatch face(1, 2, {{20, -15, -15}, {20, 0, 0}, {20, 15, 15.1}, {20.3, -15, -15}, {20.3, 0, 0.7}, {20.3, 15, 15}});
  EXPECT_EQ(face.restricted(0, 1, 0, 1).control_points(), face.control_points());
  const BezierPatch half = face.restricted(0.25, 0.75, 0.25, 0.75);
  for (const auto& c : half.control_points()) EXPECT_TRUE(c.x() == 20.075 || c.x() == 20.225) << c.transpose();
  const BezierPatch edge(1, 1, {{-15, -15, 1.3}, {-15, 15, 1.3}, {15, -15, 1.3}, {15, 15, 1.3}});
  const BezierPatch mid = edge.restricted(0.25, 0.75, 0, 1);
  EXPECT_EQ(mid.control_points()[0], Eigen::Vector3d(-7.5, -15, 1.3));
  EXPECT_EQ(mid.control_points()[3], Eigen::Vector3d(7.5, 15, 1.3));
}

TEST(BernsteinPoly, ComponentsAndRestriction) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const BezierPatch p = random_patch(rng, 3, 2);
  for (int axis = 0; axis < 3; ++axis) {
    const BernsteinPoly f = p.component(axis);
    EXPECT_EQ(f.degree_u, 3);
    EXPECT_EQ(f.degree_v, 2);
    const BernsteinPoly g = f.restricted(0.2, 0.7, 0.1, 0.4);
    for (int k = 0; k < 20; ++k) {
      const double u = unit(rng), v = unit(rng);
      EXPECT_NEAR(f.evaluate(u, v), p.evaluate(u, v)[axis], 1e-11);
      EXPECT_NEAR(g.evaluate(u, v), f.evaluate(0.2 + 0.5 * u, 0.1 + 0.3 * v), 1e-11);
    }
  }
}

TEST(BezierPatch, TransformedAndBounds) {
  std::mt19937 rng(6);
  const BezierPatch p = random_patch(rng, 2, 3);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(5, -4, 3);
  const BezierPatch q = p.transformed(r, t);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto box = p.control_bounds();
  for (int k = 0; k < 20; ++k) {
    const double u = unit(rng), v = unit(rng);
    expect_close(q.evaluate(u, v), r * p.evaluate(u, v) + t, p.max_control_norm(), 1e-12, "transformed");
    // Convex hull: the patch lies in the control points' box, within |p| <= max control norm.
    const Eigen::Vector3d x = p.evaluate(u, v);
    EXPECT_TRUE((x.array() >= box[0].array() - 1e-12).all() && (x.array() <= box[1].array() + 1e-12).all());
    EXPECT_LE(x.norm(), p.max_control_norm() + 1e-12);
  }
}

}  // namespace
