#include "taskgrasp/compiler/kinematics.h"

#include <Eigen/Geometry>

#include <numbers>
#include <random>

namespace taskgrasp::compiler {

Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

std::vector<std::string> angle_names(const grammar::HandSpec& hand) {
  std::vector<std::string> out;
  for (const auto& j : hand.joints)
    for (const auto& a : j.angles) out.push_back(a.name);
  return out;
}

std::map<std::string, LinkPose> forward_kinematics(const grammar::HandSpec& hand,
                                                   const std::map<std::string, double>& angles) {
  using grammar::JointType;
  auto angle = [&](const std::string& n) {
    auto it = angles.find(n);
    return it == angles.end() ? 0.0 : it->second;
  };
  std::map<std::string, LinkPose> poses;
  poses[hand.root] = LinkPose{};
  // Joints may be listed in any order: sweep until every reachable child is placed.
  bool progress = true;
  while (progress) {
    progress = false;
    for (const auto& j : hand.joints) {
      if (poses.count(j.child) || !poses.count(j.parent)) continue;
      const LinkPose& p = poses[j.parent];
      LinkPose c;
      c.position_mm = p.position_mm + p.rotation * j.point_mm;
      switch (j.type) {
        case JointType::kRevolute:
          c.rotation = p.rotation * axis_rotation(j.axis_parent, angle(j.angles[0].name)) * j.reference;
          break;
        case JointType::kUniversal:
          c.rotation = p.rotation * axis_rotation(j.axis_parent, angle(j.angles[0].name)) * j.reference *
                       axis_rotation(j.axis_child, angle(j.angles[1].name));
          break;
        case JointType::kPrismatic:
          c.rotation = p.rotation * j.reference;
          c.position_mm += p.rotation * (angle(j.angles[0].name) * j.axis_parent);
          break;
        case JointType::kFixed:
          c.rotation = p.rotation * j.reference;
          break;
      }
      poses[j.child] = c;
      progress = true;
    }
  }
  return poses;
}

std::map<std::string, double> random_angles(const grammar::HandSpec& hand, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::map<std::string, double> out;
  for (const auto& j : hand.joints) {
    for (const auto& a : j.angles) {
      const double lo = a.limited ? a.limits.lo : -std::numbers::pi;
      const double hi = a.limited ? a.limits.hi : std::numbers::pi;
      out[a.name] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
  }
  apply_couplings(hand, out);
  return out;
}

std::set<std::string> coupled_followers(const grammar::HandSpec& hand) {
  std::set<std::string> out;
  for (const auto& c : hand.couplings) out.insert(c.follower);
  return out;
}

void apply_couplings(const grammar::HandSpec& hand, std::map<std::string, double>& angles) {
  for (const auto& c : hand.couplings) {
    const auto it = angles.find(c.leader);
    angles[c.follower] = c.ratio * (it == angles.end() ? 0.0 : it->second) + c.offset;
  }
}

}  // namespace taskgrasp::compiler
