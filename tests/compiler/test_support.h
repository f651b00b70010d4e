// Shared helpers for compiler tests: loading shipped specs and planting objects so that
// given hand contacts hold exactly.
#pragma once

#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/grammar/loader.h"

#include <string>
#include <vector>

namespace taskgrasp::testing {

inline std::string source_path(const std::string& rel) { return std::string(TASKGRASP_SOURCE_DIR) + "/" + rel; }

grammar::HandSpec load_hand(const std::string& rel);

/// A task on `hand` whose object has one small planar patch per hand patch in `patches`,
/// placed (object frame = palm frame) so that each hand patch touches it at (u, v) = (0.4, 0.6)
/// with opposite normals, for the given joint angles. `config` receives the matching
/// configuration.
grammar::TaskSpec planted_task(const grammar::HandSpec& hand, const std::vector<std::string>& patches,
                               const std::map<std::string, double>& angles, compiler::Configuration& config);

}  // namespace taskgrasp::testing
