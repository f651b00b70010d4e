// grasp_interference for a build without the planner library (no FCL): nothing is checked.
#include "taskgrasp/runtime/grasp_interference.h"

namespace taskgrasp::runtime {

std::optional<GraspInterference> grasp_interference(const grammar::TaskSpec&, const compiler::Configuration&) { return std::nullopt; }

}  // namespace taskgrasp::runtime
