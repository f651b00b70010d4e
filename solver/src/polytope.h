// Polytope relaxations of the nonlinear canonical equations over a box (thesis §3.3.3,
// Fig. 3.5), made rigorous: every row is valid for *every* real point of the equation's
// surface inside the box, not only up to floating-point error.
//
//  - x_t = x_a^2: the triangle A1 A2 A3 (secant above, tangents at both box ends below) plus the
//    tangent at the midpoint. Tangent slopes 2p are exact, their offsets p^2 rounded outwards;
//    the secant's slope l+u is rounded, its offset is the rounded-up maximum of the convex
//    x^2 - s x over the two interval ends.
//  - x_t = x_a x_b: the four McCormick facets; slopes are box ends (exact), offsets outward.
//  - x_t = f(x_a, x_b): the convex hull of the control points of f restricted to the box
//    (de Casteljau / blossoming, in outward-rounded interval arithmetic, so the *exact*
//    restricted control values are enclosed). Facet directions are found in floating point on
//    the normalised grid; any direction gives a valid row once its offset is the rounded-up
//    maximum over the enclosed control points, which is what is computed.
#pragma once

#include "taskgrasp/compiler/system.h"

#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace taskgrasp::solver::polytope {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// lo <= sum_k coef[k] * x[col[k]] <= hi over at most three variables. size == 0: a free row.
struct Row {
  int size = 0;
  std::array<int, 3> col{-1, -1, -1};
  std::array<double, 3> coef{0.0, 0.0, 0.0};
  double lo = -kInf;
  double hi = kInf;

  bool is_free() const { return size == 0 || (lo == -kInf && hi == kInf); }
  void add(int c, double v) {
    if (v == 0.0) return;
    col[static_cast<std::size_t>(size)] = c;
    coef[static_cast<std::size_t>(size)] = v;
    ++size;
  }
  void clear() { *this = Row{}; }
};

/// Outward-rounded interval arithmetic (round to nearest, then one ulp outwards: a valid
/// enclosure of the exact result of each operation).
struct Iv {
  double lo = 0.0, hi = 0.0;
  static Iv point(double x) { return {x, x}; }
};
Iv operator+(Iv a, Iv b);
Iv operator-(Iv a, Iv b);
Iv operator*(Iv a, Iv b);
Iv hull(Iv a, Iv b);

/// Enclosures of the control values of f restricted to [a0,a1] x [b0,b1] (any reals, not only
/// subsets of [0,1]), reparametrised to [0,1]^2; row-major like f.coefficients.
std::vector<Iv> restricted_enclosure(const grammar::BernsteinPoly& f, double a0, double a1, double b0, double b1);

/// Rows for x_t = x_a^2 over x_a in xa (4 rows).
void square_rows(int t, int a, compiler::Interval xa, std::span<Row> out);
inline constexpr int kSquareRows = 4;
/// Rows for x_t = x_a x_b over xa x xb (4 rows).
void product_rows(int t, int a, int b, compiler::Interval xa, compiler::Interval xb, std::span<Row> out);
inline constexpr int kProductRows = 4;

/// Options of the Bernstein hull.
struct HullOptions {
  /// Widths below rel_width_floor * (1 + |bound|) get zero slope (avoids huge coefficients).
  double rel_width_floor = 1e-9;
};

/// Row slots a Bernstein equation needs: 1 range row + the hull facets (<= 2 d_a d_b per side).
int bernstein_slots(const compiler::Equation& e);
/// Fills out[0..k) with valid rows for x_t = f(x_a, x_b) over the box, clears the rest; returns k.
int bernstein_rows(const compiler::Equation& e, compiler::Interval xa, compiler::Interval xb, std::span<Row> out,
                   const HullOptions& options = {});

/// Fills the rows of any nonlinear canonical equation (slots(e) rows).
int slots(const compiler::Equation& e);
void relaxation_rows(const compiler::Equation& e, const std::vector<compiler::Interval>& box, std::span<Row> out,
                     const HullOptions& options = {});

}  // namespace taskgrasp::solver::polytope
