// The versions of the libraries the solver was compiled against (COIN-OR CLP), for run
// manifests: an artefact says what produced it, so that a changed diff in CI can be traced to
// a library upgrade rather than to the spec.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace taskgrasp::solver {

/// (library, version) pairs, e.g. ("clp", "1.17.6"), in a fixed order.
std::vector<std::pair<std::string, std::string>> dependency_versions();

}  // namespace taskgrasp::solver
