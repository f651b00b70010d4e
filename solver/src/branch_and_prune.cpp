#include "taskgrasp/solver/branch_and_prune.h"

#include <chrono>
#include <deque>

namespace taskgrasp::solver {
namespace {

struct Node {
  Box box;
  int depth = 0;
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

}  // namespace

SearchResult branch_and_prune(const Box& initial, const std::vector<Contractor*>& contractors, const LocalSolver& local,
                              const std::vector<int>& split_variables, const SearchOptions& o, const Progress& progress) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto last_report = t0;
  SearchResult res;
  std::deque<Node> pending;
  pending.push_back({initial, 0});
  bool unverified = false;
  auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };

  while (!pending.empty()) {
    if (elapsed() > o.max_seconds) {
      res.reason = "time limit";
      break;
    }
    if (res.stats.boxes >= o.max_boxes) {
      res.reason = "box limit";
      break;
    }
    Node node;
    if (o.depth_first) {
      node = std::move(pending.back());
      pending.pop_back();
    } else {
      node = std::move(pending.front());
      pending.pop_front();
    }
    ++res.stats.boxes;
    res.stats.max_depth = std::max(res.stats.max_depth, node.depth);
    Box& b = node.box;

    // Contract to a fixpoint (while the box keeps shrinking significantly).
    bool empty = false;
    for (int round = 0; round < 50 && !empty; ++round) {
      const double before = relative_size(b, initial, split_variables, nullptr);
      for (Contractor* c : contractors) {
        ++res.stats.contractions[c->name()];
        if (c->contract(b) == Contraction::kEmpty) {
          ++res.stats.emptied[c->name()];
          empty = true;
          break;
        }
      }
      if (empty) break;
      const double after = relative_size(b, initial, split_variables, nullptr);
      if (!(after < (1.0 - o.min_shrink) * before)) break;
    }
    if (empty) {
      ++res.stats.discarded;
      continue;
    }

    const bool small = max_abs_width(b, split_variables) < o.sigma;
    if (local && (small || res.stats.boxes % o.local_every == 0)) {
      ++res.stats.local_attempts;
      if (auto p = local(b)) {
        res.point = std::move(p);
        res.status = SearchStatus::kFound;
        if (o.depth_first) {
          res.reason = "solution found";
          res.stats.seconds = elapsed();
          return res;
        }
      }
    }
    if (small) {
      ++res.stats.solution_boxes;
      res.solution_boxes.push_back(b);
      if (!res.point) unverified = true;
      continue;
    }
    int widest = -1;
    relative_size(b, initial, split_variables, &widest);
    if (widest < 0) {  // nothing left to split: every split variable is a point
      res.solution_boxes.push_back(b);
      unverified = true;
      continue;
    }
    ++res.stats.splits;
    const auto k = static_cast<std::size_t>(widest);
    const double mid = 0.5 * (b.x[k].lo + b.x[k].hi);
    Node left{b, node.depth + 1}, right{b, node.depth + 1};
    left.box.x[k].hi = mid;
    right.box.x[k].lo = mid;
    // Depth-first explores `left` next.
    if (o.depth_first) {
      pending.push_back(std::move(right));
      pending.push_back(std::move(left));
    } else {
      pending.push_back(std::move(left));
      pending.push_back(std::move(right));
    }
    if (progress && std::chrono::duration<double>(clock::now() - last_report).count() > 0.5) {
      last_report = clock::now();
      progress(res.stats, node.depth);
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
    if (res.reason.empty()) res.reason = "small boxes remain in which no solution could be verified";
  }
  return res;
}

}  // namespace taskgrasp::solver
