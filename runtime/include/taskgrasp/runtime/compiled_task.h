// The compiled task: the immutable model every stage reads (Pinocchio's Model, not its Data).
//
// Built once from a loaded spec: the original and canonical equation systems of thesis ch.3.
// Stages never modify it; each run's state lives in the stage.
#pragma once

#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/compiler/system.h"
#include "taskgrasp/grammar/loader.h"

#include <string>

namespace taskgrasp::runtime {

struct CompiledTask {
  grammar::LoadedSpec loaded;
  const grammar::TaskSpec& task() const { return std::get<grammar::TaskSpec>(loaded.spec); }
  compiler::System original;
  compiler::System canonical;
  std::vector<std::string> links;  ///< hand links in the system
  int mesh_triangles = 0;          ///< triangles in all collision meshes (each one was read)
};

/// Loading options with the URDF importer wired in.
grammar::LoadOptions default_load_options(std::vector<std::filesystem::path> include_dirs = {});

/// Compiles a loaded spec, which must be a task.
CompiledTask compile_task(grammar::LoadedSpec loaded);

/// Loads a spec file and compiles it (compile_task).
CompiledTask compile_task_file(const std::filesystem::path& spec, const grammar::LoadOptions& options);

/// The tool's version string.
std::string tool_version();

}  // namespace taskgrasp::runtime
