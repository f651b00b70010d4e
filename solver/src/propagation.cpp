#include "taskgrasp/solver/propagation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace taskgrasp::solver {

using compiler::Equation;

PropagationContractor::PropagationContractor(const compiler::System& system, PropagationOptions options)
    : options_(options), nv_(system.nv()) {
  std::vector<std::vector<int>> vars_of(system.equations.size());
  for (std::size_t e = 0; e < system.equations.size(); ++e) {
    const Equation& src = system.equations[e];
    Eq q;
    auto& vs = vars_of[e];
    switch (src.kind) {
      case Equation::Kind::kPolynomial: {
        q.kind = Kind::kLinear;
        q.begin = static_cast<int>(lin_var_.size());
        q.nl_begin = static_cast<int>(monos_.size());
        for (const auto& [m, c] : src.poly.terms()) {
          if (m.empty()) {
            q.c0 += c;
          } else if (m.size() == 1 && m[0].second == 1) {
            lin_var_.push_back(m[0].first);
            lin_coef_.push_back(c);
            vs.push_back(m[0].first);
          } else {
            Mono mono;
            mono.coef = c;
            mono.begin = static_cast<int>(factor_var_.size());
            for (const auto& [v, p] : m) {
              factor_var_.push_back(v);
              factor_exp_.push_back(p);
              vs.push_back(v);
            }
            mono.end = static_cast<int>(factor_var_.size());
            monos_.push_back(mono);
          }
        }
        q.end = static_cast<int>(lin_var_.size());
        q.nl_end = static_cast<int>(monos_.size());
        break;
      }
      case Equation::Kind::kSquare:
        q.kind = Kind::kSquare;
        q.target = src.target;
        q.a = src.a;
        vs = {src.target, src.a};
        break;
      case Equation::Kind::kProduct:
        q.kind = src.a == src.b ? Kind::kSquare : Kind::kProduct;
        q.target = src.target;
        q.a = src.a;
        q.b = src.b;
        vs = {src.target, src.a, src.b};
        break;
      case Equation::Kind::kBernstein:
        q.kind = Kind::kBernstein;
        q.target = src.target;
        q.a = src.a;
        q.b = src.b;
        q.bern = static_cast<int>(berns_.size());
        berns_.push_back(to_interval(src.f));
        vs.push_back(src.target);
        if (src.a >= 0) vs.push_back(src.a);
        if (src.b >= 0) vs.push_back(src.b);
        break;
    }
    for (int v : vs)
      if (v < 0 || v >= nv_) throw std::invalid_argument("PropagationContractor: equation '" + src.tag + "' uses an unknown variable");
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    eqs_.push_back(q);
  }
  // Variable -> equations (CSR).
  adj_begin_.assign(static_cast<std::size_t>(nv_) + 1, 0);
  for (const auto& vs : vars_of)
    for (int v : vs) ++adj_begin_[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 0; v < static_cast<std::size_t>(nv_); ++v) adj_begin_[v + 1] += adj_begin_[v];
  adj_eq_.resize(static_cast<std::size_t>(adj_begin_.back()));
  std::vector<int> fill(adj_begin_.begin(), adj_begin_.end() - 1);
  for (std::size_t e = 0; e < vars_of.size(); ++e)
    for (int v : vars_of[e]) adj_eq_[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = static_cast<int>(e);

  std::size_t max_terms = 1, max_coeffs = 1;
  for (const auto& q : eqs_) max_terms = std::max(max_terms, static_cast<std::size_t>(q.end - q.begin) + 1);
  for (const auto& f : berns_) max_coeffs = std::max(max_coeffs, f.c.size());
  terms_.resize(max_terms);
  prefix_.resize(max_terms + 1);
  suffix_.resize(max_terms + 1);
  coeffs_.resize(max_coeffs);
  queue_.resize(eqs_.size());
  queued_.assign(eqs_.size(), 0);
}

void PropagationContractor::push(int e) {
  if (queued_[static_cast<std::size_t>(e)]) return;
  queued_[static_cast<std::size_t>(e)] = 1;
  queue_[(head_ + count_) % queue_.size()] = e;
  ++count_;
}

bool PropagationContractor::narrow(Box& box, int v, const Interval& r, int from) {
  Interval& x = box.x[static_cast<std::size_t>(v)];
  // std::max/min keep x's bound when r's is NaN (no information).
  const double lo = std::max(x.lo, r.lo), hi = std::min(x.hi, r.hi);
  if (!(lo <= hi)) {
    x = empty_interval();
    return false;
  }
  if (lo == x.lo && hi == x.hi) return true;
  const double old_width = x.hi - x.lo;
  x = {lo, hi};
  changed_ = true;
  if (!no_push_ && hi - lo < (1.0 - options_.ratio) * old_width) {
    for (const int* p = equations_of_begin(v); p != equations_of_end(v); ++p)
      if (*p != from) push(*p);
  }
  return true;
}

bool PropagationContractor::revise_linear(Box& box, const Eq& q, int e) {
  const int n = q.end - q.begin;
  // Constant part: c_0 plus enclosures of the nonlinear monomials.
  Interval rest0 = point_interval(q.c0);
  for (int k = q.nl_begin; k < q.nl_end; ++k) {
    const Mono& mono = monos_[static_cast<std::size_t>(k)];
    Interval p = point_interval(mono.coef);
    for (int f = mono.begin; f < mono.end; ++f)
      p = mul(p, power(box.x[static_cast<std::size_t>(factor_var_[static_cast<std::size_t>(f)])], factor_exp_[static_cast<std::size_t>(f)]));
    rest0 = add(rest0, p);
  }
  const int* var = lin_var_.data() + q.begin;
  const double* coef = lin_coef_.data() + q.begin;
  // terms, prefix sums P_j = rest0 + t_0 + ... + t_{j-1}, suffix sums S_j = t_j + ... + t_{n-1}.
  prefix_[0] = rest0;
  for (int j = 0; j < n; ++j) {
    terms_[static_cast<std::size_t>(j)] = scale(coef[j], box.x[static_cast<std::size_t>(var[j])]);
    prefix_[static_cast<std::size_t>(j) + 1] = add(prefix_[static_cast<std::size_t>(j)], terms_[static_cast<std::size_t>(j)]);
  }
  const Interval& total = prefix_[static_cast<std::size_t>(n)];
  if (!contains_zero(total)) {
    if (n > 0) box.x[static_cast<std::size_t>(var[0])] = empty_interval();
    else if (nv_ > 0) box.x[0] = empty_interval();
    return false;
  }
  if (n <= 0) return true;
  suffix_[static_cast<std::size_t>(n) - 1] = terms_[static_cast<std::size_t>(n) - 1];
  for (int j = n - 2; j >= 0; --j)
    suffix_[static_cast<std::size_t>(j)] = add(terms_[static_cast<std::size_t>(j)], suffix_[static_cast<std::size_t>(j) + 1]);
  for (int j = 0; j < n; ++j) {
    const Interval& x = box.x[static_cast<std::size_t>(var[j])];
    if (x.lo == x.hi) continue;  // a point can only be refuted, and `total` already tested that
    const Interval rest = j + 1 < n ? add(prefix_[static_cast<std::size_t>(j)], suffix_[static_cast<std::size_t>(j) + 1])
                                    : prefix_[static_cast<std::size_t>(j)];
    if (!narrow(box, var[j], divide(neg(rest), coef[j]), e)) return false;
  }
  return true;
}

bool PropagationContractor::shave(Box& box, int v, bool along_u, int m, int n, const Interval& t, int from) {
  // Segments (i/deg, [min c - t.hi, max c - t.lo]) along the chosen direction.
  const int deg = along_u ? m : n;
  double ylo[16], yhi[16];
  for (int i = 0; i <= deg; ++i) {
    double lo = kInf, hi = -kInf;
    const int other = along_u ? n : m;
    for (int j = 0; j <= other; ++j) {
      const Interval& c = along_u ? coeffs_[static_cast<std::size_t>(i * (n + 1) + j)]
                                  : coeffs_[static_cast<std::size_t>(j * (n + 1) + i)];
      lo = std::min(lo, c.lo);
      hi = std::max(hi, c.hi);
    }
    ylo[i] = down(lo - t.hi);
    yhi[i] = up(hi - t.lo);
  }
  double s0 = kInf, s1 = -kInf;
  Interval xs[16];
  for (int i = 0; i <= deg; ++i) xs[i] = divide(point_interval(static_cast<double>(i)), static_cast<double>(deg));
  auto abscissa = [&](int i) { return xs[i]; };
  for (int i = 0; i <= deg; ++i) {
    if (ylo[i] <= 0.0 && 0.0 <= yhi[i]) {
      const Interval xi = abscissa(i);
      s0 = std::min(s0, xi.lo);
      s1 = std::max(s1, xi.hi);
    }
  }
  for (int i = 0; i < deg; ++i) {
    for (int k = i + 1; k <= deg; ++k) {
      for (int side = 0; side < 2; ++side) {
        const double ya = side ? yhi[i] : ylo[i], yb = side ? yhi[k] : ylo[k];
        if (!((ya < 0.0 && yb > 0.0) || (ya > 0.0 && yb < 0.0))) continue;
        // x = x_i + (x_k - x_i) * ya / (ya - yb)
        const Interval xi = abscissa(i), xk = abscissa(k);
        const Interval frac = divide(point_interval(ya), sub(point_interval(ya), point_interval(yb)));
        const Interval x = add(xi, mul(sub(xk, xi), frac));
        s0 = std::min(s0, x.lo);
        s1 = std::max(s1, x.hi);
      }
    }
  }
  Interval& x = box.x[static_cast<std::size_t>(v)];
  if (!(s0 <= s1)) {
    x = empty_interval();
    return false;
  }
  s0 = std::max(s0, 0.0);
  s1 = std::min(s1, 1.0);
  if (s0 == 0.0 && s1 == 1.0) return true;
  const Interval w = sub(point_interval(x.hi), point_interval(x.lo));
  const Interval r = add(point_interval(x.lo), mul(w, Interval{s0, s1}));
  return narrow(box, v, r, from);
}

bool PropagationContractor::revise_bernstein(Box& box, const Eq& q, int e) {
  const IntervalBernstein& f = berns_[static_cast<std::size_t>(q.bern)];
  if (f.degree_u > 15 || f.degree_v > 15) return true;  // beyond the work arrays: no information
  const Interval zero = point_interval(0.0);
  // The projection is not idempotent (a narrower parameter box gives tighter control values):
  // repeat while a parameter shrinks by more than a tenth.
  for (int round = 0; round < 8; ++round) {
    const Interval u = q.a >= 0 ? box.x[static_cast<std::size_t>(q.a)] : zero;
    const Interval v = q.b >= 0 ? box.x[static_cast<std::size_t>(q.b)] : zero;
    if ((f.degree_u > 0 && !(std::isfinite(u.lo) && std::isfinite(u.hi))) ||
        (f.degree_v > 0 && !(std::isfinite(v.lo) && std::isfinite(v.hi))))
      return true;  // unbounded parameter: no information
    bernstein_restrict(f, u, v, coeffs_);
    Interval range = empty_interval();
    for (std::size_t k = 0; k < f.c.size(); ++k) {
      range.lo = std::min(range.lo, coeffs_[k].lo);
      range.hi = std::max(range.hi, coeffs_[k].hi);
    }
    if (!narrow(box, q.target, range, e)) return false;
    if (!options_.bernstein_backward) return true;
    const Interval t = box.x[static_cast<std::size_t>(q.target)];
    if (q.a >= 0 && f.degree_u > 0 && u.lo < u.hi)
      if (!shave(box, q.a, true, f.degree_u, f.degree_v, t, e)) return false;
    if (q.b >= 0 && f.degree_v > 0 && v.lo < v.hi)
      if (!shave(box, q.b, false, f.degree_u, f.degree_v, t, e)) return false;
    const Interval u2 = q.a >= 0 ? box.x[static_cast<std::size_t>(q.a)] : zero;
    const Interval v2 = q.b >= 0 ? box.x[static_cast<std::size_t>(q.b)] : zero;
    if (!(width(u2) < 0.9 * width(u)) && !(width(v2) < 0.9 * width(v))) break;
  }
  return true;
}

bool PropagationContractor::revise(Box& box, int e) {
  const Eq& q = eqs_[static_cast<std::size_t>(e)];
  ++stats_.revisions;
  switch (q.kind) {
    case Kind::kLinear: return revise_linear(box, q, e);
    case Kind::kSquare: {
      const Interval a = box.x[static_cast<std::size_t>(q.a)];
      if (!narrow(box, q.target, sqr(a), e)) return false;
      const Interval t = box.x[static_cast<std::size_t>(q.target)];
      return narrow(box, q.a, sqrt_intersect(a, t), e);
    }
    case Kind::kProduct: {
      const Interval a = box.x[static_cast<std::size_t>(q.a)], b = box.x[static_cast<std::size_t>(q.b)];
      if (!narrow(box, q.target, mul(a, b), e)) return false;
      const Interval t = box.x[static_cast<std::size_t>(q.target)];
      if (!narrow(box, q.a, div_intersect(a, t, b), e)) return false;
      const Interval a2 = box.x[static_cast<std::size_t>(q.a)];
      return narrow(box, q.b, div_intersect(b, t, a2), e);
    }
    case Kind::kBernstein: return revise_bernstein(box, q, e);
  }
  return true;
}

Contraction PropagationContractor::run(Box& box) {
  const std::int64_t budget = static_cast<std::int64_t>(options_.max_revisions_per_equation) *
                              std::max<std::int64_t>(1, static_cast<std::int64_t>(eqs_.size()));
  std::int64_t done = 0;
  bool empty = false;
  while (count_ > 0) {
    if (done >= budget) {
      ++stats_.budget_hits;
      break;
    }
    const int e = queue_[head_];
    head_ = (head_ + 1) % queue_.size();
    --count_;
    queued_[static_cast<std::size_t>(e)] = 0;
    ++done;
    if (!revise(box, e)) {
      empty = true;
      break;
    }
  }
  // Leave the work state clean for the next call.
  while (count_ > 0) {
    queued_[static_cast<std::size_t>(queue_[head_])] = 0;
    head_ = (head_ + 1) % queue_.size();
    --count_;
  }
  head_ = 0;
  if (empty) {
    ++stats_.empty;
    return Contraction::kEmpty;
  }
  if (changed_) {
    ++stats_.contracted;
    return Contraction::kContracted;
  }
  return Contraction::kUnchanged;
}

Contraction PropagationContractor::contract(Box& box) {
  if (static_cast<int>(box.size()) != nv_) throw std::invalid_argument("PropagationContractor: box size does not match the system");
  ++stats_.calls;
  changed_ = false;
  if (box.is_empty()) {
    ++stats_.empty;
    return Contraction::kEmpty;
  }
  for (std::size_t e = 0; e < eqs_.size(); ++e) push(static_cast<int>(e));
  return run(box);
}

Contraction PropagationContractor::contract(Box& box, const std::vector<int>& changed) {
  if (static_cast<int>(box.size()) != nv_) throw std::invalid_argument("PropagationContractor: box size does not match the system");
  ++stats_.calls;
  changed_ = false;
  if (box.is_empty()) {
    ++stats_.empty;
    return Contraction::kEmpty;
  }
  for (int v : changed)
    for (const int* p = equations_of_begin(v); p != equations_of_end(v); ++p) push(*p);
  return run(box);
}

Contraction PropagationContractor::revise_once(Box& box, int equation) {
  if (static_cast<int>(box.size()) != nv_) throw std::invalid_argument("PropagationContractor: box size does not match the system");
  changed_ = false;
  no_push_ = true;  // revise without queueing
  const bool ok = revise(box, equation);
  no_push_ = false;
  if (!ok) return Contraction::kEmpty;
  return changed_ ? Contraction::kContracted : Contraction::kUnchanged;
}

}  // namespace taskgrasp::solver
