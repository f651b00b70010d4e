// The contact geometry the quality indices read (grasp_quality.h): the hand Jacobian against
// the revolute joints' closed form, the planar test, and quality.json.
#include "taskgrasp/runtime/grasp_quality.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <array>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace taskgrasp {
namespace {

// d(contact point)/d(angle a) = sum over the joint angles turned by a (a itself and its coupled
// followers, each by its ratio) of axis x (point - joint point), the axis and point in the palm
// frame, for every joint between the palm and the contact's link.
Eigen::Vector3d closed_form_column(const grammar::TaskSpec& task, const compiler::Configuration& cfg, const std::string& link,
                                   const Eigen::Vector3d& point, const std::string& angle) {
  const auto poses = compiler::forward_kinematics(task.hand, cfg.angles);
  std::map<std::string, double> rate = {{angle, 1.0}};
  for (const auto& k : task.hand.couplings)
    if (rate.count(k.leader)) rate[k.follower] += k.ratio * rate[k.leader];
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (std::string l = link; l != task.hand.root;) {
    const grammar::JointSpec* j = nullptr;
    for (const auto& js : task.hand.joints)
      if (js.child == l) j = &js;
    EXPECT_TRUE(j && j->type != grammar::JointType::kPrismatic);
    // A revolute joint turns about u (parent frame); a universal one about u, then about v
    // (child frame): the MCP joints of the SA hand, abduction and flexion.
    const compiler::LinkPose& p = poses.at(j->parent);
    const Eigen::Vector3d at = p.position_mm + p.rotation * j->point_mm;
    const std::array<Eigen::Vector3d, 2> axes = {p.rotation * j->axis_parent, poses.at(j->child).rotation * j->axis_child};
    for (std::size_t a = 0; a < j->angles.size(); ++a)
      if (rate.count(j->angles[a].name)) v += rate[j->angles[a].name] * axes[a].cross(point - at);
    l = j->parent;
  }
  return v;
}

TEST(GraspGeometry, JacobianIsTheRevoluteJointsClosedForm) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  for (unsigned seed = 1; seed <= 5; ++seed) {
    compiler::Configuration cfg;
    const auto task = testing::planted_task(hand, {"index.tip", "thumb.tip", "middle.tip"}, compiler::random_angles(hand, seed), cfg);
    const quality::GraspGeometry g = runtime::grasp_geometry(task, cfg);
    const auto angles = compiler::independent_angles(hand);
    ASSERT_EQ(g.jacobian_mm.rows(), 9);
    ASSERT_EQ(g.jacobian_mm.cols(), static_cast<Eigen::Index>(angles.size()));
    const std::vector<std::string> links = {"index.distal", "thumb.distal", "middle.distal"};
    double largest = 0.0;
    for (int c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < angles.size(); ++k) {
        const Eigen::Vector3d expected = closed_form_column(task, cfg, links[c], g.points_mm[c], angles[k]);
        const Eigen::Vector3d got = g.jacobian_mm.block<3, 1>(3 * c, static_cast<Eigen::Index>(k));
        EXPECT_LT((got - expected).norm(), 1e-6) << "seed " << seed << " contact " << c << " angle " << angles[k];
        largest = std::max(largest, expected.norm());
      }
    EXPECT_GT(largest, 10.0);  // mm/rad: the columns are not all zero
    EXPECT_FALSE(g.plane_normal);  // the SA hand's axes are not parallel
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(g.pushes[c].norm(), 1.0, 1e-12);
      EXPECT_NEAR(g.tangents[c].dot(g.pushes[c]), 0.0, 1e-12);
    }
  }
}

// planar3's joints all turn about z: a grasp whose pushes lie in the xy plane is planar, and
// its quality is computed in the 3-dimensional wrench space; tilt one push and it is not.
TEST(GraspGeometry, PlanarHandInItsPlaneIsPlanar) {
  const auto hand = testing::load_hand("specs/hands/planar3.yaml");
  compiler::Configuration cfg;
  auto angles = compiler::random_angles(hand, 2);
  auto task = testing::planted_task(hand, {"f1.tip", "f2.tip", "f3.tip"}, angles, cfg);
  const quality::GraspGeometry g = runtime::grasp_geometry(task, cfg);
  ASSERT_TRUE(g.plane_normal);
  EXPECT_NEAR((*g.plane_normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  task.quality.criteria.push_back({"force_closure", {{"mu", 1}, {"cone_generators", 2}}, 0.2, 0.0, {}});
  task.quality.criteria.push_back({"manipulability", {}, 0.0, 1.0, {}});
  const runtime::QualityReport r = runtime::evaluate_quality(task, cfg);
  EXPECT_EQ(r.frame.dims, 3);
  ASSERT_EQ(r.criteria.size(), 2u);
  ASSERT_TRUE(r.criteria[1].value);
  const auto j = nlohmann::json::parse(runtime::quality_json(task, r));
  EXPECT_EQ(j["wrench_frame"]["dims"], 3);
  EXPECT_EQ(j["criteria"][0]["parameters"]["cone_generators"], 2);
  EXPECT_EQ(j["accepted"], r.accepted);
  EXPECT_EQ(runtime::quality_json(task, r), runtime::quality_json(task, runtime::evaluate_quality(task, cfg)));  // same bytes
}

// A grasp that is not planar cannot take the planar cone: the criterion has no value, says
// why, and the grasp is not accepted.
TEST(GraspQuality, PlanarConeOnASpatialGraspIsNotEvaluated) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  compiler::Configuration cfg;
  auto task = testing::planted_task(hand, {"index.tip", "thumb.tip", "middle.tip"}, compiler::random_angles(hand, 4), cfg);
  task.quality.criteria.push_back({"force_closure", {{"mu", 1}, {"cone_generators", 2}}, 0.0, 1.0, {}});
  task.quality.criteria.push_back({"isotropy", {}, 0.0, 1.0, {}});
  const runtime::QualityReport r = runtime::evaluate_quality(task, cfg);
  EXPECT_FALSE(r.criteria[0].value);
  EXPECT_NE(r.criteria[0].reason.find("cone_generators 2 is the planar cone"), std::string::npos);
  EXPECT_TRUE(r.criteria[1].value);
  EXPECT_FALSE(r.accepted);
  EXPECT_FALSE(r.value);
}

// A contact between two curves has no normal: the hull indices cannot be evaluated and say why
// (the stage once failed after the solve, exit 70), the others can; the grasp is not accepted.
TEST(GraspQuality, ContactBetweenTwoCurvesIsNotEvaluated) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  compiler::Configuration cfg;
  auto task = testing::planted_task(hand, {"index.tip", "thumb.tip"}, compiler::random_angles(hand, 5), cfg);
  const grammar::BezierPatch line(1, 0, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0)});
  for (auto& p : task.hand.patches)
    if (p.name == task.contacts[0].hand_patch) p.patch = line;
  for (auto& p : task.object.patches)
    if (p.name == task.contacts[0].object_patch) p.patch = line;
  task.quality.criteria.push_back({"force_closure", {{"mu", 1}, {"cone_generators", 8}}, 0.0, 1.0, {}});
  task.quality.criteria.push_back({"manipulability", {}, 0.0, 1.0, {}});
  const runtime::QualityReport r = runtime::evaluate_quality(task, cfg);
  EXPECT_FALSE(r.criteria[0].value);
  EXPECT_EQ(r.criteria[0].reason, "contact " + task.contacts[0].name() + " has no normal (neither of its patches is a surface)");
  EXPECT_TRUE(r.criteria[1].value);  // manipulability needs the points only
  EXPECT_FALSE(r.accepted);
}

}  // namespace
}  // namespace taskgrasp
