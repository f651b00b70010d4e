#include "lift.h"

#include <cstddef>
#include <vector>

namespace taskgrasp::planner {
namespace {

/// Is x_f's hand caged (PlannerParameters::lift_cage_mm): does its palm, carried that far
/// back along its -x with x_f's hand, collide (or the motion there, tested coarsely)? Every
/// goal is when lift_cage_mm is 0.
bool goal_caged(const Eigen::VectorXd& xf, const HandArmSpace& space, const PalmIk& palm, const PlannerParameters& p) {
  if (p.lift_cage_mm <= 0.0) return true;
  Eigen::Isometry3d T = palm.palm_world(xf);
  T.translation() -= p.lift_cage_mm * T.linear().col(0);
  const auto back = palm.with_palm_at(T, xf);
  return !back || !space.valid(*back) || !space.segment_valid(xf, *back, p.lazy_edge_points);
}

}  // namespace

void add_lift_nodes(Roadmap& roadmap, const Eigen::VectorXd& xi, const Eigen::VectorXd& xf, const HandArmSpace& space,
                    const PalmIk& palm, const PlannerParameters& p, PlanStats& st) {
  if (!goal_caged(xf, space, palm, p)) return;
  const int nh = space.dims() - HandArmSpace::kArm;
  const Eigen::VectorXd open = space.opened(xf).tail(nh);
  struct Step {
    Eigen::VectorXd u;
    ManhattanOrder order;  ///< of the motion from the chain's previous configuration to u
  };
  const auto motion = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, std::vector<Step>& chain) {
    ManhattanOrder order;
    if (!space.manhattan_valid(a, b, &order, p.lazy_edge_points)) return false;
    chain.push_back({b, order});
    return true;
  };
  std::vector<Step> chain[2];  // x_i's raised configurations, x_f's
  const Eigen::Isometry3d palms[2] = {palm.palm_world(xi), palm.palm_world(xf)};
  for (double up = p.lift_step_mm; up <= p.lift_mm + 1e-9; up += p.lift_step_mm) {
    for (int e = 0; e < 2; ++e) {
      const Eigen::VectorXd& from = chain[e].empty() ? roadmap.node(e).u : chain[e].back().u;
      // The motion's test checks its interior only: the raised configuration is a node.
      Eigen::Isometry3d T = palms[e];
      T.translation() += up * Eigen::Vector3d::UnitZ();
      const auto r = palm.with_palm_at(T, from);
      if (!r || !space.valid(*r) || !motion(from, *r, chain[e])) return;
    }
    // The transfer: hand opened, arm moved, hand closed.
    Eigen::VectorXd h1 = chain[0].back().u;
    h1.tail(nh) = open;
    Eigen::VectorXd h2 = chain[1].back().u;
    h2.tail(nh) = open;
    if (!space.hand_valid(h1) || !space.hand_valid(h2)) continue;
    std::vector<Step> transfer;
    if (!motion(chain[0].back().u, h1, transfer) || !motion(h1, h2, transfer) || !motion(h2, chain[1].back().u, transfer)) continue;
    st.lift_mm = up;
    // x_i, its chain, the transfer's two open-hand configurations, x_f's chain reversed, x_f.
    const auto node = [&](const Eigen::VectorXd& u) {
      Roadmap::Node n;
      n.u = u;
      return roadmap.add_node(n);
    };
    int prev = 0;
    const auto append = [&](const Step& s) {
      const int id = node(s.u);
      roadmap.add_edge(prev, id, s.order);
      prev = id;
    };
    for (const Step& s : chain[0]) append(s);
    append(transfer[0]);
    append(transfer[1]);
    // x_f's chain was tested upwards (from x_f); its edges keep that direction.
    std::vector<int> ids;
    for (const Step& s : chain[1]) ids.push_back(node(s.u));
    roadmap.add_edge(prev, ids.back(), transfer[2].order);
    for (std::size_t k = ids.size(); k-- > 0;) roadmap.add_edge(k == 0 ? 1 : ids[k - 1], ids[k], chain[1][k].order);
    return;
  }
}

}  // namespace taskgrasp::planner
