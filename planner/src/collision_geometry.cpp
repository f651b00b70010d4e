#include "taskgrasp/planner/collision_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <numbers>
#include <utility>
#include <vector>

namespace taskgrasp::planner {
namespace {

using compiler::TriangleMesh;
using grammar::GeometrySpec;
using grammar::SpecError;
constexpr double kPi = std::numbers::pi;

/// A closed solid of revolution about z: `profile` lists (radius, z) bottom to top, first and
/// last radius 0 (the poles). Facets face outwards.
TriangleMesh revolve(const std::vector<std::pair<double, double>>& profile, int segments) {
  TriangleMesh m;
  std::vector<std::vector<int>> rings;
  for (const auto& [r, z] : profile) {
    std::vector<int> ring;
    if (r == 0.0) {
      ring.push_back(static_cast<int>(m.vertices_mm.size()));
      m.vertices_mm.emplace_back(0.0, 0.0, z);
    } else {
      for (int k = 0; k < segments; ++k) {
        const double t = 2 * kPi * k / segments;
        ring.push_back(static_cast<int>(m.vertices_mm.size()));
        m.vertices_mm.emplace_back(r * std::cos(t), r * std::sin(t), z);
      }
    }
    rings.push_back(std::move(ring));
  }
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    const auto& lo = rings[i];
    const auto& hi = rings[i + 1];
    for (int k = 0; k < segments; ++k) {
      const auto k0 = static_cast<std::size_t>(k), k1 = static_cast<std::size_t>((k + 1) % segments);
      if (lo.size() == 1) {
        m.triangles.push_back({lo[0], hi[k1], hi[k0]});
      } else if (hi.size() == 1) {
        m.triangles.push_back({lo[k0], lo[k1], hi[0]});
      } else {
        m.triangles.push_back({lo[k0], lo[k1], hi[k1]});
        m.triangles.push_back({lo[k0], hi[k1], hi[k0]});
      }
    }
  }
  return m;
}

/// Capsule of axis-segment length `length` (0: a sphere), circumscribing.
TriangleMesh capsule(double radius, double length, const TessellationOptions& o) {
  const double r = radius / (std::cos(kPi / o.segments) * std::cos(kPi / (4 * o.cap_rings)));
  std::vector<std::pair<double, double>> prof{{0.0, -length / 2 - r}};
  for (int i = 1; i <= o.cap_rings; ++i) {
    const double phi = -kPi / 2 + (kPi / 2) * i / o.cap_rings;
    prof.emplace_back(r * std::cos(phi), -length / 2 + r * std::sin(phi));
  }
  for (int i = length > 0 ? 0 : 1; i < o.cap_rings; ++i) {
    const double phi = (kPi / 2) * i / o.cap_rings;
    prof.emplace_back(r * std::cos(phi), length / 2 + r * std::sin(phi));
  }
  prof.emplace_back(0.0, length / 2 + r);
  return revolve(prof, o.segments);
}

TriangleMesh cylinder(double radius, double length, const TessellationOptions& o) {
  const double r = radius / std::cos(kPi / o.segments);
  return revolve({{0.0, -length / 2}, {r, -length / 2}, {r, length / 2}, {0.0, length / 2}}, o.segments);
}

TriangleMesh box(const Eigen::Vector3d& size) {
  TriangleMesh m;
  const Eigen::Vector3d h = size / 2;
  for (int i = 0; i < 8; ++i)
    m.vertices_mm.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  // Outward faces, two triangles each: -x, +x, -y, +y, -z, +z.
  const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  return m;
}

TriangleMesh patches(const grammar::ObjectSpec& object, int grid) {
  TriangleMesh m;
  for (const auto& p : object.patches) {
    if (!p.patch.is_surface()) continue;
    const int base = static_cast<int>(m.vertices_mm.size());
    for (int i = 0; i <= grid; ++i)
      for (int j = 0; j <= grid; ++j)
        m.vertices_mm.push_back(p.patch.evaluate(static_cast<double>(i) / grid, static_cast<double>(j) / grid));
    const auto at = [&](int i, int j) { return base + i * (grid + 1) + j; };
    for (int i = 0; i < grid; ++i) {
      for (int j = 0; j < grid; ++j) {
        m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  }
  return m;
}

}  // namespace

std::optional<grammar::GeometrySpec> shrunk(const grammar::GeometrySpec& g, double by_mm) {
  using Shape = grammar::GeometrySpec::Shape;
  grammar::GeometrySpec out = g;
  int dims = 1;  // how many of size_mm's entries are sizes
  switch (g.shape) {
    case Shape::kBox: out.size_mm -= Eigen::Vector3d::Constant(2 * by_mm), dims = 3; break;
    case Shape::kCylinder: out.size_mm -= Eigen::Vector3d(by_mm, 2 * by_mm, 0), dims = 2; break;
    case Shape::kCapsule:
    case Shape::kSphere: out.size_mm[0] -= by_mm; break;
    case Shape::kMesh:
    case Shape::kPatches: return std::nullopt;
  }
  for (int k = 0; k < dims; ++k)
    if (!(out.size_mm[k] > 0)) return std::nullopt;
  return out;
}

std::vector<TriangleMesh> components(const TriangleMesh& mesh) {
  const std::size_t n = mesh.vertices_mm.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto find = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& t : mesh.triangles)
    for (int k = 1; k < 3; ++k) parent[find(static_cast<std::size_t>(t[k]))] = find(static_cast<std::size_t>(t[0]));
  std::map<std::size_t, std::size_t> index_of_root;  // root -> component, in order of first triangle
  std::vector<TriangleMesh> out;
  std::vector<std::map<int, int>> remap;
  for (const auto& t : mesh.triangles) {
    const std::size_t root = find(static_cast<std::size_t>(t[0]));
    auto [it, added] = index_of_root.emplace(root, out.size());
    if (added) {
      out.emplace_back();
      remap.emplace_back();
    }
    TriangleMesh& c = out[it->second];
    std::map<int, int>& r = remap[it->second];
    std::array<int, 3> local{};
    for (int k = 0; k < 3; ++k) {
      auto [v, fresh] = r.emplace(t[static_cast<std::size_t>(k)], static_cast<int>(c.vertices_mm.size()));
      if (fresh) c.vertices_mm.push_back(mesh.vertices_mm[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])]);
      local[static_cast<std::size_t>(k)] = v->second;
    }
    c.triangles.push_back(local);
  }
  return out;
}

bool is_closed_convex(const TriangleMesh& mesh, double tolerance) {
  if (mesh.triangles.size() < 4) return false;
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  if (std::any_of(edges.begin(), edges.end(), [](const auto& e) { return e.second != 2; })) return false;
  Eigen::Vector3d lo = mesh.vertices_mm.front(), hi = lo;
  for (const auto& v : mesh.vertices_mm) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double eps = tolerance * (hi - lo).norm();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_mm[static_cast<std::size_t>(t[0])];
    Eigen::Vector3d n = (mesh.vertices_mm[static_cast<std::size_t>(t[1])] - a).cross(mesh.vertices_mm[static_cast<std::size_t>(t[2])] - a);
    if (n.norm() <= 0.0) continue;  // degenerate facet: no plane
    n.normalize();
    bool above = false, below = false;
    for (const auto& v : mesh.vertices_mm) {
      const double d = n.dot(v - a);
      above = above || d > eps;
      below = below || d < -eps;
    }
    if (above && below) return false;
  }
  return true;
}

std::optional<std::vector<ConvexSolid>> convex_solids(const GeometrySpec& g) {
  ConvexSolid s;
  s.size_mm = g.size_mm;
  s.pose.linear() = g.pose.rotation;
  s.pose.translation() = g.pose.position_mm;
  switch (g.shape) {
    case GeometrySpec::Shape::kBox: s.kind = ConvexSolid::Kind::kBox; return std::vector{s};
    case GeometrySpec::Shape::kCylinder: s.kind = ConvexSolid::Kind::kCylinder; return std::vector{s};
    case GeometrySpec::Shape::kCapsule: s.kind = ConvexSolid::Kind::kCapsule; return std::vector{s};
    case GeometrySpec::Shape::kSphere: s.kind = ConvexSolid::Kind::kSphere; return std::vector{s};
    case GeometrySpec::Shape::kPatches: return std::nullopt;
    case GeometrySpec::Shape::kMesh: break;
  }
  std::vector<ConvexSolid> out;
  for (auto& c : components(tessellate(g))) {
    if (!is_closed_convex(c)) return std::nullopt;
    ConvexSolid p;
    p.kind = ConvexSolid::Kind::kPolytope;
    p.polytope = std::move(c);
    out.push_back(std::move(p));
  }
  if (out.empty()) return std::nullopt;
  return out;
}

void append(TriangleMesh& into, const TriangleMesh& part) {
  const int base = static_cast<int>(into.vertices_mm.size());
  into.vertices_mm.insert(into.vertices_mm.end(), part.vertices_mm.begin(), part.vertices_mm.end());
  for (const auto& t : part.triangles) into.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

TriangleMesh tessellate(const GeometrySpec& g, const grammar::ObjectSpec* owner, const TessellationOptions& options) {
  TriangleMesh m;
  switch (g.shape) {
    case GeometrySpec::Shape::kMesh: m = compiler::load_mesh(g.mesh_path, g.mesh_scale, g.mesh_location()); break;
    case GeometrySpec::Shape::kBox: m = box(g.size_mm); break;
    case GeometrySpec::Shape::kCylinder: m = cylinder(g.size_mm[0], g.size_mm[1], options); break;
    case GeometrySpec::Shape::kCapsule: m = capsule(g.size_mm[0], g.size_mm[1], options); break;
    case GeometrySpec::Shape::kSphere: m = capsule(g.size_mm[0], 0.0, options); break;
    case GeometrySpec::Shape::kPatches:
      if (!owner) throw SpecError(g.where, "'patches: true' geometry needs the object whose patches it means");
      m = patches(*owner, options.patch_grid);
      break;
  }
  for (auto& v : m.vertices_mm) v = g.pose.rotation * v + g.pose.position_mm;
  return m;
}

}  // namespace taskgrasp::planner
