// HC4-style constraint propagation on the canonical system (thesis §3.3.1 form, Eq. 3.29).
//
// Each equation is "revised" by projecting it onto each of its variables in outward-rounded
// interval arithmetic (interval.h) and intersecting the box with the projections:
//  - linear  sum_j c_j x_j + c_0 = 0:  x_i in -(c_0 + sum_{j != i} c_j x_j) / c_i, with the
//    partial sums from prefix and suffix sums (one pass, no interval subtraction), after the
//    test 0 in c_0 + sum_j c_j x_j;
//  - x_t = x_a^2:  x_t in x_a^2;  x_a in hull(x_a cap sqrt(x_t), x_a cap -sqrt(x_t));
//  - x_t = x_a x_b:  x_t in x_a x_b;  x_a in x_t / x_b (extended division when 0 is in x_b:
//    hull of the two half-lines met with x_a), likewise x_b;
//  - x_t = f(x_a, x_b):  x_t in the hull of the Bernstein coefficients of f restricted to
//    x_a x x_b (interval de Casteljau, interval.h); backward (optional, on by default): x_a
//    (x_b) is narrowed to where the convex hull of the control segments
//    (i/m, [min_j c_ij - x_t.hi, max_j c_ij - x_t.lo]) meets 0 (the projected-polyhedron step
//    of Sherbrooke & Patrikalakis), mapped back from [0,1] to x_a.
// Polynomial equations that are not linear (when given a non-canonical system) are handled by
// projecting onto their linear terms only, with the other monomials evaluated over the box.
//
// Equations are revised from an AC3-style queue: when a revision shrinks a variable's width by
// more than `ratio` of it, the other equations of that variable are queued again; smaller
// changes are kept but not propagated. The call ends when the queue is empty or after
// `max_revisions_per_equation * ne` revisions, and reports kEmpty as soon as an interval or an
// equation's enclosure excludes 0 (the box then has an empty interval, so Box::is_empty()).
#pragma once

#include "taskgrasp/compiler/system.h"
#include "taskgrasp/solver/box.h"
#include "taskgrasp/solver/interval.h"

#include <cstdint>
#include <string>
#include <vector>

namespace taskgrasp::solver {

struct PropagationOptions {
  /// A variable's other equations are revisited when its width shrank by more than this fraction.
  double ratio = 0.01;
  /// Budget per call: at most this many revisions per equation on average.
  int max_revisions_per_equation = 30;
  /// Narrow x_a, x_b of x_t = f(x_a, x_b) (projected control polygons).
  bool bernstein_backward = true;
};

struct PropagationStats {
  std::int64_t calls = 0;
  std::int64_t revisions = 0;   ///< equations revised, over all calls
  std::int64_t empty = 0;       ///< calls that proved the box empty
  std::int64_t contracted = 0;  ///< calls that moved some bound
  std::int64_t budget_hits = 0; ///< calls stopped by max_revisions_per_equation
};

class PropagationContractor : public Contractor {
 public:
  /// `system` is normally canonical (compiler::to_canonical); boxes must have system.nv() entries.
  explicit PropagationContractor(const compiler::System& system, PropagationOptions options = {});

  std::string name() const override { return "hc4"; }
  /// Revises every equation, then propagates.
  Contraction contract(Box& box) override;
  /// Revises only the equations of the `changed` variables, then propagates: after bisecting a
  /// box that was at a fixpoint, pass the bisected variable.
  Contraction contract(Box& box, const std::vector<int>& changed);
  /// Revises one equation once (no propagation); kEmpty when it proves the box empty. Does not
  /// count in stats().calls.
  Contraction revise_once(Box& box, int equation);

  const PropagationStats& stats() const { return stats_; }
  void reset_stats() { stats_ = {}; }
  const PropagationOptions& options() const { return options_; }
  /// Equations that contain variable v.
  const int* equations_of_begin(int v) const { return adj_eq_.data() + adj_begin_[static_cast<std::size_t>(v)]; }
  const int* equations_of_end(int v) const { return adj_eq_.data() + adj_begin_[static_cast<std::size_t>(v) + 1]; }

 private:
  enum class Kind : std::uint8_t { kLinear, kSquare, kProduct, kBernstein };
  struct Eq {
    Kind kind = Kind::kLinear;
    int target = -1, a = -1, b = -1;
    int begin = 0, end = 0;        ///< linear terms [begin, end) of lin_var_/lin_coef_
    int nl_begin = 0, nl_end = 0;  ///< nonlinear monomials [nl_begin, nl_end) of monos_
    double c0 = 0.0;
    int bern = -1;  ///< index into berns_
  };
  struct Mono {
    double coef = 0.0;
    int begin = 0, end = 0;  ///< factors [begin, end) of factor_var_/factor_exp_
  };

  Contraction run(Box& box);
  bool revise(Box& box, int e);  ///< false: proven empty
  bool revise_linear(Box& box, const Eq& q, int e);
  bool revise_bernstein(Box& box, const Eq& q, int e);
  /// Intersects box[v] with r; false when empty. Queues v's equations (except `from`) when the
  /// change is significant.
  bool narrow(Box& box, int v, const Interval& r, int from);
  void push(int e);
  bool shave(Box& box, int v, bool along_u, int m, int n, const Interval& t, int from);

  PropagationOptions options_;
  int nv_ = 0;
  std::vector<Eq> eqs_;
  std::vector<int> lin_var_;
  std::vector<double> lin_coef_;
  std::vector<Mono> monos_;
  std::vector<int> factor_var_, factor_exp_;
  std::vector<IntervalBernstein> berns_;
  std::vector<int> adj_begin_, adj_eq_;  ///< CSR: variable -> equations

  // Work state of one call.
  std::vector<int> queue_;
  std::size_t head_ = 0, count_ = 0;
  std::vector<char> queued_;
  std::vector<Interval> terms_, prefix_, suffix_, coeffs_;
  bool changed_ = false;
  bool no_push_ = false;
  PropagationStats stats_;
};

}  // namespace taskgrasp::solver
