// Collision meshes from OFF, OBJ, STL or PLY files, read with CGAL's polygon-soup IO.
//
// Kept in its own library (taskgrasp::mesh) because CGAL is heavy to compile and adds
// -frounding-math to its users; nothing else includes CGAL.
#pragma once

#include "taskgrasp/grammar/diagnostics.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace taskgrasp::compiler {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_mm;
  std::vector<std::array<int, 3>> triangles;  ///< polygons are fanned into triangles
};

/// Reads a mesh and scales it to mm. Unreadable, empty or malformed files (indices out of
/// range, non-finite coordinates) throw grammar::SpecError at `where`.
TriangleMesh load_mesh(const std::string& path, double scale, const grammar::SourceLocation& where);

}  // namespace taskgrasp::compiler
