#include "taskgrasp/runtime/grasp_artefact.h"

#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/compiler/transforms.h"
#include "taskgrasp/grammar/expression.h"
#include "taskgrasp/runtime/run_directory.h"

#include "json_text.h"

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace taskgrasp::runtime {
namespace {

using json = nlohmann::ordered_json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json mat(const Eigen::Matrix3d& r) {
  json rows = json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(json::array({r(i, 0), r(i, 1), r(i, 2)}));
  return rows;
}
json pose(const Eigen::Matrix3d& r, const Eigen::Vector3d& p) { return json{{"position", vec(p)}, {"rotation", mat(r)}}; }

const grammar::PatchSpec& patch_named(const std::vector<grammar::PatchSpec>& ps, const std::string& n) {
  if (const grammar::PatchSpec* p = grammar::find_patch(ps, n)) return *p;
  throw std::logic_error("unknown patch " + n);
}

}  // namespace

ContactGeometry contact_geometry(const grammar::TaskSpec& task, const compiler::Configuration& cfg,
                                 const std::map<std::string, compiler::LinkPose>& poses, const grammar::ContactSpec& c) {
  const auto& hp = patch_named(task.hand.patches, c.hand_patch);
  const auto& op = patch_named(task.object.patches, c.object_patch);
  const auto prm = cfg.contact_params.at(c.name());
  const auto& lk = poses.at(hp.link);
  const auto opatch = op.patch.restricted(c.object_s.lo, c.object_s.hi, c.object_t.lo, c.object_t.hi);
  ContactGeometry g;
  g.point_hand = lk.position_mm + lk.rotation * hp.patch.evaluate(prm[0], prm[1]);
  g.point_object = cfg.object_position_mm + cfg.object_rotation * opatch.evaluate(prm[2], prm[3]);
  g.normal_hand = hp.patch.is_surface() ? Eigen::Vector3d(lk.rotation * hp.patch.normal(prm[0], prm[1]).normalized()) : Eigen::Vector3d::Zero();
  g.normal_object = opatch.is_surface() ? Eigen::Vector3d(cfg.object_rotation * opatch.normal(prm[2], prm[3]).normalized()) : Eigen::Vector3d::Zero();
  return g;
}

GraspCheck check_grasp(const grammar::TaskSpec& task, const compiler::Configuration& cfg) {
  GraspCheck out;
  const auto built = compiler::build_system(task, {}, &cfg);
  out.max_residual = compiler::max_residual(built.system, *built.point);
  out.max_relative_residual = compiler::max_relative_residual(built.system, *built.point);
  const auto poses = compiler::forward_kinematics(task.hand, cfg.angles);
  for (const auto& c : task.contacts) {
    const auto g = contact_geometry(task, cfg, poses, c);
    out.max_gap_mm = std::max(out.max_gap_mm, (g.point_hand - g.point_object).norm());
    if (g.normal_hand.norm() > 0 && g.normal_object.norm() > 0)
      out.max_misalignment = std::max(out.max_misalignment, 1.0 + g.normal_hand.dot(g.normal_object));
  }
  for (const auto& j : task.hand.joints)
    for (const auto& a : j.angles) {
      if (!a.limited) continue;
      const double q = cfg.angles.count(a.name) ? cfg.angles.at(a.name) : 0.0;
      out.max_limit_violation = std::max({out.max_limit_violation, a.limits.lo - q, q - a.limits.hi});
    }
  return out;
}

std::string grasp_json(const grammar::TaskSpec& task, const GraspReport& r) {
  json j;
  j["status"] = r.status;
  j["task"] = task.name;
  j["hand"] = task.hand.name;
  j["object"] = task.object.name;
  if (r.config) {
    const auto& cfg = *r.config;
    json joints = json::object();
    for (const auto& n : compiler::angle_names(task.hand)) joints[n] = cfg.angles.count(n) ? cfg.angles.at(n) : 0.0;
    j["joints"] = joints;
    const auto poses = compiler::forward_kinematics(task.hand, cfg.angles);
    json links = json::object();
    for (const auto& l : task.hand.links) links[l.name] = pose(poses.at(l.name).rotation, poses.at(l.name).position_mm);
    j["links"] = links;
    j["object_pose"] = pose(cfg.object_rotation, cfg.object_position_mm);
    json contacts = json::array();
    for (const auto& c : task.contacts) {
      const auto g = contact_geometry(task, cfg, poses, c);
      const auto prm = cfg.contact_params.at(c.name());
      const double s_full = c.object_s.lo + prm[2] * (c.object_s.hi - c.object_s.lo);
      const double t_full = c.object_t.lo + prm[3] * (c.object_t.hi - c.object_t.lo);
      contacts.push_back({{"hand_patch", c.hand_patch},
                          {"object_patch", c.object_patch},
                          {"hand_params", json::array({prm[0], prm[1]})},
                          {"object_params", json::array({prm[2], prm[3]})},
                          {"object_region", {{"s", json::array({c.object_s.lo, c.object_s.hi})}, {"t", json::array({c.object_t.lo, c.object_t.hi})}}},
                          {"object_patch_params", json::array({s_full, t_full})},
                          {"point", vec(0.5 * (g.point_hand + g.point_object))},
                          {"hand_normal", vec(g.normal_hand)},
                          {"object_normal", vec(g.normal_object)},
                          {"gap", (g.point_hand - g.point_object).norm()},
                          {"misalignment", g.normal_hand.norm() > 0 && g.normal_object.norm() > 0 ? 1.0 + g.normal_hand.dot(g.normal_object) : 0.0}});
    }
    j["contacts"] = contacts;
    // Each patch once per side, whole (a hand and an object patch may share a name; two
    // contacts may use one object patch over different regions, each in its own contact).
    json hand_patches = json::object(), object_patches = json::object();
    auto patch_json = [&](const grammar::BezierPatch& bp) {
      json grid = json::array();
      for (int a = 0; a <= bp.degree_u(); ++a) {
        json row = json::array();
        for (int b = 0; b <= bp.degree_v(); ++b) row.push_back(vec(bp.control_point(a, b)));
        grid.push_back(row);
      }
      return json{{"degree", json::array({bp.degree_u(), bp.degree_v()})}, {"control_points", grid}};
    };
    for (const auto& c : task.contacts) {
      const auto& hp = patch_named(task.hand.patches, c.hand_patch);
      json h = patch_json(hp.patch);
      h["link"] = hp.link;
      hand_patches[hp.name] = h;
      object_patches[c.object_patch] = patch_json(patch_named(task.object.patches, c.object_patch).patch);
    }
    j["hand_patches"] = hand_patches;
    j["object_patches"] = object_patches;
    const GraspCheck chk = check_grasp(task, cfg);
    j["residuals"] = {{"max_equation", chk.max_residual},
                      {"max_relative_equation", chk.max_relative_residual},
                      {"max_gap_mm", chk.max_gap_mm},
                      {"max_misalignment", chk.max_misalignment},
                      {"max_limit_violation_rad", chk.max_limit_violation}};
  }
  j["certificate"] = {{"kind", r.certificate}, {"detail", r.certificate_detail}};
  if (r.config) {
    if (r.interference) {
      json pairs = json::array();
      for (const auto& [a, b] : r.interference->pairs) pairs.push_back(json::array({a, b}));
      j["interference"] = {{"checked", true},
                           {"rule", r.interference->refused_overlaps ? "refuse" : "report"},
                           {"pairs", pairs},
                           {"contact_links", r.interference->contact_links},
                           {"contact_margin_mm", kContactMarginMm},
                           {"contact_links_unchecked", r.interference->contact_links_unchecked},
                           {"without_geometry", r.interference->without_geometry}};
    } else {
      j["interference"] = {{"checked", false}, {"reason", "this build has no collision checker (the planner library, with FCL)"}};
    }
    if (r.reach) {
      json reach = {{"rule", r.reach->refused_unreachable ? "refuse" : "report"},
                    {"reachable", r.reach->reachable},
                    {"retreat_mm", r.reach->retreat_mm},
                    {"ik_solutions", r.reach->ik_solutions},
                    {"free_solutions", r.reach->free_solutions}};
      if (r.reach->reachable) {
        json arm = json::object();
        for (const auto& [name, q] : r.reach->goal_arm_rad) arm[name] = q;
        reach["goal_arm_rad"] = arm;
      } else {
        reach["kind"] = r.reach->kind;
        reach["reason"] = r.reach->reason;
      }
      j["reach"] = reach;
    }
  }
  json stats = json::object();
  // Counts, as integers (the solver's time is in timings.json, not here: same inputs, same bytes).
  for (const auto& [k, v] : r.stats) {
    if (std::floor(v) == v && std::abs(v) < 9e15) stats[k] = static_cast<long long>(v);
    else stats[k] = v;
  }
  j["stats"] = stats;
  return detail::json_text(j);
}

compiler::Configuration read_grasp_json(const std::string& text, const std::string& name, const grammar::TaskSpec* for_task) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw UsageError(name + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw UsageError(name + ": not a grasp artefact (a JSON " + std::string(j.type_name()) + ", not an object)");
  if (j.contains("joint_names") || j.contains("points")) throw UsageError(name + ": an approach path (path.json), not a grasp.json");
  if (!j.contains("status")) throw UsageError(name + ": not a grasp.json (it has no 'status'; the solve stage writes grasp.json)");
  const std::string status = j["status"].is_string() ? j["status"].get<std::string>() : "";
  if (status != "feasible") throw UsageError(name + ": the grasp is not feasible (status '" + status + "')");
  if (for_task)  // another hand's or object's grasp would put the hand somewhere meaningless
    for (const auto& [key, mine] : {std::pair<std::string, std::string>{"hand", for_task->hand.name}, {"object", for_task->object.name}})
      if (j.contains(key) && j[key].is_string() && j[key].get<std::string>() != mine)
        throw UsageError(name + ": a grasp of " + key + " '" + j[key].get<std::string>() + "', but task '" + for_task->name + "' has " + key +
                         " '" + mine + "'");
  compiler::Configuration c;
  try {
    for (const auto& [k, v] : j.at("joints").items()) c.angles[k] = v.get<double>();
    const auto& op = j.at("object_pose");
    for (int i = 0; i < 3; ++i) {
      c.object_position_mm(i) = op.at("position").at(i).get<double>();
      for (int k = 0; k < 3; ++k) c.object_rotation(i, k) = op.at("rotation").at(i).at(k).get<double>();
    }
  } catch (const json::exception& e) {
    throw UsageError(name + ": its joints or object_pose are missing or malformed (" + e.what() + ")");
  }
  try {
    if (j.contains("contacts"))
      for (const auto& k : j.at("contacts")) {
        const auto& h = k.at("hand_params");
        const auto& o = k.at("object_params");
        c.contact_params[k.at("hand_patch").get<std::string>() + "~" + k.at("object_patch").get<std::string>()] = {
            h.at(0).get<double>(), h.at(1).get<double>(), o.at(0).get<double>(), o.at(1).get<double>()};
      }
  } catch (const json::exception& e) {
    throw UsageError(name + ": its contacts are malformed (" + e.what() + ")");
  }
  if (!for_task) return c;
  // A grasp's angles are every angle of the hand (the solve stage writes them all), within the
  // hand's limits and its couplings, and its pose has a rotation; an edited or stale one (a
  // joint added or a limit tightened since) is refused, not planned towards.
  const std::vector<std::string> angles = compiler::angle_names(for_task->hand);
  for (const auto& [k, v] : c.angles)
    if (std::find(angles.begin(), angles.end(), k) == angles.end())
      throw UsageError(name + ": its joint '" + k + "' is not an angle of hand '" + for_task->hand.name + "'");
  for (const auto& joint : for_task->hand.joints)
    for (const auto& a : joint.angles) {
      const auto it = c.angles.find(a.name);
      if (it == c.angles.end())
        throw UsageError(name + ": it has no angle '" + a.name + "' of hand '" + for_task->hand.name + "' (a grasp.json names every angle)");
      if (a.limited && !(it->second >= a.limits.lo - 1e-9 && it->second <= a.limits.hi + 1e-9))
        throw UsageError(name + ": its angle '" + a.name + "' = " + grammar::format_number(it->second) + " rad is outside the hand's limits [" +
                         grammar::format_number(a.limits.lo) + ", " + grammar::format_number(a.limits.hi) + "]");
    }
  for (const auto& k : for_task->hand.couplings) {
    const double expected = k.ratio * c.angles.at(k.leader) + k.offset;
    if (!(std::abs(c.angles.at(k.follower) - expected) <= 1e-6))
      throw UsageError(name + ": its angle '" + k.follower + "' = " + grammar::format_number(c.angles.at(k.follower)) +
                       " rad does not follow its coupling to '" + k.leader + "' (" + grammar::format_number(expected) + " rad)");
  }
  const Eigen::Matrix3d& r = c.object_rotation;
  if (!r.allFinite() || !c.object_position_mm.allFinite() || (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      r.determinant() < 0)
    throw UsageError(name + ": its object_pose rotation is not a rotation (orthonormal, determinant 1)");
  // And it is a grasp: its contacts hold at its configuration, re-verified on the task's own
  // equations and patches as the solve stage verified it (an object moved or a joint turned
  // by hand breaks them, within the limits and couplings as the edit may be). A file without
  // contacts is a goal configuration written by hand, taken as given.
  if (!j.contains("contacts")) return c;
  for (const auto& k : for_task->contacts)
    if (!c.contact_params.count(k.name()))
      throw UsageError(name + ": it has no contact " + k.name() + " of task '" + for_task->name + "' (a grasp.json gives every contact)");
  const GraspCheck check = check_grasp(*for_task, c);
  if (!check.ok())
    throw UsageError(name + ": its contacts do not hold at its configuration (largest gap " + grammar::format_significant(check.max_gap_mm, 3) +
                     " mm, normal misalignment " + grammar::format_significant(check.max_misalignment, 3) + ", relative equation residual " +
                     grammar::format_significant(check.max_relative_residual, 3) +
                     "; a grasp the solve stage writes is within 1e-6 of each): not a grasp of task '" + for_task->name + "'");
  return c;
}

}  // namespace taskgrasp::runtime
