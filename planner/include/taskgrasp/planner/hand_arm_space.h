// The hand-arm configuration space X = X_a x X_h of thesis ch.7 as the planners see it: the six
// arm joints then the hand's independent angles, each normalised to [0, 1] over its joint range
// (the thesis: "each direction of the configuration space is normalized in the range [0, 1]"),
// so distances and the hypercube half-sizes rho are non-dimensional.
//
// Also the motion checks every planner here shares:
//  - valid(u): in_collision of the FCL model (self and environment), counted.
//  - segment_valid(a, b): the straight segment, interpolated so that no arm joint moves more
//    than StepOptions::arm_step_rad and no hand joint more than hand_step_rad between checked
//    configurations (checked in bisection order, so collisions are found early).
//  - the Manhattan-like motion of Algorithm 7.3 (M-LOCALPLAN): the thumb base never moves at
//    the same time as the other hand joints. The arm's motion is split at its midpoint; in one
//    phase the arm moves with the other hand joints, in the other with the thumb base only.
//    Two orders (fingers first, or thumb first); the first valid one is used.
// And ompl::base::SpaceInformation wiring: a RealVectorStateSpace over [0, 1]^dims with a
// StateValidityChecker calling valid() and a MotionValidator doing the straight or Manhattan
// check, for OMPL's planners and PathSimplifier.
#pragma once

#include "taskgrasp/planner/arm_model.h"
#include "taskgrasp/planner/collision_model.h"
#include "taskgrasp/planner/configuration.h"
#include "taskgrasp/planner/path_check.h"

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

namespace ompl::base {
class SpaceInformation;
}

namespace taskgrasp::planner {

struct StepOptions {
  double arm_step_rad = 0.01;   ///< ~10 mm at 1 m reach
  double hand_step_rad = 0.02;  ///< ~2 mm at a 100 mm finger
};

/// The re-check every planner here applies to a path before returning it: check_path at steps
/// check_factor times finer than the planner's own.
PathCheckOptions recheck_options(const StepOptions& steps, double check_factor);

enum class ManhattanOrder { kStraight, kFingersFirst, kThumbFirst };

/// The Manhattan motions a motion validator found valid, with their orders, so that a path
/// made of them (PathSimplifier's output) needs no second check to know its corners; and the
/// resolution the validator checks at.
struct MotionMemo {
  struct Motion {
    Eigen::VectorXd a, b;
    ManhattanOrder order;
  };
  std::vector<Motion> valid;
  /// Record valid motions in `valid` (off while a baseline plans: it makes ~100k motions).
  bool record = true;
  /// -1: every motion at full resolution. n >= 0: only the first n interior configurations of
  /// each leg in bisection order (lazy smoothing, whose result the caller must re-check).
  int max_points = -1;
  /// The order of a valid motion from exactly a to exactly b, if one was recorded.
  const ManhattanOrder* find(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    for (auto it = valid.rbegin(); it != valid.rend(); ++it)
      if (it->a == a && it->b == b) return &it->order;
    return nullptr;
  }
};

class HandArmSpace {
 public:
  HandArmSpace(const ArmModel& arm, const grammar::HandSpec& hand, const CollisionModel& model, StepOptions steps = {});

  int dims() const { return static_cast<int>(lo_.size()); }
  static constexpr int kArm = kArmJoints;
  /// Coordinate of the thumb base in the normalised vector, -1 if the hand has none.
  int thumb_index() const { return thumb_; }
  const std::vector<std::string>& hand_joints() const { return hand_joints_; }
  /// Joint names in coordinate order (arm joints, then hand angles).
  std::vector<std::string> joint_names() const;
  double lo(int i) const { return lo_[static_cast<std::size_t>(i)]; }
  double hi(int i) const { return hi_[static_cast<std::size_t>(i)]; }

  Eigen::VectorXd to_unit(const Configuration& x) const;
  Configuration from_unit(const Eigen::VectorXd& u) const;
  /// u as the collision model's JointVector (what valid() checks).
  JointVector joint_vector(const Eigen::VectorXd& u) const;
  /// Joint values (rad) in coordinate order.
  Eigen::VectorXd to_rad(const Eigen::VectorXd& u) const;
  Eigen::VectorXd from_rad(const Eigen::VectorXd& q) const;
  /// The arm's part alone: u's first kArm coordinates in rad, and back (kArm coordinates).
  ArmAngles arm_rad(const Eigen::VectorXd& u) const;
  Eigen::VectorXd arm_unit(const ArmAngles& q) const;
  /// u with its hand opened: the flexion angles (named *flexion, *.pip, *.dip, the SA hand's
  /// convention) at their lower limits, the others (abductions, the thumb base) as in u.
  Eigen::VectorXd opened(const Eigen::VectorXd& u) const;

  bool valid(const Eigen::VectorXd& u) const;
  bool arm_valid(const Eigen::VectorXd& u) const;  ///< the arm links and the palm (CollisionModel::arm_collision)
  /// valid(u) for a u whose arm part is known free (arm_valid): the finger pairs only
  /// (CollisionModel::finger_collision). Counted as a check.
  bool hand_valid(const Eigen::VectorXd& u) const;
  /// Steps of the straight motion a -> b at this space's resolution: its largest joint motion
  /// over that joint's step (StepOptions). A norm of b - a, so no path from a to b has fewer in
  /// all; segment_valid checks the ceiling of this minus one interior configurations.
  double steps_between(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  /// With max_points >= 0, only the first max_points interior points of the bisection order
  /// (a coarse test: true means "not found in collision yet", not "valid").
  bool segment_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int max_points = -1) const;
  /// The interior points of segment_valid's bisection order with index in [first, last) only
  /// (last < 0: to the end), so that a coarse test can be resumed; false at the first in
  /// collision. `count` receives the segment's number of interior points.
  bool segment_points_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int first, int last, int* count = nullptr) const;
  /// The same for each segment of the Manhattan motion a -> b in `order` (its middle is not
  /// checked); `complete` is set when [first, last) reached every point of both segments.
  bool manhattan_points_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, ManhattanOrder order, int first, int last,
                              bool* complete = nullptr) const;
  /// Intermediate configuration of the Manhattan motion (equal to a for kStraight).
  Eigen::VectorXd manhattan_middle(const Eigen::VectorXd& a, const Eigen::VectorXd& b, ManhattanOrder order) const;
  /// The first valid order, or false. kStraight when the thumb base or the other hand joints
  /// do not move.
  /// max_points as in segment_valid, for each of its segments.
  bool manhattan_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, ManhattanOrder* order = nullptr,
                       int max_points = -1) const;
  /// Appends the waypoints after a of the motion a -> b (the middle if any, then b).
  void append_manhattan(const Eigen::VectorXd& a, const Eigen::VectorXd& b, ManhattanOrder order,
                        std::vector<Eigen::VectorXd>& out) const;

  long checks() const { return checks_; }
  void reset_checks() const { checks_ = 0; }

  /// SpaceInformation over [0, 1]^dims with this space's validity checker and the Manhattan
  /// (true) or straight (false) motion validator; set up and ready.
  /// With a memo (Manhattan only), every valid motion is recorded in it.
  std::shared_ptr<ompl::base::SpaceInformation> space_information(bool manhattan, MotionMemo* memo = nullptr) const;

  const ArmModel& arm() const { return *arm_; }
  const grammar::HandSpec& hand() const { return *hand_; }
  const CollisionModel& model() const { return *model_; }
  const StepOptions& steps() const { return steps_; }

 private:
  const ArmModel* arm_;
  const grammar::HandSpec* hand_;
  const CollisionModel* model_;
  StepOptions steps_;
  std::vector<std::string> hand_joints_;
  std::vector<double> lo_, hi_;
  int thumb_ = -1;
  std::vector<int> flexions_;  ///< coordinates that opened() sets to their lower limits
  std::vector<int> model_slot_;  ///< per hand coordinate, its index in the model's hand angles
  /// Coordinate i of u in rad (to_rad's entry i).
  double rad(const Eigen::VectorXd& u, int i) const { return lo(i) + u(i) * (hi(i) - lo(i)); }
  /// joint_vector(u) into x, whose buffer is reused.
  void fill_joint_vector(const Eigen::VectorXd& u, JointVector& x) const;
  /// joint_vector(u) in this thread's buffer, reused so that a check allocates nothing.
  const JointVector& scratch_joint_vector(const Eigen::VectorXd& u) const;
  mutable long checks_ = 0;
};

}  // namespace taskgrasp::planner
