// The "classical" baselines of thesis Table 7.2: OMPL's PRM and RRTConnect in the full
// hand-arm space (6 + 13 dimensions, normalised as in hand_arm_space.h), with the same FCL
// checker, the same straight-motion resolution as the PMD planner's edges (but no Manhattan
// constraint on the thumb base), the same re-check, and seeded state samplers and simplifier.
// RRTConnect is repeatable for a seed; PRM is not (OMPL 1.5.2 grows its roadmap in a
// background thread, so its sample counts vary from run to run).
#pragma once

#include "taskgrasp/planner/approach_planner.h"

namespace taskgrasp::planner {

enum class Baseline { kPrm, kRrtConnect };
const char* to_string(Baseline);

/// Samples: state-validity checks by the planner; PRM nodes: roadmap vertices (RRTConnect: tree
/// vertices of both trees).
PlanResult plan_baseline(const HandArmSpace& space, const ApproachProblem& problem, Baseline which, unsigned seed,
                         double max_seconds, bool smooth = true, double check_factor = 4.0);

}  // namespace taskgrasp::planner
