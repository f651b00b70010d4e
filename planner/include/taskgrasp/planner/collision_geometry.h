// Collision geometry of specs as triangle meshes, for FCL's BVH models.
//
// FCL 0.7 computes mesh-mesh distances only between RSS-type bounding-volume hierarchies, and
// primitive-vs-mesh support is uneven across its narrow phases; so the planner turns every
// shape into one kind of body, a triangle mesh in an OBBRSS hierarchy. Boxes are exact;
// cylinders, capsules and spheres are polyhedra whose vertices sit outside the ideal surface by
// 1/cos of half the angular step, so every facet lies outside the ideal solid (they never
// under-approximate); mesh files are read with compiler::load_mesh; `patches: true` tessellates
// the owning object's Bézier patches on a grid (a surface, not a solid).
#pragma once

#include "taskgrasp/compiler/mesh_io.h"
#include "taskgrasp/grammar/spec.h"

namespace taskgrasp::planner {

struct TessellationOptions {
  int segments = 24;    ///< around the axis of cylinders, capsules and spheres
  int cap_rings = 6;    ///< latitude steps per hemisphere (capsules, spheres)
  int patch_grid = 8;   ///< grid cells per parameter for `patches: true`
};

/// The shape as a triangle mesh in its owner's frame (link, object or world), its pose applied.
/// `owner` supplies the patches for Shape::kPatches (ignored otherwise; required then).
compiler::TriangleMesh tessellate(const grammar::GeometrySpec& geometry, const grammar::ObjectSpec* owner = nullptr,
                                  const TessellationOptions& options = {});

/// Appends `part` to `into` (indices shifted).
void append(compiler::TriangleMesh& into, const compiler::TriangleMesh& part);

}  // namespace taskgrasp::planner
