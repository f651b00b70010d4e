#include "taskgrasp/runtime/stage.h"

#include "json_text.h"
#include "taskgrasp/grammar/file_digest.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <chrono>

namespace taskgrasp::runtime {

compiler::StageSettings settings_in_effect(const grammar::TaskSpec& task, std::optional<unsigned> seed, const SolveLimits& solve,
                                           const PlanLimits& plan) {
  compiler::StageSettings s = compiler::stage_settings(task);
  if (seed) s.solve.seed = s.plan.seed = *seed;
  if (solve.max_seconds > 0) s.solve.max_time_s = solve.max_seconds;
  if (solve.max_boxes > 0) s.solve.max_boxes = solve.max_boxes;
  if (solve.threads > 0) s.solve.threads = solve.threads;
  if (plan.max_seconds > 0) s.plan.max_time_s = plan.max_seconds;
  return s;
}

PipelineResult run_pipeline(const CompiledTask& task, const std::vector<std::unique_ptr<Stage>>& stages, RunDirectory& out,
                            std::optional<unsigned> seed, Progress progress) {
  nlohmann::ordered_json manifest;
  manifest["tool"] = "taskgrasp";
  manifest["version"] = tool_version();
  manifest["spec"] = task.loaded.files.empty() ? "" : out.path_to(task.loaded.files.front());
  manifest["spec_hash"] = task.loaded.content_hash;
  manifest["seed"] = seed ? nlohmann::ordered_json(*seed) : nlohmann::ordered_json();  // null: each stage's own
  manifest["dependencies"] = {
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION)},
      {"yaml-cpp", TASKGRASP_YAMLCPP_VERSION},
      {"urdfdom", TASKGRASP_URDFDOM_VERSION},
      {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
      {"clp", TASKGRASP_CLP_VERSION},  // from the libraries' CMake targets (solver/, quality/, planner/CMakeLists.txt)
      {"qhull", TASKGRASP_QHULL_VERSION},
  };
#ifdef TASKGRASP_HAS_PLANNER
  manifest["dependencies"]["ompl"] = TASKGRASP_OMPL_VERSION;
  manifest["dependencies"]["fcl"] = TASKGRASP_FCL_VERSION;
#endif
  nlohmann::ordered_json entries = nlohmann::ordered_json::array();
  nlohmann::ordered_json timings = nlohmann::ordered_json::array();
  PipelineResult result;
  StageContext ctx{task, out, seed, std::move(progress)};
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const auto& stage = stages[k];
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t written_before = out.written().size();
    // What it may read that an earlier stage of this run wrote: the artefacts it used.
    std::vector<std::string> inputs;
    for (const auto& name : stage->inputs())
      if (out.has(name)) inputs.push_back(name);
    const StageOutcome o = stage->run(ctx);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    static const char* names[] = {"ok", "infeasible", "limit", "unreachable", "rejected"};
    nlohmann::ordered_json entry = {{"stage", stage->name()}, {"status", names[static_cast<int>(o.status)]}};
    if (o.seed) entry["seed"] = *o.seed;
    entry["inputs"] = inputs;
    // What it wrote (a plan stage keeps a copy of the grasp it was given, say).
    entry["outputs"] = std::vector<std::string>(out.written().begin() + static_cast<std::ptrdiff_t>(written_before), out.written().end());
    entries.push_back(entry);
    nlohmann::ordered_json time = {{"stage", stage->name()}, {"seconds", seconds}};
    for (const auto& [name, s] : o.timings) time[name] = s;
    timings.push_back(time);
    if (o.status != StageStatus::kOk) {
      result.status = o.status;
      result.message = o.message;
      // The stages after it do not run: said, so that a missing artefact is explained.
      for (std::size_t rest = k + 1; rest < stages.size(); ++rest)
        entries.push_back({{"stage", stages[rest]->name()},
                           {"status", "not run"},
                           {"reason", stage->name() + " gave no answer"},
                           {"inputs", nlohmann::ordered_json::array()},
                           {"outputs", nlohmann::ordered_json::array()}});
      break;
    }
    if (!o.message.empty()) result.summaries.push_back(stage->name() + ": " + o.message);
  }
  manifest["stages"] = entries;
  // Each artefact's digest as written: the next run into this directory refuses to replace
  // one that was edited since (run_directory.h). Deterministic, as the artefacts are.
  nlohmann::ordered_json digests = nlohmann::ordered_json::object();
  for (const auto& name : out.written()) digests[name] = grammar::sha256_hex(out.read(name));
  // timings.json has no digest here: it differs from run to run, and the manifest may not.
  const std::string timings_text = detail::json_text({{"tool", "taskgrasp"},
                                                      {"about", "the times of this run on this machine, in seconds: the one file of a run "
                                                                "that differs from run to run"},
                                                      {"stages", timings}});
  manifest["sha256"] = digests;
  out.write("manifest.json", detail::sealed_manifest_text(manifest));  // the manifest's own digest in it (json_text.h)
  out.write("timings.json", timings_text);
  return result;
}

}  // namespace taskgrasp::runtime
