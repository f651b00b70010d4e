#include "taskgrasp/solver/lp_contractor.h"

#include "polytope.h"

#include <coin/ClpSimplex.hpp>
#include <coin/CoinFinite.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

namespace taskgrasp::solver {

namespace {

using compiler::Equation;
using compiler::Interval;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Clp crashed (a segfault in its dual simplex) on column bounds near 1e300, as a prismatic
// joint's limits of +-1e300 mm gave through their squares and products, and as well when they
// were passed as infinite. Clp is given bounds clamped to +-kLpHuge and no row with a
// coefficient beyond it (that row is free): Clp's answer only chooses the multipliers, and a
// contraction or an emptied box is certified from them on the exact rows and box (farkas,
// certified_bound), so what Clp solves need not be the exact LP.
constexpr double kLpHuge = 1e20;

double to_coin(double x) { return x == kInfinity ? COIN_DBL_MAX : x == -kInfinity ? -COIN_DBL_MAX : std::clamp(x, -kLpHuge, kLpHuge); }

// Sum of doubles with a rigorous lower bound: recursive summation in round-to-nearest has
// |computed - exact| <= gamma_{n-1} sum |t_i| (Higham, Thm 4.4); 2 (n + 2) u covers gamma and
// the rounding of the computed absolute sum.
struct SafeSum {
  double s = 0.0, a = 0.0;
  long n = 0;
  bool minus_inf = false;
  void add(double t) {
    if (t == -kInfinity || std::isnan(t)) {
      minus_inf = true;
      return;
    }
    s += t;
    a += std::abs(t);
    ++n;
  }
  double lower() const {
    if (minus_inf || !std::isfinite(s) || !std::isfinite(a)) return -kInfinity;
    const double err = up(a * (static_cast<double>(n + 2) * 0x1p-52));
    return down(s - err);
  }
};

// min { d x : d in [dl, dh], x in [l, u] }, rounded down (bilinear: attained at a corner).
double min_product(double dl, double dh, double l, double u) {
  if (dl == 0.0 && dh == 0.0) return 0.0;
  double m = kInfinity;
  for (double d : {dl, dh}) {
    if (d == 0.0) {
      m = std::min(m, 0.0);
      continue;
    }
    for (double x : {l, u}) {
      const double p = d * x;
      if (std::isnan(p)) return -kInfinity;
      m = std::min(m, down(p));
    }
  }
  return m;
}

}  // namespace

struct LpContractor::Impl {
  compiler::System system;
  LpContractorOptions options;
  LpStats stats;
  int n = 0;  // columns
  int m = 0;  // rows
  int n_linear = 0;

  // Linear rows (fixed): triplets and exact bounds.
  struct Entry {
    int row, col;
    double value;
  };
  std::vector<Entry> linear_entries;
  std::vector<double> linear_rhs;
  // Relaxation slots: per nonlinear equation, the first row and the count.
  struct Block {
    int eq, first, count;
  };
  std::vector<Block> blocks;
  std::vector<polytope::Row> relax;  // m - n_linear rows

  // The current LP, column-major (the exact data the certificates use).
  std::vector<CoinBigIndex> start;
  std::vector<int> index;
  std::vector<double> value;
  std::vector<double> rl, ru;  // row bounds, +-inf
  std::vector<double> cl, cu;  // column bounds (the box, tightened during a pass)
  std::vector<double> y;       // scratch multipliers
  std::vector<double> clean;   // scratch cleaned duals

  ClpSimplex model;
  std::vector<unsigned char> basis;  // saved status (n + m) from the last pass
  int rr_cursor = 0;                 // round-robin position in [0, 2n)
  std::vector<double> initial_width;

  explicit Impl(const compiler::System& s, LpContractorOptions o) : system(s), options(o) {
    n = system.nv();
    int row = 0;
    for (int ei = 0; ei < system.ne(); ++ei) {
      const Equation& e = system.equations[static_cast<std::size_t>(ei)];
      if (e.kind != Equation::Kind::kPolynomial) continue;
      if (e.poly.degree() > 1)
        throw std::invalid_argument("LpContractor: equation " + e.tag + " is not linear (pass the canonical system)");
      double c0 = 0.0;
      for (const auto& [mono, c] : e.poly.terms()) {
        if (mono.empty()) c0 = c;
        else if (mono[0].first < 0 || mono[0].first >= n)
          throw std::invalid_argument("LpContractor: bad variable index in " + e.tag);
        else linear_entries.push_back({row, mono[0].first, c});
      }
      linear_rhs.push_back(-c0);  // exact
      ++row;
    }
    n_linear = row;
    for (int ei = 0; ei < system.ne(); ++ei) {
      const Equation& e = system.equations[static_cast<std::size_t>(ei)];
      if (e.kind == Equation::Kind::kPolynomial) continue;
      auto check = [&](int v, bool optional) {
        if ((v < 0 && !optional) || v >= n) throw std::invalid_argument("LpContractor: bad variable index in " + e.tag);
      };
      check(e.target, false);
      check(e.a, e.kind == Equation::Kind::kBernstein);
      check(e.b, e.kind != Equation::Kind::kProduct);
      const int k = polytope::slots(e);
      blocks.push_back({ei, row, k});
      row += k;
    }
    m = row;
    relax.resize(static_cast<std::size_t>(m - n_linear));
    rl.resize(static_cast<std::size_t>(m));
    ru.resize(static_cast<std::size_t>(m));
    y.resize(static_cast<std::size_t>(m));
    cl.resize(static_cast<std::size_t>(n));
    cu.resize(static_cast<std::size_t>(n));
    for (const auto& v : system.variables) initial_width.push_back(v.range.hi - v.range.lo);
    model.setLogLevel(0);
    model.messageHandler()->setLogLevel(0);
    model.scaling(options.scaling);
  }

  // Relaxation rows for the box, then the column-major matrix.
  void build(const Box& box) {
    polytope::HullOptions ho;
    ho.rel_width_floor = options.hull_width_floor;
    for (const auto& b : blocks) {
      std::span<polytope::Row> out(relax.data() + (b.first - n_linear), static_cast<std::size_t>(b.count));
      polytope::relaxation_rows(system.equations[static_cast<std::size_t>(b.eq)], box.x, out, ho);
    }
    std::vector<CoinBigIndex> count(static_cast<std::size_t>(n) + 1, 0);
    for (const auto& e : linear_entries) ++count[static_cast<std::size_t>(e.col) + 1];
    for (const auto& r : relax)
      if (!r.is_free())
        for (int k = 0; k < r.size; ++k) ++count[static_cast<std::size_t>(r.col[static_cast<std::size_t>(k)]) + 1];
    for (int j = 0; j < n; ++j) count[static_cast<std::size_t>(j) + 1] += count[static_cast<std::size_t>(j)];
    start = count;
    index.assign(static_cast<std::size_t>(start.back()), 0);
    value.assign(static_cast<std::size_t>(start.back()), 0.0);
    std::vector<CoinBigIndex> fill(start.begin(), start.end() - 1);
    auto put = [&](int row, int col, double v) {
      const auto p = static_cast<std::size_t>(fill[static_cast<std::size_t>(col)]++);
      index[p] = row;
      value[p] = v;
    };
    for (const auto& e : linear_entries) put(e.row, e.col, e.value);
    for (int i = 0; i < n_linear; ++i) rl[static_cast<std::size_t>(i)] = ru[static_cast<std::size_t>(i)] = linear_rhs[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k < relax.size(); ++k) {
      const auto& r = relax[k];
      const int row = n_linear + static_cast<int>(k);
      bool huge = false;
      for (int q = 0; q < r.size; ++q) huge = huge || !(std::abs(r.coef[static_cast<std::size_t>(q)]) < kLpHuge);
      if (r.is_free() || huge) {
        rl[static_cast<std::size_t>(row)] = -kInfinity;
        ru[static_cast<std::size_t>(row)] = kInfinity;
        continue;
      }
      for (int q = 0; q < r.size; ++q) put(row, r.col[static_cast<std::size_t>(q)], r.coef[static_cast<std::size_t>(q)]);
      rl[static_cast<std::size_t>(row)] = r.lo;
      ru[static_cast<std::size_t>(row)] = r.hi;
    }
    for (int j = 0; j < n; ++j) {
      cl[static_cast<std::size_t>(j)] = box.x[static_cast<std::size_t>(j)].lo;
      cu[static_cast<std::size_t>(j)] = box.x[static_cast<std::size_t>(j)].hi;
    }
  }

  void load(int first_var, double sign) {
    std::vector<double> obj(static_cast<std::size_t>(n), 0.0);
    if (first_var >= 0) obj[static_cast<std::size_t>(first_var)] = sign;
    std::vector<double> l(cl), u(cu), r0(rl), r1(ru);
    for (auto* v : {&l, &u, &r0, &r1})
      for (auto& x : *v) x = to_coin(x);
    model.loadProblem(n, m, start.data(), index.data(), value.data(), l.data(), u.data(), obj.data(), r0.data(),
                      r1.data());
    model.setMaximumIterations(options.max_iterations);
    if (options.warm_start && basis.size() == static_cast<std::size_t>(n + m)) model.copyinStatus(basis.data());
  }

  // Certified lower bound of  sign * x_k  (k < 0: of 0, for Farkas rays) over the LP's
  // polytope, from multipliers `mult` (any vector: validity never depends on its quality).
  double certified_lower(const double* mult, int k, double sign) {
    SafeSum total;
    for (int i = 0; i < m; ++i) {
      double yi = mult[i];
      const auto ui = static_cast<std::size_t>(i);
      if (!std::isfinite(yi) || (yi > 0.0 && rl[ui] == -kInfinity) || (yi < 0.0 && ru[ui] == kInfinity)) yi = 0.0;
      y[ui] = yi;
      if (yi != 0.0) total.add(down(yi * (yi > 0.0 ? rl[ui] : ru[ui])));
    }
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      double d = j == k ? sign : 0.0;
      double a = std::abs(d);
      long cnt = 1;
      for (CoinBigIndex p = start[uj]; p < start[uj + 1]; ++p) {
        const double t = value[static_cast<std::size_t>(p)] * y[static_cast<std::size_t>(index[static_cast<std::size_t>(p)])];
        d -= t;
        a += std::abs(t);
        ++cnt;
      }
      if (!std::isfinite(d) || !std::isfinite(a)) return -kInfinity;
      const double err = up(up(a * (static_cast<double>(cnt + 2) * 0x1p-52)) + static_cast<double>(cnt + 1) * 0x1p-1074);
      total.add(min_product(down(d - err), up(d + err), cl[uj], cu[uj]));
    }
    return total.lower();
  }

  // The bound from the solver's row duals, and from a cleaned copy when they carry junk:
  // multipliers on basic rows (0 in exact arithmetic) and huge ones, which the primal
  // simplex's composite objective (infeasibility cost 1e10) can leave behind and whose
  // cancellation in c - A^T y then costs accuracy. Both bounds are valid; keep the better.
  double certified_from_duals(int k, double sign) {
    const double* dual = model.dualRowSolution();
    double L = certified_lower(dual, k, sign);
    clean.assign(dual, dual + m);
    bool changed = false;
    for (int i = 0; i < m; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (clean[ui] != 0.0 && (model.getRowStatus(i) == ClpSimplex::basic || std::abs(clean[ui]) > 1e8)) {
        clean[ui] = 0.0;
        changed = true;
      }
    }
    if (changed) {
      ++stats.cleaned;
      L = std::max(L, certified_lower(clean.data(), k, sign));
    }
    return L;
  }

  // True when ray (or its negation) certifies that the LP has no point.
  bool farkas(const double* ray) {
    if (!ray) return false;
    if (certified_lower(ray, -1, 0.0) > 0.0) return true;
    std::vector<double> neg(ray, ray + m);
    for (auto& v : neg) v = -v;
    return certified_lower(neg.data(), -1, 0.0) > 0.0;
  }

  bool ray_proves_infeasible() {
    std::unique_ptr<double[]> ray(model.infeasibilityRay());
    return farkas(ray.get());
  }

  // A second opinion on a hard LP: from the slack basis, dual simplex, the other scaling.
  int resolve_cold() {
    const int scaling = model.scalingFlag();
    model.scaling(scaling == 0 ? 3 : 0);
    model.allSlackBasis(true);
    model.dual(0, 0);
    const int status = model.problemStatus();
    model.scaling(scaling);
    return status;
  }

  // CLP's own wall-clock limit for every solve of this call, so that one long LP cannot overrun
  // the deadline either. A little after it: the deadline's own check, on its clock, decides.
  void arm(const Deadline& deadline) {
    const double left = deadline.remaining();
    model.setMaximumWallSeconds(std::isfinite(left) ? std::max(0.0, left) + 0.005 : -1.0);
  }

  Contraction contract(Box& box, const Deadline& deadline);
  bool pass(Box& box, bool& moved, bool& empty, const Deadline& deadline, bool& interrupted);
};

bool LpContractor::Impl::pass(Box& box, bool& moved, bool& empty, const Deadline& deadline, bool& interrupted) {
  using Sel = LpContractorOptions::Selection;
  const auto t_build = std::chrono::steady_clock::now();
  build(box);
  // The LPs of this pass: (variable, +1 = minimise / -1 = maximise).
  std::vector<std::pair<int, double>> jobs;
  auto eligible = [&](int k) {
    const Interval& x = box.x[static_cast<std::size_t>(k)];
    const double w = x.hi - x.lo;
    if (!(w > 0.0) || w <= options.min_width) return false;
    if (options.selection == Sel::kWide) {
      const double w0 = initial_width[static_cast<std::size_t>(k)];
      return std::isfinite(w0) ? w > options.wide_fraction * w0 : true;
    }
    return true;
  };
  if (options.selection == Sel::kRoundRobin) {
    const int total = 2 * n;
    int taken = 0;
    for (int s = 0; s < total && taken < options.budget; ++s) {
      const int code = (rr_cursor + s) % total;
      const int k = code / 2;
      if (!eligible(k)) continue;
      jobs.push_back({k, code % 2 == 0 ? 1.0 : -1.0});
      ++taken;
      if (taken == options.budget) rr_cursor = (code + 1) % total;
    }
  } else if (options.interleave) {
    for (int k = 0; k < n; ++k)
      if (eligible(k)) jobs.push_back({k, 1.0}), jobs.push_back({k, -1.0});
  } else {
    for (double sign : {1.0, -1.0})
      for (int k = 0; k < n; ++k)
        if (eligible(k)) jobs.push_back({k, sign});
  }
  if (jobs.empty()) return false;
  load(jobs.front().first, jobs.front().second);
  stats.build_seconds += seconds_since(t_build);
  ++stats.passes;

  std::vector<char> attained_lo(static_cast<std::size_t>(n), 0), attained_hi(static_cast<std::size_t>(n), 0);
  int objective_var = jobs.front().first;
  bool first = true, refactor = false;
  const int keep = options.warm_start ? 1 : 0;
  int stall = 0;  // LPs in a row that moved their bound by less than stall_gain of the width
  for (std::size_t job = 0; job < jobs.size(); ++job) {
    const auto [k, sign] = jobs[job];
    const auto uk = static_cast<std::size_t>(k);
    Interval& xk = box.x[uk];
    if (options.skip_attained && (sign > 0 ? attained_lo[uk] : attained_hi[uk])) {
      ++stats.skipped;
      continue;
    }
    if (!(xk.hi > xk.lo) || xk.hi - xk.lo <= options.min_width) continue;
    if (deadline.passed()) {
      interrupted = true;
      break;
    }
    const auto t0 = std::chrono::steady_clock::now();
    if (!first) {
      if (objective_var != k) model.setObjectiveCoefficient(objective_var, 0.0);
      model.setObjectiveCoefficient(k, sign);
    }
    objective_var = k;
    // After the load (new rows and bounds): dual simplex from the previous box's basis. Then
    // only the objective changes, plus bounds that the current point satisfies (they were
    // derived from this polytope), so the basis stays primal feasible: primal simplex, on
    // the kept factorisation.
    if (first) model.dual(0, keep);
    else model.primal(0, keep | (options.warm_start && !refactor ? 2 : 0));
    refactor = false;
    first = false;
    ++stats.lps;
    int status = model.problemStatus();
    int iterations = model.numberIterations();
    // Past the deadline (CLP may have stopped this LP at it) the LP is dropped: no bound, no
    // retry. Every bound moved before it was certified.
    auto out_of_time = [&] {
      if (!deadline.passed()) return false;
      stats.iterations += iterations;
      interrupted = true;
      return true;
    };
    if (out_of_time()) break;
    if (status != 0 && status != 1) {  // limits or numerical trouble: retry cold
      status = resolve_cold();
      iterations += model.numberIterations();
      refactor = true;
      if (out_of_time()) break;
    }
    LpRecord rec;
    rec.variable = k;
    rec.maximize = sign < 0;
    rec.before = sign > 0 ? xk.lo : xk.hi;
    rec.safe_value = sign > 0 ? -kInfinity : kInfinity;
    auto finish_record = [&] {
      rec.status = status;
      stats.iterations += iterations;
      rec.iterations = iterations;
      rec.seconds = seconds_since(t0);
      stats.lp_seconds += rec.seconds;
      if (options.record) stats.records.push_back(rec);
    };
    if (status == 1) {
      // Infeasible: only a verified Farkas certificate empties the box. Clp's verdicts near
      // the tolerances are not always right, so without one, ask again differently.
      bool proved = ray_proves_infeasible();
      if (!proved) {
        status = resolve_cold();
        iterations += model.numberIterations();
        refactor = true;
        if (status == 1) proved = ray_proves_infeasible();
        else if (out_of_time()) break;
      }
      if (status == 1 || proved) {
        finish_record();
        if (proved) ++stats.infeasible_proved, empty = true;
        else ++stats.infeasible_unproved;
        basis.clear();  // this basis is no good start for the next box
        return false;
      }
    }
    rec.float_value = status == 0 ? model.primalColumnSolution()[k] : std::numeric_limits<double>::quiet_NaN();
    if (status != 0) ++stats.failures;
    // Any multipliers give a valid bound; those of an optimal basis give a tight one.
    double L = certified_from_duals(k, sign);
    if (status == 0 && options.repair_loss >= 0.0 && !deadline.passed()) {
      // Unscaling can leave the duals of the scaled optimum dual infeasible (Clp secondary
      // status 3: the "optimum" is then not one), and reduced costs within the dual tolerance
      // still cost |d_j| x width in the bound (1e-7 x 360 mm): re-solve unscaled from this
      // basis with a tight dual tolerance and keep the better bound.
      const double opt = sign * rec.float_value;
      if (opt - L > options.repair_loss * (1.0 + std::abs(opt))) {
        const int scaling = model.scalingFlag();
        const double dual_tolerance = model.dualTolerance();
        model.scaling(0);
        model.setDualTolerance(options.repair_dual_tolerance);
        model.primal(0, 0);
        model.setDualTolerance(dual_tolerance);
        iterations += model.numberIterations();
        if (model.problemStatus() == 0) {
          L = std::max(L, certified_from_duals(k, sign));
          rec.float_value = model.primalColumnSolution()[k];
        }
        model.scaling(scaling);
        refactor = true;  // the kept factorisation belongs to the unscaled matrix
        ++stats.repairs;
      }
    }
    bool changed = false;
    const double width_before = xk.hi - xk.lo;
    if (sign > 0) {
      rec.safe_value = L;
      if (L > xk.lo) xk.lo = L, changed = true;
    } else {
      rec.safe_value = -L;
      if (-L < xk.hi) xk.hi = -L, changed = true;
    }
    finish_record();
    if (changed) {
      ++stats.bounds_moved;
      moved = true;
      if (xk.lo > xk.hi) {  // a certified bound beyond the other one: no solution
        empty = true;
        return false;
      }
      cl[uk] = xk.lo;
      cu[uk] = xk.hi;
      if (options.tighten_in_pass) model.setColumnBounds(k, to_coin(xk.lo), to_coin(xk.hi));
    }
    if (status == 0 && options.skip_attained) {
      const double* x = model.primalColumnSolution();
      for (int j = 0; j < n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        const Interval& b = box.x[uj];
        const double tol = 1e-7 * (b.hi - b.lo);
        if (x[j] <= b.lo + tol) attained_lo[uj] = 1;
        if (x[j] >= b.hi - tol) attained_hi[uj] = 1;
      }
    }
    if (options.stall_lps > 0) {
      const double gain = changed ? (sign > 0 ? xk.lo - rec.before : rec.before - xk.hi) : 0.0;
      stall = gain >= options.stall_gain * width_before ? 0 : stall + 1;
      if (stall >= options.stall_lps) {
        ++stats.stalled;
        // The LPs not run get their turn first in the next call.
        if (options.selection == Sel::kRoundRobin && job + 1 < jobs.size())
          rr_cursor = 2 * jobs[job + 1].first + (jobs[job + 1].second > 0 ? 0 : 1);
        break;
      }
    }
  }
  if (options.warm_start && !interrupted && model.problemStatus() == 0) {
    const unsigned char* s = model.statusArray();
    basis.assign(s, s + n + m);
  }
  return true;
}

Contraction LpContractor::Impl::contract(Box& box, const Deadline& deadline) {
  if (box.size() != static_cast<std::size_t>(n)) throw std::invalid_argument("LpContractor: box size does not match the system");
  ++stats.calls;
  if (box.is_empty()) return Contraction::kEmpty;
  arm(deadline);
  bool moved = false, empty = false, interrupted = false;
  for (int p = 0; p < std::max(1, options.max_passes) && !interrupted; ++p) {
    const Box before = box;
    bool moved_now = false;
    const bool ran = pass(box, moved_now, empty, deadline, interrupted);
    moved = moved || moved_now;
    if (empty) return Contraction::kEmpty;
    if (!ran || !moved_now || interrupted) break;
    double gain = 0.0;
    for (std::size_t k = 0; k < box.size(); ++k) {
      const double w0 = before.x[k].hi - before.x[k].lo;
      if (w0 > 0.0) gain = std::max(gain, 1.0 - (box.x[k].hi - box.x[k].lo) / w0);
    }
    if (gain < options.pass_gain) break;
  }
  if (interrupted) ++stats.interrupted;
  return moved ? Contraction::kContracted : Contraction::kUnchanged;
}

LpContractor::LpContractor(const compiler::System& canonical, LpContractorOptions options)
    : impl_(std::make_unique<Impl>(canonical, options)) {}
LpContractor::~LpContractor() = default;
Contraction LpContractor::contract(Box& box) { return impl_->contract(box, Deadline{}); }
Contraction LpContractor::contract_until(Box& box, const Deadline& deadline) { return impl_->contract(box, deadline); }
const LpStats& LpContractor::stats() const { return impl_->stats; }
void LpContractor::reset_stats() { impl_->stats = {}; }
const LpContractorOptions& LpContractor::options() const { return impl_->options; }
int LpContractor::lp_rows() const { return impl_->m; }
int LpContractor::lp_columns() const { return impl_->n; }

}  // namespace taskgrasp::solver
