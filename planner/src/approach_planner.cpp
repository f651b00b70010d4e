#include "taskgrasp/planner/approach_planner.h"

#include "taskgrasp/grammar/expression.h"
#include "taskgrasp/planner/arm_ik.h"
#include "taskgrasp/planner/path_check.h"
#include "ompl_state.h"
#include "portfolio.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNAT.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <limits>
#include <mutex>
#include <numbers>
#include <numeric>
#include <queue>
#include <random>

namespace taskgrasp::planner {
namespace {

// How far along the start-goal segment the roadmap got, for a failure's reason: the part
// joined to the start reaches d_i, the part joined to the goal reaches back to d_f.
std::string progress(double d_i, double d_f) {
  char b[128];
  std::snprintf(b, sizeof b, "; the roadmap joins the start up to %.0f%% of the way and the goal from %.0f%%", 100 * d_i, 100 * d_f);
  return b;
}

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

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

/// Radical inverse in base 2 (the Van der Corput sequence).
double van_der_corput(unsigned long i) {
  double r = 0.0, f = 0.5;
  while (i) {
    if (i & 1ul) r += f;
    i >>= 1;
    f *= 0.5;
  }
  return r;
}

/// The portfolio of PlannerParameters::instances: instances run side by side, each on its own
/// seed, and the answer is the one that solved after the fewest samples c (ties: the lowest
/// index). An instance's run depends on its seed alone; the race only pauses or stops it (before
/// a sample, and between the edges a sample tries), and only when another instance has joined
/// x_i and x_f after no more samples than it has drawn so far (so that it could no longer win):
/// paused while that instance checks its path, stopped once the path is returned. Which
/// instance wins is therefore the same whatever the threads' timing, and so is its path.
/// Instance 0 first draws PlannerParameters::solo_draws alone: the others start (their threads
/// are created) when it has, and not at all if it ends before. That too depends on instance 0's
/// run alone.
class Race {
 public:
  explicit Race(int instances) : claim_(static_cast<std::size_t>(instances), kNone), done_(static_cast<std::size_t>(instances), 0) {}

  /// Instance k joined x_i and x_f after c samples and checks the path.
  void claim(int k, long c) {
    std::lock_guard lock(m_);
    claim_[static_cast<std::size_t>(k)] = c;
  }
  /// The path failed its checks; instance k searches on.
  void withdraw(int k) {
    {
      std::lock_guard lock(m_);
      claim_[static_cast<std::size_t>(k)] = kNone;
    }
    cv_.notify_all();
  }
  /// Instance k returns its path.
  void finish(int k) {
    {
      std::lock_guard lock(m_);
      done_[static_cast<std::size_t>(k)] = 1;
    }
    cv_.notify_all();
  }
  /// Instance k, with c samples drawn (so it can only win with c or more): false once another
  /// instance j has returned a path found after c_j samples, (c_j, j) < (c, k); waits while one
  /// is checking such a path (until the deadline, when the caller's time limit takes over).
  bool may_continue(int k, long c, Clock::time_point deadline) {
    std::unique_lock lock(m_);
    for (;;) {
      bool pending = false;
      for (std::size_t j = 0; j < claim_.size(); ++j) {
        const int jj = static_cast<int>(j);
        if (jj == k || claim_[j] > c || (claim_[j] == c && jj > k)) continue;
        if (done_[j]) return false;
        pending = true;
      }
      if (!pending || cv_.wait_until(lock, deadline) == std::cv_status::timeout) return true;
    }
  }
  /// The claim of instance k (its samples when it returned a path), kNone if it did not.
  long samples_of(int k) const {
    std::lock_guard lock(m_);
    return done_[static_cast<std::size_t>(k)] ? claim_[static_cast<std::size_t>(k)] : kNone;
  }

  static constexpr long kNone = std::numeric_limits<long>::max();

 private:
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::vector<long> claim_;
  std::vector<char> done_;
};

class Planner {
 public:
  Planner(const HandArmSpace& space, const MotionDirections* pmds, const ApproachProblem& problem, const PlannerParameters& p,
          Race* race = nullptr, int index = 0, const std::function<void()>* launch = nullptr)
      : space_(space), pmds_(pmds), problem_(problem), p_(p), rng_(p.seed), ik_(space.arm()), race_(race), index_(index),
        launch_(launch) {
    nn_.setDistanceFunction([this](const int& a, const int& b) { return (nodes_[a].u - nodes_[b].u).norm(); });
  }

  PlanResult run(Clock::time_point t0 = Clock::now()) {
    space_.reset_checks();
    PlanResult res = search(t0);
    res.stats.draws = c_;
    res.stats.collision_checks = space_.checks();  // seconds: the portfolio's (portfolio_result)
    res.stats.prm_nodes = static_cast<long>(nodes_.size());
    res.stats.prm_edges = std::count_if(edges_.begin(), edges_.end(), [](const Edge& e) { return e.alive; });
    return res;
  }

 private:
  double elapsed(Clock::time_point t0) const { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  int find(int a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void unite(int a, int b) { parent_[find(a)] = find(b); }
  void rebuild_components() {
    std::iota(parent_.begin(), parent_.end(), 0);
    for (const Edge& e : edges_)
      if (e.alive) unite(e.a, e.b);
  }

  int add_node(Node n) {
    const int id = static_cast<int>(nodes_.size());
    const int t = space_.thumb_index();
    if (t >= 0) n.up = n.down = n.u(t);
    nodes_.push_back(std::move(n));
    parent_.push_back(id);
    adjacency_.emplace_back();
    nn_.add(id);
    return id;
  }

  void add_edge(int a, int b, ManhattanOrder order, bool verified) {
    Edge e{a, b, order, (nodes_[a].u - nodes_[b].u).norm(), true, verified, verified ? 0 : p_.lazy_edge_points};
    adjacency_[a].push_back(static_cast<int>(edges_.size()));
    adjacency_[b].push_back(static_cast<int>(edges_.size()));
    edges_.push_back(e);
    unite(a, b);
  }

  /// Extends node n's thumb range one step up (dir > 0) or down; false when blocked. The node
  /// is valid, so its arm is free: the hand pairs decide (hand_valid).
  bool extend_thumb(int id, int dir) {
    Node& n = nodes_[id];
    const int t = space_.thumb_index();
    const double step = p_.thumb_step_rad / (space_.hi(t) - space_.lo(t));
    bool& blocked = dir > 0 ? n.up_blocked : n.down_blocked;
    double& edge = dir > 0 ? n.up : n.down;
    if (blocked) return false;
    const double next = std::clamp(edge + dir * step, 0.0, 1.0);
    if (next == edge) {
      blocked = true;
      return false;
    }
    Eigen::VectorXd u = n.u;
    u(t) = next;
    if (!space_.hand_valid(u)) {
      blocked = true;
      return false;
    }
    edge = next;
    return true;
  }

  /// Do the thumb ranges of a and b intersect?
  bool thumb_ranges_meet(int a, int b) {
    const int t = space_.thumb_index();
    if (t < 0) return true;
    int lo = a, hi = b;  // lo has the smaller thumb value
    if (nodes_[a].u(t) > nodes_[b].u(t)) std::swap(lo, hi);
    while (nodes_[lo].up < nodes_[hi].down) {
      const bool up = extend_thumb(lo, +1);
      const bool down = nodes_[lo].up < nodes_[hi].down && extend_thumb(hi, -1);
      if (!up && !down) return nodes_[lo].up >= nodes_[hi].down;
    }
    return true;
  }

  // ---- Algorithm 7.1 ----
  /// The point d of the segment x_i -> x_f (all coordinates; its head is the arm's).
  Eigen::VectorXd segment_point(double d) const { return xi_ + d * (xf_ - xi_); }

  /// Around `base` (normalised arm angles: the segment's point, or a node's arm in an expansion).
  std::optional<Eigen::VectorXd> sample_arm(const Eigen::VectorXd& base, double rho_b, double rho_x, double rho_alpha, PlanStats& st,
                                            bool linear) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    st.arm_samples++;
    Eigen::VectorXd a(HandArmSpace::kArm);
    if (linear) {
      for (int i = 0; i < HandArmSpace::kArm; ++i) a(i) = std::clamp(base(i) + rho_b * unit(rng_), 0.0, 1.0);
    } else {
      const Eigen::Isometry3d palm_d = palm_world(base);
      Eigen::Vector3d o = palm_d.translation();
      for (int i = 0; i < 3; ++i) o(i) += rho_x * unit(rng_);
      const double alpha = wrist_constraint_alpha(palm_d, interest_, reference_) + rho_alpha * unit(rng_);
      const auto sol = nearest_ik(wrist_constraint_frame(o, alpha, interest_, reference_), base);
      if (!sol) {
        st.ik_failures++;
        return std::nullopt;
      }
      a = *sol;
    }
    return a;
  }

  /// The palm's pose in the world for the arm angles of `arm` (normalised; its head).
  Eigen::Isometry3d palm_world(const Eigen::VectorXd& arm) const {
    return problem_.world_base * space_.arm().palm_pose(space_.arm_rad(arm));
  }

  /// The IK solution for the palm pose T_world_palm within the joint limits (normalised arm
  /// angles) nearest `arm` (its head); none if no solution is within them.
  std::optional<Eigen::VectorXd> nearest_ik(const Eigen::Isometry3d& T_world_palm, const Eigen::VectorXd& arm) const {
    std::optional<Eigen::VectorXd> best;
    double best_dist = std::numeric_limits<double>::infinity();
    for (const auto& s : ik_.solve_palm(problem_.world_base.inverse() * T_world_palm, IkOptions{true, true})) {
      const Eigen::VectorXd u = space_.arm_unit(s.q_rad);
      if ((u.array() < 0).any() || (u.array() > 1).any()) continue;
      const double dist = (u - arm.head(HandArmSpace::kArm)).norm();
      if (dist < best_dist) {
        best_dist = dist;
        best = u;
      }
    }
    return best;
  }

  // ---- Algorithm 7.2 ----
  /// `centre`: the full configuration whose hand posture centres B_h (the segment's point, or a
  /// node's configuration in an expansion).
  /// `arm` must have passed arm_valid: the candidates are checked with hand_valid only.
  std::optional<Eigen::VectorXd> sample_hand(const Eigen::VectorXd& arm, const Eigen::VectorXd& centre, PlanStats& st, int* pmds_used) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> box(0.0, 1.0);
    Eigen::VectorXd u(space_.dims());
    u.head(HandArmSpace::kArm) = arm;
    const int nh = space_.dims() - HandArmSpace::kArm;
    if (!p_.use_pmds) {
      for (int i = 0; i < p_.n_h; ++i) {
        for (int k = 0; k < nh; ++k) u(HandArmSpace::kArm + k) = box(rng_);
        st.samples++;
        if (space_.hand_valid(u)) {
          *pmds_used = nh;
          return u;
        }
      }
      return std::nullopt;
    }
    const int extra = pmds_->has_thumb_direction() ? 1 : 0;
    const int last = std::min(p_.max_pmds, pmds_->pmd_count());
    if (p_.hand_box_on_segment && p_.segment_posture_first) {
      // eps = 0 first: the hand on the task motion direction, the arm's deviation alone.
      Eigen::VectorXd cand = centre;
      cand.head(HandArmSpace::kArm) = arm;
      st.samples++;
      if (space_.hand_valid(cand)) {
        *pmds_used = 0;
        return cand;
      }
    }
    // Joint values (rad) of the candidates; the arm's part is replaced by `arm` below.
    Eigen::VectorXd q = space_.to_rad(centre);
    const Eigen::VectorXd seg = q.tail(nh);  // B_h's centre with hand_box_on_segment
    for (int e = std::min(p_.pmds, last); e <= last; ++e) {
      for (int i = 0; i < p_.n_h; ++i) {
        Eigen::VectorXd eps(e + extra);
        for (int k = 0; k < e + extra; ++k) eps(k) = pmds_->lambda_rad(k) * unit(rng_);
        if (p_.hand_box_on_segment) {
          // B_h centred on the task motion direction's point (thesis ref. [114]), not the mean.
          q.tail(nh) = pmds_->map(eps) - pmds_->mean_rad + seg;
        } else {
          q.tail(nh) = pmds_->map(eps);
        }
        for (int k = HandArmSpace::kArm; k < space_.dims(); ++k) q(k) = std::clamp(q(k), space_.lo(k), space_.hi(k));
        Eigen::VectorXd cand = space_.from_rad(q);
        cand.head(HandArmSpace::kArm) = arm;
        st.samples++;
        if (space_.hand_valid(cand)) {
          *pmds_used = e;
          return cand;
        }
      }
    }
    return std::nullopt;
  }

  // ---- Algorithm 7.3 ----
  void connect(int id, double threshold) {
    // One neighbour query serves both the K nearest and, beyond the thesis, the search for the
    // nearest node of x_i's and of x_f's components among the end_neighbours nearest.
    const int wanted = p_.connect_to_ends ? std::max(p_.neighbours, p_.end_neighbours) : p_.neighbours;
    std::vector<int> near;
    nn_.nearestK(id, static_cast<std::size_t>(wanted) + 1, near);
    struct Candidate {
      double dist;
      int node;
      bool forced;  ///< tried beyond the distance threshold
    };
    std::vector<Candidate> cand;
    const auto add = [&](int n, bool forced) {
      const auto it = std::find_if(cand.begin(), cand.end(), [&](const Candidate& c) { return c.node == n; });
      if (it != cand.end()) it->forced = it->forced || forced;
      else cand.push_back({(nodes_[n].u - nodes_[id].u).norm(), n, forced});
    };
    for (std::size_t k = 0; k < near.size() && k <= static_cast<std::size_t>(p_.neighbours); ++k)
      if (near[k] != id) add(near[k], false);
    // Samples inside the hypercube B_a(x_i^a) (or B_a(x_f^a)) always try x_i (x_f).
    const auto inside = [&](int end) {
      return (nodes_[id].u.head(HandArmSpace::kArm) - nodes_[end].u.head(HandArmSpace::kArm)).cwiseAbs().maxCoeff() <= rho_b_ + 1e-12;
    };
    const double cube = nodes_[id].cube;
    if (cube == 0.0 || inside(0)) add(0, true);
    if (cube == 1.0 || inside(1)) add(1, true);
    if (p_.connect_to_ends) {
      for (const int end : {0, 1}) {
        const int ce = find(end);
        const auto it = std::find_if(near.begin(), near.end(), [&](int n) { return n != id && find(n) == ce; });
        if (it != near.end()) add(*it, true);
      }
    }
    std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) {
      return a.dist != b.dist ? a.dist < b.dist : a.node < b.node;
    });
    for (const Candidate& c : cand) {
      if (beaten()) return;
      if (!c.forced && c.dist > threshold) continue;
      if (find(c.node) == find(id)) continue;
      ++stats_->connection_attempts;
      if (!thumb_ranges_meet(id, c.node)) {
        ++stats_->thumb_range_rejections;
        continue;
      }
      ManhattanOrder order;
      if (space_.manhattan_valid(nodes_[c.node].u, nodes_[id].u, &order, p_.lazy_edge_points))
        add_edge(c.node, id, order, p_.lazy_edge_points < 0);
      else
        ++stats_->motion_rejections;
    }
  }

  std::vector<int> astar(int from, int to) const {
    const std::size_t n = nodes_.size();
    std::vector<double> g(n, std::numeric_limits<double>::infinity());
    std::vector<int> prev(n, -1);
    std::vector<char> closed(n, 0);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    g[from] = 0;
    open.emplace((nodes_[from].u - nodes_[to].u).norm(), from);
    while (!open.empty()) {
      const int v = open.top().second;
      open.pop();
      if (closed[v]) continue;
      closed[v] = 1;
      if (v == to) break;
      for (int ei : adjacency_[v]) {
        const Edge& e = edges_[ei];
        if (!e.alive) continue;
        const int w = e.a == v ? e.b : e.a;
        const double ng = g[v] + e.cost;
        if (ng < g[w]) {
          g[w] = ng;
          prev[w] = v;
          open.emplace(ng + (nodes_[w].u - nodes_[to].u).norm(), w);
        }
      }
    }
    std::vector<int> path;
    if (prev[to] < 0 && to != from) return path;
    for (int v = to; v >= 0; v = prev[v]) path.insert(path.begin(), v);
    return path;
  }

  int edge_between(int a, int b) const {
    for (int ei : adjacency_[a]) {
      const Edge& e = edges_[ei];
      if (e.alive && ((e.a == a && e.b == b) || (e.a == b && e.b == a))) return ei;
    }
    return -1;
  }

  std::vector<Configuration> to_configurations(const std::vector<Eigen::VectorXd>& us) const {
    std::vector<Configuration> out;
    for (const auto& u : us) out.push_back(space_.from_unit(u));
    out.front() = problem_.start;  // exactly the requested endpoints
    out.back() = problem_.goal;
    return out;
  }

  PathCheck recheck(const std::vector<Configuration>& path) const {
    return check_path(space_.arm(), space_.hand(), space_.model(), path, problem_.start, problem_.goal,
                      recheck_options(p_.steps, p_.check_factor));
  }

  /// Lazy edges: checks the A* path's coarse-only edges at full resolution, from e.a to e.b as
  /// connect() did. All of them are refined together, in rounds that double the points checked
  /// per segment (in each segment's bisection order), so that a colliding edge is found before
  /// the others are checked in full. An edge whose order collides gets the other Manhattan
  /// order, checked in full; if that collides too, the edge is removed and the result is false.
  bool verify_path_edges(const std::vector<int>& nodes, PlanStats& st) {
    std::vector<int> open;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      const int ei = edge_between(nodes[i], nodes[i + 1]);
      if (!edges_[ei].verified) open.push_back(ei);
    }
    while (!open.empty()) {
      std::vector<int> still;
      for (const int ei : open) {
        Edge& e = edges_[ei];
        const Eigen::VectorXd& a = nodes_[e.a].u;
        const Eigen::VectorXd& b = nodes_[e.b].u;
        const int next = std::max(1, 2 * e.checked);
        bool complete = false;
        if (space_.manhattan_points_valid(a, b, e.order, e.checked, next, &complete)) {
          e.checked = next;
          if (complete) e.verified = true;
          else still.push_back(ei);
          continue;
        }
        const ManhattanOrder other = e.order == ManhattanOrder::kFingersFirst ? ManhattanOrder::kThumbFirst : ManhattanOrder::kFingersFirst;
        if (e.order != ManhattanOrder::kStraight && space_.valid(space_.manhattan_middle(a, b, other)) &&
            space_.manhattan_points_valid(a, b, other, 0, -1)) {
          e.order = other;
          e.verified = true;
          continue;
        }
        e.alive = false;
        st.lazy_edges_rejected++;
        rebuild_components();
        return false;
      }
      open = std::move(still);
    }
    return true;
  }

  /// The A* path `nodes` smoothed by OMPL's simplifier whose motions are checked at
  /// `max_points` (as MotionMemo::max_points), with its Manhattan corners; empty when a motion
  /// has no valid order or the result fails the re-check.
  std::optional<std::vector<Configuration>> smoothed(const std::vector<int>& nodes, int max_points, PlanStats& st) {
    const auto ts = Clock::now();
    og::PathGeometric g(si_);
    for (int v : nodes) {
      ob::State* s = si_->allocState();
      set_state(s, nodes_[v].u);
      g.append(s);
      si_->freeState(s);
    }
    memo_.valid.clear();
    SeededSimplifier(si_, p_.seed, 1u).smooth(g, memo_, max_points);
    std::vector<Eigen::VectorXd> vs;
    for (std::size_t i = 0; i < g.getStateCount(); ++i) vs.push_back(state_vector(g.getState(static_cast<unsigned>(i)), space_.dims()));
    vs.front() = nodes_[0].u;
    vs.back() = nodes_[1].u;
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

  /// FINDPATH: A*, smoothing, re-check. Empty when a roadmap edge failed the full-resolution
  /// check or the re-check (it is then removed).
  std::optional<std::vector<Configuration>> find_path(PlanStats& st, Clock::time_point t0) {
    const std::vector<int> nodes = astar(0, 1);
    st.path_nodes = static_cast<int>(nodes.size());
    if (!verify_path_edges(nodes, st)) return std::nullopt;
    st.solution_seconds = elapsed(t0);
    // The roadmap path with its Manhattan corners.
    std::vector<Eigen::VectorXd> raw{nodes_[nodes[0]].u};
    std::vector<int> segment_edge;  // edge of each raw segment
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      const int ei = edge_between(nodes[i], nodes[i + 1]);
      const Edge& e = edges_[ei];
      const Eigen::VectorXd& a = nodes_[nodes[i]].u;
      const Eigen::VectorXd& b = nodes_[nodes[i + 1]].u;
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
      if (auto sp = smoothed(nodes, p_.smoothing_points, st)) return sp;
      if (p_.smoothing_points >= 0) {
        ++st.lazy_smoothing_rejected;
        if (auto sp = smoothed(nodes, -1, st)) return sp;
      }
    }
    const PathCheck chk = recheck(path);
    if (chk.ok) return path;
    if (chk.failing_segment >= 0 && chk.failing_segment < static_cast<int>(segment_edge.size())) {
      edges_[segment_edge[chk.failing_segment]].alive = false;
    } else {
      // Not a collision (should not happen): drop every edge of the path.
      for (int ei : segment_edge) edges_[ei].alive = false;
    }
    st.edges_rejected_on_recheck++;
    rebuild_components();
    return std::nullopt;
  }

  /// `from` with its arm moved so that the palm is at T_world_palm: the IK solution nearest
  /// `from`'s arm; none if no solution is within the joint limits.
  std::optional<Eigen::VectorXd> with_palm_at(const Eigen::Isometry3d& T_world_palm, const Eigen::VectorXd& from) const {
    const auto arm = nearest_ik(T_world_palm, from);
    if (!arm) return std::nullopt;
    Eigen::VectorXd u = from;
    u.head(HandArmSpace::kArm) = *arm;
    return u;
  }

  /// Is x_f's hand caged (PlannerParameters::lift_cage_mm): does its palm, carried that far
  /// back along its -x with x_f's hand, collide (or the motion there, tested coarsely)? Every
  /// goal is when lift_cage_mm is 0.
  bool goal_caged() const {
    if (p_.lift_cage_mm <= 0.0) return true;
    Eigen::Isometry3d T = palm_world(xf_);
    T.translation() -= p_.lift_cage_mm * T.linear().col(0);
    const auto back = with_palm_at(T, xf_);
    return !back || !space_.valid(*back) || !space_.segment_valid(xf_, *back, p_.lazy_edge_points);
  }

  /// The lift nodes of PlannerParameters::lift_mm: x_i and x_f raised in lift_step_mm steps,
  /// and at each height a transfer between them: the hand opened (flexions at their lower
  /// limits, x_f's thumb base), the arm moved, the hand closed to x_f's. Each raised
  /// configuration is checked as a sample is (the open-hand ones, whose arm is a raised
  /// one's, by their hand's pairs); every motion is
  /// tested as connect() tests an edge (lazy_edge_points); the nodes join the roadmap only when
  /// the transfer is found, so that a scene where it fails keeps the roadmap it would have had.
  /// Only for a caged goal (goal_caged).
  void add_lift_nodes() {
    if (!goal_caged()) return;
    const int nh = space_.dims() - HandArmSpace::kArm;
    const Eigen::VectorXd open = space_.opened(xf_).tail(nh);
    struct Step {
      Eigen::VectorXd u;
      ManhattanOrder order;  ///< of the motion from the chain's previous configuration to u
    };
    const auto motion = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, std::vector<Step>& chain) {
      ManhattanOrder order;
      if (!space_.manhattan_valid(a, b, &order, p_.lazy_edge_points)) return false;
      chain.push_back({b, order});
      return true;
    };
    std::vector<Step> chain[2];  // x_i's raised configurations, x_f's
    const Eigen::Isometry3d palm[2] = {palm_world(xi_), palm_world(xf_)};
    for (double up = p_.lift_step_mm; up <= p_.lift_mm + 1e-9; up += p_.lift_step_mm) {
      for (int e = 0; e < 2; ++e) {
        const Eigen::VectorXd& from = chain[e].empty() ? nodes_[e].u : chain[e].back().u;
        // The motion's test checks its interior only: the raised configuration is a node.
        Eigen::Isometry3d T = palm[e];
        T.translation() += up * Eigen::Vector3d::UnitZ();
        const auto r = with_palm_at(T, from);
        if (!r || !space_.valid(*r) || !motion(from, *r, chain[e])) return;
      }
      // The transfer: hand opened, arm moved, hand closed.
      Eigen::VectorXd h1 = chain[0].back().u;
      h1.tail(nh) = open;
      Eigen::VectorXd h2 = chain[1].back().u;
      h2.tail(nh) = open;
      if (!space_.hand_valid(h1) || !space_.hand_valid(h2)) continue;
      std::vector<Step> transfer;
      if (!motion(chain[0].back().u, h1, transfer) || !motion(h1, h2, transfer) || !motion(h2, chain[1].back().u, transfer)) continue;
      stats_->lift_mm = up;
      // x_i, its chain, the transfer's two open-hand configurations, x_f's chain reversed, x_f.
      const bool full = p_.lazy_edge_points < 0;
      const auto node = [&](const Eigen::VectorXd& u) {
        Node n;
        n.u = u;
        return add_node(n);
      };
      int prev = 0;
      const auto append = [&](const Step& s) {
        const int id = node(s.u);
        add_edge(prev, id, s.order, full);
        prev = id;
      };
      for (const Step& s : chain[0]) append(s);
      append(transfer[0]);
      append(transfer[1]);
      // x_f's chain was tested upwards (from x_f); its edges keep that direction.
      std::vector<int> ids;
      for (const Step& s : chain[1]) ids.push_back(node(s.u));
      add_edge(prev, ids.back(), transfer[2].order, full);
      for (std::size_t k = ids.size(); k-- > 0;) add_edge(k == 0 ? 1 : ids[k - 1], ids[k], chain[1][k].order, full);
      return;
    }
  }

  PlanResult search(Clock::time_point t0) {
    PlanResult res;
    PlanStats& st = res.stats;
    stats_ = &st;
    si_ = space_.space_information(true, &memo_);
    xi_ = space_.to_unit(problem_.start);
    xf_ = space_.to_unit(problem_.goal);
    for (const auto* u : {&xi_, &xf_})
      if ((u->array() < -1e-9).any() || (u->array() > 1 + 1e-9).any()) {
        res.reason = std::string(u == &xi_ ? "the start" : "the goal") + " is outside the joint limits";
        return res;
      }
    xi_ = xi_.cwiseMax(0.0).cwiseMin(1.0);
    xf_ = xf_.cwiseMax(0.0).cwiseMin(1.0);
    if (!space_.valid(xi_)) {
      res.reason = "the start configuration is in collision";
      return res;
    }
    if (!space_.valid(xf_)) {
      res.reason = "the goal configuration is in collision";
      return res;
    }
    if (p_.use_pmds && !pmds_) {
      res.reason = "no principal motion directions given";
      return res;
    }
    // SPHERE's reference frame and point of interest.
    {
      const Eigen::Isometry3d palm_f = palm_world(xf_);
      reference_ = palm_f.linear();
      interest_ = problem_.interest_point_world ? *problem_.interest_point_world
                                                : Eigen::Vector3d(palm_f.translation() + 100.0 * palm_f.linear().col(0));
    }
    Node ni;
    ni.u = xi_;
    add_node(ni);
    Node nf;
    nf.u = xf_;
    add_node(nf);
    const double threshold = (xi_ - xf_).norm();
    // VANDERCORPUT: the hypercube centres, a fixed grid of 2^max_cubes_log2 intervals (so that
    // d_i and d_f stay on it) in Van der Corput order.
    std::vector<double> D{0.0, 1.0};
    for (unsigned long i = 1; i < (1ul << p_.max_cubes_log2); ++i) D.push_back(van_der_corput(i));

    long& c = c_;
    deadline_ = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(p_.max_seconds));
    const auto try_finish = [&]() -> bool {
      if (find(0) != find(1)) return false;
      if (race_) race_->claim(index_, c);
      while (find(0) == find(1)) {
        if (auto path = find_path(st, t0)) {
          res.waypoints = std::move(*path);
          res.solved = true;
          if (race_) race_->finish(index_);
          return true;
        }
      }
      if (race_) race_->withdraw(index_);
      return false;
    };
    // The direct motion first.
    {
      ManhattanOrder order;
      if (space_.manhattan_valid(xi_, xf_, &order, p_.lazy_edge_points)) add_edge(0, 1, order, p_.lazy_edge_points < 0);
      if (try_finish()) return res;
    }
    if (p_.lift_mm > 0.0) {
      add_lift_nodes();
      if (try_finish()) return res;
    }

    double di = 0.0, df = 1.0;
    bool overlap = false;
    unsigned long visit = 0;
    const auto update_sequence = [&]() {
      di = 0.0;
      df = 1.0;
      const int ci = find(0), cf = find(1);
      for (const Node& n : nodes_) {
        if (n.cube < 0) continue;
        const int cn = find(static_cast<int>(&n - nodes_.data()));
        if (cn == ci) di = std::max(di, n.cube);
        if (cn == cf) df = std::min(df, n.cube);
      }
      overlap = di >= df;
      if (overlap) {  // the components overlap along the segment: the bridge may be anywhere
        di = 0.0;
        df = 1.0;
      }
    };
    for (long k = 1; c < p_.samples; ++k) {
      st.iterations = k;
      const double scale = std::pow(p_.growth, static_cast<double>(k - 1));
      const double rho_b = std::min(0.5, p_.rho_a * scale);
      const double rho_x = std::min(p_.rho_x_max_mm, p_.rho_x_mm * scale);
      const double rho_alpha = std::min(std::numbers::pi, p_.rho_alpha_rad * scale);
      st.final_rho = rho_b;
      rho_b_ = rho_b;
      // One iteration draws at least D's size of samples: passes over D (restricted to
      // [d_i, d_f]) repeat until then, so the boxes grow with the samples drawn, not with how
      // narrow [d_i, d_f] has become.
      std::vector<double> pass;
      const std::size_t wanted = D.size();
      long visited = 0;
      for (std::size_t q = 0; q < 64 * wanted && pass.size() < wanted; ++q) {
        const double d = D[q % D.size()];
        if (d >= di - 1e-12 && d <= df + 1e-12) pass.push_back(d);
      }
      for (double d : pass) {
        if (c >= p_.samples) break;
        if (beaten()) {
          res.reason = kBeaten;
          return res;
        }
        if (elapsed(t0) > p_.max_seconds) {
          res.reason = "time limit of " + grammar::format_number(p_.max_seconds) + " s reached" + progress(di, df);
          return res;
        }
        if (d < di - 1e-12 || d > df + 1e-12) continue;  // UPDATESEQUENCE
        st.hypercubes++;
        visited++;
        // Beyond the thesis: once x_i's and x_f's components reach past each other along the
        // segment, more samples along it rarely bridge them; every other visit then expands the
        // smaller of the two instead (the expansion step of Kavraki et al.'s PRM): the same
        // hypercube and hand box, centred on one of its nodes.
        Eigen::VectorXd hand_centre = segment_point(d);
        Eigen::VectorXd arm_base = hand_centre.head(HandArmSpace::kArm);
        double cube = d;
        const bool expansion = p_.expand_ends && overlap && (visit++ % 2 == 1);
        if (expansion) {
          const int c0 = find(0), c1 = find(1);
          std::vector<int> members0, members1;
          for (int i = 0; i < static_cast<int>(nodes_.size()); ++i) {
            const int ci = find(i);
            if (ci == c0) members0.push_back(i);
            else if (ci == c1) members1.push_back(i);
          }
          const std::vector<int>& smaller = members1.size() < members0.size() ? members1 : members0;
          const int pick = smaller[std::uniform_int_distribution<std::size_t>(0, smaller.size() - 1)(rng_)];
          arm_base = nodes_[pick].u.head(HandArmSpace::kArm);
          hand_centre = nodes_[pick].u;
          cube = -1.0;  // not on the segment's sequence
          st.expansions++;
        }
        std::optional<Eigen::VectorXd> x;
        int used = 0;
        for (int a = 0; a < p_.n_a && !x; ++a) {
          const auto arm = expansion ? sample_arm(arm_base, std::min(rho_b, p_.expand_rho), 0.0, 0.0, st, true)
                                     : sample_arm(arm_base, rho_b, rho_x, rho_alpha, st, p_.strategy == ArmStrategy::kLinear);
          if (!arm) {
            if (p_.strategy == ArmStrategy::kSphere && !expansion) break;  // NoIKSolution: NULL
            continue;
          }
          Eigen::VectorXd probe = xf_;
          probe.head(HandArmSpace::kArm) = *arm;
          if (!space_.arm_valid(probe)) continue;
          x = sample_hand(*arm, hand_centre, st, &used);
        }
        ++c;
        if (!x) continue;  // NULL
        Node n;
        n.u = *x;
        n.cube = cube;
        const int id = add_node(n);
        st.pmds_used[used]++;
        connect(id, threshold);
        if (beaten_) {
          res.reason = kBeaten;
          return res;
        }
        if (try_finish()) return res;
        update_sequence();
      }
      if (visited == 0) {  // no centre of this D falls in [d_i, d_f]: sample the whole segment
        di = 0.0;
        df = 1.0;
      }
    }
    res.reason = "sample limit N = " + std::to_string(p_.samples) + " reached" + progress(di, df);
    return res;
  }

  const HandArmSpace& space_;
  const MotionDirections* pmds_;
  const ApproachProblem& problem_;
  PlannerParameters p_;
  std::mt19937_64 rng_;
  ArmIk ik_;
  MotionMemo memo_;  ///< the smoother's valid motions (declared before si_, which refers to it)
  ob::SpaceInformationPtr si_;
  Eigen::VectorXd xi_, xf_;
  double rho_b_ = 0.0;
  PlanStats* stats_ = nullptr;
  Eigen::Matrix3d reference_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d interest_ = Eigen::Vector3d::Zero();
  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> adjacency_;
  std::vector<int> parent_;
  ompl::NearestNeighborsGNAT<int> nn_;
  Race* race_ = nullptr;
  int index_ = 0;
  long c_ = 2;  ///< c of Alg. 7.4: samples drawn, failed ones included
  bool beaten_ = false;
  const std::function<void()>* launch_ = nullptr;  ///< instance 0's, until called: starts the others
  Clock::time_point deadline_;
  static constexpr const char* kBeaten = "stopped: another instance found a path after fewer samples";

  /// In a portfolio: has another instance won (Race::may_continue)? Waits while one checks a
  /// path that would.
  bool beaten() {
    if (!race_) return false;
    if (launch_ && c_ >= p_.solo_draws) {
      (*launch_)();
      launch_ = nullptr;
    }
    if (!beaten_) beaten_ = !race_->may_continue(index_, c_, deadline_);
    return beaten_;
  }
};

}  // namespace

unsigned instance_seed(unsigned seed, int k) {
  if (k == 0) return seed;
  std::uint64_t z = (static_cast<std::uint64_t>(seed) << 32) + static_cast<std::uint64_t>(k) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return static_cast<unsigned>(z ^ (z >> 31));
}

Eigen::Isometry3d wrist_constraint_frame(const Eigen::Vector3d& origin, double alpha, const Eigen::Vector3d& point,
                                         const Eigen::Matrix3d& reference) {
  Eigen::Vector3d r = point - origin;
  const double len = r.norm();
  r = len > 1e-12 ? Eigen::Vector3d(r / len) : Eigen::Vector3d(reference.col(0));
  const Eigen::Vector3d u = reference.col(0);
  Eigen::Vector3d n = u.cross(r);                                 // Eq. 6.2
  const double beta = std::atan2(n.norm(), u.dot(r));
  if (n.norm() < 1e-12) n = std::abs(beta) > 1.0 ? Eigen::Vector3d(reference.col(2)) : Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d R1 = Eigen::AngleAxisd(beta, n.normalized()).toRotationMatrix();  // Eq. 6.1
  const Eigen::Matrix3d R2 = Eigen::AngleAxisd(alpha, r).toRotationMatrix();             // Eq. 6.3
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();                                    // Eq. 6.4
  T.linear() = R2 * R1 * reference;
  T.translation() = origin;
  return T;
}

double wrist_constraint_alpha(const Eigen::Isometry3d& palm, const Eigen::Vector3d& point, const Eigen::Matrix3d& reference) {
  const Eigen::Isometry3d zero = wrist_constraint_frame(palm.translation(), 0.0, point, reference);
  const Eigen::Vector3d r = zero.linear().col(0);
  const Eigen::Vector3d v0 = zero.linear().col(1);
  Eigen::Vector3d v = palm.linear().col(1);
  v -= r * r.dot(v);
  if (v.norm() < 1e-12) return 0.0;
  return std::atan2(r.dot(v0.cross(v)), v0.dot(v));
}

PlanResult plan_approach(const HandArmSpace& space, const MotionDirections* pmds, const ApproachProblem& problem,
                         const PlannerParameters& parameters) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const int n = std::max(1, parameters.instances);
  const auto t0 = Clock::now();
  Race race(n);
  std::vector<PlanResult> results = run_instances(
      n,
      [&](int k, const std::function<void()>& launch) {
        const HandArmSpace own = space;  // its own check counter
        PlannerParameters p = parameters;
        p.seed = instance_seed(parameters.seed, k);
        if (n == 1) return Planner(own, pmds, problem, p).run(t0);  // nothing to race
        return Planner(own, pmds, problem, p, &race, k, k == 0 ? &launch : nullptr).run(t0);
      },
      [&](int k) { race.finish(k); },  // a claim it left must not hold the others
      Launch::kByInstance0);
  int best = -1;
  for (int k = 0; k < n; ++k)
    if (results[static_cast<std::size_t>(k)].solved && (best < 0 || race.samples_of(k) < race.samples_of(best))) best = k;
  return portfolio_result(results, best < 0 ? 0 : best, t0);
}

}  // namespace taskgrasp::planner
