// The search composed of propagation and Newton: finds a verified point when one exists,
// proves emptiness when none does, and reports limits as limits.
#include "taskgrasp/compiler/transforms.h"
#include "taskgrasp/solver/branch_and_prune.h"
#include "taskgrasp/solver/newton.h"
#include "taskgrasp/solver/propagation.h"

#include <gtest/gtest.h>

#include <atomic>

namespace taskgrasp {
namespace {

using compiler::Polynomial;

// x^2 + y^2 = 1 and x - y = c over [-2, 2]^2.
compiler::System circle_and_line(double c) {
  compiler::System s;
  const int x = s.add_variable("x", {-2, 2}), y = s.add_variable("y", {-2, 2});
  compiler::Equation e1;
  e1.tag = "circle";
  e1.origin = "test";
  e1.poly = Polynomial::variable(x) * Polynomial::variable(x) + Polynomial::variable(y) * Polynomial::variable(y) - Polynomial::constant(1);
  compiler::Equation e2;
  e2.tag = "line";
  e2.origin = "test";
  e2.poly = Polynomial::variable(x) - Polynomial::variable(y) - Polynomial::constant(c);
  s.equations = {e1, e2};
  return s;
}

solver::SearchResult run(const compiler::System& original, bool with_local, solver::SearchOptions o = {}) {
  const auto canonical = compiler::to_canonical(original);
  solver::PropagationContractor hc4(canonical);
  const solver::NewtonSolver newton(original);
  solver::LocalSolver local;
  if (with_local)
    local = [&](const solver::Box& b) -> std::optional<std::vector<double>> {
      auto r = newton.solve(b);
      if (r.relative_residual < 1e-10) return r.x;
      return std::nullopt;
    };
  return solver::branch_and_prune(solver::Box::initial(canonical), {&hc4}, local, {0, 1}, o);
}

TEST(BranchAndPrune, FindsAVerifiedPoint) {
  const auto s = circle_and_line(0.5);
  const auto r = run(s, true);
  ASSERT_EQ(r.status, solver::SearchStatus::kFound);
  EXPECT_LT(compiler::max_residual(s, *r.point), 1e-10);
}

TEST(BranchAndPrune, ProvesEmptiness) {
  const auto r = run(circle_and_line(3.0), true);  // the line misses the circle
  EXPECT_EQ(r.status, solver::SearchStatus::kExhausted);
  EXPECT_FALSE(r.point);
  EXPECT_GT(r.stats.discarded, 0);
}

TEST(BranchAndPrune, UnverifiedSmallBoxesAreNotAProof) {
  solver::SearchOptions o;
  o.sigma = 0.01;
  const auto r = run(circle_and_line(0.5), false, o);  // no local solver: nothing can be verified
  EXPECT_EQ(r.status, solver::SearchStatus::kLimit);
  EXPECT_FALSE(r.solution_boxes.empty());
}

TEST(BranchAndPrune, BreadthFirstCollectsBothSolutions) {
  solver::SearchOptions o;
  o.depth_first = false;
  o.sigma = 1e-3;
  const auto r = run(circle_and_line(0.5), false, o);
  bool near_a = false, near_b = false;  // x - y = 0.5 meets the circle at two points
  for (const auto& b : r.solution_boxes) {
    const double xm = 0.5 * (b.x[0].lo + b.x[0].hi);
    near_a |= xm > 0;
    near_b |= xm < 0;
  }
  EXPECT_TRUE(near_a && near_b);
}

TEST(BranchAndPrune, BoxLimitIsALimit) {
  solver::SearchOptions o;
  o.max_boxes = 2;
  o.sigma = 1e-9;
  const auto r = run(circle_and_line(0.5), false, o);
  EXPECT_EQ(r.status, solver::SearchStatus::kLimit);
  EXPECT_EQ(r.reason, "box limit");
}

// ---- the time limit, on a fake clock -------------------------------------------------------

// Fake seconds that pass only when the test's contractor spends them.
struct FakeClock {
  std::atomic<long> seconds{0};
  solver::Clock clock() {
    return [this] { return static_cast<double>(seconds.load()); };
  }
};

// Costs one fake second per call and shrinks every variable by a fifth about its midpoint (a
// stand-in for a contractor creeping on a huge box: not a sound one, which this test does not
// need), so the fixpoint of a box would run its 50 rounds.
class CreepingContractor : public solver::Contractor {
 public:
  explicit CreepingContractor(FakeClock& clock) : clock_(clock) {}
  std::string name() const override { return "creep"; }
  solver::Contraction contract(solver::Box& box) override {
    ++calls;
    ++clock_.seconds;
    for (auto& x : box.x) {
      const double m = 0.5 * (x.lo + x.hi), r = 0.4 * (x.hi - x.lo);
      x = {m - r, m + r};
    }
    return solver::Contraction::kContracted;
  }
  int calls = 0;

 private:
  FakeClock& clock_;
};

TEST(BranchAndPrune, TheDeadlineIsConsultedInsideTheFixpointOfABox) {
  const auto canonical = compiler::to_canonical(circle_and_line(0.5));
  FakeClock fake;
  CreepingContractor creep(fake);
  solver::SearchOptions o;
  o.max_seconds = 3.5;
  o.clock = fake.clock();
  const auto r = solver::branch_and_prune(solver::Box::initial(canonical), {&creep}, {}, {0, 1}, o);
  // Calls at 0, 1, 2 and 3 s; at 4 s the deadline has passed and the box goes back unprocessed.
  // Consulted only between boxes, the first box would have run all 50 rounds (50 s).
  EXPECT_EQ(creep.calls, 4);
  EXPECT_EQ(r.stats.seconds, 4.0);
  EXPECT_EQ(r.status, solver::SearchStatus::kLimit);
  EXPECT_EQ(r.reason, "time limit");
  EXPECT_EQ(r.stats.boxes, 0) << "an interrupted box is not a processed one";
  EXPECT_EQ(r.stats.discarded, 0);
  EXPECT_EQ(r.stats.contractions.at("creep"), 4);
}

TEST(BranchAndPrune, ADeadlineThatNeverPassesChangesNothing) {
  solver::SearchOptions o;
  const auto a = run(circle_and_line(0.5), true, o);
  FakeClock frozen;  // never moves: the deadline never passes
  o.clock = frozen.clock();
  const auto b = run(circle_and_line(0.5), true, o);
  ASSERT_EQ(a.status, solver::SearchStatus::kFound);
  ASSERT_EQ(b.status, solver::SearchStatus::kFound);
  EXPECT_EQ(*a.point, *b.point);
  EXPECT_EQ(a.stats.boxes, b.stats.boxes);
  EXPECT_EQ(b.stats.seconds, 0.0);
}

}  // namespace
}  // namespace taskgrasp
