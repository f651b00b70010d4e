// CollisionModel (planner/collision_model.h): which pairs are checked, hand-constructed colliding
// and free configurations (self and environment), solids wholly inside others (primitives and
// convex meshes), the distance query against a hand-computed clearance, and the JointVector form.
// The time per check is in bench/collision_bench.cpp.

#include "planner_test_support.h"

#include "taskgrasp/planner/collision_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace {

using namespace taskgrasp::planner;
using namespace taskgrasp::planner::testing;
using taskgrasp::grammar::GeometrySpec;
using taskgrasp::grammar::ObjectSpec;
using taskgrasp::grammar::SceneSpec;

GeometrySpec box_at(const Eigen::Vector3d& centre_mm, const Eigen::Vector3d& size_mm) {
  GeometrySpec g;
  g.shape = GeometrySpec::Shape::kBox;
  g.size_mm = size_mm;
  g.pose.position_mm = centre_mm;
  return g;
}

SceneSpec scene_with(std::vector<GeometrySpec> obstacles) {
  SceneSpec s;
  s.name = "test";
  s.obstacles = std::move(obstacles);
  return s;
}

bool has_pair(const std::vector<BodyPair>& pairs, const std::string& a, const std::string& b) {
  return std::any_of(pairs.begin(), pairs.end(), [&](const BodyPair& p) {
    return (p.first == a && p.second == b) || (p.first == b && p.second == a);
  });
}

TEST(CollisionModel, BodiesAndPairs) {
  const CollisionModel model(tx90(), sah(), scene_with({box_at({800, 0, 300}, {100, 100, 100})}), nullptr);
  const auto& bodies = model.bodies();
  EXPECT_EQ(bodies.size(), 7u + 14u + 1u);  // 7 arm links with geometry, 14 hand links, 1 obstacle
  const auto& self = model.self_pairs();
  // Adjacent (one joint apart) or rigid: not checked.
  EXPECT_FALSE(has_pair(self, "arm:link_1", "arm:link_2"));
  EXPECT_FALSE(has_pair(self, "arm:link_5", "hand:palm"));
  EXPECT_FALSE(has_pair(self, "arm:link_6", "hand:palm"));
  EXPECT_FALSE(has_pair(self, "arm:link_6", "hand:index.proximal"));
  EXPECT_FALSE(has_pair(self, "hand:palm", "hand:thumb.base"));
  EXPECT_FALSE(has_pair(self, "hand:index.proximal", "hand:index.middle"));
  // Two or more joints apart: checked.
  EXPECT_TRUE(has_pair(self, "arm:base_link", "arm:link_2"));
  EXPECT_TRUE(has_pair(self, "arm:link_2", "arm:link_4"));
  EXPECT_TRUE(has_pair(self, "arm:link_4", "hand:palm"));
  EXPECT_TRUE(has_pair(self, "arm:link_6", "hand:thumb.proximal"));
  EXPECT_TRUE(has_pair(self, "hand:palm", "hand:index.middle"));
  EXPECT_TRUE(has_pair(self, "hand:index.proximal", "hand:middle.proximal"));
  EXPECT_TRUE(has_pair(self, "hand:index.proximal", "hand:index.distal"));
  // The base does not move: not checked against the scene.
  const auto& env = model.environment_pairs();
  EXPECT_FALSE(has_pair(env, "arm:base_link", "obstacle:0"));
  EXPECT_TRUE(has_pair(env, "arm:link_1", "obstacle:0"));
  EXPECT_TRUE(has_pair(env, "hand:thumb.distal", "obstacle:0"));
  EXPECT_EQ(env.size(), (7u - 1u + 14u) * 1u);
}

TEST(CollisionModel, HomeAndOpenHandAreFree) {
  const CollisionModel model(tx90(), sah(), scene_with({}), nullptr);
  Configuration x;
  EXPECT_FALSE(model.in_collision(x)) << (model.colliding_pairs(x).empty() ? std::string()
                                                                             : model.colliding_pairs(x)[0].first + " / " +
                                                                                   model.colliding_pairs(x)[0].second);
  // A typical pose in front of the robot, hand half closed.
  x.arm_rad = {deg(10), deg(40), deg(80), 0, deg(50), 0};
  for (const char* f : {"index", "middle", "ring"}) {
    x.hand_rad[std::string(f) + ".mcp.flexion"] = deg(30);
    x.hand_rad[std::string(f) + ".pip"] = deg(30);
  }
  x.hand_rad["thumb.base"] = deg(45);
  const auto pairs = model.colliding_pairs(x);
  EXPECT_TRUE(pairs.empty()) << pairs.front().first << " / " << pairs.front().second;
  EXPECT_FALSE(model.arm_self_collision(x.arm_rad));
}

TEST(CollisionModel, FingersAbductedIntoEachOther) {
  const CollisionModel model(tx90(), sah(), scene_with({}), nullptr);
  // Abduction turns about the palm's x axis: +15 deg tilts the index finger (at y = +40) towards
  // the middle finger (y = 0); 127.8 mm out the gap closes from 40 to 7 mm, less than the two
  // 10 mm radii. -15 deg tilts it away, towards nothing.
  Configuration x;
  x.hand_rad["index.mcp.abduction"] = deg(15);
  EXPECT_TRUE(model.self_collision(x));
  const auto pairs = model.colliding_pairs(x);
  EXPECT_TRUE(has_pair(pairs, "hand:index.distal", "hand:middle.distal"));
  for (const auto& p : pairs) {
    EXPECT_TRUE(p.first.rfind("hand:index.", 0) == 0 || p.second.rfind("hand:index.", 0) == 0) << p.first << " / " << p.second;
    EXPECT_TRUE(p.first.rfind("hand:middle.", 0) == 0 || p.second.rfind("hand:middle.", 0) == 0) << p.first << " / " << p.second;
  }
  EXPECT_FALSE(model.environment_collision(x));
  x.hand_rad["index.mcp.abduction"] = deg(-15);
  EXPECT_FALSE(model.in_collision(x));
}

TEST(CollisionModel, ArmFoldedOntoItself) {
  const CollisionModel model(tx90(), sah(), scene_with({}), nullptr);
  // Upper arm horizontal, forearm folded back 145 deg: the forearm (r 60) against the upper arm
  // (r 70) with only the 50 mm lateral offset between their axes.
  const ArmAngles q{0, deg(90), deg(145), 0, 0, 0};
  EXPECT_TRUE(model.arm_self_collision(q));
  Configuration x;
  x.arm_rad = q;
  EXPECT_TRUE(model.self_collision(x));
  EXPECT_TRUE(has_pair(model.colliding_pairs(x), "arm:link_2", "arm:link_4"));
  // The same elbow unfolded is free.
  x.arm_rad = {0, deg(90), deg(30), 0, 0, 0};
  EXPECT_FALSE(model.self_collision(x));
}

// The envelopes' own limits, which specs/arms/tools/gen_tx90.py and tx90.yaml document: the
// arm-only self pairs first collide at a wrist bend of 98.5 deg and an elbow fold of 103.2 deg
// (either sign, the other joints at zero; neither pair depends on them), inside the published
// limits of the URDF.
TEST(CollisionModel, EnvelopesBindBeforeThePublishedLimits) {
  const ArmModel arm = tx90();
  const CollisionModel model(arm, sah(), scene_with({}), nullptr);
  const auto self_at = [&](std::size_t joint, double q_deg) {
    ArmAngles q{};
    q[joint] = deg(q_deg);
    return model.arm_self_collision(q);
  };
  for (const double sign : {1.0, -1.0}) {
    EXPECT_FALSE(self_at(4, sign * 98.4));
    EXPECT_TRUE(self_at(4, sign * 98.6));
    EXPECT_FALSE(self_at(2, sign * 103.1));
    EXPECT_TRUE(self_at(2, sign * 103.3));
  }
  EXPECT_NEAR(arm.joints()[4].limits.hi, deg(140), 1e-9);
  EXPECT_NEAR(arm.joints()[4].limits.lo, deg(-115), 1e-9);
  EXPECT_NEAR(arm.joints()[2].limits.hi, deg(145), 1e-9);
  // With the (open) hand on the flange, bent just short of that bend, at every 15 deg of
  // joint_6: still free, so the hand does not narrow it there.
  Configuration x;
  for (double q6 = -180; q6 < 180; q6 += 15) {
    x.arm_rad = {0, 0, 0, 0, deg(98.0), deg(q6)};
    EXPECT_FALSE(model.self_collision(x)) << "joint_6 " << q6;
  }
}

TEST(CollisionModel, ObstacleAtThePalm) {
  // Home: palm frame at (50, 50, 1458), z up; the palm box [40 x 110 x 150] centred at
  // (-8, 0, 72) in it spans x 22..62, y -5..105, z 1455..1605 in the world.
  const GeometrySpec at_palm = box_at({42, 50, 1530}, {30, 30, 30});
  const CollisionModel model(tx90(), sah(), scene_with({at_palm}), nullptr);
  Configuration x;
  EXPECT_TRUE(model.in_collision(x));
  EXPECT_TRUE(model.environment_collision(x));
  EXPECT_FALSE(model.self_collision(x));
  const auto pairs = model.colliding_pairs(x);
  // The box lies wholly inside the palm box: no triangles cross; the point-in-solid test finds it.
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], (BodyPair{"hand:palm", "obstacle:0"}));
}

/// At home, with `obstacle` around the index finger's distal and middle phalanges (crossing
/// only the proximal one's surface): all three collide with it, the middle finger does not.
void expect_index_tip_phalanges_inside(const GeometrySpec& obstacle) {
  const CollisionModel model(tx90(), sah(), scene_with({obstacle}), nullptr);
  const auto pairs = model.colliding_pairs(Configuration{});
  EXPECT_TRUE(has_pair(pairs, "hand:index.proximal", "obstacle:0"));
  EXPECT_TRUE(has_pair(pairs, "hand:index.middle", "obstacle:0"));
  EXPECT_TRUE(has_pair(pairs, "hand:index.distal", "obstacle:0"));
  EXPECT_FALSE(has_pair(pairs, "hand:middle.distal", "obstacle:0"));
}

TEST(CollisionModel, RobotBodyInsideASolidObstacle) {
  // A box around the whole index distal and middle phalanges (home: index finger along world z
  // at x 35.7..55.7, y 80.2..100.2): their surfaces never cross the box's, only the proximal
  // phalanx crosses its bottom face. The point-in-solid test reports all three.
  const GeometrySpec around = box_at({45.7, 90.16, 1716}, {60, 40, 120});
  expect_index_tip_phalanges_inside(around);
}

TEST(CollisionModel, RobotBodyInsideAConvexMeshObstacle) {
  // The same region as a closed convex mesh: the box above as an OFF polytope. Its faces cross
  // only the proximal phalanx; the distal and middle ones lie wholly inside, and the convex
  // test (not crossing triangles) sees them.
  GeometrySpec mesh;
  mesh.shape = GeometrySpec::Shape::kMesh;
  mesh.mesh_path = source_path("tests/planner/data/box_60x40x120.off");
  mesh.pose.position_mm = {45.7, 90.16, 1716};
  expect_index_tip_phalanges_inside(mesh);
}

TEST(CollisionModel, JointVectorChecksAsTheConfiguration) {
  // Random configurations, by name and in the model's order, give the same answers.
  const auto scene = load<SceneSpec>("specs/scenes/cans_on_desk.yaml");
  const ObjectSpec can = load<ObjectSpec>("specs/objects/can.yaml");
  const CollisionModel model(tx90(), sah(), scene, &can);
  std::mt19937_64 rng(3);
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    Configuration x;
    for (std::size_t k = 0; k < kArmJoints; ++k)
      x.arm_rad[k] = std::uniform_real_distribution<double>(tx90().joints()[k].limits.lo, tx90().joints()[k].limits.hi)(rng);
    for (const auto& j : sah().joints)
      for (const auto& a : j.angles) x.hand_rad[a.name] = std::uniform_real_distribution<double>(a.limits.lo, a.limits.hi)(rng);
    const JointVector v = model.joint_vector(x);
    ASSERT_EQ(v.hand_rad.size(), model.hand_angle_names().size());
    const bool c = model.in_collision(x);
    EXPECT_EQ(model.in_collision(v), c);
    EXPECT_EQ(model.finger_collision(v), model.finger_collision(x));
    EXPECT_EQ(c, model.arm_collision(x.arm_rad) || model.finger_collision(v));
    hits += c;
  }
  EXPECT_GT(hits, 0);
  EXPECT_LT(hits, 300);
  EXPECT_THROW(model.in_collision(JointVector{}), std::invalid_argument);
}

TEST(CollisionModel, DistanceToABoxBehindTheWrist) {
  // A box whose +x face is the plane x = 0, for z 1440..1600, behind the home pose: the nearest
  // robot body is link_6's cylinder (axis at x = 50, circumscribed radius 40 / cos(7.5 deg)),
  // whose vertex at 180 deg lies at x = 50 - 40 / cos(pi / 24).
  const GeometrySpec behind = box_at({-100, 50, 1520}, {200, 400, 160});
  const CollisionModel model(tx90(), sah(), scene_with({behind}), nullptr);
  const Configuration home;
  ASSERT_FALSE(model.in_collision(home));
  const DistanceResult d = model.environment_distance(home);
  const double expected = 50.0 - 40.0 / std::cos(std::numbers::pi / 24);
  EXPECT_NEAR(d.distance_mm, expected, 1e-6);
  EXPECT_EQ(d.pair.first, "arm:link_6");
  EXPECT_EQ(d.pair.second, "obstacle:0");
  EXPECT_NEAR(d.point_first_mm.x(), expected, 1e-6);
  EXPECT_NEAR(d.point_second_mm.x(), 0.0, 1e-6);
  // Over all pairs the straight fingers are closer to themselves: the proximal and distal
  // phalanges' capsules are 97.8 - 67.8 - 2 x 10 mm apart (less the circumscription).
  const DistanceResult all = model.distance(home);
  EXPECT_LE(all.distance_mm, d.distance_mm);
  EXPECT_EQ(all.distance_mm, model.self_distance(home).distance_mm);
  EXPECT_NEAR(model.self_distance(home).distance_mm, 10.0, 0.5);
  // Tilt the arm forward (joint 2): the wrist drops below the box's bottom, the distance grows.
  Configuration tilted;
  tilted.arm_rad[1] = deg(30);
  EXPECT_GT(model.environment_distance(tilted).distance_mm, expected + 50);
  // In collision: distance 0 with a colliding pair.
  const CollisionModel hit(tx90(), sah(), scene_with({box_at({42, 50, 1530}, {60, 60, 60})}), nullptr);
  const DistanceResult z = hit.environment_distance(home);
  EXPECT_EQ(z.distance_mm, 0.0);
  EXPECT_EQ(z.pair.second, "obstacle:0");
}

TEST(CollisionModel, ObjectCountsUnlessDisabled) {
  const ObjectSpec can = load<ObjectSpec>("specs/objects/can.yaml");
  SceneSpec scene = scene_with({});
  scene.object_pose.position_mm = {20, 50, 1520};  // the can (r 33, 122 tall) standing in the palm
  const CollisionModel with(tx90(), sah(), scene, &can);
  EXPECT_TRUE(with.environment_collision(Configuration{}));
  EXPECT_TRUE(has_pair(with.colliding_pairs(Configuration{}), "hand:palm", "object"));
  CollisionOptions options;
  options.object_is_obstacle = false;
  const CollisionModel without(tx90(), sah(), scene, &can, options);
  EXPECT_FALSE(without.in_collision(Configuration{}));
  EXPECT_EQ(std::find(without.bodies().begin(), without.bodies().end(), "object"), without.bodies().end());
}

TEST(CollisionModel, ArmBaseInTheWorld) {
  // The same obstacle relative to the arm, with the arm moved and turned in the world.
  SceneSpec scene = scene_with({box_at({42 + 1000, 50 - 500, 1530 + 200}, {30, 30, 30})});
  scene.arm_base.position_mm = {1000, -500, 200};
  const CollisionModel model(tx90(), sah(), scene, nullptr);
  EXPECT_TRUE(model.in_collision(Configuration{}));
  Configuration turned;
  turned.arm_rad[0] = deg(90);
  EXPECT_FALSE(model.in_collision(turned));
  const auto poses = model.body_poses(Configuration{});
  const auto& names = model.bodies();
  const auto palm = std::find(names.begin(), names.end(), "hand:palm") - names.begin();
  EXPECT_LT((poses[static_cast<std::size_t>(palm)].translation() - Eigen::Vector3d(1050, -450, 1658)).norm(), 1e-9);
}

TEST(CollisionModel, CopiesAreIndependent) {
  const CollisionModel a(tx90(), sah(), scene_with({box_at({42, 50, 1530}, {30, 30, 30})}), nullptr);
  CollisionModel b = a;
  EXPECT_TRUE(b.in_collision(Configuration{}));
  b = CollisionModel(tx90(), sah(), scene_with({}), nullptr);
  EXPECT_FALSE(b.in_collision(Configuration{}));
  EXPECT_TRUE(a.in_collision(Configuration{}));
}

}  // namespace
