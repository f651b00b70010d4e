#include "taskgrasp/planner/dependencies.h"

#include <fcl/config.h>
#include <ompl/config.h>

namespace taskgrasp::planner {

std::vector<std::pair<std::string, std::string>> dependency_versions() {
  // Debian's ompl/config.h leaves OMPL_VERSION empty; its three numbers are set.
  const std::string ompl = std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                           std::to_string(OMPL_PATCH_VERSION);
  return {{"ompl", ompl}, {"fcl", FCL_VERSION}};
}

}  // namespace taskgrasp::planner
