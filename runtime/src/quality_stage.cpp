// The quality stage: the task's quality criteria at the solve stage's grasp (grasp_quality.h),
// into quality.json. It reads the grasp from grasp.json, as any reader of the run would.
#include "taskgrasp/runtime/grasp_artefact.h"
#include "taskgrasp/runtime/grasp_quality.h"
#include "taskgrasp/runtime/stage.h"

namespace taskgrasp::runtime {
namespace {

class QualityStage final : public Stage {
 public:
  std::string name() const override { return "quality"; }
  std::vector<std::string> inputs() const override { return {"grasp.json"}; }
  std::vector<std::string> outputs() const override { return {"quality.json"}; }
  StageOutcome run(StageContext& ctx) const override {
    const grammar::TaskSpec& task = ctx.task.task();
    // Read as any reader of the run would, and re-verified there: every contact holds.
    const compiler::Configuration cfg = read_grasp_json(ctx.out.read("grasp.json"), "grasp.json", &task);
    const QualityReport report = evaluate_quality(task, cfg);
    ctx.out.write("quality.json", quality_json(task, report));
    StageOutcome o;
    // A grasp below a threshold is an outcome, not a failure of the stage: quality.json says
    // why, and the run exits 4 (nothing is claimed of the task: another grasp may meet them).
    o.status = report.accepted ? StageStatus::kOk : StageStatus::kRejected;
    o.message = report.accepted ? quality_summary(report) : "quality: " + quality_summary(report);  // a failing stage's line is not prefixed
    return o;
  }
};

}  // namespace

bool has_quality_stage(const grammar::TaskSpec& task) { return !task.quality.criteria.empty(); }

std::unique_ptr<Stage> make_quality_stage() { return std::make_unique<QualityStage>(); }

}  // namespace taskgrasp::runtime
