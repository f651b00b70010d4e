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

/// One instance's run: run(k, launch). Instance 0 may call launch() (from its own thread; again
/// is a no-op) to start the others.
using InstanceRun = std::function<PlanResult(int k, const std::function<void()>& launch)>;

/// When the instances k > 0 start.
enum class Launch {
  kAtOnce,      ///< before instance 0
  kByInstance0  ///< when instance 0 calls launch(); never if it does not
};

/// run(k, launch) for k = 0 .. n-1: 0 on the calling thread, k > 0 on threads of their own,
/// started as `when` says. An instance that never started has the result
/// {solved = false, reason = "not started"}. When run(k) throws, on_error(k) is called on its
/// thread (to release the others) and, once all have ended, the first instance's exception is
/// rethrown here.
std::vector<PlanResult> run_instances(int n, const InstanceRun& run, const std::function<void(int)>& on_error,
                                      Launch when = Launch::kAtOnce);

/// results[winner], with the portfolio's fields set: instances, winner, all_samples and
/// all_collision_checks (every instance's), and seconds since t0 (the whole portfolio's).
PlanResult portfolio_result(std::vector<PlanResult>& results, int winner, std::chrono::steady_clock::time_point t0);

}  // namespace taskgrasp::planner
