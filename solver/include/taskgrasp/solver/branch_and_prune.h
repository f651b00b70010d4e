// The complete branch-and-prune search of thesis §3.3.2, composed ibex-style of contractors,
// a local solver and a bisector over a stack (depth-first) or queue (breadth-first) of boxes.
//
// Honest outcomes: kFound only with a point the caller's local solver verified; kExhausted only
// when every box was discarded by a contractor (each of which is rigorous), i.e. a proof that
// the system has no solution in the initial box; kLimit when time or box limits stopped the
// search, or when small boxes remained that no point could be verified in.
#pragma once

#include "taskgrasp/solver/box.h"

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

struct SearchResult {
  SearchStatus status = SearchStatus::kLimit;
  std::optional<std::vector<double>> point;  ///< verified, inside the box it was found in
  std::vector<Box> solution_boxes;           ///< sigma-boxes (breadth-first), or unverified ones
  SearchStats stats;
  std::string reason;  ///< why the search stopped
};

/// Returns a verified solution point inside the box, or nothing.
using LocalSolver = std::function<std::optional<std::vector<double>>(const Box&)>;

/// Progress callback, called about every 0.5 s with the current statistics.
using Progress = std::function<void(const SearchStats&, int depth)>;

/// `split_variables`: the variables the bisector may split (e.g. the original ones, not the
/// auxiliaries), chosen by largest width relative to their initial width.
SearchResult branch_and_prune(const Box& initial, const std::vector<Contractor*>& contractors, const LocalSolver& local,
                              const std::vector<int>& split_variables, const SearchOptions& options,
                              const Progress& progress = {});

}  // namespace taskgrasp::solver
