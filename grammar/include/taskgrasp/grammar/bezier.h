// Bézier patches p(u,v) = sum_ij b_ij B_i,M(u) B_j,N(v) over [0,1]^2 (thesis Eq. 3.3).
//
// The value type of every contact region in a spec. Degenerate forms are patches too: a curve
// has N = 0 (control points (M+1) x 1), a point has M = N = 0. The normal n = p_u x p_v is
// itself a Bézier patch of degree (2M-1) x (2N-1) (thesis Eq. 3.19); normal_patch() computes
// its control points exactly, so the compiler can write Eqs. 3.24-3.25 in Bernstein form.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace taskgrasp::grammar {

/// Binomial coefficient C(n, k) as a double (exact for the small degrees used here).
double binomial(int n, int k);
/// Bernstein basis value B_{i,n}(t).
double bernstein(int i, int n, double t);

/// A scalar polynomial in Bernstein form of degrees (m, n): coefficient c(i, j).
/// The bivariate building block of Eq. 3.32 (x_k = f(x_i, x_j)).
struct BernsteinPoly {
  int degree_u = 0;
  int degree_v = 0;
  std::vector<double> coefficients;  ///< row-major: (degree_u+1) x (degree_v+1)

  double coefficient(int i, int j) const { return coefficients[static_cast<std::size_t>(i * (degree_v + 1) + j)]; }
  double& coefficient(int i, int j) { return coefficients[static_cast<std::size_t>(i * (degree_v + 1) + j)]; }
  double evaluate(double u, double v) const;
  /// Control values of the same polynomial restricted to [u0,u1] x [v0,v1], reparametrised to [0,1]^2.
  BernsteinPoly restricted(double u0, double u1, double v0, double v1) const;
  friend bool operator==(const BernsteinPoly&, const BernsteinPoly&) = default;
};

class BezierPatch {
 public:
  BezierPatch() = default;
  /// control_points: (degree_u+1) rows of (degree_v+1) points, rows along u.
  BezierPatch(int degree_u, int degree_v, std::vector<Eigen::Vector3d> control_points);

  int degree_u() const { return degree_u_; }
  int degree_v() const { return degree_v_; }
  bool is_point() const { return degree_u_ == 0 && degree_v_ == 0; }
  bool is_curve() const { return (degree_u_ == 0) != (degree_v_ == 0); }
  bool is_surface() const { return degree_u_ > 0 && degree_v_ > 0; }

  const Eigen::Vector3d& control_point(int i, int j) const { return points_[index(i, j)]; }
  const std::vector<Eigen::Vector3d>& control_points() const { return points_; }

  Eigen::Vector3d evaluate(double u, double v) const;
  Eigen::Vector3d derivative_u(double u, double v) const;
  Eigen::Vector3d derivative_v(double u, double v) const;
  /// n(u,v) = p_u x p_v evaluated directly.
  Eigen::Vector3d normal(double u, double v) const;

  /// The exact normal patch n = p_u x p_v of degree (2M-1) x (2N-1). Surfaces only.
  BezierPatch normal_patch() const;
  /// The coordinate polynomial `axis` (0,1,2) in Bernstein form.
  BernsteinPoly component(int axis) const;
  /// The same surface on [u0,u1] x [v0,v1], reparametrised to [0,1]^2 (de Casteljau subdivision).
  BezierPatch restricted(double u0, double u1, double v0, double v1) const;
  /// This patch with every control point mapped through x -> R x + t.
  BezierPatch transformed(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) const;

  /// Axis-aligned box of the control points: by the convex-hull property it encloses the patch.
  std::array<Eigen::Vector3d, 2> control_bounds() const;
  /// Largest distance of a control point from the origin (bounds |p(u,v)|).
  double max_control_norm() const;
  /// Smallest |n(u,v)| on an (k+1) x (k+1) grid of [0,1]^2 (surfaces), for degeneracy checks;
  /// where it occurs goes to u_at, v_at when given.
  double min_normal_norm_on_grid(int k, double* u_at = nullptr, double* v_at = nullptr) const;

  friend bool operator==(const BezierPatch&, const BezierPatch&) = default;

 private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(i * (degree_v_ + 1) + j); }
  int degree_u_ = 0;
  int degree_v_ = 0;
  std::vector<Eigen::Vector3d> points_;
};

}  // namespace taskgrasp::grammar
