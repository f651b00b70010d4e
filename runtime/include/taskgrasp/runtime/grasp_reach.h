// Whether the arm reaches a grasp, for a task that plans an approach from its grasp (an arm,
// a scene and a plan stage without a goal: grammar::TaskSpec::plans_from_grasp).
//
// The contact equations of thesis ch.3 place the hand about the object and say nothing of the
// arm that carries it: a grasp from the palm's far side, or one whose retreat passes the arm
// through the table, satisfies them as well as any, and the plan stage then has no goal
// (its grasp's palm pose, carried back by the plan block's `retreat`, has no IK solution free of
// collisions in the scene, or none from which the hand can move in to the grasp). The check is
// the plan stage's own goal (planner::reach_grasp on
// the approach set up once per task), so that the solve stage can refuse such grasps
// (`reach: refuse`, the default) and the grasp it writes is one the plan stage can start
// from, or report them (`reach: report`).
#pragma once

#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/grammar/spec.h"

#include <map>
#include <memory>
#include <optional>
#include <string>

namespace taskgrasp::runtime {

struct GraspReach {
  bool reachable = false;
  bool refused_unreachable = false;  ///< the solve ran with reach: refuse
  double retreat_mm = 0.0;           ///< how far the palm pose was carried back along its -x
  int ik_solutions = 0;              ///< IK solutions of that pose within the arm's limits
  int free_solutions = 0;            ///< of those, free of collisions in the scene
  /// The arm's angles at the goal the plan stage takes (the free solution nearest its start),
  /// by joint name in the arm's order; empty when unreachable.
  std::vector<std::pair<std::string, double>> goal_arm_rad;
  std::string reason;  ///< why not, when unreachable (the plan stage's words)
  /// Its kind, when unreachable: "out_of_reach" (no IK solution within the arm's limits),
  /// "in_collision" (every solution collides), "hand_self_collision" (the hand's posture
  /// against itself, whatever the arm does), "approach_blocked" (the hand's straight motion
  /// from the pre-grasp in to the grasp collides, from every free solution).
  std::string kind;
};

/// The check of one task's grasps, its approach (arm, scene, collision model, start) set up
/// once. Not for concurrent use (one caller at a time).
class GraspReachCheck {
 public:
  /// For a task with task.plans_from_grasp(); throws grammar::SpecError as the plan stage would.
  explicit GraspReachCheck(const grammar::TaskSpec& task);
  ~GraspReachCheck();
  GraspReachCheck(const GraspReachCheck&) = delete;
  GraspReachCheck& operator=(const GraspReachCheck&) = delete;

  /// False when this build has no planner library (no plan stage, so nothing to reach for).
  static bool available();
  /// The reach of the grasp `config` (its angles, and the object's pose in the palm frame), or
  /// nothing when !available().
  std::optional<GraspReach> operator()(const compiler::Configuration& config) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace taskgrasp::runtime
