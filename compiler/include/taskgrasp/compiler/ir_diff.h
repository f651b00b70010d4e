// Semantic diff of two equation systems: which variables and equations were added, removed or
// changed (by name and tag, not by line position), and which ranges moved. The spec hash and the
// tool version are provenance, not semantics, and are ignored.
#pragma once

#include "taskgrasp/compiler/system.h"

#include <string>
#include <vector>

namespace taskgrasp::compiler {

struct SystemDiff {
  std::vector<std::string> lines;  ///< "+ var ...", "- eq ...", "~ var x: [a, b] -> [c, d]", ...
  int added = 0, removed = 0, changed = 0;
  bool equal() const { return lines.empty(); }
};

SystemDiff diff_systems(const System& before, const System& after);

}  // namespace taskgrasp::compiler
