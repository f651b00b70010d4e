// grasp.json and the independent grasp check: planted grasps pass, perturbed ones fail, and
// the artefact carries the keys downstream tools rely on.
#include "taskgrasp/runtime/grasp_artefact.h"
#include "taskgrasp/runtime/run_directory.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <map>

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
  runtime::GraspReport r{"feasible", &cfg, "residual", "test", {{"boxes", 1}}, {}, {}};
  const std::string text = runtime::grasp_json(task, r);
  EXPECT_EQ(text, runtime::grasp_json(task, r));
  const auto j = nlohmann::json::parse(text);
  for (const char* k : {"status", "joints", "links", "object_pose", "contacts", "hand_patches", "object_patches", "residuals",
                        "certificate", "stats"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["joints"].size(), 17u);  // 4 fingers x 4 angles + thumb base
  EXPECT_EQ(j["contacts"].size(), 2u);
  EXPECT_EQ(j["contacts"][0]["hand_patch"], "index.tip");
  EXPECT_LT(j["contacts"][0]["gap"].get<double>(), 1e-9);
  EXPECT_EQ(j["hand_patches"]["index.tip"]["degree"], nlohmann::json::array({2, 2}));
  EXPECT_EQ(j["hand_patches"]["index.tip"]["control_points"].size(), 3u);
  EXPECT_EQ(j["links"]["palm"]["rotation"][0][0], 1.0);
}

#if TASKGRASP_HAS_PLANNER
TEST(GraspInterference, ReportsTheLinksInsideTheObjectButNotTheOnesInContact) {
  // The SA hand open, a ball of 15 mm radius as the object's collision geometry, placed in the
  // palm frame: far away, then on the index finger's middle phalanx (inside the object: an
  // overlap the contact equations allow), then on its distal one (the link in contact).
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  compiler::Configuration cfg;
  grammar::TaskSpec task = testing::planted_task(hand, {"index.tip"}, compiler::random_angles(hand, 3), cfg);
  grammar::GeometrySpec ball;
  ball.shape = grammar::GeometrySpec::Shape::kSphere;
  ball.size_mm = {15, 0, 0};
  task.object.collision = {ball};
  compiler::Configuration open;
  for (const auto& n : compiler::angle_names(hand)) open.angles[n] = 0.0;
  const auto links = compiler::forward_kinematics(hand, open.angles);
  const auto at = [&](const Eigen::Vector3d& p) {
    compiler::Configuration c = open;
    c.object_position_mm = p;
    return *runtime::grasp_interference(task, c);
  };
  const auto far = at({1000, 0, 0});
  EXPECT_TRUE(far.pairs.empty());
  EXPECT_EQ(far.contact_links, std::vector<std::string>{"index.distal"});
  const Eigen::Vector3d middle = links.at("index.middle").position_mm + links.at("index.middle").rotation * Eigen::Vector3d(15, 0, 0);
  const auto inside = at(middle);
  ASSERT_FALSE(inside.pairs.empty());
  EXPECT_NE(std::find(inside.pairs.begin(), inside.pairs.end(), std::pair<std::string, std::string>{"hand:index.middle", "object"}),
            inside.pairs.end());
  // On the index's pad (the link in contact): touching it is no overlap, 2 mm into the pad's
  // phalanx neither (within kContactMarginMm), 5 mm is one.
  const auto& d = links.at("index.distal");
  const auto on_pad = [&](double depth_mm) -> Eigen::Vector3d { return d.position_mm + d.rotation * Eigen::Vector3d(18, 0, -10 - 15 + depth_mm); };
  const std::pair<std::string, std::string> index_in_object{"hand:index.distal", "object"};
  const auto has = [](const auto& pairs, const auto& p) { return std::find(pairs.begin(), pairs.end(), p) != pairs.end(); };
  EXPECT_FALSE(has(at(on_pad(0)).pairs, index_in_object));
  EXPECT_FALSE(has(at(on_pad(2)).pairs, index_in_object));
  EXPECT_TRUE(has(at(on_pad(5)).pairs, index_in_object));
  EXPECT_EQ(at(on_pad(5)).contact_links_unchecked, std::vector<std::string>{});
  const Eigen::Vector3d distal = d.position_mm + d.rotation * Eigen::Vector3d(40, 0, 0);
  task.contacts.front().hand_patch = "thumb.tip";  // the same ball, the index no longer in contact
  const auto uncontacted = at(distal).pairs;
  EXPECT_NE(std::find(uncontacted.begin(), uncontacted.end(), std::pair<std::string, std::string>{"hand:index.distal", "object"}),
            uncontacted.end());
  task.contacts.front().hand_patch = "index.tip";
  // One check for many grasps (the solver's refusals) moves the object: it answers as a fresh
  // model at each pose, in any order.
  const runtime::GraspInterferenceCheck check(task);
  for (const Eigen::Vector3d& p : {middle, Eigen::Vector3d(1000, 0, 0), distal, middle}) {
    compiler::Configuration c = open;
    c.object_position_mm = p;
    EXPECT_EQ(check(c)->pairs, at(p).pairs) << p.transpose();
  }
  // The artefact says what was checked.
  runtime::GraspReport r{"feasible", &cfg, "residual", "test", {}, inside, {}};
  const auto j = nlohmann::json::parse(runtime::grasp_json(task, r));
  EXPECT_EQ(j["interference"]["checked"], true);
  EXPECT_EQ(j["interference"]["pairs"][0].size(), 2u);
  EXPECT_EQ(j["interference"]["contact_links"], nlohmann::json::array({"index.distal"}));
  EXPECT_EQ(j["interference"]["without_geometry"], nlohmann::json::array()) << "every SA hand link and the ball have geometry";
  // What has no geometry is in no pair, and the artefact says so rather than claim it clear.
  task.object.collision.clear();
  task.hand.collision.erase(std::remove_if(task.hand.collision.begin(), task.hand.collision.end(),
                                           [](const grammar::GeometrySpec& g) { return g.link == "thumb.base"; }),
                            task.hand.collision.end());
  const auto bare = at(middle);
  EXPECT_EQ(bare.without_geometry, (std::vector<std::string>{"hand:thumb.base", "object"}));
  for (const auto& [a, b] : bare.pairs) EXPECT_NE(b, "object") << a;
}
#endif

TEST(GraspArtefact, ReadsBackTheConfigurationItWrote) {
  // One module writes grasp.json and reads it for the plan stage: joints and object pose
  // come back bit-exactly (shortest round-trip numbers); other files are clear errors.
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  compiler::Configuration cfg;
  const auto task = testing::planted_task(hand, {"index.tip", "thumb.tip"}, compiler::random_angles(hand, 5), cfg);
  const std::string text = runtime::grasp_json(task, {"feasible", &cfg, "residual", "test", {}, {}, {}});
  const compiler::Configuration back = runtime::read_grasp_json(text, "grasp.json");
  for (const auto& [name, q] : back.angles) EXPECT_EQ(q, cfg.angles.count(name) ? cfg.angles.at(name) : 0.0) << name;
  EXPECT_EQ(back.angles.size(), 17u);
  EXPECT_EQ(back.object_rotation, cfg.object_rotation);
  EXPECT_EQ(back.object_position_mm, cfg.object_position_mm);
  const auto error_of = [](const std::string& t) {
    try {
      runtime::read_grasp_json(t, "g.json");
    } catch (const runtime::UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("[1, 2]"), "g.json: not a grasp artefact (a JSON array, not an object)");
  EXPECT_EQ(error_of(runtime::grasp_json(task, {"limit", nullptr, "none", "", {}, {}, {}})), "g.json: the grasp is not feasible (status 'limit')");
  EXPECT_EQ(error_of("{\"status\": \"feasible\"}").rfind("g.json: its joints or object_pose are missing or malformed", 0), 0u);
  EXPECT_EQ(error_of("{").rfind("g.json: not JSON: ", 0), 0u);
}

// A patch of grasp.json, as a Bézier patch again.
grammar::BezierPatch patch_of(const nlohmann::json& p) {
  std::vector<Eigen::Vector3d> points;
  for (const auto& row : p["control_points"])
    for (const auto& q : row) points.emplace_back(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
  return {p["degree"][0].get<int>(), p["degree"][1].get<int>(), std::move(points)};
}

Eigen::Vector3d in_frame(const nlohmann::json& pose, const Eigen::Vector3d& x) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r(i, k) = pose["rotation"][i][k].get<double>();
  return r * x + Eigen::Vector3d(pose["position"][0].get<double>(), pose["position"][1].get<double>(), pose["position"][2].get<double>());
}

// Every contact point can be rebuilt from grasp.json alone, on both sides: the hand patch at
// hand_params in its link's pose, the whole object patch at object_patch_params in the
// object's pose, even when hand and object patches share names and two contacts use one
// object patch over different regions.
TEST(GraspArtefact, EveryContactPointIsRebuiltFromTheArtefactAlone) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  compiler::Configuration cfg;
  auto task = testing::planted_task(hand, {"index.tip", "thumb.tip"}, compiler::random_angles(hand, 5), cfg);
  // The object patches take the hand patches' names (the loader allows it: another side).
  std::map<std::string, std::array<double, 4>> params;
  for (std::size_t k = 0; k < task.contacts.size(); ++k) {
    auto& c = task.contacts[k];
    const auto prm = cfg.contact_params.at(c.name());
    task.object.patches[k].name = c.hand_patch;
    c.object_patch = c.hand_patch;
    params[c.name()] = {prm[0], prm[1], prm[2], prm[3]};
  }
  // The thumb's contact over the region s in [0.5, 1]: the whole patch's s = 0.5 is its s = 0.
  task.contacts[1].object_s = {0.5, 1.0};
  ASSERT_DOUBLE_EQ(params.at(task.contacts[1].name())[2], 0.5);
  params.at(task.contacts[1].name())[2] = 0.0;
  cfg.contact_params = params;
  ASSERT_TRUE(runtime::check_grasp(task, cfg).ok());

  runtime::GraspReport r{"feasible", &cfg, "residual", "test", {{"boxes", 1}}, {}, {}};
  const auto j = nlohmann::json::parse(runtime::grasp_json(task, r));
  ASSERT_EQ(j["hand_patches"].size(), 2u);
  ASSERT_EQ(j["object_patches"].size(), 2u);
  EXPECT_EQ(j["contacts"][1]["object_region"]["s"], nlohmann::json::array({0.5, 1.0}));
  EXPECT_EQ(j["contacts"][1]["object_patch_params"][0], 0.5);
  for (const auto& c : j["contacts"]) {
    const Eigen::Vector3d point(c["point"][0].get<double>(), c["point"][1].get<double>(), c["point"][2].get<double>());
    const auto& hp = j["hand_patches"][c["hand_patch"].get<std::string>()];
    const Eigen::Vector3d on_hand =
        in_frame(j["links"][hp["link"].get<std::string>()], patch_of(hp).evaluate(c["hand_params"][0].get<double>(), c["hand_params"][1].get<double>()));
    const Eigen::Vector3d on_object = in_frame(j["object_pose"], patch_of(j["object_patches"][c["object_patch"].get<std::string>()])
                                                                  .evaluate(c["object_patch_params"][0].get<double>(),
                                                                            c["object_patch_params"][1].get<double>()));
    EXPECT_LT((on_hand - point).norm(), 1e-9) << c["hand_patch"];
    EXPECT_LT((on_object - point).norm(), 1e-9) << c["object_patch"];
  }
}

}  // namespace
}  // namespace taskgrasp
