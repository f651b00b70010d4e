// GraspInterferenceCheck for a build without the planner library (no FCL): nothing is checked.
#include "taskgrasp/runtime/grasp_interference.h"

namespace taskgrasp::runtime {

struct GraspInterferenceCheck::Impl {};

GraspInterferenceCheck::GraspInterferenceCheck(const grammar::TaskSpec&) {}
GraspInterferenceCheck::~GraspInterferenceCheck() = default;

bool GraspInterferenceCheck::available() { return false; }

std::optional<GraspInterference> GraspInterferenceCheck::operator()(const compiler::Configuration&) const { return std::nullopt; }

std::optional<GraspInterference> grasp_interference(const grammar::TaskSpec&, const compiler::Configuration&) { return std::nullopt; }

}  // namespace taskgrasp::runtime
