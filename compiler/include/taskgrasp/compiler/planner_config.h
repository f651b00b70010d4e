// The plan stage's configuration (thesis ch.7), emitted by the compiler as YAML.
//
// Arm, hand, scene and object, the hand's joints, and the principal-motion and sampling
// parameters with thesis Table 7.1 as defaults (rho_a = 0.001, K = 10, N = 1000, n_a = n_h = 10),
// overridden by the task's `stages.plan` block.
#pragma once

#include "taskgrasp/grammar/spec.h"

#include <filesystem>
#include <map>
#include <string>

namespace taskgrasp::compiler {

/// Table 7.1 defaults, by parameter name.
const std::map<std::string, std::string>& planner_defaults();

/// The planner configuration as deterministic YAML text, for a file in `artefact_dir`: the
/// files it names (the arm's URDF) are relative to that directory (artefact_path.h).
std::string planner_yaml(const grammar::TaskSpec& task, const std::string& spec_hash,
                         const std::filesystem::path& artefact_dir);

}  // namespace taskgrasp::compiler
