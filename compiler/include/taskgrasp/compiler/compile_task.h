// Compiling a task spec into the polynomial system of thesis §3.2 (Eqs. 3.4-3.25).
//
// build_system() writes, for the links on the kinematic loops the contacts close (fingers in
// no loop are dropped, §3.4.2): the rotation-matrix constraints per link (3.4-3.7), the joint
// assembly per joint (3.8-3.11), joint limits via cosines (3.12-3.14), couplings as equal
// sines and cosines (§3.4.1), and per contact the coincidence of points and opposition of
// normals on the two Bézier patches (3.15-3.25). The palm frame is the absolute frame.
// Given a Configuration, it also returns the value of every variable at it, so that tests
// and the solver can check residuals on exactly the equations written.
#pragma once

#include "taskgrasp/compiler/system.h"
#include "taskgrasp/grammar/spec.h"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace taskgrasp::compiler {

struct CompileOptions {
  std::string tool_version;
  std::string spec_hash;
  /// Replace the link positions r_l by loop-closure equations (§3.2.5).
  bool eliminate_positions = false;
};

/// A hand-object configuration: joint angles, the object's pose in the palm frame and the
/// patch parameters (u, v, s, t) of each contact (by contact name, "<hand>~<object>").
struct Configuration {
  std::map<std::string, double> angles;
  Eigen::Matrix3d object_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d object_position_mm = Eigen::Vector3d::Zero();
  std::map<std::string, std::array<double, 4>> contact_params;
};

struct CompiledSystem {
  System system;
  /// Values of every variable at the configuration, when one was given.
  std::optional<std::vector<double>> point;
  std::vector<std::string> links;  ///< hand links in the system (the palm excluded), in hand order
};

/// The original system of §3.2.5. Throws grammar::SpecError for what the formulation cannot
/// express (e.g. a coupling ratio other than +-1), at the offending spec location.
CompiledSystem build_system(const grammar::TaskSpec& task, const CompileOptions& options,
                            const Configuration* at = nullptr);

/// Variable values at a configuration for a system built from the same task (same names).
std::vector<double> values_at(const grammar::TaskSpec& task, const CompileOptions& options, const Configuration& at);

/// The name used for the object link's pose variables.
inline constexpr const char* kObjectLink = "object";

}  // namespace taskgrasp::compiler
