#include "taskgrasp/compiler/mesh_io.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <filesystem>

namespace taskgrasp::compiler {

TriangleMesh load_mesh(const std::string& path, double scale, const grammar::SourceLocation& where) {
  using Point = CGAL::Simple_cartesian<double>::Point_3;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!std::filesystem::is_regular_file(path)) throw grammar::SpecError(where, "no such mesh file '" + path + "'");
  bool ok = false;
  std::string why;
  try {
    ok = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  } catch (const std::exception& e) {
    ok = false;
    why = std::string(": ") + e.what();  // CGAL's reason, e.g. a malformed header
  }
  if (!ok) throw grammar::SpecError(where, "cannot read mesh '" + path + "' (OFF, OBJ, STL or PLY expected)" + why);
  if (points.empty() || polygons.empty()) throw grammar::SpecError(where, "mesh '" + path + "' has no faces");
  TriangleMesh m;
  m.vertices_mm.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3d v(p.x() * scale, p.y() * scale, p.z() * scale);
    if (!v.allFinite()) throw grammar::SpecError(where, "mesh '" + path + "' has a non-finite vertex");
    m.vertices_mm.push_back(v);
  }
  for (const auto& poly : polygons) {
    if (poly.size() < 3) throw grammar::SpecError(where, "mesh '" + path + "' has a face with fewer than 3 vertices");
    for (std::size_t i : poly)
      if (i >= points.size()) throw grammar::SpecError(where, "mesh '" + path + "' has a face index out of range");
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      m.triangles.push_back({static_cast<int>(poly[0]), static_cast<int>(poly[k]), static_cast<int>(poly[k + 1])});
  }
  return m;
}

}  // namespace taskgrasp::compiler
