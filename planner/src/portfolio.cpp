#include "portfolio.h"

#include <thread>

namespace taskgrasp::planner {

std::vector<PlanResult> run_instances(int n, const InstanceRun& run, const std::function<void(int)>& on_error, Launch when) {
  std::vector<PlanResult> results(static_cast<std::size_t>(n), PlanResult{false, "not started", {}, {}});
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  std::vector<std::thread> threads;
  const std::function<void()> no_op = [] {};
  std::function<void()> launch;
  const auto instance = [&](int k) {
    try {
      results[static_cast<std::size_t>(k)] = run(k, k == 0 ? launch : no_op);
    } catch (...) {
      errors[static_cast<std::size_t>(k)] = std::current_exception();
      on_error(k);
    }
  };
  launch = [&] {
    if (threads.empty())
      for (int k = 1; k < n; ++k) threads.emplace_back(instance, k);
  };
  if (when == Launch::kAtOnce) launch();
  instance(0);
  for (auto& t : threads) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return results;
}

PlanResult portfolio_result(std::vector<PlanResult>& results, int winner, std::chrono::steady_clock::time_point t0) {
  long all_samples = 0, all_checks = 0;
  for (const auto& r : results) {
    all_samples += r.stats.samples;
    all_checks += r.stats.collision_checks;
  }
  PlanResult out = std::move(results[static_cast<std::size_t>(winner)]);
  out.stats.instances = static_cast<int>(results.size());
  out.stats.winner = winner;
  out.stats.all_samples = all_samples;
  out.stats.all_collision_checks = all_checks;
  out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace taskgrasp::planner
