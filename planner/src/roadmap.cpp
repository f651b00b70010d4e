#include "roadmap.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>

namespace taskgrasp::planner {

Roadmap::Roadmap(int thumb_index, int lazy_edge_points) : thumb_index_(thumb_index), lazy_edge_points_(lazy_edge_points) {
  nn_.setDistanceFunction([this](const int& a, const int& b) { return (nodes_[a].u - nodes_[b].u).norm(); });
}

int Roadmap::add_node(Node n) {
  const int id = static_cast<int>(nodes_.size());
  const int t = thumb_index_;
  if (t >= 0) n.up = n.down = n.u(t);
  nodes_.push_back(std::move(n));
  parent_.push_back(id);
  adjacency_.emplace_back();
  nn_.add(id);
  return id;
}

void Roadmap::add_edge(int a, int b, ManhattanOrder order) {
  const bool verified = lazy_edge_points_ < 0;
  Edge e{a, b, order, (nodes_[a].u - nodes_[b].u).norm(), true, verified, verified ? 0 : lazy_edge_points_};
  adjacency_[a].push_back(static_cast<int>(edges_.size()));
  adjacency_[b].push_back(static_cast<int>(edges_.size()));
  edges_.push_back(e);
  unite(a, b);
}

void Roadmap::rebuild_components() {
  std::iota(parent_.begin(), parent_.end(), 0);
  for (const Edge& e : edges_)
    if (e.alive) unite(e.a, e.b);
}

int Roadmap::edge_between(int a, int b) const {
  for (int ei : adjacency_[a]) {
    const Edge& e = edges_[ei];
    if (e.alive && ((e.a == a && e.b == b) || (e.a == b && e.b == a))) return ei;
  }
  return -1;
}

std::vector<int> astar(const Roadmap& roadmap, int from, int to) {
  const std::vector<Roadmap::Node>& nodes = roadmap.nodes();
  const std::size_t n = nodes.size();
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  std::vector<char> closed(n, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[from] = 0;
  open.emplace((nodes[from].u - nodes[to].u).norm(), from);
  while (!open.empty()) {
    const int v = open.top().second;
    open.pop();
    if (closed[v]) continue;
    closed[v] = 1;
    if (v == to) break;
    for (int ei : roadmap.edges_at(v)) {
      const Roadmap::Edge& e = roadmap.edge(ei);
      if (!e.alive) continue;
      const int w = e.a == v ? e.b : e.a;
      const double ng = g[v] + e.cost;
      if (ng < g[w]) {
        g[w] = ng;
        prev[w] = v;
        open.emplace(ng + (nodes[w].u - nodes[to].u).norm(), w);
      }
    }
  }
  std::vector<int> path;
  if (prev[to] < 0 && to != from) return path;
  for (int v = to; v >= 0; v = prev[v]) path.insert(path.begin(), v);
  return path;
}

bool verify_path_edges(Roadmap& roadmap, const std::vector<int>& nodes, const HandArmSpace& space, PlanStats& st) {
  std::vector<int> open;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    const int ei = roadmap.edge_between(nodes[i], nodes[i + 1]);
    if (!roadmap.edge(ei).verified) open.push_back(ei);
  }
  while (!open.empty()) {
    std::vector<int> still;
    for (const int ei : open) {
      Roadmap::Edge& e = roadmap.edge(ei);
      const Eigen::VectorXd& a = roadmap.node(e.a).u;
      const Eigen::VectorXd& b = roadmap.node(e.b).u;
      const int next = std::max(1, 2 * e.checked);
      bool complete = false;
      if (space.manhattan_points_valid(a, b, e.order, e.checked, next, &complete)) {
        e.checked = next;
        if (complete) e.verified = true;
        else still.push_back(ei);
        continue;
      }
      const ManhattanOrder other = e.order == ManhattanOrder::kFingersFirst ? ManhattanOrder::kThumbFirst : ManhattanOrder::kFingersFirst;
      if (e.order != ManhattanOrder::kStraight && space.valid(space.manhattan_middle(a, b, other)) &&
          space.manhattan_points_valid(a, b, other, 0, -1)) {
        e.order = other;
        e.verified = true;
        continue;
      }
      e.alive = false;
      st.lazy_edges_rejected++;
      roadmap.rebuild_components();
      return false;
    }
    open = std::move(still);
  }
  return true;
}

}  // namespace taskgrasp::planner
