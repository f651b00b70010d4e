// The shipped scenes (specs/scenes/, thesis ch.7): each loads, its object stands free of the
// obstacles on a support, the arm's home configuration is free, and the object can be
// approached: some pre-grasp palm pose (palm facing the object from the robot's side or from
// above, hand open) has a collision-free IK solution.

#include "planner_test_support.h"

#include "taskgrasp/planner/arm_ik.h"
#include "taskgrasp/planner/collision_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

namespace {

using namespace taskgrasp::planner;
using namespace taskgrasp::planner::testing;
using taskgrasp::grammar::ObjectSpec;
using taskgrasp::grammar::SceneSpec;

struct SceneCase {
  const char* scene;
  const char* object;
};

const SceneCase kScenes[] = {
    {"specs/scenes/can_on_table.yaml", "specs/objects/can.yaml"},
    {"specs/scenes/cans_on_desk.yaml", "specs/objects/can.yaml"},
    {"specs/scenes/can_in_box.yaml", "specs/objects/can.yaml"},
    {"specs/scenes/cans_on_shelf.yaml", "specs/objects/can.yaml"},
    {"specs/scenes/t_shape.yaml", "specs/objects/t_shape.yaml"},
    {"specs/scenes/sphere.yaml", "specs/objects/can.yaml"},
    {"specs/scenes/t_shape_cell.yaml", "specs/objects/t_shape.yaml"},
};

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  void add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool overlaps(const Box& o) const { return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all(); }
};

Box bounds(const taskgrasp::grammar::GeometrySpec& g, const ObjectSpec* owner, const Eigen::Isometry3d& t) {
  Box b;
  for (const auto& v : tessellate(g, owner).vertices_mm) b.add(t * v);
  return b;
}

class Scenes : public ::testing::TestWithParam<SceneCase> {};

TEST_P(Scenes, ObjectStandsFreeOnASupport) {
  const SceneSpec scene = load<SceneSpec>(GetParam().scene);
  const ObjectSpec object = load<ObjectSpec>(GetParam().object);
  ASSERT_FALSE(scene.obstacles.empty());
  Box obj;
  for (const auto& g : object.collision) {
    const Box b = bounds(g, &object, to_isometry(scene.object_pose));
    obj.add(b.lo);
    obj.add(b.hi);
  }
  bool supported = false;
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Box b = bounds(scene.obstacles[i], nullptr, Eigen::Isometry3d::Identity());
    EXPECT_FALSE(b.overlaps(obj)) << "obstacle " << i << " overlaps the object";
    const bool under = b.lo.x() < obj.lo.x() && b.hi.x() > obj.hi.x() && b.lo.y() < obj.lo.y() && b.hi.y() > obj.hi.y();
    supported = supported || (under && obj.lo.z() - b.hi.z() >= 0 && obj.lo.z() - b.hi.z() <= 2.0);
  }
  EXPECT_TRUE(supported) << "nothing under the object within 2 mm";
}

TEST_P(Scenes, HomeIsFree) {
  const SceneSpec scene = load<SceneSpec>(GetParam().scene);
  const ObjectSpec object = load<ObjectSpec>(GetParam().object);
  const CollisionModel model(tx90(), sah(), scene, &object);
  const Configuration home;
  const auto pairs = model.colliding_pairs(home);
  EXPECT_TRUE(pairs.empty()) << pairs.front().first << " / " << pairs.front().second;
}

TEST_P(Scenes, ObjectCanBeApproached) {
  const SceneSpec scene = load<SceneSpec>(GetParam().scene);
  const ObjectSpec object = load<ObjectSpec>(GetParam().object);
  const CollisionModel model(tx90(), sah(), scene, &object);
  const ArmIk ik(tx90());
  Box obj;
  for (const auto& g : object.collision) {
    const Box b = bounds(g, &object, to_isometry(scene.object_pose));
    obj.add(b.lo);
    obj.add(b.hi);
  }
  const Eigen::Vector3d centre = 0.5 * (obj.lo + obj.hi);
  const Eigen::Vector3d half = 0.5 * (obj.hi - obj.lo);
  // Pre-grasp: the palm's grasping face (+x) towards the object's centre, from a direction a
  // (azimuth about z from the robot's side, elevation up to straight above), the point
  // (s, 0, 100) of the palm frame (in front of the palm, between the finger bases) on the line
  // through the centre, s = the object's half-width along a plus a clearance; roll about a.
  int tried = 0, reachable = 0, free = 0;
  const double base_azimuth = std::atan2(centre.y(), centre.x());
  for (double elevation_deg : {0.0, 30.0, 60.0, 90.0}) {
    for (double azimuth_deg = -90; azimuth_deg <= 90; azimuth_deg += 15) {
      const double az = base_azimuth + deg(azimuth_deg), el = deg(elevation_deg);
      // a: from the palm towards the object.
      const Eigen::Vector3d a(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el));
      for (double clearance : {30.0, 60.0, 100.0}) {
        const double s = (half.array() * a.array().abs()).sum() + clearance;
        for (double roll_deg = 0; roll_deg < 360; roll_deg += 45) {
          ++tried;
          const Eigen::Vector3d z0 = a.cross(Eigen::Vector3d::UnitZ()).norm() > 1e-6 ? a.cross(Eigen::Vector3d::UnitZ()).normalized()
                                                                                    : Eigen::Vector3d::UnitY();
          const Eigen::Vector3d z = Eigen::AngleAxisd(deg(roll_deg), a) * z0;
          Eigen::Isometry3d palm = Eigen::Isometry3d::Identity();
          palm.linear().col(0) = a;
          palm.linear().col(2) = z;
          palm.linear().col(1) = z.cross(a);
          palm.translation() = centre - palm.linear() * Eigen::Vector3d(s, 0, 100);
          const Eigen::Isometry3d in_base = to_isometry(scene.arm_base).inverse() * palm;
          const auto sols = ik.solve_palm(in_base);
          if (!sols.empty()) ++reachable;
          for (const auto& sol : sols) {
            Configuration x;
            x.arm_rad = sol.q_rad;
            if (!model.in_collision(x)) {
              ++free;
              break;
            }
          }
        }
      }
    }
  }
  std::cout << "[ scene ] " << scene.name << ": " << tried << " pre-grasp poses, " << reachable << " reachable, " << free
            << " collision-free\n";
  EXPECT_GT(free, 0);
}

INSTANTIATE_TEST_SUITE_P(Shipped, Scenes, ::testing::ValuesIn(kScenes), [](const auto& tp) {
  std::string name = tp.param.scene;
  name = name.substr(name.rfind('/') + 1);
  name = name.substr(0, name.find('.'));
  return name;
});

}  // namespace
