#include "taskgrasp/runtime/grasp_interference.h"

#include "taskgrasp/planner/collision_model.h"

#include <algorithm>
#include <set>

namespace taskgrasp::runtime {

std::optional<GraspInterference> grasp_interference(const grammar::TaskSpec& task, const compiler::Configuration& config) {
  GraspInterference out;
  std::set<std::string> touching;
  for (const auto& c : task.contacts)
    for (const auto& p : task.hand.patches)
      if (p.name == c.hand_patch) touching.insert(p.link);
  for (const auto& l : task.hand.links)
    if (touching.count(l.name)) out.contact_links.push_back(l.name);

  Eigen::Isometry3d object_in_palm = Eigen::Isometry3d::Identity();
  object_in_palm.linear() = config.object_rotation;
  object_in_palm.translation() = config.object_position_mm;
  const planner::CollisionModel model(task.hand, task.object, object_in_palm);
  planner::Configuration x;
  x.hand_rad = config.angles;
  for (const auto& pair : model.colliding_pairs(x)) {
    const bool with_object = pair.second == "object";
    if (with_object && touching.count(pair.first.substr(pair.first.find(':') + 1))) continue;
    out.pairs.emplace_back(pair.first, pair.second);
  }
  return out;
}

}  // namespace taskgrasp::runtime
