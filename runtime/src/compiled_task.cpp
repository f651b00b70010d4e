#include "taskgrasp/runtime/compiled_task.h"

#include "taskgrasp/compiler/mesh_io.h"
#include "taskgrasp/compiler/transforms.h"
#include "taskgrasp/compiler/urdf_import.h"
#include "taskgrasp/runtime/grasp_quality.h"
#include "taskgrasp/runtime/stage.h"

#include "plan_checks.h"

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

namespace {
// Reads every collision mesh of `geometry`; returns their triangles.
int read_meshes(const std::vector<grammar::GeometrySpec>& geometry) {
  int triangles = 0;
  for (const auto& g : geometry)
    if (g.shape == grammar::GeometrySpec::Shape::kMesh)
      triangles += static_cast<int>(compiler::load_mesh(g.mesh_path, g.mesh_scale, g.mesh_location()).triangles.size());
  return triangles;
}
}  // namespace

void check_runnable(const grammar::LoadedSpec& loaded) {
  if (const auto* h = std::get_if<grammar::HandSpec>(&loaded.spec)) read_meshes(h->collision);
  if (const auto* o = std::get_if<grammar::ObjectSpec>(&loaded.spec)) read_meshes(o->collision);
  if (const auto* sc = std::get_if<grammar::SceneSpec>(&loaded.spec)) read_meshes(sc->obstacles);
#ifdef TASKGRASP_HAS_PLANNER
  check_plan_documents(loaded);
#endif
  if (std::holds_alternative<grammar::TaskSpec>(loaded.spec)) {
    const CompiledTask t = compile_task(loaded);
#ifdef TASKGRASP_HAS_PLANNER
    if (has_plan_stage(t.task())) check_plan_inputs(t.task());
#endif
  }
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
  out.mesh_triangles = read_meshes(task.hand.collision) + read_meshes(task.object.collision) +
                       (task.scene ? read_meshes(task.scene->obstacles) : 0);
  compiler::CompiledSystem built = compiler::build_system(task, co);
  check_quality_criteria(task);
  out.links = built.links;
  out.original = co.eliminate_positions ? compiler::eliminate_positions(built.system) : std::move(built.system);
  out.canonical = compiler::to_canonical(out.original);
  return out;
}

}  // namespace taskgrasp::runtime
