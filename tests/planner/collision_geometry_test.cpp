// Tessellation (planner/collision_geometry.h): the polyhedra of cylinders, capsules and spheres
// contain the ideal solids (every facet's plane lies outside the solid's support) and are close
// to them; boxes are exact; poses are applied; patches need their object.

#include "planner_test_support.h"

#include "taskgrasp/planner/collision_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace taskgrasp::planner;
using taskgrasp::grammar::GeometrySpec;
namespace compiler = taskgrasp::compiler;

GeometrySpec shape(GeometrySpec::Shape s, const Eigen::Vector3d& size) {
  GeometrySpec g;
  g.shape = s;
  g.size_mm = size;
  return g;
}

/// Support function h(n) = max over the ideal solid of n . x (solid centred at the origin, axis z).
double support(const GeometrySpec& g, const Eigen::Vector3d& n) {
  const double r = g.size_mm[0], half = g.size_mm[1] / 2, radial = std::hypot(n.x(), n.y());
  switch (g.shape) {
    case GeometrySpec::Shape::kCylinder: return std::abs(n.z()) * half + r * radial;
    case GeometrySpec::Shape::kCapsule: return std::abs(n.z()) * half + r;
    case GeometrySpec::Shape::kSphere: return r;
    default: return 0;
  }
}

TEST(Tessellation, RoundShapesCircumscribeTheirSolids) {
  for (const auto& g : {shape(GeometrySpec::Shape::kCylinder, {40, 80, 0}), shape(GeometrySpec::Shape::kCapsule, {10, 67.8, 0}),
                        shape(GeometrySpec::Shape::kSphere, {25, 0, 0})}) {
    const auto mesh = tessellate(g);
    ASSERT_FALSE(mesh.triangles.empty());
    double worst_gap = 0;  // how far outside the solid a facet lies, at most
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3d &a = mesh.vertices_mm[static_cast<std::size_t>(t[0])],
                            &b = mesh.vertices_mm[static_cast<std::size_t>(t[1])],
                            &c = mesh.vertices_mm[static_cast<std::size_t>(t[2])];
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();  // outward by construction
      const double offset = n.dot(a);
      EXPECT_GE(offset, support(g, n) - 1e-9) << "a facet cuts into the solid";
      worst_gap = std::max(worst_gap, offset - support(g, n));
    }
    // Vertices at most a few percent of the radius outside the surface.
    for (const auto& v : mesh.vertices_mm) {
      const double z = std::clamp(v.z(), -g.size_mm[1] / 2, g.size_mm[1] / 2);
      const double out = g.shape == GeometrySpec::Shape::kCylinder ? std::hypot(v.x(), v.y()) : (v - Eigen::Vector3d(0, 0, z)).norm();
      EXPECT_LE(out, g.size_mm[0] * 1.02 + 1e-9);
    }
    EXPECT_LT(worst_gap, 0.02 * g.size_mm[0]);
  }
}

TEST(Tessellation, BoxesAreExactAndPosesApplied) {
  GeometrySpec g = shape(GeometrySpec::Shape::kBox, {10, 20, 30});
  g.pose.position_mm = {1, 2, 3};
  g.pose.rotation = Eigen::AngleAxisd(taskgrasp::planner::testing::deg(90), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto mesh = tessellate(g);
  EXPECT_EQ(mesh.vertices_mm.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  Eigen::Vector3d lo = mesh.vertices_mm[0], hi = lo;
  for (const auto& v : mesh.vertices_mm) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_LT((lo - Eigen::Vector3d(1 - 10, 2 - 5, 3 - 15)).norm(), 1e-12);  // x and y edges swapped by the turn
  EXPECT_LT((hi - Eigen::Vector3d(1 + 10, 2 + 5, 3 + 15)).norm(), 1e-12);
}

TEST(Tessellation, PatchesNeedTheirObject) {
  const GeometrySpec g = shape(GeometrySpec::Shape::kPatches, {0, 0, 0});
  EXPECT_THROW(tessellate(g), taskgrasp::grammar::SpecError);
  const auto t = taskgrasp::planner::testing::load<taskgrasp::grammar::ObjectSpec>("specs/objects/t_shape.yaml");
  TessellationOptions o;
  o.patch_grid = 4;
  const auto mesh = tessellate(g, &t, o);
  EXPECT_EQ(mesh.triangles.size(), 4u * 4u * 4u * 2u);  // 4 patches, 4 x 4 cells, 2 triangles each
}

TEST(Tessellation, MeshFilesAreScaled) {
  GeometrySpec g = shape(GeometrySpec::Shape::kMesh, {0, 0, 0});
  g.mesh_path = taskgrasp::planner::testing::source_path("specs/arms/meshes/tx90/link_6.off");
  g.mesh_scale = 1000;  // metres
  const auto mesh = tessellate(g);
  double r = 0;
  for (const auto& v : mesh.vertices_mm) r = std::max(r, std::hypot(v.x(), v.y()));
  EXPECT_NEAR(r, 40 / std::cos(3.14159265358979323846 / 24), 1e-6);
}

TEST(ConvexSolids, PrimitivesAreThemselvesWithTheirPose) {
  GeometrySpec g = shape(GeometrySpec::Shape::kCapsule, {10, 30, 0});
  g.pose.position_mm = {1, 2, 3};
  const auto solids = convex_solids(g);
  ASSERT_TRUE(solids.has_value());
  ASSERT_EQ(solids->size(), 1u);
  EXPECT_EQ(solids->front().kind, ConvexSolid::Kind::kCapsule);
  EXPECT_EQ(solids->front().size_mm, Eigen::Vector3d(10, 30, 0));
  EXPECT_EQ(solids->front().pose.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(convex_solids(shape(GeometrySpec::Shape::kPatches, {0, 0, 0})).has_value());
}

TEST(ConvexSolids, ArmEnvelopesSplitIntoConvexComponents) {
  // link_1 of the TX90 is a turret cylinder and a motor capsule in one OFF file.
  GeometrySpec g = shape(GeometrySpec::Shape::kMesh, {0, 0, 0});
  g.mesh_path = taskgrasp::planner::testing::source_path("specs/arms/meshes/tx90/link_1.off");
  g.mesh_scale = 1000;
  const auto solids = convex_solids(g);
  ASSERT_TRUE(solids.has_value());
  ASSERT_EQ(solids->size(), 2u);
  std::size_t vertices = 0;
  for (const auto& s : *solids) {
    EXPECT_EQ(s.kind, ConvexSolid::Kind::kPolytope);
    EXPECT_TRUE(is_closed_convex(s.polytope));
    vertices += s.polytope.vertices_mm.size();
  }
  EXPECT_EQ(vertices, tessellate(g).vertices_mm.size());
}

TEST(ConvexSolids, OpenOrConcaveMeshesAreNotConvex) {
  const auto cube = tessellate(shape(GeometrySpec::Shape::kBox, {10, 10, 10}));
  EXPECT_TRUE(is_closed_convex(cube));
  auto open = cube;
  open.triangles.pop_back();
  EXPECT_FALSE(is_closed_convex(open));
  auto dented = cube;  // one corner pushed inside: closed, not convex
  dented.vertices_mm[0] *= 0.2;
  EXPECT_FALSE(is_closed_convex(dented));
  // Two cubes apart are two components, each convex.
  compiler::TriangleMesh two = cube;
  auto moved = cube;
  for (auto& v : moved.vertices_mm) v.x() += 50;
  append(two, moved);
  const auto parts = components(two);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_TRUE(is_closed_convex(parts[0]));
  EXPECT_TRUE(is_closed_convex(parts[1]));
  EXPECT_FALSE(is_closed_convex(two));
}

}  // namespace
