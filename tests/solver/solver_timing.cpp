// Timing of the solver building blocks (not a test): propagation per call and per equation,
// Newton iterations and time, certification time. Usage:
//   solver_timing [system.canonical.eqs system.eqs]
// Without arguments it uses planted SA-hand problems only; with the two files of
// `taskgrasp compile` (e.g. specs/tasks/scalpel/upholding.yaml) it also measures on those.
#include "solver_test_support.h"
#include "taskgrasp/compiler/ir_text.h"
#include "taskgrasp/solver/certify.h"
#include "taskgrasp/solver/newton.h"
#include "taskgrasp/solver/propagation.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

using namespace taskgrasp;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

compiler::System read_system(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return compiler::parse_system(ss.str(), path);
}

// Boxes of relative radius `frac` of each variable's range around a centre, clipped to the range.
solver::Box box_around(const compiler::System& s, const std::vector<double>& c, double frac, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  solver::Box b = solver::Box::initial(s);
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double w = b.x[i].hi - b.x[i].lo;
    const double lo = c[i] - frac * w * U(rng), hi = c[i] + frac * w * U(rng);
    b.x[i] = {std::max(b.x[i].lo, lo), std::min(b.x[i].hi, hi)};
  }
  return b;
}

void time_propagation(const char* label, const compiler::System& canonical, const std::vector<double>* centre) {
  solver::PropagationContractor hc4(canonical);
  std::mt19937 rng(5);
  // The initial box.
  {
    const int reps = 200;
    solver::Box b0 = solver::Box::initial(canonical);
    solver::Box b = b0;
    hc4.reset_stats();
    auto r = hc4.contract(b);
    const double revisions = static_cast<double>(hc4.stats().revisions);
    double s = 1e9;
    for (int trial = 0; trial < 5; ++trial) {
      const auto t = Clock::now();
      for (int k = 0; k < reps / 5; ++k) {
        b = b0;
        hc4.contract(b);
      }
      s = std::min(s, since(t) / (reps / 5));
    }
    std::printf("%s initial box: %s, %.1f us/call, %.0f revisions/call (%.2f per equation), %.0f ns/revision\n", label,
                r == solver::Contraction::kEmpty ? "empty" : r == solver::Contraction::kContracted ? "contracted" : "unchanged",
                s * 1e6, revisions, revisions / canonical.ne(), s * 1e9 / revisions);
  }
  // Cost of one revision per equation kind, on a contracted box around the centre (or the
  // contracted initial box).
  {
    solver::Box b = centre ? box_around(canonical, *centre, 0.01, rng) : solver::Box::initial(canonical);
    hc4.contract(b);
    double total[4] = {0, 0, 0, 0};
    int count[4] = {0, 0, 0, 0};
    double terms = 0;
    const int reps = 200;
    for (int e = 0; e < canonical.ne(); ++e) {
      const auto& q = canonical.equations[static_cast<std::size_t>(e)];
      const int kind = static_cast<int>(q.kind);
      double best = 1e9;  // the minimum over batches: robust against other load on the machine
      for (int batch = 0; batch < 5; ++batch) {
        const auto t = Clock::now();
        for (int k = 0; k < reps / 5; ++k) hc4.revise_once(b, e);
        best = std::min(best, since(t) / (reps / 5));
      }
      total[kind] += best;
      ++count[kind];
      if (q.kind == compiler::Equation::Kind::kPolynomial) terms += static_cast<double>(q.poly.terms().size());
    }
    const char* names[4] = {"linear", "square", "product", "bernstein"};
    std::printf("%s ns per revision by kind:", label);
    for (int k = 0; k < 4; ++k)
      if (count[k]) std::printf(" %s %.0f (%d eqs)", names[k], total[k] / count[k] * 1e9, count[k]);
    std::printf("; linear equations average %.1f terms\n", terms / count[0]);
  }
  // Branch-and-prune-like descents: contract, bisect the widest variable, keep a random half,
  // propagate from the split variable only (contract(box, {v})), until empty or 60 levels deep.
  {
    std::int64_t calls = 0, empty = 0;
    double seconds = 0;
    hc4.reset_stats();
    for (int descent = 0; descent < 40; ++descent) {
      solver::Box b = solver::Box::initial(canonical);
      if (hc4.contract(b) == solver::Contraction::kEmpty) break;
      for (int depth = 0; depth < 60; ++depth) {
        std::size_t v = 0;
        for (std::size_t i = 0; i < b.size(); ++i)
          if (b.x[i].hi - b.x[i].lo > b.x[v].hi - b.x[v].lo) v = i;
        const double m = 0.5 * (b.x[v].lo + b.x[v].hi);
        if (rng() % 2) b.x[v].lo = m;
        else b.x[v].hi = m;
        const auto t = Clock::now();
        const auto r = hc4.contract(b, {static_cast<int>(v)});
        seconds += since(t);
        ++calls;
        if (r == solver::Contraction::kEmpty) {
          ++empty;
          break;
        }
      }
    }
    std::printf("%s bisection descents: %lld incremental calls, %.1f us/call, %.0f revisions/call, %lld ended empty\n", label,
                static_cast<long long>(calls), seconds / static_cast<double>(calls) * 1e6,
                static_cast<double>(hc4.stats().revisions) / static_cast<double>(calls), static_cast<long long>(empty));
  }
  // Random sub-boxes (around the planted point or the initial-box midpoint).
  for (double frac : {0.1, 0.01, 0.001}) {
    const std::vector<double> c = centre ? *centre : solver::Box::initial(canonical).midpoint();
    std::vector<solver::Box> boxes;
    for (int k = 0; k < 200; ++k) boxes.push_back(box_around(canonical, c, frac, rng));
    int empty = 0;
    double s = 1e9, revisions = 0;
    for (int trial = 0; trial < 5; ++trial) {  // the minimum over trials (other load on the machine)
      hc4.reset_stats();
      empty = 0;
      std::vector<solver::Box> work = boxes;
      const auto t = Clock::now();
      for (auto& b : work)
        if (hc4.contract(b) == solver::Contraction::kEmpty) ++empty;
      s = std::min(s, since(t) / static_cast<double>(boxes.size()));
      revisions = static_cast<double>(hc4.stats().revisions) / static_cast<double>(boxes.size());
    }
    std::printf("%s boxes of radius %.3g x range around %s: %.1f us/call, %.0f revisions/call, %.0f ns/revision, %d/%zu empty, %lld budget hits\n",
                label, frac, centre ? "the solution" : "the midpoint", s * 1e6, revisions, s * 1e9 / revisions, empty,
                boxes.size(), static_cast<long long>(hc4.stats().budget_hits));
  }
}

void time_newton(const char* label, const compiler::System& original, const std::vector<double>& start) {
  solver::NewtonSolver newton(original);
  const int reps = 5;
  solver::NewtonResult r;
  const auto t = Clock::now();
  for (int k = 0; k < reps; ++k) r = newton.solve(start);
  const double s = since(t) / reps;
  const auto t2 = Clock::now();
  const auto p = newton.polish(r.x);
  const double sp = since(t2);
  std::printf("%s newton: %s in %d iterations (%d evaluations), %.2f ms, max residual %.2e, relative %.2e; polish %.2f ms -> %.2e\n",
              label, r.converged ? "converged" : "NOT converged", r.iterations, r.evaluations, s * 1e3, r.max_residual,
              r.relative_residual, sp * 1e3, p.max_residual);
}

}  // namespace

int main(int argc, char** argv) {
  for (std::size_t set = 0; set < testing::contact_sets().size(); ++set) {
    const auto p = testing::planted(testing::contact_sets()[set], 3);
    char label[64];
    std::snprintf(label, sizeof label, "[planted %zu contacts, nv %d ne %d | canonical nv %d ne %d]", set + 2,
                  p.original.nv(), p.original.ne(), p.canonical.nv(), p.canonical.ne());
    std::printf("%s planted residual %.2e, canonical %.2e\n", label, compiler::max_residual(p.original, p.x),
                compiler::max_residual(p.canonical, p.xc));
    time_propagation(label, p.canonical, &p.xc);
    std::mt19937 rng(11);
    std::normal_distribution<double> N(0.0, 1.0);
    for (double eps : {1e-4, 1e-2}) {
      std::vector<double> start = p.x;
      for (std::size_t i = 0; i < start.size(); ++i)
        if (p.original.variables[i].range.lo < p.original.variables[i].range.hi) start[i] += eps * N(rng) * std::max(1.0, std::abs(start[i]));
      char l2[96];
      std::snprintf(l2, sizeof l2, "%s perturbed %.0e", label, eps);
      time_newton(l2, p.original, start);
    }
    const auto polished = solver::polish(p.original, p.x);
    const auto t = Clock::now();
    const auto cert = solver::certify(p.original, polished.x);
    std::printf("%s certify: %s (%s%s) in %.1f ms, d = %d (predicted %d), %zu unknowns, %zu rows, %zu dropped, contraction %.2e, dropped residual %.2e\n",
                label, cert.proven ? "proven" : "NOT proven", cert.method.c_str(), cert.reason.c_str(), since(t) * 1e3,
                cert.dimension, cert.predicted_dimension, cert.unknowns.size(), cert.rows.size(), cert.dropped.size(),
                cert.contraction, cert.dropped_residual);
  }
  if (argc >= 3) {
    const auto canonical = read_system(argv[1]);
    const auto original = read_system(argv[2]);
    char label[96];
    std::snprintf(label, sizeof label, "[%s canonical nv %d ne %d]", canonical.task.c_str(), canonical.nv(), canonical.ne());
    time_propagation(label, canonical, nullptr);
    time_newton(label, original, solver::Box::initial(original).midpoint());
    solver::NewtonSolver newton(original);
    const auto r = newton.solve(solver::Box::initial(original));
    if (r.converged) {
      const auto pol = newton.polish(r.x);
      const auto t = Clock::now();
      const auto cert = solver::certify(original, pol.x);
      std::printf("%s certify the Newton solution: %s (%s%s) in %.1f ms, d = %d (predicted %d)\n", label,
                  cert.proven ? "proven" : "NOT proven", cert.method.c_str(), cert.reason.c_str(), since(t) * 1e3,
                  cert.dimension, cert.predicted_dimension);
      const auto xc = compiler::extend_point(original, pol.x, canonical);
      time_propagation(label, canonical, &xc);
    }
  }
  return 0;
}
