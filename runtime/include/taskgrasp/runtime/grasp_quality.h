// quality.json: the task's quality criteria (its `quality:` block) evaluated at a grasp, as
// Algorithm 4.2 of thesis §4.3.2 evaluates each grasp it visits: the indices q (force closure,
// manipulability, isotropy, grasp volume; taskgrasp/quality/quality_index.h), the test
// q >= l against the criteria's thresholds and, when it holds, the value w.q.
//
// The quality stage evaluates them at the solve stage's grasp. The search of the thesis's
// optimize stage (an atlas of the synergy-reduced grasp manifold, Algorithm 4.1, visited for
// the grasp of highest value) has not landed, so the grasp evaluated is the one solve found,
// not the best one.
#pragma once

#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/grammar/spec.h"
#include "taskgrasp/quality/grasp_geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace taskgrasp::runtime {

/// The contact geometry of a grasp of `task` (its configuration with contact_params): each
/// contact's point on the hand patch, the direction the finger pushes (into the object: minus
/// the object patch's outward normal, or the hand patch's normal where the object's is a curve),
/// the hand Jacobian of the contact points with respect to the independent joint angles
/// (central differences of the forward kinematics, couplings applied), and the plane of a
/// planar grasp: one whose hand's joints are all revolute about parallel axes and whose pushes
/// all lie orthogonal to them. Where a contact has no normal (neither patch a surface), the
/// geometry has no pushes and `no_normal` (if given) says which contact.
quality::GraspGeometry grasp_geometry(const grammar::TaskSpec& task, const compiler::Configuration& config, std::string* no_normal = nullptr);

struct CriterionResult {
  grammar::QualityCriterionSpec criterion;  ///< with the parameters in effect (a planar grasp's cone has 2 edges)
  std::optional<double> value;              ///< none when the index cannot be evaluated here
  std::string reason;                       ///< why the value is 0, or why there is none
  bool meets_threshold = false;
};

struct QualityReport {
  quality::WrenchFrame frame;
  std::vector<CriterionResult> criteria;
  bool accepted = false;            ///< every criterion meets its threshold (Algorithm 4.2, line 8)
  std::optional<double> value;      ///< w.q when accepted
};

/// What a criterion asks that no grasp of the task can give, as a grammar::SpecError at the
/// criterion: a hull index (force_closure, grasp_volume) with a contact between two patches
/// that are not surfaces, the planar cone (cone_generators 2) on a hand whose contact joints
/// are not all revolute about parallel axes, a threshold above the index's largest value.
/// compile_task calls it, so validate and every verb refuse the task alike.
void check_quality_criteria(const grammar::TaskSpec& task);

/// Evaluates `task`'s criteria at `config`. A criterion that cannot be evaluated there (a hull
/// index and a contact without a normal, the planar cone on a grasp in space, qhull failing)
/// has no value, says why, and the grasp is not accepted.
QualityReport evaluate_quality(const grammar::TaskSpec& task, const compiler::Configuration& config);

/// The artefact text (stable key order, shortest round-trip numbers).
std::string quality_json(const grammar::TaskSpec& task, const QualityReport& report);

/// The stage's one line: each index with its threshold, then the verdict.
std::string quality_summary(const QualityReport& report);

}  // namespace taskgrasp::runtime
