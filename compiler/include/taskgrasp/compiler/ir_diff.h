// Semantic diff of two equation systems: which variables and equations were added, removed or
// changed (by name and tag, not by line position), and which ranges moved. The spec hash and the
// tool version are provenance, not semantics, and are ignored. A line diff for the artefacts
// that are plain text (the planner configuration).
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

struct DiffOptions {
  /// Relative tolerance: ranges and polynomial coefficients that differ by at most this much
  /// (relative to 1 or to the largest coefficient of the equation) are the same, and terms
  /// that small are absent. 0: exact (the default). For rounding noise, e.g. a hand imported
  /// from URDF in metres against the same hand written in millimetres.
  double tolerance = 0.0;
};

SystemDiff diff_systems(const System& before, const System& after, const DiffOptions& options = {});

/// Line diff of two texts (a longest common subsequence of lines): "- LABEL (SECTION): line"
/// for each line only `before` has, "+ LABEL (SECTION): line" for each only `after` has, in
/// order, SECTION being the key of the last unindented line (YAML's top-level key); lines for
/// which `ignore` is true are left out first. A run of removals followed by as many additions
/// counts as that many changed. With `tolerance`, lines that differ only in numbers that close
/// (relative) are the same.
SystemDiff diff_lines(const std::string& label, const std::string& before, const std::string& after,
                      bool (*ignore)(const std::string& line) = nullptr, double tolerance = 0.0);

}  // namespace taskgrasp::compiler
