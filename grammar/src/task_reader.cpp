#include "task_reader.h"

#include "geometry_reader.h"
#include "hand_reader.h"
#include "object_arm_scene_readers.h"
#include "recovery.h"
#include "reference.h"
#include "taskgrasp/grammar/expression.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace taskgrasp::grammar::detail {
namespace {

Range read_unit_range(const Value& v, const std::string& what) {
  if (!v.is_sequence() || v.items.size() != 2) throw SpecError(v.where, what + " must be [first, last]");
  Range r{read_number(v.items[0], what), read_number(v.items[1], what)};
  if (r.lo < 0.0 || r.hi > 1.0 || !(r.lo < r.hi))
    throw SpecError(v.where, what + " must satisfy 0 <= first < last <= 1");
  return r;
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
           key == "n_h" || key == "synergies" || key == "max_charts" || key == "pmds")
    positive(read_int(v, key));
  else if (key == "root_attempts") {  // 0: no root sampling, the tree search at once
    if (read_int(v, key) < 0) throw SpecError(v.where, stage + "." + key + " must not be negative (0 goes to the tree search at once)");
  } else if (key == "seed") {
    read_seed(v, key);
  } else if (key == "order") {
    const std::string o = read_string(v, key);
    if (o != "depth_first" && o != "breadth_first") {
      const std::string h = hint(o, {"depth_first", "breadth_first"});
      throw SpecError(v.where, "unknown search order '" + o + "'" + (h.empty() ? " (it is depth_first or breadth_first)" : h));
    }
  } else if (key == "interference" || key == "reach") {  // what the solve stage does with an overlapping, an unreachable grasp
    const std::string rule = read_string(v, key);
    if (rule != "report" && rule != "refuse") {
      const std::string h = hint(rule, {"report", "refuse"});
      throw SpecError(v.where, "unknown " + key + " rule '" + rule + "'" + (h.empty() ? " (it is report or refuse)" : h));
    }
  } else if (key == "strategy") {
    const std::string s = read_string(v, key);
    if (s != "linear" && s != "sphere") {
      const std::string h = hint(s, {"linear", "sphere"});
      throw SpecError(v.where, "unknown sampling strategy '" + s + "'" + (h.empty() ? " (it is linear or sphere)" : h));
    }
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
      if (!a->is_sequence() || a->items.size() != kArmJoints)
        throw SpecError(a->where, what + ".arm must list the arm's " + std::to_string(kArmJoints) + " joint angles, not " +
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
  if (const Value* x = get("seed")) b.seed = read_seed(*x, "seed");
  if (const Value* x = get("interference")) b.refuse_interference = read_string(*x, "interference") == "refuse";
  if (const Value* x = get("reach")) b.refuse_unreachable = read_string(*x, "reach") == "refuse";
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
  // SPHERE's P (thesis sec. 6.2): the linear strategy does not read it.
  if (scalars_ok && b.goal && b.goal->interest_point_world_mm && b.strategy != PlanBlockSpec::Strategy::kSphere)
    if (const Value* gv = given(block, "goal"))
      if (const Value* x = gv->find("interest_point"))
        ctx.sink.warn(x->where, "plan.goal.interest_point is read by the sphere strategy only (strategy: sphere); the linear strategy ignores it");
  recover(ctx, [&] {
    if (const Value* pv = given(block, "postures")) {
      b.postures_file = read_posture_file(*pv, "plan.postures");
      ctx.store.hash_data_file(b.postures_file, pv->where);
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
    // Independent fields, each its own mistake.
    bool ok = recover(ctx, [&] {
      if (const Value* pv = r.get("palm")) {
        if (r.get("arm"))
          throw SpecError(pv->where, "plan.goal gives both `arm` and `palm`; give one (over a base's goal, write the other as null: `palm: null`)");
        g.palm_in_object = read_pose(*pv, ctx, "plan.goal.palm");
        g.palm_where = pv->where;
      }
      if (r.get("hand") && !r.get("arm") && !r.get("palm"))
        throw SpecError(r.get("hand")->where, "plan.goal.hand needs `palm` (the palm's pose in the object frame) or `arm` (joint angles)");
    });
    ok &= recover(ctx, [&] {
      if (const Value* x = r.get("retreat")) {
        g.retreat_mm = read_length(*x, ctx, "plan.goal.retreat");
        g.retreat_where = x->where;
        // The palm is carried back, away from the object: a negative distance would push it in.
        if (*g.retreat_mm < 0) throw SpecError(x->where, "plan.goal.retreat must not be negative (the palm is carried back along its -x)");
      }
    });
    ok &= recover(ctx, [&] {
      if (const Value* x = r.get("interest_point")) g.interest_point_world_mm = read_point(*x, ctx, "plan.goal.interest_point");
    });
    if (ok) b.goal = g;
  }
}

void read_contacts(const MapReader& r, bool hand_ok, bool object_ok, const std::vector<std::string>& hand_patches,
                   const std::vector<std::string>& object_patches, TaskSpec& t, ReadContext& ctx);
void read_quality(const MapReader& r, TaskSpec& t, ReadContext& ctx);
void warn_idle_stages(const Value& task, const Value& stages, const TaskSpec& t, ReadContext& ctx);
void warn_scale(const Value& object_ref, const HandSpec& hand, const ObjectSpec& object, ReadContext& ctx);
void warn_missing_geometry(const Value& stages, const TaskSpec& t, bool plan_runs, ReadContext& ctx);

}  // namespace

TaskSpec read_task(const Value& v, ReadContext& ctx) {
  MapReader r(v, "a task", keys_of("task"), ctx, stage_key_advice("task"));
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
  if (hand_ok && object_ok) warn_scale(r.require("object"), t.hand, t.object, ctx);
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
          MapReader pr(*sv, std::string("the ") + name + " stage", keys_of(std::string("stage.") + name), ctx,
                       stage_key_advice(std::string("stage.") + name));
          const std::vector<std::string> allowed = keys_of(std::string("stage.") + name);
          for (const auto& e : sv->entries) {
            if (e.value.is_null()) continue;  // as if not given (it may delete a base's value): the default
            // A key the block does not take was reported by its reader: its value means nothing here.
            if (std::find(allowed.begin(), allowed.end(), e.key) == allowed.end()) continue;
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

namespace {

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
    // reach: on a task with no grasp to plan from (no arm or scene, or a plan block that gives
    // its goal, for which only `taskgrasp solve` reads the solve block).
    const bool plans_from_grasp = plan_runs && plan && (!plan->plan || plan->plan->goal_from_grasp());
    if (const Value* reach = e.key == "solve" && e.value.is_map() ? given(e.value, "reach") : nullptr;
        reach && !plans_from_grasp && reach->is_scalar() && (reach->text == "refuse" || reach->text == "report"))  // else an error
      ctx.sink.warn(reach->where, "reach: checks nothing: only a task that plans an approach from its grasp (an arm, a scene and a "
                                  "plan stage without a goal) has an arm to reach it with");
  }
  warn_missing_geometry(stages, t, plan_runs, ctx);
}

// A units slip: an object written in metres under `units: {length: mm}` (a 60 mm can as 0.06,
// so 0.06 mm) or the reverse, is a legal document that no contact can reach, and the solve
// stage only finds that out at its time limit. The hand's size is its reach at zero angles (the
// farthest joint point or hand patch control point from the root, each chained through its
// joints' points and reference orientations); the object's is the diagonal of its patches'
// control points' bounding box. Warned at the task's `object:` when they differ by more than
// 100 times (every bundled task is within 4: the SA hand reaches 275 mm, its objects span
// 77-836 mm).
void warn_scale(const Value& object_ref, const HandSpec& hand, const ObjectSpec& object, ReadContext& ctx) {
  std::map<std::string, Eigen::Isometry3d> frame{{hand.root, Eigen::Isometry3d::Identity()}};
  double reach = 0.0;
  for (bool grew = true; grew;) {  // joints in any order: place each child once its parent is placed
    grew = false;
    for (const auto& j : hand.joints) {
      const auto parent = frame.find(j.parent);
      if (parent == frame.end() || frame.count(j.child)) continue;
      Eigen::Isometry3d child = parent->second;
      child.translate(j.point_mm);
      child.rotate(j.reference);
      reach = std::max(reach, child.translation().norm());
      frame.emplace(j.child, child);
      grew = true;
    }
  }
  for (const auto& p : hand.patches)
    if (const auto f = frame.find(p.link); f != frame.end())
      for (const auto& c : p.patch.control_points()) reach = std::max(reach, (f->second * c).norm());
  Eigen::AlignedBox3d box;
  for (const auto& p : object.patches)
    for (const auto& c : p.patch.control_points()) box.extend(c);
  if (box.isEmpty() || !(reach > 0)) return;
  const double size = box.diagonal().norm();
  if (size * 100 >= reach && size <= 100 * reach) return;
  const auto mm = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, x < 1000 ? "%.3g mm" : "%.0f mm", x);
    return std::string(b);
  };
  ctx.sink.warn(object_ref.where, "object '" + object.name + "' spans " + mm(size) + " and hand '" + hand.name + "' reaches " + mm(reach) +
                                      ": " + (size < reach ? "smaller" : "larger") +
                                      " by more than 100 times; are its lengths in the units its document declares (units: {length: mm | cm | m})?");
}

// Collision geometry that a running check needs but the task's hand or object lacks: the plan
// stage's approach passes through a body without geometry, and `interference: refuse` cannot
// see the object without it. Warned at the block that relies on it (the hand and object read
// without error only: after a mistake in them their geometry is not known).
void warn_missing_geometry(const Value& stages, const TaskSpec& t, bool plan_runs, ReadContext& ctx) {
  const bool object_known = !t.object.name.empty() && !t.object.patches.empty();
  const bool hand_known = !t.hand.name.empty() && !t.hand.links.empty();
  const auto none = [](const std::string& kind, const std::string& name) {
    return kind + " '" + name + "' has no collision geometry (no `collision:`)";
  };
  for (const auto& e : stages.entries) {
    if (e.key == "plan" && plan_runs) {
      if (hand_known && t.hand.collision.empty())
        ctx.sink.warn(e.key_where, none("hand", t.hand.name) + ": the approach cannot keep it out of the scene or the object");
      if (object_known && t.object.collision.empty())
        ctx.sink.warn(e.key_where, none("object", t.object.name) + ": the approach does not avoid it");
    } else if (e.key == "solve") {
      const StageSpec* solve = t.stage("solve");
      const Value* rule = e.value.is_map() ? e.value.find("interference") : nullptr;
      if (!rule || !solve || !solve->solve || !solve->solve->refuse_interference) continue;
      if (hand_known && t.hand.collision.empty()) {
        ctx.sink.warn(rule->where, "interference: refuse checks nothing: " + none("hand", t.hand.name));
        continue;
      }
      if (object_known && t.object.collision.empty())
        ctx.sink.warn(rule->where, "interference: refuse checks the hand against itself only: " + none("object", t.object.name));
      if (!hand_known) continue;
      std::set<std::string> with_geometry, warned;
      for (const auto& g : t.hand.collision) with_geometry.insert(g.link);
      for (const auto& c : t.contacts)
        if (const PatchSpec* p = find_patch(t.hand.patches, c.hand_patch); p && !with_geometry.count(p->link) && warned.insert(p->link).second)
          ctx.sink.warn(rule->where, "interference: refuse cannot see link '" + p->link + "' pass into the object: it bears contact '" +
                                         c.name() + "' and has no collision geometry");
    }
  }
}

// A region's `s` (or `t`) on an object patch of degree 0 along u (or v) would restrict
// nothing (the compiler subdivides along the patch's parameters): a curve [M, 0] has s only,
// a curve [0, N] t only, a point neither.
void check_region_parameter(const PatchSpec& patch, const std::string& object, const char* key,
                            const std::vector<Value::Entry>& region, const Value& value) {
  const int degree = key[0] == 's' ? patch.patch.degree_u() : patch.patch.degree_v();
  if (degree > 0) return;
  SourceLocation at = value.where;
  for (const auto& e : region)
    if (e.key == key) at = e.key_where;
  const std::string degrees = "[" + std::to_string(patch.patch.degree_u()) + ", " + std::to_string(patch.patch.degree_v()) + "]";
  const std::string what = patch.patch.is_point() ? "a point (degree " + degrees + "), with no parameters: remove the region"
                                                  : std::string("a curve (degree ") + degrees + ") with one parameter, " +
                                                        (key[0] == 's' ? "t" : "s") + ": remove " + key;
  throw SpecError(at, std::string("region ") + key + " restricts nothing: patch '" + patch.name + "' of object '" + object + "' is " + what);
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
    s.where = item_where(c);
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
        const std::string why = swapped      ? " (it is an object patch, and '" + s.object_patch + "' a hand patch: hand and object swapped?)"
                                : other_side ? " (it is an object patch)"
                                             : hint(s.hand_patch, hand_patches);
        throw SpecError(hv.where, "hand '" + t.hand.name + "' has no patch '" + s.hand_patch + "'" + why);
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
        // A patch's own parameters are u and v; a contact's object side calls them s and t.
        static const KeyAdvice region_keys = {
            {"u", "a region is given in the object patch's parameters s and t: write s for its u"},
            {"v", "a region is given in the object patch's parameters s and t: write t for its v"},
        };
        MapReader rr(*reg, "a contact region", keys_of("region"), ctx, &region_keys);
        const PatchSpec* patch = nullptr;
        if (object_ok)
          for (const auto& p : t.object.patches)
            if (p.name == s.object_patch) patch = &p;
        for (const char* key : {"s", "t"}) {
          const Value* x = rr.get(key);
          if (!x) continue;
          recover(ctx, [&] {
            (key[0] == 's' ? s.object_s : s.object_t) = read_unit_range(*x, std::string("region ") + key);
            if (patch) check_region_parameter(*patch, t.object.name, key, rr.value().entries, *x);
          });
        }
      }
    });
    if (!ok) throw ItemAbandoned{};  // reported
    auto [pos, fresh] = seen.emplace(s.name(), s.where);
    if (!fresh) throw SpecError(s.where, "duplicate contact '" + s.name() + "' " + first_place(pos->second, s.where, "first at"));
    t.contacts.push_back(s);
  });
}

// A criterion's parameters. Force closure (thesis §4.3) and the grasp volume, both of the
// hull of a linearised friction cone's wrenches, take `mu`, the friction coefficient
// (positive), and `cone_generators`, its edges (a whole number, at least 2: the planar cone of
// a planar hand, tasks/planar/circles.yaml, thesis Fig. 4.9; 3 or more span a cone in space).
// The other indices take none.
void check_parameters(const std::string& index, const Value& ps) {
  const std::vector<std::string> known =
      QualityCriterionSpec::takes_cone(index) ? std::vector<std::string>{"mu", "cone_generators"} : std::vector<std::string>{};
  for (const auto& e : ps.entries) {
    if (std::find(known.begin(), known.end(), e.key) == known.end()) {
      if (known.empty())
        throw SpecError(e.key_where, index + " has no parameter '" + e.key + "' (it takes none" +
                                         (e.key == "mu" || e.key == "cone_generators" ? "; " + e.key + " is force_closure's and grasp_volume's)" : ")"));
      const std::string h = hint(e.key, known);
      throw SpecError(e.key_where, index + " has no parameter '" + e.key + "'" + (h.empty() ? " (it takes mu and cone_generators)" : h));
    }
    if (e.key == "mu" && !(read_number(e.value, "mu") > 0)) throw SpecError(e.value.where, "the friction coefficient mu must be positive");
    // 16 edges approximate the cone to 2%; the wrench hull's cost grows steeply with more (a
    // probe's 256 ran 88 s into a qhull failure, 1000000 past 10 minutes and 1.2 GB).
    if (e.key == "cone_generators")
      if (const int n = read_int(e.value, "cone_generators"); n < 2 || n > 16)
        throw SpecError(e.value.where, "cone_generators must be a whole number from 2 to 16");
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
    const Value* cr = qr.get("criteria");
    if (!cr || (cr->is_sequence() && cr->items.empty()))
      ctx.sink.warn(q->where, "the quality block has no criteria: no quality stage runs");
    if (cr) {
      static const std::vector<std::string> indices = {"force_closure", "manipulability", "isotropy", "grasp_volume"};
      each_item(ctx, require_sequence(*cr, "criteria"), [&](const Value& c) {
        MapReader ir(c, "a quality criterion", keys_of("criterion"), ctx);
        QualityCriterionSpec s;
        s.where = c.where;
        const Value& iv = ir.require("index");
        s.index = read_string(iv, "quality index");
        if (std::find(indices.begin(), indices.end(), s.index) == indices.end())
          throw SpecError(iv.where, "unknown quality index '" + s.index + "'" + hint(s.index, indices));
        bool ok = recover(ctx, [&] {
          if (const Value* ps = ir.get("parameters")) {
            if (!ps->is_map()) throw SpecError(ps->where, "quality parameters must be a map");
            check_parameters(s.index, *ps);
            for (const auto& e : ps->entries) s.parameters[e.key] = read_number(e.value, e.key);
          }
          if (QualityCriterionSpec::takes_cone(s.index)) {  // the cone in effect: planner.yaml and diff see it
            s.parameters.try_emplace("mu", QualityCriterionSpec::kDefaultMu);
            s.parameters.try_emplace("cone_generators", QualityCriterionSpec::kDefaultConeGenerators);
          }
        });
        ok &= recover(ctx, [&] {
          if (const Value* x = ir.get("threshold")) {
            s.threshold = read_number(*x, "threshold");
            // Every index is 0 or more (0 for a grasp without force closure, which threshold 0
            // accepts): below 0 a threshold excludes nothing, and was meant as something else.
            if (s.threshold < 0) throw SpecError(x->where, "threshold must not be negative (the quality indices are 0 or more; 0 accepts every grasp)");
          }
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

}  // namespace
}  // namespace taskgrasp::grammar::detail
