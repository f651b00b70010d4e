// Compile time per shipped task (load + validate + build the original system + canonical form).
// Target (issue 2): under 20 ms for each thesis Table 3.2 task.
#include "taskgrasp/compiler/ir_text.h"
#include "taskgrasp/runtime/compiled_task.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

void BM_Compile(benchmark::State& state, std::string task) {
  const std::string path = std::string(TASKGRASP_SOURCE_DIR) + "/specs/tasks/" + task + ".yaml";
  const auto opts = taskgrasp::runtime::default_load_options();
  int nv = 0, ne = 0;
  for (auto _ : state) {
    auto t = taskgrasp::runtime::compile_task_file(path, opts);
    nv = t.original.nv();
    ne = t.canonical.ne();
    benchmark::DoNotOptimize(t);
  }
  state.counters["nv"] = nv;
  state.counters["canonical_ne"] = ne;
}

void BM_CompileAndPrint(benchmark::State& state, std::string task) {
  const std::string path = std::string(TASKGRASP_SOURCE_DIR) + "/specs/tasks/" + task + ".yaml";
  const auto opts = taskgrasp::runtime::default_load_options();
  for (auto _ : state) {
    auto t = taskgrasp::runtime::compile_task_file(path, opts);
    benchmark::DoNotOptimize(taskgrasp::compiler::print_system(t.original));
    benchmark::DoNotOptimize(taskgrasp::compiler::print_system(t.canonical));
  }
}

const char* kTasks[] = {"scalpel/upholding", "scalpel/handling", "scalpel/incision",  "teapot/lid_lifting", "teapot/service",
                        "teapot/transportation", "guitar/tuning", "guitar/playing", "guitar/holding"};

int reg = [] {
  for (const char* t : kTasks) {
    benchmark::RegisterBenchmark((std::string("compile/") + t).c_str(), BM_Compile, std::string(t))->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("compile+print/") + t).c_str(), BM_CompileAndPrint, std::string(t))->Unit(benchmark::kMillisecond);
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
