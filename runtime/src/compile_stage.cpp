// The compile stage: writes the two forms of the equation system, the planner configuration
// and a machine-readable summary (nv, ne, d and counts per equation family).
#include "taskgrasp/compiler/ir_text.h"
#include "taskgrasp/compiler/planner_config.h"
#include "taskgrasp/runtime/stage.h"

#include "json_text.h"
#include "plan_checks.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace taskgrasp::runtime {
namespace {

nlohmann::ordered_json system_summary(const compiler::System& s) {
  nlohmann::ordered_json j;
  j["nv"] = s.nv();
  j["ne"] = s.ne();
  j["redundant"] = s.redundant;
  j["d"] = s.predicted_dimension();
  nlohmann::ordered_json fam = nlohmann::ordered_json::object();
  for (const auto& [k, v] : s.family_counts()) fam[k] = v;
  j["families"] = fam;
  return j;
}

class CompileStage final : public Stage {
 public:
  CompileStage(SolveLimits solve, PlanLimits plan) : solve_(solve), plan_(std::move(plan)) {}
  std::string name() const override { return "compile"; }
  std::vector<std::string> inputs() const override { return {}; }
  std::vector<std::string> outputs() const override {
    return {"system.eqs", "system.canonical.eqs", "planner.yaml", "summary.json"};
  }
  StageOutcome run(StageContext& ctx) const override {
    const CompiledTask& t = ctx.task;
    ctx.out.write("system.eqs", compiler::print_system(t.original));
    ctx.out.write("system.canonical.eqs", compiler::print_system(t.canonical));
    ctx.out.write("planner.yaml", compiler::planner_yaml(t.task(), t.loaded.content_hash, ctx.out.target(),
                                                         settings_in_effect(t.task(), ctx.seed, solve_, plan_)));
    nlohmann::ordered_json j;
    j["task"] = t.task().name;
    j["spec_hash"] = t.loaded.content_hash;
    j["contacts"] = t.task().contacts.size();
    j["links"] = t.links;
    j["mesh_triangles"] = t.mesh_triangles;
    j["original"] = system_summary(t.original);
    j["canonical"] = system_summary(t.canonical);
    ctx.out.write("summary.json", detail::json_text(j));
    return {};
  }

 private:
  SolveLimits solve_;
  PlanLimits plan_;
};

}  // namespace

std::unique_ptr<Stage> make_compile_stage(SolveLimits solve, PlanLimits plan) { return std::make_unique<CompileStage>(solve, std::move(plan)); }

std::vector<std::string> artefact_names() {
  std::vector<std::string> names = {"manifest.json", "timings.json"};
  std::vector<std::unique_ptr<Stage>> stages;
  stages.push_back(make_compile_stage());
  stages.push_back(make_solve_stage());
  stages.push_back(make_quality_stage());
#ifdef TASKGRASP_HAS_PLANNER
  stages.push_back(make_plan_stage());
#endif
  for (const auto& s : stages)
    for (const auto& n : s->outputs())
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);  // grasp.json: solve's, and plan's copy
  return names;
}

bool has_plan_stage(const grammar::TaskSpec& task) {
#ifdef TASKGRASP_HAS_PLANNER
  return task.arm && task.scene && task.stage("plan");
#else
  (void)task;
  return false;
#endif
}

void check_plan_stage_inputs(const grammar::TaskSpec& task) {
#ifdef TASKGRASP_HAS_PLANNER
  if (has_plan_stage(task)) check_plan_inputs(task);
#else
  (void)task;
#endif
}

std::vector<std::unique_ptr<Stage>> available_stages(const grammar::TaskSpec& task, SolveLimits limits, PlanLimits plan) {
  std::vector<std::unique_ptr<Stage>> s;
  s.push_back(make_compile_stage(limits, plan));
  const grammar::StageSpec* p = has_plan_stage(task) ? task.stage("plan") : nullptr;
  if (!p || !p->plan || p->plan->goal_from_grasp()) {  // the plan's goal, if any, comes from grasp.json
    s.push_back(make_solve_stage(limits));
    if (has_quality_stage(task)) s.push_back(make_quality_stage());
  }
#ifdef TASKGRASP_HAS_PLANNER
  if (p) s.push_back(make_plan_stage(plan));
#else
  (void)plan;
#endif
  return s;
}

}  // namespace taskgrasp::runtime
