#include "palm_ik.h"

#include <limits>

namespace taskgrasp::planner {

PalmIk::PalmIk(const HandArmSpace& space, const Eigen::Isometry3d& world_base)
    : space_(space), world_base_(world_base), ik_(space.arm()) {}

Eigen::Isometry3d PalmIk::palm_world(const Eigen::VectorXd& arm) const {
  return world_base_ * space_.arm().palm_pose(space_.arm_rad(arm));
}

std::optional<Eigen::VectorXd> PalmIk::nearest_ik(const Eigen::Isometry3d& T_world_palm, const Eigen::VectorXd& arm) const {
  std::optional<Eigen::VectorXd> best;
  double best_dist = std::numeric_limits<double>::infinity();
  for (const auto& s : ik_.solve_palm(world_base_.inverse() * T_world_palm, IkOptions{true, true})) {
    const Eigen::VectorXd u = space_.arm_unit(s.q_rad);
    if ((u.array() < 0).any() || (u.array() > 1).any()) continue;
    const double dist = (u - arm.head(HandArmSpace::kArm)).norm();
    if (dist < best_dist) {
      best_dist = dist;
      best = u;
    }
  }
  return best;
}

std::optional<Eigen::VectorXd> PalmIk::with_palm_at(const Eigen::Isometry3d& T_world_palm, const Eigen::VectorXd& from) const {
  const auto arm = nearest_ik(T_world_palm, from);
  if (!arm) return std::nullopt;
  Eigen::VectorXd u = from;
  u.head(HandArmSpace::kArm) = *arm;
  return u;
}

}  // namespace taskgrasp::planner
