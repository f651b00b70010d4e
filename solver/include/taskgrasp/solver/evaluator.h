// Fast evaluation of an equation system (either form): residuals, gradients and Jacobians at
// points (double), and enclosures of residuals and gradients over boxes (interval.h, outward
// rounded), for the local solver (newton.h) and the certification (certify.h).
//
// Polynomials are flattened to (coefficient, factors) lists; Bernstein equations
// x_t = f(x_a, x_b) are evaluated by de Casteljau, and their partial derivatives are the exact
// Bernstein polynomials m (c_{i+1,j} - c_{i,j}) of degree (m-1) x n (and likewise in v), with
// interval coefficients for the enclosures. Residuals follow compiler::Equation::residual:
// poly(x), or x_t - rhs(x).
#pragma once

#include "taskgrasp/compiler/system.h"
#include "taskgrasp/solver/interval.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace taskgrasp::solver {

class Evaluator {
 public:
  explicit Evaluator(const compiler::System& system);

  int nv() const { return nv_; }
  int ne() const { return static_cast<int>(eqs_.size()); }
  /// The variables of equation e, sorted and distinct; gradients are given in this order.
  const std::vector<int>& variables(int e) const { return eqs_[static_cast<std::size_t>(e)].vars; }

  double residual(int e, const std::vector<double>& x) const;
  /// All residuals into r (resized to ne).
  void residuals(const std::vector<double>& x, Eigen::VectorXd& r) const;
  /// max(1, largest |term| of the residual) at x: what a relative residual is measured against
  /// (a term of x_t - f(u, v) is x_t or f(u, v)).
  double scale(int e, const std::vector<double>& x) const;
  /// Largest |r_e| / scale(e) over all equations.
  double relative_residual(const std::vector<double>& x) const;
  /// Gradient of equation e at x into g[k] for variables(e)[k].
  void gradient(int e, const std::vector<double>& x, double* g) const;
  /// ne x nv Jacobian (compressed).
  Eigen::SparseMatrix<double> jacobian(const std::vector<double>& x) const;
  Eigen::MatrixXd dense_jacobian(const std::vector<double>& x) const;

  /// Enclosure of equation e's residual over the box (one interval per variable).
  Interval residual(int e, const std::vector<Interval>& box) const;
  /// Enclosures of equation e's partial derivatives over the box, into g[k] for variables(e)[k].
  void gradient(int e, const std::vector<Interval>& box, Interval* g) const;

 private:
  struct Factor {
    int local = 0;  ///< index into vars
    int exponent = 1;
  };
  struct Term {
    double coef = 0.0;
    int begin = 0, end = 0;  ///< factors_
  };
  struct Eq {
    compiler::Equation::Kind kind = compiler::Equation::Kind::kPolynomial;
    std::vector<int> vars;
    int term_begin = 0, term_end = 0;
    // kSquare / kProduct / kBernstein: local indices of target, a, b (-1 when absent).
    int t = -1, a = -1, b = -1;
    int bern = -1;
  };
  struct Bern {
    grammar::BernsteinPoly f, fu, fv;
    IntervalBernstein fi, fui, fvi;
  };

  int nv_ = 0;
  std::vector<Eq> eqs_;
  std::vector<Term> terms_;
  std::vector<Factor> factors_;
  std::vector<Bern> berns_;
};

/// De Casteljau evaluation of a Bernstein polynomial (stable; same value as f.evaluate()).
double bernstein_value(const grammar::BernsteinPoly& f, double u, double v);
/// The exact partial derivatives of f (degree (m-1) x n, resp. m x (n-1); degree 0 and zero
/// when f is constant in that direction). Coefficients are rounded to double.
grammar::BernsteinPoly bernstein_derivative_u(const grammar::BernsteinPoly& f);
grammar::BernsteinPoly bernstein_derivative_v(const grammar::BernsteinPoly& f);

}  // namespace taskgrasp::solver
