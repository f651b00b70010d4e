#include "taskgrasp/compiler/mesh_io.h"

#include "taskgrasp/grammar/expression.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace taskgrasp::compiler {
namespace {

// Why an OFF file CGAL refused is wrong, at its line and column: CGAL says only that it could
// not read it. Nothing when the file is not plain OFF (COFF, NOFF, binary) or no mistake is
// found here (the generic message stands).
std::optional<grammar::SpecError> off_mistake(const std::string& path, const grammar::SourceLocation& included_from) {
  std::ifstream in(path, std::ios::binary);
  const std::string shown = grammar::display_path(path);
  struct Token {
    std::string text;
    int line, column;
  };
  std::vector<std::vector<Token>> lines;  // the tokens of each line that holds any, comments left out
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::vector<Token> tokens;
    for (std::size_t i = 0; i < line.size();) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      const std::size_t start = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (start < i) tokens.push_back({line.substr(start, i - start), number, static_cast<int>(start) + 1});
    }
    if (!tokens.empty()) lines.push_back(std::move(tokens));
  }
  const auto at = [&](const Token& t, const std::string& message) {
    return grammar::SpecError({path, t.line, t.column}, "mesh '" + shown + "': " + message, {included_from});
  };
  if (lines.empty() || lines[0][0].text.rfind("OFF", 0) != 0 || (lines[0][0].text != "OFF" && lines[0].size() > 1)) return std::nullopt;
  // The counts follow "OFF" on its line or on the next.
  std::vector<Token> counts(lines[0].begin() + 1, lines[0].end());
  std::size_t next = 1;
  if (counts.empty() && lines.size() > 1) counts = lines[next++];
  const auto whole = [](const std::string& t) -> std::optional<long> {
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 9) return std::nullopt;
    return std::stol(t);
  };
  if (counts.size() < 2) return at(counts.empty() ? lines[0][0] : counts[0], "the header needs the vertex and face counts after 'OFF'");
  const auto nv = whole(counts[0].text), nf = whole(counts[1].text);
  if (!nv) return at(counts[0], "the vertex count '" + counts[0].text + "' is not a whole number");
  if (!nf) return at(counts[1], "the face count '" + counts[1].text + "' is not a whole number");
  for (long v = 0; v < *nv; ++v, ++next) {
    if (next >= lines.size())
      return at(lines.back().back(), "the file ends after " + std::to_string(v) + " of its " + std::to_string(*nv) + " vertices");
    const auto& row = lines[next];
    if (row.size() < 3) return at(row[0], "vertex " + std::to_string(v) + " needs three coordinates x y z");
    for (int k = 0; k < 3; ++k)
      if (!grammar::parse_number(row[static_cast<std::size_t>(k)].text))
        return at(row[static_cast<std::size_t>(k)], "vertex " + std::to_string(v) + "'s coordinate '" + row[static_cast<std::size_t>(k)].text +
                                                       "' is not a number");
  }
  for (long f = 0; f < *nf; ++f, ++next) {
    if (next >= lines.size())
      return at(lines.back().back(), "the file ends after " + std::to_string(f) + " of its " + std::to_string(*nf) + " faces");
    const auto& row = lines[next];
    const auto n = whole(row[0].text);
    if (!n || *n < 3) return at(row[0], "face " + std::to_string(f) + " must begin with its vertex count, at least 3, not '" + row[0].text + "'");
    if (row.size() < static_cast<std::size_t>(*n) + 1)
      return at(row.back(), "face " + std::to_string(f) + " names " + std::to_string(row.size() - 1) + " of its " + std::to_string(*n) + " vertices");
    for (long k = 1; k <= *n; ++k) {
      const auto& t = row[static_cast<std::size_t>(k)];
      const auto i = whole(t.text);
      if (!i || *i >= *nv)
        return at(t, "face " + std::to_string(f) + " names vertex '" + t.text + "', but the vertices are numbered 0 to " + std::to_string(*nv - 1));
    }
  }
  return std::nullopt;
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, double scale, const grammar::SourceLocation& where) {
  using Point = CGAL::Simple_cartesian<double>::Point_3;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!std::filesystem::is_regular_file(path)) throw grammar::SpecError(where, "no such mesh file '" + grammar::display_path(path) + "'");
  bool ok = false;
  std::string why;
  try {
    ok = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  } catch (const std::exception& e) {
    ok = false;
    why = std::string(": ") + e.what();  // CGAL's reason, e.g. a malformed header
  }
  const std::string shown = grammar::display_path(path);
  // A mistake in an OFF file is told at its line in the file, else at the spec's `mesh:`.
  const auto fail = [&](const std::string& message) {
    if (const auto mistake = off_mistake(path, where)) throw *mistake;
    throw grammar::SpecError(where, message);
  };
  if (!ok) fail("cannot read mesh '" + shown + "' (OFF, OBJ, STL or PLY expected)" + why);
  if (points.empty() || polygons.empty()) fail("mesh '" + shown + "' has no faces");
  TriangleMesh m;
  m.vertices_mm.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3d v(p.x() * scale, p.y() * scale, p.z() * scale);
    if (!v.allFinite()) fail("mesh '" + shown + "' has a non-finite vertex");
    m.vertices_mm.push_back(v);
  }
  for (const auto& poly : polygons) {
    if (poly.size() < 3) fail("mesh '" + shown + "' has a face with fewer than 3 vertices");
    for (std::size_t i : poly)
      if (i >= points.size()) fail("mesh '" + shown + "' has a face index out of range");
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      m.triangles.push_back({static_cast<int>(poly[0]), static_cast<int>(poly[k]), static_cast<int>(poly[k + 1])});
  }
  return m;
}

}  // namespace taskgrasp::compiler
