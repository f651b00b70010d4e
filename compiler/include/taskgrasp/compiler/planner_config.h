// The stages' configuration, emitted by the compiler as YAML (planner.yaml).
//
// What each stage runs with, defaults filled in: the solve block (thesis §3.3), the quality
// block (ch.4), and for an approach task the arm, hand, scene and object, the hand's joints,
// and the plan block as the planner runs it (ch.7): its sampling parameters (the task's, else
// the language's defaults: grammar::PlanBlockSpec), the posture set, and the start and goal
// in radians and millimetres. The settings are the ones the stages read (StageSettings), with
// the command line's values over the blocks', so the file and the run cannot disagree. A
// change to any of them is a line of `taskgrasp diff`.
#pragma once

#include "taskgrasp/grammar/spec.h"

#include <filesystem>
#include <optional>
#include <string>

namespace taskgrasp::compiler {

/// The settings each stage runs with.
struct StageSettings {
  bool solve_runs = true;          ///< false when the plan block gives its goal (solve is skipped)
  grammar::SolveBlockSpec solve;   ///< the solve block's, else the defaults
  bool plan_runs = false;          ///< the task has an arm, a scene and a plan block
  grammar::PlanBlockSpec plan;     ///< the plan block's (meaningful when it exists)
};

/// The settings as the task's blocks give them, before any command line.
StageSettings stage_settings(const grammar::TaskSpec& task);

/// The configuration as deterministic YAML text, for a file in `artefact_dir`: the files it
/// names (the arm's URDF, the posture set) are relative to that directory (artefact_path.h).
std::string planner_yaml(const grammar::TaskSpec& task, const std::string& spec_hash,
                         const std::filesystem::path& artefact_dir, const StageSettings& settings);

}  // namespace taskgrasp::compiler
