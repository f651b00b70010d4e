// The complete branch-and-prune search of thesis §3.3.2, composed ibex-style of contractors,
// a local solver and a bisector over a stack (depth-first) or queue (breadth-first) of boxes.
//
// Parallel search (SearchOptions::threads > 1) is batch-synchronous: each round pops up to
// `threads` boxes in the sequential order, worker i processes the i-th with its own contractors
// and the local solver, and the results are merged in box order. Nothing depends on timing
// except where a time limit stops the search, so the same seed and thread count give the same
// answer (depth-first: the first solution in box order of the first round that finds one).
//
// Honest outcomes: kFound only with a point the caller's local solver verified; kExhausted only
// when every box was discarded by a contractor (each of which is rigorous), i.e. a proof that
// the system has no solution in the initial box; kLimit when time or box limits stopped the
// search, or when small boxes remained that no point could be verified in.
#pragma once

#include "taskgrasp/solver/box.h"

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace taskgrasp::solver {

struct SearchOptions {
  double sigma = 0.1;          ///< a box whose split variables are all narrower is a solution box
  bool depth_first = true;     ///< false: breadth-first, collect every solution box
  double max_seconds = 60.0;
  long max_boxes = 1'000'000;
  double min_shrink = 0.1;     ///< repeat the contractors while a box shrinks by at least this fraction
  int local_every = 1;         ///< try the local solver on every k-th box (and on every solution box)
  int threads = 1;             ///< workers; branch_and_prune needs one contractor set per worker
  /// The clock max_seconds is measured on (empty: steady_clock; tests pass a fake one). The
  /// deadline is consulted before every contractor call of a box's fixpoint and inside the
  /// contractors (deadline.h); a box it interrupts is left unprocessed, never discarded.
  Clock clock;
};

enum class SearchStatus { kFound, kExhausted, kLimit };

struct SearchStats {
  long boxes = 0;       ///< boxes processed
  long splits = 0;
  long discarded = 0;   ///< boxes proven empty
  long solution_boxes = 0;
  long local_attempts = 0;
  int max_depth = 0;
  double seconds = 0.0;
  std::map<std::string, long> contractions;  ///< calls per contractor
  std::map<std::string, long> emptied;       ///< boxes each contractor proved empty
};

/// SearchResult::reason of a search that ended with boxes narrower than sigma left, in which
/// the local solver verified no (accepted) point.
inline constexpr const char* kSmallBoxesRemain = "small boxes remain in which no solution could be verified";

struct SearchResult {
  SearchStatus status = SearchStatus::kLimit;
  std::optional<std::vector<double>> point;  ///< verified, inside the box it was found in
  std::vector<Box> solution_boxes;           ///< sigma-boxes (breadth-first), or unverified ones
  SearchStats stats;
  std::string reason;  ///< why the search stopped
};

/// Returns a verified solution point inside the box, or nothing.
using LocalSolver = std::function<std::optional<std::vector<double>>(const Box&)>;

/// Where a box sits in the search: a deterministic id (from its path in the tree, for seeding
/// randomised local solvers) and the worker running it (for per-worker state).
struct NodeContext {
  std::uint64_t id = 1;
  int depth = 0;
  int worker = 0;
};
/// A local solver told which node it runs on; called concurrently from different workers.
using NodeLocalSolver = std::function<std::optional<std::vector<double>>(const Box&, const NodeContext&)>;

/// Progress callback, called about every 0.5 s with the current statistics.
using Progress = std::function<void(const SearchStats&, int depth)>;

/// `split_variables`: the variables the bisector may split (e.g. the original ones, not the
/// auxiliaries), chosen by largest width relative to their initial width.
SearchResult branch_and_prune(const Box& initial, const std::vector<Contractor*>& contractors, const LocalSolver& local,
                              const std::vector<int>& split_variables, const SearchOptions& options,
                              const Progress& progress = {});

/// The parallel form: `contractors[w]` are worker w's (options.threads = contractors.size()).
SearchResult branch_and_prune(const Box& initial, const std::vector<std::vector<Contractor*>>& contractors,
                              const NodeLocalSolver& local, const std::vector<int>& split_variables,
                              const SearchOptions& options, const Progress& progress = {});

}  // namespace taskgrasp::solver
