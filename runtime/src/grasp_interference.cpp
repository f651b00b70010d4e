#include "taskgrasp/runtime/grasp_interference.h"

#include "taskgrasp/planner/collision_geometry.h"
#include "taskgrasp/planner/collision_model.h"

#include <optional>
#include <set>

namespace taskgrasp::runtime {

namespace {

std::set<std::string> touching_links(const grammar::TaskSpec& task) {
  std::set<std::string> out;
  for (const auto& c : task.contacts)
    if (const grammar::PatchSpec* p = grammar::find_patch(task.hand.patches, c.hand_patch)) out.insert(p->link);
  return out;
}

// The hand with only its contact links' solids, each shrunk by `margin_mm`; the links none of
// whose solids could be shrunk are added to `unchecked`.
grammar::HandSpec contact_links_shrunk(const grammar::HandSpec& hand, const std::set<std::string>& touching, double margin_mm,
                                       std::vector<std::string>& unchecked) {
  grammar::HandSpec out = hand;
  out.collision.clear();
  for (const auto& l : hand.links) {
    if (!touching.count(l.name)) continue;
    bool all = true, any_geometry = false;
    for (const auto& g : hand.collision) {
      if (g.link != l.name) continue;
      any_geometry = true;
      if (const auto s = planner::shrunk(g, margin_mm)) out.collision.push_back(*s);
      else all = false;
    }
    if (any_geometry && !all) unchecked.push_back(l.name);
  }
  return out;
}

}  // namespace

struct GraspInterferenceCheck::Impl {
  std::set<std::string> touching;  // links bearing a contact
  std::vector<std::string> contact_links, contact_links_unchecked;
  std::vector<std::string> without_geometry;
  planner::CollisionModel model;     // every body as it is
  planner::CollisionModel contacts;  // the contact links shrunk, and the object

  explicit Impl(const grammar::TaskSpec& task)
      : touching(touching_links(task)),
        model(task.hand, task.object, Eigen::Isometry3d::Identity()),
        contacts(contact_links_shrunk(task.hand, touching, kContactMarginMm, contact_links_unchecked), task.object,
                 Eigen::Isometry3d::Identity()) {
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
  out.contact_links_unchecked = impl_->contact_links_unchecked;
  out.without_geometry = impl_->without_geometry;
  Eigen::Isometry3d object_in_palm = Eigen::Isometry3d::Identity();
  object_in_palm.linear() = config.object_rotation;
  object_in_palm.translation() = config.object_position_mm;
  impl_->model.set_object_pose(object_in_palm);
  impl_->contacts.set_object_pose(object_in_palm);
  planner::Configuration x;
  x.hand_rad = config.angles;
  const auto in_contact = [&](const std::string& body) { return impl_->touching.count(body.substr(body.find(':') + 1)) > 0; };
  for (const auto& pair : impl_->model.colliding_pairs(x))
    if (pair.second != "object" || !in_contact(pair.first)) out.pairs.emplace_back(pair.first, pair.second);
  // The contact links against the object, their solids shrunk: only a deeper overlap, a
  // fingertip through the object beyond its pad, is one (their own pairs are the first model's).
  for (const auto& pair : impl_->contacts.colliding_pairs(x))
    if (pair.second == "object" && in_contact(pair.first)) out.pairs.emplace_back(pair.first, pair.second);
  return out;
}

std::optional<GraspInterference> grasp_interference(const grammar::TaskSpec& task, const compiler::Configuration& config) {
  return GraspInterferenceCheck(task)(config);
}

}  // namespace taskgrasp::runtime
