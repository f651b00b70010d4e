#include "taskgrasp/compiler/configuration.h"

#include "taskgrasp/compiler/kinematics.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace taskgrasp::compiler {
namespace {

/// Signed angle turning a into b about the unit axis n (a, b orthogonal to n).
double angle_about(const Eigen::Vector3d& n, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(n.dot(a.cross(b)), a.dot(b));
}

Eigen::Vector3d any_orthogonal(const Eigen::Vector3d& u) { return u.unitOrthogonal(); }

}  // namespace

std::vector<double> joint_angles(const grammar::JointSpec& j, const Eigen::Matrix3d& parent, const Eigen::Matrix3d& child) {
  const Eigen::Matrix3d rel = parent.transpose() * child;  // = Rot(u, q1) R_ref [Rot(v, q2)]
  switch (j.type) {
    case grammar::JointType::kRevolute: {
      const Eigen::Vector3d a = any_orthogonal(j.axis_parent);
      // Rot(u, q) = rel R_ref^T: the image of a.
      return {angle_about(j.axis_parent, a, rel * j.reference.transpose() * a)};
    }
    case grammar::JointType::kUniversal: {
      const Eigen::Vector3d w0 = j.reference * j.axis_child;  // v at zero angles, in the parent
      const Eigen::Vector3d w = rel * j.axis_child;            // v now (unaffected by q2)
      const double q1 = angle_about(j.axis_parent, w0, w);
      const Eigen::Matrix3d rot2 = j.reference.transpose() * Eigen::AngleAxisd(-q1, j.axis_parent).toRotationMatrix() * rel;
      const Eigen::Vector3d b = any_orthogonal(j.axis_child);
      return {q1, angle_about(j.axis_child, b, rot2 * b)};
    }
    default: return std::vector<double>(j.angles.size(), 0.0);
  }
}

Configuration configuration_from_point(const grammar::TaskSpec& task, const System& s, const std::vector<double>& x) {
  auto value = [&](const std::string& n, double fallback) {
    const int i = s.index_of(n);
    return i < 0 ? fallback : x[static_cast<std::size_t>(i)];
  };
  auto rotation = [&](const std::string& link, bool& found) {
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    found = s.index_of(link + ".R.c.x") >= 0;
    static const char* cols[3] = {"c", "d", "e"};
    static const char* axes[3] = {"x", "y", "z"};
    if (found)
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) r(k, c) = value(link + ".R." + cols[c] + "." + axes[k], 0.0);
    return r;
  };
  Configuration cfg;
  const auto& hand = task.hand;
  for (const auto& j : hand.joints) {
    bool fp = true, fc = false;
    const Eigen::Matrix3d rp = j.parent == hand.root ? Eigen::Matrix3d::Identity() : rotation(j.parent, fp);
    const Eigen::Matrix3d rc = rotation(j.child, fc);
    std::vector<double> q;
    if (fp && fc) {
      q = joint_angles(j, rp, rc);
      if (j.type == grammar::JointType::kPrismatic) q = {value(j.angles[0].name + ".d", 0.0)};
    } else {
      for (const auto& a : j.angles) q.push_back(std::clamp(0.0, a.limits.lo, a.limits.hi));
    }
    for (std::size_t k = 0; k < j.angles.size() && k < q.size(); ++k) cfg.angles[j.angles[k].name] = q[k];
  }
  bool found = false;
  cfg.object_rotation = rotation(kObjectLink, found);
  for (const auto& c : task.contacts) {
    const std::string n = "contact[" + c.name() + "]";
    cfg.contact_params[c.name()] = {value(n + ".u", 0.5), value(n + ".v", 0.5), value(n + ".s", 0.5), value(n + ".t", 0.5)};
  }
  if (s.index_of("object.r.x") >= 0) {
    cfg.object_position_mm = {value("object.r.x", 0), value("object.r.y", 0), value("object.r.z", 0)};
  } else if (!task.contacts.empty()) {
    // Positions were eliminated: the first contact fixes the object (r_n = r_k + R_k h - R_n o).
    const auto& c = task.contacts.front();
    const auto poses = forward_kinematics(hand, cfg.angles);
    const grammar::PatchSpec* hp = nullptr;
    for (const auto& p : hand.patches)
      if (p.name == c.hand_patch) hp = &p;
    const grammar::PatchSpec* op = nullptr;
    for (const auto& p : task.object.patches)
      if (p.name == c.object_patch) op = &p;
    const auto& pk = poses.at(hp->link);
    const auto& prm = cfg.contact_params[c.name()];
    const Eigen::Vector3d h = hp->patch.evaluate(prm[0], prm[1]);
    const Eigen::Vector3d o = op->patch.restricted(c.object_s.lo, c.object_s.hi, c.object_t.lo, c.object_t.hi).evaluate(prm[2], prm[3]);
    cfg.object_position_mm = pk.position_mm + pk.rotation * h - cfg.object_rotation * o;
  }
  return cfg;
}

}  // namespace taskgrasp::compiler
