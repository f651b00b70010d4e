// A hand's forward kinematics compiled once for repeated evaluation: the joints in placement
// order (each after its parent link), links and angles by index, couplings as index triples.
//
// forward_kinematics() (kinematics.h) is the by-name form of the same computation, built on
// this; loops that place the hand thousands of times (collision checking in the plan stage)
// keep one KinematicTree and evaluate it on angle vectors, without maps or string lookups.
// Both give bit-identical poses: each link's pose is its parent's times the joint's transform.
#pragma once

#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/grammar/spec.h"

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace taskgrasp::compiler {

class KinematicTree {
 public:
  explicit KinematicTree(const grammar::HandSpec& hand);

  /// The links reachable from the root, root first, then in placement order.
  const std::vector<std::string>& links() const { return links_; }
  /// Every joint angle, in angle_names() order.
  const std::vector<std::string>& angles() const { return angles_; }
  int link_index(std::string_view link) const;    ///< -1 if not a reachable link
  int angle_index(std::string_view angle) const;  ///< -1 if not an angle of the hand

  /// follower = ratio * leader + offset for every coupling, in spec order (angles() order vector).
  void apply_couplings(std::vector<double>& angles) const;
  /// Link poses in the palm (root) frame, in links() order; `angles` in angles() order (rad,
  /// or mm for prismatic joints), couplings already applied.
  void link_poses(const std::vector<double>& angles, std::vector<LinkPose>& out) const;
  /// The same from angles by name (missing ones 0; followers as given, not re-derived).
  void link_poses(const std::map<std::string, double>& angles, std::vector<LinkPose>& out) const;

 private:
  struct Step {  ///< one joint: the child's pose from the parent's
    grammar::JointType type;
    Eigen::Vector3d point_mm, axis_parent, axis_child;
    Eigen::Matrix3d reference;
    int parent, child;  ///< link indices
    int angle0, angle1;  ///< angle indices, -1 if none
  };
  struct Coupling {
    int follower, leader;  ///< leader -1: not an angle of the hand (counts as 0)
    double ratio, offset;
  };
  std::vector<std::string> links_, angles_;
  std::map<std::string, int, std::less<>> link_of_, angle_of_;  ///< name -> index
  std::vector<Step> steps_;
  std::vector<Coupling> couplings_;
};

}  // namespace taskgrasp::compiler
