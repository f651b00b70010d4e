#include "taskgrasp/compiler/planner_config.h"

#include "taskgrasp/compiler/artefact_path.h"
#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/grammar/expression.h"
#include "taskgrasp/grammar/file_digest.h"

#include <sstream>

namespace taskgrasp::compiler {

namespace {
using grammar::format_number;

// A YAML double-quoted scalar: " and \ escaped, and the characters YAML does not allow
// unescaped (C0 controls and DEL as \xNN, C1 controls as \uNNNN), so that a name or a path
// with any of them still reads back as written.
std::string quote(const std::string& s) {
  static const char* hex = "0123456789abcdef";
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else if (c == 0xc2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(s[i + 1]) <= 0x9f) {  // U+0080..U+009F in UTF-8
      const auto d = static_cast<unsigned char>(s[++i]);
      out += "\\u00";
      out += hex[d >> 4];
      out += hex[d & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string vec(const Eigen::Vector3d& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
}

// A rotation on one line, by rows: [[..], [..], [..]].
std::string rows(const Eigen::Matrix3d& r) {
  return "[" + vec(r.row(0).transpose()) + ", " + vec(r.row(1).transpose()) + ", " + vec(r.row(2).transpose()) + "]";
}

void pose(std::ostringstream& o, const std::string& indent, const grammar::Pose& p) {
  o << indent << "position_mm: " << vec(p.position_mm) << "\n";
  o << indent << "rotation:\n";
  for (int i = 0; i < 3; ++i) o << indent << "  - " << vec(p.rotation.row(i).transpose()) << "\n";
}

std::string radius_length(const Eigen::Vector3d& size_mm) {
  return "{radius: " + format_number(size_mm.x()) + ", length: " + format_number(size_mm.y()) + "}";
}

std::string obstacle_line(const grammar::GeometrySpec& g, const std::filesystem::path& artefact_dir) {
  using Shape = grammar::GeometrySpec::Shape;
  std::string shape;
  switch (g.shape) {
    case Shape::kBox: shape = "box_mm: " + vec(g.size_mm); break;
    case Shape::kCylinder: shape = "cylinder_mm: " + radius_length(g.size_mm); break;
    case Shape::kCapsule: shape = "capsule_mm: " + radius_length(g.size_mm); break;
    case Shape::kSphere: shape = "sphere_mm: {radius: " + format_number(g.size_mm.x()) + "}"; break;
    case Shape::kMesh:
      shape = "mesh: " + quote(artefact_path(g.mesh_path, artefact_dir)) + ", mesh_sha256: " + grammar::file_sha256(g.mesh_path) +
              ", scale: " + format_number(g.mesh_scale);
      break;
    case Shape::kPatches: shape = "patches: true"; break;
  }
  return "{" + shape + ", position_mm: " + vec(g.pose.position_mm) + ", rotation: " + rows(g.pose.rotation) + "}";
}

void collision_lines(std::ostringstream& o, const std::vector<grammar::GeometrySpec>& geometry, const std::filesystem::path& artefact_dir) {
  o << "  collision:" << (geometry.empty() ? " []" : "") << "\n";
  for (const auto& g : geometry)
    o << "    - " << (g.link.empty() ? "" : "{link: " + quote(g.link) + ", shape: ") << obstacle_line(g, artefact_dir) << (g.link.empty() ? "" : "}")
      << "\n";
}

// A plan block configuration's keys as the plan stage takes them, one hand angle a line (so
// that changing one is a one-line diff): arm_rad: [...] (if given, or `arm_zero` as the
// start's default), then every independent hand angle, those not given at 0 within their
// limits. So a configuration written out in full and one left to its defaults read the same.
void configuration_keys(std::ostringstream& o, const std::string& indent, const grammar::PlanConfigurationSpec& c,
                        const grammar::HandSpec& hand, bool arm_zero) {
  std::vector<double> arm_rad = c.arm_rad;
  if (arm_rad.empty() && arm_zero) arm_rad.assign(grammar::kArmJoints, 0.0);
  if (!arm_rad.empty()) {
    std::string arm;
    for (const double q : arm_rad) arm += (arm.empty() ? "" : ", ") + format_number(q);
    o << indent << "arm_rad: [" << arm << "]\n";
  }
  const std::map<std::string, double> hand_rad = hand_angles_in_effect(hand, c.hand_rad);
  o << indent << "hand_rad:" << (hand_rad.empty() ? " {}" : "") << "\n";
  for (const auto& [name, q] : hand_rad) o << indent << "  " << name << ": " << format_number(q) << "\n";
}

void plan_block(std::ostringstream& o, const grammar::PlanBlockSpec& b, const grammar::HandSpec& hand,
                const std::filesystem::path& artefact_dir) {
  o << "plan:\n";
  o << "  strategy: " << (b.strategy == grammar::PlanBlockSpec::Strategy::kSphere ? "sphere" : "linear") << "\n";
  o << "  seed: " << b.seed << "\n";
  o << "  max_time_s: " << format_number(b.max_time_s) << "\n";
  o << "  samples: " << b.samples << "\n";
  o << "  rho_a: " << format_number(b.rho_a) << "\n";
  o << "  neighbours: " << b.neighbours << "\n";
  o << "  n_a: " << b.n_a << "\n";
  o << "  n_h: " << b.n_h << "\n";
  o << "  pmds: " << b.pmds << "\n";
  o << "  instances: " << b.instances << "\n";
  o << "  postures: " << (b.postures_file.empty() ? "null" : quote(artefact_path(b.postures_file, artefact_dir))) << "\n";
  if (!b.postures_file.empty()) o << "  postures_sha256: " << grammar::file_sha256(b.postures_file) << "\n";
  o << "  start:\n";  // not given: the arm's zero, the hand's angles at 0 within their limits (no comment: the same start reads the same)
  configuration_keys(o, "    ", b.start ? *b.start : grammar::PlanConfigurationSpec{}, hand, true);
  if (!b.goal) {  // as goal: {} would be: a grasp's, retreated
    o << "  goal:  # the configuration from grasp.json\n";
    o << "    retreat_mm: " << format_number(grammar::retreat_mm_of(nullptr)) << "\n";
    return;
  }
  const grammar::PlanGoalSpec& g = *b.goal;
  o << "  goal:" << (g.gives_configuration() ? "" : "  # the configuration from grasp.json") << "\n";
  if (g.gives_configuration()) configuration_keys(o, "    ", g.configuration, hand, false);
  if (g.palm_in_object) {
    o << "    palm_in_object:\n";
    pose(o, "      ", *g.palm_in_object);
  }
  if (g.configuration.arm_rad.empty())  // a palm pose's or a grasp's; arm angles are not retreated
    o << "    retreat_mm: " << format_number(grammar::retreat_mm_of(&g)) << "\n";
  if (g.interest_point_world_mm) o << "    interest_point_world_mm: " << vec(*g.interest_point_world_mm) << "\n";
}

void solve_block(std::ostringstream& o, const StageSettings& s) {
  const grammar::SolveBlockSpec& b = s.solve;
  // Printed even when run skips it: `taskgrasp solve` still reads it.
  o << "solve:" << (s.solve_runs ? "" : "  # run skips this stage (the plan block gives its goal); taskgrasp solve reads it") << "\n";
  o << "  sigma: " << format_number(b.sigma) << "\n";
  o << "  order: " << (b.depth_first ? "depth_first" : "breadth_first") << "\n";
  o << "  seed: " << b.seed << "\n";
  o << "  max_time_s: " << format_number(b.max_time_s) << "\n";
  o << "  max_boxes: " << b.max_boxes << "\n";
  o << "  threads: " << b.threads << "\n";
  o << "  root_attempts: " << b.root_attempts << "\n";
  o << "  lp: " << (b.lp ? "true" : "false") << "\n";
  o << "  eliminate_positions: " << (b.eliminate_positions ? "true" : "false") << "\n";
  o << "  interference: " << (b.refuse_interference ? "refuse" : "report") << "\n";
  // Only where there is an arm to reach the grasp with: the plan stage takes its goal from it.
  if (s.plan_runs && s.solve_runs) o << "  reach: " << (b.refuse_unreachable ? "refuse" : "report") << "\n";
}

// One line per criterion, so that changing one is a one-line diff.
void quality_block(std::ostringstream& o, const grammar::QualitySpec& q) {
  if (q.criteria.empty()) {
    o << "quality: null\n";
    return;
  }
  o << "quality:  # evaluated by the quality stage at the solved grasp (quality.json)\n";
  o << "  combination: " << (q.combination == grammar::QualitySpec::Combination::kParallel ? "parallel" : "serial") << "\n";
  o << "  criteria:\n";
  for (const auto& c : q.criteria) {
    std::string params;
    for (const auto& [k, v] : c.parameters) params += (params.empty() ? "" : ", ") + k + ": " + format_number(v);
    o << "    - {index: " << c.index << ", parameters: {" << params << "}, threshold: " << format_number(c.threshold)
      << ", weight: " << format_number(c.weight) << "}\n";
  }
}
}  // namespace

StageSettings stage_settings(const grammar::TaskSpec& task) {
  StageSettings s;
  if (const grammar::StageSpec* b = task.stage("solve"); b && b->solve) s.solve = *b->solve;
  if (const grammar::StageSpec* b = task.stage("plan")) {
    if (b->plan) s.plan = *b->plan;
    s.plan_runs = task.arm && task.scene;
    s.solve_runs = !s.plan_runs || s.plan.goal_from_grasp();
  }
  return s;
}

std::string planner_yaml(const grammar::TaskSpec& task, const std::string& spec_hash,
                         const std::filesystem::path& artefact_dir, const StageSettings& settings) {
  std::ostringstream o;
  o << "# taskgrasp stage configuration: what each stage runs with, defaults and the command line's values filled in\n";
  o << "task: " << quote(task.name) << "\n";
  o << "spec: " << spec_hash << "\n";
  solve_block(o, settings);
  quality_block(o, task.quality);
  o << "hand:\n  name: " << quote(task.hand.name) << "\n  root: " << quote(task.hand.root) << "\n  joints:\n";
  for (const auto& n : angle_names(task.hand)) o << "    - " << quote(n) << "\n";
  // The collision geometry, one line a shape (link frames; the object's frame): what the plan
  // stage checks, and what the solve stage checks a grasp on (grasp.json's interference, and
  // `interference: refuse`), so that a changed shape or mesh is a diff of every task.
  collision_lines(o, task.hand.collision, artefact_dir);
  o << "object:\n  name: " << quote(task.object.name) << "\n";
  collision_lines(o, task.object.collision, artefact_dir);
  if (task.arm) {
    o << "arm:\n  name: " << quote(task.arm->name) << "\n  urdf: " << quote(artefact_path(task.arm->urdf_path, artefact_dir)) << "\n";
    o << "  urdf_sha256: " << grammar::file_sha256(task.arm->urdf_path) << "\n";
    // The meshes the URDF names, one a line, so that a changed one is a one-line diff.
    o << "  urdf_meshes:" << (task.arm->urdf_meshes.empty() ? " []" : "") << "\n";
    for (const auto& m : task.arm->urdf_meshes)
      o << "    - {mesh: " << quote(artefact_path(m, artefact_dir)) << ", mesh_sha256: " << grammar::file_sha256(m) << "}\n";
    o << "  base_link: " << quote(task.arm->base_link) << "\n  flange_link: " << quote(task.arm->flange_link) << "\n  hand_mount:\n";
    pose(o, "    ", task.arm->hand_mount);
  } else {
    o << "arm: null\n";
  }
  if (task.scene) {
    o << "scene:\n  name: " << quote(task.scene->name) << "\n  object_pose:\n";
    pose(o, "    ", task.scene->object_pose);
    o << "  arm_base:\n";
    pose(o, "    ", task.scene->arm_base);
    // One line per obstacle, world frame, so that moving one is a one-line diff.
    o << "  obstacles:" << (task.scene->obstacles.empty() ? " []" : "") << "\n";
    for (const auto& g : task.scene->obstacles) o << "    - " << obstacle_line(g, artefact_dir) << "\n";
  } else {
    o << "scene: null\n";
  }
  if (settings.plan_runs)
    plan_block(o, settings.plan, task.hand, artefact_dir);
  else if (task.stage("plan"))
    o << "plan: null  # the task has no " << (task.arm ? "scene" : "arm") << ", so its plan stage does not run\n";
  else
    o << "plan: null  # the task has no plan stage\n";
  return o.str();
}

}  // namespace taskgrasp::compiler
