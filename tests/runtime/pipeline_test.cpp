// The pipeline's manifest: each stage's inputs (the declared artefacts an earlier stage wrote)
// and outputs (what it wrote), so that a run says what came from what.
#include "taskgrasp/runtime/compiled_task.h"
#include "taskgrasp/grammar/file_digest.h"
#include "taskgrasp/runtime/run_directory.h"
#include "taskgrasp/runtime/stage.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <random>

namespace taskgrasp {
namespace {
namespace fs = std::filesystem;

// A stage that reads `reads` if there and writes `writes`.
class FakeStage final : public runtime::Stage {
 public:
  FakeStage(std::string name, std::vector<std::string> reads, std::string writes,
            runtime::StageStatus status = runtime::StageStatus::kOk)
      : name_(std::move(name)), reads_(std::move(reads)), writes_(std::move(writes)), status_(status) {}
  std::string name() const override { return name_; }
  std::vector<std::string> inputs() const override { return reads_; }
  std::vector<std::string> outputs() const override { return {writes_}; }
  runtime::StageOutcome run(runtime::StageContext& ctx) const override {
    ctx.out.write(writes_, "{}");
    return {status_, "", std::nullopt, {}};
  }

 private:
  std::string name_;
  std::vector<std::string> reads_;
  std::string writes_;
  runtime::StageStatus status_;
};

TEST(Pipeline, TheManifestSaysWhatEachStageReadAndWrote) {
  const fs::path dir = fs::temp_directory_path() / ("tg_pipeline_" + std::to_string(std::random_device{}()));
  const auto task = runtime::compile_task_file(testing::source_path("examples/default.yaml"), runtime::default_load_options());
  std::vector<std::unique_ptr<runtime::Stage>> stages;
  stages.push_back(std::make_unique<FakeStage>("solve", std::vector<std::string>{}, "grasp.json"));
  stages.push_back(std::make_unique<FakeStage>("plan", std::vector<std::string>{"grasp.json", "summary.json"}, "path.json"));
  {
    runtime::RunDirectory out(dir, false);
    runtime::run_pipeline(task, stages, out, std::nullopt);
    out.commit();
  }
  std::ifstream in(dir / "manifest.json");
  const auto m = nlohmann::json::parse(in);
  ASSERT_EQ(m["stages"].size(), 2u);
  EXPECT_EQ(m["stages"][0]["inputs"], nlohmann::json::array());
  EXPECT_EQ(m["stages"][0]["outputs"], nlohmann::json::array({"grasp.json"}));
  EXPECT_EQ(m["stages"][1]["inputs"], nlohmann::json::array({"grasp.json"}));  // summary.json: no stage wrote it
  EXPECT_EQ(m["stages"][1]["outputs"], nlohmann::json::array({"path.json"}));
  // Each artefact's digest as written, and no time in the manifest: those are in timings.json.
  for (const char* name : {"grasp.json", "path.json"}) EXPECT_EQ(m["sha256"][name], grammar::file_sha256(dir / name)) << name;
  EXPECT_FALSE(m["sha256"].contains("manifest.json"));
  for (const auto& s : m["stages"]) EXPECT_FALSE(s.contains("seconds"));
  std::ifstream tin(dir / "timings.json");
  const auto t = nlohmann::json::parse(tin);
  ASSERT_EQ(t["stages"].size(), 2u);
  EXPECT_EQ(t["stages"][1]["stage"], "plan");
  EXPECT_GE(t["stages"][1]["seconds"].get<double>(), 0.0);
  // The next run into it replaces that run, but not once one of its artefacts is edited.
  EXPECT_NO_THROW(runtime::RunDirectory(dir, true));
  std::ofstream(dir / "path.json", std::ios::app) << " ";
  try {
    runtime::RunDirectory again(dir, true);
    ADD_FAILURE() << "an edited artefact was about to be replaced";
  } catch (const runtime::UsageError& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + " holds path.json changed since taskgrasp wrote it (not the SHA-256 its manifest.json records); "
                                                      "--force would lose that change: move it away first, or choose another output directory");
  }
  fs::remove_all(dir);
}

TEST(Pipeline, AStageWithoutAnAnswerSaysSoAndTheRestAreListedAsNotRun) {
  const fs::path dir = fs::temp_directory_path() / ("tg_pipeline_" + std::to_string(std::random_device{}()));
  const auto task = runtime::compile_task_file(testing::source_path("examples/default.yaml"), runtime::default_load_options());
  std::vector<std::unique_ptr<runtime::Stage>> stages;
  stages.push_back(std::make_unique<FakeStage>("solve", std::vector<std::string>{}, "grasp.json", runtime::StageStatus::kUnreachable));
  stages.push_back(std::make_unique<FakeStage>("plan", std::vector<std::string>{"grasp.json"}, "path.json"));
  {
    runtime::RunDirectory out(dir, false);
    EXPECT_EQ(runtime::run_pipeline(task, stages, out, std::nullopt).status, runtime::StageStatus::kUnreachable);
    out.commit();
  }
  std::ifstream in(dir / "manifest.json");
  const auto m = nlohmann::json::parse(in);
  ASSERT_EQ(m["stages"].size(), 2u);
  EXPECT_EQ(m["stages"][0]["status"], "unreachable");
  EXPECT_EQ(m["stages"][1]["status"], "not run");
  EXPECT_EQ(m["stages"][1]["reason"], "solve gave no answer");
  EXPECT_EQ(m["stages"][1]["outputs"], nlohmann::json::array());
  EXPECT_FALSE(fs::exists(dir / "path.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace taskgrasp
