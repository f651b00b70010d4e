// The geometry a grasp's quality indices are computed from (thesis §4.3.2: the Q(x) of
// Algorithm 4.2), and the wrench space they are computed in.
//
// A GraspGeometry holds what the indices need and nothing of the task: the contact points and
// the directions the fingers push in, in the palm frame, the hand Jacobian of the contact
// points, and whether the grasp is planar. The runtime builds it from a task and a grasp
// (runtime/grasp_quality.h); the indices (quality_index.h) read nothing else.
//
// Contacts are hard fingers (point contacts with friction, thesis §2.1): a contact transmits a
// force, no torque, and holds its point on the object. Wrenches and object twists are written
// in the WrenchFrame: about the contacts' centroid, torques divided by rho (and angular
// velocities multiplied by it), rho the largest distance from the centroid to a contact, so
// that every index is the same in any object frame, in any length unit and for any object
// size.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace taskgrasp::quality {

struct GraspGeometry {
  std::vector<Eigen::Vector3d> points_mm;  ///< contact points, palm frame
  /// Unit, into the object: each contact's normal force direction. Empty when a contact has no
  /// normal: the indices that need them (the wrench hulls) then cannot be evaluated.
  std::vector<Eigen::Vector3d> pushes;
  /// Unit, orthogonal to its push: where the first edge of each contact's linearised friction
  /// cone leans. The runtime takes a direction of the object's patch there, so the cone turns
  /// with the object, not with the frame it is written in. Empty: the palm axis least aligned
  /// with the push, crossed with it (frame-dependent). Unused in a planar grasp.
  std::vector<Eigen::Vector3d> tangents;
  /// 3n x m: the velocity of each contact point (mm/s, palm frame, rows 3c..3c+2) per unit
  /// velocity of each independent joint angle (rad/s; mm/s for a prismatic joint).
  Eigen::MatrixXd jacobian_mm;
  /// Set for a planar grasp: the unit normal of the plane every push and every contact point
  /// velocity lies in. Its wrenches are then (f1, f2, torque about the normal / rho): 3, not 6.
  std::optional<Eigen::Vector3d> plane_normal;

  int contacts() const { return static_cast<int>(points_mm.size()); }
  /// Throws std::invalid_argument unless pushes (and tangents, if any) and points pair up,
  /// pushes and tangents are unit and each tangent is orthogonal to its push, the
  /// Jacobian has 3 rows per contact and the plane normal (if any) is unit and orthogonal to
  /// every push.
  void check() const;
};

/// The frame of a grasp's wrenches and twists (see above). For a planar grasp, `basis`'s first
/// two columns span the plane and its third is the plane normal, and rho is measured in the
/// plane; otherwise the basis is the identity.
struct WrenchFrame {
  Eigen::Vector3d reference_mm = Eigen::Vector3d::Zero();  ///< the contacts' centroid
  double rho_mm = 1.0;                                     ///< largest distance from it to a contact (1 for a single point)
  Eigen::Matrix3d basis = Eigen::Matrix3d::Identity();
  int dims = 6;  ///< wrench (and twist) dimensions: 6, or 3 for a planar grasp
  int force_dims() const { return dims == 6 ? 3 : 2; }  ///< force components per contact
};

WrenchFrame wrench_frame(const GraspGeometry& g);

/// The grasp matrix G (dims x force_dims*n): contact forces, in each contact's frame axes
/// (basis), to the object wrench (force; torque about the reference / rho).
Eigen::MatrixXd grasp_matrix(const GraspGeometry& g, const WrenchFrame& f);

/// The contact point velocities in the frame's axes (force_dims*n x m): the rows of the
/// Jacobian the frame keeps.
Eigen::MatrixXd contact_jacobian(const GraspGeometry& g, const WrenchFrame& f);

/// The primitive wrenches of the linearised friction cones (dims x n*edges): each contact's
/// cone of half-angle atan(mu) about its push, spanned by `generators` edges evenly spaced
/// about it (in a plane: its two edges, whatever `generators` says), each a force of unit
/// normal component, push + mu * tangent (Ferrari and Canny's L1 model: contact forces whose
/// normal components sum to at most 1). A wider cone only adds wrenches: every index of the
/// hull grows with mu. A force part is at most sqrt(1 + mu^2) long, and so is a torque part.
Eigen::MatrixXd primitive_wrenches(const GraspGeometry& g, const WrenchFrame& f, double mu, int generators);

/// The number of edges primitive_wrenches() gives each contact.
int cone_edges(const WrenchFrame& f, int generators);

}  // namespace taskgrasp::quality
