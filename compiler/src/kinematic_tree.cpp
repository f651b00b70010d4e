#include "taskgrasp/compiler/kinematic_tree.h"

#include <algorithm>

namespace taskgrasp::compiler {

KinematicTree::KinematicTree(const grammar::HandSpec& hand) : angles_(angle_names(hand)) {
  links_.push_back(hand.root);
  // Joints may be listed in any order: sweep until every reachable child is placed (the
  // placement order forward_kinematics has always used).
  for (bool progress = true; progress;) {
    progress = false;
    for (const auto& j : hand.joints) {
      if (link_index(j.child) >= 0) continue;
      const int parent = link_index(j.parent);
      if (parent < 0) continue;
      links_.push_back(j.child);
      Step s{j.type, j.point_mm, j.axis_parent, j.axis_child, j.reference, parent, static_cast<int>(links_.size()) - 1, -1, -1};
      if (!j.angles.empty()) s.angle0 = angle_index(j.angles[0].name);
      if (j.angles.size() > 1) s.angle1 = angle_index(j.angles[1].name);
      steps_.push_back(s);
      progress = true;
    }
  }
  for (const auto& c : hand.couplings) {
    const int follower = angle_index(c.follower);
    if (follower >= 0) couplings_.push_back({follower, angle_index(c.leader), c.ratio, c.offset});
  }
}

int KinematicTree::link_index(std::string_view link) const {
  const auto it = std::find(links_.begin(), links_.end(), link);
  return it == links_.end() ? -1 : static_cast<int>(it - links_.begin());
}

int KinematicTree::angle_index(std::string_view angle) const {
  const auto it = std::find(angles_.begin(), angles_.end(), angle);
  return it == angles_.end() ? -1 : static_cast<int>(it - angles_.begin());
}

void KinematicTree::apply_couplings(std::vector<double>& angles) const {
  for (const Coupling& c : couplings_)
    angles[static_cast<std::size_t>(c.follower)] = c.ratio * (c.leader < 0 ? 0.0 : angles[static_cast<std::size_t>(c.leader)]) + c.offset;
}

void KinematicTree::link_poses(const std::vector<double>& angles, std::vector<LinkPose>& out) const {
  using grammar::JointType;
  out.assign(links_.size(), LinkPose{});
  const auto angle = [&](int i) { return i < 0 ? 0.0 : angles[static_cast<std::size_t>(i)]; };
  for (const Step& s : steps_) {
    const LinkPose& p = out[static_cast<std::size_t>(s.parent)];
    LinkPose& c = out[static_cast<std::size_t>(s.child)];
    c.position_mm = p.position_mm + p.rotation * s.point_mm;
    switch (s.type) {
      case JointType::kRevolute:
        c.rotation = p.rotation * axis_rotation(s.axis_parent, angle(s.angle0)) * s.reference;
        break;
      case JointType::kUniversal:
        c.rotation = p.rotation * axis_rotation(s.axis_parent, angle(s.angle0)) * s.reference * axis_rotation(s.axis_child, angle(s.angle1));
        break;
      case JointType::kPrismatic:
        c.rotation = p.rotation * s.reference;
        c.position_mm += p.rotation * (angle(s.angle0) * s.axis_parent);
        break;
      case JointType::kFixed:
        c.rotation = p.rotation * s.reference;
        break;
    }
  }
}

}  // namespace taskgrasp::compiler
