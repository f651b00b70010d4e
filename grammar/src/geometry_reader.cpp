#include "geometry_reader.h"

#include "taskgrasp/grammar/expression.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace taskgrasp::grammar::detail {
namespace {

Eigen::Matrix3d read_rotation_rows(const Value& v, ReadContext& ctx, const std::string& what) {
  if (!v.is_sequence() || v.items.size() != 3) throw SpecError(v.where, what + " must be three rows of three numbers");
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) r.row(i) = read_vector(v.items[static_cast<std::size_t>(i)], what).transpose();
  const double err = (r.transpose() * r - Eigen::Matrix3d::Identity()).norm();
  if (err > 1e-6 || r.determinant() < 0) throw SpecError(v.where, what + " is not a rotation matrix");
  if (err > 1e-12) {
    ctx.sink.warn(v.where, what + " is not exactly orthonormal; re-orthonormalised");
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
    r = svd.matrixU() * svd.matrixV().transpose();
  }
  return r;
}

}  // namespace

Pose read_pose(const Value& v, ReadContext& ctx, const std::string& what) {
  MapReader r(v, what, keys_of("pose"), ctx);
  Pose p;
  if (const Value* pos = r.get("position")) p.position_mm = read_point(*pos, ctx, what + " position");
  const Value* rpy = r.get("rpy");
  const Value* rot = r.get("rotation");
  if (rpy && rot) throw SpecError(rot->where, what + " gives both 'rpy' and 'rotation'");
  if (rpy) {
    if (!rpy->is_sequence() || rpy->items.size() != 3) throw SpecError(rpy->where, "rpy must be [roll, pitch, yaw]");
    const double a = read_angle(rpy->items[0], ctx, "roll"), b = read_angle(rpy->items[1], ctx, "pitch"),
                 c = read_angle(rpy->items[2], ctx, "yaw");
    p.rotation = rotation_from_rpy(a, b, c);
  }
  if (rot) p.rotation = read_rotation_rows(*rot, ctx, what + " rotation");
  return p;
}

PatchSpec read_patch(const Value& v, ReadContext& ctx, bool on_hand) {
  MapReader r(v, "a patch", keys_of("patch"), ctx);
  PatchSpec p;
  p.where = item_where(v);
  p.name = read_identifier(r.require("name"), "patch name");
  if (on_hand) p.link = read_string(r.require("link"), "patch link");
  else if (const Value* l = r.get("link")) throw SpecError(l->where, "object patches have no 'link' (they are in the object frame)");
  const Value& deg = r.require("degree");
  if (!deg.is_sequence() || deg.items.size() != 2) throw SpecError(deg.where, "degree must be [M, N]");
  const int m = read_int(deg.items[0], "degree"), n = read_int(deg.items[1], "degree");
  if (m < 0 || n < 0 || m > 12 || n > 12) throw SpecError(deg.where, "patch degrees must be between 0 and 12");
  const Value& cps = require_sequence(r.require("control_points"), "control_points");
  if (cps.items.size() != static_cast<std::size_t>(m + 1))
    throw SpecError(cps.where, "a degree [" + std::to_string(m) + ", " + std::to_string(n) + "] patch needs " +
                                   std::to_string(m + 1) + " rows of control points, not " +
                                   std::to_string(cps.items.size()));
  std::vector<Eigen::Vector3d> pts;
  for (const auto& row : cps.items) {
    require_sequence(row, "a row of control points");
    if (row.items.size() != static_cast<std::size_t>(n + 1))
      throw SpecError(row.where, "each row needs " + std::to_string(n + 1) + " control points, not " +
                                     std::to_string(row.items.size()));
    for (const auto& pt : row.items) {
      pts.push_back(read_point(pt, ctx, "a control point"));  // each coordinate at most 1e6 mm (read_length)
    }
  }
  p.patch = BezierPatch(m, n, std::move(pts));
  if (p.patch.is_surface()) {
    const auto b = p.patch.control_bounds();
    const double scale = (b[1] - b[0]).squaredNorm();
    double u = 0, w = 0;
    if (!(p.patch.min_normal_norm_on_grid(32, &u, &w) > 1e-9 * scale))
      throw SpecError(v.where, "the normal p_u x p_v of patch '" + p.name + "' vanishes at (u, v) = (" + format_number(u) +
                                   ", " + format_number(w) + "); a contact patch needs a normal everywhere on [0,1]^2");
  } else if (p.patch.is_curve()) {
    const int deg_c = std::max(m, n);
    for (int a = 0; a <= 32; ++a) {
      const double t = a / 32.0;
      const Eigen::Vector3d d = m > 0 ? p.patch.derivative_u(t, 0) : p.patch.derivative_v(0, t);
      if (!(d.norm() > 1e-12)) throw SpecError(v.where, "curve patch '" + p.name + "' has a vanishing tangent");
    }
    (void)deg_c;
  }
  return p;
}

GeometrySpec read_geometry(const Value& v, ReadContext& ctx, bool on_links) {
  MapReader r(v, "a collision geometry", keys_of("geometry"), ctx);
  GeometrySpec g;
  g.where = v.where;
  if (const Value* l = r.get("link")) {
    if (!on_links) throw SpecError(l->where, "'link' is only for hand and arm geometry");
    g.link = read_string(*l, "geometry link");
  } else if (on_links) {
    throw SpecError(v.where, "hand collision geometry needs a 'link'");
  }
  int shapes = 0;
  if (const Value* m = r.get("mesh")) {
    ++shapes;
    g.shape = GeometrySpec::Shape::kMesh;
    g.mesh_path = ctx.store.resolve(read_string(*m, "mesh path"), m->where.file, m->where).string();
    ctx.store.hash_data_file(g.mesh_path, m->where);
    g.mesh_where = m->where;
  }
  if (const Value* b = r.get("box")) {
    ++shapes;
    g.shape = GeometrySpec::Shape::kBox;
    g.size_mm = read_point(*b, ctx, "box size");
    if ((g.size_mm.array() <= 0).any()) throw SpecError(b->where, "box edges must be positive");
  }
  for (const char* key : {"cylinder", "capsule"}) {
    if (const Value* c = r.get(key)) {
      ++shapes;
      g.shape = std::string(key) == "cylinder" ? GeometrySpec::Shape::kCylinder : GeometrySpec::Shape::kCapsule;
      MapReader cr(*c, std::string("a ") + key, keys_of("cylinder"), ctx);
      g.size_mm = {read_length(cr.require("radius"), ctx, "radius"), read_length(cr.require("length"), ctx, "length"), 0};
      if (g.size_mm[0] <= 0 || g.size_mm[1] <= 0) throw SpecError(c->where, std::string(key) + " radius and length must be positive");
    }
  }
  if (const Value* s = r.get("sphere")) {
    ++shapes;
    g.shape = GeometrySpec::Shape::kSphere;
    const Value* rad = s;
    if (s->is_map()) rad = &MapReader(*s, "a sphere", keys_of("sphere")).require("radius");
    g.size_mm = {read_length(*rad, ctx, "sphere radius"), 0, 0};
    if (g.size_mm[0] <= 0) throw SpecError(s->where, "sphere radius must be positive");
  }
  if (const Value* p = r.get("patches")) {
    ++shapes;
    g.shape = GeometrySpec::Shape::kPatches;
    if (!read_bool(*p, "patches")) throw SpecError(p->where, "'patches: false' describes no geometry");
  }
  if (shapes != 1) throw SpecError(v.where, "a collision geometry needs exactly one of mesh, box, cylinder, capsule, sphere, patches");
  if (const Value* s = r.get("scale")) {
    g.mesh_scale = read_number(*s, "mesh scale");
    if (g.mesh_scale <= 0) throw SpecError(s->where, "mesh scale must be positive");
  }
  if (const Value* p = r.get("pose")) g.pose = read_pose(*p, ctx, "geometry pose");
  return g;
}

namespace {

// True when `x` (in the frame the geometry is placed in) is inside the primitive `g`; false
// for meshes and tessellated patches, which are not tested.
bool inside_primitive(const GeometrySpec& g, const Eigen::Vector3d& x) {
  const Eigen::Vector3d l = g.pose.rotation.transpose() * (x - g.pose.position_mm);
  switch (g.shape) {
    case GeometrySpec::Shape::kBox: return (l.cwiseAbs() - 0.5 * g.size_mm).maxCoeff() < 0;
    case GeometrySpec::Shape::kSphere: return l.norm() < g.size_mm.x();
    case GeometrySpec::Shape::kCylinder: return l.head<2>().norm() < g.size_mm.x() && std::abs(l.z()) < 0.5 * g.size_mm.y();
    case GeometrySpec::Shape::kCapsule: {
      const double z = std::clamp(l.z(), -0.5 * g.size_mm.y(), 0.5 * g.size_mm.y());
      return (l - Eigen::Vector3d(0, 0, z)).norm() < g.size_mm.x();
    }
    default: return false;
  }
}

}  // namespace

// A patch whose normal points into its own body's collision primitives (at the patch's
// centre, the point 1 mm along the normal is inside one and the point 1 mm against it is
// not) was most likely written with its rows or columns the wrong way round: contacts would
// then put the hand inside the object. Only a warning: the collision geometry may be rough.
void warn_inward_normals(const std::vector<PatchSpec>& patches, const std::vector<GeometrySpec>& collision, ReadContext& ctx) {
  for (const auto& p : patches) {
    if (!p.patch.is_surface()) continue;
    const Eigen::Vector3d c = p.patch.evaluate(0.5, 0.5);
    const Eigen::Vector3d n = p.patch.normal(0.5, 0.5).normalized();
    bool ahead = false, behind = false;
    for (const auto& g : collision) {
      if (g.link != p.link) continue;
      ahead |= inside_primitive(g, c + n);
      behind |= inside_primitive(g, c - n);
    }
    if (ahead && !behind)
      ctx.sink.warn(p.where, "the normal of patch '" + p.name + "' points into " + (p.link.empty() ? "the object's" : "its link's") +
                                 " collision geometry (normals point out of the body: swap its rows, or its columns)");
  }
}

}  // namespace taskgrasp::grammar::detail
