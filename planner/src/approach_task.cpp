#include "taskgrasp/planner/approach_task.h"

#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/grammar/expression.h"
#include "taskgrasp/planner/arm_ik.h"
#include "taskgrasp/planner/collision_geometry.h"

#include "palm_ik.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

namespace taskgrasp::planner {
namespace {

using grammar::SpecError;

// Why no IK solution of a goal is free: the goal's hand posture against itself, which no arm
// configuration changes; else, for each solution, the first pair in collision (by count).
std::string goal_collision_reason(const CollisionModel& model, const Configuration& goal, const std::vector<IkSolution>& sols,
                                  const std::string& what, PalmGoal::Why& why) {
  why = PalmGoal::Why::kInCollision;
  std::map<std::string, int> firsts;
  for (const auto& sol : sols) {
    Configuration x = goal;
    x.arm_rad = sol.q_rad;
    const auto pairs = model.colliding_pairs(x);
    for (const auto& p : pairs)
      if (p.first.rfind("hand:", 0) == 0 && p.second.rfind("hand:", 0) == 0) {
        why = PalmGoal::Why::kHandSelf;
        return "the goal's hand posture collides with itself (" + p.first + " / " + p.second + "), whatever the arm does";
      }
    if (!pairs.empty()) ++firsts[pairs.front().first + " / " + pairs.front().second];
  }
  std::string list;
  for (const auto& [pair, n] : firsts) list += (list.empty() ? "" : ", ") + pair + (n > 1 ? " (" + std::to_string(n) + " solutions)" : "");
  return "every IK solution of the " + what + " is in collision (" + std::to_string(sols.size()) + " solutions; the first pair of each: " + list + ")";
}

ArmAngles arm_angles(const grammar::PlanConfigurationSpec& c, const ArmModel& arm, const std::string& what) {
  ArmAngles q{};
  for (std::size_t k = 0; k < kArmJoints; ++k) q[k] = c.arm_rad[k];  // 6, checked by the grammar
  if (!arm.within_limits(q, 1e-9)) {
    std::string which;
    for (std::size_t k = 0; k < kArmJoints; ++k)
      if (const grammar::Range r = arm.joints()[k].limits; q[k] < r.lo - 1e-9 || q[k] > r.hi + 1e-9) {
        using grammar::format_degrees;
        which = ": " + arm.joints()[k].name + " is " + format_degrees(q[k]) + " deg, its limits [" + format_degrees(r.lo) + ", " +
                format_degrees(r.hi) + "] deg";
        break;
      }
    throw SpecError(c.arm_where, what + ".arm is outside the arm's joint limits" + which);
  }
  return q;
}

// How deep an obstacle may pass into the object or the arm's base before the scene is a mistake:
// resting on a table is touching (the can's bottom on the table top), and numbers rounded in a
// scene file may overlap by a fraction of a millimetre.
constexpr double kSceneOverlapMm = 1.0;

// A scene whose obstacles pass into the object (an object sunk into the table, a box inside the
// can) or into the arm's base (a box through it) is legal for the collision checks, which never
// test static bodies against each other, and the planner then answers for a world that cannot
// be. Each primitive obstacle, shrunk by kSceneOverlapMm, is tested against the object and
// against the arm links fixed to its base, as the links of a hand rigid with its palm (the
// grasp-frame collision model, whose palm is the world frame). Throws at the obstacle.
void check_scene_overlaps(const ArmModel& arm, const grammar::SceneSpec& scene, const grammar::ObjectSpec& object) {
  grammar::HandSpec obstacles;
  obstacles.name = "scene";
  obstacles.root = "world";
  obstacles.links.push_back({"world", {}});
  std::vector<const grammar::GeometrySpec*> spec;
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    auto g = shrunk(scene.obstacles[i], kSceneOverlapMm);
    if (!g) continue;
    const std::string link = std::to_string(i);
    obstacles.links.push_back({link, {}});
    grammar::JointSpec j;
    j.name = "fixed." + link;
    j.type = grammar::JointType::kFixed;
    j.parent = "world";
    j.child = link;
    obstacles.joints.push_back(j);
    g->link = link;
    obstacles.collision.push_back(*g);
    spec.push_back(&scene.obstacles[i]);
  }
  if (obstacles.collision.empty()) return;
  const auto first_overlap = [&](const grammar::ObjectSpec& body, const Eigen::Isometry3d& body_in_world) -> std::optional<std::size_t> {
    if (body.collision.empty()) return std::nullopt;
    const CollisionModel model(obstacles, body, body_in_world);
    for (const auto& pair : model.colliding_pairs(Configuration{}))
      if (pair.second == "object") return std::stoul(pair.first.substr(pair.first.find(':') + 1));
    return std::nullopt;
  };
  // Both checks are made, and both told: a sunk object and a box through the base at once.
  std::vector<SpecError> errors;
  const auto fail = [&](std::size_t obstacle, const std::string& what) {
    errors.emplace_back(scene.obstacles[obstacle].where, "obstacle:" + std::to_string(obstacle) + " passes into " + what + " (deeper than " +
                                                             grammar::format_number(kSceneOverlapMm) +
                                                             " mm): an obstacle may touch it, not overlap it");
  };
  if (const auto i = first_overlap(object, to_isometry(scene.object_pose))) fail(*i, "the object '" + object.name + "'");
  // The arm's links fixed to its base, in the base frame; the base at scene.arm_base.
  grammar::ObjectSpec base;
  base.name = "arm base";
  const auto poses = arm.link_poses(ArmAngles{});
  for (std::size_t k = 0; k < arm.links().size(); ++k) {
    if (arm.links()[k].segment != 0) continue;
    for (const auto& g : arm.collision()) {
      if (g.link != arm.links()[k].name) continue;
      grammar::GeometrySpec placed = g;
      const Eigen::Isometry3d at = poses[k] * to_isometry(g.pose);
      placed.pose.rotation = at.linear();
      placed.pose.position_mm = at.translation();
      placed.link.clear();
      base.collision.push_back(placed);
    }
  }
  if (const auto i = first_overlap(base, to_isometry(scene.arm_base))) fail(*i, "the arm's base");
  if (errors.empty()) return;
  SpecError first = errors.front();
  first.set_more({errors.begin() + 1, errors.end()}, false);
  throw first;
}

// How far the palm can be from the arm's base: the chain's links end to end.
double palm_reach_mm(const ArmModel& arm) {
  const auto seg = arm.segment_poses(ArmAngles{});
  double reach = (arm.palm_pose(seg).translation() - seg[kArmJoints].translation()).norm();
  for (std::size_t k = 0; k < kArmJoints; ++k) reach += (seg[k + 1].translation() - seg[k].translation()).norm();
  return reach;
}

// A task that plans from its grasp, with its object farther from the arm's base than any grasp
// of it can be: the palm within palm_reach_mm of the base, each contact's hand patch within
// its links' lengths end to end (whatever the angles) of the palm, each object patch within its
// control points' reach of the object's origin (a Bezier patch lies in their hull). A scene
// whose can is 2.5 m away, or written in metres under length: mm, would otherwise spend the
// solve stage's whole time limit refusing grasps. Throws at the scene's object_pose. A hand
// with a prismatic joint is not bounded so, and is not checked.
void check_object_within_reach(const ApproachSetup& s, const grammar::TaskSpec& task) {
  if (task.contacts.empty()) return;
  const auto fk = compiler::forward_kinematics(s.hand, {});
  std::map<std::string, double> chain{{s.hand.root, 0.0}};  // a bound on each link origin's distance from the palm
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& j : s.hand.joints) {
      if (j.type == grammar::JointType::kPrismatic) return;
      if (!chain.count(j.parent) || chain.count(j.child)) continue;
      const auto p = fk.find(j.parent), c = fk.find(j.child);
      if (p == fk.end() || c == fk.end()) return;
      chain[j.child] = chain[j.parent] + (c->second.position_mm - p->second.position_mm).norm();
      grew = true;
    }
  }
  const auto farthest = [](const grammar::PatchSpec& patch) {
    double r = 0.0;
    for (const auto& q : patch.patch.control_points()) r = std::max(r, q.norm());
    return r;
  };
  double hand = 0.0, object = 0.0;
  for (const auto& c : task.contacts) {
    const grammar::PatchSpec* hp = grammar::find_patch(s.hand.patches, c.hand_patch);
    const grammar::PatchSpec* op = grammar::find_patch(s.object.patches, c.object_patch);
    if (!hp || !op || !chain.count(hp->link)) return;
    hand = std::max(hand, chain[hp->link] + farthest(*hp));
    object = std::max(object, farthest(*op));
  }
  const double arm = palm_reach_mm(s.arm);
  const double distance = (s.problem.world_base.inverse() * to_isometry(s.scene.object_pose)).translation().norm();
  if (distance <= arm + hand + object) return;
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "the object is %.0f mm from the arm's base, and no grasp of it can be reached: the palm reaches at most %.0f mm "
                "from the base, the contacts' hand patches lie within %.0f mm of the palm and the object's within %.0f mm of its "
                "origin (%.0f mm in all)%s",
                distance, arm, hand, object, arm + hand + object, distance > 10 * (arm + hand + object) ? "; is the scene in the units it declares?" : "");
  throw SpecError(s.scene.object_pose_where.line ? s.scene.object_pose_where : s.scene.where, msg);
}

// How far apart the checked points of a grasp's final approach are.
constexpr double kFinalApproachStepMm = 5.0;

// Why the straight motion from the pre-grasp `pre` (arm at its goal) to the grasp, the palm
// moving retreat_mm in along its x with the hand's posture fixed, collides; empty if it does
// not. Checked every kFinalApproachStepMm, the arm on the IK solution nearest the step before
// (PalmIk, as the planner's own palm moves);
// the hand's links may touch the object (their contacts do; the solve stage's interference
// check is the test of that), nothing else.
std::string final_approach_blocked(const ApproachSetup& s, const Eigen::Isometry3d& palm_in_object, const Configuration& pre,
                                   double retreat_mm) {
  const Eigen::Isometry3d grasp_world = to_isometry(s.scene.object_pose) * palm_in_object;
  const PalmIk palm(*s.space, s.problem.world_base);
  const int n = std::max(1, static_cast<int>(std::ceil(retreat_mm / kFinalApproachStepMm)));
  Eigen::VectorXd u = s.space->to_unit(pre);
  for (int k = n - 1; k >= 0; --k) {
    const double back_mm = retreat_mm * k / n;
    Eigen::Isometry3d at_step = grasp_world;
    at_step.translation() -= back_mm * at_step.linear().col(0);
    const auto at = [&] { return " at " + grammar::format_number(back_mm) + " mm back"; };
    const auto next = palm.with_palm_at(at_step, u);
    if (!next) return "no IK solution" + at();
    u = *next;
    for (const auto& [a, b] : s.model->colliding_pairs(s.space->from_unit(u)))
      if (!(b == "object" && a.rfind("hand:", 0) == 0)) return a + " / " + b + at();
  }
  return {};
}

}  // namespace

GraspGoal grasp_goal(const compiler::Configuration& grasp) {
  GraspGoal g;
  g.hand_rad = grasp.angles;
  g.object_in_palm.linear() = grasp.object_rotation;
  g.object_in_palm.translation() = grasp.object_position_mm;
  return g;
}

std::map<std::string, double> grasp_hand_rad(const grammar::HandSpec& hand, const GraspGoal& grasp) {
  std::map<std::string, double> q = compiler::hand_angles_in_effect(hand, {});
  for (auto& [k, v] : q)
    if (const auto it = grasp.hand_rad.find(k); it != grasp.hand_rad.end()) v = it->second;
  return q;
}

PalmGoal resolve_palm_goal(const ApproachSetup& s, const Eigen::Isometry3d& palm_in_object, const std::map<std::string, double>& hand_rad,
                           double retreat_mm, bool from_grasp) {
  PalmGoal out;
  Eigen::Isometry3d palm_world = to_isometry(s.scene.object_pose) * palm_in_object;
  palm_world.translation() -= retreat_mm * palm_world.linear().col(0);
  const ArmIk ik(s.arm);
  const auto sols = ik.solve_palm(s.problem.world_base.inverse() * palm_world, IkOptions{true, true});
  out.solutions = static_cast<int>(sols.size());
  const std::string what =
      from_grasp ? "grasp's palm pose, " + grammar::format_number(retreat_mm) + " mm back along its -x," : std::string("palm pose");
  if (sols.empty()) {
    // How far, when it is beyond any reach (a scene in metres under length: mm is near the
    // base, one in millimetres under length: m thousands of metres away): the chain's links
    // end to end bound the palm's distance from the base.
    const double reach = palm_reach_mm(s.arm);
    const double distance = (s.problem.world_base.inverse() * palm_world).translation().norm();
    char far[160] = "";
    if (distance > reach)
      std::snprintf(far, sizeof far, "; it is %.0f mm from the arm's base, which reaches at most %.0f mm%s", distance, reach,
                    distance > 10 * reach ? ": is the scene in the units it declares?" : "");
    out.why = PalmGoal::Why::kOutOfReach;
    out.unreachable = "the " + what + " is out of the arm's reach (no IK solution within limits)" + far;
    return out;
  }
  Configuration x = s.problem.goal;
  x.hand_rad = hand_rad;
  const Eigen::VectorXd xi = s.space->to_unit(s.problem.start);
  std::vector<std::pair<double, const IkSolution*>> free;  // by normalised distance from the start
  for (const auto& sol : sols) {
    x.arm_rad = sol.q_rad;
    if (s.model->in_collision(x)) continue;
    free.emplace_back((s.space->to_unit(x) - xi).norm(), &sol);
  }
  std::stable_sort(free.begin(), free.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  out.free_solutions = static_cast<int>(free.size());
  // A grasp's goal is its pre-grasp, where the plan ends; the hand then moves the last
  // retreat_mm in along the palm's x, its posture fixed. That motion must be free too, or the
  // path leads to a grasp the hand cannot take (a probe's finger inside the box's wall).
  std::string blocked;
  for (const auto& [d, sol] : free) {
    x.arm_rad = sol->q_rad;
    const std::string why = from_grasp && retreat_mm > 0 ? final_approach_blocked(s, palm_in_object, x, retreat_mm) : std::string();
    if (why.empty()) {
      out.arm_rad = sol->q_rad;
      out.branch = sol->branch;
      return out;
    }
    if (blocked.empty()) blocked = why;
  }
  if (!blocked.empty()) {
    out.why = PalmGoal::Why::kApproachBlocked;
    out.unreachable = "the hand's last " + grammar::format_number(retreat_mm) + " mm in, from the pre-grasp " +
                      (free.size() == 1 ? "the arm reaches" : "of each of the " + std::to_string(free.size()) + " free IK solutions") +
                      " to the grasp, collide" + (free.size() == 1 ? "s" : "") + " (the first: " + blocked + ")";
    return out;
  }
  out.unreachable = goal_collision_reason(*s.model, x, sols, what, out.why);
  // An object at the arm's base: a scene written in metres under length: mm.
  const Eigen::Vector3d object_in_base = s.problem.world_base.inverse() * to_isometry(s.scene.object_pose).translation();
  if (const double d = object_in_base.norm(); d < 50) {
    char near[128];
    std::snprintf(near, sizeof near, "; the object is %.3g mm from the arm's base: is the scene in the units it declares?", d);
    out.unreachable += near;
  }
  // A wrap's fingers are behind the object: carried back closed, they pass through it.
  if (from_grasp && retreat_mm > 0 && out.unreachable.find(" / object") != std::string::npos)
    out.unreachable += "; a grasp whose fingers reach round the object cannot be carried back closed: give the plan block a "
                       "pre-grasp goal (goal: {palm: ..., hand: ...}, the hand open) or a retreat other than " +
                       grammar::format_number(retreat_mm) + " mm";
  return out;
}

PalmGoal reach_grasp(const ApproachSetup& s, const GraspGoal& grasp) {
  return resolve_palm_goal(s, grasp.object_in_palm.inverse(), grasp_hand_rad(s.hand, grasp), s.grasp_retreat_mm, true);
}

std::unique_ptr<ApproachSetup> make_approach(const grammar::TaskSpec& task, const std::optional<GraspGoal>& grasp, bool grasp_to_come) {
  const grammar::StageSpec* plan = task.stage("plan");
  const grammar::SourceLocation where = plan ? plan->where : task.where;
  if (!task.arm) throw SpecError(where, "the plan stage needs an `arm:`");
  if (!task.scene) throw SpecError(where, "the plan stage needs a `scene:`");
  // Built in place (an aggregate moved from a temporary made GCC 12 warn of an uninitialised map).
  std::unique_ptr<ApproachSetup> s(new ApproachSetup{ArmModel::from_spec(*task.arm), task.hand, *task.scene, task.object, nullptr, nullptr,
                                                     std::nullopt, "", {}, {}, "", std::nullopt, "", grammar::kGraspRetreatMm});
  check_scene_overlaps(s->arm, s->scene, s->object);
  s->model = std::make_unique<CollisionModel>(s->arm, s->hand, s->scene, &s->object);
  s->space = std::make_unique<HandArmSpace>(s->arm, s->hand, *s->model);
  s->problem.world_base = to_isometry(s->scene.arm_base);

  static const grammar::PlanBlockSpec kNoBlock;  // the language's defaults
  const grammar::PlanBlockSpec& block = plan && plan->plan ? *plan->plan : kNoBlock;
  PlannerParameters& p = s->parameters;
  p.rho_a = block.rho_a;
  p.neighbours = block.neighbours;
  p.samples = block.samples;
  p.n_a = block.n_a;
  p.n_h = block.n_h;
  p.pmds = block.pmds;
  p.seed = block.seed;
  p.instances = block.instances;
  p.max_seconds = block.max_time_s;
  p.strategy = block.strategy == grammar::PlanBlockSpec::Strategy::kSphere ? ArmStrategy::kSphere : ArmStrategy::kLinear;
  if (block.goal_from_grasp()) check_object_within_reach(*s, task);

  // Postures: the block's, else the hand's (both resolved by the grammar).
  s->postures_file = block.postures_file.empty() ? s->hand.postures_file : block.postures_file;
  if (s->postures_file.empty())
    throw SpecError(where, "the plan stage needs a posture set: `postures:` in the plan block or in hand '" + s->hand.name + "'");
  s->pmds = principal_motion_directions(read_postures_csv(s->postures_file, s->hand));  // its errors name the CSV's line

  // Start.
  const grammar::SourceLocation start_where = block.start ? block.start->where : where;
  if (block.start) {
    if (!block.start->arm_rad.empty()) s->problem.start.arm_rad = arm_angles(*block.start, s->arm, "plan.start");
    s->problem.start.hand_rad = compiler::hand_angles_in_effect(s->hand, block.start->hand_rad);
  } else {
    s->problem.start.hand_rad = compiler::hand_angles_in_effect(s->hand, {});
  }
  if (const auto pairs = s->model->colliding_pairs(s->problem.start); !pairs.empty())
    throw SpecError(block.start && block.start->arm_where.line ? block.start->arm_where : start_where,
                    "plan.start is in collision (" + pairs.front().first + " / " + pairs.front().second + ")");

  // Goal.
  const grammar::PlanGoalSpec* goal = block.goal ? &*block.goal : nullptr;
  const grammar::SourceLocation goal_where = goal ? (goal->palm_in_object ? goal->palm_where : goal->where) : where;
  if (goal && goal->interest_point_world_mm) s->problem.interest_point_world = *goal->interest_point_world_mm;
  std::optional<Eigen::Isometry3d> palm_in_object;
  const double retreat = grammar::retreat_mm_of(goal);  // a grasp's: so that the fingers clear the object
  s->grasp_retreat_mm = retreat;
  // A retreat longer than the arm itself: 50 written under length: m is 50 metres.
  if (const double reach = palm_reach_mm(s->arm); goal && retreat > reach)  // without a goal it is kGraspRetreatMm
    throw SpecError(goal->retreat_where, "plan.goal.retreat is " + grammar::format_number(retreat) + " mm, longer than the arm's whole reach (" +
                                     grammar::format_number(std::round(reach)) + " mm): is it in the task's units?");
  if (goal && !goal->configuration.arm_rad.empty()) {
    s->problem.goal.arm_rad = arm_angles(goal->configuration, s->arm, "plan.goal");
    s->problem.goal.hand_rad = compiler::hand_angles_in_effect(s->hand, goal->configuration.hand_rad);
    s->goal_source = "joints";
    // As the start: a goal the block gives that collides is a mistake in the spec, not a
    // limit of the search (the planner would stop at once, having searched nothing).
    if (const auto pairs = s->model->colliding_pairs(s->problem.goal); !pairs.empty())
      throw SpecError(goal->configuration.arm_where.line ? goal->configuration.arm_where : goal_where,
                      "plan.goal is in collision (" + pairs.front().first + " / " + pairs.front().second + ")");
  } else if (goal && goal->palm_in_object) {
    palm_in_object = to_isometry(*goal->palm_in_object);
    s->problem.goal.hand_rad = compiler::hand_angles_in_effect(s->hand, goal->configuration.hand_rad);
    s->goal_source = "palm pose";
  } else if (grasp) {
    palm_in_object = grasp->object_in_palm.inverse();
    s->problem.goal.hand_rad = grasp_hand_rad(s->hand, *grasp);
    s->goal_source = "grasp.json";
  } else if (grasp_to_come) {
    return s;
  } else {
    throw SpecError(where, "the plan stage needs a `goal:` (hand angles and a palm pose or arm angles) or a grasp: `taskgrasp run` "
                           "solves one first, `taskgrasp plan --grasp FILE` takes a grasp.json");
  }
  if (!palm_in_object) return s;
  const PalmGoal g = resolve_palm_goal(*s, *palm_in_object, s->problem.goal.hand_rad, retreat, s->goal_source == "grasp.json");
  if (g.arm_rad) {
    s->problem.goal.arm_rad = *g.arm_rad;
    s->goal_ik_branch = g.branch;
  } else if (s->goal_source == "grasp.json") {
    s->unreachable = g.unreachable;
  } else {
    throw SpecError(goal_where, "plan.goal: " + g.unreachable);
  }
  return s;
}

}  // namespace taskgrasp::planner
