#include "taskgrasp/solver/dependencies.h"

#include <coin/ClpConfig.h>

namespace taskgrasp::solver {

std::vector<std::pair<std::string, std::string>> dependency_versions() { return {{"clp", CLP_VERSION}}; }

}  // namespace taskgrasp::solver
