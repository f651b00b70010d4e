// The versions of the libraries the planner was compiled against (OMPL, FCL), for run
// manifests: the plan stage's paths depend on OMPL's nearest neighbours and simplifier and on
// FCL's collision tests, so path.json's manifest names both.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace taskgrasp::planner {

/// (library, version) pairs, e.g. ("ompl", "1.5.2"), in a fixed order.
std::vector<std::pair<std::string, std::string>> dependency_versions();

}  // namespace taskgrasp::planner
