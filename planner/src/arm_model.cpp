#include "taskgrasp/planner/arm_model.h"

#include "taskgrasp/compiler/urdf_import.h"

#include <map>
#include <set>

namespace taskgrasp::planner {
namespace {

using grammar::JointSpec;
using grammar::JointType;
using grammar::SpecError;

Eigen::Isometry3d joint_origin(const JointSpec& j) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = j.reference;
  t.translation() = j.point_mm;
  return t;
}

}  // namespace

Eigen::Isometry3d to_isometry(const grammar::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = pose.rotation;
  t.translation() = pose.position_mm;
  return t;
}

ArmModel ArmModel::from_spec(const grammar::ArmSpec& arm) {
  grammar::UrdfRequest request;
  request.path = arm.urdf_path;
  request.root = arm.base_link;
  request.where = arm.where;
  request.root_where = arm.base_link_where;
  request.root_key = "base_link";
  const grammar::HandSpec urdf = compiler::import_urdf_hand(request);
  const std::string what = "arm '" + arm.name + "' (" + arm.urdf_path + ")";

  std::map<std::string, const JointSpec*> joint_of_child;
  for (const auto& j : urdf.joints) joint_of_child[j.child] = &j;
  std::set<std::string> link_names;
  for (const auto& l : urdf.links) link_names.insert(l.name);
  if (!link_names.count(arm.flange_link))
    throw SpecError(arm.flange_link_where.file.empty() ? arm.where : arm.flange_link_where, what + ": flange_link '" + arm.flange_link + "' is not a link below base_link '" +
                                   arm.base_link + "'");

  // The chain, base to flange.
  std::vector<const JointSpec*> chain;
  for (std::string l = arm.flange_link; l != urdf.root;) {
    const JointSpec* j = joint_of_child.at(l);
    chain.insert(chain.begin(), j);
    l = j->parent;
  }
  int moving = 0;
  for (const JointSpec* j : chain) {
    if (j->type == JointType::kFixed) continue;
    if (j->type != JointType::kRevolute)
      throw SpecError(j->where, what + ": joint '" + j->name + "' on the chain is " + grammar::to_string(j->type) +
                                    "; an arm chain has revolute and fixed joints only");
    ++moving;
  }
  if (moving != kArmJoints)
    throw SpecError(arm.where, what + ": the chain from '" + arm.base_link + "' to '" + arm.flange_link + "' has " +
                                   std::to_string(moving) + " revolute joints, not " + std::to_string(kArmJoints));

  ArmModel m;
  m.name_ = arm.name;
  m.where_ = arm.where;
  m.hand_mount_ = to_isometry(arm.hand_mount);
  std::map<std::string, ArmLink> placed;
  placed[urdf.root] = ArmLink{urdf.root, 0, Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d acc = Eigen::Isometry3d::Identity();
  int segment = 0;
  for (const JointSpec* j : chain) {
    if (j->type == JointType::kFixed) {
      acc = acc * joint_origin(*j);
    } else {
      ArmJoint& aj = m.joints_[static_cast<std::size_t>(segment)];
      aj.name = j->name;
      aj.limits = j->angles.at(0).limits;
      aj.limited = j->angles.at(0).limited;
      aj.before = acc * joint_origin(*j);
      aj.axis = j->axis_child.normalized();
      ++segment;
      acc = Eigen::Isometry3d::Identity();
    }
    placed[j->child] = ArmLink{j->child, segment, acc};
  }
  m.flange_in_segment_ = placed.at(arm.flange_link).in_segment;

  // Links off the chain hang on it by fixed joints.
  for (bool progress = true; progress;) {
    progress = false;
    for (const auto& j : urdf.joints) {
      if (placed.count(j.child) || !placed.count(j.parent)) continue;
      if (j.type != JointType::kFixed)
        throw SpecError(j.where, what + ": link '" + j.child + "' moves by joint '" + j.name +
                                     "', which is not on the chain from '" + arm.base_link + "' to '" +
                                     arm.flange_link + "'");
      const ArmLink& parent = placed.at(j.parent);
      placed[j.child] = ArmLink{j.child, parent.segment, parent.in_segment * joint_origin(j)};
      progress = true;
    }
  }
  for (const auto& l : urdf.links) m.links_.push_back(placed.at(l.name));
  m.collision_ = urdf.collision;
  return m;
}

const ArmLink* ArmModel::link(const std::string& link_name) const {
  for (const auto& l : links_)
    if (l.name == link_name) return &l;
  return nullptr;
}

ArmModel::SegmentPoses ArmModel::segment_poses(const ArmAngles& q_rad) const {
  SegmentPoses out;
  out[0] = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < kArmJoints; ++k) {
    const ArmJoint& j = joints_[k];
    out[k + 1] = out[k] * j.before * Eigen::AngleAxisd(q_rad[k], j.axis);
  }
  return out;
}

std::vector<Eigen::Isometry3d> ArmModel::link_poses(const ArmAngles& q_rad) const { return link_poses(segment_poses(q_rad)); }

std::vector<Eigen::Isometry3d> ArmModel::link_poses(const SegmentPoses& seg) const {
  std::vector<Eigen::Isometry3d> out;
  out.reserve(links_.size());
  for (std::size_t i = 0; i < links_.size(); ++i) out.push_back(link_pose(seg, i));
  return out;
}

Eigen::Isometry3d ArmModel::flange_pose(const ArmAngles& q_rad) const { return flange_pose(segment_poses(q_rad)); }

Eigen::Isometry3d ArmModel::flange_pose(const SegmentPoses& seg) const { return seg[kArmJoints] * flange_in_segment_; }

Eigen::Isometry3d ArmModel::palm_pose(const ArmAngles& q_rad) const { return palm_pose(segment_poses(q_rad)); }

Eigen::Isometry3d ArmModel::palm_pose(const SegmentPoses& seg) const { return flange_pose(seg) * hand_mount_; }

bool ArmModel::within_limits(const ArmAngles& q_rad, double tolerance_rad) const {
  for (std::size_t k = 0; k < kArmJoints; ++k) {
    const ArmJoint& j = joints_[k];
    if (!j.limited) continue;
    if (!(q_rad[k] >= j.limits.lo - tolerance_rad && q_rad[k] <= j.limits.hi + tolerance_rad)) return false;
  }
  return true;
}

}  // namespace taskgrasp::planner
