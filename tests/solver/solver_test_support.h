// Planted SA-hand problems for the solver tests: a task whose object is placed so that the
// given hand patches touch it at a random joint configuration, its original and canonical
// systems, and the planted point on both.
#pragma once

#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/compiler/transforms.h"
#include "taskgrasp/solver/box.h"
#include "taskgrasp/solver/newton.h"
#include "test_support.h"

#include <algorithm>

#include <string>
#include <vector>

namespace taskgrasp::testing {

struct Planted {
  compiler::System original, canonical;
  std::vector<double> raw;  ///< the configuration's values from build_system (may leave zero-width ranges by an ulp)
  std::vector<double> x;    ///< raw clamped into the variable ranges and polished (solver::polish)
  std::vector<double> xc;   ///< x extended to the canonical system
};

inline Planted planted(const std::vector<std::string>& patches, unsigned seed) {
  static const grammar::HandSpec hand = load_hand("specs/hands/sah.yaml");
  compiler::Configuration cfg;
  const auto task = planted_task(hand, patches, compiler::random_angles(hand, seed), cfg);
  auto built = compiler::build_system(task, compiler::CompileOptions{}, &cfg);
  Planted p;
  p.original = std::move(built.system);
  p.raw = *built.point;
  p.x = p.raw;
  for (std::size_t i = 0; i < p.x.size(); ++i) p.x[i] = std::clamp(p.x[i], p.original.variables[i].range.lo, p.original.variables[i].range.hi);
  p.x = solver::polish(p.original, p.x).x;
  p.canonical = compiler::to_canonical(p.original);
  p.xc = compiler::extend_point(p.original, p.x, p.canonical);
  return p;
}

inline const std::vector<std::vector<std::string>>& contact_sets() {
  static const std::vector<std::vector<std::string>> sets = {
      {"index.tip", "thumb.tip"},
      {"index.tip", "thumb.tip", "middle.tip"},
      {"index.tip", "thumb.tip", "middle.tip", "ring.tip"},
  };
  return sets;
}

}  // namespace taskgrasp::testing
