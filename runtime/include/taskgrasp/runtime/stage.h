// Pipeline stages: compile, solve, quality, plan (thesis chapters 3, 4 and 7; optimize and comply,
// chapters 4 and 5, have not landed).
//
// A stage declares the artefacts it reads and writes, reads the immutable CompiledTask and
// earlier artefacts from the run directory, and reports an outcome as a status value. Stages
// never call each other; the pipeline runs them in order and records their timings.
#pragma once

#include "taskgrasp/compiler/planner_config.h"
#include "taskgrasp/runtime/compiled_task.h"
#include "taskgrasp/runtime/run_directory.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace taskgrasp::runtime {

enum class StageStatus {
  kOk,          ///< done; artefacts written
  kInfeasible,  ///< proven to have no answer (exit 3)
  kLimit,       ///< a time or size limit was reached without an answer (exit 4)
  kUnreachable, ///< the plan stage's goal, a solved grasp, cannot be reached by the arm (exit 4: another grasp may be)
  kRejected,    ///< the solved grasp does not meet the task's quality thresholds (exit 4: another grasp may)
};

struct StageOutcome {
  StageStatus status = StageStatus::kOk;
  std::string message;          ///< one line for the user: the result, or why there is none
  std::optional<unsigned> seed;  ///< the seed the stage used, for stages that draw numbers
  /// Times the stage measured (name, seconds): for timings.json, the one file of a run that
  /// differs from run to run. No artefact holds a time, so that the same inputs write the
  /// same bytes and a CI diff of two runs shows only what changed.
  std::vector<std::pair<std::string, double>> timings;
};

/// Where a long stage reports how it is getting on: one line at a time, each replacing the
/// last; an empty line when it is done. The CLI shows them on a terminal; a library user may
/// pass none.
using Progress = std::function<void(const std::string& line)>;

struct StageContext {
  const CompiledTask& task;
  RunDirectory& out;
  std::optional<unsigned> seed;  ///< the command line's --seed: overrides every stage block's
  Progress progress;             ///< may be empty
};


class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::string name() const = 0;
  /// Artefacts it reads from the run directory when an earlier stage wrote them (manifest.json
  /// records those it found as the stage's `inputs`).
  virtual std::vector<std::string> inputs() const = 0;
  virtual std::vector<std::string> outputs() const = 0;  ///< artefacts written
  virtual StageOutcome run(StageContext& context) const = 0;
};


/// Command-line limits of the solve stage; 0 means "the spec's value (or the default)".
struct SolveLimits {
  double max_seconds = 0.0;
  long max_boxes = 0;
  int threads = 0;  ///< 0: the solve block's (default 2)
};

/// Command-line settings of the plan stage.
struct PlanLimits {
  double max_seconds = 0.0;  ///< 0: the spec's max_time (or 10 s)
  std::string grasp_file;    ///< a grasp.json for the goal (else the run's own, if any)
};

/// The settings a run's stages use: the task's blocks (compiler::stage_settings) with the
/// command line's values over them (`seed` over every block's). The compile stage prints
/// them in planner.yaml and the solve and plan stages run with them, so the file says what
/// ran.
compiler::StageSettings settings_in_effect(const grammar::TaskSpec& task, std::optional<unsigned> seed, const SolveLimits& solve,
                                           const PlanLimits& plan);

/// The compile stage: system.eqs, system.canonical.eqs, planner.yaml (with the settings in
/// effect for these limits), summary.json.
std::unique_ptr<Stage> make_compile_stage(SolveLimits solve = {}, PlanLimits plan = {});

/// The solve stage (thesis §3.3): grasp.json.
std::unique_ptr<Stage> make_solve_stage(SolveLimits limits = {});

/// The quality stage (thesis ch.4, Algorithm 4.2 at one grasp): quality.json, the task's quality
/// criteria evaluated at the solve stage's grasp.json (grasp_quality.h).
std::unique_ptr<Stage> make_quality_stage();

/// True when the task has quality criteria, for the quality stage to evaluate.
bool has_quality_stage(const grammar::TaskSpec& task);

/// The plan stage (thesis ch.7): path.json, a ROS-JointTrajectory-like approach path from the
/// task's start to its goal (given in the plan block, or from grasp.json), with statistics.
/// Exists only when taskgrasp is built with the planner (TASKGRASP_PLANNER).
std::unique_ptr<Stage> make_plan_stage(PlanLimits limits = {});

/// Every file a run directory may hold: manifest.json, timings.json and each stage's outputs.
/// --force replaces a run directory only when it holds nothing else.
std::vector<std::string> artefact_names();

/// The checks of the spec that the stages make before they run (each collision mesh read; for
/// a task, its systems built; for a plan stage, the posture set, the start, and a goal the
/// block gives), without running them: so that `validate` passing means `run` will not
/// reject the spec. Throws grammar::SpecError at the value concerned.
void check_runnable(const grammar::LoadedSpec& loaded);

/// True when the planner is built in and the task has an arm, a scene and a plan block.
bool has_plan_stage(const grammar::TaskSpec& task);

/// The plan block's checks of check_runnable (the scene, the posture set, the start, a goal the
/// block gives) for a task with has_plan_stage; nothing otherwise. The verbs that write a run
/// make them before any stage, so that they refuse what validate refuses, and before the
/// solve stage, whose reach check sets up the approach. Throws grammar::SpecError.
void check_plan_stage_inputs(const grammar::TaskSpec& task);

/// The stages for this task: compile, solve (unless the plan block gives its goal directly),
/// quality after solve when has_quality_stage(task), and plan when has_plan_stage(task).
std::vector<std::unique_ptr<Stage>> available_stages(const grammar::TaskSpec& task, SolveLimits limits, PlanLimits plan = {});

struct PipelineResult {
  StageStatus status = StageStatus::kOk;
  std::string message;                ///< the failing stage's message
  std::vector<std::string> summaries; ///< "stage: message" of each stage that succeeded with one
};

/// Runs `stages` in order into `out`, then writes manifest.json (spec hash, tool and dependency
/// versions, the command line's seed, per-stage status, seed, timing, inputs and outputs). Stops at the
/// first stage that is not kOk. `seed` is the command line's --seed, if given; `progress`
/// is passed to every stage.
PipelineResult run_pipeline(const CompiledTask& task, const std::vector<std::unique_ptr<Stage>>& stages, RunDirectory& out,
                            std::optional<unsigned> seed, Progress progress = {});

}  // namespace taskgrasp::runtime
