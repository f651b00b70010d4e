// Collision geometry of specs, in two forms for FCL:
//  - triangle meshes (tessellate), for OBBRSS bounding-volume hierarchies: every shape becomes
//    one kind of body, which FCL 0.7 can measure distances between (mesh-mesh distances need
//    RSS-type hierarchies). Boxes are exact; cylinders, capsules and spheres are polyhedra whose
//    vertices sit outside the ideal surface by 1/cos of half the angular step, so every facet
//    lies outside the ideal solid (they never under-approximate); mesh files are read with
//    compiler::load_mesh; `patches: true` tessellates the owning object's Bézier patches on a
//    grid (a surface, not a solid).
//  - convex solids (convex_solids), for the collision test: the primitives exactly, and a mesh
//    file as its connected components when each is a closed convex polyhedron (the TX90's link
//    envelopes are). Testing two convex solids (GJK) costs about a microsecond and does not
//    grow as the bodies come close, where a mesh-mesh traversal descends to the triangles: the
//    TX90's upper arm and forearm envelopes took 60 us a test as meshes, 2 us as polytopes.
//    It also sees a solid wholly inside another, which crossing triangles do not.
#pragma once

#include "taskgrasp/compiler/mesh_io.h"
#include "taskgrasp/grammar/spec.h"

#include <Eigen/Geometry>

#include <optional>
#include <vector>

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

/// A convex solid in its owner's frame: a primitive (sizes as GeometrySpec::size_mm, centred on
/// `pose`, axis z for cylinders and capsules) or a closed convex polytope (`polytope`, in the
/// owner's frame; `pose` is then the identity).
struct ConvexSolid {
  enum class Kind { kBox, kCylinder, kCapsule, kSphere, kPolytope };
  Kind kind = Kind::kBox;
  Eigen::Vector3d size_mm = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  compiler::TriangleMesh polytope;
};

/// The geometry as a union of convex solids, or nothing when it is not one: `patches: true`
/// (a surface), or a mesh with a component that is open or not convex (within 1e-6 of its
/// size). Mesh files are read as tessellate() reads them.
std::optional<std::vector<ConvexSolid>> convex_solids(const grammar::GeometrySpec& geometry);

/// `geometry` shrunk by `by_mm` on every side: a box's edges by 2 by_mm, a cylinder's radius by
/// by_mm and its length by 2 by_mm, a capsule's or a sphere's radius by by_mm (a capsule's ends
/// are hemispheres of its radius). Nothing for a mesh or patches, which are not offset inwards
/// here, or for a solid that would vanish. For tests that allow a touch and a little more: a
/// contact pad on the object, an object resting on a table.
std::optional<grammar::GeometrySpec> shrunk(const grammar::GeometrySpec& geometry, double by_mm);
/// The connected components of a mesh (triangles sharing a vertex), each with its own vertices.
std::vector<compiler::TriangleMesh> components(const compiler::TriangleMesh& mesh);
/// Is the mesh a closed (every edge in exactly two triangles) convex polyhedron, within
/// `tolerance` (relative to its bounding-box diagonal)?
bool is_closed_convex(const compiler::TriangleMesh& mesh, double tolerance = 1e-6);

/// Appends `part` to `into` (indices shifted).
void append(compiler::TriangleMesh& into, const compiler::TriangleMesh& part);

}  // namespace taskgrasp::planner
