#include "taskgrasp/compiler/kinematics.h"

#include "taskgrasp/compiler/kinematic_tree.h"

#include <Eigen/Geometry>

#include <algorithm>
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
  const KinematicTree tree(hand);
  std::vector<LinkPose> poses;
  tree.link_poses(angles, poses);
  std::map<std::string, LinkPose> out;
  for (std::size_t i = 0; i < poses.size(); ++i) out[tree.links()[i]] = poses[i];
  return out;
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

std::vector<std::string> independent_angles(const grammar::HandSpec& hand) {
  const std::set<std::string> followers = coupled_followers(hand);
  std::vector<std::string> out;
  for (const auto& j : hand.joints)
    for (const auto& a : j.angles)
      if (!followers.count(a.name)) out.push_back(a.name);
  return out;
}

std::map<std::string, double> hand_angles_in_effect(const grammar::HandSpec& hand, const std::map<std::string, double>& given) {
  std::map<std::string, grammar::Range> limits;
  for (const auto& j : hand.joints)
    for (const auto& a : j.angles) limits[a.name] = a.limits;
  std::map<std::string, double> out;
  for (const auto& name : independent_angles(hand)) {
    const auto it = given.find(name);
    out[name] = it != given.end() ? it->second : std::clamp(0.0, limits[name].lo, limits[name].hi);
  }
  return out;
}

void apply_couplings(const grammar::HandSpec& hand, std::map<std::string, double>& angles) {
  for (const auto& c : hand.couplings) {
    const auto it = angles.find(c.leader);
    angles[c.follower] = c.ratio * (it == angles.end() ? 0.0 : it->second) + c.offset;
  }
}

}  // namespace taskgrasp::compiler
