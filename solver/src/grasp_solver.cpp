#include "taskgrasp/solver/grasp_solver.h"

#include "taskgrasp/compiler/configuration.h"
#include "taskgrasp/solver/lp_contractor.h"
#include "taskgrasp/solver/newton.h"
#include "taskgrasp/solver/posture_search.h"
#include "taskgrasp/solver/propagation.h"

#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

namespace taskgrasp::solver {
namespace {

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a * 0x9e3779b97f4a7c15ULL + b + 0x632be59bd9b4e019ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// Turns converged postures into verified points of the original system.
class Lifter {
 public:
  Lifter(const grammar::TaskSpec& task, const compiler::System& original)
      : task_(task), original_(original), newton_(original) {
    // values_at builds the full (uneliminated) system's values; map them by name.
    const auto full = compiler::build_system(task, {});
    for (const auto& v : original.variables) index_.push_back(full.system.index_of(v.name));
  }

  std::optional<std::vector<double>> lift(const compiler::Configuration& cfg, double accept) const {
    const std::vector<double> all = compiler::values_at(task_, {}, cfg);
    std::vector<double> x(index_.size());
    for (std::size_t i = 0; i < index_.size(); ++i) {
      if (index_[i] < 0) return std::nullopt;
      x[i] = all[static_cast<std::size_t>(index_[i])];
    }
    NewtonResult r = newton_.polish(std::move(x));
    if (!(r.relative_residual <= accept)) return std::nullopt;
    for (std::size_t i = 0; i < r.x.size(); ++i) {
      const auto& rg = original_.variables[i].range;
      if (r.x[i] < rg.lo || r.x[i] > rg.hi) return std::nullopt;
    }
    return r.x;
  }

 private:
  const grammar::TaskSpec& task_;
  const compiler::System& original_;
  NewtonSolver newton_;
  std::vector<int> index_;
};

/// The contact-parameter ranges of a box, as posture-search bounds.
PostureBounds bounds_of(const grammar::TaskSpec& task, const compiler::System& original, const Box& box) {
  PostureBounds b;
  for (const auto& c : task.contacts) {
    std::array<std::array<double, 2>, 4> p{};
    const char* names[4] = {"u", "v", "s", "t"};
    for (std::size_t k = 0; k < 4; ++k) {
      const int i = original.index_of("contact[" + c.name() + "]." + names[k]);
      p[k] = i < 0 ? std::array<double, 2>{0.0, 1.0}
                   : std::array<double, 2>{box.x[static_cast<std::size_t>(i)].lo, box.x[static_cast<std::size_t>(i)].hi};
    }
    b.params[c.name()] = p;
  }
  return b;
}

}  // namespace

GraspSolveResult solve_grasp(const grammar::TaskSpec& task, const compiler::System& original,
                             const compiler::System& canonical, const GraspSolveOptions& options, const Progress& progress) {
  const Deadline deadline(options.search.max_seconds, options.search.clock);
  const int workers = std::max(1, options.search.threads);
  GraspSolveResult out;
  const PostureSearch posture(task);
  const Lifter lifter(task, original);
  std::atomic<long> posture_runs{0};

  // Refusals by the caller's acceptance test: counted, and the first one's reason kept by the
  // lowest key (root attempt index, then box id after them) so that it does not depend on
  // thread timing.
  std::mutex accept_mutex;
  std::atomic<long> refused{0};
  std::uint64_t first_refusal_key = ~std::uint64_t{0};
  std::string first_refusal;
  std::exception_ptr accept_error;  // under accept_mutex
  std::atomic<bool> accept_failed{false};
  using Found = std::optional<std::pair<compiler::Configuration, std::vector<double>>>;
  auto attempt = [&](const PostureBounds& b, std::uint64_t seed, std::uint64_t key) -> Found {
    if (accept_failed.load(std::memory_order_relaxed)) return std::nullopt;  // the search is over but for its unwinding
    ++posture_runs;
    PostureResult r = posture.solve(b, seed, deadline);
    if (!r.converged) return std::nullopt;
    auto x = lifter.lift(r.config, options.accept_residual);
    if (!x) return std::nullopt;
    compiler::Configuration cfg = compiler::configuration_from_point(task, original, *x);
    if (options.accept) {
      const std::lock_guard<std::mutex> lock(accept_mutex);
      // An exception from the caller's test must not escape a worker thread (std::terminate):
      // the first is kept and rethrown once the search is over, and every later point refused.
      if (accept_error) return std::nullopt;
      std::optional<std::string> why;
      try {
        why = options.accept(cfg);
      } catch (...) {
        accept_error = std::current_exception();
        accept_failed = true;
        return std::nullopt;
      }
      if (why) {
        ++refused;
        if (key < first_refusal_key) {
          first_refusal_key = key;
          first_refusal = std::move(*why);
        }
        return std::nullopt;
      }
    }
    return std::make_pair(std::move(cfg), std::move(*x));
  };

  // 0. Propagation on the initial box (tens of microseconds): a task whose contacts are out of
  //    reach is usually proven infeasible here, before any sampling.
  Box root = Box::initial(canonical);
  {
    PropagationContractor hc4(canonical);
    out.stats.boxes = 1;
    out.stats.contractions["hc4"] = 1;
    if (hc4.contract(root) == Contraction::kEmpty) {
      out.stats.discarded = 1;
      out.stats.emptied["hc4"] = 1;
      out.status = SearchStatus::kExhausted;
      out.reason = "every box discarded";
      out.stats.seconds = deadline.elapsed();
      return out;
    }
  }
  // 1. Root sampling, in rounds of `workers` attempts; the smallest successful index wins.
  //    Points refused by the acceptance test extend the rounds to refused_root_attempts: the
  //    equations are easy there, and another draw is cheaper than the tree.
  const PostureBounds root_bounds = bounds_of(task, original, root);
  int root_limit = options.root_attempts;
  for (int first = 0; first < root_limit && !out.point && !deadline.passed(); first += workers) {
    const int n = std::min(workers, root_limit - first);
    std::vector<Found> found(static_cast<std::size_t>(n));
    std::vector<std::thread> threads;
    auto run = [&](int i) {
      const auto k = static_cast<std::uint64_t>(first + i);
      found[static_cast<std::size_t>(i)] = attempt(root_bounds, mix(options.seed, k), k);
    };
    for (int i = 1; i < n; ++i) threads.emplace_back(run, i);
    run(0);
    for (auto& t : threads) t.join();
    for (int i = 0; i < n; ++i)
      if (found[static_cast<std::size_t>(i)]) {
        out.config = std::move(found[static_cast<std::size_t>(i)]->first);
        out.point = std::move(found[static_cast<std::size_t>(i)]->second);
        out.root_attempt = first + i;
        break;
      }
    if (refused > 0) root_limit = std::max(root_limit, options.refused_root_attempts);
  }

  std::vector<std::unique_ptr<PropagationContractor>> hc4;
  std::vector<std::unique_ptr<LpContractor>> lp;
  if (!out.point) {
    // 2. Branch and prune with the local search on every box.
    std::vector<std::vector<Contractor*>> sets;
    LpContractorOptions lpo;
    lpo.selection = LpContractorOptions::Selection::kRoundRobin;
    lpo.budget = options.lp_budget;
    lpo.stall_lps = options.lp_stall;
    for (int w = 0; w < workers; ++w) {
      hc4.push_back(std::make_unique<PropagationContractor>(canonical));
      sets.push_back({hc4.back().get()});
      if (options.use_lp) {
        lp.push_back(std::make_unique<LpContractor>(canonical, lpo));
        sets.back().push_back(lp.back().get());
      }
    }
    NodeLocalSolver local = [&](const Box& box, const NodeContext& where) -> std::optional<std::vector<double>> {
      const PostureBounds b = bounds_of(task, original, box);
      for (int j = 0; j < options.box_attempts && !deadline.passed(); ++j)
        if (auto f = attempt(b, mix(mix(options.seed, where.id), static_cast<std::uint64_t>(j) + 1000003ULL),
                             (std::uint64_t{1} << 62) + where.id))
          return std::move(f->second);
      return std::nullopt;
    };
    std::vector<int> split;
    for (int i = 0; i < original.nv(); ++i)
      if (original.variables[static_cast<std::size_t>(i)].range.width() > 0) split.push_back(i);
    SearchOptions so = options.search;
    so.max_seconds = std::max(0.0, deadline.remaining());
    so.max_boxes = options.search.max_boxes - 1;  // the root's propagation above was the first box
    SearchResult res = branch_and_prune(root, sets, local, split, so, progress);
    res.stats.contractions["hc4"] += out.stats.contractions["hc4"];
    res.stats.boxes += 1;
    out.stats = res.stats;
    out.reason = res.reason;
    out.status = res.status;
    if (res.point) {
      out.point = std::move(res.point);
      out.config = compiler::configuration_from_point(task, original, *out.point);
    }
    for (const auto& l : lp) out.lps += l->stats().lps;
  } else {
    out.status = SearchStatus::kFound;
    out.reason = "solution found by root sampling";
  }
  if (accept_error) std::rethrow_exception(accept_error);
  out.posture_runs = posture_runs.load();
  out.refused = refused.load();
  out.first_refusal = std::move(first_refusal);
  // With refusals, the small boxes' points may have been verified, then refused: said so.
  if (out.refused > 0 && out.reason == kSmallBoxesRemain) out.reason = "small boxes remain in which no accepted solution was found";
  out.stats.seconds = deadline.elapsed();
  if (out.point) out.certificate = certify(original, *out.point);  // bounded: not cut by the deadline (deadline.h)
  return out;
}

}  // namespace taskgrasp::solver
