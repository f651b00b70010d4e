// The convex hull of a set of wrenches (qhull), as the force-closure and grasp-volume indices
// read it: whether the wrenches span the space, whether the origin is strictly inside their
// hull, how far it is from the hull's nearest facet, and the hull's volume.
//
// A grasp has force closure exactly when the origin is interior to the hull of its primitive
// wrenches (thesis §2.1): any wrench on the object is then resisted by some contact forces.
// The distance from the origin to the nearest facet is Ferrari and Canny's epsilon: the largest
// wrench, in every direction, that forces of total magnitude 1 resist.
#pragma once

#include <Eigen/Core>

#include <string>

namespace taskgrasp::quality {

struct WrenchHull {
  int dims = 0;   ///< of the wrench space
  int rank = 0;   ///< of the hull (affine): it has no interior unless rank == dims
  bool origin_inside = false;  ///< strictly: farther than the tolerance from every facet
  double epsilon = 0.0;        ///< origin to nearest facet when origin_inside, else 0
  double volume = 0.0;         ///< 0 unless rank == dims
  int facets = 0;
};

/// The hull of the columns of `wrenches` (dims x N). Its rank is that of the wrenches about
/// their mean, by singular values against the largest entry (1e-9); a hull of full rank is
/// computed by qhull ("Qt": triangulated facets), and one qhull finds flat has rank dims - 1.
/// Throws std::runtime_error with qhull's message if qhull fails otherwise.
WrenchHull wrench_hull(const Eigen::MatrixXd& wrenches);

}  // namespace taskgrasp::quality
