// Overlaps of the hand's collision geometry at a grasp: with the object, and with itself.
//
// The equations of thesis ch.3 ask each contact's two patches to touch with opposed normals,
// which keeps those regions from passing into each other (§3.1.2); nothing in them keeps the
// rest of the hand out of the object, or one finger out of another. A feasible grasp is
// therefore checked afterwards, on the collision geometry the plan stage uses (the hand's
// `collision:` and the object's, with FCL), and what overlaps is reported beside the
// certificate rather than hidden by it. The links that bear a contact touch the object there by
// construction, and their collision solids (capsules around the phalanges) need not follow the
// contact patch's surface: they are checked against the object with their solids shrunk by
// kContactMarginMm, so that a fingertip through the object is an overlap and a pad on its
// surface is not.
#pragma once

#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/grammar/spec.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace taskgrasp::runtime {

/// How deep a link that bears a contact may lie in the object before it is an overlap: its
/// solids are shrunk by this much for that pair. A contact pad lies on or just inside its
/// link's solid (the SA hand's pads up to 1 mm inside their capsules), so at a true contact
/// the unshrunk solid dips into the object by about that; a fingertip through the object goes
/// far deeper (a probe's thumb, 19 mm into a teapot lid, was reported clear before).
inline constexpr double kContactMarginMm = 3.0;

struct GraspInterference {
  /// Bodies in collision ("hand:<link>", "object"): the hand's self pairs (links at least two
  /// moving joints apart), then each hand link against the object, then each link bearing a
  /// contact against the object, its solids shrunk by kContactMarginMm.
  std::vector<std::pair<std::string, std::string>> pairs;
  std::vector<std::string> contact_links;  ///< checked against the object shrunk, in hand order
  /// Contact links with a solid that cannot be shrunk (a mesh), so not checked against the
  /// object at all. Empty for every bundled hand.
  std::vector<std::string> contact_links_unchecked;
  /// Bodies without collision geometry, so in no checked pair: "hand:<link>" in hand order,
  /// then "object". Empty for every bundled task.
  std::vector<std::string> without_geometry;
  bool refused_overlaps = false;  ///< the solve ran with interference: refuse (its grasp has no pairs)
};

/// The check of one task's grasps: the hand's and the object's collision bodies built once,
/// the object moved to each grasp's pose. Not for concurrent use (one caller at a time).
class GraspInterferenceCheck {
 public:
  /// Throws grammar::SpecError for an unreadable collision mesh.
  explicit GraspInterferenceCheck(const grammar::TaskSpec& task);
  ~GraspInterferenceCheck();
  GraspInterferenceCheck(const GraspInterferenceCheck&) = delete;
  GraspInterferenceCheck& operator=(const GraspInterferenceCheck&) = delete;

  /// False when this build has no collision checker (the planner library, with FCL).
  static bool available();
  /// The overlaps at `config` (its angles, and the object's pose in the palm frame), or
  /// nothing when !available().
  std::optional<GraspInterference> operator()(const compiler::Configuration& config) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// GraspInterferenceCheck(task)(config), for a single grasp.
std::optional<GraspInterference> grasp_interference(const grammar::TaskSpec& task, const compiler::Configuration& config);

}  // namespace taskgrasp::runtime
