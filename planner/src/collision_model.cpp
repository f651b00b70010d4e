#include "taskgrasp/planner/collision_model.h"

#include "bounding_volumes.h"

#include "taskgrasp/compiler/kinematic_tree.h"
#include "taskgrasp/compiler/kinematics.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBB.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

namespace taskgrasp::planner {
namespace {

using grammar::GeometrySpec;
using grammar::SpecError;
using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

enum class Kind { kArm, kHand, kObstacle, kObject };

/// A convex primitive of a body, for the point-in-solid test.
struct Solid {
  GeometrySpec::Shape shape = GeometrySpec::Shape::kBox;
  Eigen::Vector3d size_mm = Eigen::Vector3d::Zero();
  Eigen::Isometry3d body_to_shape = Eigen::Isometry3d::Identity();
};

bool is_primitive(const GeometrySpec& g) {
  return g.shape == GeometrySpec::Shape::kBox || g.shape == GeometrySpec::Shape::kCylinder ||
         g.shape == GeometrySpec::Shape::kCapsule || g.shape == GeometrySpec::Shape::kSphere;
}

Solid solid_of(const GeometrySpec& g) {
  Solid s;
  s.shape = g.shape;
  s.size_mm = g.size_mm;
  s.body_to_shape = to_isometry(g.pose).inverse();
  return s;
}

/// A convex solid of a body as an FCL shape (ConvexSolid), with its bounding sphere.
struct Part {
  std::shared_ptr<fcl::CollisionGeometryd> shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< in the body frame
  Eigen::Vector3d centre_local = Eigen::Vector3d::Zero();   ///< bounding sphere, body frame
  double radius = 0.0;
  BoundingBox box;          ///< body frame
  BoundingCapsule capsule;  ///< body frame
};

Part make_part(const ConvexSolid& s) {
  Part p;
  p.pose = s.pose;
  const Eigen::Vector3d& z = s.size_mm;
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // of the primitive's box, in its frame
  BoundingCapsule cap;                             // the primitive's, in its frame
  switch (s.kind) {
    case ConvexSolid::Kind::kBox: {
      p.shape = std::make_shared<fcl::Boxd>(z[0], z[1], z[2]);
      p.radius = 0.5 * z.norm();
      half = 0.5 * z;
      Eigen::Index k = 0;
      half.maxCoeff(&k);
      cap.b = Eigen::Vector3d::Unit(k) * half[k];
      cap.a = -cap.b;
      Eigen::Vector3d across = half;
      across[k] = 0.0;
      cap.radius = across.norm();
      break;
    }
    case ConvexSolid::Kind::kCylinder:
      p.shape = std::make_shared<fcl::Cylinderd>(z[0], z[1]);
      p.radius = std::hypot(z[0], 0.5 * z[1]);
      half = Eigen::Vector3d(z[0], z[0], 0.5 * z[1]);
      cap = {Eigen::Vector3d(0, 0, -0.5 * z[1]), Eigen::Vector3d(0, 0, 0.5 * z[1]), z[0]};
      break;
    case ConvexSolid::Kind::kCapsule:
      p.shape = std::make_shared<fcl::Capsuled>(z[0], z[1]);
      p.radius = z[0] + 0.5 * z[1];
      half = Eigen::Vector3d(z[0], z[0], z[0] + 0.5 * z[1]);
      cap = {Eigen::Vector3d(0, 0, -0.5 * z[1]), Eigen::Vector3d(0, 0, 0.5 * z[1]), z[0]};
      break;
    case ConvexSolid::Kind::kSphere:
      p.shape = std::make_shared<fcl::Sphered>(z[0]);
      p.radius = z[0];
      half = Eigen::Vector3d::Constant(z[0]);
      cap.radius = z[0];
      break;
    case ConvexSolid::Kind::kPolytope: {
      const auto& m = s.polytope;
      auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(m.vertices_mm.begin(), m.vertices_mm.end());
      auto faces = std::make_shared<std::vector<int>>();
      for (const auto& t : m.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
      p.shape = std::make_shared<fcl::Convexd>(vertices, static_cast<int>(m.triangles.size()), faces);
      Eigen::Vector3d lo = m.vertices_mm.front(), hi = lo;
      for (const auto& v : m.vertices_mm) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      const Eigen::Vector3d c = 0.5 * (lo + hi);
      for (const auto& v : m.vertices_mm) p.radius = std::max(p.radius, (v - c).norm());
      p.centre_local = c;  // the polytope is in the body frame; pose is the identity
      p.box = box_of_points(m.vertices_mm);
      p.capsule = capsule_of_points(m.vertices_mm);
      return p;
    }
  }
  p.centre_local = p.pose.translation();
  p.box.pose = p.pose;
  p.box.half = half;
  p.capsule = {p.pose * cap.a, p.pose * cap.b, cap.radius};
  return p;
}

std::shared_ptr<Bvh> make_bvh(const compiler::TriangleMesh& mesh) {
  std::vector<fcl::Vector3d> points(mesh.vertices_mm.begin(), mesh.vertices_mm.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  auto bvh = std::make_shared<Bvh>();
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  bvh->addSubModel(points, triangles);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

/// A body's mesh as an FCL BVH, built on first use (a body that is a union of convex solids only
/// needs it for distances). Shared by the copies of a model; safe to use from several threads.
class LazyBvh {
 public:
  explicit LazyBvh(compiler::TriangleMesh mesh) : mesh_(std::move(mesh)) {}
  const Bvh* get() const {
    std::call_once(once_, [this] { bvh_ = make_bvh(mesh_); });
    return bvh_.get();
  }

 private:
  compiler::TriangleMesh mesh_;
  mutable std::once_flag once_;
  mutable std::shared_ptr<Bvh> bvh_;
};

struct Body {
  std::string name;
  Kind kind = Kind::kArm;
  std::size_t index = 0;  ///< arm: into ArmModel::links(); hand: into KinematicTree::links(); obstacle: into scene
  std::string link;
  std::shared_ptr<const LazyBvh> bvh;
  Eigen::Vector3d centre_local = Eigen::Vector3d::Zero();  ///< bounding sphere, body frame
  double radius = 0.0;
  Eigen::Vector3d box_centre_local = Eigen::Vector3d::Zero();  ///< bounding box, body frame
  Eigen::Vector3d box_half_local = Eigen::Vector3d::Zero();
  Eigen::Vector3d first_vertex_local = Eigen::Vector3d::Zero();
  std::vector<Solid> solids;  ///< the primitives among its geometry, body frame
  /// Its geometry as convex solids, when it is a union of them (convex_solids); empty when not.
  std::vector<Part> parts;
};

/// Appends the geometry's convex solids to the body's parts; false (nothing appended) when the
/// geometry is not a union of convex solids, so that the body keeps to its mesh.
bool add_parts(std::vector<Part>& parts, const GeometrySpec& g) {
  const auto solids = convex_solids(g);
  if (!solids) return false;
  for (const auto& s : *solids) parts.push_back(make_part(s));
  return true;
}


void set_bounds(Body& b, const compiler::TriangleMesh& mesh) {
  Eigen::Vector3d lo = mesh.vertices_mm.front(), hi = lo;
  for (const auto& v : mesh.vertices_mm) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  b.centre_local = 0.5 * (lo + hi);
  b.box_centre_local = b.centre_local;
  b.box_half_local = 0.5 * (hi - lo);
  b.radius = 0.0;
  for (const auto& v : mesh.vertices_mm) b.radius = std::max(b.radius, (v - b.centre_local).norm());
  b.first_vertex_local = mesh.vertices_mm.front();
}

/// Is the sphere (centre in the world frame) clear of the body's bounding box (body at pose t)?
bool sphere_clear_of_box(const Eigen::Vector3d& centre_world, double radius, const Body& b, const Eigen::Isometry3d& t) {
  const Eigen::Vector3d p = t.linear().transpose() * (centre_world - t.translation()) - b.box_centre_local;
  const Eigen::Vector3d outside = (p.cwiseAbs() - b.box_half_local).cwiseMax(0.0);
  return outside.squaredNorm() > radius * radius;
}

/// Is the point (in the shape's frame) inside the primitive?
bool inside(const Solid& b, const Eigen::Vector3d& p) {
  switch (b.shape) {
    case GeometrySpec::Shape::kBox: return (p.cwiseAbs() - b.size_mm / 2).maxCoeff() <= 0.0;
    case GeometrySpec::Shape::kCylinder:
      return std::hypot(p.x(), p.y()) <= b.size_mm[0] && std::abs(p.z()) <= b.size_mm[1] / 2;
    case GeometrySpec::Shape::kCapsule: {
      const double z = std::clamp(p.z(), -b.size_mm[1] / 2, b.size_mm[1] / 2);
      return (p - Eigen::Vector3d(0, 0, z)).norm() <= b.size_mm[0];
    }
    case GeometrySpec::Shape::kSphere: return p.norm() <= b.size_mm[0];
    default: return false;
  }
}

/// Is the world point inside one of the body's solids (body at pose t)?
bool inside_body(const Body& b, const Eigen::Isometry3d& t, const Eigen::Vector3d& point_world) {
  if (b.solids.empty()) return false;
  const Eigen::Vector3d local = t.inverse() * point_world;
  return std::any_of(b.solids.begin(), b.solids.end(), [&](const Solid& s) { return inside(s, s.body_to_shape * local); });
}

struct Pair {
  std::size_t a = 0;
  std::size_t b = 0;
  double reach2 = 0.0;  ///< (radius a + radius b)^2: farther bounding-sphere centres cannot touch
};

/// The pair of a list that collided last: checked first next time. Samples drawn near each
/// other tend to collide on the same pair, so a rejected sample usually costs one FCL call.
/// Only the order of the checks changes, never their boolean result (relaxed atomics, so
/// threads sharing a model stay race-free).
struct PairHint {
  mutable std::atomic<std::size_t> index{0};
  PairHint() = default;
  PairHint(const PairHint& o) : index(o.index.load(std::memory_order_relaxed)) {}
  PairHint& operator=(const PairHint& o) {
    index.store(o.index.load(std::memory_order_relaxed), std::memory_order_relaxed);
    return *this;
  }
};

}  // namespace

struct CollisionModel::Impl {
  std::optional<ArmModel> arm;  ///< none: the hand alone, its palm at world_base
  grammar::HandSpec hand;
  std::optional<compiler::KinematicTree> tree;  ///< the hand's, for poses()
  Eigen::Isometry3d world_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_object = Eigen::Isometry3d::Identity();
  std::vector<Body> bodies;
  std::vector<std::string> names;
  std::vector<Pair> self, arm_self, environment;
  std::vector<Pair> flange_self, flange_environment;  ///< pairs of bodies rigid_with_flange()
  std::vector<Pair> finger_self, finger_environment;  ///< the others: a body the hand angles move
  PairHint self_hint, arm_self_hint, environment_hint, flange_self_hint, flange_environment_hint;
  PairHint finger_self_hint, finger_environment_hint;
  std::vector<BodyPair> self_names, environment_names;

  JointVector joint_vector(const Configuration& x) const {
    JointVector v;
    v.arm_rad = x.arm_rad;
    v.hand_rad.assign(tree->angles().size(), 0.0);
    for (std::size_t k = 0; k < v.hand_rad.size(); ++k) {
      const auto it = x.hand_rad.find(tree->angles()[k]);
      if (it != x.hand_rad.end()) v.hand_rad[k] = it->second;
    }
    return v;
  }

  std::vector<Eigen::Isometry3d> poses(const Configuration& x) const { return place_scratch(joint_vector(x)).t; }

  /// Body frames and bounding-sphere centres in the world, for one configuration.
  struct Placement {
    std::vector<Eigen::Isometry3d> t;
    std::vector<Eigen::Vector3d> centre;
  };

  /// A thread's buffers for the boolean checks, reused from check to check so that one makes
  /// no allocation (a check is a few microseconds; its five allocations and frees were ~4% of
  /// the planners' profile). The reference place_scratch returns is valid until the next call
  /// on the same thread.
  struct Scratch {
    std::vector<double> angles;
    std::vector<compiler::LinkPose> hand_links;
    Placement placed;
  };
  static Scratch& scratch() {
    thread_local Scratch s;
    return s;
  }

  /// The placement of every body into the thread's scratch. Without `hand_rad`, only the
  /// bodies the arm angles alone place (rigid_with_flange) and the static ones: the fingers'
  /// entries are left at the identity (not to be used).
  const Placement& place_scratch(const ArmAngles& q_rad, const std::vector<double>* hand_rad) const {
    Scratch& s = scratch();
    s.placed.t.resize(bodies.size());
    s.placed.centre.resize(bodies.size());
    const ArmModel::SegmentPoses segments = arm ? arm->segment_poses(q_rad) : ArmModel::SegmentPoses{};
    if (hand_rad) {
      s.angles.assign(hand_rad->begin(), hand_rad->end());
      tree->apply_couplings(s.angles);  // followers from their leaders
    }
    const Eigen::Isometry3d world_palm = arm ? world_base * arm->palm_pose(segments) : world_base;
    s.hand_links.clear();
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const Body& b = bodies[i];
      Eigen::Isometry3d& out = s.placed.t[i];
      switch (b.kind) {
        case Kind::kArm: out = world_base * arm->link_pose(segments, b.index); break;
        case Kind::kHand: {
          if (!hand_rad) {
            out = b.link == hand.root ? world_palm : Eigen::Isometry3d::Identity();
            break;
          }
          if (s.hand_links.empty()) tree->link_poses(s.angles, s.hand_links);
          const compiler::LinkPose& lp = s.hand_links[b.index];
          Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
          t.linear() = lp.rotation;
          t.translation() = lp.position_mm;
          out = world_palm * t;
          break;
        }
        case Kind::kObstacle: out = Eigen::Isometry3d::Identity(); break;  // meshes are in the world frame
        case Kind::kObject: out = world_object; break;
      }
      s.placed.centre[i] = out * b.centre_local;
    }
    return s.placed;
  }
  const Placement& place_scratch(const JointVector& x) const {
    if (x.hand_rad.size() != tree->angles().size())
      throw std::invalid_argument("CollisionModel: a JointVector needs " + std::to_string(tree->angles().size()) +
                                  " hand angles, got " + std::to_string(x.hand_rad.size()));
    return place_scratch(x.arm_rad, &x.hand_rad);
  }
  const Placement& place_scratch(const ArmAngles& q_rad) const { return place_scratch(q_rad, nullptr); }
  /// A placement of one's own (a copy of the scratch's), for the callers that keep it.
  Placement place(const Configuration& x) const { return place_scratch(joint_vector(x)); }
  Placement place(const JointVector& x) const { return place_scratch(x); }

  /// Are the pair's bounding spheres apart? (The first, cheapest rejection; inline, as it
  /// rejects ~90% of the pairs of a free configuration.)
  static bool spheres_apart(const Pair& p, const Placement& placed) {
    return (placed.centre[p.a] - placed.centre[p.b]).squaredNorm() > p.reach2;
  }

  bool collide(const Pair& p, const Placement& placed) const { return !spheres_apart(p, placed) && collide_close(p, placed); }

  /// collide() for a pair whose bounding spheres overlap.
  bool collide_close(const Pair& p, const Placement& placed) const {
    const Body& a = bodies[p.a];
    const Body& b = bodies[p.b];
    const auto& t = placed.t;
    // Cheap rejections before FCL: each bounding sphere against the other's bounding box (what
    // rejects the pairs with large flat obstacles, whose spheres are huge).
    const Eigen::Vector3d& ca = placed.centre[p.a];
    const Eigen::Vector3d& cb = placed.centre[p.b];
    if (sphere_clear_of_box(ca, a.radius, b, t[p.b]) || sphere_clear_of_box(cb, b.radius, a, t[p.a])) return false;
    if (!a.parts.empty() && !b.parts.empty()) return collide_parts(a, t[p.a], b, t[p.b]);
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(a.bvh->get(), t[p.a], b.bvh->get(), t[p.b], request, result);
    if (result.isCollision()) return true;
    // No crossing triangles: one body may still lie wholly inside the other. Then all its
    // vertices are inside, so testing one against the other's convex primitives decides it.
    return inside_body(b, t[p.b], t[p.a] * a.first_vertex_local) || inside_body(a, t[p.a], t[p.b] * b.first_vertex_local);
  }

  /// Two bodies made of convex solids (at poses ta, tb): does a solid of one overlap one of
  /// the other? Part bounding spheres first, then FCL's convex test (GJK, libccd).
  static bool collide_parts(const Body& a, const Eigen::Isometry3d& ta, const Body& b, const Eigen::Isometry3d& tb) {
    for (const Part& pa : a.parts) {
      const Eigen::Vector3d ca = ta * pa.centre_local;
      for (const Part& pb : b.parts) {
        const double reach = pa.radius + pb.radius;
        const Eigen::Vector3d cb = tb * pb.centre_local;
        if ((ca - cb).squaredNorm() > reach * reach) continue;
        // The parts' bounding capsules and boxes, before GJK.
        if (capsules_apart(pa.capsule, ta, pb.capsule, tb)) continue;
        const Eigen::Isometry3d ba = ta * pa.box.pose, bb = tb * pb.box.pose;
        if (!fcl::OBBd(ba.linear(), ba.translation(), pa.box.half).overlap(fcl::OBBd(bb.linear(), bb.translation(), pb.box.half)))
          continue;
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(pa.shape.get(), ta * pa.pose, pb.shape.get(), tb * pb.pose, request, result);
        if (result.isCollision()) return true;
      }
    }
    return false;
  }

  DistanceResult distance(const Configuration& x, bool with_self, bool with_environment) const;

  void build(const ArmModel* arm, const grammar::HandSpec& hand, const std::vector<GeometrySpec>& obstacles,
             const grammar::ObjectSpec* object, const CollisionOptions& options);

  /// Arm links and the hand's root link (the palm): placed by the arm angles alone.
  bool rigid_with_flange(const Body& b) const { return b.kind == Kind::kArm || (b.kind == Kind::kHand && b.link == hand.root); }

  bool any(const std::vector<Pair>& pairs, const PairHint& hint, const Placement& t) const {
    const std::size_t n = pairs.size();
    if (n == 0) return false;
    const std::size_t first = hint.index.load(std::memory_order_relaxed) % n;
    for (std::size_t k = 0, i = first; k < n; ++k, i = i + 1 == n ? 0 : i + 1) {
      if (spheres_apart(pairs[i], t)) continue;
      if (collide_close(pairs[i], t)) {
        hint.index.store(i, std::memory_order_relaxed);
        return true;
      }
    }
    return false;
  }
};

CollisionModel::CollisionModel(const ArmModel& arm, const grammar::HandSpec& hand, const grammar::SceneSpec& scene,
                               const grammar::ObjectSpec* object, const CollisionOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->world_base = to_isometry(scene.arm_base);
  impl_->world_object = to_isometry(scene.object_pose);
  impl_->build(&arm, hand, scene.obstacles, object, options);
}

CollisionModel::CollisionModel(const grammar::HandSpec& hand, const grammar::ObjectSpec& object, const Eigen::Isometry3d& object_in_palm,
                               const CollisionOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->world_object = object_in_palm;
  impl_->build(nullptr, hand, {}, &object, options);
}

void CollisionModel::Impl::build(const ArmModel* arm_model, const grammar::HandSpec& hand_spec, const std::vector<GeometrySpec>& obstacles,
                                 const grammar::ObjectSpec* object, const CollisionOptions& options) {
  Impl& m = *this;
  if (arm_model) m.arm = *arm_model;
  m.hand = hand_spec;
  m.tree.emplace(hand_spec);
  const std::vector<grammar::GeometrySpec> no_geometry;
  const std::vector<grammar::GeometrySpec>& arm_collision = arm_model ? arm_model->collision() : no_geometry;

  // Robot bodies: merged geometry per link.
  std::map<std::string, compiler::TriangleMesh> arm_meshes, hand_meshes;
  std::map<std::string, std::vector<Solid>> arm_solids, hand_solids;
  std::map<std::string, std::vector<Part>> arm_parts, hand_parts;
  std::set<std::string> not_convex;  // "arm:<link>" / "hand:<link>" with geometry that is not a union of convex solids
  for (const auto& g : arm_collision) {
    if (!arm_model->link(g.link)) throw SpecError(g.where, "arm collision geometry on unknown link '" + g.link + "'");
    append(arm_meshes[g.link], tessellate(g, nullptr, options.tessellation));
    if (is_primitive(g)) arm_solids[g.link].push_back(solid_of(g));
    if (!add_parts(arm_parts[g.link], g)) not_convex.insert("arm:" + g.link);
  }
  std::set<std::string> hand_link_names;
  for (const auto& l : hand.links) hand_link_names.insert(l.name);
  for (const auto& g : hand.collision) {
    if (!hand_link_names.count(g.link)) throw SpecError(g.where, "hand collision geometry on unknown link '" + g.link + "'");
    append(hand_meshes[g.link], tessellate(g, nullptr, options.tessellation));
    if (is_primitive(g)) hand_solids[g.link].push_back(solid_of(g));
    if (!add_parts(hand_parts[g.link], g)) not_convex.insert("hand:" + g.link);
  }
  const auto add = [&](Body b, const compiler::TriangleMesh& mesh) {
    if (mesh.triangles.empty()) return;
    b.bvh = std::make_shared<const LazyBvh>(mesh);
    set_bounds(b, mesh);
    m.names.push_back(b.name);
    m.bodies.push_back(std::move(b));
  };
  for (std::size_t i = 0; arm_model && i < arm_model->links().size(); ++i) {
    const auto it = arm_meshes.find(arm_model->links()[i].name);
    if (it == arm_meshes.end()) continue;
    Body b;
    b.name = "arm:" + it->first;
    b.kind = Kind::kArm;
    b.index = i;
    b.link = it->first;
    b.solids = arm_solids[it->first];
    if (!not_convex.count(b.name)) b.parts = arm_parts[it->first];
    add(std::move(b), it->second);
  }
  for (std::size_t i = 0; i < hand.links.size(); ++i) {
    const auto it = hand_meshes.find(hand.links[i].name);
    if (it == hand_meshes.end()) continue;
    const int placed = m.tree->link_index(it->first);
    if (placed < 0) throw SpecError(hand.where, "hand link '" + it->first + "' has collision geometry but no joint chain to the root");
    Body b;
    b.name = "hand:" + it->first;
    b.kind = Kind::kHand;
    b.index = static_cast<std::size_t>(placed);
    b.link = it->first;
    b.solids = hand_solids[it->first];
    if (!not_convex.count(b.name)) b.parts = hand_parts[it->first];
    add(std::move(b), it->second);
  }
  const std::size_t robot_count = m.bodies.size();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const GeometrySpec& g = obstacles[i];
    Body b;
    b.name = "obstacle:" + std::to_string(i);
    b.kind = Kind::kObstacle;
    b.index = i;
    if (is_primitive(g)) b.solids.push_back(solid_of(g));
    if (!add_parts(b.parts, g)) b.parts.clear();
    add(std::move(b), tessellate(g, nullptr, options.tessellation));
  }
  if (object && options.object_is_obstacle) {
    compiler::TriangleMesh mesh;
    Body b;
    bool convex = true;
    for (const auto& g : object->collision) {
      append(mesh, tessellate(g, object, options.tessellation));
      if (is_primitive(g)) b.solids.push_back(solid_of(g));
      convex = convex && add_parts(b.parts, g);
    }
    if (!convex) b.parts.clear();
    b.name = "object";
    b.kind = Kind::kObject;
    add(std::move(b), mesh);
  }

  // Moving joints between robot links: arm links by segment, hand links by their tree depth,
  // the palm rigid with segment 6.
  std::map<std::string, std::pair<std::string, int>> hand_parent;  // child -> (parent, moving?)
  for (const auto& j : hand.joints) hand_parent[j.child] = {j.parent, j.type == grammar::JointType::kFixed ? 0 : 1};
  const auto hand_ancestors = [&](const std::string& link) {
    std::vector<std::pair<std::string, int>> chain{{link, 0}};  // (ancestor, moving joints to it)
    for (std::string l = link; hand_parent.count(l);) {
      const auto& [parent, moving] = hand_parent.at(l);
      chain.emplace_back(parent, chain.back().second + moving);
      l = parent;
    }
    return chain;
  };
  const auto joints_between = [&](const Body& a, const Body& b) {
    const auto arm_segment = [&](const Body& x) { return arm_model->links()[x.index].segment; };
    if (a.kind == Kind::kArm && b.kind == Kind::kArm) return std::abs(arm_segment(a) - arm_segment(b));
    if (a.kind == Kind::kHand && b.kind == Kind::kHand) {
      const auto ca = hand_ancestors(a.link), cb = hand_ancestors(b.link);
      for (const auto& [lb, mb] : cb)
        for (const auto& [la, ma] : ca)
          if (la == lb) return ma + mb;
      return std::numeric_limits<int>::max();
    }
    const Body& arm_body = a.kind == Kind::kArm ? a : b;
    const Body& hand_body = a.kind == Kind::kArm ? b : a;
    return (kArmJoints - arm_segment(arm_body)) + hand_ancestors(hand_body.link).back().second;
  };
  const auto make_pair = [&](std::size_t i, std::size_t j) {
    const double reach = m.bodies[i].radius + m.bodies[j].radius;
    return Pair{i, j, reach * reach};
  };
  for (std::size_t i = 0; i < robot_count; ++i) {
    for (std::size_t j = i + 1; j < robot_count; ++j) {
      if (joints_between(m.bodies[i], m.bodies[j]) < 2) continue;
      const Pair pair = make_pair(i, j);
      m.self.push_back(pair);
      m.self_names.push_back({m.bodies[i].name, m.bodies[j].name});
      if (m.bodies[i].kind == Kind::kArm && m.bodies[j].kind == Kind::kArm) m.arm_self.push_back(pair);
      if (m.rigid_with_flange(m.bodies[i]) && m.rigid_with_flange(m.bodies[j])) m.flange_self.push_back(pair);
      else m.finger_self.push_back(pair);
    }
  }
  for (std::size_t i = 0; i < robot_count; ++i) {
    const Body& r = m.bodies[i];
    if (r.kind == Kind::kArm && arm_model->links()[r.index].segment == 0) continue;  // static
    for (std::size_t j = robot_count; j < m.bodies.size(); ++j) {
      const Pair pair = make_pair(i, j);
      m.environment.push_back(pair);
      if (m.rigid_with_flange(r)) m.flange_environment.push_back(pair);
      else m.finger_environment.push_back(pair);
      m.environment_names.push_back({r.name, m.bodies[j].name});
    }
  }
}

CollisionModel::~CollisionModel() = default;
CollisionModel::CollisionModel(const CollisionModel& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
CollisionModel& CollisionModel::operator=(const CollisionModel& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
CollisionModel::CollisionModel(CollisionModel&&) noexcept = default;
CollisionModel& CollisionModel::operator=(CollisionModel&&) noexcept = default;

bool CollisionModel::in_collision(const Configuration& x) const { return in_collision(impl_->joint_vector(x)); }

bool CollisionModel::in_collision(const JointVector& x) const {
  const auto& t = impl_->place_scratch(x);
  return impl_->any(impl_->self, impl_->self_hint, t) || impl_->any(impl_->environment, impl_->environment_hint, t);
}

const std::vector<std::string>& CollisionModel::hand_angle_names() const { return impl_->tree->angles(); }
JointVector CollisionModel::joint_vector(const Configuration& x) const { return impl_->joint_vector(x); }

bool CollisionModel::self_collision(const Configuration& x) const { return impl_->any(impl_->self, impl_->self_hint, impl_->place(x)); }

bool CollisionModel::arm_self_collision(const ArmAngles& q_rad) const {
  return impl_->any(impl_->arm_self, impl_->arm_self_hint, impl_->place_scratch(q_rad));
}

bool CollisionModel::arm_collision(const ArmAngles& q_rad) const {
  const auto& t = impl_->place_scratch(q_rad);
  return impl_->any(impl_->flange_self, impl_->flange_self_hint, t) ||
         impl_->any(impl_->flange_environment, impl_->flange_environment_hint, t);
}

bool CollisionModel::finger_collision(const Configuration& x) const { return finger_collision(impl_->joint_vector(x)); }

bool CollisionModel::finger_collision(const JointVector& x) const {
  const auto& t = impl_->place_scratch(x);
  return impl_->any(impl_->finger_self, impl_->finger_self_hint, t) ||
         impl_->any(impl_->finger_environment, impl_->finger_environment_hint, t);
}

bool CollisionModel::environment_collision(const Configuration& x) const {
  return impl_->any(impl_->environment, impl_->environment_hint, impl_->place(x));
}

void CollisionModel::set_object_pose(const Eigen::Isometry3d& world_object) { impl_->world_object = world_object; }

std::vector<BodyPair> CollisionModel::colliding_pairs(const Configuration& x) const {
  const auto t = impl_->place(x);
  std::vector<BodyPair> out;
  for (std::size_t k = 0; k < impl_->self.size(); ++k)
    if (impl_->collide(impl_->self[k], t)) out.push_back(impl_->self_names[k]);
  for (std::size_t k = 0; k < impl_->environment.size(); ++k)
    if (impl_->collide(impl_->environment[k], t)) out.push_back(impl_->environment_names[k]);
  return out;
}

DistanceResult CollisionModel::distance(const Configuration& x) const { return impl_->distance(x, true, true); }
DistanceResult CollisionModel::environment_distance(const Configuration& x) const {
  return impl_->distance(x, false, true);
}
DistanceResult CollisionModel::self_distance(const Configuration& x) const { return impl_->distance(x, true, false); }

DistanceResult CollisionModel::Impl::distance(const Configuration& x, bool with_self, bool with_environment) const {
  const Impl& m = *this;
  const Placement placed = m.place(x);
  const auto& t = placed.t;
  DistanceResult best;
  best.distance_mm = std::numeric_limits<double>::infinity();
  const auto visit = [&](const std::vector<Pair>& pairs, const std::vector<BodyPair>& pair_names) {
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const Pair& p = pairs[k];
      const Body& a = m.bodies[p.a];
      const Body& b = m.bodies[p.b];
      const double lower = (placed.centre[p.a] - placed.centre[p.b]).norm() - a.radius - b.radius;
      if (lower >= best.distance_mm) continue;
      if (m.collide(p, placed)) {
        best.distance_mm = 0.0;
        best.pair = pair_names[k];
        best.point_first_mm = best.point_second_mm = t[p.a] * a.first_vertex_local;
        return true;
      }
      fcl::DistanceRequestd request(true);
      fcl::DistanceResultd result;
      fcl::distance(a.bvh->get(), t[p.a], b.bvh->get(), t[p.b], request, result);
      if (result.min_distance < best.distance_mm) {
        best.distance_mm = std::max(0.0, result.min_distance);
        best.pair = pair_names[k];
        best.point_first_mm = result.nearest_points[0];
        best.point_second_mm = result.nearest_points[1];
      }
    }
    return false;
  };
  if (!(with_self && visit(m.self, m.self_names)) && with_environment) visit(m.environment, m.environment_names);
  return best;
}

const std::vector<std::string>& CollisionModel::bodies() const { return impl_->names; }
const std::vector<BodyPair>& CollisionModel::self_pairs() const { return impl_->self_names; }
const std::vector<BodyPair>& CollisionModel::environment_pairs() const { return impl_->environment_names; }
std::vector<Eigen::Isometry3d> CollisionModel::body_poses(const Configuration& x) const { return impl_->poses(x); }

}  // namespace taskgrasp::planner
