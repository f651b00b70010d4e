#include "taskgrasp/runtime/grasp_reach.h"

#include "taskgrasp/planner/approach_task.h"

namespace taskgrasp::runtime {

struct GraspReachCheck::Impl {
  std::unique_ptr<planner::ApproachSetup> setup;
  explicit Impl(const grammar::TaskSpec& task) : setup(planner::make_approach(task, std::nullopt, /*grasp_to_come=*/true)) {}
};

GraspReachCheck::GraspReachCheck(const grammar::TaskSpec& task) : impl_(std::make_unique<Impl>(task)) {}
GraspReachCheck::~GraspReachCheck() = default;

bool GraspReachCheck::available() { return true; }

std::optional<GraspReach> GraspReachCheck::operator()(const compiler::Configuration& config) const {
  const planner::ApproachSetup& s = *impl_->setup;
  const planner::PalmGoal goal = planner::reach_grasp(s, planner::grasp_goal(config));
  GraspReach out;
  out.reachable = goal.arm_rad.has_value();
  out.retreat_mm = s.grasp_retreat_mm;
  out.ik_solutions = goal.solutions;
  out.free_solutions = goal.free_solutions;
  out.reason = goal.unreachable;
  using Why = planner::PalmGoal::Why;
  out.kind = goal.why == Why::kOutOfReach    ? "out_of_reach"
             : goal.why == Why::kInCollision ? "in_collision"
             : goal.why == Why::kHandSelf    ? "hand_self_collision"
             : goal.why == Why::kApproachBlocked ? "approach_blocked"
                                             : "";
  if (goal.arm_rad)
    for (std::size_t k = 0; k < planner::kArmJoints; ++k) out.goal_arm_rad.emplace_back(s.arm.joints()[k].name, (*goal.arm_rad)[k]);
  return out;
}

}  // namespace taskgrasp::runtime
