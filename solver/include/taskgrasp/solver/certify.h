// Certification of a point solution of the ORIGINAL system, whose solution set has dimension
// d > 0 (thesis §3.4.2: d = nv - ne + redundant).
//
// 1. Variables with a zero-width range are parameters: they stay at the point's value.
// 2. A column-pivoted QR of the Jacobian J (at the point, over the other variables) gives its
//    rank r and an order of the columns by how much each adds to the span of the earlier ones;
//    the first r are the unknowns, the last d = (free variables) - r, the columns least needed
//    for full rank, are fixed at the point's values as well. (Columns are scaled by
//    max(1, |x_j|), so the choice is by sensitivity to relative changes.)
// 3. The remaining system has ne equations in r unknowns with J of rank r: the ne - r rows a
//    column-pivoted QR of the transposed Jacobian puts last (the redundant equations, e.g. the
//    third component of an axis alignment, and rows that vanish once the parameters are fixed)
//    are dropped, which leaves a square r x r system.
// 4. Krawczyk test in outward-rounded interval arithmetic (interval.h, evaluator.h) on
//    X = y0 + [-rho, rho], rho_i = radius max(1, |y0_i|), with epsilon-inflation up to
//    max_radius: K(X) = y0 - C F(y0) + (I - C J(X)) (X - y0), C ~ J(y0)^{-1}. K(X) in the
//    interior of X proves that X holds exactly one solution of the square system (with the
//    fixed values), and that solution lies in K(X), which is the box reported. Nothing can be
//    proven when the Jacobian at the point is not finite (an overflow) or when an equation's
//    residual has no bounded enclosure there (interval Bernstein evaluation gives up beyond
//    kMaxRestrictDegree, interval.h: the normal equations of a degree-12 patch have degree 23);
//    `reason` names the equation, in words.
// 5. Honesty about dropped rows: the proof covers the reduced system only. The dropped rows'
//    residual enclosures over the box must contain 0 and be tight (|enclosure| <= dropped_tolerance
//    times the equation's scale), else the result is "not proven"; a proven certificate with
//    dropped rows is reported as "krawczyk (reduced, k rows dropped)". An enclosure that excludes
//    0 proves the full system has no solution in the box with these fixed values.
#pragma once

#include "taskgrasp/compiler/system.h"
#include "taskgrasp/solver/box.h"

#include <string>
#include <vector>

namespace taskgrasp::solver {

struct CertifyOptions {
  /// Initial relative box radius: rho_i = radius * max(1, |x_i|).
  double radius = 1e-8;
  /// Inflation never makes the box larger than this (relative, like radius).
  double max_radius = 1e-6;
  int inflation_steps = 6;
  /// Relative threshold on |R_ii| / |R_00| for the rank decisions of the pivoted QRs.
  double rank_tolerance = 1e-9;
  /// Dropped rows must have |residual enclosure| <= dropped_tolerance * scale over the box.
  double dropped_tolerance = 1e-6;
};

struct Certificate {
  bool proven = false;
  /// "krawczyk", "krawczyk (reduced, k rows dropped)", or "none" when not proven.
  std::string method = "none";
  std::string reason;  ///< why it is not proven, in words (empty when proven; never a NaN)
  int dimension = 0;   ///< numerical d: free variables - rank of the Jacobian
  int predicted_dimension = 0;
  std::vector<int> parameters;  ///< zero-width-range variables, kept at the point's values
  std::vector<int> fixed;       ///< the d variables fixed at the point's values
  std::vector<int> unknowns;    ///< variables of the square subsystem
  std::vector<int> rows;        ///< its equations
  std::vector<int> dropped;     ///< equations left out of the proof (checked on the box only)
  /// One interval per variable: points for parameters and fixed variables; for the unknowns the
  /// enclosure K(X) of the unique solution of the square subsystem (when proven).
  std::vector<Interval> box;
  double contraction = 0.0;       ///< max_i width(K_i) / width(X_i) in the last Krawczyk step
  double box_radius = 0.0;        ///< relative radius of the last X tried
  double dropped_residual = 0.0;  ///< max_e |enclosure_e| / scale_e over the dropped rows
  bool within_ranges = false;     ///< the box lies inside the variables' ranges
  double seconds = 0.0;
};

Certificate certify(const compiler::System& original, const std::vector<double>& point, const CertifyOptions& options = {});

}  // namespace taskgrasp::solver
