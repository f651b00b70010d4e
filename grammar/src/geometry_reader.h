// Internal: the geometry the documents are built of: poses, contact patches and collision shapes.
//
// Hands and objects both carry Bezier contact patches and collision geometry; scenes carry
// obstacles, and arms, scenes and a task's plan block carry poses. Their readers live here, once,
// with the check (a warning) that a patch's normal points out of its body.
#pragma once

#include "reader.h"

#include <string>
#include <vector>

namespace taskgrasp::grammar::detail {

/// A pose: `position` (lengths) and `rpy` or `rotation` (three rows), not both.
Pose read_pose(const Value& v, ReadContext& ctx, const std::string& what);
/// A Bezier contact patch (or curve); `on_hand`: it names its link, an object's does not.
PatchSpec read_patch(const Value& v, ReadContext& ctx, bool on_hand);
/// A collision geometry: exactly one shape; `on_links`: a hand's or arm's, which names its link.
GeometrySpec read_geometry(const Value& v, ReadContext& ctx, bool on_links);
/// Warns of each patch whose normal points into its own body's collision primitives.
void warn_inward_normals(const std::vector<PatchSpec>& patches, const std::vector<GeometrySpec>& collision, ReadContext& ctx);

}  // namespace taskgrasp::grammar::detail
