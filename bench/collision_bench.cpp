// Cost of one collision check of the plan stage (issue 4), per approach scene: HandArmSpace::valid
// (the full model: self and environment pairs) and check_path (the independent re-check) on a
// fixed, seeded set of configurations near each task's start-goal segment, the region every
// planner here samples. Counters: the fraction of free configurations (free checks test every
// pair; a colliding one stops at the first colliding pair).
// Usage: taskgrasp_collision_bench [--benchmark_filter=...] (Google Benchmark flags)
#include "taskgrasp/compiler/urdf_import.h"
#include "taskgrasp/grammar/loader.h"
#include "taskgrasp/planner/approach_task.h"
#include "taskgrasp/planner/path_check.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace taskgrasp;
using namespace taskgrasp::planner;

const ApproachSetup& setup_of(const std::string& task) {
  static std::map<std::string, std::unique_ptr<ApproachSetup>> cache;
  auto& s = cache[task];
  if (!s) {
    grammar::LoadOptions options;
    options.urdf_importer = compiler::import_urdf_hand;
    const auto loaded = grammar::load_spec_file(std::string(TASKGRASP_SOURCE_DIR) + "/specs/tasks/approach/" + task + ".yaml", options);
    s = make_approach(std::get<grammar::TaskSpec>(loaded.spec));
  }
  return *s;
}

/// 1000 configurations: points of the start-goal segment (normalised) plus a uniform offset of
/// half-size 0.05 in every coordinate, clamped to [0, 1]; seed 1.
std::vector<Eigen::VectorXd> near_segment(const ApproachSetup& s) {
  const Eigen::VectorXd a = s.space->to_unit(s.problem.start), b = s.space->to_unit(s.problem.goal);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> d(0.0, 1.0), off(-0.05, 0.05);
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < 1000; ++i) {
    Eigen::VectorXd u = a + d(rng) * (b - a);
    for (int k = 0; k < u.size(); ++k) u(k) = std::clamp(u(k) + off(rng), 0.0, 1.0);
    out.push_back(u);
  }
  return out;
}

void BM_Valid(benchmark::State& state, std::string task) {
  const ApproachSetup& s = setup_of(task);
  const auto configs = near_segment(s);
  long free = 0, n = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const bool ok = s.space->valid(configs[i]);
    free += ok;
    ++n;
    i = (i + 1) % configs.size();
    benchmark::DoNotOptimize(ok);
  }
  state.counters["free"] = static_cast<double>(free) / static_cast<double>(n);
}

/// The re-check (check_path, default resolution) of a short arm motion from the start, on
/// range(0) threads.
void BM_CheckPathFree(benchmark::State& state, std::string task) {
  const ApproachSetup& s = setup_of(task);
  // The start, then the start with the arm moved 0.02 (normalised) on every joint towards the
  // goal, hand unchanged (free on some scenes, colliding part way on others: see `ok`).
  Eigen::VectorXd a = s.space->to_unit(s.problem.start);
  const Eigen::VectorXd b = s.space->to_unit(s.problem.goal);
  Eigen::VectorXd m = a;
  m.head(HandArmSpace::kArm) += 0.02 * (b - a).head(HandArmSpace::kArm).cwiseSign();
  const std::vector<Configuration> path{s.problem.start, s.space->from_unit(m)};
  long configurations = 0;
  bool ok = false;
  PathCheckOptions o;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const PathCheck c = check_path(s.arm, s.hand, *s.model, path, path.front(), path.back(), o);
    configurations = c.configurations;
    ok = c.ok;
  }
  state.counters["configs"] = static_cast<double>(configurations);
  state.counters["ok"] = ok;
  state.SetItemsProcessed(state.iterations() * configurations);
}

const char* kTasks[] = {"can_on_table", "cans_on_desk", "can_in_box", "cans_on_shelf", "t_shape", "sphere"};

int reg = [] {
  for (const char* t : kTasks) {
    benchmark::RegisterBenchmark((std::string("valid/") + t).c_str(), BM_Valid, std::string(t))->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((std::string("check_path/") + t).c_str(), BM_CheckPathFree, std::string(t))
        ->Arg(1)
        ->Arg(2)
        ->ArgName("threads")
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
