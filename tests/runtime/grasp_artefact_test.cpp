// grasp.json and the independent grasp check: planted grasps pass, perturbed ones fail, and
// the artefact carries the keys downstream tools rely on.
#include "taskgrasp/runtime/grasp_artefact.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace taskgrasp {
namespace {

TEST(GraspCheck, PlantedGraspsPassAndPerturbedOnesFail) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  for (unsigned seed = 1; seed <= 10; ++seed) {
    compiler::Configuration cfg;
    const auto task = testing::planted_task(hand, {"index.tip", "thumb.tip", "palm.center"}, compiler::random_angles(hand, seed), cfg);
    const auto ok = runtime::check_grasp(task, cfg);
    EXPECT_TRUE(ok.ok()) << ok.max_residual << " " << ok.max_gap_mm;
    auto moved = cfg;
    moved.angles["index.pip"] += 1e-3;
    moved.angles["index.dip"] += 1e-3;
    EXPECT_FALSE(runtime::check_grasp(task, moved).ok());
    auto outside = cfg;
    outside.angles["thumb.base"] = -0.1;  // below its [0, 90] deg limit
    EXPECT_GT(runtime::check_grasp(task, outside).max_limit_violation, 0.09);
  }
}

TEST(GraspArtefact, HasTheDocumentedKeysAndIsDeterministic) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  compiler::Configuration cfg;
  const auto task = testing::planted_task(hand, {"index.tip", "thumb.tip"}, compiler::random_angles(hand, 3), cfg);
  runtime::GraspReport r{"feasible", &cfg, "residual", "test", {{"boxes", 1}}};
  const std::string text = runtime::grasp_json(task, r);
  EXPECT_EQ(text, runtime::grasp_json(task, r));
  const auto j = nlohmann::json::parse(text);
  for (const char* k : {"status", "joints", "links", "object_pose", "contacts", "patches", "residuals", "certificate", "stats"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["joints"].size(), 17u);  // 4 fingers x 4 angles + thumb base
  EXPECT_EQ(j["contacts"].size(), 2u);
  EXPECT_EQ(j["contacts"][0]["hand_patch"], "index.tip");
  EXPECT_LT(j["contacts"][0]["gap"].get<double>(), 1e-9);
  EXPECT_EQ(j["patches"]["index.tip"]["degree"], nlohmann::json::array({2, 2}));
  EXPECT_EQ(j["patches"]["index.tip"]["control_points"].size(), 3u);
  EXPECT_EQ(j["links"]["palm"]["rotation"][0][0], 1.0);
}

}  // namespace
}  // namespace taskgrasp
