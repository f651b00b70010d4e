// The plan stage (thesis ch.7): an approach path for the SA hand on the arm, from the plan
// block's start to its goal (or to the pre-grasp of the run's grasp.json), with the planner of
// Algorithm 7.4 (planner/approach_planner.h). The path is re-checked independently
// (planner/path_check.h, 8 times finer than the planner's steps) before it is written; a
// failure there is a planner bug, never a path. Writes path.json:
//   joint_names, points (positions in rad, time_from_start {sec, nanosec}) as a ROS
//   trajectory_msgs/JointTrajectory, the hand's coupled followers included; plus status,
//   planner, strategy, seed, goal_source, statistics and the re-check.
#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/compiler/mesh_io.h"
#include "taskgrasp/planner/approach_task.h"
#include "taskgrasp/planner/arm_model.h"
#include "taskgrasp/planner/pmd.h"
#include "taskgrasp/planner/path_check.h"
#include "taskgrasp/runtime/grasp_artefact.h"
#include "taskgrasp/runtime/stage.h"

#include "plan_checks.h"

#include "json_text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace taskgrasp::runtime {
namespace {

using json = nlohmann::ordered_json;

planner::GraspGoal parse_grasp(const std::string& text, const std::string& name, const grammar::TaskSpec& task) {
  return planner::grasp_goal(read_grasp_json(text, name, &task));
}

class PlanStage final : public Stage {
 public:
  explicit PlanStage(PlanLimits limits) : limits_(std::move(limits)) {}
  std::string name() const override { return "plan"; }
  std::vector<std::string> inputs() const override { return {"grasp.json"}; }
  /// path.json; and grasp.json, a copy of --grasp's, so that the run keeps what it planned from.
  std::vector<std::string> outputs() const override { return {"path.json", "grasp.json"}; }

  StageOutcome run(StageContext& ctx) const override {
    const grammar::TaskSpec& task = ctx.task.task();
    const grammar::StageSpec* spec = task.stage("plan");
    std::optional<planner::GraspGoal> grasp;
    if (!spec || !spec->plan || spec->plan->goal_from_grasp()) {
      if (!limits_.grasp_file.empty()) {
        std::ifstream in(limits_.grasp_file, std::ios::binary);
        if (!in) throw UsageError("cannot read " + limits_.grasp_file);
        std::ostringstream ss;
        ss << in.rdbuf();
        grasp = parse_grasp(ss.str(), limits_.grasp_file, task);
        ctx.out.write("grasp.json", ss.str());  // --force may be replacing the run it came from
      } else if (ctx.out.has("grasp.json")) {
        grasp = parse_grasp(ctx.out.read("grasp.json"), "grasp.json", task);
      }
    } else if (!limits_.grasp_file.empty()) {
      throw UsageError("--grasp " + limits_.grasp_file + ": task '" + task.name +
                       "' gives its goal's configuration in its plan block, so a grasp would not be used; leave out --grasp, or the "
                       "goal's arm angles or palm pose");
    }
    const auto setup = planner::make_approach(task, grasp);
    planner::PlannerParameters p = setup->parameters;
    const compiler::StageSettings settings = settings_in_effect(task, ctx.seed, {}, limits_);
    p.seed = settings.plan.seed;
    p.max_seconds = settings.plan.max_time_s;
    if (!setup->unreachable.empty()) {
      // The grasp's goal configuration itself cannot be had (the IK is complete): no path to
      // it exists, though another grasp of the task may be reachable, so nothing is claimed
      // of the task (exit 4, not 3). Said in path.json beside the grasp.
      json j;
      j["status"] = "unreachable";
      j["task"] = task.name;
      j["seed"] = p.seed;
      j["goal_source"] = setup->goal_source;
      j["reason"] = "the goal from grasp.json cannot be reached: " + setup->unreachable;  // --grasp's is copied there
      ctx.out.write("path.json", detail::json_text(j));
      return {StageStatus::kUnreachable, "plan: " + j["reason"].get<std::string>(), p.seed, {}};
    }
    const planner::PlanResult r = plan_approach(*setup->space, setup->pmds ? &*setup->pmds : nullptr, setup->problem, p);

    json j;
    j["status"] = r.solved ? "solved" : "limit";
    j["task"] = task.name;
    j["planner"] = "pmd-prm (thesis Algorithm 7.4)";
    j["strategy"] = p.strategy == planner::ArmStrategy::kSphere ? "sphere" : "linear";
    j["seed"] = p.seed;
    j["goal_source"] = setup->goal_source;
    if (const auto& b = setup->goal_ik_branch) {  // a palm pose's goal: which of the arm's IK solutions (the free one nearest the start)
      j["goal_ik_branch"] = {{"index", b->index()}, {"shoulder", b->shoulder}, {"elbow", b->elbow}, {"wrist", b->wrist}};
    }
    j["postures"] = ctx.out.path_to(setup->postures_file);
    // Joint names: the arm's, then every hand angle (followers from their couplings).
    std::vector<std::string> names;
    for (const auto& aj : setup->arm.joints()) names.push_back(aj.name);
    for (const auto& hj : setup->hand.joints)
      for (const auto& a : hj.angles) names.push_back(a.name);
    j["joint_names"] = names;
    json points = json::array();
    planner::PathCheck check;
    if (r.solved) {
      planner::PathCheckOptions o;
      o.arm_step_rad = p.steps.arm_step_rad / 8;
      o.hand_step_rad = p.steps.hand_step_rad / 8;
      check = planner::check_path(setup->arm, setup->hand, *setup->model, r.waypoints, setup->problem.start, setup->problem.goal, o);
      if (!check.ok) throw std::logic_error("plan: the planner's path fails the independent re-check: " + check.problem);
      double t = 0.0;
      std::vector<double> prev;
      for (const auto& w : r.waypoints) {
        std::map<std::string, double> hand = w.hand_rad;
        compiler::apply_couplings(setup->hand, hand);
        std::vector<double> q(w.arm_rad.begin(), w.arm_rad.end());
        for (std::size_t k = planner::kArmJoints; k < names.size(); ++k) {
          const auto it = hand.find(names[k]);
          q.push_back(it == hand.end() ? 0.0 : it->second);
        }
        if (!prev.empty()) {
          // Time: the slowest joint at 0.5 rad/s (arm) or 1 rad/s (hand), at least 10 ms.
          double dt = 0.01;
          for (std::size_t k = 0; k < q.size(); ++k)
            dt = std::max(dt, std::abs(q[k] - prev[k]) / (k < planner::kArmJoints ? 0.5 : 1.0));
          t += dt;
        }
        prev = q;
        json pt;
        pt["positions"] = q;
        const double sec = std::floor(t);
        pt["time_from_start"] = {{"sec", static_cast<long>(sec)}, {"nanosec", static_cast<long>(std::llround((t - sec) * 1e9))}};
        points.push_back(pt);
      }
    }
    j["points"] = points;
    json st;
    st["instances"] = r.stats.instances;  // the portfolio; the counts below are its winner's
    st["winner"] = r.stats.winner;
    st["draws"] = r.stats.draws;
    st["samples"] = r.stats.samples;
    st["prm_nodes"] = r.stats.prm_nodes;
    st["prm_edges"] = r.stats.prm_edges;
    json used = json::object();
    for (const auto& [k, v] : r.stats.pmds_used) used[std::to_string(k)] = v;
    st["pmds_used"] = used;  // PMDs besides the thumb base -> nodes sampled with that many
    st["collision_checks"] = r.stats.collision_checks;
    st["iterations"] = r.stats.iterations;
    st["hypercubes"] = r.stats.hypercubes;
    st["final_rho"] = r.stats.final_rho;
    st["expansions"] = r.stats.expansions;
    st["lift_mm"] = r.stats.lift_mm;
    st["connection_attempts"] = r.stats.connection_attempts;
    st["thumb_range_rejections"] = r.stats.thumb_range_rejections;
    st["motion_rejections"] = r.stats.motion_rejections;
    st["arm_samples"] = r.stats.arm_samples;
    st["ik_failures"] = r.stats.ik_failures;
    st["path_nodes"] = r.stats.path_nodes;
    st["edges_rejected_on_recheck"] = r.stats.edges_rejected_on_recheck;
    st["lazy_edges_rejected"] = r.stats.lazy_edges_rejected;
    st["lazy_smoothing_rejected"] = r.stats.lazy_smoothing_rejected;
    j["statistics"] = st;
    if (r.solved)
      j["check"] = {{"ok", check.ok},
                    {"configurations", check.configurations},
                    {"arm_step_rad", p.steps.arm_step_rad / 8},
                    {"hand_step_rad", p.steps.hand_step_rad / 8}};
    else
      j["reason"] = r.reason;
    ctx.out.write("path.json", detail::json_text(j));

    StageOutcome out;
    out.timings = {{"planner_seconds", r.stats.seconds},
                   {"solution_seconds", r.stats.solution_seconds},
                   {"smoothing_seconds", r.stats.smoothing_seconds}};
    char line[256];
    if (r.solved) {
      std::snprintf(line, sizeof line,
                    "approach path of %zu waypoints in %.3f s (%ld sample%s, %ld PRM node%s, %ld collision checks; instance %d of %d)",
                    r.waypoints.size(), r.stats.seconds, r.stats.samples, r.stats.samples == 1 ? "" : "s", r.stats.prm_nodes,
                    r.stats.prm_nodes == 1 ? "" : "s", r.stats.collision_checks, r.stats.winner, r.stats.instances);
    } else {
      out.status = StageStatus::kLimit;
      std::snprintf(line, sizeof line, "no approach path (%s) after %.3f s, %ld sample%s", r.reason.c_str(), r.stats.seconds,
                    r.stats.samples, r.stats.samples == 1 ? "" : "s");
    }
    out.message = line;
    out.seed = p.seed;
    return out;
  }

 private:
  PlanLimits limits_;
};

}  // namespace

std::unique_ptr<Stage> make_plan_stage(PlanLimits limits) { return std::make_unique<PlanStage>(std::move(limits)); }

void check_plan_inputs(const grammar::TaskSpec& task) { planner::make_approach(task, std::nullopt, /*grasp_to_come=*/true); }

void check_plan_documents(const grammar::LoadedSpec& loaded) {
  if (const auto* arm = std::get_if<grammar::ArmSpec>(&loaded.spec)) {
    const planner::ArmModel model = planner::ArmModel::from_spec(*arm);
    for (const auto& g : model.collision())
      if (g.shape == grammar::GeometrySpec::Shape::kMesh) compiler::load_mesh(g.mesh_path, g.mesh_scale, g.mesh_location());
  }
  if (const auto* hand = std::get_if<grammar::HandSpec>(&loaded.spec); hand && !hand->postures_file.empty())
    planner::read_postures_csv(hand->postures_file, *hand);
}

}  // namespace taskgrasp::runtime
