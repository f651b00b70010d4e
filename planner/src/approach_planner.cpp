#include "taskgrasp/planner/approach_planner.h"

#include "taskgrasp/grammar/expression.h"
#include "hand_arm_sampling.h"
#include "lift.h"
#include "palm_ik.h"
#include "path_finder.h"
#include "portfolio.h"
#include "race.h"
#include "roadmap.h"

#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>

namespace taskgrasp::planner {
namespace {

// How far along the start-goal segment the roadmap got, for a failure's reason: the part
// joined to the start reaches d_i, the part joined to the goal reaches back to d_f.
// When the two parts have passed each other along the segment (`overlap`), d_i and d_f no
// longer say how far they got: say that instead.
std::string progress(double d_i, double d_f, bool overlap, std::size_t nodes) {
  char b[160];
  if (overlap)
    std::snprintf(b, sizeof b, "; the roadmap's parts joined to the start and to the goal reach past each other along the way (%zu nodes) but do not meet", nodes);
  else if (d_i <= 0.005 && d_f >= 0.995)
    std::snprintf(b, sizeof b, "; the roadmap grew from neither the start nor the goal along the way (%zu nodes)", nodes);
  else
    std::snprintf(b, sizeof b, "; the roadmap joins the start up to %.0f%% of the way and the goal from %.0f%%", 100 * d_i, 100 * d_f);
  return b;
}

using Clock = std::chrono::steady_clock;

/// One instance of Algorithm 7.4: the search loop (ADJUSTSIZE, UPDATESEQUENCE, the expansions)
/// and CONNECTSAMPLE with its thumb-range test, over a Roadmap (roadmap.h); it draws with
/// hand_arm_sampling.h, adds the lift nodes of lift.h, ends with FINDPATH (path_finder.h) and,
/// in a portfolio, races the other instances through a Race (race.h).
class Planner {
 public:
  Planner(const HandArmSpace& space, const MotionDirections* pmds, const ApproachProblem& problem, const PlannerParameters& p,
          Race* race = nullptr, int index = 0, const std::function<void()>* launch = nullptr)
      : space_(space), pmds_(pmds), problem_(problem), p_(p), rng_(p.seed), palm_(space, problem.world_base),
        roadmap_(space.thumb_index(), p.lazy_edge_points), race_(race), index_(index), launch_(launch) {}

  PlanResult run(Clock::time_point t0 = Clock::now()) {
    space_.reset_checks();
    PlanResult res = search(t0);
    res.stats.draws = c_;
    res.stats.collision_checks = space_.checks();  // seconds: the portfolio's (portfolio_result)
    res.stats.prm_nodes = static_cast<long>(roadmap_.nodes().size());
    const std::vector<Roadmap::Edge>& edges = roadmap_.edges();
    res.stats.prm_edges = std::count_if(edges.begin(), edges.end(), [](const Roadmap::Edge& e) { return e.alive; });
    return res;
  }

 private:
  double elapsed(Clock::time_point t0) const { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  /// Extends node n's thumb range one step up (dir > 0) or down; false when blocked. The node
  /// is valid, so its arm is free: the hand pairs decide (hand_valid).
  bool extend_thumb(int id, int dir) {
    Roadmap::Node& n = roadmap_.node(id);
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
    if (roadmap_.node(a).u(t) > roadmap_.node(b).u(t)) std::swap(lo, hi);
    while (roadmap_.node(lo).up < roadmap_.node(hi).down) {
      const bool up = extend_thumb(lo, +1);
      const bool down = roadmap_.node(lo).up < roadmap_.node(hi).down && extend_thumb(hi, -1);
      if (!up && !down) return roadmap_.node(lo).up >= roadmap_.node(hi).down;
    }
    return true;
  }

  /// The point d of the segment x_i -> x_f (all coordinates; its head is the arm's).
  Eigen::VectorXd segment_point(double d) const { return xi_ + d * (xf_ - xi_); }

  // ---- Algorithm 7.3 ----
  void connect(int id, double threshold) {
    // One neighbour query serves both the K nearest and, beyond the thesis, the search for the
    // nearest node of x_i's and of x_f's components among the end_neighbours nearest.
    const int wanted = p_.connect_to_ends ? std::max(p_.neighbours, p_.end_neighbours) : p_.neighbours;
    std::vector<int> near;
    roadmap_.nearest(id, static_cast<std::size_t>(wanted) + 1, near);
    struct Candidate {
      double dist;
      int node;
      bool forced;  ///< tried beyond the distance threshold
    };
    std::vector<Candidate> cand;
    const auto add = [&](int n, bool forced) {
      const auto it = std::find_if(cand.begin(), cand.end(), [&](const Candidate& c) { return c.node == n; });
      if (it != cand.end()) it->forced = it->forced || forced;
      else cand.push_back({(roadmap_.node(n).u - roadmap_.node(id).u).norm(), n, forced});
    };
    for (std::size_t k = 0; k < near.size() && k <= static_cast<std::size_t>(p_.neighbours); ++k)
      if (near[k] != id) add(near[k], false);
    // Samples inside the hypercube B_a(x_i^a) (or B_a(x_f^a)) always try x_i (x_f).
    const auto inside = [&](int end) {
      return (roadmap_.node(id).u.head(HandArmSpace::kArm) - roadmap_.node(end).u.head(HandArmSpace::kArm)).cwiseAbs().maxCoeff() <=
             rho_b_ + 1e-12;
    };
    const double cube = roadmap_.node(id).cube;
    if (cube == 0.0 || inside(0)) add(0, true);
    if (cube == 1.0 || inside(1)) add(1, true);
    if (p_.connect_to_ends) {
      for (const int end : {0, 1}) {
        const int ce = roadmap_.component(end);
        const auto it = std::find_if(near.begin(), near.end(), [&](int n) { return n != id && roadmap_.component(n) == ce; });
        if (it != near.end()) add(*it, true);
      }
    }
    std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) {
      return a.dist != b.dist ? a.dist < b.dist : a.node < b.node;
    });
    for (const Candidate& c : cand) {
      if (beaten()) return;
      if (!c.forced && c.dist > threshold) continue;
      if (roadmap_.component(c.node) == roadmap_.component(id)) continue;
      ++stats_->connection_attempts;
      if (!thumb_ranges_meet(id, c.node)) {
        ++stats_->thumb_range_rejections;
        continue;
      }
      ManhattanOrder order;
      if (space_.manhattan_valid(roadmap_.node(c.node).u, roadmap_.node(id).u, &order, p_.lazy_edge_points))
        roadmap_.add_edge(c.node, id, order);
      else
        ++stats_->motion_rejections;
    }
  }

  PlanResult search(Clock::time_point t0) {
    PlanResult res;
    PlanStats& st = res.stats;
    stats_ = &st;
    PathFinder paths(space_, problem_, p_);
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
    const SphereFrame sphere = sphere_frame(palm_, problem_, xf_);
    Roadmap::Node ni;
    ni.u = xi_;
    roadmap_.add_node(ni);
    Roadmap::Node nf;
    nf.u = xf_;
    roadmap_.add_node(nf);
    const double threshold = (xi_ - xf_).norm();
    const std::vector<double> D = hypercube_centres(p_.max_cubes_log2);

    long& c = c_;
    deadline_ = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(p_.max_seconds));
    const auto try_finish = [&]() -> bool {
      if (roadmap_.component(0) != roadmap_.component(1)) return false;
      if (race_) race_->claim(index_, c);
      while (roadmap_.component(0) == roadmap_.component(1)) {
        if (auto path = paths.find_path(roadmap_, st, t0)) {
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
      if (space_.manhattan_valid(xi_, xf_, &order, p_.lazy_edge_points)) roadmap_.add_edge(0, 1, order);
      if (try_finish()) return res;
    }
    if (p_.lift_mm > 0.0) {
      add_lift_nodes(roadmap_, xi_, xf_, space_, palm_, p_, st);
      if (try_finish()) return res;
    }

    double di = 0.0, df = 1.0;
    bool overlap = false;
    unsigned long visit = 0;
    const auto update_sequence = [&]() {
      di = 0.0;
      df = 1.0;
      const int ci = roadmap_.component(0), cf = roadmap_.component(1);
      for (const Roadmap::Node& n : roadmap_.nodes()) {
        if (n.cube < 0) continue;
        const int cn = roadmap_.component(static_cast<int>(&n - roadmap_.nodes().data()));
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
      const std::vector<double> pass = iteration_centres(D, di, df);
      long visited = 0;
      for (double d : pass) {
        if (c >= p_.samples) break;
        if (beaten()) {
          res.reason = kBeaten;
          return res;
        }
        if (elapsed(t0) > p_.max_seconds) {
          res.reason = "time limit of " + grammar::format_number(p_.max_seconds) + " s reached" + progress(di, df, overlap, roadmap_.nodes().size());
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
          const int c0 = roadmap_.component(0), c1 = roadmap_.component(1);
          std::vector<int> members0, members1;
          for (int i = 0; i < static_cast<int>(roadmap_.nodes().size()); ++i) {
            const int ci = roadmap_.component(i);
            if (ci == c0) members0.push_back(i);
            else if (ci == c1) members1.push_back(i);
          }
          const std::vector<int>& smaller = members1.size() < members0.size() ? members1 : members0;
          const int pick = smaller[std::uniform_int_distribution<std::size_t>(0, smaller.size() - 1)(rng_)];
          arm_base = roadmap_.node(pick).u.head(HandArmSpace::kArm);
          hand_centre = roadmap_.node(pick).u;
          cube = -1.0;  // not on the segment's sequence
          st.expansions++;
        }
        std::optional<Eigen::VectorXd> x;
        int used = 0;
        for (int a = 0; a < p_.n_a && !x; ++a) {
          const auto arm = expansion ? sample_arm(arm_base, std::min(rho_b, p_.expand_rho), 0.0, 0.0, true, palm_, sphere, rng_, st)
                                     : sample_arm(arm_base, rho_b, rho_x, rho_alpha, p_.strategy == ArmStrategy::kLinear, palm_,
                                                  sphere, rng_, st);
          if (!arm) {
            if (p_.strategy == ArmStrategy::kSphere && !expansion) break;  // NoIKSolution: NULL
            continue;
          }
          Eigen::VectorXd probe = xf_;
          probe.head(HandArmSpace::kArm) = *arm;
          if (!space_.arm_valid(probe)) continue;
          x = sample_hand(*arm, hand_centre, space_, pmds_, p_, rng_, st, &used);
        }
        ++c;
        if (!x) continue;  // NULL
        Roadmap::Node n;
        n.u = *x;
        n.cube = cube;
        const int id = roadmap_.add_node(n);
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
    res.reason = "sample limit N = " + std::to_string(p_.samples) + " reached" + progress(di, df, overlap, roadmap_.nodes().size());
    return res;
  }

  const HandArmSpace& space_;
  const MotionDirections* pmds_;
  const ApproachProblem& problem_;
  PlannerParameters p_;
  std::mt19937_64 rng_;
  PalmIk palm_;
  Roadmap roadmap_;
  Eigen::VectorXd xi_, xf_;
  double rho_b_ = 0.0;
  PlanStats* stats_ = nullptr;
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

void set_ompl_logging(OmplLogging level) {
  ompl::msg::setLogLevel(level == OmplLogging::kErrors ? ompl::msg::LOG_ERROR : ompl::msg::LOG_WARN);
}

PlanResult plan_approach(const HandArmSpace& space, const MotionDirections* pmds, const ApproachProblem& problem,
                         const PlannerParameters& parameters) {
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
