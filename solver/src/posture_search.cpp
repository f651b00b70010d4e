#include "taskgrasp/solver/posture_search.h"

#include "taskgrasp/compiler/kinematics.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

namespace taskgrasp::solver {
namespace {

const grammar::PatchSpec& patch_named(const std::vector<grammar::PatchSpec>& ps, const std::string& n) {
  if (const grammar::PatchSpec* p = grammar::find_patch(ps, n)) return *p;
  throw std::logic_error("posture search: unknown patch " + n);
}

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

/// A uniformly random rotation (Shoemake), deterministic for the generator's state.
Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = u(rng), u3 = u(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(a * std::sin(2 * M_PI * u2), a * std::cos(2 * M_PI * u2), b * std::sin(2 * M_PI * u3),
                             b * std::cos(2 * M_PI * u3));
  return q.normalized().toRotationMatrix();
}

}  // namespace

// Unknowns: [free angles | object rotation increment w (3) | object position (3) | (u,v,s,t) per contact].
PostureSearch::PostureSearch(const grammar::TaskSpec& task, PostureSearchOptions options)
    : task_(&task), tree_(task.hand), options_(options) {
  const std::set<std::string> followers = compiler::coupled_followers(task.hand);
  std::set<std::string> contacted;
  for (const auto& c : task.contacts) {
    ContactRef ref;
    ref.hand = &patch_named(task.hand.patches, c.hand_patch);
    const auto& op = patch_named(task.object.patches, c.object_patch);
    ref.object = op.patch.restricted(c.object_s.lo, c.object_s.hi, c.object_t.lo, c.object_t.hi);
    ref.name = c.name();
    ref.aligned = ref.hand->patch.is_surface() && ref.object.is_surface();
    const int link = tree_.link_index(ref.hand->link);
    if (link < 0) throw std::out_of_range("patch '" + c.hand_patch + "' is on link '" + ref.hand->link + "', not placed by the hand's joints");
    ref.link = static_cast<std::size_t>(link);
    contacts_.push_back(std::move(ref));
    contacted.insert(contacts_.back().hand->link);
  }
  // An angle is an unknown when moving it (or its followers) moves a contacted link.
  const auto names = compiler::angle_names(task.hand);
  std::map<std::string, double> zero;
  for (const auto& n : names) zero[n] = 0.0;
  const auto base = compiler::forward_kinematics(task.hand, zero);
  for (const auto& j : task.hand.joints)
    for (const auto& a : j.angles) {
      if (followers.count(a.name)) continue;
      auto moved = zero;
      moved[a.name] = 0.3;
      for (const auto& c : task.hand.couplings)
        if (c.leader == a.name) moved[c.follower] = 0.3 * c.ratio;
      const auto poses = compiler::forward_kinematics(task.hand, moved);
      bool moves = false;
      for (const auto& l : contacted)
        moves = moves || (poses.at(l).rotation - base.at(l).rotation).norm() > 1e-12 ||
                (poses.at(l).position_mm - base.at(l).position_mm).norm() > 1e-12;
      if (!moves) continue;
      free_angles_.push_back(a.name);
      angle_limits_.push_back(a.limited ? std::array<double, 2>{a.limits.lo, a.limits.hi}
                                        : std::array<double, 2>{-M_PI, M_PI});
    }
}

compiler::Configuration PostureSearch::configuration(const std::vector<double>& x, const compiler::Configuration& base) const {
  compiler::Configuration cfg = base;
  const std::size_t na = free_angles_.size();
  for (std::size_t i = 0; i < na; ++i) cfg.angles[free_angles_[i]] = x[i];
  compiler::apply_couplings(task_->hand, cfg.angles);
  cfg.object_rotation = exp_so3(Eigen::Vector3d(x[na], x[na + 1], x[na + 2])) * base.object_rotation;
  cfg.object_position_mm = Eigen::Vector3d(x[na + 3], x[na + 4], x[na + 5]);
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    auto& p = cfg.contact_params[contacts_[c].name];
    for (std::size_t k = 0; k < 4; ++k) p[k] = x[na + 6 + 4 * c + k];
  }
  return cfg;
}

void PostureSearch::residual(const std::vector<double>& x, const compiler::Configuration& base, std::vector<double>& r) const {
  const compiler::Configuration cfg = configuration(x, base);
  std::vector<compiler::LinkPose> poses;
  tree_.link_poses(cfg.angles, poses);
  r.assign(6 * contacts_.size(), 0.0);
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const ContactRef& ref = contacts_[c];
    const auto& p = cfg.contact_params.at(ref.name);
    const auto& lk = poses[ref.link];
    const Eigen::Vector3d h = lk.position_mm + lk.rotation * ref.hand->patch.evaluate(p[0], p[1]);
    const Eigen::Vector3d o = cfg.object_position_mm + cfg.object_rotation * ref.object.evaluate(p[2], p[3]);
    for (int k = 0; k < 3; ++k) r[6 * c + static_cast<std::size_t>(k)] = h[k] - o[k];
    if (!ref.aligned) continue;
    const Eigen::Vector3d nh = lk.rotation * ref.hand->patch.normal(p[0], p[1]).normalized();
    const Eigen::Vector3d no = cfg.object_rotation * ref.object.normal(p[2], p[3]).normalized();
    for (int k = 0; k < 3; ++k) r[6 * c + 3 + static_cast<std::size_t>(k)] = options_.normal_weight_mm * (nh[k] + no[k]);
  }
}

PostureResult PostureSearch::solve(const PostureBounds& bounds, std::uint64_t seed, const Deadline& deadline) const {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  compiler::Configuration start;
  for (std::size_t i = 0; i < free_angles_.size(); ++i) {
    auto lim = angle_limits_[i];
    if (auto it = bounds.angles.find(free_angles_[i]); it != bounds.angles.end()) lim = it->second;
    start.angles[free_angles_[i]] = lim[0] + (lim[1] - lim[0]) * u01(rng);
  }
  for (const auto& c : task_->hand.couplings) start.angles[c.follower] = c.ratio * start.angles[c.leader] + c.offset;
  for (const auto& ref : contacts_) {
    std::array<double, 4> p{};
    for (std::size_t k = 0; k < 4; ++k) {
      std::array<double, 2> lim{0.0, 1.0};
      if (auto it = bounds.params.find(ref.name); it != bounds.params.end()) lim = it->second[k];
      p[k] = lim[0] + (lim[1] - lim[0]) * u01(rng);
    }
    start.contact_params[ref.name] = p;
  }
  // Place the object so that one (random) contact holds: its point on the hand point, its
  // normal opposite the hand normal, at a random spin about that normal.
  const ContactRef& ref = contacts_[static_cast<std::size_t>(rng() % contacts_.size())];
  std::vector<compiler::LinkPose> poses;
  tree_.link_poses(start.angles, poses);
  const auto& lk = poses[ref.link];
  const auto& p = start.contact_params.at(ref.name);
  const Eigen::Vector3d h = lk.position_mm + lk.rotation * ref.hand->patch.evaluate(p[0], p[1]);
  Eigen::Matrix3d rot = random_rotation(rng);
  if (ref.aligned) {
    const Eigen::Vector3d m = lk.rotation * ref.hand->patch.normal(p[0], p[1]).normalized();
    const Eigen::Vector3d n = ref.object.normal(p[2], p[3]).normalized();
    const Eigen::Matrix3d align = Eigen::Quaterniond::FromTwoVectors(n, -m).toRotationMatrix();
    rot = Eigen::AngleAxisd(2 * M_PI * u01(rng), -m).toRotationMatrix() * align;
  }
  start.object_rotation = rot;
  start.object_position_mm = h - rot * ref.object.evaluate(p[2], p[3]);
  return solve_from(std::move(start), bounds, deadline);
}

PostureResult PostureSearch::solve_from(compiler::Configuration base, const PostureBounds& bounds, const Deadline& deadline) const {
  const std::size_t na = free_angles_.size();
  const std::size_t n = na + 6 + 4 * contacts_.size();
  std::vector<double> lo(n, -std::numeric_limits<double>::infinity()), hi(n, std::numeric_limits<double>::infinity());
  std::vector<double> x(n, 0.0);
  for (std::size_t i = 0; i < na; ++i) {
    auto lim = angle_limits_[i];
    if (auto it = bounds.angles.find(free_angles_[i]); it != bounds.angles.end()) lim = it->second;
    lo[i] = lim[0];
    hi[i] = lim[1];
    x[i] = std::clamp(base.angles.count(free_angles_[i]) ? base.angles.at(free_angles_[i]) : 0.0, lo[i], hi[i]);
  }
  for (int k = 0; k < 3; ++k) x[na + 3 + static_cast<std::size_t>(k)] = base.object_position_mm[k];
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const auto& ref = contacts_[c];
    const auto& p = base.contact_params[ref.name];
    for (std::size_t k = 0; k < 4; ++k) {
      std::array<double, 2> lim{0.0, 1.0};
      if (auto it = bounds.params.find(ref.name); it != bounds.params.end()) lim = it->second[k];
      const std::size_t i = na + 6 + 4 * c + k;
      lo[i] = lim[0];
      hi[i] = lim[1];
      x[i] = std::clamp(p[k], lo[i], hi[i]);
    }
  }

  PostureResult out;
  std::vector<double> r, rt;
  residual(x, base, r);
  const std::size_t m = r.size();
  auto cost_of = [](const std::vector<double>& v) {
    double s = 0;
    for (double e : v) s += e * e;
    return s;
  };
  auto measure = [&](const std::vector<double>& res) {
    out.max_gap_mm = 0.0;
    out.max_misalignment = 0.0;
    for (std::size_t c = 0; c < contacts_.size(); ++c) {
      const double g = std::hypot(res[6 * c], res[6 * c + 1], res[6 * c + 2]);
      const double a = std::hypot(res[6 * c + 3], res[6 * c + 4], res[6 * c + 5]) / options_.normal_weight_mm;
      out.max_gap_mm = std::max(out.max_gap_mm, g);
      out.max_misalignment = std::max(out.max_misalignment, 0.5 * a * a);  // |nh+no|^2 = 2 (1 + nh.no)
    }
    return out.max_gap_mm < options_.tolerance_mm &&
           out.max_misalignment < options_.tolerance_mm * options_.tolerance_mm;
  };
  double cost = cost_of(r);
  double mu = -1.0;
  Eigen::MatrixXd J(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  for (int it = 0; it < options_.max_iterations; ++it) {
    out.iterations = it;
    if (measure(r)) {
      out.converged = true;
      break;
    }
    if (deadline.passed()) {
      out.interrupted = true;
      break;
    }
    // Forward-difference Jacobian.
    for (std::size_t j = 0; j < n; ++j) {
      const double step = 1e-7 * std::max(1.0, std::abs(x[j]));
      std::vector<double> xp = x;
      const bool back = xp[j] + step > hi[j];
      xp[j] += back ? -step : step;
      residual(xp, base, rt);
      for (std::size_t i = 0; i < m; ++i)
        J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (back ? r[i] - rt[i] : rt[i] - r[i]) / step;
    }
    const Eigen::Map<const Eigen::VectorXd> rv(r.data(), static_cast<Eigen::Index>(m));
    const Eigen::VectorXd g = J.transpose() * rv;
    // Variables on a bound that the descent direction pushes outwards are held.
    std::vector<Eigen::Index> freev;
    for (std::size_t j = 0; j < n; ++j) {
      const bool held = (x[j] <= lo[j] && g[static_cast<Eigen::Index>(j)] > 0) || (x[j] >= hi[j] && g[static_cast<Eigen::Index>(j)] < 0);
      if (!held) freev.push_back(static_cast<Eigen::Index>(j));
    }
    if (freev.empty()) break;
    const Eigen::MatrixXd Jf = J(Eigen::all, freev);
    const Eigen::MatrixXd A = Jf.transpose() * Jf;
    const Eigen::VectorXd gf = g(freev);
    if (mu < 0) mu = 1e-3 * A.diagonal().maxCoeff();
    bool accepted = false;
    for (int tries = 0; tries < 12 && !accepted; ++tries) {
      Eigen::MatrixXd Am = A;
      for (Eigen::Index k = 0; k < Am.rows(); ++k) Am(k, k) += mu * std::max(A(k, k), 1e-9);
      const Eigen::VectorXd dx = Am.ldlt().solve(-gf);
      std::vector<double> xn = x;
      for (std::size_t k = 0; k < freev.size(); ++k) {
        const auto j = static_cast<std::size_t>(freev[k]);
        xn[j] = std::clamp(x[j] + dx[static_cast<Eigen::Index>(k)], lo[j], hi[j]);
      }
      residual(xn, base, rt);
      const double cn = cost_of(rt);
      if (cn < cost) {
        accepted = true;
        // Fold the rotation increment into the base rotation, so w stays near 0.
        base.object_rotation = exp_so3(Eigen::Vector3d(xn[na], xn[na + 1], xn[na + 2])) * base.object_rotation;
        xn[na] = xn[na + 1] = xn[na + 2] = 0.0;
        x = std::move(xn);
        r = rt;
        cost = cn;
        mu = std::max(mu / 3.0, 1e-12);
      } else {
        mu *= 4.0;
      }
    }
    if (!accepted) break;
  }
  out.converged = out.converged || measure(r);
  out.config = configuration(x, base);
  return out;
}

}  // namespace taskgrasp::solver
