// The plan stage's checks of a spec, made without planning, for runtime::check_runnable
// (taskgrasp validate). Defined in plan_stage.cpp, which has the planner; exists only when
// taskgrasp is built with it (TASKGRASP_HAS_PLANNER).
#pragma once

#include "taskgrasp/grammar/loader.h"

namespace taskgrasp::runtime {

/// What the plan stage checks of `task` before it plans: the posture set, the start, and a
/// goal the plan block gives (a goal from a grasp not yet solved is left to the run).
void check_plan_inputs(const grammar::TaskSpec& task);

/// An arm alone: the meshes its URDF names; a hand alone: its posture set.
void check_plan_documents(const grammar::LoadedSpec& loaded);

}  // namespace taskgrasp::runtime
