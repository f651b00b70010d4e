// An approach task: the plan stage's problem built from a task spec (arm, scene, hand, object
// and the `stages.plan` block), thesis ch.7.
//
// The plan block's `start` and `goal` are read and checked by the grammar (grammar::PlanBlockSpec,
// in the task's units; docs/spec-language.md); here they become the planner's problem:
//   start: {arm: [q1, ..., q6], hand: {thumb.base: 10, index.mcp.flexion: 5, ...}}
//   goal:  {hand: {...}, palm: {position: [x, y, z], rpy: [r, p, y]}}   # palm frame in the object frame
//      or  {arm: [q1, ..., q6], hand: {...}}                             # joint angles directly
//   goal may add `retreat: mm` (move the palm back along its -x, away from the grasping face)
//   and `interest_point: [x, y, z]` (world, mm: P of the SPHERE strategy).
// Hand angles not named are 0 clamped to their limits; followers are ignored (recomputed). A
// palm goal is solved with the arm's closed-form IK (every branch and turn): the solution free
// of collisions nearest to the start (normalised joint distance) is the goal.
// Without a `goal` in the block, the goal comes from a grasp artefact (grasp.json of the solve
// stage): its joint angles and its object pose in the palm frame, retreated by `retreat`
// (default 50 mm) so that the fingers do not touch the object.
#pragma once

#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/planner/approach_planner.h"
#include "taskgrasp/planner/arm_ik.h"
#include "taskgrasp/planner/arm_model.h"
#include "taskgrasp/planner/collision_model.h"
#include "taskgrasp/planner/hand_arm_space.h"
#include "taskgrasp/planner/pmd.h"

#include <memory>
#include <optional>
#include <string>

namespace taskgrasp::planner {

/// The part of a grasp artefact the plan stage needs.
struct GraspGoal {
  std::map<std::string, double> hand_rad;
  Eigen::Isometry3d object_in_palm = Eigen::Isometry3d::Identity();
};

/// The goal part of a solved configuration: its angles and the object's pose in the palm frame.
GraspGoal grasp_goal(const compiler::Configuration& grasp);

struct ApproachSetup {
  ArmModel arm;
  grammar::HandSpec hand;
  grammar::SceneSpec scene;
  grammar::ObjectSpec object;
  std::unique_ptr<CollisionModel> model;
  std::unique_ptr<HandArmSpace> space;
  std::optional<MotionDirections> pmds;
  std::string postures_file;
  ApproachProblem problem;
  PlannerParameters parameters;
  std::string goal_source;  ///< "joints", "palm pose", "grasp.json"
  std::optional<IkBranch> goal_ik_branch;  ///< the IK branch of the chosen goal (palm goals)
  /// Why a goal from a grasp cannot be reached (out of reach, or every IK solution in
  /// collision); empty otherwise. The grasp is an answer, not the spec's mistake: the plan
  /// stage reports it as its outcome.
  std::string unreachable;
  /// How far a goal from a grasp is carried back along the palm's -x (the block's `retreat`,
  /// else grammar::kGraspRetreatMm).
  double grasp_retreat_mm = grammar::kGraspRetreatMm;
};

/// The arm's goal configuration for a palm pose: the IK solutions (every branch and turn) of
/// the palm carried `retreat_mm` back along its -x, and of those free of collisions with the
/// hand at `hand_rad`, the one nearest the start (normalised joint distance). For a grasp's
/// pose (`from_grasp`, retreat_mm > 0), the first of those from which the hand's straight
/// motion in to the grasp is free too (checked every 5 mm; the hand may touch the object).
struct PalmGoal {
  std::optional<ArmAngles> arm_rad;  ///< none when unreachable
  std::optional<IkBranch> branch;
  int solutions = 0;       ///< IK solutions within the joint limits
  int free_solutions = 0;  ///< of those, free of collisions
  /// Why there is no goal: out of reach (with the distance, and a units hint far off), or every
  /// solution in collision (the first pair of each, the hand against itself named as such).
  std::string unreachable;
  /// Its kind: no IK solution; every one in collision; the hand's posture against itself
  /// (which no arm configuration changes).
  enum class Why { kReachable, kOutOfReach, kInCollision, kHandSelf, kApproachBlocked } why = Why::kReachable;
};

/// The goal of a palm pose in the object frame (`from_grasp` words the reasons for a grasp's).
PalmGoal resolve_palm_goal(const ApproachSetup& s, const Eigen::Isometry3d& palm_in_object, const std::map<std::string, double>& hand_rad,
                           double retreat_mm, bool from_grasp);

/// The hand's angles at a grasp: the grasp's, and the hand's defaults for any it does not name.
std::map<std::string, double> grasp_hand_rad(const grammar::HandSpec& hand, const GraspGoal& grasp);

/// The goal the plan stage takes from `grasp` (make_approach with it): the palm pose it gives,
/// carried back by s.grasp_retreat_mm. For a setup made with grasp_to_come, so that the solve
/// stage can ask it of each grasp it finds before the plan stage runs.
PalmGoal reach_grasp(const ApproachSetup& s, const GraspGoal& grasp);

/// Builds the approach problem. Throws grammar::SpecError, at the value concerned, for a task
/// without arm or scene, arm angles outside the URDF's limits, an unreachable or colliding
/// goal the block gives, a colliding start and a bad posture file; `grasp` is used when the
/// block has no goal, and if it cannot be reached, `unreachable` says why.
/// `grasp_to_come`: the goal will come from a grasp not yet solved (taskgrasp validate), so a
/// block without a goal is checked up to it.
std::unique_ptr<ApproachSetup> make_approach(const grammar::TaskSpec& task, const std::optional<GraspGoal>& grasp = {},
                                             bool grasp_to_come = false);

}  // namespace taskgrasp::planner
