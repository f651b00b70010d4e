// Forward kinematics of a hand spec, with the joint conventions of docs/spec-language.md.
//
// Used to place hands for tests and planted problems, to derive variable values for a known
// configuration, and by later stages (solve, plan) to turn joint angles into link poses.
#pragma once

#include "taskgrasp/grammar/spec.h"

#include <Eigen/Core>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace taskgrasp::compiler {

struct LinkPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< link frame in the palm frame
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
};

/// Rotation by `angle` (rad) about the unit axis `axis`.
Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& axis, double angle);

/// Pose of every hand link for the given joint angles (full angle names; missing ones are 0).
/// Links are returned for every link of the hand, the root at the identity.
std::map<std::string, LinkPose> forward_kinematics(const grammar::HandSpec& hand,
                                                   const std::map<std::string, double>& angles);

/// The angle names of a hand in joint order (universal joints contribute two).
std::vector<std::string> angle_names(const grammar::HandSpec& hand);

/// The angles that follow a leader through a coupling (the others are independent).
std::set<std::string> coupled_followers(const grammar::HandSpec& hand);

/// The independent (non-follower) angle names of a hand, in the hand's joint order: the
/// coordinates of X_h the planner samples, and those a plan block's configuration names.
std::vector<std::string> independent_angles(const grammar::HandSpec& hand);

/// A plan block configuration's hand angles in effect: every independent angle, the given
/// value where `given` names it, else 0 clamped to its limits (rad).
std::map<std::string, double> hand_angles_in_effect(const grammar::HandSpec& hand, const std::map<std::string, double>& given);

/// Sets every coupled follower from its leader: follower = ratio * leader + offset, a leader
/// missing from `angles` counting as 0. Couplings apply in spec order.
void apply_couplings(const grammar::HandSpec& hand, std::map<std::string, double>& angles);

/// Joint angles drawn uniformly within their limits (continuous joints: [-pi, pi]), with
/// couplings applied; deterministic for a seed.
std::map<std::string, double> random_angles(const grammar::HandSpec& hand, unsigned seed);

}  // namespace taskgrasp::compiler
