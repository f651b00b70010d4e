// A serial 6R arm as the planner needs it: the chain of six revolute joints from the arm spec's
// base_link to its flange_link, forward kinematics, joint limits, the palm mount and the links'
// collision geometry (thesis ch.7: the SA hand on a Staubli TX90).
//
// The URDF is read with compiler::import_urdf_hand (urdfdom), so arms and URDF hands share one
// reader and the joint convention of docs/spec-language.md: a URDF joint with origin (p, R_o) and
// axis a moves its child by T_child = T_parent [R_o | p] Rot(a, q). Lengths are millimetres,
// angles radians, poses map child-frame coordinates to parent-frame ones (T_base_flange: the
// flange frame in the base frame).
//
// Every link of the imported subtree below base_link must ride on the chain: it is either on it
// or hangs off it through fixed joints. A link's "segment" is the number of chain joints between
// it and the base (0: fixed to the base, 6: moves with the flange).
#pragma once

#include "taskgrasp/grammar/spec.h"

#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace taskgrasp::planner {

inline constexpr int kArmJoints = grammar::kArmJoints;
/// Arm joint angles, rad, in chain order (base to flange).
using ArmAngles = std::array<double, kArmJoints>;

/// One revolute joint of the chain.
struct ArmJoint {
  std::string name;
  grammar::Range limits;  ///< rad
  bool limited = true;    ///< false for URDF `continuous` joints (limits are then [-pi, pi])
  /// From the previous segment's frame (the base frame for the first joint) to the joint frame
  /// at q = 0: every fixed joint in between, then this joint's origin.
  Eigen::Isometry3d before = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the joint (= child link) frame
};

/// One link of the arm, placed on its segment.
struct ArmLink {
  std::string name;
  int segment = 0;  ///< 0..6
  /// The link frame in its segment's frame (the child frame of joint `segment`, or the base).
  Eigen::Isometry3d in_segment = Eigen::Isometry3d::Identity();
};

class ArmModel {
 public:
  /// Imports arm.urdf_path; throws grammar::SpecError (at arm.where) if the chain from base_link
  /// to flange_link is not six revolute joints plus fixed ones, or a link hangs off it by a
  /// moving joint.
  static ArmModel from_spec(const grammar::ArmSpec& arm);

  const std::string& name() const { return name_; }
  const grammar::SourceLocation& where() const { return where_; }  ///< the arm document
  const std::array<ArmJoint, kArmJoints>& joints() const { return joints_; }
  const std::vector<ArmLink>& links() const { return links_; }
  const ArmLink* link(const std::string& name) const;
  /// Collision geometry of the links, each in its link's frame (GeometrySpec::link names it).
  const std::vector<grammar::GeometrySpec>& collision() const { return collision_; }
  /// The flange frame in the frame of segment 6.
  const Eigen::Isometry3d& flange_in_segment() const { return flange_in_segment_; }
  /// The palm frame in the flange frame (ArmSpec::hand_mount).
  const Eigen::Isometry3d& hand_mount() const { return hand_mount_; }

  /// Frames of segments 0..6 in the base frame (segment 0 is the identity).
  using SegmentPoses = std::array<Eigen::Isometry3d, kArmJoints + 1>;
  SegmentPoses segment_poses(const ArmAngles& q_rad) const;
  /// Every link's frame in the base frame, in links() order.
  std::vector<Eigen::Isometry3d> link_poses(const ArmAngles& q_rad) const;
  Eigen::Isometry3d flange_pose(const ArmAngles& q_rad) const;  ///< T_base_flange
  Eigen::Isometry3d palm_pose(const ArmAngles& q_rad) const;    ///< T_base_flange * hand_mount
  /// The same from segment poses already computed (one forward kinematics for several frames).
  std::vector<Eigen::Isometry3d> link_poses(const SegmentPoses& segments) const;
  /// Link i's pose (links()[i]), as link_poses(segments)[i].
  Eigen::Isometry3d link_pose(const SegmentPoses& segments, std::size_t i) const {
    return segments[static_cast<std::size_t>(links_[i].segment)] * links_[i].in_segment;
  }
  Eigen::Isometry3d flange_pose(const SegmentPoses& segments) const;
  Eigen::Isometry3d palm_pose(const SegmentPoses& segments) const;

  /// True if every angle is within its limits, widened by `tolerance_rad`.
  bool within_limits(const ArmAngles& q_rad, double tolerance_rad = 0.0) const;

 private:
  std::string name_;
  grammar::SourceLocation where_;
  std::array<ArmJoint, kArmJoints> joints_;
  std::vector<ArmLink> links_;
  std::vector<grammar::GeometrySpec> collision_;
  Eigen::Isometry3d flange_in_segment_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d hand_mount_ = Eigen::Isometry3d::Identity();
};

/// A rigid transform from a spec pose.
Eigen::Isometry3d to_isometry(const grammar::Pose& pose);

}  // namespace taskgrasp::planner
