// KinematicTree (the compiled form of forward kinematics) against a by-name recursive
// evaluation written here, independent of the library's placement sweep; its couplings
// against apply_couplings on a map; the placement order independent of the joints' order.
#include "taskgrasp/compiler/kinematic_tree.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace taskgrasp {
namespace {

using compiler::KinematicTree;
using compiler::LinkPose;

/// The pose of `link` by recursion to the root over the joint whose child it is.
LinkPose oracle(const grammar::HandSpec& hand, const std::map<std::string, double>& angles, const std::string& link) {
  if (link == hand.root) return LinkPose{};
  const auto j = std::find_if(hand.joints.begin(), hand.joints.end(), [&](const auto& x) { return x.child == link; });
  const LinkPose p = oracle(hand, angles, j->parent);
  const auto angle = [&](std::size_t k) { return angles.at(j->angles[k].name); };
  LinkPose c;
  c.position_mm = p.position_mm + p.rotation * j->point_mm;
  using grammar::JointType;
  switch (j->type) {
    case JointType::kRevolute: c.rotation = p.rotation * compiler::axis_rotation(j->axis_parent, angle(0)) * j->reference; break;
    case JointType::kUniversal:
      c.rotation = p.rotation * compiler::axis_rotation(j->axis_parent, angle(0)) * j->reference *
                   compiler::axis_rotation(j->axis_child, angle(1));
      break;
    case JointType::kPrismatic:
      c.rotation = p.rotation * j->reference;
      c.position_mm += p.rotation * (angle(0) * j->axis_parent);
      break;
    case JointType::kFixed: c.rotation = p.rotation * j->reference; break;
  }
  return c;
}

TEST(KinematicTree, AgreesWithARecursiveByNameEvaluation) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  const KinematicTree tree(hand);
  ASSERT_EQ(tree.links().front(), hand.root);
  EXPECT_EQ(tree.links().size(), hand.links.size());
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const auto angles = compiler::random_angles(hand, seed);  // couplings applied
    std::vector<double> values;
    for (const auto& name : tree.angles()) values.push_back(angles.at(name));
    std::vector<LinkPose> poses;
    tree.link_poses(values, poses);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const LinkPose want = oracle(hand, angles, tree.links()[i]);
      EXPECT_EQ(poses[i].position_mm, want.position_mm) << tree.links()[i];
      EXPECT_EQ(poses[i].rotation, want.rotation) << tree.links()[i];
    }
  }
}

TEST(KinematicTree, CouplingsAgreeWithTheMapForm) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  ASSERT_FALSE(hand.couplings.empty());
  const KinematicTree tree(hand);
  std::mt19937_64 rng(9);
  std::map<std::string, double> by_name;
  std::vector<double> values;
  for (const auto& name : tree.angles()) {
    values.push_back(std::uniform_real_distribution<double>(-1, 1)(rng));
    by_name[name] = values.back();
  }
  compiler::apply_couplings(hand, by_name);
  tree.apply_couplings(values);
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(values[i], by_name.at(tree.angles()[i])) << tree.angles()[i];
}

TEST(KinematicTree, JointOrderDoesNotChangeThePoses) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  auto reversed = hand;
  std::reverse(reversed.joints.begin(), reversed.joints.end());
  const auto angles = compiler::random_angles(hand, 3);
  const auto a = compiler::forward_kinematics(hand, angles), b = compiler::forward_kinematics(reversed, angles);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [link, pose] : a) {
    EXPECT_EQ(pose.position_mm, b.at(link).position_mm) << link;
    EXPECT_EQ(pose.rotation, b.at(link).rotation) << link;
  }
  const KinematicTree tree(hand);
  EXPECT_EQ(tree.link_index("no.such.link"), -1);
  EXPECT_EQ(tree.angle_index("no.such.angle"), -1);
  EXPECT_EQ(tree.link_index(hand.root), 0);
}

}  // namespace
}  // namespace taskgrasp
