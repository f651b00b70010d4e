// Box shrinking by linear programs over polytope relaxations (thesis §3.3.3, Fig. 3.5).
//
// For a box B of the canonical system (linear equations plus x_t = x_a^2, x_t = x_a x_b and
// x_t = f(x_a, x_b)), the solutions in B lie in the polytope P(B) cut out by the linear
// equations, the box, and one relaxation per nonlinear equation: the triangle of a parabola,
// the McCormick tetrahedron of a product, the convex hull of the control points of f on B.
// Minimising and maximising variables over P(B) gives a smaller box that keeps every solution.
//
// Rigour: the relaxation rows are valid for the exact surfaces (outward-rounded offsets, see
// solver/src/polytope.h), and no floating-point LP optimum is trusted: each new bound is
// recomputed from the LP's row multipliers y as the outward-rounded value of
//     min over B of (c - A^T y)^T x  +  sum_i y_i * (row bound i)
// (Neumaier & Shcherbina 2004), which is a valid bound for any y. An LP the solver calls
// infeasible empties the box only when its Farkas ray passes the same test (> 0); otherwise
// the box is kept.
//
// One ClpSimplex per contractor: within a call the matrix is fixed and only the objective
// (primal simplex, warm) and column bounds change; across calls the relaxation rows are rebuilt
// for the new box and the previous basis is reused (dual simplex). Not thread-safe: use one
// contractor per thread.
#pragma once

#include "taskgrasp/compiler/system.h"
#include "taskgrasp/solver/box.h"

#include <memory>
#include <string>
#include <vector>

namespace taskgrasp::solver {

struct LpContractorOptions {
  /// Which bounds get an LP in a pass.
  enum class Selection {
    kAll,         ///< both bounds of every variable (the thesis: 2 n LPs)
    kWide,        ///< variables whose width exceeds wide_fraction x their initial width
    kRoundRobin,  ///< at most `budget` LPs per call, resuming where the previous call stopped
  };
  Selection selection = Selection::kAll;
  double wide_fraction = 0.05;
  int budget = 64;
  /// Variables whose width is at most this are never optimised (fixed ones always skipped).
  double min_width = 0.0;
  /// LP order within a pass: (min x_k, max x_k) per variable, or all minima then all maxima.
  bool interleave = false;
  /// Skip a bound that an LP solution of this pass already attains (it cannot move).
  bool skip_attained = true;
  /// Put each new bound into the LP before the next solve (tighter later LPs).
  bool tighten_in_pass = true;
  /// Passes per call: rebuild the relaxation on the shrunk box and repeat while some width
  /// shrank by at least pass_gain (relative).
  int max_passes = 1;
  double pass_gain = 0.2;
  /// Stop a pass after this many LPs in a row that each moved their bound by less than
  /// stall_gain of the variable's width (0: never). Why: on some boxes every LP of a pass pays
  /// nothing (found on a probe's object in metres: after one productive pass, each following
  /// box spent 25-40 LPs of 1000-2300 simplex iterations, about 2.5 s, moving no bound at all;
  /// synergy/oil_bottle has passes of 64 such LPs). Round robin resumes at the first LP not run.
  int stall_lps = 0;
  double stall_gain = 0.01;
  /// Keep basis and factorisation between LPs and between calls.
  bool warm_start = true;
  /// Simplex iteration limit per LP (a stopped LP still yields a valid, weaker bound).
  int max_iterations = 20000;
  /// Clp scaling mode (0 off, 1 equilibrium, 2 geometric, 3 auto).
  int scaling = 1;
  /// When the certified bound is looser than the LP optimum by more than this (relative),
  /// re-solve that LP unscaled from its basis and keep the better bound (< 0: never).
  double repair_loss = 1e-7;
  /// Clp dual tolerance of that re-solve (the default 1e-7 times wide columns costs bounds).
  double repair_dual_tolerance = 1e-10;
  /// Widths below this fraction of (1 + |bound|) get no slope in Bernstein hull facets.
  double hull_width_floor = 1e-9;
  /// Keep one LpRecord per LP in stats().records.
  bool record = false;
};

struct LpRecord {
  int variable = -1;
  bool maximize = false;
  int status = -1;                ///< Clp problemStatus: 0 optimal, 1 infeasible, 3 limit, ...
  double float_value = 0.0;       ///< the solver's optimum of x_k (NaN when not optimal)
  double safe_value = 0.0;        ///< the certified bound on x_k (-inf / +inf when none)
  double before = 0.0;            ///< the bound before this LP
  int iterations = 0;
  double seconds = 0.0;
};

struct LpStats {
  long calls = 0;
  long passes = 0;
  long lps = 0;                  ///< LPs solved
  long skipped = 0;              ///< bounds skipped because an LP solution attained them
  long iterations = 0;           ///< simplex iterations
  long bounds_moved = 0;
  long infeasible_proved = 0;    ///< LP infeasible, Farkas certificate verified: kEmpty
  long infeasible_unproved = 0;  ///< LP infeasible, certificate failed: box kept
  long failures = 0;             ///< LPs stopped on limits or numerical trouble
  long repairs = 0;              ///< LPs re-solved unscaled for a tighter certified bound
  long cleaned = 0;              ///< bounds recomputed from duals cleaned of junk entries
  long interrupted = 0;          ///< calls cut short by their deadline
  long stalled = 0;              ///< passes stopped by stall_lps
  double build_seconds = 0.0;    ///< relaxation + LP load
  double lp_seconds = 0.0;       ///< simplex + certification
  std::vector<LpRecord> records;
};

class LpContractor : public Contractor {
 public:
  /// `canonical` must be in canonical form (linear kPolynomial equations); throws
  /// std::invalid_argument otherwise. The system is copied.
  explicit LpContractor(const compiler::System& canonical, LpContractorOptions options = {});
  ~LpContractor() override;
  LpContractor(const LpContractor&) = delete;
  LpContractor& operator=(const LpContractor&) = delete;

  std::string name() const override { return "lp"; }
  Contraction contract(Box& box) override;
  /// Consults the deadline before every LP (and CLP stops one LP at it, on the wall clock): once
  /// passed, the call returns the bounds certified so far. A box is never emptied by an LP the
  /// deadline cut short.
  Contraction contract_until(Box& box, const Deadline& deadline) override;

  const LpStats& stats() const;
  void reset_stats();
  const LpContractorOptions& options() const;
  /// LP dimensions (rows include the unused slots of Bernstein hulls).
  int lp_rows() const;
  int lp_columns() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace taskgrasp::solver
