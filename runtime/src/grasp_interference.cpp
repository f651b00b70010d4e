#include "taskgrasp/runtime/grasp_interference.h"

#include "taskgrasp/planner/collision_model.h"

#include <set>

namespace taskgrasp::runtime {

struct GraspInterferenceCheck::Impl {
  std::set<std::string> touching;  // links bearing a contact
  std::vector<std::string> contact_links;
  std::vector<std::string> without_geometry;
  planner::CollisionModel model;

  static std::set<std::string> touching_links(const grammar::TaskSpec& task) {
    std::set<std::string> out;
    for (const auto& c : task.contacts)
      for (const auto& p : task.hand.patches)
        if (p.name == c.hand_patch) out.insert(p.link);
    return out;
  }

  explicit Impl(const grammar::TaskSpec& task)
      : touching(touching_links(task)), model(task.hand, task.object, Eigen::Isometry3d::Identity()) {
    std::set<std::string> with_geometry;
    for (const auto& g : task.hand.collision) with_geometry.insert(g.link);
    for (const auto& l : task.hand.links) {
      if (touching.count(l.name)) contact_links.push_back(l.name);
      if (!with_geometry.count(l.name)) without_geometry.push_back("hand:" + l.name);
    }
    if (task.object.collision.empty()) without_geometry.push_back("object");
  }
};

GraspInterferenceCheck::GraspInterferenceCheck(const grammar::TaskSpec& task) : impl_(std::make_unique<Impl>(task)) {}
GraspInterferenceCheck::~GraspInterferenceCheck() = default;

bool GraspInterferenceCheck::available() { return true; }

std::optional<GraspInterference> GraspInterferenceCheck::operator()(const compiler::Configuration& config) const {
  GraspInterference out;
  out.contact_links = impl_->contact_links;
  out.without_geometry = impl_->without_geometry;
  Eigen::Isometry3d object_in_palm = Eigen::Isometry3d::Identity();
  object_in_palm.linear() = config.object_rotation;
  object_in_palm.translation() = config.object_position_mm;
  impl_->model.set_object_pose(object_in_palm);
  planner::Configuration x;
  x.hand_rad = config.angles;
  for (const auto& pair : impl_->model.colliding_pairs(x)) {
    const bool with_object = pair.second == "object";
    if (with_object && impl_->touching.count(pair.first.substr(pair.first.find(':') + 1))) continue;
    out.pairs.emplace_back(pair.first, pair.second);
  }
  return out;
}

std::optional<GraspInterference> grasp_interference(const grammar::TaskSpec& task, const compiler::Configuration& config) {
  return GraspInterferenceCheck(task)(config);
}

}  // namespace taskgrasp::runtime
