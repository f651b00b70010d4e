#include "taskgrasp/planner/path_check.h"

#include "taskgrasp/compiler/kinematics.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace taskgrasp::planner {
namespace {

double angle(const Configuration& x, const std::string& name) {
  const auto it = x.hand_rad.find(name);
  return it == x.hand_rad.end() ? 0.0 : it->second;
}

}  // namespace

PathCheck check_path(const ArmModel& arm, const grammar::HandSpec& hand, const CollisionModel& model,
                     const std::vector<Configuration>& path, const Configuration& start, const Configuration& goal,
                     const PathCheckOptions& options) {
  PathCheck out;
  if (path.size() < 2) {
    out.problem = "a path needs at least two waypoints";
    return out;
  }
  const std::set<std::string> followers = compiler::coupled_followers(hand);
  std::map<std::string, grammar::Range> limits;
  for (const auto& j : hand.joints)
    for (const auto& a : j.angles)
      if (!followers.count(a.name) && a.limited) limits[a.name] = a.limits;
  std::set<std::string> names;
  for (const auto& x : {start, goal})
    for (const auto& [n, v] : x.hand_rad)
      if (!followers.count(n)) names.insert(n);
  for (const auto& x : path)
    for (const auto& [n, v] : x.hand_rad)
      if (!followers.count(n)) names.insert(n);

  const auto differs = [&](const Configuration& a, const Configuration& b) {
    for (std::size_t k = 0; k < kArmJoints; ++k)
      if (std::abs(a.arm_rad[k] - b.arm_rad[k]) > options.endpoint_tolerance_rad) return "arm joint " + arm.joints()[k].name;
    for (const auto& n : names)
      if (std::abs(angle(a, n) - angle(b, n)) > options.endpoint_tolerance_rad) return "hand angle " + n;
    return std::string();
  };
  if (const std::string d = differs(path.front(), start); !d.empty()) {
    out.problem = "the path does not start at the requested configuration (" + d + ")";
    return out;
  }
  if (const std::string d = differs(path.back(), goal); !d.empty()) {
    out.problem = "the path does not end at the requested configuration (" + d + ")";
    return out;
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!arm.within_limits(path[i].arm_rad, options.limit_tolerance_rad)) {
      out.problem = "waypoint " + std::to_string(i) + " is outside the arm's joint limits";
      return out;
    }
    for (const auto& [n, r] : limits) {
      const double v = angle(path[i], n);
      if (v < r.lo - options.limit_tolerance_rad || v > r.hi + options.limit_tolerance_rad) {
        out.problem = "waypoint " + std::to_string(i) + ": hand angle " + n + " is outside its limits";
        return out;
      }
    }
  }
  // Every configuration to check, in path order: (segment, t). Interpolated in the model's
  // order (JointVector), the same values as by name: a hand angle missing from a waypoint is 0,
  // and followers are recomputed from their leaders.
  struct Sample {
    int segment;
    double t;
  };
  std::vector<Sample> samples;
  std::vector<JointVector> ends;
  for (const auto& x : path) ends.push_back(model.joint_vector(x));
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Configuration& a = path[i];
    const Configuration& b = path[i + 1];
    double steps = 0.0;
    for (std::size_t k = 0; k < kArmJoints; ++k) steps = std::max(steps, std::abs(b.arm_rad[k] - a.arm_rad[k]) / options.arm_step_rad);
    for (const auto& n : names) steps = std::max(steps, std::abs(angle(b, n) - angle(a, n)) / options.hand_step_rad);
    const int count = std::max(1, static_cast<int>(std::ceil(steps)));
    for (int s = (i == 0 ? 0 : 1); s <= count; ++s) samples.push_back({static_cast<int>(i), static_cast<double>(s) / count});
  }
  // Sample s's configuration into x (whose buffers each thread reuses).
  const auto fill = [&](const Sample& s, JointVector& x) {
    const JointVector& va = ends[static_cast<std::size_t>(s.segment)];
    const JointVector& vb = ends[static_cast<std::size_t>(s.segment) + 1];
    x.hand_rad.resize(va.hand_rad.size());
    for (std::size_t k = 0; k < kArmJoints; ++k) x.arm_rad[k] = va.arm_rad[k] + s.t * (vb.arm_rad[k] - va.arm_rad[k]);
    for (std::size_t k = 0; k < x.hand_rad.size(); ++k) x.hand_rad[k] = va.hand_rad[k] + s.t * (vb.hand_rad[k] - va.hand_rad[k]);
  };
  // Blocks in path order, handed out one at a time; a thread stops once a collision is known
  // before its next block. The first collision in path order is the answer.
  constexpr std::size_t kBlock = 16;
  const std::size_t n = samples.size();
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::atomic<std::size_t> next_block{0};
  std::atomic<std::size_t> first_hit{n};
  const auto work = [&] {
    JointVector x;
    for (std::size_t blk; (blk = next_block.fetch_add(1)) < blocks;) {
      const std::size_t lo = blk * kBlock, hi = std::min(n, lo + kBlock);
      if (lo >= first_hit.load()) return;
      for (std::size_t k = lo; k < hi && k < first_hit.load(); ++k) {
        fill(samples[k], x);
        if (!model.in_collision(x)) continue;
        for (std::size_t seen = first_hit.load(); k < seen && !first_hit.compare_exchange_weak(seen, k);) {
        }
        break;
      }
    }
  };
  int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(1, blocks)));
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  const std::size_t hit = first_hit.load();
  out.configurations = static_cast<long>(std::min(n, hit + 1));
  if (hit < n) {
    JointVector x;
    fill(samples[hit], x);
    Configuration named;
    named.arm_rad = x.arm_rad;
    for (std::size_t k = 0; k < x.hand_rad.size(); ++k) named.hand_rad[model.hand_angle_names()[k]] = x.hand_rad[k];
    const auto pairs = model.colliding_pairs(named);
    std::ostringstream m;
    m << "segment " << samples[hit].segment << " collides at t = " << samples[hit].t;
    if (!pairs.empty()) m << " (" << pairs.front().first << " / " << pairs.front().second << ")";
    out.problem = m.str();
    out.failing_segment = samples[hit].segment;
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace taskgrasp::planner
