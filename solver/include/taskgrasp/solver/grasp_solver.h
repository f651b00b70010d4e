// Grasp synthesis (thesis §3.3): find a kinematically feasible grasp of a task, or prove that
// none exists, composing the pieces of this library.
//
//  1. Root sampling: bounded LM in minimal coordinates (posture_search.h) from `root_attempts`
//     seeded random postures, spread over the workers; each converged posture becomes a point
//     of the original system (compiler::values_at), is polished there by Newton (newton.h) and
//     accepted only if its relative residual is at the floating-point floor inside the
//     variables' ranges. The smallest attempt index that succeeds wins, so the answer does not
//     depend on thread timing.
//  2. Branch and prune (branch_and_prune.h) over the canonical system: HC4 propagation on every
//     box, LP shrinking (lp_contractor.h) on boxes where propagation alone leaves the box wide,
//     and the same local search on each box, seeded by the box's id and restricted to the box's
//     contact-parameter ranges. Completeness (the infeasibility proof) rests only on the
//     contractors, which are rigorous; the local search can only find points.
//  3. The accepted point is certified (certify.h: Krawczyk on a square subsystem).
// A caller's acceptance test (GraspSolveOptions::accept) can refuse points the equations allow,
// e.g. a hand whose collision geometry passes into the object: a refused point is counted and
// the search goes on (more root attempts, then the tree, whose box stays open and is split).
// Completeness is unchanged: "every box discarded" still means the equations have no solution;
// boxes that hold only refused points are never discarded, so the search then ends at a limit.
// The time limit (search.max_seconds, --max-time) is a deadline consulted inside every loop
// that can run long, on search.clock (deadline.h): root attempts, each local search's
// iterations, each box's contractor fixpoint and the LPs of the LP contractor; a solve returns
// within about one LP or one local-search iteration of it, plus the certification of a point
// found in time.
// The caller (the solve stage) re-verifies the configuration independently of all of this.
#pragma once

#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/compiler/system.h"
#include "taskgrasp/grammar/spec.h"
#include "taskgrasp/solver/branch_and_prune.h"
#include "taskgrasp/solver/certify.h"

#include <cstdint>
#include <functional>
#include <string>
#include <optional>
#include <vector>

namespace taskgrasp::solver {

struct GraspSolveOptions {
  SearchOptions search;           ///< sigma, order, limits, threads
  int root_attempts = 16;         ///< local searches from random postures before the tree search
  int box_attempts = 2;           ///< local searches per box of the tree
  bool use_lp = true;             ///< LP box shrinking (CLP) after propagation
  int lp_budget = 64;             ///< LPs per box (round robin over the bounds)
  int lp_stall = 16;              ///< a box's LPs stop after this many in a row gain < 1% each (LpContractorOptions::stall_lps)
  std::uint64_t seed = 1;
  /// A polished point is accepted when max_i |r_i| / scale_i is at most this.
  double accept_residual = 1e-10;
  /// Further acceptance of a verified point: empty to accept, else why it is refused. Called
  /// from the worker threads, one call at a time (the solver serialises the calls). An exception
  /// it throws is rethrown by solve_grasp when the search ends, every later point refused.
  std::function<std::optional<std::string>(const compiler::Configuration&)> accept;
  /// Root attempts made, if more than root_attempts, once one was refused (accept):
  /// a task whose equations are easy but whose first points overlap gets more draws before
  /// the tree search.
  int refused_root_attempts = 256;
};

struct GraspSolveResult {
  SearchStatus status = SearchStatus::kLimit;
  std::string reason;
  std::optional<std::vector<double>> point;  ///< original variables, polished
  std::optional<compiler::Configuration> config;
  Certificate certificate;
  SearchStats stats;
  long lps = 0;               ///< linear programs solved
  long posture_runs = 0;      ///< minimal-coordinate local searches
  long root_attempt = -1;     ///< index of the root attempt that found the point, if one did
  long refused = 0;           ///< verified points the acceptance test refused
  std::string first_refusal;  ///< its reason for the first of them (lowest attempt, then first box)
};

/// `original` and `canonical` are the task's systems as compiled (canonical = to_canonical of
/// original, its first nv variables the original ones).
GraspSolveResult solve_grasp(const grammar::TaskSpec& task, const compiler::System& original,
                             const compiler::System& canonical, const GraspSolveOptions& options,
                             const Progress& progress = {});

}  // namespace taskgrasp::solver
