// Internal to the planner library: running instances of a planner side by side, one thread
// each, and reporting the chosen one's result. Shared by the Algorithm 7.4 planner's portfolio
// (PlannerParameters::instances, where a Race decides the winner) and the baselines' (where the
// first to solve does).
#pragma once

#include "taskgrasp/planner/approach_planner.h"

#include <chrono>
#include <exception>
#include <functional>
#include <vector>

namespace taskgrasp::planner {

/// run(k) for k = 0 .. n-1: k > 0 on threads of their own, 0 on the calling thread. When run(k)
/// throws, on_error(k) is called on its thread (to release the others) and, once all have
/// ended, the first instance's exception is rethrown here.
std::vector<PlanResult> run_instances(int n, const std::function<PlanResult(int)>& run, const std::function<void(int)>& on_error);

/// results[winner], with the portfolio's fields set: instances, winner, all_samples and
/// all_collision_checks (every instance's), and seconds since t0 (the whole portfolio's).
PlanResult portfolio_result(std::vector<PlanResult>& results, int winner, std::chrono::steady_clock::time_point t0);

}  // namespace taskgrasp::planner
