// The "classical" baselines of thesis Table 7.2: OMPL's PRM and RRTConnect in the full
// hand-arm space (6 + 13 dimensions, normalised as in hand_arm_space.h), with the same FCL
// checker, the same motion resolution as the PMD planner's edges, the same re-check, and
// seeded state samplers and simplifier. Two kinds of motion:
//  - straight (manhattan false): every joint at once. A relaxed problem: the SA hand's thumb
//    base has no velocity control, so such a path, moving it with the other fingers, is not
//    one the hand can follow.
//  - Manhattan (manhattan true): the PMD planner's local planner (HandArmSpace::manhattan_valid,
//    Alg. 7.3's M-LOCALPLAN) as OMPL's motion validator, so the thumb base moves alone, as on
//    the PMD planner's paths and the thesis's classical planner's; the returned waypoints
//    include each motion's corner.
// RRTConnect is repeatable for a seed; PRM is not (OMPL 1.5.2 grows its roadmap in a
// background thread, so its sample counts vary from run to run).
// With instances > 1, that many runs side by side on their own threads (seeds instance_seed),
// the first to solve stopping the others, as ompl::tools::ParallelPlan does: the baseline on as
// many cores as the PMD planner's portfolio. Its answer then depends on the threads' timing.
#pragma once

#include "taskgrasp/planner/approach_planner.h"

namespace taskgrasp::planner {

enum class Baseline { kPrm, kRrtConnect };
const char* to_string(Baseline);

/// How a baseline runs.
struct BaselineOptions {
  Baseline which = Baseline::kRrtConnect;
  unsigned seed = 1;
  double max_seconds = 10.0;
  bool smooth = true;
  double check_factor = 4.0;  ///< the re-check's resolution, as PlannerParameters::check_factor
  bool manhattan = false;     ///< Manhattan motions (above)
  int smoothing_points = PlannerParameters{}.smoothing_points;
  int instances = 1;          ///< runs side by side (above)
  /// RRTConnect's range, its longest extension, in the unit cube of hand_arm_space.h. 0: OMPL's
  /// default, 0.2 of the space's longest extent (0.87 in 19 dimensions). Near a grasp, where
  /// the hand must open before it can leave, such long steps almost always collide, and
  /// RRTConnect keeps nothing of a step that collides (plan-benchmark-history.md).
  double range = 0.0;
};

/// Samples: state-validity checks by the planner; PRM nodes: roadmap vertices (RRTConnect: tree
/// vertices of both trees). The path is smoothed as the PMD planner's is: lazily first, at
/// `smoothing_points` (PlannerParameters::smoothing_points), then in full if that fails the
/// re-check, then not at all.
PlanResult plan_baseline(const HandArmSpace& space, const ApproachProblem& problem, const BaselineOptions& options);

}  // namespace taskgrasp::planner
