#include "hand_reader.h"

#include "geometry_reader.h"
#include "recovery.h"
#include "taskgrasp/grammar/expression.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>
#include <vector>

namespace taskgrasp::grammar::detail {
namespace {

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

// `what` names the two limits ("joint limits"), `each` one of them ("a joint limit").
Range read_range(const Value& v, ReadContext& ctx, const std::string& what, const std::string& each, bool angle) {
  if (!v.is_sequence() || v.items.size() != 2) throw SpecError(v.where, what + " must be [lower, upper]");
  Range r;
  r.lo = angle ? read_angle(v.items[0], ctx, each) : read_length(v.items[0], ctx, each);
  r.hi = angle ? read_angle(v.items[1], ctx, each) : read_length(v.items[1], ctx, each);
  if (r.lo > r.hi) throw SpecError(v.where, "empty joint range: lower limit " + v.items[0].text + " > upper limit " + v.items[1].text);
  if (r.lo == r.hi) throw SpecError(v.where, "empty joint range: lower and upper limits are both " + v.items[0].text);
  if (angle && r.hi - r.lo > 2 * std::numbers::pi + 1e-12)
    throw SpecError(v.where, "the " + what + " span more than a full turn");
  return r;
}

JointSpec read_joint(const Value& v, ReadContext& ctx) {
  MapReader r(v, "a joint", keys_of("joint"), ctx);
  JointSpec j;
  j.where = item_where(v);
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
      s.where = item_where(a);
      s.name = j.name + "." + read_identifier(ar.require("name"), "angle name");
      s.limits = read_range(ar.require("limits"), ctx, "angle limits", "an angle limit", true);
      j.angles.push_back(s);
    }
    if (j.angles[0].name == j.angles[1].name) {
      const Value& second = *angles->items[1].find("name");  // read above, so present
      throw SpecError(angles->items[1].alias.file.empty() ? second.where : angles->items[1].alias, "duplicate angle name '" + second.text + "' in universal joint '" + j.name + "'");
    }
  } else if (moving) {
    if (angles) throw SpecError(angles->where, "only universal joints have 'angles'; use 'limits'");
    if (!limits) throw SpecError(v.where, "joint '" + j.name + "' is missing required key 'limits'");
    JointAngleSpec s;
    s.where = limits->where;
    s.name = j.name;
    s.limits = read_range(*limits, ctx, "joint limits", "a joint limit", angular);
    j.angles.push_back(s);
  } else if (limits || angles) {
    throw SpecError((limits ? limits : angles)->where, "a fixed joint has no limits");
  }
  return j;
}

void validate_hand(HandSpec& h, ReadContext& ctx) {
  std::vector<std::string> link_names;
  for (const auto& l : h.links) link_names.push_back(l.name);
  auto has_link = [&](const std::string& n) { return std::find(link_names.begin(), link_names.end(), n) != link_names.end(); };
  if (h.root.empty()) h.root = h.links.empty() ? "" : h.links.front().name;
  if (!has_link(h.root)) throw SpecError(h.where, "root link '" + h.root + "' is not among the links" + hint(h.root, link_names));
  std::map<std::string, const JointSpec*> parent_of;
  std::map<std::string, SourceLocation> angle_seen;
  std::map<std::string, const JointSpec*> joint_of;  // each angle's joint
  // Joint by joint, each mistake told (a load that goes on after errors); the walks to the root
  // and the couplings are checked only on a tree without them, which would only echo them.
  bool joints_ok = true;
  for (const auto& j : h.joints) {
    joints_ok &= recover(ctx, [&] {
      if (!has_link(j.parent)) throw SpecError(j.where, "joint '" + j.name + "': unknown parent link '" + j.parent + "'" + hint(j.parent, link_names));
      if (!has_link(j.child)) throw SpecError(j.where, "joint '" + j.name + "': unknown child link '" + j.child + "'" + hint(j.child, link_names));
      if (j.child == h.root) throw SpecError(j.where, "joint '" + j.name + "' moves the root link '" + h.root + "'");
      if (auto it = parent_of.find(j.child); it != parent_of.end())
        throw SpecError(j.where, "link '" + j.child + "' is already the child of joint '" + it->second->name + "' (" + it->second->where.str() + ")");
      parent_of[j.child] = &j;
      for (const auto& a : j.angles) {
        auto [pos, fresh] = angle_seen.emplace(a.name, a.where);
        if (!fresh) throw SpecError(a.where, "duplicate joint angle '" + a.name + "' " + first_place(pos->second, a.where, "first at"));
        joint_of[a.name] = &j;
      }
    });
  }
  if (!joints_ok) return;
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
    // The coupling equations are on sines and cosines (thesis §3.4.1): a revolute joint's angle.
    for (const auto* n : {&c.leader, &c.follower})
      if (const JointSpec& j = *joint_of.at(*n); j.type != JointType::kRevolute)
        throw SpecError(c.where, "couplings are supported between revolute joint angles only ('" + j.name + "' is " + to_string(j.type) + ")");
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

}  // namespace

// A posture CSV's path as written, resolved from the file it is written in; it must exist.
std::string read_posture_file(const Value& v, const std::string& what) {
  const std::string text = read_string(v, what);
  std::filesystem::path f(text);
  if (f.is_relative()) f = std::filesystem::path(v.where.file).parent_path() / f;
  f = f.lexically_normal();
  std::error_code ec;
  if (std::filesystem::is_directory(f, ec))
    throw SpecError(v.where, what + " '" + text + "' is a directory" + (f.string() == text ? "" : " (" + display_path(f.string()) + ")") + ", not a file");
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
    req.chain = ctx.store.chain();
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
    // The URDF and the meshes it names are read by the spec: in its content hash.
    ctx.store.hash_data_file(req.path, u->where);
    for (const auto& g : imported.collision)
      if (g.shape == GeometrySpec::Shape::kMesh) ctx.store.hash_data_file(g.mesh_path, u->where);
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
        link.where = item_where(l);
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
    angles_ok = each_listed(ctx, r, "joints", [&](const Value& j) {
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
    ok &= angles_ok;
    ok &= each_listed(ctx, r, "couplings", [&](const Value& c) {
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
  }
  ok &= links_ok;
  std::vector<std::string> link_names;
  for (const auto& l : h.links) link_names.push_back(l.name);
  patches_ok = each_listed(ctx, r, "patches", [&](const Value& p) {
    h.patches.push_back(read_patch(p, ctx, true));
    if (links_ok) check_name_at(p, "link", link_names, "patch '" + h.patches.back().name + "' is on unknown link");
  });
  each_listed(ctx, r, "collision", [&](const Value& g) {
    h.collision.push_back(read_geometry(g, ctx, true));
    if (links_ok) check_name_at(g, "link", link_names, "collision geometry on unknown link");
  });
  recover(ctx, [&] {
    if (const Value* pv = r.get("postures")) {
      h.postures_file = read_posture_file(*pv, "postures");
      ctx.store.hash_data_file(h.postures_file, pv->where);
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

}  // namespace taskgrasp::grammar::detail
