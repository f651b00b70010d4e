// The plan stage's configuration (thesis ch.7), emitted by the compiler as YAML.
//
// Arm, hand, scene and object, the hand's joints, and the plan block as the planner runs it:
// its sampling parameters (the task's, else the language's defaults: grammar::PlanBlockSpec),
// the posture set, and the start and goal in radians and millimetres. A change to any of them
// is a line of `taskgrasp diff`.
#pragma once

#include "taskgrasp/grammar/spec.h"

#include <filesystem>
#include <string>

namespace taskgrasp::compiler {

/// The planner configuration as deterministic YAML text, for a file in `artefact_dir`: the
/// files it names (the arm's URDF) are relative to that directory (artefact_path.h).
std::string planner_yaml(const grammar::TaskSpec& task, const std::string& spec_hash,
                         const std::filesystem::path& artefact_dir);

}  // namespace taskgrasp::compiler
