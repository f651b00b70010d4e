// The plan bench's thesis tables (bench/thesis_tables.h): means over the solved runs only, the
// one-instance planners preferred, PRM-node shares by PMDs used, and a table left out when the
// bench did not run what it compares.

#include "thesis_tables.h"

#include <gtest/gtest.h>

namespace {

using taskgrasp::bench::ThesisRuns;
using taskgrasp::bench::ThesisRunsByTask;
using taskgrasp::planner::PlanResult;

PlanResult run(double solution_s, long draws, long nodes, std::map<int, long> pmds) {
  PlanResult r;
  r.stats.solution_seconds = solution_s;
  r.stats.smoothing_seconds = solution_s / 10;
  r.stats.seconds = solution_s * 2;
  r.stats.final_rho = 0.04;
  r.stats.draws = draws;
  r.stats.samples = 3 * draws;
  r.stats.prm_nodes = nodes;
  r.stats.pmds_used = std::move(pmds);
  r.waypoints.resize(5);
  return r;
}

TEST(ThesisTables, MeansCountOnlySolvedRuns) {
  ThesisRuns runs;
  runs.add(run(1.0, 10, 4, {{2, 3}, {3, 1}}), true);
  runs.add(run(3.0, 30, 8, {{2, 1}, {3, 3}}), true);
  runs.add(run(100.0, 1000, 99, {{2, 100}}), false);  // a failure: counted as a run, not in the means
  EXPECT_EQ(runs.runs, 3);
  EXPECT_EQ(runs.solved, 2);
  EXPECT_DOUBLE_EQ(taskgrasp::bench::mean(runs.solution_seconds), 2.0);
  EXPECT_DOUBLE_EQ(taskgrasp::bench::mean(runs.draws), 20.0);
  EXPECT_DOUBLE_EQ(taskgrasp::bench::standard_deviation(runs.prm_nodes), std::sqrt(8.0));
  EXPECT_EQ(taskgrasp::bench::node_shares(runs), "50.0% / 50.0% (thumb base + 2 / 3 PMDs)");
}

TEST(ThesisTables, Table72ComparesTheOneInstancePlannersWithAndWithoutPmds) {
  ThesisRunsByTask by_task;
  by_task["can_on_table"]["pmd"].add(run(9.0, 90, 9, {{2, 1}}), true);
  by_task["can_on_table"]["pmd-1"].add(run(0.5, 12, 6, {{0, 3}, {2, 1}}), true);
  by_task["can_on_table"]["nopmd-1"].add(run(2.0, 40, 20, {{0, 20}}), true);
  const std::string out = taskgrasp::bench::thesis_tables(by_task);
  EXPECT_NE(out.find("| Table 7.2 (can_on_table) | thesis: proposed | thesis: classical | here: pmd-1 | here: nopmd-1 |"), std::string::npos) << out;
  EXPECT_NE(out.find("| Time to find a solution [s] | 16.83 | 915.28 | 0.5000 | 2.0000 |"), std::string::npos) << out;
  EXPECT_NE(out.find("| Maximum number of samples required (c) | 698.82 | 7274.78 | 12.0 | 40.0 |"), std::string::npos) << out;
  EXPECT_NE(out.find("| 75.0% / 25.0% (thumb base + 0 / 2 PMDs; 0: the segment's own hand posture) | - |"), std::string::npos) << out;
  EXPECT_EQ(out.find("Table 7.3"), std::string::npos) << "no Fig. 7.6 task was run";
  EXPECT_EQ(out.find("Table 7.4"), std::string::npos) << "the sphere task was not run";

  EXPECT_EQ(out.find("| here: pmd | here:"), std::string::npos) << "pmd ran without nopmd";

  // Without nopmd-1, both sides are the portfolios, never one of each; with the published
  // pair too, a table for each.
  by_task["can_on_table"].erase("nopmd-1");
  by_task["can_on_table"]["nopmd"].add(run(4.0, 80, 30, {{0, 30}}), true);
  by_task["can_on_table"]["pmd-thesis"].add(run(7.0, 70, 7, {{5, 7}}), true);
  by_task["can_on_table"]["nopmd-thesis"].add(run(8.0, 80, 8, {{13, 8}}), true);
  const std::string pairs = taskgrasp::bench::thesis_tables(by_task);
  EXPECT_EQ(pairs.find("| here: pmd-1 |"), std::string::npos) << pairs;
  EXPECT_NE(pairs.find("| here: pmd | here: nopmd |\n|---|---|---|---|---|\n| Success | - | - | 100% | 100% |\n| Time to find a solution [s] | 16.83 | 915.28 | 9.0000 | 4.0000 |"),
            std::string::npos) << pairs;
  EXPECT_NE(pairs.find("| here: pmd-thesis | here: nopmd-thesis |\n|---|---|---|---|---|\n| Success | - | - | 100% | 100% |\n| Time to find a solution [s] | 16.83 | 915.28 | 7.0000 | 8.0000 |"),
            std::string::npos) << pairs;
}

TEST(ThesisTables, TablesWithoutTheirPlannersAreLeftOut) {
  ThesisRunsByTask by_task;
  by_task["can_on_table"]["pmd"].add(run(1.0, 10, 4, {}), true);  // no run without PMDs
  by_task["t_shape"]["pmd"].add(run(1.0, 10, 4, {}), true);
  by_task["sphere"]["pmd"].add(run(1.0, 10, 4, {}), true);
  by_task["sphere"]["pmd"].add(run(2.0, 10, 8, {}), false);
  const std::string out = taskgrasp::bench::thesis_tables(by_task);
  EXPECT_EQ(out.find("Table 7.2"), std::string::npos) << out;
  EXPECT_NE(out.find("| t_shape | 24.09, 0.142, 2205.6, 81.9, 4.9 | 100%, 1.0000, 0.1000, 10.0 / 30.0, 4.0, 5.0 |\n"), std::string::npos) << out;
  EXPECT_NE(out.find("| here (pmd) | 50% | 4 ± 0 | 2.0000 ± 0.0000 |"), std::string::npos) << out;

  // The published algorithm gets a column of its own in Table 7.3 and a row in Table 7.4.
  by_task["t_shape"]["pmd-thesis"].add(run(5.0, 50, 20, {}), true);
  by_task["sphere"]["pmd-thesis"].add(run(6.0, 60, 30, {}), true);
  const std::string published = taskgrasp::bench::thesis_tables(by_task);
  EXPECT_NE(published.find("| t_shape | 24.09, 0.142, 2205.6, 81.9, 4.9 | 100%, 1.0000, 0.1000, 10.0 / 30.0, 4.0, 5.0 | 100%, 5.0000, 0.5000, 50.0 / 150.0, 20.0, 5.0 |\n"),
            std::string::npos) << published;
  EXPECT_NE(published.find("| here (pmd-thesis) | 100% | 30 ± 0 | 12.0000 ± 0.0000 |"), std::string::npos) << published;
}

}  // namespace
