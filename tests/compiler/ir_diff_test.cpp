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
