#include "object_arm_scene_readers.h"

#include "geometry_reader.h"
#include "recovery.h"
#include "taskgrasp/grammar/diagnostics.h"

#include <algorithm>
#include <string>
#include <vector>

namespace taskgrasp::grammar::detail {

ObjectSpec read_object(const Value& v, ReadContext& ctx) {
  MapReader r(v, "an object", keys_of("object"), ctx);
  ObjectSpec o;
  o.where = v.where;
  o.source_file = v.where.file;
  recover(ctx, [&] { read_common(r, o.name, nullptr); });
  const bool patches_ok = section(ctx, [&] {
    return each_item(ctx, require_sequence(r.require("patches"), "patches"), [&](const Value& p) { o.patches.push_back(read_patch(p, ctx, false)); });
  });
  each_listed(ctx, r, "collision", [&](const Value& g) { o.collision.push_back(read_geometry(g, ctx, false)); });
  recover(ctx, [&] { check_unique(o.patches, "patch"); });  // as a hand's: the rest of the object still reads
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
  ctx.store.hash_data_file(a.urdf_path, u.where);
  // Both links must be in the URDF, with the flange below the base: checked here, where
  // `validate` sees it, with the importer that reads hands (the plan stage reads it again).
  if (const auto& import = ctx.store.options().urdf_importer) {
    UrdfRequest req;
    req.path = a.urdf_path;
    req.where = u.where;
    req.chain = ctx.store.chain();
    req.root = a.base_link;
    req.root_where = base.where;
    req.root_key = "base_link";
    HandSpec chain;
    try {
      chain = import(req);
    } catch (const SpecError& e) {
      // A base_link that is not a link: the flange_link is still checked, against every link
      // of the URDF (from its own root), so that two misspelt links are told at once.
      if (!(e.where() == base.where)) throw;
      std::vector<std::string> links;
      try {
        UrdfRequest whole = req;
        whole.root.clear();
        for (const auto& l : import(whole).links) links.push_back(l.name);
      } catch (const SpecError&) {
        throw e;  // the URDF's own mistake: the base's error stands alone
      }
      if (std::find(links.begin(), links.end(), a.flange_link) != links.end()) throw;
      if (!ctx.store.collecting()) throw;  // a load that stops at the first error
      ctx.store.collect(e);
      throw SpecError(flange.where, "flange_link '" + a.flange_link + "' is not a link of URDF file '" + display_path(a.urdf_path) + "'" +
                                        hint(a.flange_link, links));
    }
    std::vector<std::string> below;
    for (const auto& l : chain.links) below.push_back(l.name);
    // The meshes of the arm's collision geometry: the plan stage reads them, so the spec does.
    for (const auto& g : chain.collision)
      if (g.shape == GeometrySpec::Shape::kMesh) {
        a.urdf_meshes.push_back(g.mesh_path);
        ctx.store.hash_data_file(g.mesh_path, u.where);
      }
    if (std::find(below.begin(), below.end(), a.flange_link) == below.end())
      throw SpecError(flange.where, "flange_link '" + a.flange_link + "' is not a link below base_link '" + a.base_link + "' in URDF file '" +
                                        display_path(a.urdf_path) + "'" + hint(a.flange_link, below));
  }
  return a;
}

SceneSpec read_scene(const Value& v, ReadContext& ctx) {
  MapReader r(v, "a scene", keys_of("scene"), ctx);
  SceneSpec s;
  s.where = v.where;
  s.source_file = v.where.file;
  recover(ctx, [&] { read_common(r, s.name, nullptr); });
  each_listed(ctx, r, "obstacles", [&](const Value& g) { s.obstacles.push_back(read_geometry(g, ctx, false)); });
  recover(ctx, [&] {
    if (const Value* p = r.get("arm_base")) s.arm_base = read_pose(*p, ctx, "arm_base");
  });
  // Required: left out, the object would sit silently at the world origin, inside the arm's base.
  const Value& object_pose = r.require("object_pose");
  s.object_pose_where = object_pose.where;
  s.object_pose = read_pose(object_pose, ctx, "object_pose");
  return s;
}

}  // namespace taskgrasp::grammar::detail
