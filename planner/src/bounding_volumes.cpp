#include "bounding_volumes.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace taskgrasp::planner {

namespace {

/// Added to the capsules' radii, so that rounding cannot leave a point outside (lengths are in mm).
constexpr double kMargin_mm = 1e-6;

/// The points' mean and principal axes (columns, a right-handed frame; the last has the
/// largest spread).
struct Principal {
  Eigen::Vector3d mean;
  Eigen::Matrix3d axes;
};
Principal principal_axes(const std::vector<Eigen::Vector3d>& points) {
  Principal p{Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
  for (const auto& v : points) p.mean += v;
  p.mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& v : points) cov += (v - p.mean) * (v - p.mean).transpose();
  p.axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors();
  if (p.axes.determinant() < 0) p.axes.col(0) = -p.axes.col(0);
  return p;
}

}  // namespace

double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                        const Eigen::Vector3d& q1) {
  // Closest points p0 + s d1, q0 + t d2 (Ericson, Real-Time Collision Detection, sec. 5.1.9).
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-18;
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) return r.norm();
  if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

bool capsules_apart(const BoundingCapsule& c1, const Eigen::Isometry3d& t1, const BoundingCapsule& c2, const Eigen::Isometry3d& t2) {
  return segment_distance(t1 * c1.a, t1 * c1.b, t2 * c2.a, t2 * c2.b) > c1.radius + c2.radius;
}

BoundingCapsule capsule_of_points(const std::vector<Eigen::Vector3d>& points) {
  const Principal principal = principal_axes(points);
  const Eigen::Vector3d& centre = principal.mean;
  const Eigen::Vector3d w = principal.axes.col(2);
  // Each point as (position along w, distance from the line through the origin along w).
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, radius = 0.0;
  std::vector<std::pair<double, double>> cyl;
  cyl.reserve(points.size());
  for (const auto& v : points) {
    const Eigen::Vector3d d = v - centre;
    const double along = d.dot(w);
    const double across = (d - along * w).norm();
    cyl.emplace_back(along, across);
    radius = std::max(radius, across);
    lo = std::min(lo, along);
    hi = std::max(hi, along);
  }
  // Shorten the segment: point (along, across) is within `radius` of the end at t0 when
  // (t0 - along)^2 + across^2 <= radius^2.
  double t0 = hi, t1 = lo;
  for (const auto& [along, across] : cyl) {
    const double slack = std::sqrt(std::max(0.0, radius * radius - across * across));
    t0 = std::min(t0, along + slack);
    t1 = std::max(t1, along - slack);
  }
  BoundingCapsule c;
  if (t0 > t1) {  // round: a ball about the middle
    const double mid = 0.5 * (lo + hi);
    c.a = c.b = centre + mid * w;
    for (const auto& v : points) c.radius = std::max(c.radius, (v - c.a).norm());
    c.radius += kMargin_mm;
    return c;
  }
  c.a = centre + t0 * w;
  c.b = centre + t1 * w;
  c.radius = radius + kMargin_mm;
  return c;
}

BoundingBox box_of_points(const std::vector<Eigen::Vector3d>& points) {
  const auto box_along = [&](const Eigen::Matrix3d& axes) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const auto& v : points) {
      const Eigen::Vector3d q = axes.transpose() * v;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    BoundingBox b;
    b.pose.linear() = axes;
    b.pose.translation() = axes * (0.5 * (lo + hi));
    b.half = 0.5 * (hi - lo);
    return b;
  };
  const BoundingBox aligned = box_along(Eigen::Matrix3d::Identity());
  const BoundingBox principal = box_along(principal_axes(points).axes);
  return principal.half.prod() < aligned.half.prod() ? principal : aligned;
}

}  // namespace taskgrasp::planner
