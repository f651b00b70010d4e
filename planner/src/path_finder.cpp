#include "path_finder.h"

#include "taskgrasp/planner/path_check.h"
#include "ompl_state.h"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include <cstddef>

namespace taskgrasp::planner {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

PathFinder::PathFinder(const HandArmSpace& space, const ApproachProblem& problem, const PlannerParameters& p)
    : space_(space), problem_(problem), p_(p), si_(space.space_information(true, &memo_)) {}

std::vector<Configuration> PathFinder::to_configurations(const std::vector<Eigen::VectorXd>& us) const {
  std::vector<Configuration> out;
  for (const auto& u : us) out.push_back(space_.from_unit(u));
  out.front() = problem_.start;  // exactly the requested endpoints
  out.back() = problem_.goal;
  return out;
}

PathCheck PathFinder::recheck(const std::vector<Configuration>& path) const {
  return check_path(space_.arm(), space_.hand(), space_.model(), path, problem_.start, problem_.goal,
                    recheck_options(p_.steps, p_.check_factor));
}

std::optional<std::vector<Configuration>> PathFinder::smoothed(const Roadmap& roadmap, const std::vector<int>& nodes, int max_points,
                                                               PlanStats& st) {
  const auto ts = Clock::now();
  og::PathGeometric g(si_);
  for (int v : nodes) {
    ob::State* s = si_->allocState();
    set_state(s, roadmap.node(v).u);
    g.append(s);
    si_->freeState(s);
  }
  memo_.valid.clear();
  SeededSimplifier(si_, p_.seed, 1u).smooth(g, memo_, max_points);
  std::vector<Eigen::VectorXd> vs;
  for (std::size_t i = 0; i < g.getStateCount(); ++i) vs.push_back(state_vector(g.getState(static_cast<unsigned>(i)), space_.dims()));
  vs.front() = roadmap.node(0).u;
  vs.back() = roadmap.node(1).u;
  std::vector<Eigen::VectorXd> smooth{vs.front()};
  bool ok = true;
  for (std::size_t i = 0; i + 1 < vs.size() && ok; ++i) {
    // The simplifier checked each of its segments; their orders were recorded then.
    ManhattanOrder order;
    if (const ManhattanOrder* known = memo_.find(vs[i], vs[i + 1])) order = *known;
    else ok = space_.manhattan_valid(vs[i], vs[i + 1], &order, max_points);
    if (ok) space_.append_manhattan(vs[i], vs[i + 1], order, smooth);
  }
  st.smoothing_seconds += std::chrono::duration<double>(Clock::now() - ts).count();
  if (!ok) return std::nullopt;
  std::vector<Configuration> sp = to_configurations(smooth);
  if (!recheck(sp).ok) return std::nullopt;
  return sp;
}

std::optional<std::vector<Configuration>> PathFinder::find_path(Roadmap& roadmap, PlanStats& st, Clock::time_point t0) {
  const std::vector<int> nodes = astar(roadmap, 0, 1);
  st.path_nodes = static_cast<int>(nodes.size());
  if (!verify_path_edges(roadmap, nodes, space_, st)) return std::nullopt;
  st.solution_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  // The roadmap path with its Manhattan corners.
  std::vector<Eigen::VectorXd> raw{roadmap.node(nodes[0]).u};
  std::vector<int> segment_edge;  // edge of each raw segment
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    const int ei = roadmap.edge_between(nodes[i], nodes[i + 1]);
    const Roadmap::Edge& e = roadmap.edge(ei);
    const Eigen::VectorXd& a = roadmap.node(nodes[i]).u;
    const Eigen::VectorXd& b = roadmap.node(nodes[i + 1]).u;
    // The edge was checked from e.a to e.b; walk it in that direction's mirror if needed.
    if (e.a == nodes[i]) {
      space_.append_manhattan(a, b, e.order, raw);
    } else {
      std::vector<Eigen::VectorXd> rev{b};
      space_.append_manhattan(b, a, e.order, rev);
      for (std::size_t k = rev.size() - 1; k-- > 0;) raw.push_back(rev[k]);
    }
    while (segment_edge.size() + 1 < raw.size()) segment_edge.push_back(ei);
  }
  std::vector<Configuration> path = to_configurations(raw);
  if (p_.smooth && nodes.size() > 2) {
    if (auto sp = smoothed(roadmap, nodes, p_.smoothing_points, st)) return sp;
    if (p_.smoothing_points >= 0) {
      ++st.lazy_smoothing_rejected;
      if (auto sp = smoothed(roadmap, nodes, -1, st)) return sp;
    }
  }
  const PathCheck chk = recheck(path);
  if (chk.ok) return path;
  if (chk.failing_segment >= 0 && chk.failing_segment < static_cast<int>(segment_edge.size())) {
    roadmap.edge(segment_edge[chk.failing_segment]).alive = false;
  } else {
    // Not a collision (should not happen): drop every edge of the path.
    for (int ei : segment_edge) roadmap.edge(ei).alive = false;
  }
  st.edges_rejected_on_recheck++;
  roadmap.rebuild_components();
  return std::nullopt;
}

}  // namespace taskgrasp::planner
