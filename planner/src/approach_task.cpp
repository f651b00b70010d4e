#include "taskgrasp/planner/approach_task.h"

#include "taskgrasp/planner/arm_ik.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <set>

#ifndef TASKGRASP_POSTURES_DIR
#define TASKGRASP_POSTURES_DIR "specs/postures"
#endif

namespace taskgrasp::planner {
namespace {

using grammar::SpecError;
constexpr double kDeg = std::numbers::pi / 180.0;

YAML::Node parse(const std::string& text, const grammar::SourceLocation& where, const std::string& what) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SpecError(where, "plan." + what + ": " + e.what());
  }
}

double number(const YAML::Node& n, const grammar::SourceLocation& where, const std::string& what) {
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw SpecError(where, "plan." + what + " must be a number");
  }
}

Eigen::Vector3d vec3(const YAML::Node& n, const grammar::SourceLocation& where, const std::string& what) {
  if (!n.IsSequence() || n.size() != 3) throw SpecError(where, "plan." + what + " must be [x, y, z]");
  return {number(n[0], where, what), number(n[1], where, what), number(n[2], where, what)};
}

std::map<std::string, double> hand_angles(const YAML::Node& n, const grammar::HandSpec& hand,
                                          const grammar::SourceLocation& where, const std::string& what) {
  std::map<std::string, double> out;
  const auto names = independent_angles(hand);
  std::map<std::string, grammar::Range> limits;
  for (const auto& j : hand.joints)
    for (const auto& a : j.angles) limits[a.name] = a.limits;
  for (const auto& name : names) out[name] = std::clamp(0.0, limits[name].lo, limits[name].hi);
  if (!n || n.IsNull()) return out;
  if (!n.IsMap()) throw SpecError(where, "plan." + what + ".hand must be a map of angle names to degrees");
  for (const auto& e : n) {
    const std::string k = e.first.as<std::string>();
    if (!limits.count(k)) throw SpecError(where, "plan." + what + ".hand: hand '" + hand.name + "' has no angle '" + k + "'");
    if (std::find(names.begin(), names.end(), k) == names.end()) continue;  // a follower
    const double v = number(e.second, where, what + ".hand." + k) * kDeg;
    const grammar::Range r = limits[k];
    if (v < r.lo - 1e-9 || v > r.hi + 1e-9)
      throw SpecError(where, "plan." + what + ".hand." + k + " is outside its limits");
    out[k] = v;
  }
  return out;
}

ArmAngles arm_angles(const YAML::Node& n, const ArmModel& arm, const grammar::SourceLocation& where, const std::string& what) {
  if (!n.IsSequence() || n.size() != kArmJoints) throw SpecError(where, "plan." + what + ".arm must list 6 joint angles (deg)");
  ArmAngles q{};
  for (std::size_t k = 0; k < kArmJoints; ++k) q[k] = number(n[k], where, what + ".arm") * kDeg;
  if (!arm.within_limits(q, 1e-9)) throw SpecError(where, "plan." + what + ".arm is outside the arm's joint limits");
  return q;
}

Eigen::Isometry3d pose(const YAML::Node& n, const grammar::SourceLocation& where, const std::string& what) {
  if (!n.IsMap()) throw SpecError(where, "plan." + what + " must be {position: [..], rpy: [..]}");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (n["position"]) t.translation() = vec3(n["position"], where, what + ".position");
  if (n["rpy"]) {
    const Eigen::Vector3d r = vec3(n["rpy"], where, what + ".rpy") * kDeg;
    t.linear() = grammar::rotation_from_rpy(r.x(), r.y(), r.z());
  }
  return t;
}

std::string param(const grammar::StageSpec* s, const std::string& k) {
  if (!s) return "";
  const auto it = s->parameters.find(k);
  return it == s->parameters.end() ? "" : it->second;
}

}  // namespace

std::string default_postures_file() { return std::string(TASKGRASP_POSTURES_DIR) + "/sah_free_motion.csv"; }

std::unique_ptr<ApproachSetup> make_approach(const grammar::TaskSpec& task, const std::optional<GraspGoal>& grasp) {
  const grammar::StageSpec* plan = task.stage("plan");
  const grammar::SourceLocation where = plan ? plan->where : task.where;
  if (!task.arm) throw SpecError(where, "the plan stage needs an `arm:`");
  if (!task.scene) throw SpecError(where, "the plan stage needs a `scene:`");
  auto s = std::make_unique<ApproachSetup>(ApproachSetup{ArmModel::from_spec(*task.arm), task.hand, *task.scene, task.object,
                                                          nullptr, nullptr, std::nullopt, "", {}, {}, "", -1});
  s->model = std::make_unique<CollisionModel>(s->arm, s->hand, s->scene, &s->object);
  s->space = std::make_unique<HandArmSpace>(s->arm, s->hand, *s->model);
  s->problem.world_base = to_isometry(s->scene.arm_base);

  PlannerParameters& p = s->parameters;
  const auto num = [&](const std::string& k, double fallback) {
    const std::string v = param(plan, k);
    return v.empty() ? fallback : std::stod(v);
  };
  p.rho_a = num("rho_a", p.rho_a);
  p.neighbours = static_cast<int>(num("neighbours", p.neighbours));
  p.samples = static_cast<long>(num("samples", static_cast<double>(p.samples)));
  p.n_a = static_cast<int>(num("n_a", p.n_a));
  p.n_h = static_cast<int>(num("n_h", p.n_h));
  p.pmds = static_cast<int>(num("pmds", p.pmds));
  p.seed = static_cast<unsigned>(num("seed", p.seed));
  p.instances = static_cast<int>(num("instances", p.instances));
  p.max_seconds = num("max_time", p.max_seconds);
  p.strategy = param(plan, "strategy") == "sphere" ? ArmStrategy::kSphere : ArmStrategy::kLinear;

  // Postures: relative to the task file, else the shipped set.
  std::string postures = param(plan, "postures");
  if (postures.empty()) {
    postures = default_postures_file();
  } else if (!std::filesystem::path(postures).is_absolute()) {
    postures = (std::filesystem::path(task.source_file).parent_path() / postures).lexically_normal().string();
  }
  s->postures_file = postures;
  s->pmds = principal_motion_directions(read_postures_csv(postures, s->hand));

  // Start.
  const YAML::Node start = parse(param(plan, "start").empty() ? "{}" : param(plan, "start"), where, "start");
  if (start["arm"]) s->problem.start.arm_rad = arm_angles(start["arm"], s->arm, where, "start");
  s->problem.start.hand_rad = hand_angles(start["hand"], s->hand, where, "start");

  if (const auto pairs = s->model->colliding_pairs(s->problem.start); !pairs.empty())
    throw SpecError(where, "plan.start is in collision (" + pairs.front().first + " / " + pairs.front().second + ")");

  // Goal.
  const std::string goal_text = param(plan, "goal");
  const YAML::Node goal = parse(goal_text.empty() ? "{}" : goal_text, where, "goal");
  for (const auto& e : goal) {
    static const std::set<std::string> keys = {"arm", "hand", "palm", "retreat", "interest_point"};
    if (!keys.count(e.first.as<std::string>()))
      throw SpecError(where, "plan.goal: unknown key '" + e.first.as<std::string>() + "' (arm, hand, palm, retreat, interest_point)");
  }
  if (goal["interest_point"]) s->problem.interest_point_world = vec3(goal["interest_point"], where, "goal.interest_point");
  const double retreat = goal["retreat"] ? number(goal["retreat"], where, "goal.retreat") : (goal_text.empty() ? 50.0 : 0.0);
  std::optional<Eigen::Isometry3d> palm_in_object;
  if (goal["arm"]) {
    if (goal["palm"]) throw SpecError(where, "plan.goal gives both `arm` and `palm`");
    s->problem.goal.arm_rad = arm_angles(goal["arm"], s->arm, where, "goal");
    s->problem.goal.hand_rad = hand_angles(goal["hand"], s->hand, where, "goal");
    s->goal_source = "joints";
  } else if (goal["palm"]) {
    palm_in_object = pose(goal["palm"], where, "goal.palm");
    s->problem.goal.hand_rad = hand_angles(goal["hand"], s->hand, where, "goal");
    s->goal_source = "palm pose";
  } else if (grasp) {
    palm_in_object = grasp->object_in_palm.inverse();
    s->problem.goal.hand_rad = hand_angles(YAML::Node(), s->hand, where, "goal");
    for (auto& [k, v] : s->problem.goal.hand_rad) {
      const auto it = grasp->hand_rad.find(k);
      if (it != grasp->hand_rad.end()) v = it->second;
    }
    s->goal_source = "grasp.json";
  } else {
    throw SpecError(where, "the plan stage needs a `goal:` (hand angles and a palm pose or arm angles) or a grasp.json");
  }
  if (palm_in_object) {
    Eigen::Isometry3d palm_world = to_isometry(s->scene.object_pose) * *palm_in_object;
    palm_world.translation() -= retreat * palm_world.linear().col(0);
    const ArmIk ik(s->arm);
    const auto sols = ik.solve_palm(s->problem.world_base.inverse() * palm_world, IkOptions{true, true});
    if (sols.empty()) throw SpecError(where, "plan.goal: the palm pose is out of the arm's reach (no IK solution within limits)");
    const Eigen::VectorXd xi = s->space->to_unit(s->problem.start);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& sol : sols) {
      Configuration x = s->problem.goal;
      x.arm_rad = sol.q_rad;
      if (s->model->in_collision(x)) continue;
      const double d = (s->space->to_unit(x) - xi).norm();
      if (d < best) {
        best = d;
        s->problem.goal.arm_rad = sol.q_rad;
        s->goal_ik_branch = sol.branch.index();
      }
    }
    if (!std::isfinite(best)) {
      const auto pairs = [&] {
        Configuration x = s->problem.goal;
        x.arm_rad = sols.front().q_rad;
        return s->model->colliding_pairs(x);
      }();
      throw SpecError(where, "plan.goal: every IK solution of the palm pose is in collision" +
                                 (pairs.empty() ? std::string() : " (e.g. " + pairs.front().first + " / " + pairs.front().second + ")"));
    }
  }
  return s;
}

}  // namespace taskgrasp::planner
