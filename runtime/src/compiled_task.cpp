#include "taskgrasp/runtime/compiled_task.h"

#include "taskgrasp/compiler/mesh_io.h"
#include "taskgrasp/compiler/transforms.h"
#include "taskgrasp/compiler/urdf_import.h"

namespace taskgrasp::runtime {

std::string tool_version() { return TASKGRASP_VERSION; }

grammar::LoadOptions default_load_options(std::vector<std::filesystem::path> include_dirs) {
  grammar::LoadOptions o;
  o.include_dirs = std::move(include_dirs);
  o.urdf_importer = compiler::import_urdf_hand;
  return o;
}

CompiledTask compile_task_file(const std::filesystem::path& spec, const grammar::LoadOptions& options) {
  return compile_task(grammar::load_spec_file(spec, options));
}

CompiledTask compile_task(grammar::LoadedSpec loaded) {
  CompiledTask out{std::move(loaded), {}, {}, {}, 0};
  if (!std::holds_alternative<grammar::TaskSpec>(out.loaded.spec))
    throw grammar::SpecError({out.loaded.files.front(), 1, 1},
                             "expected a task document, found kind '" + grammar::kind_of(out.loaded.spec) + "'");
  const grammar::TaskSpec& task = out.task();
  compiler::CompileOptions co;
  co.tool_version = tool_version();
  co.spec_hash = out.loaded.content_hash;
  if (const auto* solve = task.stage("solve"); solve && solve->solve) co.eliminate_positions = solve->solve->eliminate_positions;
  // Every collision mesh must be readable now, not when a later stage first needs it.
  auto check_meshes = [&](const std::vector<grammar::GeometrySpec>& geometry) {
    for (const auto& g : geometry)
      if (g.shape == grammar::GeometrySpec::Shape::kMesh) {
        const auto mesh = compiler::load_mesh(g.mesh_path, g.mesh_scale, g.where);
        out.mesh_triangles += static_cast<int>(mesh.triangles.size());
      }
  };
  check_meshes(task.hand.collision);
  check_meshes(task.object.collision);
  if (task.scene) check_meshes(task.scene->obstacles);
  compiler::CompiledSystem built = compiler::build_system(task, co);
  out.links = built.links;
  out.original = co.eliminate_positions ? compiler::eliminate_positions(built.system) : std::move(built.system);
  out.canonical = compiler::to_canonical(out.original);
  return out;
}

}  // namespace taskgrasp::runtime
