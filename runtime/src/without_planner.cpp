// The collision checks of the solve stage for a build without the planner library (no FCL):
// GraspInterferenceCheck and GraspReachCheck check nothing, and say so (available() false).
#include "taskgrasp/runtime/grasp_interference.h"
#include "taskgrasp/runtime/grasp_reach.h"

namespace taskgrasp::runtime {

struct GraspInterferenceCheck::Impl {};

GraspInterferenceCheck::GraspInterferenceCheck(const grammar::TaskSpec&) {}
GraspInterferenceCheck::~GraspInterferenceCheck() = default;

bool GraspInterferenceCheck::available() { return false; }

std::optional<GraspInterference> GraspInterferenceCheck::operator()(const compiler::Configuration&) const { return std::nullopt; }

std::optional<GraspInterference> grasp_interference(const grammar::TaskSpec&, const compiler::Configuration&) { return std::nullopt; }

struct GraspReachCheck::Impl {};

GraspReachCheck::GraspReachCheck(const grammar::TaskSpec&) {}
GraspReachCheck::~GraspReachCheck() = default;

bool GraspReachCheck::available() { return false; }

std::optional<GraspReach> GraspReachCheck::operator()(const compiler::Configuration&) const { return std::nullopt; }

}  // namespace taskgrasp::runtime
