// Local solver on the ORIGINAL (unexpanded) system: projected Levenberg-Marquardt with
// minimum-norm steps, for underdetermined systems with redundant equations.
//
// Step: dx = -D J^T W (W J D J^T W + lambda I)^{-1} W r with the analytic sparse Jacobian J
// (evaluator.h: polynomial derivatives, exact Bernstein derivatives), solved by a sparse LDL^T
// of the ne x ne matrix (no dense factorisation). W equilibrates the rows (1 / |gradient| at the
// start point, fixed for the run): the minimum-norm solutions of W J dx = -W r are those of
// J dx = -r, but millimetre-scale rows no longer drown the unit-vector ones, which otherwise
// leaves the unit-scale residuals stuck near 1e-12. D is the 0/1 diagonal of the free variables
// (not fixed by a zero-width bound, not pushed against a bound by this step). lambda =
// max(theta ||W r||, 1e-14): Fan & Yuan's choice, quadratically convergent to non-isolated
// solutions under a local error bound, which also covers the redundant rows that make J J^T
// singular; theta follows the ratio of actual to predicted decrease of ||W r||^2. As
// lambda -> 0 the step tends to the minimum-norm Gauss-Newton step -(WJ)^+ W r. Variables a
// step would move out of their bounds are set on the bound and the step is recomputed for the
// others (up to three times, then projected), so iterates always lie in the box.
//
// Scope: a local method. From points near the solution set it converges in a handful of
// iterations; from arbitrary points of a large box (e.g. the initial box of a task, where the
// joint-limit ranges cut the solution set down) projected LM typically stalls at a point of the
// bounds that is not a solution: that is the branch-and-prune solver's job.
//
// Convergence: max_i |r_i| / scale_i <= tolerance, scale_i = max(1, largest |term| of equation
// i) (Evaluator::scale). polish() iterates with a tiny damping until the residual stops
// decreasing: residuals at the floating-point floor (~1e-13 on millimetre-scale systems).
#pragma once

#include "taskgrasp/compiler/system.h"
#include "taskgrasp/solver/box.h"
#include "taskgrasp/solver/evaluator.h"

#include <limits>
#include <vector>

namespace taskgrasp::solver {

struct NewtonOptions {
  int max_iterations = 100;
  /// Target of max_i |r_i| / scale_i.
  double tolerance = 1e-12;
  /// Initial theta of lambda = theta ||r||.
  double initial_damping = 1e-3;
};

struct NewtonResult {
  std::vector<double> x;  ///< the last accepted iterate (in the bounds)
  double max_residual = std::numeric_limits<double>::infinity();       ///< max_i |r_i| at x
  double relative_residual = std::numeric_limits<double>::infinity();  ///< max_i |r_i| / scale_i
  int iterations = 0;   ///< Jacobian evaluations
  int evaluations = 0;  ///< residual evaluations
  bool converged = false;
};

class NewtonSolver {
 public:
  explicit NewtonSolver(const compiler::System& original, NewtonOptions options = {});

  /// From `start` (clamped into [lo, hi]); empty lo/hi mean the system's variable ranges.
  NewtonResult solve(std::vector<double> start, std::vector<double> lo = {}, std::vector<double> hi = {}) const;
  /// From the box midpoint, within the box. The box may be canonical: its first nv entries are
  /// the original variables (compiler::to_canonical keeps them first and in order).
  NewtonResult solve(const Box& box) const;
  /// Drives the residual of a nearly converged point to the floating-point floor.
  NewtonResult polish(std::vector<double> x, std::vector<double> lo = {}, std::vector<double> hi = {}) const;

  const Evaluator& evaluator() const { return eval_; }
  const NewtonOptions& options() const { return options_; }

 private:
  NewtonResult run(std::vector<double> x, std::vector<double> lo, std::vector<double> hi, double tolerance,
                   int max_iterations, double damping, bool polishing) const;

  Evaluator eval_;
  std::vector<double> range_lo_, range_hi_;  ///< the system's variable ranges
  NewtonOptions options_;
};

/// One-shot wrappers (they build the evaluator each call).
NewtonResult solve_newton(const compiler::System& original, std::vector<double> start, std::vector<double> lo = {},
                          std::vector<double> hi = {}, NewtonOptions options = {});
NewtonResult polish(const compiler::System& original, std::vector<double> point, std::vector<double> lo = {},
                    std::vector<double> hi = {});

}  // namespace taskgrasp::solver
