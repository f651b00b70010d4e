// The task-spec language's value types: what a hand, object, arm, scene or task document says,
// after references are resolved, templates expanded and units converted (lengths in mm, angles
// in radians). Every element remembers where it was written, so later layers can still report
// errors as file:line:col. Produced by load_spec() (loader.h); consumed by the compiler.
#pragma once

#include "taskgrasp/grammar/bezier.h"
#include "taskgrasp/grammar/diagnostics.h"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace taskgrasp::grammar {

/// A closed interval [lo, hi] of joint values (radians, or mm for prismatic joints).
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  friend bool operator==(const Range&, const Range&) = default;
};

/// A rigid transform: `rotation` maps child-frame coordinates to parent-frame ones.
struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
};

/// The rotation of a pose's `rpy: [roll, pitch, yaw]` (rad): about the fixed x, then y, then z
/// axes (URDF's convention), i.e. Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotation_from_rpy(double roll_rad, double pitch_rad, double yaw_rad);

/// A Bézier contact region fixed to a link (hand) or to the object.
struct PatchSpec {
  std::string name;   ///< e.g. "index.tip", "handle.top"
  std::string link;   ///< hand link carrying it; empty for object patches
  BezierPatch patch;  ///< control points in the link (or object) frame, mm
  SourceLocation where;
};

/// A link of a hand or arm. The frame's origin is the point of the joint that carries it.
struct LinkSpec {
  std::string name;
  SourceLocation where;
};

enum class JointType { kRevolute, kUniversal, kPrismatic, kFixed };
const char* to_string(JointType);

/// One rotation (or translation) of a joint, with its limits.
struct JointAngleSpec {
  std::string name;  ///< full name: "<joint>" for revolute, "<joint>.<angle>" for universal
  Range limits;      ///< radians (mm for prismatic)
  bool limited = true;  ///< false for URDF `continuous` joints
  SourceLocation where;
};

/// Assembly of `child` to `parent` (thesis §3.2.2, Fig. 3.4).
/// Revolute: P = point (in F_parent) coincides with the child origin, R_parent u = R_child v.
/// Universal: the same point, and (R_parent u) . (R_child v) = 0; the first angle turns about u,
/// the second about v. At zero angles the child frame has orientation `reference` in F_parent.
struct JointSpec {
  std::string name;
  JointType type = JointType::kRevolute;
  std::string parent;
  std::string child;
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();  ///< p in F_parent
  Eigen::Vector3d axis_parent = Eigen::Vector3d::UnitZ();  ///< u in F_parent, unit
  Eigen::Vector3d axis_child = Eigen::Vector3d::UnitZ();   ///< v in F_child, unit
  Eigen::Matrix3d reference = Eigen::Matrix3d::Identity();  ///< R_parent^T R_child at zero angles
  std::vector<JointAngleSpec> angles;  ///< 1 (revolute, prismatic), 2 (universal), 0 (fixed)
  SourceLocation where;
};

/// Angle `follower` = `ratio` * angle `leader` + `offset` (thesis §3.4.1: equal distal angles).
struct CouplingSpec {
  std::string leader;    ///< full angle name
  std::string follower;  ///< full angle name
  double ratio = 1.0;
  double offset = 0.0;  ///< radians
  SourceLocation where;
};

/// Collision geometry: a mesh file or a primitive, placed in its link frame.
struct GeometrySpec {
  enum class Shape { kMesh, kBox, kCylinder, kSphere, kCapsule, kPatches };
  Shape shape = Shape::kMesh;
  std::string link;          ///< hand/arm link (empty for objects and scenes)
  std::string mesh_path;     ///< absolute path, for kMesh
  Eigen::Vector3d size_mm = Eigen::Vector3d::Zero();  ///< box edges; cylinder/capsule (radius, length, 0); sphere (radius, 0, 0)
  double mesh_scale = 1.0;   ///< to mm
  Pose pose;                 ///< in the link frame
  SourceLocation where;
  SourceLocation mesh_where;  ///< the `mesh:` value, for kMesh from a spec (empty from a URDF)
  /// Where an error in the mesh file is included from: its `mesh:` value, else the item.
  const SourceLocation& mesh_location() const { return mesh_where.file.empty() ? where : mesh_where; }
};

struct HandSpec {
  std::string name;
  std::string root;  ///< the palm link; its frame is the absolute frame
  std::vector<LinkSpec> links;
  std::vector<JointSpec> joints;
  std::vector<CouplingSpec> couplings;
  std::vector<PatchSpec> patches;
  std::vector<GeometrySpec> collision;
  /// The hand's free-motion postures (CSV, one a row, angles by name), the plan stage's
  /// default posture set; absolute, resolved from the file it is written in; empty: none.
  std::string postures_file;
  SourceLocation postures_where;
  std::string source_file;  ///< absolute path of the document that defined it
  SourceLocation where;
};

struct ObjectSpec {
  std::string name;
  std::vector<PatchSpec> patches;  ///< in the object frame
  std::vector<GeometrySpec> collision;
  std::string source_file;
  SourceLocation where;
};

/// A serial arm (6R), from URDF or from the same joint grammar as hands.
struct ArmSpec {
  std::string name;
  std::string urdf_path;  ///< absolute, when given as URDF
  /// The mesh files the URDF's collision geometry names (absolute, in link order; empty when
  /// the loader had no URDF importer): files the spec reads, in its content hash.
  std::vector<std::string> urdf_meshes;
  std::string base_link;
  std::string flange_link;
  SourceLocation base_link_where, flange_link_where;
  Pose hand_mount;  ///< palm frame in the flange frame
  std::string source_file;
  SourceLocation where;
};

/// Static obstacles and the object's placement, for approach planning (ch.7).
struct SceneSpec {
  std::string name;
  std::vector<GeometrySpec> obstacles;  ///< in the world frame
  Pose object_pose;                     ///< object frame in the world frame
  SourceLocation object_pose_where;
  Pose arm_base;                        ///< arm base in the world frame
  std::string source_file;
  SourceLocation where;
};

/// A required contact between a hand patch and an object patch (thesis §3.1.2).
struct ContactSpec {
  std::string hand_patch;
  std::string object_patch;
  /// Optional sub-region of the object patch: [s0,s1] x [t0,t1] of its parameters.
  Range object_s{0.0, 1.0};
  Range object_t{0.0, 1.0};
  std::string name() const { return hand_patch + "~" + object_patch; }
  SourceLocation where;
};

/// One quality index of ch.4 with its threshold l_i and weight w_i.
struct QualityCriterionSpec {
  /// The friction cone of force_closure and grasp_volume where a criterion names none: the
  /// thesis's (§4.4: mu = 1, 45-degree cones; 8 edges for cones in space).
  static constexpr double kDefaultMu = 1.0;
  static constexpr int kDefaultConeGenerators = 8;
  /// The indices of a wrench hull, which take the cone's `mu` and `cone_generators`.
  static bool takes_cone(const std::string& index) { return index == "force_closure" || index == "grasp_volume"; }
  std::string index;  ///< "force_closure", "manipulability", ...
  /// As written, with the defaults above filled in for force_closure and grasp_volume.
  std::map<std::string, double> parameters;
  double threshold = 0.0;
  double weight = 1.0;
  SourceLocation where;
};

struct QualitySpec {
  enum class Combination { kSerial, kParallel };
  Combination combination = Combination::kSerial;
  std::vector<QualityCriterionSpec> criteria;
};

/// A hand-arm configuration written in a plan block (thesis ch.7): the arm's six joint angles
/// and hand angles by name, in radians, in the file's units. Hand angles are the hand's
/// independent ones, each within its limits (followers of a coupling are recomputed, so
/// naming one is a warning); those not named are 0 clamped to their limits.
/// The joints of the plan stage's arm: a 6R arm with a spherical wrist (thesis ch.6).
inline constexpr int kArmJoints = 6;

struct PlanConfigurationSpec {
  std::vector<double> arm_rad;  ///< empty: not given (the start's: the arm's zero); else kArmJoints, checked against the arm's limits by the plan stage
  SourceLocation arm_where;
  std::map<std::string, double> hand_rad;
  SourceLocation where;
};

/// The goal of a plan block: arm angles, or the palm's pose in the object frame (reached by the
/// arm's IK), with hand angles; optionally a retreat along the palm's -x and, for the SPHERE
/// strategy, the interest point P (world frame).
struct PlanGoalSpec {
  PlanConfigurationSpec configuration;
  std::optional<Pose> palm_in_object;  ///< mm
  SourceLocation palm_where;
  std::optional<double> retreat_mm;
  SourceLocation retreat_where;  ///< the retreat's value, when given
  std::optional<Eigen::Vector3d> interest_point_world_mm;
  SourceLocation where;

  /// True when the goal itself is given (arm angles or a palm pose); else it is a grasp
  /// artefact's, which `retreat` and `interest_point` only adjust.
  bool gives_configuration() const { return !configuration.arm_rad.empty() || palm_in_object.has_value(); }
};

/// How far a goal from a grasp is carried back along the palm's -x unless `retreat` says
/// otherwise, so that the fingers clear the object; a palm pose the block gives is not.
inline constexpr double kGraspRetreatMm = 50.0;

/// The retreat the plan stage applies to `goal` (absent: a goal from a grasp).
inline double retreat_mm_of(const PlanGoalSpec* goal) {
  if (goal && goal->retreat_mm) return *goal->retreat_mm;
  return goal && goal->gives_configuration() ? 0.0 : kGraspRetreatMm;
}

/// The plan stage's parameters, read and checked with the rest of the spec. The defaults are
/// the language's (docs/spec-language.md), the ones the planner runs with when the block is
/// silent; planner.yaml prints the values in effect.
struct PlanBlockSpec {
  enum class Strategy { kLinear, kSphere };  ///< arm sampling of Alg. 7.1 (sphere: the wrist constraint of §6.2)
  Strategy strategy = Strategy::kLinear;
  unsigned seed = 1;
  double max_time_s = 10.0;
  long samples = 100000;    ///< N of Algorithm 7.4, in draws (the statistic `draws`): large, so that max_time binds first
  double rho_a = 0.04;      ///< initial hypercube half-size, normalised joint ranges
  int neighbours = 10;      ///< K
  int n_a = 10;
  int n_h = 10;
  int pmds = 2;             ///< PMDs in the first hand box (besides the thumb base)
  int instances = 2;        ///< planner instances in the portfolio, each on its own thread and seed
  std::optional<PlanConfigurationSpec> start;
  std::optional<PlanGoalSpec> goal;  ///< absent: the goal comes from a grasp artefact
  std::string postures_file;         ///< absolute, resolved from the file it is written in; else the hand's
  SourceLocation postures_where;

  /// True when the goal comes from a grasp artefact (no goal, or one without arm and palm).
  bool goal_from_grasp() const { return !goal || !goal->gives_configuration(); }
};

/// The solve stage's parameters (thesis §3.3), read and checked with the rest of the spec; the
/// defaults are the language's (docs/spec-language.md), what the solve stage runs with.
/// The most threads a stage may be given (solve `threads`, plan `instances`, --threads).
inline constexpr int kMaxThreads = 256;

struct SolveBlockSpec {
  double sigma = 0.1;              ///< boxes narrower than this in every split variable are not split
  bool depth_first = true;         ///< order: depth_first (stop at the first solution) | breadth_first
  double max_time_s = 60.0;
  long max_boxes = 1'000'000;
  int threads = 2;                 ///< not the machine's core count: a run writes the same bytes everywhere
  int root_attempts = 16;          ///< local searches from random postures before the tree search
  bool lp = true;                  ///< shrink boxes with linear programs
  bool eliminate_positions = false;
  /// interference: refuse. A grasp whose hand's collision geometry overlaps the object or
  /// itself is refused and the search goes on; report (false) keeps it and lists the overlaps.
  bool refuse_interference = false;
  /// reach: refuse (the default). For a task that plans from its grasp (TaskSpec::
  /// plans_from_grasp), a grasp that the arm cannot reach in the scene (no IK solution of its
  /// retreated palm pose free of collisions: the plan stage's goal) is refused and the search
  /// goes on; report (false) keeps it and says why it is unreachable. Other tasks: not checked.
  bool refuse_unreachable = true;
  unsigned seed = 1;
};

/// A stage's parameters: the canonical text of each value as written, and the typed block of
/// the stages that have one.
struct StageSpec {
  std::string name;  ///< "solve", "optimize", "comply", "plan"
  std::map<std::string, std::string> parameters;  ///< canonical text of each value
  std::optional<SolveBlockSpec> solve;  ///< the solve stage only
  std::optional<PlanBlockSpec> plan;  ///< the plan stage only
  SourceLocation where;
};

struct TaskSpec {
  std::string name;
  std::string description;
  HandSpec hand;
  ObjectSpec object;
  std::vector<ContactSpec> contacts;
  QualitySpec quality;
  std::vector<StageSpec> stages;  ///< in pipeline order
  std::optional<ArmSpec> arm;
  std::optional<SceneSpec> scene;
  std::string source_file;
  SourceLocation where;

  const StageSpec* stage(const std::string& name) const;
  /// True when `taskgrasp run` plans an approach whose goal comes from the solve stage's grasp:
  /// an arm, a scene and a plan stage whose block gives no goal configuration.
  bool plans_from_grasp() const;
};

/// The patch of that name, or nullptr.
inline const PatchSpec* find_patch(const std::vector<PatchSpec>& patches, const std::string& name) {
  for (const auto& p : patches)
    if (p.name == name) return &p;
  return nullptr;
}

/// Whatever a document defines, by its `kind:`.
using Spec = std::variant<HandSpec, ObjectSpec, ArmSpec, SceneSpec, TaskSpec>;

}  // namespace taskgrasp::grammar
