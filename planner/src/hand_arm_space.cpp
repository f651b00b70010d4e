#include "taskgrasp/planner/hand_arm_space.h"

#include "taskgrasp/compiler/kinematics.h"
#include "ompl_state.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace taskgrasp::planner {
namespace {

namespace ob = ompl::base;

class Checker final : public ob::StateValidityChecker {
 public:
  Checker(const ob::SpaceInformationPtr& si, const HandArmSpace* space) : ob::StateValidityChecker(si), space_(space) {}
  bool isValid(const ob::State* s) const override {
    const Eigen::VectorXd u = state_vector(s, space_->dims());
    if ((u.array() < 0.0).any() || (u.array() > 1.0).any()) return false;
    return space_->valid(u);
  }

 private:
  const HandArmSpace* space_;
};

class Motion final : public ob::MotionValidator {
 public:
  Motion(const ob::SpaceInformationPtr& si, const HandArmSpace* space, bool manhattan, MotionMemo* memo)
      : ob::MotionValidator(si), space_(space), manhattan_(manhattan), memo_(memo) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Eigen::VectorXd a = state_vector(s1, space_->dims()), b = state_vector(s2, space_->dims());
    ManhattanOrder order = ManhattanOrder::kStraight;
    const int points = memo_ ? memo_->max_points : -1;
    const bool ok = manhattan_ ? (space_->valid(b) && space_->manhattan_valid(a, b, &order, points))
                               : (space_->valid(b) && space_->segment_valid(a, b, points));
    if (ok && manhattan_ && memo_ && memo_->record) memo_->valid.push_back({a, b, order});
    if (ok) ++valid_;
    else ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    // Used by some planners to keep the valid part; report none of it (conservative).
    const bool ok = checkMotion(s1, s2);
    if (!ok) {
      if (last.first) si_->copyState(last.first, s1);
      last.second = 0.0;
    }
    return ok;
  }

 private:
  const HandArmSpace* space_;
  bool manhattan_;
  MotionMemo* memo_;
};

}  // namespace

HandArmSpace::HandArmSpace(const ArmModel& arm, const grammar::HandSpec& hand, const CollisionModel& model, StepOptions steps)
    : arm_(&arm), hand_(&hand), model_(&model), steps_(steps) {
  for (const auto& j : arm.joints()) {
    lo_.push_back(j.limited ? j.limits.lo : -std::numbers::pi);
    hi_.push_back(j.limited ? j.limits.hi : std::numbers::pi);
  }
  hand_joints_ = compiler::independent_angles(hand);
  for (const auto& name : hand_joints_) {
    for (const auto& j : hand.joints)
      for (const auto& a : j.angles)
        if (a.name == name) {
          lo_.push_back(a.limited ? a.limits.lo : -std::numbers::pi);
          hi_.push_back(a.limited ? a.limits.hi : std::numbers::pi);
        }
    if (name == "thumb.base") thumb_ = static_cast<int>(lo_.size()) - 1;
    if (name.find("flexion") != std::string::npos || name.ends_with(".pip") || name.ends_with(".dip"))
      flexions_.push_back(static_cast<int>(lo_.size()) - 1);
    const auto& names = model.hand_angle_names();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::invalid_argument("HandArmSpace: hand angle '" + name + "' is not in the collision model");
    model_slot_.push_back(static_cast<int>(it - names.begin()));
  }
}

std::vector<std::string> HandArmSpace::joint_names() const {
  std::vector<std::string> out;
  for (const auto& j : arm_->joints()) out.push_back(j.name);
  out.insert(out.end(), hand_joints_.begin(), hand_joints_.end());
  return out;
}

Eigen::VectorXd HandArmSpace::to_rad(const Eigen::VectorXd& u) const {
  Eigen::VectorXd q(dims());
  for (int i = 0; i < dims(); ++i) q(i) = rad(u, i);
  return q;
}

Eigen::VectorXd HandArmSpace::from_rad(const Eigen::VectorXd& q) const {
  Eigen::VectorXd u(dims());
  for (int i = 0; i < dims(); ++i) u(i) = (q(i) - lo(i)) / (hi(i) - lo(i));
  return u;
}

PathCheckOptions recheck_options(const StepOptions& steps, double check_factor) {
  PathCheckOptions o;
  o.arm_step_rad = steps.arm_step_rad / check_factor;
  o.hand_step_rad = steps.hand_step_rad / check_factor;
  return o;
}

ArmAngles HandArmSpace::arm_rad(const Eigen::VectorXd& u) const {
  ArmAngles q{};
  for (int i = 0; i < kArm; ++i) q[static_cast<std::size_t>(i)] = rad(u, i);
  return q;
}

Eigen::VectorXd HandArmSpace::arm_unit(const ArmAngles& q) const {
  Eigen::VectorXd u(kArm);
  for (int i = 0; i < kArm; ++i) u(i) = (q[static_cast<std::size_t>(i)] - lo(i)) / (hi(i) - lo(i));
  return u;
}

Eigen::VectorXd HandArmSpace::opened(const Eigen::VectorXd& u) const {
  Eigen::VectorXd v = u;
  for (const int i : flexions_) v(i) = 0.0;
  return v;
}

Eigen::VectorXd HandArmSpace::to_unit(const Configuration& x) const {
  Eigen::VectorXd q(dims());
  for (int i = 0; i < kArm; ++i) q(i) = x.arm_rad[static_cast<std::size_t>(i)];
  for (std::size_t k = 0; k < hand_joints_.size(); ++k) {
    const auto it = x.hand_rad.find(hand_joints_[k]);
    q(kArm + static_cast<int>(k)) = it == x.hand_rad.end() ? 0.0 : it->second;
  }
  return from_rad(q);
}

Configuration HandArmSpace::from_unit(const Eigen::VectorXd& u) const {
  const Eigen::VectorXd q = to_rad(u);
  Configuration x;
  for (int i = 0; i < kArm; ++i) x.arm_rad[static_cast<std::size_t>(i)] = q(i);
  for (std::size_t k = 0; k < hand_joints_.size(); ++k) x.hand_rad[hand_joints_[k]] = q(kArm + static_cast<int>(k));
  return x;
}

JointVector HandArmSpace::joint_vector(const Eigen::VectorXd& u) const {
  JointVector x;
  fill_joint_vector(u, x);
  return x;
}

const JointVector& HandArmSpace::scratch_joint_vector(const Eigen::VectorXd& u) const {
  thread_local JointVector x;
  fill_joint_vector(u, x);
  return x;
}

void HandArmSpace::fill_joint_vector(const Eigen::VectorXd& u, JointVector& x) const {
  x.arm_rad = arm_rad(u);
  x.hand_rad.assign(model_->hand_angle_names().size(), 0.0);
  for (std::size_t k = 0; k < model_slot_.size(); ++k)
    x.hand_rad[static_cast<std::size_t>(model_slot_[k])] = rad(u, kArm + static_cast<int>(k));
}

bool HandArmSpace::valid(const Eigen::VectorXd& u) const {
  ++checks_;
  return !model_->in_collision(scratch_joint_vector(u));
}

bool HandArmSpace::hand_valid(const Eigen::VectorXd& u) const {
  ++checks_;
  return !model_->finger_collision(scratch_joint_vector(u));
}

bool HandArmSpace::arm_valid(const Eigen::VectorXd& u) const {
  ++checks_;
  return !model_->arm_collision(arm_rad(u));
}

bool HandArmSpace::segment_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int max_points) const {
  return segment_points_valid(a, b, 0, max_points);
}

double HandArmSpace::steps_between(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  double steps = 0.0;
  for (int i = 0; i < dims(); ++i) {
    const double step = i < kArm ? steps_.arm_step_rad : steps_.hand_step_rad;
    steps = std::max(steps, std::abs(b(i) - a(i)) * (hi(i) - lo(i)) / step);
  }
  return steps;
}

bool HandArmSpace::segment_points_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int first, int last, int* count) const {
  const int n = static_cast<int>(std::ceil(steps_between(a, b)));
  if (count) *count = std::max(0, n - 1);
  if (n <= 1) return true;  // endpoints are checked by the caller
  // Interior points i/n, i = 1..n-1, in bisection order; the index-th point of that order is
  // checked when first <= index < last.
  std::vector<std::pair<int, int>> queue{{0, n}};
  int index = 0;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const auto [l, r] = queue[q];
    if (r - l < 2) continue;
    if (last >= 0 && index >= last) return true;
    const int m = (l + r) / 2;
    if (index++ >= first && !valid(a + (b - a) * (static_cast<double>(m) / n))) return false;
    queue.emplace_back(l, m);
    queue.emplace_back(m, r);
  }
  return true;
}

bool HandArmSpace::manhattan_points_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, ManhattanOrder order, int first,
                                          int last, bool* complete) const {
  int n1 = 0, n2 = 0;
  bool ok = false;
  if (order == ManhattanOrder::kStraight) {
    ok = segment_points_valid(a, b, first, last, &n1);
  } else {
    const Eigen::VectorXd m = manhattan_middle(a, b, order);
    ok = segment_points_valid(a, m, first, last, &n1) && segment_points_valid(m, b, first, last, &n2);
  }
  if (complete) *complete = ok && (last < 0 || last >= std::max(n1, n2));
  return ok;
}

Eigen::VectorXd HandArmSpace::manhattan_middle(const Eigen::VectorXd& a, const Eigen::VectorXd& b, ManhattanOrder order) const {
  if (order == ManhattanOrder::kStraight) return a;
  Eigen::VectorXd m = order == ManhattanOrder::kFingersFirst ? b : a;
  m.head(kArm) = 0.5 * (a.head(kArm) + b.head(kArm));
  if (thumb_ >= 0) m(thumb_) = order == ManhattanOrder::kFingersFirst ? a(thumb_) : b(thumb_);
  return m;
}

bool HandArmSpace::manhattan_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, ManhattanOrder* order, int max_points) const {
  bool fingers_move = false;
  for (int i = kArm; i < dims(); ++i)
    if (i != thumb_ && std::abs(a(i) - b(i)) > 1e-12) fingers_move = true;
  const bool thumb_moves = thumb_ >= 0 && std::abs(a(thumb_) - b(thumb_)) > 1e-12;
  if (!fingers_move || !thumb_moves) {
    if (order) *order = ManhattanOrder::kStraight;
    return segment_valid(a, b, max_points);
  }
  for (ManhattanOrder o : {ManhattanOrder::kFingersFirst, ManhattanOrder::kThumbFirst}) {
    const Eigen::VectorXd m = manhattan_middle(a, b, o);
    if (valid(m) && segment_valid(a, m, max_points) && segment_valid(m, b, max_points)) {
      if (order) *order = o;
      return true;
    }
  }
  return false;
}

void HandArmSpace::append_manhattan(const Eigen::VectorXd& a, const Eigen::VectorXd& b, ManhattanOrder order,
                                    std::vector<Eigen::VectorXd>& out) const {
  if (order != ManhattanOrder::kStraight) out.push_back(manhattan_middle(a, b, order));
  out.push_back(b);
}

std::shared_ptr<ob::SpaceInformation> HandArmSpace::space_information(bool manhattan, MotionMemo* memo) const {
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dims()));
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Checker>(si, this));
  si->setMotionValidator(std::make_shared<Motion>(si, this, manhattan, memo));
  si->setup();
  return si;
}

}  // namespace taskgrasp::planner
