// The solve stage's algorithm (solver::solve_grasp) on batteries of problems with known answers,
// every answer re-verified by runtime::check_grasp, which shares no code with the solver:
//  - planted problems: random SA-hand configurations within the limits, flat object patches
//    placed where 2-4 chosen hand patches touch them; each must be found and verified;
//  - infeasible problems: the same with one target patch moved out of the hand's reach; each
//    must be proven infeasible (every box discarded), never merely "not found";
//  - the nine Table 3.2 task files, through the compiled-task path the CLI uses.
#include "taskgrasp/compiler/transforms.h"
#include "taskgrasp/grammar/loader.h"
#include "taskgrasp/runtime/compiled_task.h"
#include "taskgrasp/runtime/grasp_artefact.h"
#include "taskgrasp/solver/grasp_solver.h"
#include "taskgrasp/solver/posture_search.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <random>

namespace taskgrasp {
namespace {

const grammar::HandSpec& sah() {
  static const grammar::HandSpec hand = testing::load_hand("specs/hands/sah.yaml");
  return hand;
}

struct Problem {
  grammar::TaskSpec task;
  compiler::System original, canonical;
};

Problem make_problem(grammar::TaskSpec task) {
  Problem p;
  p.task = std::move(task);
  p.original = compiler::build_system(p.task, {}).system;
  p.canonical = compiler::to_canonical(p.original);
  return p;
}

/// The patch sets of the battery: 2, 3 and 4 contacts, fingertips and palm.
const std::vector<std::vector<std::string>>& patch_sets() {
  static const std::vector<std::vector<std::string>> sets = {
      {"index.tip", "thumb.tip"},
      {"middle.tip", "thumb.tip"},
      {"index.tip", "middle.tip", "thumb.tip"},
      {"ring.tip", "middle.tip", "thumb.tip"},
      {"index.tip", "middle.tip", "ring.tip", "thumb.tip"},
      {"index.tip", "thumb.tip", "palm.center"},
      {"middle.tip", "thumb.tip", "palm.web"},
  };
  return sets;
}

// Under the sanitizers (./tg sanitize, about 20x slower) the batteries run a tenth of their
// instances: enough to exercise every path, and CI stays well under its time budget.
#ifdef TASKGRASP_SANITIZED
constexpr unsigned kPlantedInstances = 10, kInfeasibleInstances = 3;
#else
constexpr unsigned kPlantedInstances = 100, kInfeasibleInstances = 20;
#endif

solver::GraspSolveOptions fast_options(std::uint64_t seed) {
  solver::GraspSolveOptions o;
  o.seed = seed;
  o.search.threads = 1;
  o.search.max_seconds = 20.0;
  return o;
}

TEST(SolveBlock, TheLanguagesDefaultsAreTheSolversAndABlockSetsThem) {
  const grammar::SolveBlockSpec block;
  const solver::GraspSolveOptions solver;
  EXPECT_EQ(block.sigma, solver.search.sigma);
  EXPECT_EQ(block.depth_first, solver.search.depth_first);
  EXPECT_EQ(block.max_time_s, solver.search.max_seconds);
  EXPECT_EQ(block.max_boxes, solver.search.max_boxes);
  EXPECT_EQ(block.root_attempts, solver.root_attempts);
  EXPECT_EQ(block.lp, solver.use_lp);
  const std::string task = "kind: task\nname: t\nhand: " + testing::source_path("specs/hands/sah.yaml") +
                           "\nobject: " + testing::source_path("specs/objects/scalpel.yaml") +
                           "\ncontacts:\n  - {hand: index.tip, object: handle.left}\nstages:\n  solve: {sigma: 0.5, order: breadth_first, "
                           "max_time: 3, max_boxes: 70, threads: 1, root_attempts: 4, lp: off, eliminate_positions: yes, "
                           "interference: refuse, reach: report}\n";
  const auto loaded = grammar::load_spec_text(task, testing::source_path("tests/t.yaml"));
  const grammar::SolveBlockSpec& b = *std::get<grammar::TaskSpec>(loaded.spec).stage("solve")->solve;
  EXPECT_EQ(b.sigma, 0.5);
  EXPECT_FALSE(b.depth_first);
  EXPECT_EQ(b.max_time_s, 3.0);
  EXPECT_EQ(b.max_boxes, 70);
  EXPECT_EQ(b.threads, 1);
  EXPECT_EQ(b.root_attempts, 4);
  EXPECT_FALSE(b.lp);
  EXPECT_TRUE(b.eliminate_positions);
  EXPECT_TRUE(b.refuse_interference);
  EXPECT_FALSE(block.refuse_interference) << "report by default";
  EXPECT_FALSE(b.refuse_unreachable);
  EXPECT_TRUE(block.refuse_unreachable) << "refuse by default (where it applies)";
  EXPECT_FALSE(solver.accept) << "no acceptance test by default";
}

TEST(SolvePlanted, HundredPlantedProblemsAreSolvedAndVerified) {
  int solved = 0, total = 0;
  for (unsigned k = 0; k < kPlantedInstances; ++k) {
    const auto& patches = patch_sets()[k % patch_sets().size()];
    compiler::Configuration planted;
    const Problem p = make_problem(testing::planted_task(sah(), patches, compiler::random_angles(sah(), 7000 + k), planted));
    const auto r = solver::solve_grasp(p.task, p.original, p.canonical, fast_options(k));
    ++total;
    ASSERT_EQ(r.status, solver::SearchStatus::kFound) << "instance " << k << " (" << patches.size() << " contacts): " << r.reason;
    ASSERT_TRUE(r.config.has_value());
    const runtime::GraspCheck chk = runtime::check_grasp(p.task, *r.config);
    EXPECT_TRUE(chk.ok(1e-8)) << "instance " << k << ": relative residual " << chk.max_relative_residual << ", gap "
                              << chk.max_gap_mm << " mm, misalignment " << chk.max_misalignment << ", limits "
                              << chk.max_limit_violation;
    if (chk.ok(1e-8)) ++solved;
  }
  EXPECT_EQ(solved, total);
}

/// A bar `width_mm` wide whose two end faces (20 mm squares, normals out of the bar) are to be
/// pinched between a fingertip and the thumb: wider than the SA hand spans (about 330 mm), so
/// no grasp exists. Like examples/infeasible/far_pinch.yaml, with varying widths and fingers.
grammar::TaskSpec wide_pinch(const std::string& finger, double width_mm) {
  grammar::TaskSpec t;
  t.name = "wide_pinch";
  t.hand = sah();
  t.object.name = "bar";
  const double h = width_mm / 2;
  auto face = [&](const std::string& name, double x, double sign) {
    grammar::PatchSpec p;
    p.name = name;
    // Normal p_u x p_v = sign * x: u along z, v along sign * y.
    p.patch = grammar::BezierPatch(1, 1, {{x, -10 * sign, -10}, {x, 10 * sign, -10}, {x, -10 * sign, 10}, {x, 10 * sign, 10}});
    t.object.patches.push_back(p);
  };
  face("left", -h, -1.0);
  face("right", h, 1.0);
  grammar::ContactSpec a, b;
  a.hand_patch = finger + ".tip";
  a.object_patch = "left";
  b.hand_patch = "thumb.tip";
  b.object_patch = "right";
  t.contacts = {a, b};
  return t;
}

TEST(SolveInfeasible, TwentyOutOfReachProblemsAreProvenInfeasible) {
  const char* fingers[] = {"index", "middle", "ring"};
  for (unsigned k = 0; k < kInfeasibleInstances; ++k) {
    const Problem p = make_problem(wide_pinch(fingers[k % 3], 500.0 + 40.0 * k));
    const auto r = solver::solve_grasp(p.task, p.original, p.canonical, fast_options(k));
    EXPECT_EQ(r.status, solver::SearchStatus::kExhausted) << "instance " << k << " (" << fingers[k % 3] << ", "
                                                         << 500 + 40 * k << " mm): " << r.reason;
    EXPECT_FALSE(r.point.has_value());
    std::printf("  wide pinch %u: %.2f s, %ld boxes, %ld LPs\n", k, r.stats.seconds, r.stats.boxes, r.lps);
  }
}

TEST(SolveInfeasible, ALimitIsNeverReportedAsInfeasible) {
  // A feasible problem with a budget too small to sample: the search must say "limit".
  compiler::Configuration planted;
  const Problem p = make_problem(
      testing::planted_task(sah(), {"index.tip", "middle.tip", "ring.tip", "thumb.tip"}, compiler::random_angles(sah(), 3), planted));
  solver::GraspSolveOptions o = fast_options(1);
  o.root_attempts = 0;
  o.box_attempts = 0;
  o.use_lp = false;
  o.search.max_boxes = 5;
  const auto r = solver::solve_grasp(p.task, p.original, p.canonical, o);
  EXPECT_EQ(r.status, solver::SearchStatus::kLimit) << r.reason;
  EXPECT_EQ(r.stats.boxes, 5) << "max_boxes counts every box, the root's propagation included";
}

// --max-time on a fake clock that reads 0, 1, 2, ... s: the deadline passes at a known reading,
// and solves whose deadlines pass one reading apart must differ by at most one LP. The deadline
// is consulted before every LP (and every contractor call and local search): checked only
// between boxes, as it was, one more reading could let a whole box of up to lp_budget LPs run
// (a probe's box in metres cost 1.2 s a box, and --max-time 2 took 3.4 s).
TEST(SolveDeadline, OneMoreClockReadingLetsAtMostOneMoreLpRun) {
  const Problem p = make_problem(wide_pinch("index", 500.0));
  auto solve_until = [&](long k) {
    auto readings = std::make_shared<std::atomic<long>>(0);
    solver::GraspSolveOptions o = fast_options(1);
    o.root_attempts = 0;  // straight to the tree search, with LPs on every box
    o.search.max_seconds = static_cast<double>(k) + 0.5;
    o.search.clock = [readings] { return static_cast<double>((*readings)++); };
    return solver::solve_grasp(p.task, p.original, p.canonical, o);
  };
  long most = 0;
  for (long k : {20L, 45L, 70L, 95L, 120L}) {
    const auto a = solve_until(k), b = solve_until(k + 1);
    for (const auto* r : {&a, &b}) {
      EXPECT_EQ(r->status, solver::SearchStatus::kLimit) << k << ": " << r->reason;
      EXPECT_EQ(r->reason, "time limit") << k;
      EXPECT_LE(r->lps, k) << k;
    }
    EXPECT_LE(b.lps - a.lps, 1) << "deadline at reading " << k << ": " << a.lps << " then " << b.lps << " LPs";
    EXPECT_LE(b.posture_runs - a.posture_runs, 1) << k;
    most = std::max(most, b.lps);
    std::printf("  deadline at reading %ld: %ld LPs, %ld boxes; one reading later %ld LPs\n", k, a.lps, a.stats.boxes, b.lps);
  }
  EXPECT_GT(most, 10) << "the deadlines must fall among the LPs";
}

TEST(SolveDeadline, TheLocalSearchStopsAtTheDeadline) {
  const Problem p = make_problem(wide_pinch("index", 500.0));  // infeasible: no run converges
  const solver::PostureSearch ps(p.task);
  const auto unlimited = ps.solve({}, 7);
  ASSERT_FALSE(unlimited.converged);
  ASSERT_GT(unlimited.iterations, 5);
  EXPECT_FALSE(unlimited.interrupted);
  std::atomic<long> readings{0};
  const solver::Deadline deadline(3.5, [&] { return static_cast<double>(readings++); });  // passes at the 4th reading after
  const auto cut = ps.solve({}, 7, deadline);
  EXPECT_TRUE(cut.interrupted);
  EXPECT_FALSE(cut.converged);
  EXPECT_EQ(cut.iterations, 3) << "one reading per iteration";
}

TEST(SolveDeterminism, SameSeedSameAnswerForOneAndTwoThreads) {
  compiler::Configuration planted;
  const Problem p = make_problem(
      testing::planted_task(sah(), {"index.tip", "middle.tip", "thumb.tip"}, compiler::random_angles(sah(), 11), planted));
  auto o = fast_options(42);
  const auto a = solver::solve_grasp(p.task, p.original, p.canonical, o);
  const auto b = solver::solve_grasp(p.task, p.original, p.canonical, o);
  o.search.threads = 2;
  const auto c = solver::solve_grasp(p.task, p.original, p.canonical, o);
  ASSERT_TRUE(a.point && b.point && c.point);
  EXPECT_EQ(*a.point, *b.point);
  EXPECT_EQ(*a.point, *c.point);  // root sampling: the smallest successful attempt wins
  EXPECT_EQ(a.root_attempt, c.root_attempt);
}

TEST(SolveDeterminism, TreeSearchOnTwoThreadsIsRepeatable) {
  // No root sampling: the point must come from the local search on the boxes of the tree,
  // processed in batches of two by two workers.
  compiler::Configuration planted;
  const Problem p = make_problem(
      testing::planted_task(sah(), {"index.tip", "thumb.tip"}, compiler::random_angles(sah(), 21), planted));
  auto o = fast_options(5);
  o.root_attempts = 0;
  o.box_attempts = 1;
  o.lp_budget = 8;
  o.search.threads = 2;
  const auto a = solver::solve_grasp(p.task, p.original, p.canonical, o);
  const auto b = solver::solve_grasp(p.task, p.original, p.canonical, o);
  ASSERT_EQ(a.status, solver::SearchStatus::kFound) << a.reason;
  ASSERT_TRUE(a.point && b.point);
  EXPECT_EQ(*a.point, *b.point);
  EXPECT_EQ(a.stats.boxes, b.stats.boxes);
  EXPECT_EQ(a.lps, b.lps);
  EXPECT_TRUE(runtime::check_grasp(p.task, *a.config).ok(1e-8));
}

TEST(PostureSearch, UnknownsAreTheAnglesMovingContactedLinks) {
  compiler::Configuration planted;
  const auto task = testing::planted_task(sah(), {"index.tip", "thumb.tip"}, compiler::random_angles(sah(), 5), planted);
  const solver::PostureSearch ps(task);
  // index: abduction, flexion, pip (dip follows); thumb: base, abduction, flexion, pip.
  EXPECT_EQ(ps.free_angles().size(), 7u);
  for (const auto& a : ps.free_angles()) {
    EXPECT_EQ(a.find("dip"), std::string::npos) << a << " is a coupling follower";
    EXPECT_EQ(a.find("ring"), std::string::npos) << a << " moves no contacted link";
  }
}

TEST(PostureSearch, ConvergesFromThePlantedConfigurationAndStaysInBounds) {
  compiler::Configuration planted;
  const auto task = testing::planted_task(sah(), {"index.tip", "thumb.tip"}, compiler::random_angles(sah(), 9), planted);
  const solver::PostureSearch ps(task);
  const auto r = ps.solve_from(planted, {});
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.max_gap_mm, 1e-8);
  // Random starts honour contact-parameter bounds.
  solver::PostureBounds b;
  for (const auto& c : task.contacts) b.params[c.name()] = {{{0.2, 0.3}, {0.0, 1.0}, {0.5, 0.5}, {0.0, 1.0}}};
  for (std::uint64_t s = 0; s < 10; ++s) {
    const auto q = ps.solve(b, s);
    for (const auto& c : task.contacts) {
      const auto& prm = q.config.contact_params.at(c.name());
      EXPECT_GE(prm[0], 0.2);
      EXPECT_LE(prm[0], 0.3);
      EXPECT_EQ(prm[2], 0.5);
    }
  }
}

// The acceptance test (GraspSolveOptions::accept, what `interference: refuse` plugs in): a
// refused point is counted with its reason and the search goes on; refusing every point never
// turns a feasible problem into "infeasible", and refusing changes nothing on an infeasible one.
TEST(SolveAcceptance, ARefusedPointIsCountedAndTheSearchGoesOn) {
  compiler::Configuration planted;
  const Problem p = make_problem(testing::planted_task(sah(), {"index.tip", "thumb.tip"}, compiler::random_angles(sah(), 4), planted));
  solver::GraspSolveOptions o = fast_options(3);
  const auto free = solver::solve_grasp(p.task, p.original, p.canonical, o);
  ASSERT_EQ(free.status, solver::SearchStatus::kFound) << free.reason;
  EXPECT_EQ(free.refused, 0);
  int calls = 0;
  o.accept = [&](const compiler::Configuration& c) -> std::optional<std::string> {
    EXPECT_TRUE(runtime::check_grasp(p.task, c).ok(1e-8)) << "only verified points are offered";
    ++calls;
    return calls <= 3 ? std::optional<std::string>("refusal " + std::to_string(calls)) : std::nullopt;
  };
  const auto r = solver::solve_grasp(p.task, p.original, p.canonical, o);
  ASSERT_EQ(r.status, solver::SearchStatus::kFound) << r.reason;
  EXPECT_EQ(r.refused, 3);
  EXPECT_EQ(r.first_refusal, "refusal 1");
  EXPECT_EQ(calls, 4);
  EXPECT_GT(r.root_attempt, free.root_attempt) << "a later attempt than the unrefused search's";
  EXPECT_NE(*r.point, *free.point);
  EXPECT_TRUE(runtime::check_grasp(p.task, *r.config).ok(1e-8));
}

TEST(SolveAcceptance, RefusingEveryPointEndsAtALimitNeverInfeasible) {
  compiler::Configuration planted;
  const Problem p = make_problem(testing::planted_task(sah(), {"index.tip", "thumb.tip"}, compiler::random_angles(sah(), 4), planted));
  solver::GraspSolveOptions o = fast_options(3);
  o.root_attempts = 2;
  o.refused_root_attempts = 6;
  o.box_attempts = 1;
  o.lp_budget = 4;
  o.search.max_boxes = 40;
  o.search.threads = 2;
  o.accept = [](const compiler::Configuration&) -> std::optional<std::string> { return "never"; };
  const auto r = solver::solve_grasp(p.task, p.original, p.canonical, o);
  EXPECT_EQ(r.status, solver::SearchStatus::kLimit) << r.reason;
  EXPECT_FALSE(r.point);
  EXPECT_GE(r.refused, 1);
  EXPECT_EQ(r.first_refusal, "never");
  EXPECT_GE(r.posture_runs, 6) << "a refusal extends the root attempts to refused_root_attempts";

  const Problem out_of_reach = make_problem(wide_pinch("index", 500.0));
  solver::GraspSolveOptions refuse_all = fast_options(3);
  refuse_all.accept = o.accept;
  const auto inf = solver::solve_grasp(out_of_reach.task, out_of_reach.original, out_of_reach.canonical, refuse_all);
  EXPECT_EQ(inf.status, solver::SearchStatus::kExhausted) << inf.reason;
  EXPECT_EQ(inf.refused, 0);
}

TEST(SolveAcceptance, AnExceptionFromTheTestReachesTheCallerNotAWorkerThreadsEnd) {
  // The test runs on the search's worker threads: an exception there used to end the process
  // (std::terminate, a probe's `run` exiting 134). It is rethrown by solve_grasp instead.
  compiler::Configuration planted;
  const Problem p = make_problem(testing::planted_task(sah(), {"index.tip", "thumb.tip"}, compiler::random_angles(sah(), 4), planted));
  solver::GraspSolveOptions o = fast_options(3);
  o.search.threads = 2;
  o.search.max_boxes = 4;
  int calls = 0;
  o.accept = [&](const compiler::Configuration&) -> std::optional<std::string> {
    ++calls;
    throw std::runtime_error("the test's own failure");
  };
  try {
    (void)solver::solve_grasp(p.task, p.original, p.canonical, o);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the test's own failure");
  }
  EXPECT_EQ(calls, 1) << "later points are refused without calling it again";
}

class SolveTable32 : public ::testing::TestWithParam<const char*> {};

TEST_P(SolveTable32, SolvedOrProvenAndReVerified) {
  const std::string rel = std::string("specs/tasks/") + GetParam() + ".yaml";
  const runtime::CompiledTask t =
      runtime::compile_task_file(std::string(TASKGRASP_SOURCE_DIR) + "/" + rel, runtime::default_load_options());
  solver::GraspSolveOptions o;
  o.search.threads = 1;
  o.search.max_seconds = 30.0;
  const auto r = solver::solve_grasp(t.task(), t.original, t.canonical, o);
  ASSERT_EQ(r.status, solver::SearchStatus::kFound) << rel << ": " << r.reason;
  const runtime::GraspCheck chk = runtime::check_grasp(t.task(), *r.config);
  EXPECT_TRUE(chk.ok(1e-8)) << rel << ": relative residual " << chk.max_relative_residual << ", gap " << chk.max_gap_mm;
  EXPECT_TRUE(r.certificate.proven) << rel << ": " << r.certificate.reason;
}

INSTANTIATE_TEST_SUITE_P(Feasible, SolveTable32,
                         ::testing::Values("scalpel/upholding", "scalpel/handling", "scalpel/incision", "teapot/lid_lifting",
                                           "teapot/service", "teapot/transportation", "guitar/tuning",
                                           "guitar/playing", "guitar/holding"),
                         [](const auto& test_info) {
                           std::string n = test_info.param;
                           for (char& ch : n)
                             if (ch == '/') ch = '_';
                           return n;
                         });

// The literal reading of incision (index on the blade's spine, thumb and middle fingertip pads
// on the handle's faces, the handle's top edge on the palm's web) has no grasp for this hand,
// and the solver proves it: a regression test of that proof (the shipped incision task is the
// pencil grasp the SA hand can make).
TEST(SolveTable32Incision, LiteralPalmWebDesignIsProvenInfeasible) {
  const runtime::CompiledTask t = runtime::compile_task_file(
      std::string(TASKGRASP_SOURCE_DIR) + "/examples/infeasible/scalpel_incision_palm_web.yaml", runtime::default_load_options());
  solver::GraspSolveOptions o;
  o.search.threads = 1;
  o.search.max_seconds = 30.0;
  const auto r = solver::solve_grasp(t.task(), t.original, t.canonical, o);
  EXPECT_EQ(r.status, solver::SearchStatus::kExhausted) << r.reason;
}

}  // namespace
}  // namespace taskgrasp
