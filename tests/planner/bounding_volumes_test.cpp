// The bounding volumes tried before GJK (planner/src/bounding_volumes.h): the segment distance
// against brute force, and every volume containing its points (a volume that missed a point
// would let a collision through).
#include "bounding_volumes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace taskgrasp::planner {
namespace {

double brute_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0, const Eigen::Vector3d& q1,
                      int steps) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; j <= steps; ++j) {
      const double s = static_cast<double>(i) / steps, t = static_cast<double>(j) / steps;
      best = std::min(best, ((p0 + s * (p1 - p0)) - (q0 + t * (q1 - q0))).norm());
    }
  return best;
}

TEST(BoundingVolumes, SegmentDistanceMatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  const auto point = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  constexpr int kSteps = 400;
  for (int k = 0; k < 60; ++k) {
    Eigen::Vector3d p0 = point(), p1 = point(), q0 = point(), q1 = point();
    if (k % 6 == 1) p1 = p0;                                      // a point and a segment
    if (k % 6 == 2) q1 = q0 + 0.5 * (p1 - p0);                    // parallel
    if (k % 6 == 3) q0 = p0 + 0.3 * (p1 - p0), q1 = p0 + 2.0 * (p1 - p0);  // collinear, overlapping
    if (k % 6 == 4) q1 = q0, p1 = p0;                             // two points
    const double exact = segment_distance(p0, p1, q0, q1);
    const double brute = brute_distance(p0, p1, q0, q1, kSteps);
    // Brute force is an upper bound, within half a step of either segment of the truth.
    const double resolution = 0.5 * ((p1 - p0).norm() + (q1 - q0).norm()) / kSteps;
    EXPECT_LE(exact, brute + 1e-9) << "case " << k;
    EXPECT_GE(exact, brute - resolution - 1e-9) << "case " << k;
    EXPECT_NEAR(exact, segment_distance(q1, q0, p1, p0), 1e-9) << "case " << k;  // symmetric
  }
}

TEST(BoundingVolumes, CapsulesApartOnlyWhenTheyAre) {
  const BoundingCapsule c{Eigen::Vector3d(0, 0, -50), Eigen::Vector3d(0, 0, 50), 10.0};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(20.5, 0, 0);
  EXPECT_TRUE(capsules_apart(c, Eigen::Isometry3d::Identity(), c, t));
  t.translation() = Eigen::Vector3d(19.5, 0, 0);
  EXPECT_FALSE(capsules_apart(c, Eigen::Isometry3d::Identity(), c, t));
  // End to end, along the axis: the caps reach 10 past each end.
  t.translation() = Eigen::Vector3d(0, 0, 119.5);
  EXPECT_FALSE(capsules_apart(c, Eigen::Isometry3d::Identity(), c, t));
  t.translation() = Eigen::Vector3d(0, 0, 120.5);
  EXPECT_TRUE(capsules_apart(c, Eigen::Isometry3d::Identity(), c, t));
}

std::vector<Eigen::Vector3d> capsule_surface(double radius, double length, const Eigen::Isometry3d& pose, int n) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const double phi = 2.0 * M_PI * i / n;
    for (int j = 0; j <= n; ++j) {
      const double theta = M_PI * j / n;  // 0..pi over the two caps and the side
      const double z = (j <= n / 2 ? 0.5 * length : -0.5 * length) + radius * std::cos(theta);
      const double r = radius * std::sin(theta);
      out.push_back(pose * Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z));
    }
  }
  return out;
}

TEST(BoundingVolumes, CapsuleAndBoxContainTheirPoints) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 40; ++k) {
    std::vector<Eigen::Vector3d> points;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    pose.translation() = 300.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    if (k % 2 == 0) {
      points = capsule_surface(20.0 + 10.0 * u(rng), 100.0 + 80.0 * u(rng), pose, 24);
    } else {
      const Eigen::Vector3d scale(100.0 * std::abs(u(rng)) + 1.0, 50.0 * std::abs(u(rng)) + 1.0, 10.0 * std::abs(u(rng)) + 1.0);
      for (int i = 0; i < 60; ++i) points.push_back(pose * Eigen::Vector3d(scale.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)))));
    }
    const BoundingCapsule c = capsule_of_points(points);
    const BoundingBox b = box_of_points(points);
    for (const auto& p : points) {
      EXPECT_LE(segment_distance(p, p, c.a, c.b), c.radius) << "case " << k;
      const Eigen::Vector3d local = b.pose.inverse() * p;
      EXPECT_TRUE((local.cwiseAbs() - b.half).maxCoeff() <= 1e-9) << "case " << k;
    }
  }
}

TEST(BoundingVolumes, CapsuleOfACapsulesPointsIsThatCapsule) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(10, -20, 30);
  const BoundingCapsule c = capsule_of_points(capsule_surface(30.0, 120.0, pose, 48));
  EXPECT_NEAR(c.radius, 30.0, 1e-3);
  EXPECT_NEAR((c.b - c.a).norm(), 120.0, 1e-3);
  EXPECT_NEAR(segment_distance(pose * Eigen::Vector3d(0, 0, -60), pose * Eigen::Vector3d(0, 0, 60), c.a, c.a), 0.0, 1e-3);
}

}  // namespace
}  // namespace taskgrasp::planner
