// Sparse multivariate polynomials over the variables of an equation system.
//
// The algebra the compiler writes thesis §3.2 with: link poses, joint and contact constraints
// are built as sums and products of variables and constants, then simplified (like terms
// combined, zeros dropped). Variables are indices into a System's variable list.
#pragma once

#include <map>
#include <utility>
#include <vector>

namespace taskgrasp::compiler {

/// A product of variables with exponents, sorted by variable index; empty = the constant 1.
using Monomial = std::vector<std::pair<int, int>>;

class Polynomial {
 public:
  Polynomial() = default;
  static Polynomial constant(double c);
  static Polynomial variable(int index, double coefficient = 1.0);

  const std::map<Monomial, double>& terms() const { return terms_; }
  bool is_zero() const { return terms_.empty(); }
  int degree() const;
  bool is_constant() const { return degree() <= 0; }
  /// Coefficient of the monomial `m` (0 when absent).
  double coefficient(const Monomial& m) const;
  /// Coefficient of x_index when the polynomial is linear in it and x_index appears only to the
  /// first power in terms without other variables; 0 otherwise.
  double linear_coefficient(int index) const;
  bool contains(int index) const;

  Polynomial& operator+=(const Polynomial& o);
  Polynomial& operator-=(const Polynomial& o);
  Polynomial& operator*=(double c);
  friend Polynomial operator+(Polynomial a, const Polynomial& b) { return a += b; }
  friend Polynomial operator-(Polynomial a, const Polynomial& b) { return a -= b; }
  friend Polynomial operator*(Polynomial a, double c) { return a *= c; }
  friend Polynomial operator*(double c, Polynomial a) { return a *= c; }
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  Polynomial operator-() const { return *this * -1.0; }

  /// Adds c * m, dropping the term if it cancels.
  void add_term(const Monomial& m, double c);
  /// Replaces x_index by `value` everywhere.
  Polynomial substituted(int index, const Polynomial& value) const;
  /// Renumbers variables through `map` (old index -> new index; -1 must not occur in use).
  Polynomial renumbered(const std::vector<int>& map) const;

  double evaluate(const std::vector<double>& x) const;
  /// d/dx_index evaluated at x.
  double derivative(int index, const std::vector<double>& x) const;

  friend bool operator==(const Polynomial&, const Polynomial&) = default;

 private:
  std::map<Monomial, double> terms_;
};

/// Multiplies two monomials (merging exponents).
Monomial multiply(const Monomial& a, const Monomial& b);

}  // namespace taskgrasp::compiler
