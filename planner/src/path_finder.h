// Internal to the planner library: FINDPATH of the Algorithm 7.4 planner (approach_planner.h)
// — A* over the roadmap, the path's lazy edges checked in full, its Manhattan corners, OMPL's
// smoothing (lazily, PlannerParameters::smoothing_points) and the independent re-check
// (check_path) — and what fails removed from the roadmap. A class because the smoothing keeps
// OMPL's SpaceInformation and the memo its motion validator records the motions it found
// valid in, for one planner run.
#pragma once

#include "taskgrasp/planner/approach_planner.h"
#include "taskgrasp/planner/hand_arm_space.h"
#include "roadmap.h"

#include <ompl/base/SpaceInformation.h>

#include <Eigen/Core>

#include <chrono>
#include <optional>
#include <vector>

namespace taskgrasp::planner {

class PathFinder {
 public:
  /// Sets up the smoothing's SpaceInformation (the Manhattan motion validator); the arguments
  /// must outlive this.
  PathFinder(const HandArmSpace& space, const ApproachProblem& problem, const PlannerParameters& p);
  PathFinder(const PathFinder&) = delete;  // the SpaceInformation refers to memo_
  PathFinder& operator=(const PathFinder&) = delete;

  /// FINDPATH from node 0 (x_i) to node 1 (x_f), which must be in one component: A*,
  /// smoothing, re-check. Empty when a roadmap edge failed the full-resolution check or the
  /// re-check (it is then removed). st.solution_seconds is counted from t0.
  std::optional<std::vector<Configuration>> find_path(Roadmap& roadmap, PlanStats& st, std::chrono::steady_clock::time_point t0);

 private:
  /// The A* path `nodes` smoothed by OMPL's simplifier whose motions are checked at
  /// `max_points` (as MotionMemo::max_points), with its Manhattan corners; empty when a motion
  /// has no valid order or the result fails the re-check.
  std::optional<std::vector<Configuration>> smoothed(const Roadmap& roadmap, const std::vector<int>& nodes, int max_points,
                                                     PlanStats& st);
  std::vector<Configuration> to_configurations(const std::vector<Eigen::VectorXd>& us) const;
  PathCheck recheck(const std::vector<Configuration>& path) const;

  const HandArmSpace& space_;
  const ApproachProblem& problem_;
  const PlannerParameters& p_;
  MotionMemo memo_;  ///< the smoother's valid motions (declared before si_, which refers to it)
  ompl::base::SpaceInformationPtr si_;
};

}  // namespace taskgrasp::planner
