// The quality indices against grasps whose values are known in closed form, and their
// invariance under what must not change them (the frame, the units, the contacts' order).
#include "taskgrasp/quality/quality_index.h"
#include "taskgrasp/quality/wrench_hull.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace taskgrasp::quality {
namespace {

// The cone parameters the grammar fills in when a criterion names none: mu 1, 8 edges.
std::map<std::string, double> with_cone(const std::string& index, std::map<std::string, double> p) {
  if (index == "force_closure" || index == "grasp_volume") {
    p.try_emplace("mu", 1.0);
    p.try_emplace("cone_generators", 8);
  }
  return p;
}

double eval(const std::string& index, const GraspGeometry& g, std::map<std::string, double> p = {}) {
  return make_quality_index(index, with_cone(index, std::move(p)))->Eval(g).value;
}

// Contacts at `points` pushing towards the origin, each point moved by its own two (in a
// plane) or three (in space) prismatic joints: the Jacobian is the identity.
GraspGeometry pushing_to_origin(const std::vector<Eigen::Vector3d>& points, bool planar) {
  GraspGeometry g;
  for (const auto& p : points) {
    g.points_mm.push_back(p);
    g.pushes.push_back(-(planar ? Eigen::Vector3d(p.x(), p.y(), 0) : p).normalized());  // towards the normal through the origin
  }
  g.jacobian_mm = Eigen::MatrixXd::Identity(3 * static_cast<int>(points.size()), 3 * static_cast<int>(points.size()));
  if (planar) g.plane_normal = Eigen::Vector3d::UnitZ();
  return g;
}

// Planar, two antipodal contacts at (+-1, 0), mu = 1: the four primitive wrenches (unit normal
// component) are (+-1, +-1, +-1) with an even number of minus signs, a regular tetrahedron about
// the origin of circumradius sqrt(3): its inradius (epsilon) is sqrt(3)/3 = 1/sqrt(3), and its
// volume, with edge 2 sqrt(2), is (2 sqrt(2))^3 / (6 sqrt(2)) = 8/3.
TEST(ForceClosure, PlanarAntipodalPairIsTheRegularTetrahedron) {
  const GraspGeometry g = pushing_to_origin({{1, 0, 0}, {-1, 0, 0}}, true);
  EXPECT_NEAR(eval("force_closure", g, {{"mu", 1}}), 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(eval("grasp_volume", g, {{"mu", 1}}), 8.0 / 3.0, 1e-12);
  // The same pair in millimetres, 40 mm apart, elsewhere in the plane and at two heights
  // along its normal (which a planar grasp's torques do not see): the same numbers.
  const GraspGeometry h = pushing_to_origin({{20, 0, 4}, {-20, 0, -4}}, true);
  EXPECT_NEAR(eval("force_closure", h, {{"mu", 1}}), 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(wrench_frame(h).rho_mm, 20.0, 1e-12);
}

// A wider cone only adds wrenches: epsilon and the volume never fall as mu grows (a probe found
// them falling beyond mu = 2 with unit-length edges, whose normal part shrinks as the cone
// opens).
TEST(ForceClosure, GrowsWithFriction) {
  const double s = std::sqrt(3.0) / 2;
  const GraspGeometry g = pushing_to_origin({{1, 0, 0}, {-0.5, s, 0}, {-0.5, -s, 0}}, false);
  const GraspGeometry planar = pushing_to_origin({{1, 0, 0}, {-0.5, s, 0}, {-0.5, -s, 0}}, true);
  double last = 0.0, last_volume = 0.0, last_planar = 0.0;
  for (const double mu : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 100.0}) {
    SCOPED_TRACE(mu);
    const double e = eval("force_closure", g, {{"mu", mu}});
    const double v = eval("grasp_volume", g, {{"mu", mu}});
    const double p = eval("force_closure", planar, {{"mu", mu}});
    EXPECT_GT(e, last);  // three contacts at 120 deg on a circle, with friction: closure
    EXPECT_GT(v, last_volume);
    EXPECT_GE(p, last_planar);
    EXPECT_LE(e, std::sqrt(1 + mu * mu));
    last = e;
    last_volume = v;
    last_planar = p;
  }
}

// Two hard fingers cannot resist a torque about the line through them: 5 of 6 dimensions.
TEST(ForceClosure, TwoContactsInSpaceSpanFiveDimensions) {
  const GraspGeometry g = pushing_to_origin({{0, 0, 1}, {0, 0, -1}}, false);
  const IndexValue v = make_quality_index("force_closure", with_cone("force_closure", {}))->Eval(g);
  EXPECT_EQ(v.value, 0.0);
  EXPECT_EQ(v.reason, "the primitive wrenches span 5 of 6 dimensions (no force closure)");
  EXPECT_EQ(eval("grasp_volume", g), 0.0);
}

// Contacts all pushing up hold nothing down: their hull is full but misses the origin. With
// every push the same, the forces' vertical part is one constant and the hull is flat.
TEST(ForceClosure, ContactsPushingOneWayDoNotEncloseTheOrigin) {
  GraspGeometry g;
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {10, 10, 3}};
  for (const auto& p : points) {
    g.points_mm.push_back(p);
    g.pushes.push_back((Eigen::Vector3d(5, 5, 20) - p).normalized());  // up, towards a point above
  }
  g.jacobian_mm = Eigen::MatrixXd::Zero(12, 0);
  const IndexValue v = make_quality_index("force_closure", with_cone("force_closure", {{"mu", 0.5}}))->Eval(g);
  EXPECT_EQ(v.value, 0.0);
  EXPECT_EQ(v.reason, "the origin is not inside the hull of the primitive wrenches (no force closure)");
  EXPECT_GT(eval("grasp_volume", g, {{"mu", 0.5}}), 0.0);  // full-dimensional, off the origin
  for (auto& p : g.pushes) p = Eigen::Vector3d::UnitZ();
  EXPECT_EQ(make_quality_index("grasp_volume", with_cone("grasp_volume", {{"mu", 0.5}}))->Eval(g).reason,
            "the primitive wrenches span 5 of 6 dimensions (no force closure)");
}

// Rotating, moving and scaling a whole grasp, or listing its contacts in another order,
// changes none of the indices.
TEST(QualityIndex, SameInEveryFrameUnitAndContactOrder) {
  GraspGeometry g = pushing_to_origin({{30, 0, 5}, {-12, 25, -4}, {-15, -22, 8}, {2, 3, -28}}, false);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(100, -40, 250);
  const double scale = 25.4;
  GraspGeometry h;
  for (int c = 0; c < 4; ++c)  // each cone's edges where the object's patch puts them
    g.tangents.push_back(g.pushes[c].cross(Eigen::Vector3d(1, 1, 0)).normalized());
  for (int c = 3; c >= 0; --c) {
    h.points_mm.push_back(scale * (R * g.points_mm[c]) + t);
    h.pushes.push_back(R * g.pushes[c]);
    h.tangents.push_back(R * g.tangents[c]);
  }
  // Each contact keeps its own three prismatic joints, along the rotated axes, scaled.
  h.jacobian_mm = Eigen::MatrixXd::Zero(12, 12);
  for (int c = 0; c < 4; ++c) h.jacobian_mm.block<3, 3>(3 * c, 3 * c) = scale * R;
  for (const auto& index : quality_index_names()) {
    SCOPED_TRACE(index);
    const double a = eval(index, g), b = eval(index, h);
    EXPECT_NEAR(a, b, 1e-9 * std::max(1.0, std::abs(a)));
  }
  EXPECT_GT(eval("force_closure", g), 0.0);
  EXPECT_GT(eval("manipulability", g), 0.0);
}

// The planar antipodal pair's grasp matrix has G G^T = 2 I: isotropic.
TEST(Isotropy, PlanarAntipodalPairIsIsotropic) {
  const GraspGeometry g = pushing_to_origin({{1, 0, 0}, {-1, 0, 0}}, true);
  EXPECT_NEAR(eval("isotropy", g), 1.0, 1e-12);
  const GraspGeometry s = pushing_to_origin({{1, 0, 0}, {-1, 0, 0}}, false);
  EXPECT_EQ(eval("isotropy", s), 0.0);  // in space: rank 5
}

// Each contact point moved freely by its own joints (J = I): the ellipsoid is
// {nu : |G^T nu| <= 1}, whose axes are 1/sigma_i(G), all equal for the antipodal pair.
TEST(Manipulability, FreeContactsOfAnIsotropicGraspMakeASphere) {
  const GraspGeometry g = pushing_to_origin({{1, 0, 0}, {-1, 0, 0}}, true);
  EXPECT_NEAR(eval("manipulability", g), 1.0, 1e-12);
  // Joints twice as fast along y: the ellipsoid stretches along the twists that move y.
  GraspGeometry h = g;
  h.jacobian_mm(1, 1) = h.jacobian_mm(4, 4) = 2.0;
  const double v = eval("manipulability", h);
  EXPECT_GT(v, 0.0);
  EXPECT_LT(v, 1.0);
}

// What makes the ellipsoid degenerate, each with its reason.
TEST(Manipulability, DegenerateGraspsSayWhy) {
  // In space the pair lets the object spin about the line through it, the joints still.
  const IndexValue spin = make_quality_index("manipulability", {})->Eval(pushing_to_origin({{1, 0, 0}, {-1, 0, 0}}, false));
  EXPECT_EQ(spin.value, 0.0);
  EXPECT_EQ(spin.reason, "the object can move with the joints still (the contacts do not hold it)");
  // Contacts on links that do not move (the palm): the object is held and cannot be moved.
  GraspGeometry fixed = pushing_to_origin({{1, 0, 0}, {-1, 0, 0}}, true);
  fixed.jacobian_mm.setZero();
  const IndexValue still = make_quality_index("manipulability", {})->Eval(fixed);
  EXPECT_EQ(still.value, 0.0);
  EXPECT_EQ(still.reason, "the hand moves the object in 0 of 3 dimensions");
}

TEST(QualityIndex, MisuseIsAnException) {
  EXPECT_THROW(make_quality_index("force_closur", {}), std::invalid_argument);
  EXPECT_THROW(make_quality_index("isotropy", {{"mu", 1}}), std::invalid_argument);
  EXPECT_THROW(make_quality_index("force_closure", {{"mu", 1}, {"cone_generators", 2.5}}), std::invalid_argument);
  EXPECT_THROW(make_quality_index("force_closure", {{"mu", 1}}), std::invalid_argument);  // no cone_generators
  GraspGeometry g = pushing_to_origin({{1, 0, 0}, {-1, 0, 0}}, false);
  g.pushes[0] *= 2.0;  // not unit
  EXPECT_THROW(make_quality_index("isotropy", {})->Eval(g), std::invalid_argument);
  g = pushing_to_origin({{1, 0, 0}, {-1, 0, 0}}, false);
  g.jacobian_mm.resize(5, 6);  // not 3 rows per contact
  EXPECT_THROW(make_quality_index("manipulability", {})->Eval(g), std::invalid_argument);
  // A spatial grasp takes a cone of 3 edges or more.
  EXPECT_THROW(make_quality_index("force_closure", {{"mu", 1}, {"cone_generators", 2}})->Eval(pushing_to_origin({{1, 0, 0}, {-1, 0, 0}}, false)),
               std::invalid_argument);
}

// The hull itself: a cube about the origin, of half-side a, has epsilon a and volume (2a)^3.
TEST(WrenchHull, CubeAboutTheOrigin) {
  Eigen::MatrixXd w(3, 8);
  for (int k = 0; k < 8; ++k) w.col(k) = 0.5 * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
  const WrenchHull h = wrench_hull(w);
  EXPECT_EQ(h.rank, 3);
  EXPECT_TRUE(h.origin_inside);
  EXPECT_NEAR(h.epsilon, 0.5, 1e-12);
  EXPECT_NEAR(h.volume, 1.0, 1e-12);
  w.row(0).array() += 0.5;  // the origin now on a face: not strictly inside
  const WrenchHull on = wrench_hull(w);
  EXPECT_FALSE(on.origin_inside);
  EXPECT_EQ(on.epsilon, 0.0);
}

}  // namespace
}  // namespace taskgrasp::quality
