// Internal to the planner library: the bridge between OMPL's RealVectorStateSpace states and
// the Eigen vectors of HandArmSpace (normalised coordinates), and OMPL's PathSimplifier with
// its RNG seeded, so that smoothing is repeatable. Shared by the Algorithm 7.4 planner, the
// OMPL baselines and HandArmSpace's validity checker and motion validator.
#pragma once

#include "taskgrasp/planner/hand_arm_space.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>

#include <Eigen/Core>

#include <cstdint>

namespace taskgrasp::planner {

/// The first n coordinates of a RealVectorStateSpace state.
inline Eigen::VectorXd state_vector(const ompl::base::State* s, int n) {
  const auto* r = s->as<ompl::base::RealVectorStateSpace::StateType>();
  Eigen::VectorXd u(n);
  for (int i = 0; i < n; ++i) u(i) = r->values[i];
  return u;
}

/// Writes u into a RealVectorStateSpace state of at least u.size() dimensions.
inline void set_state(ompl::base::State* s, const Eigen::VectorXd& u) {
  auto* r = s->as<ompl::base::RealVectorStateSpace::StateType>();
  for (Eigen::Index i = 0; i < u.size(); ++i) r->values[i] = u(i);
}

/// A PathSimplifier whose random choices follow the seed (salted, so that two users of one
/// seed draw different streams).
class SeededSimplifier : public ompl::geometric::PathSimplifier {
 public:
  SeededSimplifier(const ompl::base::SpaceInformationPtr& si, unsigned seed, std::uint_fast32_t salt)
      : ompl::geometric::PathSimplifier(si) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed) * 2654435761u + salt);
  }
  /// The smoothing every planner uses: reduceVertices, shortcutPath, reduceVertices, with the
  /// space's motion validator checking each motion at `max_points` meanwhile (as
  /// MotionMemo::max_points; `memo` is the validator's).
  void smooth(ompl::geometric::PathGeometric& path, MotionMemo& memo, int max_points) {
    memo.max_points = max_points;
    reduceVertices(path);
    shortcutPath(path);
    reduceVertices(path);
    memo.max_points = -1;
  }
};

}  // namespace taskgrasp::planner
