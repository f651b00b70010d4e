#include "taskgrasp/grammar/loader.h"

#include "document_store.h"
#include "reader.h"
#include "taskgrasp/grammar/expression.h"

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

namespace taskgrasp::grammar {

const char* to_string(JointType t) {
  switch (t) {
    case JointType::kRevolute: return "revolute";
    case JointType::kUniversal: return "universal";
    case JointType::kPrismatic: return "prismatic";
    case JointType::kFixed: return "fixed";
  }
  return "?";
}

const StageSpec* TaskSpec::stage(const std::string& stage_name) const {
  for (const auto& s : stages)
    if (s.name == stage_name) return &s;
  return nullptr;
}

Eigen::Matrix3d rotation_from_rpy(double roll_rad, double pitch_rad, double yaw_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::string kind_of(const Spec& spec) {
  static const char* names[] = {"hand", "object", "arm", "scene", "task"};
  return names[spec.index()];
}

namespace detail {
namespace {

std::string hint(const std::string& word, const std::vector<std::string>& names) {
  const std::string h = closest_match(word, names);
  return h.empty() ? "" : " (did you mean '" + h + "'?)";
}

// "an object", "an arm", "a hand": the document kinds with their article.
std::string a_or_an(const std::string& kind) { return (kind == "object" || kind == "arm" ? "an " : "a ") + kind; }

// "'a', 'b' and 'c'"; past eight names, the first eight and how many more.
std::string quoted_list(const std::vector<std::string>& names) {
  constexpr std::size_t kShown = 8;
  std::string out;
  const std::size_t shown = std::min(names.size(), kShown);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i > 0) out += i + 1 == shown && names.size() <= kShown ? " and " : ", ";
    out += "'" + names[i] + "'";
  }
  if (names.size() > kShown) out += " and " + std::to_string(names.size() - kShown) + " more";
  return out;
}

// A load that goes on after errors (LoadOptions::max_errors > 1) reads item by item: an error
// inside `read` is recorded and what `read` would have produced is left out. True when `read`
// recorded no error; the checks across items run only then, so a left-out item does not make
// errors of its own. A load that stops at the first error just runs `read`.
template <typename F>
bool recover(ReadContext& ctx, F&& read) {
  if (!ctx.store.collecting()) {
    read();
    return true;
  }
  const std::size_t before = ctx.store.error_count();
  try {
    read();
  } catch (const SpecError& e) {
    ctx.store.collect(e);
  } catch (const ItemAbandoned&) {
    return false;  // for a mistake recorded before `read` began (a misspelt key of its map)
  }
  return ctx.store.error_count() == before;
}

// Each item of a list, under recover(); true when none had an error. Items made from the same
// text (a `for:` item's expansions, a YAML alias) share their place: an error of a later one
// at a place where an earlier one already had an error is that mistake again, and is not
// reported again, even when its message names the item ('pad2' after 'pad1').
template <typename F>
bool each_item(ReadContext& ctx, const Value& list, F&& read) {
  bool ok = true;
  std::vector<std::pair<SourceLocation, std::size_t>> first_errors;  // (item's place, first error of its first copy)
  for (const auto& item : list.items) {
    const std::size_t before = ctx.store.error_count();
    ok &= recover(ctx, [&] { read(item); });
    const auto earlier = std::find_if(first_errors.begin(), first_errors.end(), [&](const auto& f) { return f.first == item.where; });
    if (earlier == first_errors.end()) {
      first_errors.push_back({item.where, before});
      continue;
    }
    for (std::size_t i = ctx.store.error_count(); i-- > before;)
      if (ctx.store.has_error_at(ctx.store.collected()[i], earlier->second, before)) ctx.store.drop_collected(i);
  }
  return ok;
}

// A section of a document (its links, its patches, ...) under recover(), so that a mistake in
// finding it (a misspelt key it needs) leaves out that section only; `read` returns whether
// its items were all read. True when the whole section was.
template <typename F>
bool section(ReadContext& ctx, F&& read) {
  bool items_ok = true;
  const bool ok = recover(ctx, [&] { items_ok = read(); });
  return ok && items_ok;
}

Eigen::Vector3d read_unit_vector(const Value& v, ReadContext& ctx, const std::string& what) {
  Eigen::Vector3d a = read_vector(v, what);
  const double n = a.stableNorm();  // no overflow for [1e300, 1e300, 0]
  if (!(n > 1e-12)) throw SpecError(v.where, what + " has zero length");
  if (std::abs(n - 1.0) > 1e-9) {
    ctx.sink.warn(v.where, what + " is not a unit vector (length " + format_number(n) + "); normalised");
    a = a.stableNormalized();
  }
  return a;
}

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

Range read_range(const Value& v, ReadContext& ctx, const std::string& what, bool angle) {
  if (!v.is_sequence() || v.items.size() != 2) throw SpecError(v.where, what + " must be [lower, upper]");
  Range r;
  r.lo = angle ? read_angle(v.items[0], ctx, what) : read_length(v.items[0], ctx, what);
  r.hi = angle ? read_angle(v.items[1], ctx, what) : read_length(v.items[1], ctx, what);
  if (r.lo > r.hi) throw SpecError(v.where, "empty joint range: lower limit " + v.items[0].text + " > upper limit " + v.items[1].text);
  if (r.lo == r.hi) throw SpecError(v.where, "empty joint range: lower and upper limits are both " + v.items[0].text);
  if (angle && r.hi - r.lo > 2 * std::numbers::pi + 1e-12)
    throw SpecError(v.where, what + " spans more than a full turn");
  return r;
}

Range read_unit_range(const Value& v, const std::string& what) {
  if (!v.is_sequence() || v.items.size() != 2) throw SpecError(v.where, what + " must be [first, last]");
  Range r{read_number(v.items[0], what), read_number(v.items[1], what)};
  if (r.lo < 0.0 || r.hi > 1.0 || !(r.lo < r.hi))
    throw SpecError(v.where, what + " must satisfy 0 <= first < last <= 1");
  return r;
}

PatchSpec read_patch(const Value& v, ReadContext& ctx, bool on_hand) {
  MapReader r(v, "a patch", keys_of("patch"), ctx);
  PatchSpec p;
  p.where = v.where;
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
    for (const auto& pt : row.items) pts.push_back(read_point(pt, ctx, "a control point"));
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

template <typename T>
void check_unique(const std::vector<T>& items, const std::string& what) {
  std::map<std::string, SourceLocation> seen;
  for (const auto& it : items) {
    auto [pos, fresh] = seen.emplace(it.name, it.where);
    if (!fresh) throw SpecError(it.where, "duplicate " + what + " '" + it.name + "' (first defined at " + pos->second.str() + ")");
  }
}

JointSpec read_joint(const Value& v, ReadContext& ctx) {
  MapReader r(v, "a joint", keys_of("joint"), ctx);
  JointSpec j;
  j.where = v.where;
  j.name = read_identifier(r.require("name"), "joint name");
  const Value& type = r.require("type");
  const std::string t = read_string(type, "joint type");
  if (t == "revolute") j.type = JointType::kRevolute;
  else if (t == "universal") j.type = JointType::kUniversal;
  else if (t == "prismatic") j.type = JointType::kPrismatic;
  else if (t == "fixed") j.type = JointType::kFixed;
  else throw SpecError(type.where, "unknown joint type '" + t + "'" + hint(t, {"revolute", "universal", "prismatic", "fixed"}));
  j.parent = read_string(r.require("parent"), "joint parent");
  j.child = read_string(r.require("child"), "joint child");
  if (j.parent == j.child)
    throw SpecError(r.require("child").where, "joint '" + j.name + "' connects link '" + j.parent + "' to itself");
  if (const Value* p = r.get("point")) j.point_mm = read_point(*p, ctx, "joint point");
  if (const Value* ref = r.get("reference")) {
    MapReader rr(*ref, "a joint reference", keys_of("reference"), ctx);
    Eigen::Vector3d x = read_unit_vector(rr.require("x"), ctx, "reference x");
    Eigen::Vector3d y = read_unit_vector(rr.require("y"), ctx, "reference y");
    if (std::abs(x.dot(y)) > 1e-6) throw SpecError(ref->where, "reference axes x and y are not orthogonal");
    y = (y - x.dot(y) * x).normalized();
    j.reference.col(0) = x;
    j.reference.col(1) = y;
    j.reference.col(2) = x.cross(y);
  }
  const bool moving = j.type != JointType::kFixed;
  const Value* axis = r.get("axis");
  if (moving && !axis) throw SpecError(v.where, "joint '" + j.name + "' is missing required key 'axis'");
  if (axis) j.axis_parent = read_unit_vector(*axis, ctx, "joint axis");
  const Value* child_axis = r.get("child_axis");
  if (child_axis) {
    j.axis_child = read_unit_vector(*child_axis, ctx, "joint child_axis");
  } else {
    if (j.type == JointType::kUniversal) throw SpecError(v.where, "universal joint '" + j.name + "' needs 'child_axis' (v)");
    j.axis_child = j.reference.transpose() * j.axis_parent;
  }
  const Eigen::Vector3d v_in_parent = j.reference * j.axis_child;
  if (j.type == JointType::kRevolute || j.type == JointType::kPrismatic) {
    if ((v_in_parent - j.axis_parent).norm() > 1e-6)
      throw SpecError(child_axis ? child_axis->where : v.where,
                      "joint '" + j.name + "': child_axis does not match axis at the reference (reference * child_axis != axis)");
  } else if (j.type == JointType::kUniversal) {
    if (std::abs(v_in_parent.dot(j.axis_parent)) > 1e-6)
      throw SpecError(child_axis->where, "universal joint '" + j.name + "': axis and child_axis must be orthogonal at the reference");
  }
  const Value* limits = r.get("limits");
  const Value* angles = r.get("angles");
  const bool angular = j.type == JointType::kRevolute || j.type == JointType::kUniversal;
  if (j.type == JointType::kUniversal) {
    if (limits) throw SpecError(limits->where, "a universal joint gives its limits per angle, under 'angles'");
    if (!angles) throw SpecError(v.where, "universal joint '" + j.name + "' needs 'angles' (two: about axis, then child_axis)");
    require_sequence(*angles, "angles");
    if (angles->items.size() != 2) throw SpecError(angles->where, "a universal joint has exactly two angles");
    for (const auto& a : angles->items) {
      MapReader ar(a, "a joint angle", keys_of("angle"), ctx);
      JointAngleSpec s;
      s.where = a.where;
      s.name = j.name + "." + read_identifier(ar.require("name"), "angle name");
      s.limits = read_range(ar.require("limits"), ctx, "angle limits", true);
      j.angles.push_back(s);
    }
    if (j.angles[0].name == j.angles[1].name) {
      const Value& second = *angles->items[1].find("name");  // read above, so present
      throw SpecError(second.where, "duplicate angle name '" + second.text + "' in universal joint '" + j.name + "'");
    }
  } else if (moving) {
    if (angles) throw SpecError(angles->where, "only universal joints have 'angles'; use 'limits'");
    if (!limits) throw SpecError(v.where, "joint '" + j.name + "' is missing required key 'limits'");
    JointAngleSpec s;
    s.where = limits->where;
    s.name = j.name;
    s.limits = read_range(*limits, ctx, "joint limits", angular);
    j.angles.push_back(s);
  } else if (limits || angles) {
    throw SpecError((limits ? limits : angles)->where, "a fixed joint has no limits");
  }
  return j;
}

void validate_hand(HandSpec& h, ReadContext& ctx) {
  (void)ctx;
  std::vector<std::string> link_names;
  for (const auto& l : h.links) link_names.push_back(l.name);
  auto has_link = [&](const std::string& n) { return std::find(link_names.begin(), link_names.end(), n) != link_names.end(); };
  if (h.root.empty()) h.root = h.links.empty() ? "" : h.links.front().name;
  if (!has_link(h.root)) throw SpecError(h.where, "root link '" + h.root + "' is not among the links" + hint(h.root, link_names));
  std::map<std::string, const JointSpec*> parent_of;
  std::map<std::string, SourceLocation> angle_seen;
  for (const auto& j : h.joints) {
    if (!has_link(j.parent)) throw SpecError(j.where, "joint '" + j.name + "': unknown parent link '" + j.parent + "'" + hint(j.parent, link_names));
    if (!has_link(j.child)) throw SpecError(j.where, "joint '" + j.name + "': unknown child link '" + j.child + "'" + hint(j.child, link_names));
    if (j.child == h.root) throw SpecError(j.where, "joint '" + j.name + "' moves the root link '" + h.root + "'");
    if (auto it = parent_of.find(j.child); it != parent_of.end())
      throw SpecError(j.where, "link '" + j.child + "' is already the child of joint '" + it->second->name + "' (" + it->second->where.str() + ")");
    parent_of[j.child] = &j;
    for (const auto& a : j.angles) {
      auto [pos, fresh] = angle_seen.emplace(a.name, a.where);
      if (!fresh) throw SpecError(a.where, "duplicate joint angle '" + a.name + "' (first at " + pos->second.str() + ")");
    }
  }
  std::set<std::string> connected{h.root};  // links known to reach the root: each walk stops there
  for (const auto& l : h.links) {
    // Walk to the root; a cycle or a dangling link never gets there.
    std::string at = l.name;
    std::set<std::string> visited;
    while (!connected.count(at)) {
      if (!visited.insert(at).second) throw SpecError(l.where, "link '" + l.name + "' is in a kinematic cycle");
      auto it = parent_of.find(at);
      if (it == parent_of.end()) throw SpecError(l.where, "link '" + l.name + "' is not connected to the root '" + h.root + "'");
      at = it->second->parent;
    }
    connected.insert(visited.begin(), visited.end());
  }
  std::vector<std::string> angle_names;
  for (const auto& [n, w] : angle_seen) angle_names.push_back(n);
  std::set<std::string> followers;
  for (const auto& c : h.couplings) {
    for (const auto* n : {&c.leader, &c.follower})
      if (!angle_seen.count(*n)) throw SpecError(c.where, "coupling names unknown joint angle '" + *n + "'" + hint(*n, angle_names));
    if (c.leader == c.follower) throw SpecError(c.where, "a joint angle cannot be coupled to itself");
    if (!followers.insert(c.follower).second) throw SpecError(c.where, "joint angle '" + c.follower + "' already follows another coupling");
    if (c.ratio == 0.0) throw SpecError(c.where, "coupling ratio must not be zero");
  }
  // Patches and collision geometry name their links: checked item by item, at the name.
}

// Checks item[key] (a name already read) against `names`, reporting at the name itself.
void check_name_at(const Value& item, const char* key, const std::vector<std::string>& names, const std::string& what,
                   const std::string& after = "") {
  const Value* x = item.is_map() ? item.find(key) : nullptr;
  if (!x || !x->is_scalar()) return;
  if (std::find(names.begin(), names.end(), x->text) == names.end())
    throw SpecError(x->where, what + " '" + x->text + "'" + after + hint(x->text, names));
}

void read_common(const MapReader& r, std::string& name, std::string* description) {
  name = read_string(r.require("name"), "name");
  if (description)
    if (const Value* d = r.get("description")) {  // free text: line breaks allowed
      if (!d->is_scalar()) throw SpecError(d->where, "description must be text, not " + std::string(d->kind_name()));
      *description = d->text;
    }
}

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

// A posture CSV's path as written, resolved from the file it is written in; it must exist.
std::string read_posture_file(const Value& v, const std::string& what) {
  const std::string text = read_string(v, what);
  std::filesystem::path f(text);
  if (f.is_relative()) f = std::filesystem::path(v.where.file).parent_path() / f;
  f = f.lexically_normal();
  std::error_code ec;
  if (std::filesystem::is_directory(f, ec))
    throw SpecError(v.where, what + " '" + text + "' is a directory" + (f.string() == text ? "" : " (" + f.string() + ")") + ", not a file");
  if (!std::filesystem::is_regular_file(f, ec))
    throw SpecError(v.where, "no posture file '" + text + "'" +
                                 (std::filesystem::path(text).is_relative() ? " beside this file (a relative path is relative to it)" : ""));
  return f.string();
}

HandSpec read_hand(const Value& v, ReadContext& ctx) {
  MapReader r(v, "a hand", keys_of("hand"), ctx);
  HandSpec h;
  h.where = v.where;
  h.source_file = v.where.file;
  bool ok = recover(ctx, [&] { read_common(r, h.name, nullptr); });
  bool links_ok = true, angles_ok = true, patches_ok = true;
  if (const Value* u = r.get("urdf")) {
    for (const char* k : {"links", "joints", "couplings"})
      if (const Value* x = r.get(k)) throw SpecError(x->where, std::string("a URDF hand takes its ") + k + " from the URDF file");
    if (!ctx.store.options().urdf_importer) throw SpecError(u->where, "URDF hands need the URDF importer (not linked into this program)");
    UrdfRequest req;
    req.path = ctx.store.resolve(read_string(*u, "urdf path"), u->where.file, u->where);
    req.where = u->where;
    if (const Value* root = r.get("root")) {
      req.root = read_string(*root, "root");
      req.root_where = root->where;
    }
    if (const Value* uni = r.get("universal"))
      for (const auto& x : require_sequence(*uni, "universal").items) {
        req.universal.push_back(read_string(x, "universal joint name"));
        req.universal_where.push_back(x.where);
      }
    HandSpec imported = ctx.store.options().urdf_importer(req);
    h.root = imported.root;
    h.links = std::move(imported.links);
    h.joints = std::move(imported.joints);
    h.couplings = std::move(imported.couplings);
    h.collision = std::move(imported.collision);
  } else {
    if (const Value* uni = r.get("universal")) throw SpecError(uni->where, "'universal' fuses URDF joints; it needs 'urdf'");
    ok &= recover(ctx, [&] {
      if (const Value* root = r.get("root")) h.root = read_string(*root, "root");
    });
    links_ok = section(ctx, [&] {
      return each_item(ctx, require_sequence(r.require("links"), "links"), [&](const Value& l) {
        LinkSpec link;
        link.where = l.where;
        if (l.is_map()) {
          MapReader lr(l, "a link", keys_of("link"), ctx);
          link.name = read_identifier(lr.require("name"), "link name");
        } else {
          link.name = read_identifier(l, "link name");
        }
        h.links.push_back(link);
      });
    });
    if (h.links.empty() && links_ok) throw SpecError(r.require("links").where, "a hand needs at least one link (its root, the palm)");
    std::vector<std::string> link_names;
    for (const auto& l : h.links) link_names.push_back(l.name);
    if (links_ok) ok &= recover(ctx, [&] { check_name_at(r.value(), "root", link_names, "root link", " is not among the links"); });
    std::vector<std::string> angle_names;
    angles_ok = section(ctx, [&] {
      const Value* js = r.get("joints");
      return !js || each_item(ctx, require_sequence(*js, "joints"), [&](const Value& j) {
        // Its links are looked up even when the joint itself is left out: another mistake.
        const Value* name = j.is_map() ? j.find("name") : nullptr;
        const std::string joint_name = name && name->is_scalar() ? name->text : "";
        const bool read = recover(ctx, [&] {
          JointSpec joint = read_joint(j, ctx);
          for (const auto& a : joint.angles) angle_names.push_back(a.name);
          h.joints.push_back(std::move(joint));
        });
        const bool linked = !links_ok || recover(ctx, [&] {
          check_name_at(j, "parent", link_names, "joint '" + joint_name + "': unknown parent link");
          check_name_at(j, "child", link_names, "joint '" + joint_name + "': unknown child link");
        });
        if (!read || !linked) throw ItemAbandoned{};  // reported
      });
    });
    ok &= angles_ok;
    ok &= section(ctx, [&] {
      const Value* cs = r.get("couplings");
      return !cs || each_item(ctx, require_sequence(*cs, "couplings"), [&](const Value& c) {
        MapReader cr(c, "a coupling", keys_of("coupling"), ctx);
        if (angles_ok) {
          check_name_at(c, "leader", angle_names, "coupling names unknown joint angle");
          check_name_at(c, "follower", angle_names, "coupling names unknown joint angle");
        }
        CouplingSpec s;
        s.where = c.where;
        s.leader = read_string(cr.require("leader"), "coupling leader");
        s.follower = read_string(cr.require("follower"), "coupling follower");
        if (const Value* x = cr.get("ratio")) {
          s.ratio = read_number(*x, "coupling ratio");
          if (s.ratio == 0.0) throw SpecError(x->where, "coupling ratio must not be zero");
        }
        if (const Value* x = cr.get("offset")) s.offset = read_angle(*x, ctx, "coupling offset");
        h.couplings.push_back(s);
      });
    });
  }
  ok &= links_ok;
  std::vector<std::string> link_names;
  for (const auto& l : h.links) link_names.push_back(l.name);
  patches_ok = section(ctx, [&] {
    const Value* ps = r.get("patches");
    return !ps || each_item(ctx, require_sequence(*ps, "patches"), [&](const Value& p) {
      h.patches.push_back(read_patch(p, ctx, true));
      if (links_ok) check_name_at(p, "link", link_names, "patch '" + h.patches.back().name + "' is on unknown link");
    });
  });
  section(ctx, [&] {
    const Value* cs = r.get("collision");
    return !cs || each_item(ctx, require_sequence(*cs, "collision"), [&](const Value& g) {
      h.collision.push_back(read_geometry(g, ctx, true));
      if (links_ok) check_name_at(g, "link", link_names, "collision geometry on unknown link");
    });
  });
  recover(ctx, [&] {
    if (const Value* pv = r.get("postures")) {
      h.postures_file = read_posture_file(*pv, "postures");
      h.postures_where = pv->where;
    }
  });
  // Across items: duplicates among what was read, always; the kinematic tree (links, joints,
  // couplings) only when none of those was left out.
  ok &= recover(ctx, [&] { check_unique(h.links, "link"); });
  ok &= recover(ctx, [&] { check_unique(h.joints, "joint"); });
  recover(ctx, [&] { check_unique(h.patches, "patch"); });
  if (ok) recover(ctx, [&] { validate_hand(h, ctx); });
  ctx.patches_complete = patches_ok;
  ctx.angles_complete = angles_ok;
  warn_inward_normals(h.patches, h.collision, ctx);
  return h;
}

ObjectSpec read_object(const Value& v, ReadContext& ctx) {
  MapReader r(v, "an object", keys_of("object"), ctx);
  ObjectSpec o;
  o.where = v.where;
  o.source_file = v.where.file;
  recover(ctx, [&] { read_common(r, o.name, nullptr); });
  const bool patches_ok = section(ctx, [&] {
    return each_item(ctx, require_sequence(r.require("patches"), "patches"), [&](const Value& p) { o.patches.push_back(read_patch(p, ctx, false)); });
  });
  section(ctx, [&] {
    const Value* cs = r.get("collision");
    return !cs || each_item(ctx, require_sequence(*cs, "collision"), [&](const Value& g) { o.collision.push_back(read_geometry(g, ctx, false)); });
  });
  check_unique(o.patches, "patch");
  warn_inward_normals(o.patches, o.collision, ctx);
  ctx.patches_complete = patches_ok;
  return o;
}

ArmSpec read_arm(const Value& v, ReadContext& ctx) {
  MapReader r(v, "an arm", keys_of("arm"), ctx);
  ArmSpec a;
  a.where = v.where;
  a.source_file = v.where.file;
  read_common(r, a.name, nullptr);
  recover(ctx, [&] {
    if (const Value* m = r.get("hand_mount")) a.hand_mount = read_pose(*m, ctx, "hand_mount");
  });
  const Value& base = r.require("base_link");
  const Value& flange = r.require("flange_link");
  a.base_link = read_string(base, "base_link");
  a.flange_link = read_string(flange, "flange_link");
  a.base_link_where = base.where;
  a.flange_link_where = flange.where;
  const Value& u = r.require("urdf");
  a.urdf_path = ctx.store.resolve(read_string(u, "urdf path"), u.where.file, u.where).string();
  // Both links must be in the URDF, with the flange below the base: checked here, where
  // `validate` sees it, with the importer that reads hands (the plan stage reads it again).
  if (const auto& import = ctx.store.options().urdf_importer) {
    UrdfRequest req;
    req.path = a.urdf_path;
    req.where = u.where;
    req.root = a.base_link;
    req.root_where = base.where;
    req.root_key = "base_link";
    const HandSpec chain = import(req);
    std::vector<std::string> below;
    for (const auto& l : chain.links) below.push_back(l.name);
    if (std::find(below.begin(), below.end(), a.flange_link) == below.end())
      throw SpecError(flange.where, "flange_link '" + a.flange_link + "' is not a link below base_link '" + a.base_link + "' in '" +
                                        u.text + "'" + hint(a.flange_link, below));
  }
  return a;
}

SceneSpec read_scene(const Value& v, ReadContext& ctx) {
  MapReader r(v, "a scene", keys_of("scene"), ctx);
  SceneSpec s;
  s.where = v.where;
  s.source_file = v.where.file;
  recover(ctx, [&] { read_common(r, s.name, nullptr); });
  section(ctx, [&] {
    const Value* obs = r.get("obstacles");
    return !obs || each_item(ctx, require_sequence(*obs, "obstacles"), [&](const Value& g) { s.obstacles.push_back(read_geometry(g, ctx, false)); });
  });
  recover(ctx, [&] {
    if (const Value* p = r.get("arm_base")) s.arm_base = read_pose(*p, ctx, "arm_base");
  });
  // Required: left out, the object would sit silently at the world origin, inside the arm's base.
  s.object_pose = read_pose(r.require("object_pose"), ctx, "object_pose");
  return s;
}

std::string expect_kind(const Value& doc, const std::string& wanted);

// A `hand:`/`object:`/... value: a path, {use, with, override}, or an inline document.
template <typename Reader>
auto read_reference(const Value& v, ReadContext& ctx, const std::string& kind, Reader reader) {
  const Value* path = nullptr;
  const Value* with = nullptr;
  const Value* over = nullptr;
  if (v.is_scalar()) {
    path = &v;
  } else if (v.is_map() && v.find("use")) {
    MapReader r(v, "a reference to a " + kind, keys_of("reference_to"), ctx);
    path = &r.require("use");
    with = r.get("with");
    over = r.get("override");
    if (!path->is_scalar()) throw SpecError(path->where, "'use' must name a file");
  } else if (v.is_map()) {
    Value doc = v;
    if (!doc.find("kind")) doc.entries.insert(doc.entries.begin(), {"kind", v.where, Value::scalar(kind, v.where)});
    expect_kind(doc, kind);
    doc.erase("kind");
    doc.entries.insert(doc.entries.begin(), {"kind", v.where, Value::scalar(kind, v.where)});
    // The inline document's own `units:` apply to its values (they carry the outer file's name);
    // what it does not declare falls back to the outer file's units.
    const std::string file = v.where.file;
    const Units saved = ctx.store.units(file);
    Units inner = read_units(doc);
    if (inner.to_mm == 0.0) inner.to_mm = saved.to_mm;
    if (inner.to_rad == 0.0) inner.to_rad = saved.to_rad;
    ctx.store.set_units(file, inner);
    try {
      auto out = reader(doc, ctx);
      ctx.store.set_units(file, saved);
      return out;
    } catch (...) {
      ctx.store.set_units(file, saved);
      throw;
    }
  } else {
    throw SpecError(v.where, kind + " must be a file name or {use: file, with: ..., override: ...}");
  }
  const auto file = ctx.store.resolve(path->text, path->where.file, path->where);
  Value doc = ctx.store.load(file, with, path->where);
  // A document of another kind: the mistake is the reference, so report it here.
  if (const Value* k = doc.find("kind"); k && k->is_scalar() && k->text != kind) {
    static const std::vector<std::string> kinds = {"hand", "object", "arm", "scene", "task"};
    if (std::find(kinds.begin(), kinds.end(), k->text) != kinds.end())
      throw SpecError(path->where, "expected " + a_or_an(kind) + " document, but '" + path->text + "' is " + a_or_an(k->text));
  }
  std::vector<AppendedNearMiss> near_misses;
  if (over) {
    if (!over->is_map()) throw SpecError(over->where, "'override' must be a map");
    deep_merge(doc, *over, &near_misses);
  }
  using Result = decltype(reader(doc, ctx));
  Result out;
  // An override item whose name matches nothing is added as a new item; when the result is
  // then wrong, the likely cause is a misspelt name: say so where the user wrote it. An error
  // on the added item's line is its own when its name is close to one there; an error at the
  // list it was added to (a count of items) is its own whatever its name.
  const auto cause = [&](const SpecError& e) -> const AppendedNearMiss* {
    for (const AppendedNearMiss& m : near_misses)
      if ((!m.hint.empty() && e.where().file == m.where.file && e.where().line == m.where.line) || e.where() == m.list) return &m;
    return nullptr;
  };
  const auto near_miss = [&](const AppendedNearMiss& m, const SpecError& e) {
    std::string guess;
    if (!m.hint.empty()) guess = "did you mean '" + m.hint + "'?";
    else guess = "the names there are " + quoted_list(m.names);
    return SpecError(m.where, "override names '" + m.name + "', which matches nothing here, so it was added as a new item (" + guess +
                                  "); then, at " + e.where().str() + ": " + e.message());
  };
  const std::size_t first_error = ctx.store.error_count();
  try {
    ctx.store.within(path->where, file.string(), [&] {
      expect_kind(doc, kind);
      out = reader(doc, ctx);
    });
  } catch (const SpecError& e) {
    if (ctx.store.collecting()) throw;
    if (const AppendedNearMiss* m = cause(e)) throw near_miss(*m, e);
    // Stopping at the first error, a close name elsewhere is still the likeliest cause.
    for (const AppendedNearMiss& m : near_misses)
      if (!m.hint.empty()) throw near_miss(m, e);
    throw;
  }
  // Going on after errors, each error is matched to its added item by place.
  for (std::size_t i = first_error; i < ctx.store.error_count(); ++i)
    if (const AppendedNearMiss* m = cause(ctx.store.collected()[i])) ctx.store.replace_collected(i, near_miss(*m, ctx.store.collected()[i]));
  return out;
}

std::string expect_kind(const Value& doc, const std::string& wanted) {
  const Value* k = doc.find("kind");
  if (!k) throw SpecError(doc.where, "document is missing required key 'kind'");
  const std::string kind = read_string(*k, "kind");
  static const std::vector<std::string> kinds = {"hand", "object", "arm", "scene", "task"};
  if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end())
    throw SpecError(k->where, "unknown kind '" + kind + "'" + hint(kind, kinds));
  if (!wanted.empty() && kind != wanted) throw SpecError(k->where, "expected " + a_or_an(wanted) + " document, found kind '" + kind + "'");
  return kind;
}

std::string canonical_text(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kNull: return "null";
    case Value::Kind::kScalar: {
      if (auto x = parse_number(v.text)) return format_number(*x);
      return v.text;
    }
    case Value::Kind::kSequence: {
      std::string s = "[";
      for (std::size_t i = 0; i < v.items.size(); ++i) s += (i ? ", " : "") + canonical_text(v.items[i]);
      return s + "]";
    }
    case Value::Kind::kMap: {
      std::string s = "{";
      for (std::size_t i = 0; i < v.entries.size(); ++i)
        s += (i ? ", " : "") + v.entries[i].key + ": " + canonical_text(v.entries[i].value);
      return s + "}";
    }
  }
  return "";
}

void check_stage_value(const std::string& stage, const std::string& key, const Value& v, ReadContext& ctx) {
  auto positive = [&](double x) {
    if (!(x > 0)) throw SpecError(v.where, stage + "." + key + " must be positive");
  };
  if (key == "sigma" || key == "rho_a" || key == "atlas_radius" || key == "epsilon") positive(read_number(v, key));
  else if (key == "max_time") positive(read_number(v, key));
  else if (key == "threads" || key == "instances") {
    // Each a thread: past the machine's cores they only cost (5000 threads took 13 s, not 0.6).
    const long n = read_int(v, key);
    if (n < 1 || n > kMaxThreads) throw SpecError(v.where, stage + "." + key + " must be from 1 to " + std::to_string(kMaxThreads));
  } else if (key == "max_boxes" || key == "neighbours" || key == "samples" || key == "n_a" ||
           key == "n_h" || key == "synergies" || key == "max_charts" || key == "pmds" || key == "root_attempts")
    positive(read_int(v, key));
  else if (key == "seed") {
    read_seed(v, key);
  } else if (key == "order") {
    const std::string o = read_string(v, key);
    if (o != "depth_first" && o != "breadth_first")
      throw SpecError(v.where, "unknown search order '" + o + "'" + hint(o, {"depth_first", "breadth_first"}));
  } else if (key == "strategy") {
    const std::string s = read_string(v, key);
    if (s != "linear" && s != "sphere") throw SpecError(v.where, "unknown sampling strategy '" + s + "'" + hint(s, {"linear", "sphere"}));
  } else if (key == "eliminate_positions" || key == "lp") {
    read_bool(v, key);
  }
  (void)ctx;
}

// An angle for a message, in degrees: "560 deg".
std::string degrees(double rad) { return format_degrees(rad) + " deg"; }

// The hand angles of a plan block's start or goal (thesis ch.7): independent angles by name,
// each within its limits; a coupling's follower is recomputed, so naming one only warns.
std::map<std::string, double> read_plan_hand(const Value& v, const HandSpec& hand, ReadContext& ctx, const std::string& what) {
  if (!v.is_map()) throw SpecError(v.where, what + " must be a map of angle names to angles, not " + v.kind_name());
  std::map<std::string, Range> limits;
  std::vector<std::string> names;
  for (const auto& j : hand.joints)
    for (const auto& a : j.angles) {
      limits[a.name] = a.limits;
      names.push_back(a.name);
    }
  std::map<std::string, std::string> leader_of;
  for (const auto& c : hand.couplings) leader_of[c.follower] = c.leader;
  std::map<std::string, double> out;
  for (const auto& e : v.entries) {
    recover(ctx, [&] {
      const auto it = limits.find(e.key);
      if (it == limits.end()) throw SpecError(e.key_where, "hand '" + hand.name + "' has no angle '" + e.key + "'" + hint(e.key, names));
      if (const auto f = leader_of.find(e.key); f != leader_of.end()) {
        ctx.sink.warn(e.key_where, e.key + " follows " + f->second + " (a coupling of hand '" + hand.name + "'); the value written here is ignored");
        return;
      }
      const double x = read_angle(e.value, ctx, what + "." + e.key);
      const Range r = it->second;
      if (x < r.lo - 1e-9 || x > r.hi + 1e-9)
        throw SpecError(e.value.where, what + "." + e.key + " is " + degrees(x) + ", outside its limits [" + degrees(r.lo) + ", " + degrees(r.hi) + "]");
      out[e.key] = x;
    });
  }
  return out;
}

// `hand_known`: the hand was read with all its angles, so that the names may be looked up.
PlanConfigurationSpec read_plan_configuration(const Value& v, const MapReader& r, const HandSpec& hand, bool hand_known,
                                              ReadContext& ctx, const std::string& what) {
  PlanConfigurationSpec c;
  c.where = v.where;
  recover(ctx, [&] {
    if (const Value* a = r.get("arm")) {
      c.arm_where = a->where;
      if (!a->is_sequence() || a->items.size() != 6)
        throw SpecError(a->where, what + ".arm must list the arm's 6 joint angles, not " +
                                      (a->is_sequence() ? std::to_string(a->items.size()) : std::string(a->kind_name())));
      for (const auto& q : a->items) c.arm_rad.push_back(read_angle(q, ctx, what + ".arm"));
    }
  });
  recover(ctx, [&] {
    if (const Value* h = r.get("hand"); h && hand_known) c.hand_rad = read_plan_hand(*h, hand, ctx, what + ".hand");
  });
  return c;
}

// A stage block's value for `key`; null when absent or written as null.
const Value* given(const Value& block, const char* key) {
  const Value* x = block.find(key);
  return x && !x->is_null() ? x : nullptr;
}

// The solve block's values, checked by check_stage_value already.
SolveBlockSpec read_solve_block(const Value& block) {
  SolveBlockSpec b;
  const auto get = [&](const char* key) { return given(block, key); };
  if (const Value* x = get("sigma")) b.sigma = read_number(*x, "sigma");
  if (const Value* x = get("order")) b.depth_first = read_string(*x, "order") != "breadth_first";
  if (const Value* x = get("max_time")) b.max_time_s = read_number(*x, "max_time");
  if (const Value* x = get("max_boxes")) b.max_boxes = read_int(*x, "max_boxes");
  if (const Value* x = get("threads")) b.threads = read_int(*x, "threads");
  if (const Value* x = get("root_attempts")) b.root_attempts = read_int(*x, "root_attempts");
  if (const Value* x = get("lp")) b.lp = read_bool(*x, "lp");
  if (const Value* x = get("eliminate_positions")) b.eliminate_positions = read_bool(*x, "eliminate_positions");
  return b;
}

void read_plan_scalars(const Value& block, PlanBlockSpec& b);
void read_plan_ends(const Value& block, const HandSpec& hand, bool hand_known, ReadContext& ctx, PlanBlockSpec& b);

// The plan block, typed, its `start`, `goal` and `postures` checked against the task's hand
// (its angle names only when `hand_known`: read with all its angles); its scalars only when
// check_stage_value passed them (`scalars_ok`), so that a bad value is reported once.
PlanBlockSpec read_plan_block(const Value& block, const HandSpec& hand, bool hand_known, ReadContext& ctx, bool scalars_ok) {
  PlanBlockSpec b;
  if (scalars_ok) read_plan_scalars(block, b);
  recover(ctx, [&] { read_plan_ends(block, hand, hand_known, ctx, b); });
  recover(ctx, [&] {
    if (const Value* pv = given(block, "postures")) {
      b.postures_file = read_posture_file(*pv, "plan.postures");
      b.postures_where = pv->where;
    } else {
      b.postures_file = hand.postures_file;
      b.postures_where = hand.postures_where;
    }
  });
  return b;
}

// The plan block's scalars, checked by check_stage_value already.
void read_plan_scalars(const Value& block, PlanBlockSpec& b) {
  if (const Value* x = given(block, "strategy"))
    b.strategy = read_string(*x, "strategy") == "sphere" ? PlanBlockSpec::Strategy::kSphere : PlanBlockSpec::Strategy::kLinear;
  const auto number = [&](const char* key, double& out) {
    if (const Value* x = given(block, key)) out = read_number(*x, key);
  };
  const auto whole = [&](const char* key, auto& out) {
    if (const Value* x = given(block, key)) out = static_cast<std::remove_reference_t<decltype(out)>>(read_int(*x, key));
  };
  if (const Value* x = given(block, "seed")) b.seed = read_seed(*x, "seed");
  number("max_time", b.max_time_s);
  whole("samples", b.samples);
  number("rho_a", b.rho_a);
  whole("neighbours", b.neighbours);
  whole("n_a", b.n_a);
  whole("n_h", b.n_h);
  whole("pmds", b.pmds);
  whole("instances", b.instances);
}

// The plan block's start and goal.
void read_plan_ends(const Value& block, const HandSpec& hand, bool hand_known, ReadContext& ctx, PlanBlockSpec& b) {
  if (const Value* sv = given(block, "start")) {
    MapReader r(*sv, "plan.start", keys_of("plan.start"), ctx);
    b.start = read_plan_configuration(*sv, r, hand, hand_known, ctx, "plan.start");
  }
  if (const Value* gv = given(block, "goal")) {
    MapReader r(*gv, "plan.goal", keys_of("plan.goal"), ctx);
    PlanGoalSpec g;
    g.where = gv->where;
    g.configuration = read_plan_configuration(*gv, r, hand, hand_known, ctx, "plan.goal");
    if (const Value* pv = r.get("palm")) {
      if (r.get("arm")) throw SpecError(pv->where, "plan.goal gives both `arm` and `palm`; give one");
      g.palm_in_object = read_pose(*pv, ctx, "plan.goal.palm");
      g.palm_where = pv->where;
    }
    if (r.get("hand") && !r.get("arm") && !r.get("palm"))
      throw SpecError(r.get("hand")->where, "plan.goal.hand needs `palm` (the palm's pose in the object frame) or `arm` (joint angles)");
    if (const Value* x = r.get("retreat")) g.retreat_mm = read_length(*x, ctx, "plan.goal.retreat");
    if (const Value* x = r.get("interest_point")) g.interest_point_world_mm = read_point(*x, ctx, "plan.goal.interest_point");
    b.goal = g;
  }
}

void read_contacts(const MapReader& r, bool hand_ok, bool object_ok, const std::vector<std::string>& hand_patches,
                   const std::vector<std::string>& object_patches, TaskSpec& t, ReadContext& ctx);
void read_quality(const MapReader& r, TaskSpec& t, ReadContext& ctx);
void warn_idle_stages(const Value& task, const Value& stages, const TaskSpec& t, ReadContext& ctx);

TaskSpec read_task(const Value& v, ReadContext& ctx) {
  MapReader r(v, "a task", keys_of("task"), ctx);
  TaskSpec t;
  t.where = v.where;
  t.source_file = v.where.file;
  recover(ctx, [&] { read_common(r, t.name, &t.description); });
  // What a hand or object left out would have held is not looked up: those read with other
  // errors are, where their patches (and the hand's angles) are complete.
  bool hand_read = false, object_read = false;
  recover(ctx, [&] {
    t.hand = read_reference(r.require("hand"), ctx, "hand", read_hand);
    hand_read = true;
  });
  const bool hand_ok = hand_read && ctx.patches_complete, hand_angles_ok = hand_read && ctx.angles_complete;
  recover(ctx, [&] {
    t.object = read_reference(r.require("object"), ctx, "object", read_object);
    object_read = true;
  });
  const bool object_ok = object_read && ctx.patches_complete;
  std::vector<std::string> hand_patches, object_patches;
  for (const auto& p : t.hand.patches) hand_patches.push_back(p.name);
  for (const auto& p : t.object.patches) object_patches.push_back(p.name);
  recover(ctx, [&] { read_contacts(r, hand_ok, object_ok, hand_patches, object_patches, t, ctx); });
  recover(ctx, [&] { read_quality(r, t, ctx); });
  if (const Value* st = r.get("stages")) {
    MapReader sr(*st, "the stages block", keys_of("stages"), ctx);
    for (const char* name : {"solve", "optimize", "comply", "plan"}) {
      const Value* sv = sr.value().find(name);
      if (!sv) continue;
      recover(ctx, [&] {
        StageSpec s;
        s.name = name;
        s.where = sv->where;
        bool values_ok = true;
        if (!sv->is_null()) {
          MapReader pr(*sv, std::string("the ") + name + " stage", keys_of(std::string("stage.") + name), ctx);
          for (const auto& e : sv->entries) {
            const bool value_ok = recover(ctx, [&] { check_stage_value(name, e.key, e.value, ctx); });
            values_ok &= value_ok;
            // A seed in full decimal: the stages read it back with stoul, and the canonical
            // text of 1000000000 is "1e+09".
            s.parameters[e.key] = e.key == "seed" && value_ok ? std::to_string(read_seed(e.value, "seed")) : canonical_text(e.value);
          }
        }
        // The typed blocks, of `solve: ~` and `plan: ~` too (the defaults); their scalars read
        // once their values passed, so that a bad value is reported once.
        if (s.name == "plan") s.plan = read_plan_block(*sv, t.hand, hand_angles_ok, ctx, values_ok);
        if (!values_ok) return;
        if (s.name == "solve") s.solve = read_solve_block(*sv);
        t.stages.push_back(s);
      });
    }
  }
  recover(ctx, [&] {
    if (const Value* a = r.get("arm")) t.arm = read_reference(*a, ctx, "arm", read_arm);
  });
  recover(ctx, [&] {
    if (const Value* s = r.get("scene")) t.scene = read_reference(*s, ctx, "scene", read_scene);
  });
  if (const Value* st = given(v, "stages"); st && st->is_map()) warn_idle_stages(v, *st, t, ctx);
  return t;
}

// Stage blocks that the pipeline will not run are legal but likely a surprise: each warns at
// its key. `taskgrasp run` plans only with an arm and a scene, and then skips solve when the
// plan block gives its goal (arm angles or a palm pose); optimize and comply are not stages yet.
void warn_idle_stages(const Value& task, const Value& stages, const TaskSpec& t, ReadContext& ctx) {
  const bool has_arm = given(task, "arm") != nullptr, has_scene = given(task, "scene") != nullptr;
  const StageSpec* plan = t.stage("plan");
  const bool plan_runs = stages.find("plan") && has_arm && has_scene;
  for (const auto& e : stages.entries) {
    const std::string stage = "stage '" + e.key + "'";
    if (e.key == "plan" && !plan_runs) {
      const std::string missing = !has_arm && !has_scene ? "no arm and no scene" : !has_arm ? "no arm" : "no scene";
      ctx.sink.warn(e.key_where, stage + " will not run: the task has " + missing);
    } else if (e.key == "optimize" || e.key == "comply") {
      ctx.sink.warn(e.key_where, stage + " is not implemented yet; its block is ignored");
    } else if (e.key == "solve" && plan_runs && plan && plan->plan && !plan->plan->goal_from_grasp()) {
      ctx.sink.warn(e.key_where, stage + " will not run: the plan block gives its goal (only `taskgrasp solve` reads this block)");
    }
  }
}

// The task's contacts: each names a patch of its hand and one of its object (checked only
// when that side was read without errors).
void read_contacts(const MapReader& r, bool hand_ok, bool object_ok, const std::vector<std::string>& hand_patches,
                   const std::vector<std::string>& object_patches, TaskSpec& t, ReadContext& ctx) {
  const Value& cs = require_sequence(r.require("contacts"), "contacts");
  if (cs.items.empty()) throw SpecError(cs.where, "a task needs at least one contact");
  std::map<std::string, SourceLocation> seen;
  each_item(ctx, cs, [&](const Value& c) {
    MapReader cr(c, "a contact", keys_of("contact"), ctx);
    ContactSpec s;
    s.where = c.where;
    const Value& hv = cr.require("hand");
    const Value& ov = cr.require("object");
    s.hand_patch = read_string(hv, "contact hand patch");
    s.object_patch = read_string(ov, "contact object patch");
    if (s.hand_patch == s.object_patch)
      throw SpecError(ov.where, "contact pairs patch '" + s.hand_patch + "' with itself ('object' must name a patch of object '" +
                                    t.object.name + "')");
    // The two patches and the region are separate mistakes, each reported; but sides written
    // the wrong way round are one mistake, reported at the hand's.
    bool swapped = false;
    bool ok = recover(ctx, [&] {
      if (hand_ok && std::find(hand_patches.begin(), hand_patches.end(), s.hand_patch) == hand_patches.end()) {
        const bool other_side = std::find(object_patches.begin(), object_patches.end(), s.hand_patch) != object_patches.end();
        swapped = other_side && std::find(hand_patches.begin(), hand_patches.end(), s.object_patch) != hand_patches.end();
        throw SpecError(hv.where, "hand '" + t.hand.name + "' has no patch '" + s.hand_patch + "'" +
                                      (other_side ? " (it is an object patch)" : hint(s.hand_patch, hand_patches)));
      }
    });
    ok &= swapped || recover(ctx, [&] {
      if (object_ok && std::find(object_patches.begin(), object_patches.end(), s.object_patch) == object_patches.end()) {
        const bool other_side = std::find(hand_patches.begin(), hand_patches.end(), s.object_patch) != hand_patches.end();
        throw SpecError(ov.where, "object '" + t.object.name + "' has no patch '" + s.object_patch + "'" +
                                      (other_side ? " (it is a hand patch)" : hint(s.object_patch, object_patches)));
      }
    });
    ok &= recover(ctx, [&] {
      if (const Value* reg = cr.get("region")) {
        MapReader rr(*reg, "a contact region", keys_of("region"), ctx);
        if (const Value* x = rr.get("s")) s.object_s = read_unit_range(*x, "region s");
        if (const Value* x = rr.get("t")) s.object_t = read_unit_range(*x, "region t");
      }
    });
    if (!ok) throw ItemAbandoned{};  // reported
    auto [pos, fresh] = seen.emplace(s.name(), s.where);
    if (!fresh) throw SpecError(c.where, "duplicate contact '" + s.name() + "' (first at " + pos->second.str() + ")");
    t.contacts.push_back(s);
  });
}

// Force closure (thesis §4.3) with a linearised friction cone: `mu`, the friction coefficient
// (positive), and `cone_generators`, its edges (a whole number, at least 2: a planar cone).
void check_force_closure_parameters(const Value& ps) {
  static const std::vector<std::string> known = {"mu", "cone_generators"};
  for (const auto& e : ps.entries) {
    if (std::find(known.begin(), known.end(), e.key) == known.end()) {
      const std::string h = hint(e.key, known);
      throw SpecError(e.key_where, "force_closure has no parameter '" + e.key + "'" + (h.empty() ? " (it takes mu and cone_generators)" : h));
    }
    if (e.key == "mu" && !(read_number(e.value, "mu") > 0)) throw SpecError(e.value.where, "the friction coefficient mu must be positive");
    if (e.key == "cone_generators" && read_int(e.value, "cone_generators") < 2)
      throw SpecError(e.value.where, "cone_generators must be a whole number of at least 2");
  }
}

void read_quality(const MapReader& r, TaskSpec& t, ReadContext& ctx) {
  if (const Value* q = r.get("quality")) {
    MapReader qr(*q, "the quality block", keys_of("quality"), ctx);
    recover(ctx, [&] {
      if (const Value* c = qr.get("combination")) {
        const std::string s = read_string(*c, "combination");
        if (s == "serial") t.quality.combination = QualitySpec::Combination::kSerial;
        else if (s == "parallel") t.quality.combination = QualitySpec::Combination::kParallel;
        else throw SpecError(c->where, "unknown combination '" + s + "'" + hint(s, {"serial", "parallel"}));
      }
    });
    if (const Value* cr = qr.get("criteria")) {
      static const std::vector<std::string> indices = {"force_closure", "manipulability", "isotropy", "grasp_volume"};
      each_item(ctx, require_sequence(*cr, "criteria"), [&](const Value& c) {
        MapReader ir(c, "a quality criterion", keys_of("criterion"), ctx);
        QualityCriterionSpec s;
        s.where = c.where;
        const Value& iv = ir.require("index");
        s.index = read_string(iv, "quality index");
        if (std::find(indices.begin(), indices.end(), s.index) == indices.end())
          throw SpecError(iv.where, "unknown quality index '" + s.index + "'" + hint(s.index, indices));
        if (const Value* ps = ir.get("parameters")) {
          if (!ps->is_map()) throw SpecError(ps->where, "quality parameters must be a map");
          for (const auto& e : ps->entries) s.parameters[e.key] = read_number(e.value, e.key);
          if (s.index == "force_closure") check_force_closure_parameters(*ps);
        }
        bool ok = recover(ctx, [&] {
          if (const Value* x = ir.get("threshold")) s.threshold = read_number(*x, "threshold");
        });
        ok &= recover(ctx, [&] {
          if (const Value* x = ir.get("weight")) {
            s.weight = read_number(*x, "weight");
            if (s.weight < 0) throw SpecError(x->where, "weight must not be negative");
          }
        });
        if (!ok) throw ItemAbandoned{};  // reported
        t.quality.criteria.push_back(s);
      });
    }
  }
}

Spec read_document(const Value& doc, ReadContext& ctx) {
  const std::string kind = expect_kind(doc, "");
  if (kind == "hand") return read_hand(doc, ctx);
  if (kind == "object") return read_object(doc, ctx);
  if (kind == "arm") return read_arm(doc, ctx);
  if (kind == "scene") return read_scene(doc, ctx);
  return read_task(doc, ctx);
}

// The errors of a load that went on after errors, as a reader meets them: by their place in
// the top file (the `use:` or reference that leads to an error in another file), then in the
// next file along the chain, and so on down to the error's own place; an error written in a
// file of its chain (an override's value, say) is at its own place there. Ties keep the order
// found.
std::vector<SpecError> in_file_order(const std::vector<SpecError>& found) {
  using Path = std::vector<std::pair<int, int>>;
  std::vector<std::pair<Path, std::size_t>> order;
  for (std::size_t i = 0; i < found.size(); ++i) {
    const SpecError& e = found[i];
    Path path;
    for (const auto& link : e.chain()) {
      if (link.file == e.where().file) break;
      path.push_back({link.line, link.column});
    }
    path.push_back({e.where().line, e.where().column});
    order.push_back({std::move(path), i});
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<SpecError> out;
  for (const auto& [path, i] : order) out.push_back(found[i]);
  return out;
}

LoadedSpec finish(DocumentStore& store, DiagnosticSink& sink, const Value& doc, const std::string& file) {
  ReadContext ctx{store, sink};
  std::optional<Spec> spec;
  bool stopped = false;
  try {
    store.within({}, file, [&] { spec = read_document(doc, ctx); });
  } catch (const SpecError& e) {
    if (!store.collecting()) throw;
    try {
      store.collect(e);  // the error that ended the load comes last
    } catch (const ErrorLimitReached&) {
      stopped = true;
    }
  } catch (const ErrorLimitReached&) {
    stopped = true;
  } catch (const ItemAbandoned&) {  // the document itself misses a misspelt key: reported
  }
  if (!store.collected().empty()) {
    std::vector<SpecError> errors = in_file_order(store.collected());  // one report per mistake already
    if (static_cast<int>(errors.size()) > store.options().max_errors) {
      errors.erase(errors.begin() + store.options().max_errors, errors.end());
      stopped = true;
    }
    SpecError first = errors.front();
    first.set_more({errors.begin() + 1, errors.end()}, stopped);
    throw first;
  }
  LoadedSpec out{std::move(*spec), store.content_hash(), store.files(), sink.diagnostics()};
  return out;
}

}  // namespace
}  // namespace detail

LoadedSpec load_spec_file(const std::filesystem::path& path, const LoadOptions& options) {
  detail::DocumentStore store(options);
  DiagnosticSink sink;
  std::error_code ec;
  const auto abs = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  if (!ec && std::filesystem::is_directory(abs, ec)) throw SpecError({path.string(), 0, 0}, "is a directory, not a spec file");
  if (ec || !std::filesystem::is_regular_file(abs, ec)) throw SpecError({path.string(), 0, 0}, "no such file");
  const Value doc = store.load(abs, nullptr, {});
  return detail::finish(store, sink, doc, abs.string());
}

LoadedSpec load_spec_text(std::string_view text, const std::filesystem::path& virtual_path, const LoadOptions& options) {
  detail::DocumentStore store(options);
  DiagnosticSink sink;
  const Value doc = store.load_text(text, virtual_path);
  return detail::finish(store, sink, doc, virtual_path.string());
}

}  // namespace taskgrasp::grammar
