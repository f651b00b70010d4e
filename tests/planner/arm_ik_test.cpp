// ArmIk (planner/arm_ik.h): FK(IK(T)) == T on every branch of many random reachable poses, the
// generating configuration among the solutions, all 8 branches where the limits allow, and
// nothing for unreachable poses. Prints the time per IK call.

#include "planner_test_support.h"

#include "taskgrasp/planner/arm_ik.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <set>

namespace {

using namespace taskgrasp::planner;
using namespace taskgrasp::planner::testing;

constexpr double kPoseTolerance = 1e-9;  // mm and rotation-matrix entries

ArmAngles random_angles(const ArmModel& arm, std::mt19937_64& rng) {
  ArmAngles q;
  for (std::size_t k = 0; k < kArmJoints; ++k) {
    const auto& j = arm.joints()[k];
    q[k] = std::uniform_real_distribution<double>(j.limits.lo, j.limits.hi)(rng);
  }
  return q;
}

double angle_gap(double a, double b) { return std::abs(std::remainder(a - b, 2 * std::numbers::pi)); }

TEST(ArmIk, EverySolutionReproducesThePose) {
  const ArmModel& arm = tx90();
  const ArmIk ik(arm);
  std::mt19937_64 rng(2024);
  std::set<int> branches_seen;
  int poses = 0, solutions = 0, found_original = 0, checked_original = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const ArmAngles q = random_angles(arm, rng);
    const Eigen::Isometry3d target = arm.flange_pose(q);
    IkOptions options;
    options.all_turns = true;
    const auto sols = ik.solve(target, options);
    ASSERT_FALSE(sols.empty()) << "no solution for a pose made by FK, trial " << trial;
    ++poses;
    bool original = false;
    for (const auto& s : sols) {
      ++solutions;
      branches_seen.insert(s.branch.index());
      EXPECT_TRUE(arm.within_limits(s.q_rad, 1e-12));
      double rot_err = 0;
      const double pos_err = pose_error(arm.flange_pose(s.q_rad), target, &rot_err);
      EXPECT_LT(pos_err, kPoseTolerance) << "trial " << trial << " branch " << s.branch.index();
      EXPECT_LT(rot_err, kPoseTolerance) << "trial " << trial << " branch " << s.branch.index();
      bool same = true;
      for (std::size_t k = 0; k < kArmJoints; ++k) same = same && std::abs(s.q_rad[k] - q[k]) < 1e-6;
      original = original || same;
    }
    // Away from singularities the generating angles are one of the solutions (exact turn).
    const bool singular = std::abs(std::sin(q[4])) < 1e-3 || std::abs(std::sin(q[2])) < 1e-3;
    if (!singular) {
      ++checked_original;
      found_original += original ? 1 : 0;
      EXPECT_TRUE(original) << "trial " << trial;
    }
  }
  EXPECT_EQ(found_original, checked_original);
  EXPECT_EQ(branches_seen.size(), 8u) << "every branch should occur within limits somewhere";
  std::cout << "[ IK ] " << poses << " poses, " << solutions << " solutions (all turns)\n";
}

TEST(ArmIk, AllEightBranchesWithoutLimits) {
  const ArmModel& arm = tx90();
  const ArmIk ik(arm);
  std::mt19937_64 rng(99);
  IkOptions free;
  free.respect_limits = false;
  // With the elbow bent 60..140 deg the wrist centre is 290..740 mm from axis 2, so even over
  // the arm's back (shoulder branch, 100 mm further with the 50 mm shoulder offset) it stays
  // within the 850 mm of upper arm plus forearm: all 8 branches exist.
  std::uniform_real_distribution<double> bend(deg(60), deg(140));
  for (int trial = 0; trial < 500; ++trial) {
    ArmAngles q = random_angles(arm, rng);
    q[2] = (trial % 2 ? 1 : -1) * bend(rng);
    const Eigen::Isometry3d target = arm.flange_pose(q);
    const auto sols = ik.solve(target, free);
    ASSERT_EQ(sols.size(), 8u) << "trial " << trial;
    std::set<int> idx;
    for (const auto& s : sols) {
      idx.insert(s.branch.index());
      double rot_err = 0;
      EXPECT_LT(pose_error(arm.flange_pose(s.q_rad), target, &rot_err), kPoseTolerance);
      EXPECT_LT(rot_err, kPoseTolerance);
    }
    EXPECT_EQ(idx.size(), 8u);
    // Distinct branches are distinct configurations (generic poses).
    for (std::size_t i = 0; i < sols.size(); ++i)
      for (std::size_t j = i + 1; j < sols.size(); ++j) {
        double gap = 0;
        for (std::size_t k = 0; k < kArmJoints; ++k) gap = std::max(gap, angle_gap(sols[i].q_rad[k], sols[j].q_rad[k]));
        EXPECT_GT(gap, 1e-6) << "trial " << trial << " branches " << i << ", " << j;
      }
  }
}

TEST(ArmIk, LimitedSolutionsAreTheFreeOnesThatFit) {
  const ArmModel& arm = tx90();
  const ArmIk ik(arm);
  std::mt19937_64 rng(5);
  IkOptions free;
  free.respect_limits = false;
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Isometry3d target = arm.flange_pose(random_angles(arm, rng));
    const auto limited = ik.solve(target);
    const auto all = ik.solve(target, free);
    std::set<int> fitting;
    for (const auto& s : all) {
      ArmAngles q = s.q_rad;
      bool ok = true;
      for (std::size_t k = 0; k < kArmJoints; ++k) {
        const auto& lim = arm.joints()[k].limits;
        bool any = false;
        for (int t = -2; t <= 2; ++t) any = any || (q[k] + 2 * std::numbers::pi * t >= lim.lo && q[k] + 2 * std::numbers::pi * t <= lim.hi);
        ok = ok && any;
      }
      if (ok) fitting.insert(s.branch.index());
    }
    std::set<int> got;
    for (const auto& s : limited) got.insert(s.branch.index());
    EXPECT_EQ(got, fitting) << "trial " << trial;
    EXPECT_EQ(limited.size(), got.size()) << "one solution per branch without all_turns";
  }
}

TEST(ArmIk, PalmTargets) {
  const ArmModel& arm = tx90();
  const ArmIk ik(arm);
  const ArmAngles q{deg(20), deg(40), deg(70), deg(-30), deg(50), deg(10)};
  const auto sols = ik.solve_palm(arm.palm_pose(q));
  ASSERT_FALSE(sols.empty());
  for (const auto& s : sols) EXPECT_LT(pose_error(arm.palm_pose(s.q_rad), arm.palm_pose(q)), kPoseTolerance);
}

TEST(ArmIk, UnreachablePosesHaveNoSolution) {
  const ArmModel& arm = tx90();
  const ArmIk ik(arm);
  IkOptions free;
  free.respect_limits = false;
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1500, 0, 600);  // wrist centre beyond the 850 mm of upper arm + forearm
  EXPECT_TRUE(ik.solve(far, free).empty());
  far.translation() = Eigen::Vector3d(0, 0, 2400);
  EXPECT_TRUE(ik.solve(far, free).empty());
  // Wrist centre on axis 1: closer than the 50 mm lateral offset, no q1 exists.
  Eigen::Isometry3d inside = Eigen::Isometry3d::Identity();
  inside.translation() = Eigen::Vector3d(0, 10, 900 + 100);  // wrist centre at (0, 10, 900)
  EXPECT_TRUE(ik.solve(inside, free).empty());
  // Within reach but only for a forearm folded further than joint 3's 145 deg: W 150 mm from
  // joint 2's axis needs an elbow angle of ~160 deg.
  const Eigen::Vector3d w_target(50 + 140, 50, 478 + 50);
  Eigen::Isometry3d folded = Eigen::Isometry3d::Identity();
  folded.translation() = w_target + Eigen::Vector3d(0, 0, 100);
  EXPECT_FALSE(ik.solve(folded, free).empty());
  EXPECT_TRUE(ik.solve(folded).empty());
}

TEST(ArmIk, SingularPosesStillSolve) {
  const ArmModel& arm = tx90();
  const ArmIk ik(arm);
  // Wrist singular (q5 = 0), elbow stretched (q3 = 0), and both.
  for (const ArmAngles& q : {ArmAngles{deg(10), deg(30), deg(60), deg(40), 0, deg(-20)},
                             ArmAngles{deg(10), deg(30), 0, deg(40), deg(30), deg(-20)},
                             ArmAngles{}}) {
    const auto sols = ik.solve(arm.flange_pose(q));
    ASSERT_FALSE(sols.empty());
    for (const auto& s : sols) {
      double rot_err = 0;
      EXPECT_LT(pose_error(arm.flange_pose(s.q_rad), arm.flange_pose(q), &rot_err), 1e-6);
      EXPECT_LT(rot_err, 1e-9);
    }
  }
}

TEST(ArmIk, TimePerCall) {
  const ArmModel& arm = tx90();
  const ArmIk ik(arm);
  std::mt19937_64 rng(1);
  std::vector<Eigen::Isometry3d> targets;
  for (int i = 0; i < 20000; ++i) targets.push_back(arm.flange_pose(random_angles(arm, rng)));
  std::size_t count = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& t : targets) count += ik.solve(t).size();
  const auto t1 = std::chrono::steady_clock::now();
  const double us = std::chrono::duration<double, std::micro>(t1 - t0).count() / static_cast<double>(targets.size());
  std::cout << "[ IK ] " << us << " us per call (all branches, limits), " << count << " solutions\n";
  RecordProperty("ik_us_per_call", std::to_string(us));
  EXPECT_GT(count, targets.size());
}

}  // namespace
