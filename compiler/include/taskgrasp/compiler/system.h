// The equation-system IR: variables with initial ranges, and equations tagged with their origin.
//
// One value type for both forms of thesis ch.3: the *original* system Phi(q) = 0 (§3.2.5:
// polynomial equations plus Bernstein-form patch equations) and the *canonical* system
// (§3.3.1, Eq. 3.29: linear equations, x_k = x_i^2, x_k = x_i x_j and x_k = f(x_i, x_j)).
// Names come from spec entities (`index.distal.R.c.x`, `contact[index.tip~handle.left].u`),
// every equation carries a unique tag and the thesis equation it instantiates, and the order
// is deterministic, so that the printed text (ir_text.h) is a reviewable diff.
#pragma once

#include "taskgrasp/compiler/polynomial.h"
#include "taskgrasp/grammar/bezier.h"

#include <map>
#include <string>
#include <vector>

namespace taskgrasp::compiler {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double width() const { return hi - lo; }
  bool contains(double x) const { return lo <= x && x <= hi; }
  friend bool operator==(const Interval&, const Interval&) = default;
};

struct Variable {
  std::string name;
  Interval range;  ///< the initial box (thesis §3.3.2)
  friend bool operator==(const Variable&, const Variable&) = default;
};

struct Equation {
  enum class Kind {
    kPolynomial,  ///< poly(x) = 0 (linear in the canonical form)
    kSquare,      ///< x_target = x_a^2              (Eq. 3.30)
    kProduct,     ///< x_target = x_a * x_b          (Eq. 3.31)
    kBernstein,   ///< x_target = f(x_a, x_b)        (Eq. 3.32); b = -1 for f(x_a), -1/-1 for a constant
  };
  Kind kind = Kind::kPolynomial;
  std::string tag;     ///< unique within the system, e.g. "link.unit_c[index.distal]"
  std::string origin;  ///< thesis equation, e.g. "3.4"
  Polynomial poly;     ///< kPolynomial
  int target = -1, a = -1, b = -1;
  grammar::BernsteinPoly f;  ///< kBernstein, over [0,1]^2

  /// Residual at x: poly(x), or x_target - rhs(x).
  double residual(const std::vector<double>& x) const;
  friend bool operator==(const Equation&, const Equation&) = default;
};

enum class Form { kOriginal, kCanonical };

struct System {
  std::string task;          ///< task name
  std::string spec_hash;     ///< grammar::LoadedSpec::content_hash
  std::string tool_version;
  Form form = Form::kOriginal;
  /// Equations known to be implied by others (one per revolute joint and per surface contact,
  /// thesis §3.4.2), for the predicted dimension d = nv - ne + redundant.
  int redundant = 0;
  std::vector<Variable> variables;
  std::vector<Equation> equations;

  int add_variable(const std::string& name, Interval range);  ///< throws on a duplicate name
  int index_of(const std::string& name) const;                ///< -1 when absent
  const Variable& variable(int i) const { return variables[static_cast<std::size_t>(i)]; }
  int nv() const { return static_cast<int>(variables.size()); }
  int ne() const { return static_cast<int>(equations.size()); }
  int predicted_dimension() const { return nv() - ne() + redundant; }
  /// Rebuilds the name index after variables were edited directly.
  void reindex();
  /// Counts of equations per tag family (the tag up to its first '['), for summaries.
  std::map<std::string, int> family_counts() const;

  friend bool operator==(const System& x, const System& y) {
    return x.task == y.task && x.spec_hash == y.spec_hash && x.tool_version == y.tool_version && x.form == y.form &&
           x.redundant == y.redundant && x.variables == y.variables && x.equations == y.equations;
  }

 private:
  std::map<std::string, int> index_;
};

}  // namespace taskgrasp::compiler
