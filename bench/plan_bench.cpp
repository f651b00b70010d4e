// The plan-stage benchmark (issue 4): per approach task (specs/tasks/approach/) and planner,
// success rate over N seeds, median and spread (interquartile range) of the time, samples and
// PRM nodes, and the median collision checks. Planners: `pmd` (Algorithm 7.4 with the PMDs, its
// default portfolio of PlannerParameters::instances = 2 instances on two threads; `samples`,
// `nodes` and `checks` are the winning instance's, `all_checks` those of every instance), `pmd-1`
// (the same, one instance on one thread, as the OMPL baselines are),
// `pmd-eager` (the same with every edge checked at full resolution when it is made, no lazy
// edges), `nopmd` (the same without PMDs: hand sampled over its full joint box, Table 7.2's
// "classical" hand; `nopmd-1` on one instance), `pmd-thesis` and `nopmd-thesis` (both as the
// thesis gives Algorithm 7.4, without this project's additions: as_published), `prm` and
// `rrtc` (OMPL's PRM and RRTConnect in the full 6 + 13-D space with straight motions,
// baselines.h), `prm-m` and `rrtc-m` (the same under the PMD planner's Manhattan motions: the
// thumb base moves alone, as the SA hand needs), `rrtc-2` and `rrtc-m-2` (two RRTConnect runs
// side by side, the first to solve stopping the other: the baselines on two
// threads, as the pmd planner's portfolio).
// Every solved path is re-checked (path_check.h); a failed re-check counts as a failure.
// Each ratio x comes with its 95% bootstrap interval over the seeds (bench_statistics.h), as
// RRTConnect's times are heavy-tailed and one run's x moves by 10-15%. After each task, an
// estimate of the floor under any plan there (re-checking the straight start-goal motion) and
// the x it leaves. --markdown prints the run as one table, with the thesis's times beside;
// --thesis prints Tables 7.2-7.4 in the thesis's own rows and statistics (means), beside its
// numbers (thesis_tables.h).
//
// Usage: taskgrasp_plan_bench [--seeds N] [--first-seed K] [--max-time S] [--rrtc-range R] [--planners pmd,prm,rrtc] [--tasks a,b] [-I DIR] [--markdown] [--thesis] [--no-lift]
// --no-lift: every Algorithm 7.4 planner without its lift nodes (PlannerParameters::lift_mm 0),
// so that the PMDs' share (Table 7.2's comparison) is measured where the lift would solve first.
// --rrtc-range: RRTConnect's range in the unit cube (BaselineOptions::range; 0: OMPL's default);
// an RRTConnect planner named NAME@R (rrtc@0.05) takes range R instead, so that one run can
// hold several ranges side by side.
// --tasks takes shipped approach tasks by name (specs/tasks/approach/NAME.yaml) or the spec
// files of any others (a path, or a name ending in .yaml, relative to the working directory):
// the user's own scenes; -I DIR is searched for the specs they name, as by taskgrasp -I. Every
// task is loaded before the first run, so a mistake in one is reported before any table.
// PLAN_BENCH_SET="n_h=5,max_pmds=4" overrides the pmd planner's parameters (sweeps; smoothing_points the baselines' too); PLAN_BENCH_VERBOSE=1 prints each run.
// Not part of ctest (a smoke test runs two seeds): 100 seeds x 6 tasks x 3 planners takes minutes.
#include "thesis_tables.h"

#include "taskgrasp/compiler/urdf_import.h"
#include "taskgrasp/grammar/loader.h"
#include "taskgrasp/planner/approach_task.h"
#include "taskgrasp/planner/baselines.h"
#include "taskgrasp/planner/path_check.h"
#include "bench_statistics.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

using namespace taskgrasp;
using namespace taskgrasp::planner;
using taskgrasp::bench::quantile;
using taskgrasp::bench::ratio_interval;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

/// printf onto the end of `out`.
[[gnu::format(printf, 2, 3)]] void appendf(std::string& out, const char* format, ...) {
  std::va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  if (n > 0) {
    const std::size_t at = out.size();
    out.resize(at + static_cast<std::size_t>(n) + 1);
    std::vsnprintf(out.data() + at, static_cast<std::size_t>(n) + 1, format, again);
    out.resize(at + static_cast<std::size_t>(n));
  }
  va_end(again);
}

/// PLAN_BENCH_SET="name=value,...": overrides of the pmd planner's parameters, for sweeps.
void set_parameters(PlannerParameters& p, const std::string& list) {
  for (const auto& item : split(list)) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw std::runtime_error("PLAN_BENCH_SET: expected name=value, got '" + item + "'");
    const std::string k = item.substr(0, eq);
    double v = 0.0;
    try {
      std::size_t used = 0;
      v = std::stod(item.substr(eq + 1), &used);
      if (used != item.size() - eq - 1) throw std::invalid_argument("trailing characters");
    } catch (const std::logic_error&) {
      throw std::runtime_error("PLAN_BENCH_SET: '" + item + "': the value is not a number");
    }
    if (k == "n_a") p.n_a = static_cast<int>(v);
    else if (k == "instances") p.instances = static_cast<int>(v);
    else if (k == "solo_draws") p.solo_draws = static_cast<long>(v);
    else if (k == "n_h") p.n_h = static_cast<int>(v);
    else if (k == "pmds") p.pmds = static_cast<int>(v);
    else if (k == "max_pmds") p.max_pmds = static_cast<int>(v);
    else if (k == "neighbours") p.neighbours = static_cast<int>(v);
    else if (k == "end_neighbours") p.end_neighbours = static_cast<int>(v);
    else if (k == "lazy_edge_points") p.lazy_edge_points = static_cast<int>(v);
    else if (k == "smoothing_points") p.smoothing_points = static_cast<int>(v);
    else if (k == "segment_posture_first") p.segment_posture_first = v != 0.0;
    else if (k == "max_cubes_log2") p.max_cubes_log2 = static_cast<int>(v);
    else if (k == "rho_a") p.rho_a = v;
    else if (k == "growth") p.growth = v;
    else if (k == "expand_rho") p.expand_rho = v;
    else if (k == "lift_mm") p.lift_mm = v;
    else if (k == "lift_step_mm") p.lift_step_mm = v;
    else if (k == "lift_cage_mm") p.lift_cage_mm = v;
    else if (k == "rho_x_mm") p.rho_x_mm = v;
    else if (k == "rho_alpha_rad") p.rho_alpha_rad = v;
    else throw std::runtime_error("PLAN_BENCH_SET: unknown parameter '" + k + "'");
  }
}

/// Configurations a path's motions pass at the planner's resolution (HandArmSpace::
/// steps_between, rounded up per segment). No path has fewer than the straight start-goal
/// motion: a floor on the checks any planner spends to verify its path once.
double path_steps(const HandArmSpace& space, const std::vector<Configuration>& path) {
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) total += std::ceil(space.steps_between(space.to_unit(path[k]), space.to_unit(path[k + 1])));
  return total;
}

/// An estimate of a floor under a planner's whole plan on a task, in seconds: checking every
/// configuration of the straight start-goal motion (`manhattan`: its Manhattan form, the thumb
/// base moving alone, as on the paths of the PMD planner and of the Manhattan baselines) at the
/// re-check's resolution (check_factor times finer than the planner's), split ideally over two
/// threads. Every path passes at least as many configurations (steps are a norm of the
/// motion) and every returned path is re-checked at that resolution. An estimate, not a bound:
/// a free configuration elsewhere may cost less than the straight motion's, which lie near the
/// obstacles (though some of those collide and end early). Median of 15 timed passes.
double recheck_floor_seconds(const HandArmSpace& space, const CollisionModel& model, const Configuration& a,
                             const Configuration& b, double check_factor, bool manhattan) {
  std::vector<Eigen::VectorXd> corners{space.to_unit(a)};
  if (manhattan) space.append_manhattan(corners.front(), space.to_unit(b), ManhattanOrder::kThumbFirst, corners);
  else corners.push_back(space.to_unit(b));
  std::vector<JointVector> motion{space.joint_vector(corners.front())};
  for (std::size_t c = 0; c + 1 < corners.size(); ++c) {
    const Eigen::VectorXd& ua = corners[c];
    const Eigen::VectorXd& ub = corners[c + 1];
    const auto n = static_cast<long>(std::ceil(space.steps_between(ua, ub) * check_factor));
    for (long k = 1; k <= n; ++k)
      motion.push_back(space.joint_vector(ua + (ub - ua) * (static_cast<double>(k) / static_cast<double>(n))));
  }
  std::vector<double> passes;
  long colliding = 0;
  for (int r = 0; r < 15; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const JointVector& x : motion) colliding += model.in_collision(x) ? 1 : 0;
    passes.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  if (colliding < 0) std::abort();  // keeps the checks from being optimised away
  return quantile(passes, 0.5) / 2.0;
}

/// Seconds to re-check `path` as the PMD planner and the baselines re-check a path before they
/// return it with parameters `p` (check_factor times finer than p's steps, the planner's two
/// threads): what any plan returning this path pays after finding it. Median of 3 timed
/// passes; none if the path fails (it passed this very check in the planner, so that would be
/// a planner's bug, reported rather than timed).
std::optional<double> recheck_seconds(const ApproachSetup& setup, const PlannerParameters& p, const std::vector<Configuration>& path) {
  const PathCheckOptions o = recheck_options(p.steps, p.check_factor);
  std::vector<double> passes;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const PathCheck chk = check_path(setup.arm, setup.hand, *setup.model, path, setup.problem.start, setup.problem.goal, o);
    passes.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (!chk.ok) return std::nullopt;
  }
  return quantile(passes, 0.5);
}

/// Looks `key` up in a table of (key, value) pairs; `fallback` when it is not there.
template <std::size_t N>
std::string lookup(const std::pair<const char*, const char*> (&table)[N], const std::string& key, const std::string& fallback) {
  for (const auto& [k, v] : table)
    if (key == k) return v;
  return fallback;
}

/// The thesis's PMD-planner times beside which the table is reported (means; Table 7.2 gives
/// the classical planner's too).
constexpr std::pair<const char*, const char*> kThesisTimes[] = {
    {"can_on_table", "16.83 s (classical 915.28 s), Table 7.2"},
    {"cans_on_desk", "21.06 s, Table 7.3"},
    {"can_in_box", "7.75 s, Table 7.3"},
    {"cans_on_shelf", "71.64 s, Table 7.3"},
    {"t_shape", "24.09 s, Table 7.3"},
    {"sphere", "85 ± 68 s, Table 7.4"},
};

/// Each planner's name in the text table's column and its label in the --markdown table.
constexpr std::pair<const char*, const char*> kColumnNames[] = {
    {"pmd", "pmd(Alg 7.4)"},      {"pmd-1", "pmd-1(Alg 7.4)"},   {"pmd-eager", "pmd-eager"},
    {"nopmd", "no-pmd(Alg 7.4)"}, {"nopmd-1", "no-pmd-1(Alg 7.4)"}, {"pmd-thesis", "pmd-thesis"}, {"nopmd-thesis", "no-pmd-thesis"},
    {"prm", "ompl-prm"},          {"prm-m", "ompl-prm-manh"},
    {"rrtc", "ompl-rrtconnect"},  {"rrtc-m", "ompl-rrtc-manh"},  {"rrtc-2", "ompl-rrtc-x2"},
    {"rrtc-m-2", "ompl-rrtc-m-x2"},
};
constexpr std::pair<const char*, const char*> kLabels[] = {
    {"pmd", "PMD (2 instances)"},   {"pmd-1", "PMD (1 instance)"},     {"pmd-eager", "PMD, eager edges"},
    {"nopmd", "no PMDs"},           {"nopmd-1", "no PMDs (1 instance)"}, {"pmd-thesis", "PMD, as published"},
    {"nopmd-thesis", "no PMDs, as published"}, {"prm", "PRM straight"},   {"prm-m", "PRM Manhattan"},
    {"rrtc", "RRTC straight"},      {"rrtc-m", "RRTC Manhattan"},      {"rrtc-2", "RRTC straight x2"},
    {"rrtc-m-2", "RRTC Manhattan x2"},
};

std::string thesis_time(const std::string& task) { return lookup(kThesisTimes, task, "-"); }

/// Algorithm 7.4 as the thesis gives it, without this project's additions (each marked "beyond
/// the thesis" in approach_planner.h): the hand box on the posture data's mean, no try of the
/// segment's own posture, no bridging to the end components or expansion around them, every
/// edge and smoothing motion checked in full when tried, no lift nodes, one instance, up to thumb base + 5
/// PMDs (Table 7.2). The box sizes and growth stay this project's (rho_a in the thesis's units
/// would spend ~20 iterations on boxes that do not leave the segment).
void as_published(PlannerParameters& p) {
  p.hand_box_on_segment = false;
  p.segment_posture_first = false;
  p.connect_to_ends = false;
  p.expand_ends = false;
  p.lift_mm = 0.0;
  p.lazy_edge_points = -1;
  p.smoothing_points = -1;
  p.instances = 1;
  p.max_pmds = 5;
}

/// Algorithm 7.4 (this project's planner) rather than an OMPL baseline.
bool is_algorithm_7_4(const std::string& planner) { return planner.rfind("pmd", 0) == 0 || planner.rfind("nopmd", 0) == 0; }

/// The planners' names, comma-separated, for the usage and errors.
std::string known_planners() {
  std::string out;
  for (const auto& [name, column] : kColumnNames) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}
/// A planner of --planners: its name, and for the RRTConnect ones an optional "@R", the range R
/// for that column alone (--rrtc-range for the others), so that one run compares ranges side by side.
struct PlannerArg {
  std::string name;
  std::optional<double> range;
  /// "@R" (with `at`) or ", range R" as %g prints R; empty without a range of its own.
  std::string range_suffix(const char* at) const {
    if (!range) return "";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%g", at, *range);
    return buf;
  }
};
PlannerArg parse_planner(const std::string& pl) {
  const auto at = pl.find('@');
  if (at == std::string::npos) return {pl, std::nullopt};
  std::size_t used = 0;
  double r = -1.0;
  try {
    r = std::stod(pl.substr(at + 1), &used);
  } catch (const std::exception&) {
  }
  if (used == 0 || used != pl.size() - at - 1 || r < 0) throw std::runtime_error("planner '" + pl + "': expected NAME@RANGE, a range >= 0");
  return {pl.substr(0, at), r};
}
/// The baselines whose motions are the PMD planner's Manhattan ones.
bool is_manhattan(const std::string& name) { return name == "prm-m" || name == "rrtc-m" || name == "rrtc-m-2"; }
std::string planner_label(const PlannerArg& a) { return lookup(kLabels, a.name, a.name) + a.range_suffix(", range "); }
std::string column_name(const PlannerArg& a) { return lookup(kColumnNames, a.name, a.name) + a.range_suffix("@"); }

/// RRTConnect's range for the baselines (BaselineOptions::range, unit cube; 0: OMPL's default,
/// 0.87 here): the better of 0.02 and 0.05 on most grasp goals (plan-benchmark-history.md).
constexpr double kRrtcRange = 0.02;

}  // namespace

int main(int argc, char** argv) {
  taskgrasp::planner::set_ompl_logging(taskgrasp::planner::OmplLogging::kErrors);
  int seeds = 10, first_seed = 1;
  double max_time = 10.0;
  double rrtc_range = kRrtcRange;
  std::vector<std::string> planners{"pmd", "prm", "rrtc"};
  std::vector<std::string> tasks{"can_on_table", "cans_on_desk", "can_in_box", "cans_on_shelf", "t_shape", "sphere"};
  std::vector<std::filesystem::path> include_dirs;  // -I DIR: searched for the specs a task names, as taskgrasp -I
  bool markdown = false;
  bool thesis = false;
  bool no_lift = false;
  taskgrasp::bench::ThesisRunsByTask thesis_runs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "missing value after " << a << "\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--seeds") seeds = std::stoi(next());
    else if (a == "--first-seed") first_seed = std::stoi(next());
    else if (a == "--max-time") max_time = std::stod(next());
    else if (a == "--rrtc-range") rrtc_range = std::stod(next());
    else if (a == "--planners") planners = split(next());
    else if (a == "--tasks") tasks = split(next());
    else if (a == "--markdown") markdown = true;
    else if (a == "--thesis") thesis = true;
    else if (a == "--no-lift") no_lift = true;
    else if (a == "-I" || a == "--include") include_dirs.emplace_back(next());
    else {
      std::cerr << "usage: " << argv[0] << " [--seeds N] [--first-seed K] [--max-time S] [--rrtc-range R] [--planners P,...] [--tasks a,b] [-I DIR] [--markdown] [--thesis] [--no-lift]\n"
                << "planners: " << known_planners() << "\n";
      return 2;
    }
  }
  // Each planner parsed once, in --planners order.
  std::vector<PlannerArg> parsed;
  for (const auto& pl : planners) {
    try {
      PlannerArg a = parse_planner(pl);
      if (lookup(kColumnNames, a.name, "").empty()) throw std::runtime_error("unknown planner '" + pl + "'; known: " + known_planners());
      if (a.range && a.name.rfind("rrtc", 0) != 0) throw std::runtime_error("planner '" + pl + "': only RRTConnect takes a range");
      parsed.push_back(std::move(a));
    } catch (const std::exception& e) {
      std::cerr << e.what() << "\n";
      return 2;
    }
  }
  // PLAN_BENCH_SET is applied run by run; a mistake in it is reported before any run.
  if (const char* v = std::getenv("PLAN_BENCH_SET")) {
    try {
      PlannerParameters check;
      set_parameters(check, v);
    } catch (const std::exception& e) {
      std::cerr << e.what() << "\n";
      return 2;
    }
  }
  grammar::LoadOptions options;
  options.urdf_importer = compiler::import_urdf_hand;
  options.include_dirs = include_dirs;
  // Every task set up before the first run (and the header): a bad one is an error, exit 2.
  std::vector<std::unique_ptr<ApproachSetup>> setups;
  std::vector<std::string> task_names;  // a shipped task's name, or a spec file's stem
  const std::filesystem::path shipped = std::filesystem::path(TASKGRASP_SOURCE_DIR) / "specs/tasks/approach";
  for (const auto& task_arg : tasks) {
    const bool is_file = task_arg.find('/') != std::string::npos || task_arg.ends_with(".yaml");
    const std::string path = is_file ? task_arg : (shipped / (task_arg + ".yaml")).string();
    if (!is_file && !std::filesystem::exists(path)) {
      std::string names;
      std::vector<std::string> known;
      for (const auto& e : std::filesystem::directory_iterator(shipped))
        if (e.path().extension() == ".yaml") known.push_back(e.path().stem().string());
      std::sort(known.begin(), known.end());
      for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
      std::fprintf(stderr, "error: no shipped approach task '%s' (%s has %s); a task of your own is a path or a name ending in .yaml\n",
                   task_arg.c_str(), shipped.string().c_str(), names.c_str());
      return 2;
    }
    try {
      const auto loaded = grammar::load_spec_file(path, options);
      const auto* task = std::get_if<grammar::TaskSpec>(&loaded.spec);
      if (!task) throw std::runtime_error(path + ": not a task spec");
      setups.push_back(make_approach(*task));
      task_names.push_back(is_file ? std::filesystem::path(task_arg).stem().string() : task_arg);
    } catch (const grammar::SpecError& e) {
      std::fprintf(stderr, "%s\n", e.report().c_str());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 2;
    }
  }
  // t_sol: time to find a solution (Table 7.2's first row), before smoothing and re-check;
  // the time limit for failures. t_med/p25/p75/p90/max: the whole plan, smoothing and re-check
  // included.
  // x_pmd: this planner's t_med over the pmd planner's (pmd-1's when pmd does not run), in the
  // same run; x_sol the same for
  // t_sol (the comparison of Table 7.2, whose smoothing time is a row of its own).
  // steps: path_steps() of the returned path; the straight motion's is printed after each task.
  // x_lo, x_hi: the 95% bootstrap interval of x_pmd (ratio_interval: resampled seeds).
  std::printf("# RRTConnect range %g (unit cube; 0: OMPL's default)\n", rrtc_range);
  std::printf("%-14s %-16s %6s %9s %9s %9s %9s %9s %9s %9s %9s %9s %10s %10s %7s %8s %8s %8s %8s\n", "task", "planner", "succ%", "t_med[s]", "t_p25",
              "t_p75", "t_p90", "t_max", "t_sol_med", "samples", "nodes", "checks", "all_checks", "path_pts", "steps", "x_pmd", "x_sol",
              "x_lo", "x_hi");
  // --markdown: the same run as one table, with the thesis's times beside (Tables 7.2-7.4).
  std::string report = "| scene | thesis: PMD planner, mean |";
  std::string rule = "|---|---|";
  // The reference of x: the PMD planner's portfolio, or its one instance when that alone runs.
  const auto runs = [&](const char* name) { return std::find(planners.begin(), planners.end(), name) != planners.end(); };
  const std::string reference = runs("pmd") ? "pmd" : runs("pmd-1") ? "pmd-1" : "";
  const bool has_pmd = !reference.empty();
  for (std::size_t pi = 0; pi < planners.size(); ++pi) {
    const std::string label = planner_label(parsed[pi]);
    if (planners[pi] == reference) report += " " + label + ": success, t [p25, p75], max, t_sol |", rule += "---|";
    else if (has_pmd) report += " " + label + ": success, t, t_sol | x [95%] / x_sol |", rule += "---|---|";
    else report += " " + label + ": success, t, t_sol |", rule += "---|";
  }
  report += " floor: re-checking the straight motion, x it leaves over the fastest baseline; the same for its Manhattan form and the Manhattan baselines; re-checking the cheapest returned path of each seed (median), x it leaves |\n" + rule + "---|\n";
  for (std::size_t ti = 0; ti < tasks.size(); ++ti) {
    const std::string& task_name = task_names[ti];
    std::unique_ptr<ApproachSetup>& setup = setups[ti];
    if (std::getenv("PLAN_BENCH_VERBOSE")) {
      const auto chk = check_path(setup->arm, setup->hand, *setup->model, {setup->problem.start, setup->problem.goal},
                                  setup->problem.start, setup->problem.goal);
      std::fprintf(stderr, "%s: straight start-goal motion: %s\n", task_name.c_str(), chk.ok ? "free" : chk.problem.c_str());
    }
    // Seeds outer, planners inner: each seed's runs are side by side in time, so the machine's
    // load drifts affect every planner alike. The planners' order turns by one each seed, so
    // that none always runs first (after the previous seed's last run, with colder caches).
    // The verbose lines are printed in the planners' order all the same.
    struct Series {
      std::vector<double> times, solution_times, samples, nodes, checks, all_checks, points, steps;
      std::vector<double> rechecks;        ///< seconds to re-check each returned path as the planners do
      std::vector<double> after_solution;  ///< t - t_sol of each solved run
      int ok = 0;
    };
    std::vector<Series> series(planners.size());
    // Per seed, the cheapest re-check of any planner's returned path (the path floor).
    std::vector<double> cheapest_rechecks;
    for (int s = first_seed; s < first_seed + seeds; ++s) {
      std::vector<std::string> lines(planners.size());
      double cheapest = -1.0;
      for (std::size_t turn = 0; turn < planners.size(); ++turn) {
        const std::size_t pi = (turn + static_cast<std::size_t>(s - first_seed)) % planners.size();
        const std::string& pl = planners[pi];
        auto& [times, solution_times, samples, nodes, checks, all_checks, points, steps, rechecks, after_solution, ok] = series[pi];
        PlanResult r;
        PlannerParameters used = setup->parameters;  // the run's, for its path's re-check
        if (is_algorithm_7_4(pl)) {
          PlannerParameters p = setup->parameters;
          p.seed = static_cast<unsigned>(s);
          p.max_seconds = max_time;
          p.use_pmds = pl.rfind("nopmd", 0) != 0;
          if (pl == "pmd-eager") p.lazy_edge_points = -1;  // every edge at full resolution when made (Alg. 7.3)
          if (pl == "pmd-1" || pl == "nopmd-1") p.instances = 1;
          if (pl.ends_with("-thesis")) as_published(p);
          if (no_lift) p.lift_mm = 0.0;
          if (const char* v = std::getenv("PLAN_BENCH_SET"); v && pl == "pmd") set_parameters(p, v);
          if (const char* v = std::getenv("PLAN_BENCH_SAMPLES")) p.samples = std::atol(v);
          if (const char* v = std::getenv("PLAN_BENCH_STRATEGY")) p.strategy = std::string(v) == "sphere" ? ArmStrategy::kSphere : ArmStrategy::kLinear;
          if (!p.use_pmds) p.samples *= 10, p.n_a = 20, p.n_h = 20;  // Table 7.1's values without PMDs
          r = plan_approach(*setup->space, setup->pmds ? &*setup->pmds : nullptr, setup->problem, p);
          used = p;
        } else {
          const PlannerArg& a = parsed[pi];
          const int instances = a.name == "rrtc-2" || a.name == "rrtc-m-2" ? 2 : 1;
          // The same smoothing as the pmd planner's (smoothing_points from PLAN_BENCH_SET too).
          PlannerParameters p = setup->parameters;
          if (const char* v = std::getenv("PLAN_BENCH_SET")) set_parameters(p, v);
          BaselineOptions o;
          o.which = a.name == "prm" || a.name == "prm-m" ? Baseline::kPrm : Baseline::kRrtConnect;
          o.seed = static_cast<unsigned>(s);
          o.max_seconds = max_time;
          o.smooth = p.smooth;
          o.check_factor = p.check_factor;
          o.manhattan = is_manhattan(a.name);
          o.smoothing_points = p.smoothing_points;
          o.instances = instances;
          o.range = a.range.value_or(rrtc_range);
          r = plan_baseline(*setup->space, setup->problem, o);
          used = p;
        }
        const bool solved = r.solved && check_path(setup->arm, setup->hand, *setup->model, r.waypoints, setup->problem.start,
                                                   setup->problem.goal)
                                             .ok;
        if (solved) ++ok;
        if (thesis && is_algorithm_7_4(pl)) thesis_runs[task_name][pl].add(r, solved);
        if (std::getenv("PLAN_BENCH_VERBOSE")) {
          std::string& line = lines[pi];
          appendf(line, "  %s %s seed %d: %s %s; samples %ld arm %ld ik_fail %ld nodes %ld edges %ld checks %ld iter %ld cubes %ld rho %.4g t %.3f t_sol %.3f smooth %.3f pmds",
                       task_name.c_str(), pl.c_str(), s, r.solved ? "solved" : "FAILED", r.reason.c_str(), r.stats.samples,
                       r.stats.arm_samples, r.stats.ik_failures, r.stats.prm_nodes, r.stats.prm_edges, r.stats.collision_checks,
                       r.stats.iterations, r.stats.hypercubes, r.stats.final_rho, r.stats.seconds,
                       r.stats.solution_seconds, r.stats.smoothing_seconds);
          for (const auto& [k, v] : r.stats.pmds_used) appendf(line, " %d:%ld", k, v);
          appendf(line, " conn %ld thumb_rej %ld motion_rej %ld lazy_rej %ld lazy_smooth_rej %ld lift %g", r.stats.connection_attempts,
                       r.stats.thumb_range_rejections, r.stats.motion_rejections, r.stats.lazy_edges_rejected,
                       r.stats.lazy_smoothing_rejected, r.stats.lift_mm);
          if (r.stats.instances > 1)
            appendf(line, " instances %d winner %d all_samples %ld all_checks %ld", r.stats.instances, r.stats.winner,
                    r.stats.all_samples, r.stats.all_collision_checks);
          line += '\n';
        }
        times.push_back(r.stats.seconds);
        solution_times.push_back(solved ? r.stats.solution_seconds : r.stats.seconds);
        samples.push_back(static_cast<double>(r.stats.samples));
        nodes.push_back(static_cast<double>(r.stats.prm_nodes));
        checks.push_back(static_cast<double>(r.stats.collision_checks));
        all_checks.push_back(static_cast<double>(r.stats.all_collision_checks));
        points.push_back(static_cast<double>(r.waypoints.size()));
        if (solved) {
          steps.push_back(path_steps(*setup->space, r.waypoints));
          after_solution.push_back(r.stats.seconds - r.stats.solution_seconds);
          if (const auto t = recheck_seconds(*setup, used, r.waypoints)) {
            rechecks.push_back(*t);
            if (cheapest < 0 || *t < cheapest) cheapest = *t;
          } else {
            std::fprintf(stderr, "%s %s seed %d: the returned path fails the planner's own re-check\n", task_name.c_str(), pl.c_str(), s);
          }
        }
      }
      for (const auto& line : lines) std::fputs(line.c_str(), stderr);
      if (cheapest >= 0) cheapest_rechecks.push_back(cheapest);
    }
    // The reference planner's runs and medians of t and t_sol, the denominators of x_pmd and x_sol.
    const Series* pmd_series = nullptr;
    for (std::size_t pi = 0; pi < planners.size(); ++pi)
      if (planners[pi] == reference) pmd_series = &series[pi];
    const double pmd_t = pmd_series ? quantile(pmd_series->times, 0.5) : 0.0;
    const double pmd_t_sol = pmd_series ? quantile(pmd_series->solution_times, 0.5) : 0.0;
    appendf(report, "| %s | %s |", task_name.c_str(), thesis_time(task_name).c_str());
    for (std::size_t pi = 0; pi < planners.size(); ++pi) {
      const std::string& pl = planners[pi];
      const auto& [times, solution_times, samples, nodes, checks, all_checks, points, steps, rechecks, after_solution, ok] = series[pi];
      char ratio[32] = "-", ratio_sol[32] = "-", ratio_lo[32] = "-", ratio_hi[32] = "-";  // no pmd run to compare with
      const double x = pmd_t > 0 ? quantile(times, 0.5) / pmd_t : 0.0;
      const double x_sol = pmd_t_sol > 0 ? quantile(solution_times, 0.5) / pmd_t_sol : 0.0;
      const auto [x_lo, x_hi] = pmd_series && pmd_t > 0 ? ratio_interval(times, pmd_series->times) : std::pair{0.0, 0.0};
      if (pmd_t > 0) std::snprintf(ratio, sizeof ratio, "%.2f", x);
      if (pmd_t_sol > 0) std::snprintf(ratio_sol, sizeof ratio_sol, "%.2f", x_sol);
      if (pmd_series && pmd_t > 0) {
        std::snprintf(ratio_lo, sizeof ratio_lo, "%.2f", x_lo);
        std::snprintf(ratio_hi, sizeof ratio_hi, "%.2f", x_hi);
      }
      const double success = 100.0 * ok / seeds;
      if (pl == reference)
        appendf(report, " %.0f%%, %.3f [%.3f, %.3f], %.3f, %.3f |", success, quantile(times, 0.5), quantile(times, 0.25),
                quantile(times, 0.75), quantile(times, 1.0), quantile(solution_times, 0.5));
      else if (pmd_series)
        appendf(report, " %.0f%%, %.3f, %.3f | %.1f [%.1f, %.1f] / %.1f |", success, quantile(times, 0.5), quantile(solution_times, 0.5),
                x, x_lo, x_hi, x_sol);
      else
        appendf(report, " %.0f%%, %.3f, %.3f |", success, quantile(times, 0.5), quantile(solution_times, 0.5));
      std::printf("%-14s %-16s %6.1f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.0f %9.0f %9.0f %10.0f %10.1f %7.0f %8s %8s %8s %8s\n", task_name.c_str(),
                  column_name(parsed[pi]).c_str(),
                  100.0 * ok / seeds, quantile(times, 0.5), quantile(times, 0.25), quantile(times, 0.75), quantile(times, 0.9),
                  quantile(times, 1.0), quantile(solution_times, 0.5),
                  quantile(samples, 0.5),
                  quantile(nodes, 0.5), quantile(checks, 0.5), quantile(all_checks, 0.5), quantile(points, 0.5), steps.empty() ? 0.0 : quantile(steps, 0.5), ratio, ratio_sol, ratio_lo, ratio_hi);
      std::fflush(stdout);
    }
    std::printf("# %s: the straight start-goal motion passes %.0f configurations at the planner's resolution\n", task_name.c_str(),
                path_steps(*setup->space, {setup->problem.start, setup->problem.goal}));
    // The floors, and what they leave of x against the fastest baseline of this run (of the
    // Manhattan ones, for the Manhattan floor).
    const auto& pp = setup->parameters;
    const double floor_s = recheck_floor_seconds(*setup->space, *setup->model, setup->problem.start, setup->problem.goal, pp.check_factor, false);
    const double floor_m = recheck_floor_seconds(*setup->space, *setup->model, setup->problem.start, setup->problem.goal, pp.check_factor, true);
    const auto fastest = [&](bool manhattan_only) {
      std::pair<double, std::string> best{0.0, "-"};
      for (std::size_t pi = 0; pi < planners.size(); ++pi) {
        const std::string& pl = planners[pi];
        if (is_algorithm_7_4(pl)) continue;
        if (manhattan_only && !is_manhattan(parsed[pi].name)) continue;
        const double t = quantile(series[pi].times, 0.5);
        if (best.second == "-" || t < best.first) best = {t, planner_label(parsed[pi])};
      }
      return best;
    };
    const auto [fast_s, fast_s_name] = fastest(false);
    const auto [fast_m, fast_m_name] = fastest(true);
    std::printf("# %s: re-checking that motion at %gx takes about %.2f ms, its Manhattan form %.2f ms (two threads, ideally split)",
                task_name.c_str(), pp.check_factor, 1e3 * floor_s, 1e3 * floor_m);
    if (fast_s_name != "-") std::printf("; that leaves x at most about %.1f over %s", fast_s / floor_s, fast_s_name.c_str());
    if (fast_m_name != "-") std::printf(", %.1f over %s", fast_m / floor_m, fast_m_name.c_str());
    std::printf("\n");
    // The path floor: the re-check of the paths actually returned (measured, not estimated).
    // Per seed the cheapest of the planners' paths; no plan that returns a path like these can
    // take less, whatever its search costs.
    const double floor_p = quantile(cheapest_rechecks, 0.5);
    std::printf("# %s: re-checking the returned paths takes a median of", task_name.c_str());
    for (std::size_t pi = 0; pi < planners.size(); ++pi)
      std::printf("%s %.2f ms (%s)", pi ? "," : "", 1e3 * quantile(series[pi].rechecks, 0.5), planner_label(parsed[pi]).c_str());
    std::printf("; the cheapest path of each seed %.2f ms", 1e3 * floor_p);
    if (fast_s_name != "-" && floor_p > 0) std::printf(", which leaves x at most about %.1f over %s", fast_s / floor_p, fast_s_name.c_str());
    if (pmd_series)
      std::printf("; %s spends a median %.2f ms after its solution (smoothing and re-check)", reference.c_str(),
                  1e3 * quantile(pmd_series->after_solution, 0.5));
    std::printf("\n");
    appendf(report, " %.2f ms", 1e3 * floor_s);
    if (fast_s_name != "-") appendf(report, ", %.0fx", fast_s / floor_s);
    appendf(report, "; %.2f ms", 1e3 * floor_m);
    if (fast_m_name != "-") appendf(report, ", %.0fx", fast_m / floor_m);
    appendf(report, "; %.2f ms", 1e3 * floor_p);
    if (fast_s_name != "-" && floor_p > 0) appendf(report, ", %.1fx", fast_s / floor_p);
    report += " |";
    report += '\n';
  }
  if (markdown) {
    std::printf("\nSeeds %d-%d, %g s limit, RRTConnect range %g (unit cube; 0: OMPL's default); times in s (medians; t the whole plan, t_sol to a solution); x: the\n"
                "planner's median t over the PMD planner's (%s), [95%% bootstrap interval over seeds]; x_sol: the same for t_sol.\n\n%s",
                first_seed, first_seed + seeds - 1, max_time, rrtc_range, reference == "pmd" ? "2 instances" : "1 instance",
                report.c_str());
  }
  // --thesis: Tables 7.2-7.4 in the thesis's rows (means), beside its numbers (thesis_tables.h).
  if (thesis) std::printf("\n%s", taskgrasp::bench::thesis_tables(thesis_runs).c_str());
  return 0;
}
