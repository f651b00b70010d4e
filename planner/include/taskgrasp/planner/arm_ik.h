// Closed-form inverse kinematics of a 6R arm with a spherical wrist (the TX90 of thesis ch.7:
// INVKIN of Algorithm 7.1 relies on "a closed-form solution, which is complete and very fast").
//
// Supported class, checked from the arm's zero configuration (any URDF frames): axis 1 is
// perpendicular to axis 2, axes 2 and 3 are parallel, and axes 4, 5, 6 meet in one point, the
// wrist centre W. Shoulder and lateral offsets are allowed (the TX90 has both, 50 mm each).
// With all axes written in the base frame at q = 0 (product of exponentials), the wrist centre
// depends on q1..q3 only:
//  - q1 (shoulder branch): W's coordinate b along axis 2 is constant, so in the plane
//    perpendicular to axis 1 the reach r of W solves r^2 + b^2 = |W_horizontal|^2, r = +-sqrt.
//  - q3 (elbow branch), q2: the planar 2R problem about the parallel axes 2 and 3, q3 = +-acos.
//  - q5 (wrist branch), q4, q6: Rot(w4,q4) Rot(w5,q5) Rot(w6,q6) = N, generalised Euler angles
//    about the zero-configuration axes (Paden-Kahan subproblems); q5 = a +- acos(..).
// That gives up to 8 solutions. At a singularity two branches coincide and both are returned;
// at a wrist singularity (axes 4 and 6 aligned) q4 is set to 0 and q6 takes the whole rotation.
#pragma once

#include "taskgrasp/planner/arm_model.h"

#include <Eigen/Geometry>

#include <vector>

namespace taskgrasp::planner {

/// Which of the 8 closed-form branches a solution is on. `shoulder`: the reach r of the wrist
/// centre from axis 1 is negative (the arm reaches over its back); `elbow`: the second root
/// of the planar 2R problem; `wrist`: the second root for q5.
struct IkBranch {
  bool shoulder = false;
  bool elbow = false;
  bool wrist = false;
  int index() const { return (shoulder ? 4 : 0) + (elbow ? 2 : 0) + (wrist ? 1 : 0); }  ///< 0..7
  friend bool operator==(const IkBranch&, const IkBranch&) = default;
};

struct IkSolution {
  ArmAngles q_rad{};
  IkBranch branch;
};

struct IkOptions {
  /// Drop branches that no turn (q + 2 pi k) of every joint brings within its limits.
  bool respect_limits = true;
  /// Also return every other turn within limits of joints whose range exceeds a full turn (the
  /// TX90's joints 4 and 6 span 540 deg); otherwise each joint takes its turn closest to 0.
  bool all_turns = false;
};

class ArmIk {
 public:
  /// Reads the structure off the model; throws grammar::SpecError (at the model's joints) if the
  /// arm is not of the supported class. Keeps a copy of what it needs, not the model.
  explicit ArmIk(const ArmModel& arm);

  /// All solutions placing the flange at T_base_flange (mm), branch order 0..7 (then turns).
  /// Empty if the pose is out of reach or (with respect_limits) every branch is out of limits.
  std::vector<IkSolution> solve(const Eigen::Isometry3d& T_base_flange, const IkOptions& options = {}) const;
  /// The same for the palm frame (T_base_palm = T_base_flange * hand_mount).
  std::vector<IkSolution> solve_palm(const Eigen::Isometry3d& T_base_palm, const IkOptions& options = {}) const;

  /// The wrist centre in the base frame at q = 0 and in the flange frame (mm).
  const Eigen::Vector3d& wrist_centre_zero() const { return w0_; }
  const Eigen::Vector3d& wrist_centre_in_flange() const { return w_flange_; }

 private:
  std::array<Eigen::Vector3d, kArmJoints> axis_;  ///< w_i, base frame, q = 0
  Eigen::Vector3d p1_, p2_, p3_;                  ///< points on axes 1..3, base frame, q = 0
  Eigen::Vector3d w0_, w_flange_;
  Eigen::Matrix3d flange_rotation_zero_;  ///< R_base_flange at q = 0
  Eigen::Isometry3d hand_mount_inverse_;
  std::array<grammar::Range, kArmJoints> limits_;
  std::array<bool, kArmJoints> limited_{};
};

}  // namespace taskgrasp::planner
