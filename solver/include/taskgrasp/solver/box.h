// Boxes over the canonical variables and the contractor interface of the solve stage.
//
// The branch-and-prune solver of thesis §3.3.2 (after ibex's composition of contractors,
// bisectors and buffers): a Box is one interval per canonical variable; a Contractor shrinks a
// box without ever discarding a solution of the canonical system inside it (rigour: every bound
// it computes is rounded outwards); the solver splits boxes contractors cannot shrink enough.
#pragma once

#include "taskgrasp/compiler/system.h"
#include "taskgrasp/solver/deadline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace taskgrasp::solver {

using compiler::Interval;

/// The next double below / above x (outward rounding of a computed bound).
inline double down(double x) { return std::nextafter(x, -std::numeric_limits<double>::infinity()); }
inline double up(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }

struct Box {
  std::vector<Interval> x;

  /// The system's variable ranges, each widened outwards by kInitialSlack relative. Why: the
  /// compiler computes constants (normal-patch coefficients, their norms, link offsets) and
  /// range ends (cosines of limits) in floating point; the exact solutions of the equations
  /// then lie up to a few ulps outside a zero-width range such as [|n|, |n|], and a rigorous
  /// contractor would rightly prove that box empty (found on a planted 4-contact problem:
  /// nu^2 = n.n with every term a point interval). The slack is far below any tolerance.
  static constexpr double kInitialSlack = 1e-12;
  static Box initial(const compiler::System& s) {
    Box b;
    for (const auto& v : s.variables) {
      Interval r = v.range;
      r.lo -= kInitialSlack * std::max(1.0, std::abs(r.lo));
      r.hi += kInitialSlack * std::max(1.0, std::abs(r.hi));
      b.x.push_back(r);
    }
    return b;
  }
  std::size_t size() const { return x.size(); }
  bool is_empty() const {
    for (const auto& i : x)
      if (!(i.lo <= i.hi)) return true;
    return false;
  }
  std::vector<double> midpoint() const {
    std::vector<double> m;
    for (const auto& i : x) m.push_back(0.5 * (i.lo + i.hi));
    return m;
  }
  bool contains(const std::vector<double>& p) const {
    for (std::size_t k = 0; k < x.size(); ++k)
      if (!(x[k].lo <= p[k] && p[k] <= x[k].hi)) return false;
    return true;
  }
};

enum class Contraction {
  kUnchanged,   ///< nothing could be removed
  kContracted,  ///< some bounds moved
  kEmpty,       ///< proven: no solution of the system in the box
};

/// Shrinks boxes of one canonical system; must never remove a solution (outward rounding).
class Contractor {
 public:
  virtual ~Contractor() = default;
  virtual std::string name() const = 0;
  virtual Contraction contract(Box& box) = 0;
  /// The same, but a contractor whose call can run long stops once `deadline` has passed,
  /// leaving a valid (less contracted) box; never kEmpty for a box it did not prove empty.
  /// Contractors whose calls are short ignore the deadline.
  virtual Contraction contract_until(Box& box, const Deadline& deadline) {
    (void)deadline;
    return contract(box);
  }
};

}  // namespace taskgrasp::solver
