// Local grasp search in minimal coordinates: joint angles, the object's pose and the contact
// parameters, instead of the ~250-800 variables of the equation system.
//
// Why: projected Levenberg-Marquardt on the full system (newton.h) converges from points near
// the solution set, but from a random posture it must move hundreds of coupled rotation-matrix
// entries at once while staying inside the joint-limit ranges, and it stalls (measured: 0 of
// 300 random forward-kinematics starts converged on scalpel/upholding). In minimal coordinates
// every iterate satisfies the kinematic equations exactly, and only the contact conditions
// remain: per contact, the hand point equals the object point (3 residuals, mm) and, when both
// patches are surfaces, the unit normals are opposite (3 residuals, weighted so that 1 rad of
// misalignment weighs as much as `normal_weight_mm`). That is a system of a few dozen
// unknowns, solved by bounded Levenberg-Marquardt (joint limits and the box's parameter ranges
// as bounds, projected steps) with a forward-difference Jacobian.
//
// The result is only a candidate: the caller turns it into a point of the original system
// (compiler::values_at), polishes it there and re-verifies it (check_grasp, certify). Nothing
// here is used to discard anything, so it cannot compromise completeness.
#pragma once

#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/compiler/kinematic_tree.h"
#include "taskgrasp/grammar/spec.h"
#include "taskgrasp/solver/deadline.h"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace taskgrasp::solver {

struct PostureSearchOptions {
  int max_iterations = 200;
  /// Converged when every gap is below this (mm) and every misalignment 1 + n_h.n_o below its square.
  double tolerance_mm = 1e-9;
  double normal_weight_mm = 50.0;
};

/// Bounds of one search: joint angles (full names; absent = the spec's limits) and per contact
/// the ranges of (u, v, s, t) (absent = [0, 1]).
struct PostureBounds {
  std::map<std::string, std::array<double, 2>> angles;
  std::map<std::string, std::array<std::array<double, 2>, 4>> params;
};

struct PostureResult {
  compiler::Configuration config;
  double max_gap_mm = 0.0;
  double max_misalignment = 0.0;  ///< max over contacts of 1 + n_h . n_o
  int iterations = 0;
  bool converged = false;
  bool interrupted = false;  ///< stopped by the deadline
};

class PostureSearch {
 public:
  explicit PostureSearch(const grammar::TaskSpec& task, PostureSearchOptions options = {});

  /// One bounded LM run from a random start drawn from `seed` within `bounds`. The run stops
  /// (unconverged, unless it already was) at the first iteration that finds `deadline` passed.
  PostureResult solve(const PostureBounds& bounds, std::uint64_t seed, const Deadline& deadline = {}) const;
  /// One bounded LM run from the given start (its angles and contact parameters are clamped).
  PostureResult solve_from(compiler::Configuration start, const PostureBounds& bounds, const Deadline& deadline = {}) const;

  /// The angles that move a contacted link and are not coupling followers: the search's unknowns.
  const std::vector<std::string>& free_angles() const { return free_angles_; }

 private:
  void residual(const std::vector<double>& x, const compiler::Configuration& base, std::vector<double>& r) const;
  compiler::Configuration configuration(const std::vector<double>& x, const compiler::Configuration& base) const;

  const grammar::TaskSpec* task_;
  compiler::KinematicTree tree_;  ///< the hand's, for residual()'s link poses
  PostureSearchOptions options_;
  std::vector<std::string> free_angles_;
  std::vector<std::array<double, 2>> angle_limits_;
  struct ContactRef {
    const grammar::PatchSpec* hand = nullptr;
    grammar::BezierPatch object;  ///< restricted to the contact's region
    std::string name;
    bool aligned = false;  ///< both surfaces: normals must be opposite
    std::size_t link = 0;  ///< the hand patch's link in tree_.links()
  };
  std::vector<ContactRef> contacts_;
};

}  // namespace taskgrasp::solver
