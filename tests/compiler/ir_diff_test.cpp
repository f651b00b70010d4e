// Reviewability of the IR: a local spec change makes a local IR change, and the semantic diff
// reports exactly what was added, removed or changed.
#include "taskgrasp/compiler/ir_diff.h"
#include "taskgrasp/compiler/ir_text.h"
#include "taskgrasp/compiler/transforms.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace taskgrasp {
namespace {

std::vector<std::string> body_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l))
    if (l.rfind("spec ", 0) != 0 && l.rfind("redundant ", 0) != 0) out.push_back(l);
  return out;
}

// Every line of `small` appears in `big`, in the same order.
bool is_subsequence(const std::vector<std::string>& small, const std::vector<std::string>& big) {
  std::size_t j = 0;
  for (const auto& l : big)
    if (j < small.size() && small[j] == l) ++j;
  return j == small.size();
}

struct Pair {
  grammar::TaskSpec with, without;
};

Pair tasks_differing_by_one_contact(const std::string& extra) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  compiler::Configuration cfg;
  Pair p;
  p.with = testing::planted_task(hand, {"index.tip", "thumb.tip", extra}, compiler::random_angles(hand, 5), cfg);
  p.without = p.with;
  p.without.contacts.pop_back();  // same object, one contact fewer
  return p;
}

class LocalChange : public ::testing::TestWithParam<std::string> {};

TEST_P(LocalChange, AddingAContactOnlyAddsLines) {
  const Pair p = tasks_differing_by_one_contact(GetParam());
  const auto a = compiler::build_system(p.without, {}).system;
  const auto b = compiler::build_system(p.with, {}).system;
  for (const auto& [x, y] : {std::pair{a, b}, std::pair{compiler::to_canonical(a), compiler::to_canonical(b)}}) {
    const auto la = body_lines(compiler::print_system(x));
    const auto lb = body_lines(compiler::print_system(y));
    EXPECT_GT(lb.size(), la.size());
    EXPECT_TRUE(is_subsequence(la, lb));
    const auto d = compiler::diff_systems(x, y);
    EXPECT_EQ(d.removed, 0);
    EXPECT_EQ(d.changed, 1);  // only the header's redundant-equation count
    EXPECT_GT(d.added, 0);
  }
}

// A contact on the palm (no new links) and on a finger not yet in the system (new links).
INSTANTIATE_TEST_SUITE_P(Contacts, LocalChange, ::testing::Values("palm.center", "middle.tip"));

TEST(Diff, EqualSystemsHaveAnEmptyDiff) {
  const Pair p = tasks_differing_by_one_contact("ring.tip");
  const auto a = compiler::build_system(p.with, {}).system;
  EXPECT_TRUE(compiler::diff_systems(a, a).equal());
  auto b = a;
  b.variables[0].range.hi += 1;
  b.equations[3].poly.add_term({}, 1.0);
  const auto d = compiler::diff_systems(a, b);
  EXPECT_EQ(d.changed, 2);
  EXPECT_EQ(d.added + d.removed, 0);
}

TEST(Diff, TheSameSystemInAnotherOrderIsOneChange) {
  // Contacts listed the other way round: the same equations, but the search follows the
  // order, so the diff must not call the two equal.
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  compiler::Configuration cfg;
  grammar::TaskSpec t = testing::planted_task(hand, {"index.tip", "thumb.tip"}, compiler::random_angles(hand, 5), cfg);
  const auto a = compiler::build_system(t, {}).system;
  std::swap(t.contacts[0], t.contacts[1]);
  const auto b = compiler::build_system(t, {}).system;
  const auto d = compiler::diff_systems(a, b);
  ASSERT_EQ(d.lines.size(), 1u);
  EXPECT_EQ(d.lines[0].rfind("~ order: the same variables and equations in another order", 0), 0u) << d.lines[0];
  EXPECT_EQ(d.changed, 1);
}

TEST(Diff, ATolerancePassesRoundingNoiseAndNothingMore) {
  const Pair p = tasks_differing_by_one_contact("ring.tip");
  const auto a = compiler::build_system(p.with, {}).system;
  for (const auto& [shift, within] : {std::pair{1e-15, true}, std::pair{1e-6, false}}) {
    auto b = a;
    b.variables[0].range.hi += shift * std::max(1.0, std::abs(b.variables[0].range.hi));
    b.equations[3].poly.add_term({}, shift);  // a constant term, as URDF's cos(pi/2) leaves one
    EXPECT_EQ(compiler::diff_systems(a, b).changed, 2) << shift;  // exact by default
    EXPECT_EQ(compiler::diff_systems(a, b, {1e-12}).equal(), within) << shift;
  }
}

TEST(Diff, ARangeThatMovesByLittleStillPrintsAChange) {
  const Pair p = tasks_differing_by_one_contact("ring.tip");
  const auto a = compiler::build_system(p.with, {}).system;
  auto b = a;
  b.variables[0].range.hi += 1e-9;
  const auto d = compiler::diff_systems(a, b);
  ASSERT_EQ(d.lines.size(), 1u);
  // "~ var NAME: [lo, hi] -> [lo, hi']": the two ranges print differently.
  const std::string& l = d.lines[0];
  const auto arrow = l.find(" -> ");
  ASSERT_NE(arrow, std::string::npos) << l;
  EXPECT_NE(l.substr(l.rfind('[', arrow), arrow - l.rfind('[', arrow)), l.substr(arrow + 4)) << l;
}

TEST(Diff, LinesSayTheirSectionCountAChangeOnceAndTakeATolerance) {
  const std::string a = "solve:\n  seed: 1\nplan:\n  seed: 1\n  box_mm: [4.1, 2]\n";
  const std::string b = "solve:\n  seed: 1\nplan:\n  seed: 7\n  box_mm: [4.1000000000000005, 2]\n";
  const auto d = compiler::diff_lines("planner.yaml", a, b);
  EXPECT_EQ(d.lines, (std::vector<std::string>{"- planner.yaml (plan):   seed: 1", "- planner.yaml (plan):   box_mm: [4.1, 2]",
                                                "+ planner.yaml (plan):   seed: 7", "+ planner.yaml (plan):   box_mm: [4.1000000000000005, 2]"}));
  EXPECT_EQ(d.changed, 2);
  EXPECT_EQ(d.added + d.removed, 0);
  const auto t = compiler::diff_lines("planner.yaml", a, b, nullptr, 1e-12);
  EXPECT_EQ(t.lines, (std::vector<std::string>{"- planner.yaml (plan):   seed: 1", "+ planner.yaml (plan):   seed: 7"}));
  EXPECT_TRUE(compiler::diff_lines("f", "x: [1, 2]\n", "x: [1.0000001, 2]\n", nullptr, 1e-12).changed == 1);
}

TEST(Diff, WholeNumbersStayExactWithinATolerance) {
  // A seed, a box budget, a thread count: counts and settings, never rounding noise. Two
  // searches with other seeds are two different runs at any tolerance.
  const std::string a = "solve:\n  seed: 4294967294\n  max_boxes: 999999999\n  threads: 1\n  box_mm: [30, 2]\n";
  const std::string b = "solve:\n  seed: 4294967295\n  max_boxes: 1000000000\n  threads: 2\n  box_mm: [30.000000000000004, 2]\n";
  const auto d = compiler::diff_lines("planner.yaml", a, b, nullptr, 1);
  EXPECT_EQ(d.changed, 3);
  EXPECT_EQ(d.lines.size(), 6u);
  EXPECT_EQ(compiler::diff_lines("planner.yaml", a, b, nullptr, 1e-12).changed, 3);  // box_mm: within
}

TEST(Diff, AFileNamedFromTwoPlacesIsTheSameFileWhenItsDigestIs) {
  // Each side names its files relative to its own task: the same mesh, URDF or posture set
  // from two directories differs in path only, and its digest says it is the same content.
  const std::string digest(64, 'a'), other(64, 'b');
  const auto mesh = [](const std::string& path, const std::string& sha) {
    return "object:\n  collision:\n    - {mesh: \"" + path + "\", mesh_sha256: " + sha + ", scale: 1}\n";
  };
  const auto urdf = [](const std::string& path, const std::string& sha) {
    return "arm:\n  urdf: \"" + path + "\"\n  urdf_sha256: " + sha + "\n";
  };
  EXPECT_TRUE(compiler::diff_lines("planner.yaml", mesh("../specs/m.off", digest), mesh("../../m.off", digest)).equal());
  EXPECT_TRUE(compiler::diff_lines("planner.yaml", urdf("../a/tx90.urdf", digest), urdf("b \\\"q\\\".urdf", digest)).equal());
  // Edited in place or another file: a difference, printed with its path.
  const auto edited = compiler::diff_lines("planner.yaml", mesh("../specs/m.off", digest), mesh("../specs/m.off", other));
  EXPECT_EQ(edited.lines, (std::vector<std::string>{"- planner.yaml (object):     - {mesh: \"../specs/m.off\", mesh_sha256: " + digest + ", scale: 1}",
                                                     "+ planner.yaml (object):     - {mesh: \"../specs/m.off\", mesh_sha256: " + other + ", scale: 1}"}));
  EXPECT_EQ(compiler::diff_lines("planner.yaml", urdf("a.urdf", digest), urdf("b.urdf", other)).changed, 2);
  EXPECT_EQ(compiler::diff_lines("planner.yaml", urdf("a.urdf", digest), urdf("a.urdf", other)).lines,
            (std::vector<std::string>{"- planner.yaml (arm):   urdf_sha256: " + digest, "+ planner.yaml (arm):   urdf_sha256: " + other}));
  // A path without a digest beside it is compared as written.
  EXPECT_EQ(compiler::diff_lines("planner.yaml", "postures: \"a.csv\"\n", "postures: \"b.csv\"\n").changed, 1);
}

TEST(Diff, LinesKeepWhatIsCommonAndReportTheRestInOrder) {
  const auto d = compiler::diff_lines("planner.yaml", "a\nb\nc\nspec: 1\nd\n", "a\nc\nx\nspec: 2\nd\ny\n",
                                      [](const std::string& l) { return l.rfind("spec: ", 0) == 0; });
  EXPECT_EQ(d.lines, (std::vector<std::string>{"- planner.yaml: b", "+ planner.yaml: x", "+ planner.yaml: y"}));
  EXPECT_EQ(d.removed, 1);
  EXPECT_EQ(d.added, 2);
  EXPECT_TRUE(compiler::diff_lines("f", "same\n", "same\n").equal());
}

}  // namespace
}  // namespace taskgrasp
