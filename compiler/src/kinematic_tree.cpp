#include "taskgrasp/compiler/kinematic_tree.h"


namespace taskgrasp::compiler {

KinematicTree::KinematicTree(const grammar::HandSpec& hand) : angles_(angle_names(hand)) {
  for (std::size_t i = 0; i < angles_.size(); ++i) angle_of_.emplace(angles_[i], static_cast<int>(i));
  links_.push_back(hand.root);
  link_of_.emplace(hand.root, 0);
  // Joints may be listed in any order: sweep until every reachable child is placed (the
  // placement order forward_kinematics has always used).
  for (bool progress = true; progress;) {
    progress = false;
    for (const auto& j : hand.joints) {
      if (link_index(j.child) >= 0) continue;
      const int parent = link_index(j.parent);
      if (parent < 0) continue;
      links_.push_back(j.child);
      link_of_.emplace(j.child, static_cast<int>(links_.size()) - 1);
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
  const auto it = link_of_.find(link);
  return it == link_of_.end() ? -1 : it->second;
}

int KinematicTree::angle_index(std::string_view angle) const {
  const auto it = angle_of_.find(angle);
  return it == angle_of_.end() ? -1 : it->second;
}

void KinematicTree::apply_couplings(std::vector<double>& angles) const {
  for (const Coupling& c : couplings_)
    angles[static_cast<std::size_t>(c.follower)] = c.ratio * (c.leader < 0 ? 0.0 : angles[static_cast<std::size_t>(c.leader)]) + c.offset;
}

void KinematicTree::link_poses(const std::map<std::string, double>& angles, std::vector<LinkPose>& out) const {
  std::vector<double> values(angles_.size(), 0.0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto it = angles.find(angles_[i]);
    if (it != angles.end()) values[i] = it->second;
  }
  link_poses(values, out);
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
