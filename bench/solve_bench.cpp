// The solve benchmark of issue 3: per task, the system size, wall time (median and range over
// repetitions, 1 and 2 threads measured side by side in the same run), boxes, LPs and the
// certificate; then the shipped infeasible examples. Prints a Markdown table.
//
//   ./build/bin/taskgrasp_solve_bench [--repetitions N] [--seeds N] [TASK.yaml ...]
//
// Each repetition uses a different seed (1..N), so the table shows the spread over seeds, not
// only timing noise. Timings exclude compilation (see taskgrasp_bench for that).
#include "taskgrasp/runtime/compiled_task.h"
#include "taskgrasp/runtime/grasp_artefact.h"
#include "taskgrasp/solver/grasp_solver.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace taskgrasp;

struct Row {
  std::string task;
  int nv = 0, ne = 0, d = 0;
  std::vector<double> seconds[2];
  std::vector<long> boxes[2], lps[2];
  std::string status, certificate;
  int verified = 0, runs = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

const char* status_name(solver::SearchStatus s) {
  switch (s) {
    case solver::SearchStatus::kFound: return "feasible";
    case solver::SearchStatus::kExhausted: return "infeasible";
    case solver::SearchStatus::kLimit: return "limit";
  }
  return "?";
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  std::vector<std::string> tasks;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repetitions") && i + 1 < argc) reps = std::atoi(argv[++i]);
    else tasks.push_back(argv[i]);
  }
  const std::string root = TASKGRASP_SOURCE_DIR;
  if (tasks.empty()) {
    for (const char* t : {"scalpel/upholding", "scalpel/handling", "scalpel/incision", "teapot/lid_lifting", "teapot/service",
                          "teapot/transportation", "guitar/tuning", "guitar/playing", "guitar/holding"})
      tasks.push_back(root + "/specs/tasks/" + t + ".yaml");
    for (const char* t : {"far_pinch", "palm_and_tip_apart", "spread_fingers", "scalpel_flat_on_palm", "scalpel_incision_palm_web"})
      tasks.push_back(root + "/examples/infeasible/" + t + ".yaml");
  }
  std::vector<Row> rows;
  for (const auto& path : tasks) {
    const runtime::CompiledTask t = runtime::compile_task_file(path, runtime::default_load_options());
    Row row;
    row.task = t.task().name;
    row.nv = t.original.nv();
    row.ne = t.original.ne();
    row.d = t.original.predicted_dimension();
    for (int rep = 0; rep < reps; ++rep)
      for (int threads : {1, 2}) {  // side by side: 1 then 2 threads for each seed
        solver::GraspSolveOptions o;
        o.seed = static_cast<std::uint64_t>(rep + 1);
        o.search.threads = threads;
        o.search.max_seconds = 60.0;
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = solver::solve_grasp(t.task(), t.original, t.canonical, o);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const int k = threads - 1;
        row.seconds[k].push_back(s);
        row.boxes[k].push_back(r.stats.boxes);
        row.lps[k].push_back(r.lps);
        row.status = status_name(r.status);
        ++row.runs;
        if (r.config && runtime::check_grasp(t.task(), *r.config).ok(1e-8)) ++row.verified;
        row.certificate = r.status == solver::SearchStatus::kFound
                              ? (r.certificate.proven ? "krawczyk" : "residual")
                              : (r.status == solver::SearchStatus::kExhausted ? "proof" : "none");
      }
    std::fprintf(stderr, "%s done\n", row.task.c_str());
    rows.push_back(std::move(row));
  }
  std::printf("| task | nv | ne | d | status | certificate | verified | 1 thread: median s [min, max] | 2 threads: median s [min, max] | ratio 1/2 | boxes (1 thr, median) | LPs (1 thr, median) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> feasible_medians;
  for (const auto& r : rows) {
    auto mm = [](const std::vector<double>& v) {
      char b[64];
      std::snprintf(b, sizeof b, "%.3f [%.3f, %.3f]", median(v), *std::min_element(v.begin(), v.end()),
                    *std::max_element(v.begin(), v.end()));
      return std::string(b);
    };
    std::vector<double> bx(r.boxes[0].begin(), r.boxes[0].end()), lp(r.lps[0].begin(), r.lps[0].end());
    std::printf("| %s | %d | %d | %d | %s | %s | %d/%d | %s | %s | %.2f | %.0f | %.0f |\n", r.task.c_str(), r.nv, r.ne, r.d,
                r.status.c_str(), r.certificate.c_str(), r.verified, r.status == "feasible" ? r.runs : 0,
                mm(r.seconds[0]).c_str(), mm(r.seconds[1]).c_str(), median(r.seconds[0]) / std::max(1e-9, median(r.seconds[1])),
                median(bx), median(lp));
  }
  std::printf("\n%d repetitions (seeds 1..%d) per task and thread count; seconds exclude compilation.\n", reps, reps);
  return 0;
}
