// Principal motion directions (thesis §6.1): PCA recovers planted directions, the thumb base
// stays a separate direction, lambda follows the data's spread, and posture CSV errors carry
// file:line:col. Also the shipped synthetic posture set.
#include "planner_test_support.h"

#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/planner/approach_task.h"
#include "taskgrasp/planner/pmd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

namespace {

using namespace taskgrasp::planner;
using namespace taskgrasp::planner::testing;
using taskgrasp::grammar::SpecError;
using taskgrasp::compiler::independent_angles;

std::string header() {
  std::string h;
  for (const auto& j : sah().joints)
    for (const auto& a : j.angles) h += (h.empty() ? "" : ",") + a.name;
  return h;
}

std::string expect_error(const std::string& text) {
  try {
    parse_postures_csv(text, "postures.csv", sah());
  } catch (const SpecError& e) {
    return e.report();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(Pmd, IndependentAnglesOfTheSaHand) {
  const auto names = independent_angles(sah());
  EXPECT_EQ(names.size(), 13u);  // thesis §6.1: 13 independent degrees of freedom
  EXPECT_NE(std::find(names.begin(), names.end(), "thumb.base"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "index.dip"), names.end());
}

TEST(Pmd, RecoversPlantedDirections) {
  // Postures = mean + 3 planted orthonormal directions with standard deviations 0.3, 0.15,
  // 0.05 rad, a separate thumb base (sd 0.4), and 0.005 rad noise.
  PostureSet set;
  set.joints = independent_angles(sah());
  const int m = static_cast<int>(set.joints.size());
  const int tb = static_cast<int>(std::find(set.joints.begin(), set.joints.end(), "thumb.base") - set.joints.begin());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd planted = Eigen::MatrixXd::Zero(m, 3);
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < m; ++j)
      if (j != tb) planted(j, k) = g(rng);
  }
  // Orthonormalise (Gram-Schmidt) within the non-thumb coordinates.
  for (int k = 0; k < 3; ++k) {
    for (int l = 0; l < k; ++l) planted.col(k) -= planted.col(l).dot(planted.col(k)) * planted.col(l);
    planted.col(k).normalize();
  }
  const double sd[3] = {0.3, 0.15, 0.05};
  const int n = 4000;
  set.rad.resize(n, m);
  Eigen::VectorXd mean = Eigen::VectorXd::Constant(m, 0.5);
  mean(tb) = 0.7;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd x = mean;
    for (int k = 0; k < 3; ++k) x += sd[k] * g(rng) * planted.col(k);
    for (int j = 0; j < m; ++j) x(j) += 0.005 * g(rng);
    x(tb) = mean(tb) + 0.4 * g(rng);
    set.rad.row(i) = x.transpose();
  }
  const MotionDirections d = principal_motion_directions(set, PmdOptions{"thumb.base", 2.0});
  ASSERT_EQ(d.thumb_base_index, tb);
  EXPECT_EQ(d.count(), m);
  EXPECT_EQ(d.pmd_count(), m - 1);
  // Column 0: the thumb base, alone.
  EXPECT_DOUBLE_EQ(d.directions(tb, 0), 1.0);
  EXPECT_NEAR(d.directions.col(0).norm(), 1.0, 1e-12);
  EXPECT_NEAR(d.lambda_rad(0), 2 * 0.4, 0.04);
  for (int k = 1; k < d.count(); ++k) EXPECT_NEAR(d.directions(tb, k), 0.0, 1e-12) << "PMD " << k << " moves the thumb base";
  // PMDs 1..3 are the planted directions (up to sign), with their spreads.
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(std::abs(d.directions.col(k + 1).dot(planted.col(k))), 0.995) << "PMD " << k + 1;
    EXPECT_NEAR(d.lambda_rad(k + 1), 2 * sd[k], 0.1 * 2 * sd[k]) << "lambda of PMD " << k + 1;
  }
  // Orthonormal base, explained variance rising to 1.
  EXPECT_LT((d.directions.transpose() * d.directions - Eigen::MatrixXd::Identity(m, m)).norm(), 1e-9);
  EXPECT_GT(d.explained(3), 0.99);
  EXPECT_NEAR(d.explained(m - 1), 1.0, 1e-9);
  for (int k = 2; k < m; ++k) EXPECT_GE(d.explained(k), d.explained(k - 1));
  EXPECT_NEAR((d.mean_rad - mean).norm(), 0.0, 0.05);
  // MAP (Eq. 7.1).
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(2);
  eps(1) = 0.1;
  EXPECT_LT((d.map(eps) - (d.mean_rad + 0.1 * d.directions.col(1))).norm(), 1e-12);
  // Deterministic signs.
  const MotionDirections again = principal_motion_directions(set);
  EXPECT_EQ((again.directions - d.directions).norm(), 0.0);
}

TEST(Pmd, ShippedSetLoads) {
  // The SA hand names it as its posture set, relative to itself.
  ASSERT_EQ(sah().postures_file, source_path("specs/postures/sah_free_motion.csv"));
  const PostureSet set = read_postures_csv(sah().postures_file, sah());
  EXPECT_EQ(set.rad.rows(), 2000);
  EXPECT_EQ(set.rad.cols(), 13);
  const MotionDirections d = principal_motion_directions(set);
  EXPECT_TRUE(d.has_thumb_direction());
  EXPECT_GT(d.explained(1), 0.3);   // a dominant closure synergy
  EXPECT_GT(d.explained(4), 0.85);  // four PMDs cover most of it (thesis: 4 + thumb base)
  for (int k = 0; k < d.count(); ++k) EXPECT_GE(d.lambda_rad(k), 0.0);
  EXPECT_GT(d.lambda_rad(1), d.lambda_rad(4));
  std::cout << "[ pmd ] shipped set: explained by 1..5 PMDs:";
  for (int k = 1; k <= 5; ++k) std::cout << " " << d.explained(k);
  std::cout << "\n";
}

TEST(Pmd, CsvErrorsCarryFileLineAndColumn) {
  const std::string h = header();
  std::string row;
  for (std::size_t k = 0; k < 17; ++k) row += (k ? "," : "") + std::string("10");
  EXPECT_EQ(parse_postures_csv("# comment\n" + h + "\n" + row + "\n" + row + "\n", "p.csv", sah()).rad.rows(), 2);
  // Bad number: line 3, column of the 3rd cell.
  std::string bad = row;
  bad.replace(6, 2, "xx");
  EXPECT_NE(expect_error("# c\n" + h + "\n" + bad + "\n").find("postures.csv:3:7: error: 'xx' is not a number"), std::string::npos);
  // Too few cells.
  EXPECT_NE(expect_error(h + "\n" + row + "\n10,10\n").find("postures.csv:3:1: error: a posture row has 2 cells"), std::string::npos);
  // Unknown column, at its column: the hand's angles listed, or the closest one.
  EXPECT_NE(expect_error("ring.mcp.abduction,elbow\n").find("postures.csv:1:20: error: hand 'sah' has no angle 'elbow' (angles: "),
            std::string::npos);
  EXPECT_NE(expect_error("ring.mcp.abduction,thumb.bse\n").find("postures.csv:1:20: error: hand 'sah' has no angle 'thumb.bse' (did you mean 'thumb.base'?)"),
            std::string::npos);
  // Missing column.
  EXPECT_NE(expect_error("ring.mcp.abduction\n1\n").find("postures.csv:1:1: error: the posture header has no column for angle"),
            std::string::npos);
  // Duplicate column.
  EXPECT_NE(expect_error("thumb.base,thumb.base\n").find("postures.csv:1:12: error: duplicate column 'thumb.base'"), std::string::npos);
  // Outside the limits (thumb.base is in [0, 90]).
  std::string over = row;
  const std::size_t tb = 12;  // thumb.base is the 13th column
  std::vector<std::string> cells(17, "10");
  cells[tb] = "95";
  over.clear();
  for (std::size_t k = 0; k < cells.size(); ++k) over += (k ? "," : "") + cells[k];
  EXPECT_NE(expect_error(h + "\n" + over + "\n").find("postures.csv:2:37: error: angle 'thumb.base' = 95 deg is outside"),
            std::string::npos);
  // No postures; no header.
  EXPECT_NE(expect_error("# only\n" + h + "\n").find("postures.csv:2:1: error: the posture file has no postures"), std::string::npos);
  EXPECT_NE(expect_error("# only a comment\n").find("postures.csv:1:1: error: the posture file has no header"), std::string::npos);
  EXPECT_NE(expect_error("# one\n" + h + "\n" + row + "\n").find("postures.csv:2:1: error: the posture file has one posture; principal"),
            std::string::npos);
  // A missing file.
  try {
    read_postures_csv("/nonexistent/p.csv", sah());
    ADD_FAILURE();
  } catch (const SpecError& e) {
    EXPECT_NE(e.report().find("/nonexistent/p.csv: error: cannot read"), std::string::npos);
  }
}

}  // namespace
