// Internal to the planner library: bounding volumes of the convex parts of collision bodies, the
// cheap exact rejections tried before FCL's GJK. Each volume contains its part, so "the volumes
// are apart" proves "the parts are apart"; the converse is never assumed.
#pragma once

#include <Eigen/Geometry>

#include <vector>

namespace taskgrasp::planner {

/// The points within `radius` of the segment [a, b] (a == b: a ball).
struct BoundingCapsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// A box: its frame (the box is centred on the frame's origin, along its axes) and half extents.
struct BoundingBox {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

/// The smallest distance between the segments [p0, p1] and [q0, q1].
double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                        const Eigen::Vector3d& q1);

/// Are two capsules (each in the frame its pose places in a common frame) apart?
bool capsules_apart(const BoundingCapsule& c1, const Eigen::Isometry3d& t1, const BoundingCapsule& c2, const Eigen::Isometry3d& t2);

/// A capsule containing every point (and so their convex hull): its segment along the points'
/// principal axis, shortened as far as the radius allows. Needs at least one point.
BoundingCapsule capsule_of_points(const std::vector<Eigen::Vector3d>& points);

/// A box containing every point: the smaller (by volume) of the axis-aligned box and the box
/// along the points' principal axes. Needs at least one point.
BoundingBox box_of_points(const std::vector<Eigen::Vector3d>& points);

}  // namespace taskgrasp::planner
