#include "taskgrasp/planner/arm_ik.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace taskgrasp::planner {
namespace {

using grammar::SpecError;

constexpr double kPi = std::numbers::pi;
/// Structure checks: largest |cos| between axes that must be perpendicular, |sin| between axes
/// that must be parallel, and distance (mm) between wrist axes that must meet.
constexpr double kAngleTolerance = 1e-9;
constexpr double kMeetTolerance_mm = 1e-6;
/// How far outside [-1, 1] a cosine may fall by rounding and still count as the boundary.
constexpr double kCosineSlack = 1e-12;
constexpr double kLimitSlack_rad = 1e-12;

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }

/// Closest point to two lines p + s a, q + t b (not parallel), and their distance.
Eigen::Vector3d closest_point(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& q,
                              const Eigen::Vector3d& b, double& gap) {
  const Eigen::Vector3d r = q - p;
  const double aa = a.dot(a), bb = b.dot(b), ab = a.dot(b), ar = a.dot(r), br = b.dot(r);
  const double den = aa * bb - ab * ab;
  const double s = (ar * bb - ab * br) / den;
  const double t = (ab * ar - aa * br) / den;
  const Eigen::Vector3d x = p + s * a, y = q + t * b;
  gap = (x - y).norm();
  return 0.5 * (x + y);
}

double distance_to_line(const Eigen::Vector3d& x, const Eigen::Vector3d& p, const Eigen::Vector3d& a) {
  return (x - p).cross(a).norm();
}

/// The angle turning v about the unit axis u onto t (projections perpendicular to u), or 0
/// when v lies along u.
double subproblem1(const Eigen::Vector3d& u, const Eigen::Vector3d& v, const Eigen::Vector3d& t) {
  const Eigen::Vector3d vp = v - u.dot(v) * u, tp = t - u.dot(t) * u;
  if (vp.norm() < 1e-12 || tp.norm() < 1e-12) return 0.0;
  return std::atan2(u.dot(vp.cross(tp)), vp.dot(tp));
}

/// acos of a cosine that may exceed [-1, 1] by rounding; NaN when it is really outside.
double safe_acos(double c) {
  if (c > 1.0 + kCosineSlack || c < -1.0 - kCosineSlack || !std::isfinite(c)) return std::nan("");
  return std::acos(std::clamp(c, -1.0, 1.0));
}

double wrap(double a) {  // to (-pi, pi]
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

}  // namespace

ArmIk::ArmIk(const ArmModel& arm) {
  const ArmAngles zero{};
  const auto seg = arm.segment_poses(zero);
  std::array<Eigen::Vector3d, kArmJoints> point;
  for (std::size_t k = 0; k < kArmJoints; ++k) {
    const Eigen::Isometry3d frame = seg[k] * arm.joints()[k].before;
    axis_[k] = (frame.linear() * arm.joints()[k].axis).normalized();
    point[k] = frame.translation();
    limits_[k] = arm.joints()[k].limits;
    limited_[k] = arm.joints()[k].limited;
  }
  p1_ = point[0];
  p2_ = point[1];
  p3_ = point[2];
  const auto fail = [&](const std::string& why) {
    throw SpecError(arm.where(), "arm '" + arm.name() + "' has no closed-form inverse kinematics: " + why);
  };
  if (std::abs(axis_[0].dot(axis_[1])) > kAngleTolerance) fail("axes 1 and 2 are not perpendicular");
  if (axis_[1].cross(axis_[2]).norm() > kAngleTolerance) fail("axes 2 and 3 are not parallel");
  if (axis_[3].cross(axis_[4]).norm() < 1e-6 || axis_[4].cross(axis_[5]).norm() < 1e-6)
    fail("axis 5 is parallel to axis 4 or 6");
  double gap = 0;
  w0_ = closest_point(point[3], axis_[3], point[4], axis_[4], gap);
  if (gap > kMeetTolerance_mm || distance_to_line(w0_, point[5], axis_[5]) > kMeetTolerance_mm)
    fail("axes 4, 5 and 6 do not meet in one point (no spherical wrist)");
  const Eigen::Isometry3d flange0 = arm.flange_pose(zero);
  w_flange_ = flange0.inverse() * w0_;
  flange_rotation_zero_ = flange0.linear();
  hand_mount_inverse_ = arm.hand_mount().inverse();
}

std::vector<IkSolution> ArmIk::solve_palm(const Eigen::Isometry3d& T_base_palm, const IkOptions& options) const {
  return solve(T_base_palm * hand_mount_inverse_, options);
}

std::vector<IkSolution> ArmIk::solve(const Eigen::Isometry3d& T_base_flange, const IkOptions& options) const {
  std::vector<IkSolution> out;
  const Eigen::Vector3d w = T_base_flange * w_flange_;  // wrist centre target
  const Eigen::Vector3d ez = axis_[0], ey = axis_[1];
  const Eigen::Vector3d ex = ey.cross(ez);
  const Eigen::Vector3d d = w - p1_;
  const double wx = ex.dot(d), wy = ey.dot(d), h = ez.dot(d);
  const double b = ey.dot(w0_ - p1_);
  double rho2 = wx * wx + wy * wy - b * b;
  if (rho2 < 0) {
    if (rho2 < -1e-9 * std::max(1.0, b * b)) return out;  // W inside the cylinder |horizontal| < |b|
    rho2 = 0;
  }
  const double rho = std::sqrt(rho2);
  // Planar 2R about e_y, in 2D coordinates (z, x) so that a positive turn about e_y is CCW.
  const auto plane = [&](const Eigen::Vector3d& v) { return Eigen::Vector2d(ez.dot(v), ex.dot(v)); };
  const Eigen::Vector2d a = plane(p2_ - p1_), l1 = plane(p3_ - p2_), l2 = plane(w0_ - p3_);
  const double s3 = axis_[2].dot(ey) > 0 ? 1.0 : -1.0;
  const double n1 = l1.norm(), n2 = l2.norm();
  const double beta1 = std::atan2(l1.y(), l1.x()), beta2 = std::atan2(l2.y(), l2.x());
  const Eigen::Matrix3d rf0t = flange_rotation_zero_.transpose();
  const Eigen::Matrix3d& rt = T_base_flange.linear();
  const Eigen::Vector3d &u4 = axis_[3], &u5 = axis_[4], &u6 = axis_[5];
  // q5 coefficients: u4 . Rot(u5, q5) u6 = A cos q5 + B sin q5 + C0.
  const double c56 = u5.dot(u6);
  const double ca = u4.dot(u6 - c56 * u5), cb = u4.dot(u5.cross(u6)), c0 = c56 * u4.dot(u5);
  const double rho_w = std::hypot(ca, cb), gamma = std::atan2(cb, ca);
  const Eigen::Vector3d x6 = u6.unitOrthogonal();

  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const double r = shoulder ? -rho : rho;
    const double q1 = std::atan2(wy, wx) - std::atan2(b, r);
    const Eigen::Vector2d dd = Eigen::Vector2d(h, r) - a;
    const double c = (dd.squaredNorm() - n1 * n1 - n2 * n2) / (2 * n1 * n2);
    const double e = safe_acos(c);
    if (std::isnan(e)) continue;
    for (int elbow = 0; elbow < 2; ++elbow) {
      const double phi3 = beta1 - beta2 + (elbow ? -e : e);
      const Eigen::Vector2d reach = l1 + Eigen::Rotation2Dd(phi3) * l2;
      const double q2 = std::atan2(dd.y(), dd.x()) - std::atan2(reach.y(), reach.x());
      const double q3 = s3 * phi3;
      const Eigen::Matrix3d r123 = rot(axis_[0], q1) * rot(axis_[1], q2) * rot(axis_[2], q3);
      const Eigen::Matrix3d n = r123.transpose() * rt * rf0t;
      const Eigen::Vector3d nu6 = n * u6;
      const double f = safe_acos((u4.dot(nu6) - c0) / rho_w);
      if (std::isnan(f)) continue;
      for (int wrist = 0; wrist < 2; ++wrist) {
        const double q5 = gamma + (wrist ? -f : f);
        const Eigen::Matrix3d r5 = rot(u5, q5);
        const double q4 = subproblem1(u4, r5 * u6, nu6);
        const Eigen::Matrix3d m = (rot(u4, q4) * r5).transpose() * n;
        const double q6 = subproblem1(u6, x6, m * x6);
        const ArmAngles raw{q1, q2, q3, q4, q5, q6};

        // Turns of each joint within its limits.
        std::array<std::vector<double>, kArmJoints> turns;
        bool feasible = true;
        for (std::size_t k = 0; k < kArmJoints && feasible; ++k) {
          const double base = wrap(raw[k]);
          if (!options.respect_limits || !limited_[k]) {
            turns[k] = {base};
            continue;
          }
          for (int t = -3; t <= 3; ++t) {
            const double v = base + 2 * kPi * t;
            if (v >= limits_[k].lo - kLimitSlack_rad && v <= limits_[k].hi + kLimitSlack_rad)
              turns[k].push_back(std::clamp(v, limits_[k].lo, limits_[k].hi));
          }
          if (turns[k].empty()) feasible = false;
          else if (!options.all_turns) {
            const double best = *std::min_element(turns[k].begin(), turns[k].end(),
                                                  [](double x, double y) { return std::abs(x) < std::abs(y); });
            turns[k] = {best};
          }
        }
        if (!feasible) continue;
        const IkBranch branch{shoulder != 0, elbow != 0, wrist != 0};
        std::array<std::size_t, kArmJoints> idx{};
        for (;;) {
          IkSolution s;
          s.branch = branch;
          for (std::size_t k = 0; k < kArmJoints; ++k) s.q_rad[k] = turns[k][idx[k]];
          out.push_back(s);
          std::size_t k = 0;
          for (; k < kArmJoints; ++k) {
            if (++idx[k] < turns[k].size()) break;
            idx[k] = 0;
          }
          if (k == kArmJoints) break;
        }
      }
    }
  }
  return out;
}

}  // namespace taskgrasp::planner
