// grasp.json: the solve stage's artefact (schema: grammar/schema/grasp.schema.json).
//
// Everything is derived from the configuration alone (joint angles, object pose, contact
// parameters) by forward kinematics and the patches, independently of the solver's variables:
// the residuals it reports are those of the original equations re-evaluated at that
// configuration, and the joint limits are checked on the angles themselves.
#pragma once

#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/grammar/spec.h"
#include "taskgrasp/runtime/grasp_interference.h"
#include "taskgrasp/runtime/grasp_reach.h"

#include <map>
#include <string>

namespace taskgrasp::runtime {

struct GraspCheck {
  double max_residual = 0.0;       ///< original equations at the configuration (absolute)
  double max_relative_residual = 0.0;  ///< the same, each divided by max(1, its largest term)
  double max_gap_mm = 0.0;         ///< contact point distance
  double max_misalignment = 0.0;   ///< 1 + m.n of the unit normals (0 when opposite)
  double max_limit_violation = 0.0;  ///< radians outside the joint limits
  bool ok(double tolerance = 1e-6) const {
    return max_relative_residual <= tolerance && max_gap_mm <= tolerance && max_misalignment <= tolerance && max_limit_violation <= tolerance;
  }
};

/// One contact of a configuration, in the palm frame: its point on each patch and each patch's
/// unit outward normal (zero where the patch is a curve). `poses` are the configuration's link
/// poses (compiler::forward_kinematics).
struct ContactGeometry {
  Eigen::Vector3d point_hand, point_object, normal_hand, normal_object;
};
ContactGeometry contact_geometry(const grammar::TaskSpec& task, const compiler::Configuration& config,
                                 const std::map<std::string, compiler::LinkPose>& poses, const grammar::ContactSpec& contact);

/// Re-verifies a configuration on the task's original equations and geometry.
GraspCheck check_grasp(const grammar::TaskSpec& task, const compiler::Configuration& config);

struct GraspReport {
  std::string status;  ///< "feasible", "infeasible" or "limit"
  const compiler::Configuration* config = nullptr;  ///< null unless feasible
  std::string certificate;  ///< e.g. "krawczyk", "residual", "none"
  std::string certificate_detail;
  std::map<std::string, double> stats;
  /// Feasible only: the overlaps of the hand's collision geometry (none: not checked, this
  /// build has no collision checker).
  std::optional<GraspInterference> interference;
  /// Feasible only, for a task that plans from its grasp: whether the arm reaches it.
  std::optional<GraspReach> reach;
};

/// The artefact text (stable key order, shortest round-trip numbers).
std::string grasp_json(const grammar::TaskSpec& task, const GraspReport& report);

/// The configuration of a feasible grasp artefact: the joint angles, the object's pose in the
/// palm frame and, where its contacts give them, the contact parameters. `name`
/// names the file in errors: a UsageError (exit 2) when the text is not JSON, not feasible,
/// or lacks them, and, given `for_task`, when it is not a grasp of that task: of another hand or
/// object (its `hand` and `object`, or a joint that is not an angle of the task's hand), an
/// angle missing, outside its limits or off its coupling, or, in a file with contacts (every
/// one the solve stage writes), a contact missing or contacts that do not hold at its
/// configuration (check_grasp, re-run on the task's equations). A file without contacts is a
/// goal configuration written by hand, taken as given.
compiler::Configuration read_grasp_json(const std::string& text, const std::string& name, const grammar::TaskSpec* for_task = nullptr);

}  // namespace taskgrasp::runtime
