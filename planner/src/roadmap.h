// Internal to the planner library: the roadmap of the Algorithm 7.4 planner (approach_planner.h)
// — its nodes, the Manhattan-motion edges between them, their connected components and a
// nearest-neighbour index — with A* over it and the full-resolution check of the lazy edges
// on a path (PlannerParameters::lazy_edge_points). Apart from the search loop because the
// components, the adjacency lists and the index must stay in step with the nodes and edges:
// only add_node and add_edge add to them, and only rebuild_components follows a removal.
#pragma once

#include "taskgrasp/planner/approach_planner.h"
#include "taskgrasp/planner/hand_arm_space.h"

#include <ompl/datastructures/NearestNeighborsGNAT.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace taskgrasp::planner {

/// The roadmap. Node 0 is x_i and node 1 is x_f: the planner adds them first.
class Roadmap {
 public:
  struct Node {
    Eigen::VectorXd u;
    double cube = -1.0;  ///< hypercube centre d, -1 for x_i / x_f themselves
    // Thumb range, normalised thumb-base values known free with every other joint fixed.
    double up = 0.0, down = 0.0;
    bool up_blocked = false, down_blocked = false;
  };

  struct Edge {
    int a = 0, b = 0;
    ManhattanOrder order = ManhattanOrder::kStraight;
    double cost = 0.0;
    bool alive = true;
    bool verified = true;  ///< checked at the planner's full resolution (false: coarse only, lazy_edge_points)
    int checked = 0;       ///< when not verified: the bisection points checked so far, per segment
  };

  /// thumb_index: HandArmSpace::thumb_index (-1: none), where a node's thumb range starts.
  /// lazy_edge_points: PlannerParameters::lazy_edge_points, the points at which every edge's
  /// motion was tested when it is added (-1: in full).
  Roadmap(int thumb_index, int lazy_edge_points);
  Roadmap(const Roadmap&) = delete;  // the index's distance refers to this roadmap's nodes
  Roadmap& operator=(const Roadmap&) = delete;

  /// Adds n, its thumb range the thumb value alone, as a component of its own; its id.
  int add_node(Node n);
  /// Adds the edge a -> b, whose Manhattan motion in `order` passed the test at
  /// lazy_edge_points (from a to b), and joins a's and b's components.
  void add_edge(int a, int b, ManhattanOrder order);

  /// A's component: the same for every node joined to a by alive edges.
  int component(int a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  /// The components again after edges were removed (Edge::alive set false).
  void rebuild_components();

  /// The alive edge between a and b, -1 if none.
  int edge_between(int a, int b) const;
  /// The k nodes nearest node id (id among them), nearest first.
  void nearest(int id, std::size_t k, std::vector<int>& out) const { nn_.nearestK(id, k, out); }

  const std::vector<Node>& nodes() const { return nodes_; }
  Node& node(int i) { return nodes_[i]; }
  const Node& node(int i) const { return nodes_[i]; }
  const std::vector<Edge>& edges() const { return edges_; }
  Edge& edge(int i) { return edges_[i]; }
  const Edge& edge(int i) const { return edges_[i]; }
  /// The edges at node v (alive or not), by index.
  const std::vector<int>& edges_at(int v) const { return adjacency_[v]; }

 private:
  void unite(int a, int b) { parent_[component(a)] = component(b); }

  int thumb_index_;
  int lazy_edge_points_;
  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> adjacency_;
  std::vector<int> parent_;
  ompl::NearestNeighborsGNAT<int> nn_;
};

/// A* from `from` to `to` over the alive edges (costs their lengths, the heuristic the straight
/// distance to `to`): the path's nodes from `from`, empty when `to` is not reached.
std::vector<int> astar(const Roadmap& roadmap, int from, int to);

/// Lazy edges: checks the A* path's coarse-only edges at full resolution, from e.a to e.b as
/// CONNECTSAMPLE did. All of them are refined together, in rounds that double the points checked
/// per segment (in each segment's bisection order), so that a colliding edge is found before
/// the others are checked in full. An edge whose order collides gets the other Manhattan
/// order, checked in full; if that collides too, the edge is removed and the result is false.
bool verify_path_edges(Roadmap& roadmap, const std::vector<int>& nodes, const HandArmSpace& space, PlanStats& st);

}  // namespace taskgrasp::planner
