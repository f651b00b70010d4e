// ArmModel (planner/arm_model.h): the TX90 chain from tx90.yaml, its forward kinematics against
// the published dimensions and against compiler::forward_kinematics on the same URDF, and the
// errors for arms that are not a 6R chain.

#include "planner_test_support.h"

#include "taskgrasp/compiler/kinematics.h"

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace taskgrasp::planner;
using namespace taskgrasp::planner::testing;
using taskgrasp::grammar::ArmSpec;
using taskgrasp::grammar::SpecError;

TEST(ArmModel, Tx90ChainAndLimits) {
  const ArmModel& arm = tx90();
  EXPECT_EQ(arm.name(), "tx90");
  const char* names[] = {"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"};
  const double lo[] = {-180, -130, -145, -270, -115, -270};
  const double hi[] = {180, 147.5, 145, 270, 140, 270};
  for (std::size_t k = 0; k < kArmJoints; ++k) {
    EXPECT_EQ(arm.joints()[k].name, names[k]);
    EXPECT_NEAR(arm.joints()[k].limits.lo, deg(lo[k]), 1e-12);
    EXPECT_NEAR(arm.joints()[k].limits.hi, deg(hi[k]), 1e-12);
  }
  ASSERT_NE(arm.link("flange"), nullptr);
  EXPECT_EQ(arm.link("flange")->segment, 6);
  EXPECT_EQ(arm.link("base_link")->segment, 0);
  EXPECT_EQ(arm.link("link_3")->segment, 3);
  EXPECT_EQ(arm.links().size(), 8u);
  EXPECT_EQ(arm.collision().size(), 7u);  // one envelope mesh per link, none on the flange
  EXPECT_NEAR(arm.hand_mount().translation().z(), 30.0, 1e-12);
}

TEST(ArmModel, Tx90PublishedDimensions) {
  const ArmModel& arm = tx90();
  // Straight up: flange at (a1, lateral offset, 478 + 425 + 425 + 100).
  const Eigen::Isometry3d up = arm.flange_pose(ArmAngles{});
  EXPECT_LT((up.translation() - Eigen::Vector3d(50, 50, 1428)).norm(), 1e-9);
  EXPECT_LT((up.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  // Joint 2 at 90 deg: arm horizontal along +x, the flange 1000 mm (the TX90's reach) out from axis 1.
  const Eigen::Isometry3d out = arm.flange_pose(ArmAngles{0, deg(90), 0, 0, 0, 0});
  EXPECT_LT((out.translation() - Eigen::Vector3d(1000, 50, 478)).norm(), 1e-9);
  EXPECT_LT((out.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  // The palm is 30 mm beyond the flange along its axis.
  EXPECT_LT((arm.palm_pose(ArmAngles{}).translation() - Eigen::Vector3d(50, 50, 1458)).norm(), 1e-9);
}

TEST(ArmModel, AgreesWithCompilerForwardKinematics) {
  taskgrasp::grammar::UrdfRequest request;
  const ArmSpec spec = load<ArmSpec>("specs/arms/tx90.yaml");
  request.path = spec.urdf_path;
  request.root = spec.base_link;
  const taskgrasp::grammar::HandSpec urdf = taskgrasp::compiler::import_urdf_hand(request);
  const ArmModel& arm = tx90();
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    ArmAngles q;
    std::map<std::string, double> angles;
    for (std::size_t k = 0; k < kArmJoints; ++k) {
      const auto& j = arm.joints()[k];
      q[k] = std::uniform_real_distribution<double>(j.limits.lo, j.limits.hi)(rng);
      angles[j.name] = q[k];
    }
    const auto reference = taskgrasp::compiler::forward_kinematics(urdf, angles);
    const auto poses = arm.link_poses(q);
    for (std::size_t i = 0; i < arm.links().size(); ++i) {
      const auto& r = reference.at(arm.links()[i].name);
      EXPECT_LT((poses[i].translation() - r.position_mm).norm(), 1e-9);
      EXPECT_LT((poses[i].linear() - r.rotation).norm(), 1e-12);
    }
  }
}

TEST(ArmModel, WithinLimits) {
  const ArmModel& arm = tx90();
  EXPECT_TRUE(arm.within_limits(ArmAngles{}));
  EXPECT_FALSE(arm.within_limits(ArmAngles{0, deg(150), 0, 0, 0, 0}));
  EXPECT_TRUE(arm.within_limits(ArmAngles{0, 0, 0, deg(269), 0, deg(-269)}));
  EXPECT_FALSE(arm.within_limits(ArmAngles{0, 0, 0, 0, deg(-116), 0}));
  EXPECT_TRUE(arm.within_limits(ArmAngles{0, 0, 0, 0, deg(-116), 0}, deg(1.5)));
}

TEST(ArmModel, RejectsWhatIsNotASixJointChain) {
  ArmSpec spec = load<ArmSpec>("specs/arms/tx90.yaml");
  ArmSpec five = spec;
  five.base_link = "link_1";
  EXPECT_THROW(ArmModel::from_spec(five), SpecError);
  ArmSpec unknown = spec;
  unknown.flange_link = "tool0";
  try {
    ArmModel::from_spec(unknown);
    FAIL() << "no error for an unknown flange link";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("tool0"), std::string::npos) << e.what();
  }
  ArmSpec short_chain = spec;
  short_chain.flange_link = "link_5";
  EXPECT_THROW(ArmModel::from_spec(short_chain), SpecError);  // link_6 then hangs off by a moving joint
}

}  // namespace
