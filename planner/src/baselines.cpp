#include "taskgrasp/planner/baselines.h"

#include "taskgrasp/planner/path_check.h"
#include "ompl_state.h"
#include "portfolio.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <atomic>
#include <chrono>

namespace taskgrasp::planner {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

}  // namespace

const char* to_string(Baseline b) { return b == Baseline::kPrm ? "ompl-prm" : "ompl-rrtconnect"; }

namespace {

/// One run; `stop` (when set by another instance) ends the search like the time limit.
PlanResult plan_one(const HandArmSpace& space, const ApproachProblem& problem, const BaselineOptions& o, unsigned seed,
                    std::chrono::steady_clock::time_point t0, std::atomic<bool>* stop) {
  PlanResult res;
  space.reset_checks();
  MotionMemo memo;
  memo.record = false;  // RRTConnect makes ~100k motions; the corners are found again below
  auto si = space.space_information(o.manhattan, &memo);
  std::uint_fast32_t counter = static_cast<std::uint_fast32_t>(seed) * 2654435761u;
  si->getStateSpace()->setStateSamplerAllocator([&counter](const ob::StateSpace* s) {
    return std::make_shared<SeededSampler>(s, ++counter);
  });
  const Eigen::VectorXd xi = space.to_unit(problem.start), xf = space.to_unit(problem.goal);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(si), g(si);
  set_state(s.get(), xi);
  set_state(g.get(), xf);
  pdef->setStartAndGoalStates(s, g);
  ob::PlannerPtr planner;
  if (o.which == Baseline::kPrm) planner = std::make_shared<og::PRM>(si);
  else {
    auto rrt = std::make_shared<og::RRTConnect>(si);
    if (o.range > 0) rrt->setRange(o.range);
    planner = rrt;
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status =
      stop ? planner->solve(ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(o.max_seconds),
                                                              ob::PlannerTerminationCondition([stop] { return stop->load(); })))
           : planner->solve(o.max_seconds);
  if (stop && status == ob::PlannerStatus::EXACT_SOLUTION) stop->store(true);  // the first to solve ends the others
  res.stats.solution_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  res.stats.prm_nodes = static_cast<long>(data.numVertices());
  res.stats.prm_edges = static_cast<long>(data.numEdges());
  res.stats.samples = space.checks();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    res.reason = std::string(to_string(o.which)) + ": " + status.asString();
  } else {
    auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
    res.stats.path_nodes = static_cast<int>(path->getStateCount());
    const PathCheckOptions check = recheck_options(space.steps(), o.check_factor);
    // Takes path p if it passes the re-check, with its corners (Manhattan motions) found by
    // checking each motion at `points` (MotionMemo::max_points).
    const auto attempt = [&](const og::PathGeometric& p, int points) {
      std::vector<Eigen::VectorXd> us;
      for (std::size_t i = 0; i < p.getStateCount(); ++i) us.push_back(state_vector(p.getState(static_cast<unsigned>(i)), space.dims()));
      if (o.manhattan) {
        // Each motion's corner: the order the validator found valid, found again (RRTConnect's
        // goal tree checked its motions the other way round).
        std::vector<Eigen::VectorXd> corners{us.front()};
        for (std::size_t i = 0; i + 1 < us.size(); ++i) {
          ManhattanOrder order;
          if (!space.manhattan_valid(us[i], us[i + 1], &order, points)) {
            res.reason = std::string(to_string(o.which)) + ": a motion of the path has no valid Manhattan order";
            return false;
          }
          space.append_manhattan(us[i], us[i + 1], order, corners);
        }
        us = std::move(corners);
      }
      std::vector<Configuration> w;
      for (const auto& u : us) w.push_back(space.from_unit(u));
      w.front() = problem.start;
      w.back() = problem.goal;
      const PathCheck chk = check_path(space.arm(), space.hand(), space.model(), w, problem.start, problem.goal, check);
      if (!chk.ok) {
        res.reason = std::string(to_string(o.which)) + ": the path fails the re-check: " + chk.problem;
        return false;
      }
      res.solved = true;
      res.waypoints = std::move(w);
      return true;
    };
    const auto smoothed = [&](int points) {
      const auto ts = std::chrono::steady_clock::now();
      og::PathGeometric simplified(*path);
      SeededSimplifier(si, seed, 7u).smooth(simplified, memo, points);
      res.stats.smoothing_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
      return simplified;
    };
    // Lazy smoothing as in the PMD planner (PlannerParameters::smoothing_points), then full
    // smoothing, then the path as found.
    if (o.smooth && !attempt(smoothed(o.smoothing_points), o.smoothing_points) && o.smoothing_points >= 0) {
      ++res.stats.lazy_smoothing_rejected;
      attempt(smoothed(-1), -1);
    }
    if (!res.solved) attempt(*path, -1);
    if (res.solved) res.reason.clear();
  }
  res.stats.collision_checks = space.checks();
  res.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace

PlanResult plan_baseline(const HandArmSpace& space, const ApproachProblem& problem, const BaselineOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const int instances = std::max(1, options.instances);
  std::atomic<bool> stop{false};
  std::vector<PlanResult> results = run_instances(
      instances,
      [&](int k, const std::function<void()>&) {
        const HandArmSpace own = space;  // its own check counter
        return plan_one(own, problem, options, instance_seed(options.seed, k), t0,
                        instances > 1 ? &stop : nullptr);  // one: OMPL's own time limit alone
      },
      [&](int) { stop.store(true); });
  // The first to solve (by its solution time; the others were stopped, or solved later).
  int best = 0;
  for (int k = 0; k < instances; ++k) {
    const PlanResult& r = results[static_cast<std::size_t>(k)];
    const PlanResult& b = results[static_cast<std::size_t>(best)];
    if (r.solved && (!b.solved || r.stats.solution_seconds < b.stats.solution_seconds)) best = k;
  }
  return portfolio_result(results, best, t0);
}

}  // namespace taskgrasp::planner
