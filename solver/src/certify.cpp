#include "taskgrasp/solver/certify.h"

#include "taskgrasp/solver/evaluator.h"
#include "taskgrasp/solver/interval.h"

#include <Eigen/LU>
#include <Eigen/QR>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace taskgrasp::solver {

namespace {

using compiler::Equation;
using Steady = std::chrono::steady_clock;

double seconds_since(Steady::time_point t0) { return std::chrono::duration<double>(Steady::now() - t0).count(); }

/// A number for a reason text, in %.3g (std::to_string's fixed notation reads 1e-9 as
/// 0.000000); a non-finite one in words, never "nan" or "inf".
std::string number_text(double x) {
  if (std::isnan(x)) return "undefined";
  if (std::isinf(x)) return x > 0 ? "unbounded" : "-unbounded";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace

Certificate certify(const compiler::System& original, const std::vector<double>& point, const CertifyOptions& options) {
  const auto t0 = Steady::now();
  Certificate cert;
  const int nv = original.nv(), ne = original.ne();
  const auto unv = static_cast<std::size_t>(nv);
  if (point.size() != unv) throw std::invalid_argument("certify: the point does not match the system");
  cert.predicted_dimension = original.predicted_dimension();
  auto fail = [&](std::string why) {
    cert.proven = false;
    cert.method = "none";
    cert.reason = std::move(why);
    cert.seconds = seconds_since(t0);
    return cert;
  };
  for (std::size_t i = 0; i < unv; ++i)
    if (!std::isfinite(point[i])) return fail("the point is not finite");

  const Evaluator ev(original);
  cert.box.resize(unv);
  for (std::size_t i = 0; i < unv; ++i) cert.box[i] = point_interval(point[i]);

  // 1. Parameters (zero-width ranges) and the free columns.
  std::vector<int> free;
  for (int i = 0; i < nv; ++i) {
    const auto& r = original.variable(i).range;
    if (r.lo == r.hi) cert.parameters.push_back(i);
    else free.push_back(i);
  }
  const Eigen::MatrixXd j = ev.dense_jacobian(point);
  // A non-finite derivative (an overflow) would turn both QRs below into NaN arithmetic.
  for (int e = 0; e < ne; ++e)
    if (!j.row(e).allFinite())
      return fail("the Jacobian at the point is not finite (equation '" + original.equations[static_cast<std::size_t>(e)].tag +
                  "' has an infinite or undefined derivative there)");

  // 2. Unknowns and fixed variables from a column-pivoted QR of the scaled free columns.
  Eigen::MatrixXd jf(ne, static_cast<Eigen::Index>(free.size()));
  for (std::size_t k = 0; k < free.size(); ++k)
    jf.col(static_cast<Eigen::Index>(k)) = j.col(free[k]) * std::max(1.0, std::abs(point[static_cast<std::size_t>(free[k])]));
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_cols(jf);
  qr_cols.setThreshold(options.rank_tolerance);
  const int rank = static_cast<int>(qr_cols.rank());
  cert.dimension = static_cast<int>(free.size()) - rank;
  const auto& col_perm = qr_cols.colsPermutation().indices();
  for (int k = 0; k < static_cast<int>(free.size()); ++k) {
    const int v = free[static_cast<std::size_t>(col_perm(k))];
    (k < rank ? cert.unknowns : cert.fixed).push_back(v);
  }
  std::sort(cert.unknowns.begin(), cert.unknowns.end());
  std::sort(cert.fixed.begin(), cert.fixed.end());
  const int n = rank;
  if (n == 0) return fail("the Jacobian has rank 0 at the point");

  // 3. Rows: a column-pivoted QR of the transposed subsystem Jacobian keeps n independent rows.
  Eigen::MatrixXd js(ne, n);
  for (int k = 0; k < n; ++k) js.col(k) = j.col(cert.unknowns[static_cast<std::size_t>(k)]);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_rows(js.transpose());
  qr_rows.setThreshold(options.rank_tolerance);
  if (qr_rows.rank() < n) return fail("the square subsystem is rank-deficient");
  const auto& row_perm = qr_rows.colsPermutation().indices();
  for (int k = 0; k < ne; ++k) (k < n ? cert.rows : cert.dropped).push_back(row_perm(k));
  std::sort(cert.rows.begin(), cert.rows.end());
  std::sort(cert.dropped.begin(), cert.dropped.end());

  // 4. Krawczyk.
  std::vector<int> local(unv, -1);  // variable -> unknown index
  for (int k = 0; k < n; ++k) local[static_cast<std::size_t>(cert.unknowns[static_cast<std::size_t>(k)])] = k;
  Eigen::MatrixXd a(n, n);
  for (int r = 0; r < n; ++r)
    for (int k = 0; k < n; ++k) a(r, k) = j(cert.rows[static_cast<std::size_t>(r)], cert.unknowns[static_cast<std::size_t>(k)]);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  const Eigen::MatrixXd c = lu.inverse();
  if (!c.allFinite()) return fail("the square subsystem's Jacobian is singular at the point");

  std::vector<double> y0(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) y0[static_cast<std::size_t>(k)] = point[static_cast<std::size_t>(cert.unknowns[static_cast<std::size_t>(k)])];
  // F(y0) enclosures and C F(y0).
  std::vector<Interval> fy0(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) fy0[static_cast<std::size_t>(r)] = ev.residual(cert.rows[static_cast<std::size_t>(r)], cert.box);
  // An unbounded enclosure of F(y0) (interval evaluation giving up, e.g. a Bernstein
  // polynomial beyond kMaxRestrictDegree) makes every K(X) unbounded: no box can be proven.
  for (int r = 0; r < n; ++r) {
    const Interval& f = fy0[static_cast<std::size_t>(r)];
    if (std::isfinite(f.lo) && std::isfinite(f.hi)) continue;
    const Equation& eq = original.equations[static_cast<std::size_t>(cert.rows[static_cast<std::size_t>(r)])];
    std::string why;
    if (eq.kind == Equation::Kind::kBernstein && (eq.f.degree_u > kMaxRestrictDegree || eq.f.degree_v > kMaxRestrictDegree))
      why = " (its Bernstein polynomial has degree " + std::to_string(eq.f.degree_u) + " x " + std::to_string(eq.f.degree_v) +
            ", beyond the " + std::to_string(kMaxRestrictDegree) + " that interval evaluation handles)";
    return fail("the residual of equation '" + eq.tag + "' has no bounded interval enclosure at the point" + why +
                ", so no box around the point can be proven");
  }
  std::vector<Interval> center(static_cast<std::size_t>(n));  // y0 - C F(y0)
  for (int i = 0; i < n; ++i) {
    Interval s = point_interval(0.0);
    for (int k = 0; k < n; ++k) s = add(s, scale(c(i, k), fy0[static_cast<std::size_t>(k)]));
    center[static_cast<std::size_t>(i)] = sub(point_interval(y0[static_cast<std::size_t>(i)]), s);
  }

  // K(X) contains y0 - C F(y0) for every X around y0: when that Newton correction alone leaves
  // the largest box allowed, no inflation can succeed.
  for (int k = 0; k < n; ++k) {
    const double y = y0[static_cast<std::size_t>(k)];
    const double allowed = options.max_radius * std::max(1.0, std::abs(y));
    const Interval& ck = center[static_cast<std::size_t>(k)];
    if (!(ck.lo > y - allowed && ck.hi < y + allowed))
      return fail("the Newton correction at the point (" + original.variable(cert.unknowns[static_cast<std::size_t>(k)]).name +
                  ": " + number_text(midpoint(ck) - y) + ") exceeds the largest box allowed");
  }

  std::vector<Interval> x(static_cast<std::size_t>(n)), kx(static_cast<std::size_t>(n)), dev(static_cast<std::size_t>(n));
  std::vector<Interval> box = cert.box;
  std::vector<Interval> grad;
  // Sparse interval Jacobian of the rows over the box: per row, (unknown, enclosure).
  std::vector<std::vector<std::pair<int, Interval>>> jx(static_cast<std::size_t>(n));
  std::vector<Interval> m(static_cast<std::size_t>(n));
  bool proven = false;
  double rel = options.radius;
  for (int step = 0; step <= options.inflation_steps && rel <= options.max_radius * (1.0 + 1e-12); ++step, rel *= 10.0) {
    cert.box_radius = rel;
    for (int k = 0; k < n; ++k) {
      const double y = y0[static_cast<std::size_t>(k)];
      x[static_cast<std::size_t>(k)] = inflate(y, rel * std::max(1.0, std::abs(y)));
      box[static_cast<std::size_t>(cert.unknowns[static_cast<std::size_t>(k)])] = x[static_cast<std::size_t>(k)];
      dev[static_cast<std::size_t>(k)] = sub(x[static_cast<std::size_t>(k)], point_interval(y));
    }
    for (int r = 0; r < n; ++r) {
      const int e = cert.rows[static_cast<std::size_t>(r)];
      const auto& vars = ev.variables(e);
      grad.resize(vars.size());
      ev.gradient(e, box, grad.data());
      auto& row = jx[static_cast<std::size_t>(r)];
      row.clear();
      for (std::size_t q = 0; q < vars.size(); ++q) {
        const int l = local[static_cast<std::size_t>(vars[q])];
        if (l >= 0) row.emplace_back(l, grad[q]);
      }
    }
    // K_i = center_i + sum_j (I - C J(X))_ij dev_j, row by row of M = I - C J(X).
    bool inside = true;
    double contraction = 0.0;
    for (int i = 0; i < n; ++i) {
      std::fill(m.begin(), m.end(), point_interval(0.0));
      for (int r = 0; r < n; ++r) {
        const double cir = c(i, r);
        if (cir == 0.0) continue;
        for (const auto& [l, g] : jx[static_cast<std::size_t>(r)]) m[static_cast<std::size_t>(l)] = add(m[static_cast<std::size_t>(l)], scale(cir, g));
      }
      Interval s = center[static_cast<std::size_t>(i)];
      for (int l = 0; l < n; ++l) {
        const Interval mil = sub(point_interval(l == i ? 1.0 : 0.0), m[static_cast<std::size_t>(l)]);
        s = add(s, mul(mil, dev[static_cast<std::size_t>(l)]));
      }
      kx[static_cast<std::size_t>(i)] = s;
      const Interval& xi = x[static_cast<std::size_t>(i)];
      contraction = std::max(contraction, width(s) / width(xi));
      if (!interior_subset(s, xi)) inside = false;
    }
    cert.contraction = contraction;
    if (inside) {
      proven = true;
      break;
    }
  }
  if (!proven) return fail("Krawczyk test failed: K(X) not inside X up to relative radius " + number_text(cert.box_radius));
  for (int k = 0; k < n; ++k) {
    const Interval b = intersect(kx[static_cast<std::size_t>(k)], x[static_cast<std::size_t>(k)]);
    cert.box[static_cast<std::size_t>(cert.unknowns[static_cast<std::size_t>(k)])] = b;
  }

  // 5. The dropped rows over the proven box.
  cert.dropped_residual = 0.0;
  for (int e : cert.dropped) {
    const Interval enc = ev.residual(e, cert.box);
    const double s = ev.scale(e, point);
    if (!contains_zero(enc)) {
      cert.dropped_residual = std::max(cert.dropped_residual, magnitude(enc) / s);
      return fail("dropped equation '" + original.equations[static_cast<std::size_t>(e)].tag +
                  "' is nonzero on the whole box: no solution of the full system there");
    }
    cert.dropped_residual = std::max(cert.dropped_residual, magnitude(enc) / s);
  }
  if (cert.dropped_residual > options.dropped_tolerance)
    return fail("dropped equations are not tight on the box (|enclosure| / scale = " + number_text(cert.dropped_residual) + ")");

  cert.within_ranges = true;
  for (int i = 0; i < nv; ++i) {
    const auto& r = original.variable(i).range;
    const auto& b = cert.box[static_cast<std::size_t>(i)];
    if (b.lo < r.lo || b.hi > r.hi) cert.within_ranges = false;
  }
  cert.proven = true;
  cert.reason.clear();
  cert.method = cert.dropped.empty() ? "krawczyk"
                                     : "krawczyk (reduced, " + std::to_string(cert.dropped.size()) + " rows dropped)";
  cert.seconds = seconds_since(t0);
  return cert;
}

}  // namespace taskgrasp::solver
