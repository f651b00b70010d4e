#include "taskgrasp/compiler/planner_config.h"

#include "taskgrasp/compiler/artefact_path.h"
#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/grammar/expression.h"

#include <sstream>

namespace taskgrasp::compiler {

const std::map<std::string, std::string>& planner_defaults() {
  static const std::map<std::string, std::string> d = {
      {"rho_a", "0.001"}, {"neighbours", "10"}, {"samples", "1000"}, {"n_a", "10"},
      {"n_h", "10"},      {"strategy", "linear"}, {"seed", "1"},     {"pmds", "2"},
  };
  return d;
}

namespace {
using grammar::format_number;

std::string quote(const std::string& s) { return "\"" + s + "\""; }

std::string vec(const Eigen::Vector3d& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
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
    case Shape::kMesh: shape = "mesh: " + quote(artefact_path(g.mesh_path, artefact_dir)) + ", scale: " + format_number(g.mesh_scale); break;
    case Shape::kPatches: shape = "patches: true"; break;
  }
  std::string rot;
  for (int i = 0; i < 3; ++i) rot += std::string(i ? ", " : "") + vec(g.pose.rotation.row(i).transpose());
  return "{" + shape + ", position_mm: " + vec(g.pose.position_mm) + ", rotation: [" + rot + "]}";
}
}  // namespace

std::string planner_yaml(const grammar::TaskSpec& task, const std::string& spec_hash,
                         const std::filesystem::path& artefact_dir) {
  std::ostringstream o;
  o << "# taskgrasp planner configuration (thesis ch.7); defaults from Table 7.1\n";
  o << "task: " << quote(task.name) << "\n";
  o << "spec: " << spec_hash << "\n";
  o << "hand:\n  name: " << quote(task.hand.name) << "\n  root: " << quote(task.hand.root) << "\n  joints:\n";
  for (const auto& n : angle_names(task.hand)) o << "    - " << quote(n) << "\n";
  o << "object: " << quote(task.object.name) << "\n";
  if (task.arm) {
    o << "arm:\n  name: " << quote(task.arm->name) << "\n  urdf: " << quote(artefact_path(task.arm->urdf_path, artefact_dir)) << "\n  base_link: "
      << quote(task.arm->base_link) << "\n  flange_link: " << quote(task.arm->flange_link) << "\n  hand_mount:\n";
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
  std::map<std::string, std::string> params = planner_defaults();
  if (const auto* plan = task.stage("plan"))
    for (const auto& [k, v] : plan->parameters) params[k] = v;
  o << "parameters:\n";
  for (const auto& [k, v] : params) o << "  " << k << ": " << v << "\n";
  return o.str();
}

}  // namespace taskgrasp::compiler
