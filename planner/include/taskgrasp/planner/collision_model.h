// The hand-arm system among the scene's obstacles, for SELFCOLLISION(x) and COLLISION(x) of
// thesis Algorithms 7.1-7.2, and a distance query for clearance.
//
// Bodies: one per arm link with geometry (the URDF's <collision>), one per hand link with
// geometry (HandSpec::collision), each scene obstacle, and the object (its ObjectSpec::collision,
// at SceneSpec::object_pose), in millimetres. World frame: the scene's; the arm base is at
// SceneSpec::arm_base, the palm at the flange times ArmSpec::hand_mount.
// Every body is a triangle mesh (collision_geometry.h) in an FCL OBBRSS hierarchy, for
// distances; and, when its geometry is a union of convex solids (primitives, closed convex
// mesh components: every shipped body), also those solids as FCL shapes. A pair of such bodies
// is tested solid against solid (GJK); any other pair, mesh against mesh.
//
// Which pairs are checked:
//  - self: robot bodies (arm and hand links) at least two moving joints apart along the
//    kinematic tree (the palm is rigid with the flange). Adjacent links touch at their joint by
//    construction, so their pair would always collide and carries no information.
//  - environment: every robot body that moves (not rigid with the arm base) against every
//    obstacle, and against the object unless CollisionOptions::object_is_obstacle is false. The
//    arm base stands on the floor or a pedestal: static against static is not checked.
// Convex solids overlap when one is wholly inside the other. Meshes are surfaces: FCL reports
// crossing triangles; for a mesh pair, a body wholly inside another is caught by an extra
// point-in-solid test when the outer one's geometry is a box, cylinder, capsule or sphere, and
// not when it is a non-convex mesh or patches.
#pragma once

#include "taskgrasp/planner/arm_model.h"
#include "taskgrasp/planner/collision_geometry.h"
#include "taskgrasp/planner/configuration.h"

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace taskgrasp::planner {

struct CollisionOptions {
  bool object_is_obstacle = true;  ///< false near a grasp, where the fingers touch the object
  TessellationOptions tessellation;
};

/// Two bodies by name: "arm:<link>", "hand:<link>", "obstacle:<index>", "object".
struct BodyPair {
  std::string first;
  std::string second;
  friend bool operator==(const BodyPair&, const BodyPair&) = default;
};

struct DistanceResult {
  double distance_mm = 0.0;  ///< 0 when in collision (no penetration depth)
  BodyPair pair;             ///< the closest (or a colliding) pair
  Eigen::Vector3d point_first_mm = Eigen::Vector3d::Zero();   ///< world frame, nearest points
  Eigen::Vector3d point_second_mm = Eigen::Vector3d::Zero();
};

/// A configuration in the model's own order, for loops that check thousands of them: the arm's
/// angles and every hand angle in CollisionModel::hand_angle_names() order (rad; followers are
/// recomputed from their leaders, whatever they hold). No names, no maps.
struct JointVector {
  ArmAngles arm_rad{};
  std::vector<double> hand_rad;
};

class CollisionModel {
 public:
  /// `object` may be null (no object body). Throws grammar::SpecError for unreadable meshes and
  /// geometry on unknown links.
  CollisionModel(const ArmModel& arm, const grammar::HandSpec& hand, const grammar::SceneSpec& scene,
                 const grammar::ObjectSpec* object, const CollisionOptions& options = {});
  /// The hand alone with the object, in the palm frame (the world frame is the palm's; the
  /// object at `object_in_palm`, mm): for a grasp, whose hand pose is given relative to the
  /// object. A Configuration's arm angles are ignored. Throws as above.
  CollisionModel(const grammar::HandSpec& hand, const grammar::ObjectSpec& object, const Eigen::Isometry3d& object_in_palm,
                 const CollisionOptions& options = {});
  ~CollisionModel();
  CollisionModel(const CollisionModel&);
  CollisionModel& operator=(const CollisionModel&);
  CollisionModel(CollisionModel&&) noexcept;
  CollisionModel& operator=(CollisionModel&&) noexcept;

  /// Moves the object body to `world_object` (mm): a grasp check tries many object poses in
  /// the palm frame on one model, without building its hierarchies again.
  void set_object_pose(const Eigen::Isometry3d& world_object);
  /// Self or environment collision.
  bool in_collision(const Configuration& x) const;
  bool in_collision(const JointVector& x) const;
  /// The hand angles of a JointVector, in order (the hand's kinematic tree's angles).
  const std::vector<std::string>& hand_angle_names() const;
  /// x in the model's order (missing hand angles 0).
  JointVector joint_vector(const Configuration& x) const;
  /// SELFCOLLISION(x): the self pairs only.
  bool self_collision(const Configuration& x) const;
  /// SELFCOLLISION(x_a) of Algorithm 7.1: the arm-arm self pairs only (no hand needed).
  bool arm_self_collision(const ArmAngles& q_rad) const;
  /// The bodies the arm angles alone place (the arm links and the palm, the hand's root link):
  /// their self pairs and their obstacle/object pairs. No hand configuration can make such an
  /// arm configuration free.
  bool arm_collision(const ArmAngles& q_rad) const;
  /// The other pairs: those with a body the hand angles move (a finger link). in_collision(x)
  /// is arm_collision(x.arm_rad) || finger_collision(x); SAMPLEHAND, whose arm is already
  /// known free, needs only this part for each hand posture it tries.
  bool finger_collision(const Configuration& x) const;
  bool finger_collision(const JointVector& x) const;
  /// COLLISION(x): the environment pairs only.
  bool environment_collision(const Configuration& x) const;
  /// Every checked pair in collision, self pairs first, in pair order.
  std::vector<BodyPair> colliding_pairs(const Configuration& x) const;
  /// Smallest distance over every checked pair (0 and a colliding pair when in collision).
  /// Note that some self pairs are always close (consecutive-but-one phalanges of a finger are
  /// about 10 mm apart when straight), so for clearance from the scene use the next one.
  DistanceResult distance(const Configuration& x) const;
  /// The same over the environment pairs only (clearance of the hand-arm from the scene).
  DistanceResult environment_distance(const Configuration& x) const;
  /// The same over the self pairs only.
  DistanceResult self_distance(const Configuration& x) const;

  const std::vector<std::string>& bodies() const;
  const std::vector<BodyPair>& self_pairs() const;
  const std::vector<BodyPair>& environment_pairs() const;
  /// Each body's frame in the world frame, in bodies() order.
  std::vector<Eigen::Isometry3d> body_poses(const Configuration& x) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace taskgrasp::planner
