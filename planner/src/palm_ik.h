// Internal to the planner library: the palm's pose in the world for the normalised arm angles
// of a hand-arm configuration, and back, the IK solution within the joint limits nearest a
// given arm. What the Algorithm 7.4 planner's SPHERE sampling (approach_sampling.h), its lift
// nodes (lift.h) and its search loop share to move the palm: in one place so that they use
// one solver, one arm base and one choice among the IK branches.
#pragma once

#include "taskgrasp/planner/arm_ik.h"
#include "taskgrasp/planner/hand_arm_space.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>

namespace taskgrasp::planner {

class PalmIk {
 public:
  /// world_base: the arm's base in the world (ApproachProblem::world_base); must outlive this.
  PalmIk(const HandArmSpace& space, const Eigen::Isometry3d& world_base);

  /// The palm's pose in the world for the arm angles of `arm` (normalised; its head).
  Eigen::Isometry3d palm_world(const Eigen::VectorXd& arm) const;
  /// The IK solution for the palm pose T_world_palm within the joint limits (normalised arm
  /// angles) nearest `arm` (its head); none if no solution is within them.
  std::optional<Eigen::VectorXd> nearest_ik(const Eigen::Isometry3d& T_world_palm, const Eigen::VectorXd& arm) const;
  /// `from` with its arm moved so that the palm is at T_world_palm: the IK solution nearest
  /// `from`'s arm; none if no solution is within the joint limits.
  std::optional<Eigen::VectorXd> with_palm_at(const Eigen::Isometry3d& T_world_palm, const Eigen::VectorXd& from) const;

 private:
  const HandArmSpace& space_;
  const Eigen::Isometry3d& world_base_;
  ArmIk ik_;
};

}  // namespace taskgrasp::planner
