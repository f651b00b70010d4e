#include "taskgrasp/grammar/bezier.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace taskgrasp::grammar {

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

double bernstein(int i, int n, double t) {
  if (i < 0 || i > n) return 0.0;
  double r = binomial(n, i);
  for (int k = 0; k < i; ++k) r *= t;
  for (int k = 0; k < n - i; ++k) r *= 1.0 - t;
  return r;
}

namespace {

// (1 - t) x + t y, but x itself where y is x: a coordinate the patch holds constant (a flat
// face's z) stays exactly that constant in a region of it, where the sum rounded it
// (15 -> 15.000000000000002 in a region s in [0.25, 0.75], a needless line of `diff`).
double lerp(double x, double y, double t) { return x == y ? x : (1.0 - t) * x + t * y; }
Eigen::Vector3d lerp(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double t) {
  return {lerp(x.x(), y.x(), t), lerp(x.y(), y.y(), t), lerp(x.z(), y.z(), t)};
}

// Coefficients of a degree-n Bernstein polynomial restricted to [a, b], reparametrised to [0,1]:
// the i-th is the polynomial's blossom at (a, ..., a, b, ..., b), b i times, by de Casteljau
// steps at a and at b. Never a step at a / b, as a split at b and then at a / b takes: [-15, 15]
// restricted to [0.25, 0.75] is [-7.5, 7.5], where those two splits gave -7.500000000000002.
template <typename T>
std::vector<T> restrict_1d(const std::vector<T>& c, double a, double b) {
  const std::size_t n = c.size();
  if (n <= 1) return c;
  const std::size_t degree = n - 1;
  std::vector<T> out(n);
  for (std::size_t i = 0; i <= degree; ++i) {
    std::vector<T> work = c;
    for (std::size_t level = 0; level < degree; ++level) {
      const double t = level < degree - i ? a : b;
      for (std::size_t k = 0; k + 1 < n - level; ++k) work[k] = lerp(work[k], work[k + 1], t);
    }
    out[i] = work[0];
  }
  return out;
}

template <typename T>
std::vector<T> restrict_2d(const std::vector<T>& c, int m, int n, double u0, double u1, double v0, double v1) {
  std::vector<T> out = c;
  const std::size_t rows = static_cast<std::size_t>(m + 1), cols = static_cast<std::size_t>(n + 1);
  for (std::size_t j = 0; j < cols; ++j) {  // along u, column by column
    std::vector<T> line(rows);
    for (std::size_t i = 0; i < rows; ++i) line[i] = out[i * cols + j];
    line = restrict_1d(line, u0, u1);
    for (std::size_t i = 0; i < rows; ++i) out[i * cols + j] = line[i];
  }
  for (std::size_t i = 0; i < rows; ++i) {  // along v, row by row
    std::vector<T> line(out.begin() + static_cast<std::ptrdiff_t>(i * cols),
                        out.begin() + static_cast<std::ptrdiff_t>((i + 1) * cols));
    line = restrict_1d(line, v0, v1);
    std::copy(line.begin(), line.end(), out.begin() + static_cast<std::ptrdiff_t>(i * cols));
  }
  return out;
}

}  // namespace

double BernsteinPoly::evaluate(double u, double v) const {
  double s = 0.0;
  for (int i = 0; i <= degree_u; ++i) {
    const double bu = bernstein(i, degree_u, u);
    for (int j = 0; j <= degree_v; ++j) s += coefficient(i, j) * bu * bernstein(j, degree_v, v);
  }
  return s;
}

BernsteinPoly BernsteinPoly::restricted(double u0, double u1, double v0, double v1) const {
  BernsteinPoly out = *this;
  out.coefficients = restrict_2d(coefficients, degree_u, degree_v, u0, u1, v0, v1);
  return out;
}

BezierPatch::BezierPatch(int degree_u, int degree_v, std::vector<Eigen::Vector3d> control_points)
    : degree_u_(degree_u), degree_v_(degree_v), points_(std::move(control_points)) {
  if (degree_u < 0 || degree_v < 0 ||
      points_.size() != static_cast<std::size_t>((degree_u + 1) * (degree_v + 1))) {
    throw std::invalid_argument("BezierPatch: control point count does not match the degree");
  }
}

Eigen::Vector3d BezierPatch::evaluate(double u, double v) const {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i <= degree_u_; ++i) {
    const double bu = bernstein(i, degree_u_, u);
    for (int j = 0; j <= degree_v_; ++j) p += control_point(i, j) * (bu * bernstein(j, degree_v_, v));
  }
  return p;
}

Eigen::Vector3d BezierPatch::derivative_u(double u, double v) const {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (int i = 0; i < degree_u_; ++i) {
    const double bu = bernstein(i, degree_u_ - 1, u);
    for (int j = 0; j <= degree_v_; ++j)
      d += (control_point(i + 1, j) - control_point(i, j)) * (degree_u_ * bu * bernstein(j, degree_v_, v));
  }
  return d;
}

Eigen::Vector3d BezierPatch::derivative_v(double u, double v) const {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (int i = 0; i <= degree_u_; ++i) {
    const double bu = bernstein(i, degree_u_, u);
    for (int j = 0; j < degree_v_; ++j)
      d += (control_point(i, j + 1) - control_point(i, j)) * (degree_v_ * bu * bernstein(j, degree_v_ - 1, v));
  }
  return d;
}

Eigen::Vector3d BezierPatch::normal(double u, double v) const {
  return derivative_u(u, v).cross(derivative_v(u, v));
}

BezierPatch BezierPatch::normal_patch() const {
  if (!is_surface()) throw std::logic_error("normal_patch: only surfaces have a normal patch");
  const int m = degree_u_, n = degree_v_;
  const int dm = 2 * m - 1, dn = 2 * n - 1;
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>((dm + 1) * (dn + 1)), Eigen::Vector3d::Zero());
  // p_u = m * sum (b_{i+1,j} - b_ij) B_{i,m-1}(u) B_{j,n}(v); p_v likewise with degrees (m, n-1).
  for (int i1 = 0; i1 < m; ++i1) {
    for (int j1 = 0; j1 <= n; ++j1) {
      const Eigen::Vector3d a = m * (control_point(i1 + 1, j1) - control_point(i1, j1));
      for (int i2 = 0; i2 <= m; ++i2) {
        for (int j2 = 0; j2 < n; ++j2) {
          const Eigen::Vector3d b = n * (control_point(i2, j2 + 1) - control_point(i2, j2));
          const double wu = binomial(m - 1, i1) * binomial(m, i2) / binomial(dm, i1 + i2);
          const double wv = binomial(n, j1) * binomial(n - 1, j2) / binomial(dn, j1 + j2);
          out[static_cast<std::size_t>((i1 + i2) * (dn + 1) + (j1 + j2))] += (wu * wv) * a.cross(b);
        }
      }
    }
  }
  return BezierPatch(dm, dn, std::move(out));
}

BernsteinPoly BezierPatch::component(int axis) const {
  BernsteinPoly f{degree_u_, degree_v_, {}};
  f.coefficients.reserve(points_.size());
  for (const auto& p : points_) f.coefficients.push_back(p[axis]);
  return f;
}

BezierPatch BezierPatch::restricted(double u0, double u1, double v0, double v1) const {
  return BezierPatch(degree_u_, degree_v_, restrict_2d(points_, degree_u_, degree_v_, u0, u1, v0, v1));
}

BezierPatch BezierPatch::transformed(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) const {
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(points_.size());
  for (const auto& p : points_) pts.push_back(rotation * p + translation);
  return BezierPatch(degree_u_, degree_v_, std::move(pts));
}

std::array<Eigen::Vector3d, 2> BezierPatch::control_bounds() const {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& p : points_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

double BezierPatch::max_control_norm() const {
  double r = 0.0;
  for (const auto& p : points_) r = std::max(r, p.norm());
  return r;
}

double BezierPatch::min_normal_norm_on_grid(int k, double* u_at, double* v_at) const {
  // p_u and p_v from difference control points and tabulated Bernstein bases: O(k^2 M N).
  const int m = degree_u_, n = degree_v_;
  auto table = [&](int degree) {
    std::vector<double> t(static_cast<std::size_t>((k + 1) * (degree + 1)));
    for (int a = 0; a <= k; ++a)
      for (int i = 0; i <= degree; ++i) t[static_cast<std::size_t>(a * (degree + 1) + i)] = bernstein(i, degree, double(a) / k);
    return t;
  };
  const auto bm = table(m), bm1 = table(std::max(m - 1, 0)), bn = table(n), bn1 = table(std::max(n - 1, 0));
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a <= k; ++a) {
    for (int b = 0; b <= k; ++b) {
      Eigen::Vector3d du = Eigen::Vector3d::Zero(), dv = Eigen::Vector3d::Zero();
      for (int i = 0; i < m; ++i)
        for (int j = 0; j <= n; ++j)
          du += (control_point(i + 1, j) - control_point(i, j)) * (bm1[static_cast<std::size_t>(a * m + i)] * bn[static_cast<std::size_t>(b * (n + 1) + j)]);
      for (int i = 0; i <= m; ++i)
        for (int j = 0; j < n; ++j)
          dv += (control_point(i, j + 1) - control_point(i, j)) * (bm[static_cast<std::size_t>(a * (m + 1) + i)] * bn1[static_cast<std::size_t>(b * n + j)]);
      const double norm = (m * n) * du.cross(dv).norm();
      if (norm < best) {
        best = norm;
        if (u_at) *u_at = double(a) / k;
        if (v_at) *v_at = double(b) / k;
      }
    }
  }
  return best;
}

}  // namespace taskgrasp::grammar
