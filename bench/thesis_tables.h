// The thesis's Tables 7.2-7.4 beside the same rows measured by the plan bench (`--thesis`).
//
// The thesis reports means over 1000 runs of one planner instance each (Table 7.2 on a 3 GHz
// Core2, Tables 7.3-7.4 on a 4-core i5 with one run per core), so these tables give means too
// (over the solved runs), of the one-instance planner when the bench ran it (`pmd-1`), else of
// the default portfolio (`pmd`). Table 7.2 compares the planner with and without PMDs (its
// "classical" column samples the hand over its whole joint box) on the can on a table, once
// for each pair the bench ran: `pmd-1` / `nopmd-1`, `pmd` / `nopmd`, and `pmd-thesis` /
// `nopmd-thesis` (the algorithm as published, plan_bench.cpp's as_published). Table 7.3 gives
// the PMD planner on the four problems of Fig. 7.6, Table 7.4 the SPHERE strategy (wrist
// orientation constraint), mean +- standard deviation; both add the published planner when it
// ran.
//
// Rows are named as in the thesis. "c" is the draw counter of Alg. 7.4 (PlanStats::draws, the
// thesis's "maximum number of samples required"); "samples" counts every hand-arm
// configuration drawn. The thesis's proportions of samples by PMDs used are given here for the
// PRM nodes (PlanStats::pmds_used counts nodes).
#pragma once

#include "bench_statistics.h"

#include "taskgrasp/planner/approach_planner.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace taskgrasp::bench {

/// One planner's runs on one task, as the thesis's tables count them.
struct ThesisRuns {
  int runs = 0;
  int solved = 0;
  std::vector<double> solution_seconds, smoothing_seconds, total_seconds, final_rho, draws, samples, prm_nodes, path_nodes;
  std::map<int, long> nodes_by_pmds;

  void add(const planner::PlanResult& r, bool ok) {
    ++runs;
    if (!ok) return;
    ++solved;
    solution_seconds.push_back(r.stats.solution_seconds);
    smoothing_seconds.push_back(r.stats.smoothing_seconds);
    total_seconds.push_back(r.stats.seconds);
    final_rho.push_back(r.stats.final_rho);
    draws.push_back(static_cast<double>(r.stats.draws));
    samples.push_back(static_cast<double>(r.stats.samples));
    prm_nodes.push_back(static_cast<double>(r.stats.prm_nodes));
    path_nodes.push_back(static_cast<double>(r.waypoints.size()));
    for (const auto& [k, n] : r.stats.pmds_used) nodes_by_pmds[k] += n;
  }
};

/// task -> planner name -> runs.
using ThesisRunsByTask = std::map<std::string, std::map<std::string, ThesisRuns>>;

/// printf of one number.
inline std::string format(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// "50.0% / 50.0% (thumb base + 2 / 3 PMDs)": the share of the PRM nodes sampled with each
/// number of PMDs.
inline std::string node_shares(const ThesisRuns& r) {
  long total = 0;
  for (const auto& [k, n] : r.nodes_by_pmds) total += n;
  if (total == 0) return "-";
  std::string shares, ks;
  for (const auto& [k, n] : r.nodes_by_pmds) {
    shares += (shares.empty() ? "" : " / ") + format("%.1f%%", 100.0 * static_cast<double>(n) / static_cast<double>(total));
    ks += (ks.empty() ? "" : " / ") + std::to_string(k);
  }
  const bool segment = r.nodes_by_pmds.count(0) > 0;  // eps = 0: the segment's own posture (segment_posture_first)
  return shares + " (thumb base + " + ks + " PMDs" + (segment ? "; 0: the segment's own hand posture" : "") + ")";
}

/// The entry of `key` (a task's planners, a planner's runs), or null if the bench did not run it.
template <typename Value>
const Value* find(const std::map<std::string, Value>& by_name, const std::string& key) {
  const auto it = by_name.find(key);
  return it == by_name.end() ? nullptr : &it->second;
}

/// The runs of `preferred` if the bench ran it, else those of `fallback`; null if neither
/// (`name`: the one found).
inline const ThesisRuns* pick(const std::map<std::string, ThesisRuns>& by_planner, const std::string& preferred,
                              const std::string& fallback, std::string* name) {
  for (const std::string& n : {preferred, fallback}) {
    if (const ThesisRuns* r = find(by_planner, n)) {
      *name = n;
      return r;
    }
  }
  return nullptr;
}

/// The three tables, in markdown; a table whose task or planners the bench did not run is left out.
inline std::string thesis_tables(const ThesisRunsByTask& runs) {
  std::string out;
  const auto task = [&](const std::string& name) { return find(runs, name); };
  const auto success = [](const ThesisRuns& r) { return format("%.0f%%", 100.0 * r.solved / std::max(1, r.runs)); };

  // Table 7.2: with and without PMDs, can on a table; one table for each pair the bench ran:
  // both on one instance, both on the default portfolio, both as published.
  if (const auto* t = task("can_on_table")) {
    for (const auto& [pmd_name, nopmd_name] : {std::pair<std::string, std::string>{"pmd-1", "nopmd-1"},
                                               {"pmd", "nopmd"},
                                               {"pmd-thesis", "nopmd-thesis"}}) {
      const ThesisRuns* pmd = find(*t, pmd_name);
      const ThesisRuns* nopmd = find(*t, nopmd_name);
      if (!pmd || !nopmd) continue;
      out += "| Table 7.2 (can_on_table) | thesis: proposed | thesis: classical | here: " + pmd_name + " | here: " + nopmd_name + " |\n";
      out += "|---|---|---|---|---|\n";
      const auto row = [&](const char* label, const char* thesis_p, const char* thesis_c, const std::string& p, const std::string& c) {
        out += std::string("| ") + label + " | " + thesis_p + " | " + thesis_c + " | " + p + " | " + c + " |\n";
      };
      row("Success", "-", "-", success(*pmd), success(*nopmd));
      row("Time to find a solution [s]", "16.83", "915.28", format("%.4f", mean(pmd->solution_seconds)), format("%.4f", mean(nopmd->solution_seconds)));
      row("Smoothing time [s]", "5.08", "15.20", format("%.4f", mean(pmd->smoothing_seconds)), format("%.4f", mean(nopmd->smoothing_seconds)));
      row("Final neighbouring threshold (rho_b)", "0.0013", "0.0631", format("%.4g", mean(pmd->final_rho)), format("%.4g", mean(nopmd->final_rho)));
      row("Maximum number of samples required (c)", "698.82", "7274.78", format("%.1f", mean(pmd->draws)), format("%.1f", mean(nopmd->draws)));
      row("Hand-arm samples drawn", "-", "-", format("%.1f", mean(pmd->samples)), format("%.1f", mean(nopmd->samples)));
      row("Share by PMDs used (thesis: samples; here: PRM nodes)", "22.4% / 26.5% / 16.5% / 34.7% (thumb base + 2 / 3 / 4 / 5 PMDs)", "-",
          node_shares(*pmd), "-");
      row("Total nodes in the PRM", "22.55", "270.44", format("%.2f", mean(pmd->prm_nodes)), format("%.2f", mean(nopmd->prm_nodes)));
      row("Total nodes in the solution path", "7.27", "3.22", format("%.2f", mean(pmd->path_nodes)), format("%.2f", mean(nopmd->path_nodes)));
      out += "\n";
    }
  }

  // Table 7.3: the PMD planner on the four problems of Fig. 7.6.
  struct Problem {
    const char* task;
    const char* thesis;  // time to a solution, smoothing time, samples, PRM nodes, path nodes
  };
  const Problem problems[] = {{"cans_on_desk", "21.06, 0.124, 1188.7, 53.6, 3.9"},
                              {"can_in_box", "7.75, 0.022, 437.7, 24.6, 3.4"},
                              {"cans_on_shelf", "71.64, 0.821, 2093.8, 131.7, 4.2"},
                              {"t_shape", "24.09, 0.142, 2205.6, 81.9, 4.9"}};
  // Columns: this project's planner (one instance if run), and the published algorithm if run.
  const auto cell73 = [&](const ThesisRuns& r) {
    return success(r) + ", " + format("%.4f", mean(r.solution_seconds)) + ", " + format("%.4f", mean(r.smoothing_seconds)) + ", " +
           format("%.1f", mean(r.draws)) + " / " + format("%.1f", mean(r.samples)) + ", " + format("%.1f", mean(r.prm_nodes)) + ", " +
           format("%.1f", mean(r.path_nodes));
  };
  std::vector<std::pair<std::string, std::string>> rows;  // (the row up to this project's planner, the published one's cell)
  std::string used;
  bool published = false;
  for (const Problem& pr : problems) {
    const auto* t = task(pr.task);
    if (!t) continue;
    std::string name;
    const ThesisRuns* pmd = pick(*t, "pmd-1", "pmd", &name);
    const ThesisRuns* as_published = find(*t, "pmd-thesis");
    if (!pmd) continue;
    used = name;
    published = published || as_published;
    rows.emplace_back(std::string("| ") + pr.task + " | " + pr.thesis + " | " + cell73(*pmd) + " |", as_published ? cell73(*as_published) : "-");
  }
  if (!rows.empty()) {
    out += "| Table 7.3 (means) | thesis: time to find a solution [s], smoothing time [s], number of samples, nodes in the PRM, "
           "nodes in the solution path | here (" + used + "): success, the same, samples as c / hand-arm samples |" +
           (published ? " here (pmd-thesis): the same |\n|---|---|---|---|\n" : "\n|---|---|---|\n");
    for (const auto& [row, published_cell] : rows) out += row + (published ? " " + published_cell + " |" : "") + "\n";
    out += "\n";
  }

  // Table 7.4: the SPHERE strategy.
  if (const auto* t = task("sphere")) {
    const auto row74 = [&](const std::string& name, const ThesisRuns& r) {
      return "| here (" + name + ") | " + success(r) + " | " + format("%.0f", mean(r.prm_nodes)) + " ± " + format("%.0f", standard_deviation(r.prm_nodes)) +
             " | " + format("%.4f", mean(r.total_seconds)) + " ± " + format("%.4f", standard_deviation(r.total_seconds)) + " |\n";
    };
    std::string name;
    if (const ThesisRuns* pmd = pick(*t, "pmd-1", "pmd", &name)) {
      out += "| Table 7.4 (SPHERE, with the orientation constraint; means ± standard deviations) | success | nodes | total time [s] |\n|---|---|---|---|\n";
      out += "| thesis | 100% | 90 ± 71 | 85 ± 68 |\n";
      out += row74(name, *pmd);
      if (const ThesisRuns* as_published = find(*t, "pmd-thesis")) out += row74("pmd-thesis", *as_published);
      out += "\n";
    }
  }
  return out;
}

}  // namespace taskgrasp::bench
