// Suspicious but legal input: loading goes on, the value is repaired, and a warning says so
// at the right place.
#include "taskgrasp/grammar/loader.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace taskgrasp::grammar;

namespace {

const fs::path kVirtual = fs::path(TASKGRASP_SOURCE_DIR) / "tests" / "grammar" / "warnings.yaml";

LoadedSpec load(const std::string& text) { return load_spec_text(text, kVirtual); }

const std::string kHandHead = R"(kind: hand
name: mini
units: {length: mm, angle: deg}
links: [palm, finger]
joints:
)";

TEST(Warnings, APatchWhoseNormalPointsIntoItsBodyIsReported) {
  // The top face of a 20 mm cube: rows along x, columns along y give p_u x p_v = +z, out of
  // the cube; the rows reversed give -z, into it.
  const auto object = [](const std::string& rows) {
    return load("kind: object\nname: cube\nunits: {length: mm, angle: deg}\npatches:\n"
                "  - {name: top, degree: [1, 1], control_points: " + rows + "}\n"
                "collision:\n  - {box: [20, 20, 20]}\n");
  };
  EXPECT_TRUE(object("[[[-5, -5, 10], [-5, 5, 10]], [[5, -5, 10], [5, 5, 10]]]").warnings.empty());
  const auto flipped = object("[[[5, -5, 10], [5, 5, 10]], [[-5, -5, 10], [-5, 5, 10]]]");
  ASSERT_EQ(flipped.warnings.size(), 1u);
  EXPECT_EQ(flipped.warnings[0].message,
            "the normal of patch 'top' points into the object's collision geometry (normals point out of the body: swap its "
            "rows, or its columns)");
  EXPECT_EQ(flipped.warnings[0].where.line, 5);
}

TEST(Warnings, ItemsMadeFromOneTextWarnOnce) {
  // Three patches a `for:` makes from one text, each flipped: one warning at that text, which
  // says there were more (the text is fixed once), not three at the same line.
  const auto loaded = load("kind: object\nname: bar\nunits: {length: mm, angle: deg}\ncollision:\n  - {box: [30, 20, 20], pose: {position: [15, 0, 0]}}\n"
                           "patches:\n  - for: {i: [0, 2]}\n    item:\n      name: \"top.s${i}\"\n      degree: [1, 1]\n"
                           "      control_points: [[[\"${10*i}\", -10, 10], [\"${10*i + 10}\", -10, 10]], [[\"${10*i}\", 10, 10], [\"${10*i + 10}\", 10, 10]]]\n");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_EQ(loaded.warnings[0].message,
            "the normal of patch 'top.s0' points into the object's collision geometry (normals point out of the body: swap its rows, or its "
            "columns) (and 2 more like it at this place: items made from the same text)");
}

TEST(Warnings, NonUnitAxisIsNormalisedWithAWarning) {
  const auto loaded = load(kHandHead + R"(  - name: knuckle
    type: revolute
    parent: palm
    child: finger
    axis: [0, 2, 0]
    limits: [0, 90]
)");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  const Diagnostic& w = loaded.warnings[0];
  EXPECT_EQ(w.severity, Severity::kWarning);
  EXPECT_EQ(w.where.file, kVirtual.string());
  EXPECT_EQ(w.where.line, 10);
  EXPECT_EQ(w.where.column, 11);
  EXPECT_EQ(w.message, "joint axis is not a unit vector (length 2); normalised");
  EXPECT_EQ(w.str(), display_path(kVirtual.string()) + ":10:11: warning: joint axis is not a unit vector (length 2); normalised");
  const auto& hand = std::get<HandSpec>(loaded.spec);
  ASSERT_EQ(hand.joints.size(), 1u);
  EXPECT_EQ(hand.joints[0].axis_parent, Eigen::Vector3d(0, 1, 0));
  // The child axis defaults to reference^T u, from the normalised u.
  EXPECT_EQ(hand.joints[0].axis_child, Eigen::Vector3d(0, 1, 0));
}

TEST(Warnings, EachNonUnitVectorWarnsOnceInOrder) {
  const auto loaded = load(kHandHead + R"(  - name: knuckle
    type: universal
    parent: palm
    child: finger
    axis: [3, 0, 4]
    child_axis: [0, 0.5, 0]
    angles:
      - {name: a, limits: [-15, 15]}
      - {name: b, limits: [0, 90]}
)");
  ASSERT_EQ(loaded.warnings.size(), 2u);
  EXPECT_EQ(loaded.warnings[0].message, "joint axis is not a unit vector (length 5); normalised");
  EXPECT_EQ(loaded.warnings[0].where.line, 10);
  EXPECT_EQ(loaded.warnings[1].message, "joint child_axis is not a unit vector (length 0.5); normalised");
  EXPECT_EQ(loaded.warnings[1].where.line, 11);
  const auto& j = std::get<HandSpec>(loaded.spec).joints[0];
  EXPECT_NEAR((j.axis_parent - Eigen::Vector3d(0.6, 0, 0.8)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((j.axis_child - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-15);
}

TEST(Warnings, HugeAxesAreNormalisedWithoutOverflow) {
  const auto loaded = load(kHandHead + R"(  - {name: knuckle, type: revolute, parent: palm, child: finger, axis: [0, 1e300, 1e300], limits: [0, 90]}
)");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  const auto& j = std::get<HandSpec>(loaded.spec).joints[0];
  EXPECT_NEAR((j.axis_parent - Eigen::Vector3d(0, std::sqrt(0.5), std::sqrt(0.5))).norm(), 0.0, 1e-15);
}

TEST(Warnings, NonUnitReferenceAxesAreNormalised) {
  const auto loaded = load(kHandHead + R"(  - name: knuckle
    type: revolute
    parent: palm
    child: finger
    axis: [1, 0, 0]
    reference: {x: [0, 0, 2], y: [0, 1, 0]}
    limits: [0, 90]
)");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_EQ(loaded.warnings[0].message, "reference x is not a unit vector (length 2); normalised");
  EXPECT_EQ(loaded.warnings[0].where.line, 11);
  EXPECT_EQ(loaded.warnings[0].where.column, 20);
  const auto& j = std::get<HandSpec>(loaded.spec).joints[0];
  EXPECT_NEAR((j.reference.transpose() * j.reference - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(j.reference.determinant(), 1.0, 1e-15);
}

TEST(Warnings, NearlyOrthonormalRotationIsReorthonormalised) {
  const auto loaded = load(R"(kind: scene
name: table
units: {length: mm, angle: deg}
object_pose:
  position: [0, 0, 700]
  rotation: [[1, 0, 0], [0, 1.0000001, 0], [0, 0, 1]]
)");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_EQ(loaded.warnings[0].message, "object_pose rotation is not exactly orthonormal; re-orthonormalised");
  EXPECT_EQ(loaded.warnings[0].where.line, 6);
  EXPECT_EQ(loaded.warnings[0].where.column, 13);
  const auto& scene = std::get<SceneSpec>(loaded.spec);
  const Eigen::Matrix3d& r = scene.object_pose.rotation;
  EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
  EXPECT_NEAR((r - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-6);
}

TEST(Warnings, CleanSpecsHaveNone) {
  for (const char* rel : {"specs/hands/sah.yaml", "tests/bad_input/support/task.yaml"}) {
    const fs::path p = fs::path(TASKGRASP_SOURCE_DIR) / rel;
    if (!fs::exists(p)) continue;
    const auto loaded = load_spec_file(p);
    EXPECT_TRUE(loaded.warnings.empty()) << rel << ": " << loaded.warnings.front().str();
  }
}

// A task over the bad-input corpus's hand and object; `more` is its arm, scene and stages.
LoadedSpec task(const std::string& more) {
  return load("kind: task\nname: touch\nunits: {length: mm, angle: deg}\nhand: ../bad_input/support/hand.yaml\n"
              "object: ../bad_input/support/object.yaml\ncontacts:\n  - {hand: finger.tip, object: block.top}\n" + more);
}

std::vector<std::string> warning_lines(const LoadedSpec& loaded) {
  std::vector<std::string> out;
  for (const auto& w : loaded.warnings) out.push_back(w.str());
  return out;
}

const std::string kArm = "arm: {name: tx90, urdf: specs/arms/tx90.urdf, base_link: base_link, flange_link: flange}\n";
const std::string kScene = "scene: {name: table, object_pose: {position: [700, 0, 500]}}\n";

TEST(Warnings, StageBlocksThatWillNotRunAreReportedAtTheirKeys) {
  // Accepted silently, they looked like settings in effect: optimize and comply are not stages
  // yet, and `run` plans only a task with an arm and a scene.
  const std::string at = display_path(kVirtual.string()) + ":";  // as a message shows it
  EXPECT_EQ(warning_lines(task("stages:\n  solve: {sigma: 0.5}\n  optimize: {synergies: 2}\n  comply: ~\n  plan: {seed: 3}\n")),
            (std::vector<std::string>{
                at + "10:3: warning: stage 'optimize' is not implemented yet; its block is ignored",
                at + "11:3: warning: stage 'comply' is not implemented yet; its block is ignored",
                at + "12:3: warning: stage 'plan' will not run: the task has no arm and no scene",
            }));
  EXPECT_EQ(warning_lines(task(kArm + "stages:\n  plan: ~\n")),
            (std::vector<std::string>{at + "10:3: warning: stage 'plan' will not run: the task has no scene"}));
  EXPECT_EQ(warning_lines(task(kScene + "stages: {plan: {}}\n")),
            (std::vector<std::string>{at + "9:10: warning: stage 'plan' will not run: the task has no arm"}));
}

TEST(Warnings, ASolveBlockIsIdleWhenThePlanBlockGivesItsGoal) {
  const std::string at = display_path(kVirtual.string()) + ":";  // as a message shows it
  // The goal's arm angles (or a palm pose) need no grasp: `run` skips solve.
  EXPECT_EQ(warning_lines(task(kArm + kScene + "stages:\n  solve: {sigma: 0.5}\n  plan: {goal: {arm: [0, 0, 0, 0, 0, 0]}}\n")),
            (std::vector<std::string>{at + "11:3: warning: stage 'solve' will not run: the plan block gives its goal "
                                           "(only `taskgrasp solve` reads this block)"}));
  // A goal from grasp.json (none given, or only a retreat): solve runs, and nothing warns.
  EXPECT_TRUE(task(kArm + kScene + "stages:\n  solve: {sigma: 0.5}\n  plan: {goal: {retreat: 20}}\n").warnings.empty());
  EXPECT_TRUE(task(kArm + kScene + "stages:\n  solve: ~\n  plan: ~\n").warnings.empty());
  // Without an arm the plan block is the idle one, and solve runs.
  EXPECT_EQ(warning_lines(task(kScene + "stages:\n  solve: ~\n  plan: {goal: {arm: [0, 0, 0, 0, 0, 0]}}\n")),
            (std::vector<std::string>{at + "11:3: warning: stage 'plan' will not run: the task has no arm"}));
}

TEST(Warnings, ACheckThatNeedsCollisionGeometryTheTaskLacksIsReported) {
  // The corpus's hand (with collision geometry) and an inline object without: the approach
  // would pass through the object, and interference: refuse could not see it.
  const std::string at = display_path(kVirtual.string()) + ":";  // as a message shows it
  const auto bare = [](const std::string& more) {
    return load("kind: task\nname: touch\nunits: {length: mm, angle: deg}\nhand: ../bad_input/support/hand.yaml\n"
                "object: {name: bare, patches: [{name: top, degree: [1, 1], control_points: [[[0, 0, 10], [0, 10, 10]], "
                "[[10, 0, 10], [10, 10, 10]]]}]}\ncontacts:\n  - {hand: finger.tip, object: top}\n" + more);
  };
  EXPECT_EQ(warning_lines(bare(kArm + kScene + "stages:\n  solve: {interference: refuse}\n  plan: ~\n")),
            (std::vector<std::string>{
                at + "11:25: warning: interference: refuse checks the hand against itself only: object 'bare' has no collision "
                     "geometry (no `collision:`)",
                at + "12:3: warning: object 'bare' has no collision geometry (no `collision:`): the approach does not avoid it",
            }));
  // Reporting (the default) asks nothing of the object, and without arm and scene no plan runs.
  EXPECT_TRUE(bare("stages:\n  solve: {interference: report}\n").warnings.empty());
  EXPECT_TRUE(bare("stages:\n  solve: ~\n").warnings.empty());
  // A hand without any: refuse checks nothing at all.
  const auto bare_hand = load("kind: task\nname: touch\nunits: {length: mm, angle: deg}\nhand:\n  use: ../bad_input/support/hand.yaml\n"
                              "  override: {collision: []}\nobject: ../bad_input/support/object.yaml\ncontacts:\n"
                              "  - {hand: finger.tip, object: block.top}\nstages: {solve: {interference: refuse}}\n");
  EXPECT_EQ(warning_lines(bare_hand),
            (std::vector<std::string>{at + "10:32: warning: interference: refuse checks nothing: hand 'mini' has no collision "
                                           "geometry (no `collision:`)"}));
  // A hand whose palm has geometry but whose contact-bearing finger has none.
  const auto bare_finger = load("kind: task\nname: touch\nunits: {length: mm, angle: deg}\nhand:\n  use: ../bad_input/support/hand.yaml\n"
                                "  override: {collision: [{link: palm, box: [20, 40, 50], pose: {position: [20, 0, 25]}}]}\n"
                                "object: ../bad_input/support/object.yaml\ncontacts:\n  - {hand: finger.tip, object: block.top}\n"
                                "stages: {solve: {interference: refuse}}\n");
  EXPECT_EQ(warning_lines(bare_finger),
            (std::vector<std::string>{at + "10:32: warning: interference: refuse cannot see link 'finger' pass into the object: it bears "
                                           "contact 'finger.tip~block.top' and has no collision geometry"}));
}

TEST(Warnings, AReachRuleWithoutAnArmToReachWithChecksNothing) {
  // reach: applies to a task that plans from its grasp; without an arm and a scene it checks
  // nothing, and says so at its value. With them (and a plan stage without a goal) it is quiet.
  const std::string at = display_path(kVirtual.string()) + ":";  // as a message shows it
  const std::string head = "kind: task\nname: touch\nunits: {length: mm, angle: deg}\nhand: ../bad_input/support/hand.yaml\n"
                           "object: ../bad_input/support/object.yaml\ncontacts:\n  - {hand: finger.tip, object: block.top}\n";
  EXPECT_EQ(warning_lines(load(head + "stages: {solve: {reach: report}}\n")),
            (std::vector<std::string>{at + "8:25: warning: reach: checks nothing: only a task that plans an approach from its grasp "
                                           "(an arm, a scene and a plan stage without a goal) has an arm to reach it with"}));
  EXPECT_TRUE(load(head + "stages: {solve: ~}\n").warnings.empty()) << "the default says nothing";
  EXPECT_TRUE(load(head + kArm + kScene + "stages:\n  solve: {reach: report}\n  plan: ~\n").warnings.empty());
  // A plan block that gives its goal plans from no grasp either (only `taskgrasp solve` reads
  // the solve block then, and finds no arm's goal to check).
  const auto given = warning_lines(load(head + kArm + kScene + "stages:\n  solve: {reach: report}\n  plan: {goal: {arm: [0, 0, 0, 0, 0, 0]}}\n"));
  ASSERT_EQ(given.size(), 2u);
  EXPECT_NE(given[1].find("warning: reach: checks nothing"), std::string::npos) << given[1];
}

TEST(Warnings, AnObjectAHundredTimesSmallerOrLargerThanTheHandIsAUnitsSlip) {
  // The corpus's hand reaches 54.1 mm (its fingertip patch's far corner); a flat 10 mm block
  // (diagonal 14.1 mm) written in metres under `units: {length: mm}` is 0.01 mm, and in
  // millimetres under `units: {length: m}` 10 m. Both are legal, and no contact could be reached.
  const std::string at = display_path(kVirtual.string()) + ":";  // as a message shows it
  const auto block = [](const std::string& units, const std::string& edge) {
    return load("kind: task\nname: touch\nunits: {length: mm, angle: deg}\nhand: ../bad_input/support/hand.yaml\n"
                "object: {name: block, units: {length: " + units + "}, patches: [{name: top, degree: [1, 1], control_points: "
                "[[[0, 0, " + edge + "], [0, " + edge + ", " + edge + "]], [[" + edge + ", 0, " + edge + "], [" + edge + ", " + edge + ", " +
                edge + "]]]}]}\ncontacts:\n  - {hand: finger.tip, object: top}\n");
  };
  EXPECT_TRUE(block("mm", "10").warnings.empty());
  EXPECT_TRUE(block("m", "0.01").warnings.empty());
  EXPECT_EQ(warning_lines(block("mm", "0.01")),
            (std::vector<std::string>{at + "5:9: warning: object 'block' spans 0.0141 mm and hand 'mini' reaches 54.1 mm: smaller by "
                                           "more than 100 times; are its lengths in the units its document declares (units: {length: "
                                           "mm | cm | m})?"}));
  EXPECT_EQ(warning_lines(block("m", "10")),
            (std::vector<std::string>{at + "5:9: warning: object 'block' spans 14142 mm and hand 'mini' reaches 54.1 mm: larger by "
                                           "more than 100 times; are its lengths in the units its document declares (units: {length: "
                                           "mm | cm | m})?"}));
}

TEST(Warnings, AWarningAboutWhatAnOverrideWroteIsAtTheOverride) {
  // The corpus's block with its top's rows reversed by a derived document: the merged patch is
  // where it was last written, so the warning names this file, not the block's, whose patch is
  // right.
  const auto loaded = load("kind: object\nuse: ../bad_input/support/object.yaml\nname: reversed\npatches:\n"
                           "  - name: block.top\n    control_points: [[[10, 0, 10], [10, 10, 10]], [[0, 0, 10], [0, 10, 10]]]\n");
  EXPECT_EQ(warning_lines(loaded),
            (std::vector<std::string>{display_path(kVirtual.string()) + ":5:5: warning: the normal of patch 'block.top' points into the object's "
                                                          "collision geometry (normals point out of the body: swap its rows, or its columns)"}));
}

TEST(Warnings, AnInterestPointWithoutTheSphereStrategyIsIgnoredAndSaysSo) {
  const std::string at = display_path(kVirtual.string()) + ":";  // as a message shows it
  EXPECT_EQ(warning_lines(task(kArm + kScene + "stages:\n  plan: {goal: {interest_point: [700, 0, 600]}}\n")),
            (std::vector<std::string>{at + "11:33: warning: plan.goal.interest_point is read by the sphere strategy only (strategy: "
                                           "sphere); the linear strategy ignores it"}));
  EXPECT_TRUE(task(kArm + kScene + "stages:\n  plan: {strategy: sphere, goal: {interest_point: [700, 0, 600]}}\n").warnings.empty());
}

TEST(Warnings, WarningsInReferencedFilesNameThatFile) {
  // The inline hand's axis warns at its own position inside the task file.
  const auto loaded = load(R"(kind: task
name: touch
units: {length: mm, angle: deg}
hand:
  name: inline
  links: [palm, finger]
  joints:
    - {name: knuckle, type: revolute, parent: palm, child: finger, axis: [0, 0, 10], limits: [0, 90]}
  patches:
    - {name: finger.tip, link: finger, degree: [1, 1], control_points: [[[0, -5, 0], [0, 5, 0]], [[20, -5, 0], [20, 5, 0]]]}
object: ../bad_input/support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
)");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_EQ(loaded.warnings[0].where.file, kVirtual.string());
  EXPECT_EQ(loaded.warnings[0].where.line, 8);
  EXPECT_EQ(loaded.warnings[0].where.column, 74);
}

}  // namespace
