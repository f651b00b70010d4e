#include "taskgrasp/solver/branch_and_prune.h"

#include <deque>
#include <stdexcept>
#include <thread>

namespace taskgrasp::solver {
namespace {

struct Node {
  Box box;
  NodeContext where;
};

/// Largest width of the split variables relative to their initial width.
double relative_size(const Box& b, const Box& initial, const std::vector<int>& vars, int* widest) {
  double best = -1.0;
  for (int v : vars) {
    const auto k = static_cast<std::size_t>(v);
    const double w0 = initial.x[k].hi - initial.x[k].lo;
    if (w0 <= 0) continue;
    const double r = (b.x[k].hi - b.x[k].lo) / w0;
    if (r > best) {
      best = r;
      if (widest) *widest = v;
    }
  }
  return best;
}

double max_abs_width(const Box& b, const std::vector<int>& vars) {
  double w = 0;
  for (int v : vars) w = std::max(w, b.x[static_cast<std::size_t>(v)].hi - b.x[static_cast<std::size_t>(v)].lo);
  return w;
}

std::uint64_t child_id(std::uint64_t parent, int side) {  // splitmix64 of the path
  std::uint64_t z = parent * 2 + static_cast<std::uint64_t>(side) + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// What processing one box produced; merged into the search in box order.
struct Outcome {
  bool interrupted = false;  ///< the deadline passed first: the box (in children) is unprocessed
  bool empty = false;
  bool local_tried = false;
  std::optional<std::vector<double>> point;
  bool solution_box = false;  ///< small, or nothing left to split
  std::vector<Node> children;
  std::map<std::string, long> contractions, emptied;
};

Outcome process(Node node, const Box& initial, const std::vector<Contractor*>& contractors, const NodeLocalSolver& local,
                const std::vector<int>& split_variables, const SearchOptions& o, const Deadline& deadline) {
  Outcome out;
  Box& b = node.box;
  // Past the deadline the box goes back as it is (contracted so far, which is sound).
  auto interrupt = [&] {
    out.interrupted = true;
    out.children.push_back(std::move(node));
    return std::move(out);
  };
  // Contract to a fixpoint (while the box keeps shrinking significantly).
  for (int round = 0; round < 50 && !out.empty; ++round) {
    const double before = relative_size(b, initial, split_variables, nullptr);
    for (Contractor* c : contractors) {
      if (deadline.passed()) return interrupt();
      ++out.contractions[c->name()];
      if (c->contract_until(b, deadline) == Contraction::kEmpty) {
        ++out.emptied[c->name()];
        out.empty = true;
        break;
      }
    }
    if (out.empty) return out;
    const double after = relative_size(b, initial, split_variables, nullptr);
    if (!(after < (1.0 - o.min_shrink) * before)) break;
  }
  if (deadline.passed()) return interrupt();
  const bool small = max_abs_width(b, split_variables) < o.sigma;
  if (local && (small || node.where.id % static_cast<std::uint64_t>(std::max(1, o.local_every)) == 0 || node.where.depth == 0)) {
    out.local_tried = true;
    out.point = local(b, node.where);
  }
  int widest = -1;
  relative_size(b, initial, split_variables, &widest);
  if (small || widest < 0) {
    out.solution_box = true;
    out.children.push_back(std::move(node));  // kept as the solution box
    return out;
  }
  const auto k = static_cast<std::size_t>(widest);
  const double mid = 0.5 * (b.x[k].lo + b.x[k].hi);
  Node left{b, {child_id(node.where.id, 0), node.where.depth + 1, 0}};
  Node right{b, {child_id(node.where.id, 1), node.where.depth + 1, 0}};
  left.box.x[k].hi = mid;
  right.box.x[k].lo = mid;
  out.children.push_back(std::move(left));
  out.children.push_back(std::move(right));
  return out;
}

}  // namespace

SearchResult branch_and_prune(const Box& initial, const std::vector<Contractor*>& contractors, const LocalSolver& local,
                              const std::vector<int>& split_variables, const SearchOptions& o, const Progress& progress) {
  SearchOptions one = o;
  one.threads = 1;
  NodeLocalSolver nl;
  if (local) nl = [&](const Box& b, const NodeContext&) { return local(b); };
  return branch_and_prune(initial, std::vector<std::vector<Contractor*>>{contractors}, nl, split_variables, one, progress);
}

SearchResult branch_and_prune(const Box& initial, const std::vector<std::vector<Contractor*>>& contractors,
                              const NodeLocalSolver& local, const std::vector<int>& split_variables, const SearchOptions& o,
                              const Progress& progress) {
  if (contractors.empty()) throw std::invalid_argument("branch_and_prune: no worker");
  const Deadline deadline(o.max_seconds, o.clock);
  double last_report = 0.0;
  const std::size_t workers = contractors.size();
  SearchResult res;
  std::deque<Node> pending;
  pending.push_back({initial, {1, 0, 0}});
  bool unverified = false;
  auto elapsed = [&] { return deadline.elapsed(); };

  while (!pending.empty()) {
    if (deadline.passed()) {
      res.reason = "time limit";
      break;
    }
    if (res.stats.boxes >= o.max_boxes) {
      res.reason = "box limit";
      break;
    }
    // A batch in sequential order: the top of the stack (depth-first) or the queue's front.
    std::vector<Node> batch;
    while (!pending.empty() && batch.size() < workers && res.stats.boxes + static_cast<long>(batch.size()) < o.max_boxes) {
      if (o.depth_first) {
        batch.push_back(std::move(pending.back()));
        pending.pop_back();
      } else {
        batch.push_back(std::move(pending.front()));
        pending.pop_front();
      }
    }
    std::vector<Outcome> outcomes(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) batch[i].where.worker = static_cast<int>(i);
    if (batch.size() == 1) {
      outcomes[0] = process(std::move(batch[0]), initial, contractors[0], local, split_variables, o, deadline);
    } else {
      std::vector<std::thread> threads;
      for (std::size_t i = 1; i < batch.size(); ++i)
        threads.emplace_back(
            [&, i] { outcomes[i] = process(std::move(batch[i]), initial, contractors[i], local, split_variables, o, deadline); });
      outcomes[0] = process(std::move(batch[0]), initial, contractors[0], local, split_variables, o, deadline);
      for (auto& t : threads) t.join();
    }
    // Merge in box order; children of earlier boxes end nearer the top of the stack.
    int depth = 0;
    std::vector<Node> to_push;
    bool interrupted = false;
    for (Outcome& out : outcomes) {
      for (const auto& [n, c] : out.contractions) res.stats.contractions[n] += c;
      for (const auto& [n, c] : out.emptied) res.stats.emptied[n] += c;
      if (out.interrupted) {  // not processed: back on the stack, and the search stops
        interrupted = true;
        to_push.push_back(std::move(out.children.front()));
        continue;
      }
      ++res.stats.boxes;
      if (out.local_tried) ++res.stats.local_attempts;
      if (out.empty) {
        ++res.stats.discarded;
        continue;
      }
      if (!out.children.empty()) depth = std::max(depth, out.children.front().where.depth);
      if (out.point && !res.point) {
        res.point = std::move(out.point);
        res.status = SearchStatus::kFound;
        if (o.depth_first) {
          res.reason = "solution found";
          res.stats.seconds = elapsed();
          return res;
        }
      }
      if (out.solution_box) {
        ++res.stats.solution_boxes;
        res.solution_boxes.push_back(std::move(out.children.front().box));
        if (!res.point) unverified = true;
        continue;
      }
      ++res.stats.splits;
      res.stats.max_depth = std::max(res.stats.max_depth, out.children.front().where.depth);
      for (auto& c : out.children) to_push.push_back(std::move(c));
    }
    if (o.depth_first) {
      // Push so that the first box's left child is popped first.
      for (auto it = to_push.rbegin(); it != to_push.rend(); ++it) pending.push_back(std::move(*it));
    } else {
      for (auto& c : to_push) pending.push_back(std::move(c));
    }
    if (interrupted) {
      res.reason = "time limit";
      break;
    }
    if (progress && elapsed() - last_report > 0.5) {
      last_report = elapsed();
      res.stats.seconds = last_report;
      progress(res.stats, depth);
    }
  }
  res.stats.seconds = elapsed();
  if (res.point) {
    res.status = SearchStatus::kFound;
    if (res.reason.empty()) res.reason = "search complete";
  } else if (pending.empty() && !unverified) {
    res.status = SearchStatus::kExhausted;
    res.reason = "every box discarded";
  } else {
    res.status = SearchStatus::kLimit;
    if (res.reason.empty()) res.reason = kSmallBoxesRemain;
  }
  return res;
}

}  // namespace taskgrasp::solver
