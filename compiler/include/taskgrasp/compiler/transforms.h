// Rewrites of an equation system: loop-closure elimination (§3.2.5) and the expansion to the
// canonical form (§3.3.1). Both return a new system; names and tags of what survives are kept,
// so the IR of the two forms diffs line by line.
#pragma once

#include "taskgrasp/compiler/system.h"

#include <vector>

namespace taskgrasp::compiler {

/// Eliminates the link positions r_l: every joint-point equation (3.8/3.10) defines the child's
/// position and is substituted away; the first contact's point equation (3.15) defines the
/// object's position; the remaining contact point equations become loop-closure equations.
System eliminate_positions(const System& original);

/// Expansion to linear equations plus x_k = x_i^2, x_k = x_i x_j (new variables named `sq[x]`
/// and `mul[a,b]`, sorted by name after the original ones) and the Bernstein equations unchanged.
System to_canonical(const System& original);

/// Extends a point of `original` to the variables of to_canonical(original) / a system that
/// contains all of original's variables plus auxiliaries defined by kSquare/kProduct equations.
std::vector<double> extend_point(const System& original, const std::vector<double>& x, const System& target);

/// Numerical dimension at a point: nv - rank of the Jacobian (SVD, relative tolerance).
int numerical_dimension(const System& system, const std::vector<double>& x, double tolerance = 1e-9);

/// Largest |residual| over all equations.
double max_residual(const System& system, const std::vector<double>& x);

/// Largest |residual_i| / max(1, largest |term| of equation i at x): scale-free, so that an
/// equation of squared millimetres (terms ~1e5) and one of unit vectors are judged alike.
double max_relative_residual(const System& system, const std::vector<double>& x);

}  // namespace taskgrasp::compiler
