// The spec language's features (docs/spec-language.md), one at a time: units, inheritance,
// overrides, templates, repetition, include chains and the content hash.
#include "taskgrasp/grammar/loader.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace taskgrasp::grammar;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// A fresh directory per test, removed afterwards.
class Loader : public testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("taskgrasp_loader_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    dir_ = fs::canonical(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& rel, const std::string& text) {
    const fs::path p = dir_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  template <typename T>
  T load_as(const std::string& rel) {
    return std::get<T>(load_spec_file(dir_ / rel).spec);
  }
  template <typename T>
  T text_as(const std::string& text) {
    return std::get<T>(load_spec_text(text, dir_ / "inline.yaml").spec);
  }
  /// The error that loading `rel` throws (a test failure, and none, when it loads).
  std::optional<SpecError> error_of(const std::string& rel, const LoadOptions& options = {}) {
    try {
      load_spec_file(dir_ / rel, options);
    } catch (const SpecError& e) {
      return e;
    }
    ADD_FAILURE() << rel << " loaded without error";
    return std::nullopt;
  }

  fs::path dir_;
};

const JointSpec& joint(const HandSpec& h, const std::string& name) {
  for (const auto& j : h.joints)
    if (j.name == name) return j;
  throw std::runtime_error("no joint " + name);
}
const PatchSpec& patch(const std::vector<PatchSpec>& ps, const std::string& name) {
  for (const auto& p : ps)
    if (p.name == name) return p;
  throw std::runtime_error("no patch " + name);
}
std::vector<std::string> link_names(const HandSpec& h) {
  std::vector<std::string> out;
  for (const auto& l : h.links) out.push_back(l.name);
  return out;
}

// A two-link hand; `units` and the joint's point/limits are filled in by each test.
std::string hand_text(const std::string& units, const std::string& point, const std::string& limits,
                      const std::string& type = "revolute") {
  return "kind: hand\nname: mini\n" + units + "links: [palm, finger]\njoints:\n  - {name: knuckle, type: " + type +
         ", parent: palm, child: finger, point: " + point + ", axis: [0, 1, 0], limits: " + limits + "}\n";
}

// ---- units ------------------------------------------------------------------------------------

TEST_F(Loader, BareLengthsAreInTheDocumentsLengthUnit) {
  for (const auto& [unit, factor] : std::vector<std::pair<std::string, double>>{{"mm", 1.0}, {"cm", 10.0}, {"m", 1000.0}}) {
    const auto h = text_as<HandSpec>(hand_text("units: {length: " + unit + ", angle: deg}\n", "[1.5, 0, -2]", "[0, 90]"));
    EXPECT_EQ(joint(h, "knuckle").point_mm, Eigen::Vector3d(1.5 * factor, 0, -2 * factor)) << unit;
  }
}

TEST_F(Loader, BareAnglesAreInTheDocumentsAngleUnit) {
  const auto deg = text_as<HandSpec>(hand_text("units: {length: mm, angle: deg}\n", "[0, 0, 0]", "[-15, 90]"));
  EXPECT_DOUBLE_EQ(joint(deg, "knuckle").angles[0].limits.lo, -15 * kDeg);
  EXPECT_DOUBLE_EQ(joint(deg, "knuckle").angles[0].limits.hi, kPi / 2);
  const auto rad = text_as<HandSpec>(hand_text("units: {length: mm, angle: rad}\n", "[0, 0, 0]", "[-0.5, 1.5]"));
  EXPECT_EQ(joint(rad, "knuckle").angles[0].limits.lo, -0.5);
  EXPECT_EQ(joint(rad, "knuckle").angles[0].limits.hi, 1.5);
}

TEST_F(Loader, UnitStringsOverrideTheDocumentsUnits) {
  const auto h = text_as<HandSpec>(
      hand_text("units: {length: mm, angle: rad}\n", "[\"0.1 m\", \"5 cm\", 12mm]", "[\"-15 deg\", \"1.2 rad\"]"));
  EXPECT_DOUBLE_EQ(joint(h, "knuckle").point_mm.x(), 100.0);
  EXPECT_DOUBLE_EQ(joint(h, "knuckle").point_mm.y(), 50.0);
  EXPECT_DOUBLE_EQ(joint(h, "knuckle").point_mm.z(), 12.0);
  EXPECT_DOUBLE_EQ(joint(h, "knuckle").angles[0].limits.lo, -15 * kDeg);
  EXPECT_DOUBLE_EQ(joint(h, "knuckle").angles[0].limits.hi, 1.2);
}

TEST_F(Loader, UnitStringsNeedNoUnitsDeclaration) {
  const auto h = text_as<HandSpec>(hand_text("", "[\"1 cm\", 0 mm, \"0m\"]", "[0 deg, \"75 deg\"]"));
  EXPECT_EQ(joint(h, "knuckle").point_mm, Eigen::Vector3d(10, 0, 0));
  EXPECT_DOUBLE_EQ(joint(h, "knuckle").angles[0].limits.hi, 75 * kDeg);
}

TEST_F(Loader, PrismaticLimitsAreLengths) {
  const auto h = text_as<HandSpec>(hand_text("units: {length: cm, angle: deg}\n", "[0, 0, 0]", "[0, \"25 mm\"]", "prismatic"));
  EXPECT_EQ(joint(h, "knuckle").type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(joint(h, "knuckle").angles[0].limits.lo, 0.0);
  EXPECT_DOUBLE_EQ(joint(h, "knuckle").angles[0].limits.hi, 25.0);
}

TEST_F(Loader, PosesConvertPositionsAndRollPitchYaw) {
  const auto s = text_as<SceneSpec>(R"(kind: scene
name: table
units: {length: m, angle: deg}
object_pose: {position: [0.5, 0, 0.7], rpy: [0, 0, 90]}
arm_base: {position: [0, 0, 0], rotation: [[0, -1, 0], [1, 0, 0], [0, 0, 1]]}
)");
  EXPECT_EQ(s.object_pose.position_mm, Eigen::Vector3d(500, 0, 700));
  Eigen::Matrix3d rz;
  rz << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_NEAR((s.object_pose.rotation - rz).norm(), 0.0, 1e-15);
  EXPECT_EQ(s.arm_base.rotation, rz);
}

TEST_F(Loader, EachFileHasItsOwnUnitsAndDerivedDocumentsInheritThem) {
  write("base.yaml", hand_text("units: {length: m, angle: deg}\n", "[0.1, 0, 0]", "[0, 90]"));
  // No units of its own: the base's apply to the values written here too.
  write("derived.yaml", "use: base.yaml\nname: derived\njoints:\n  - {name: knuckle, point: [0.2, 0, 0]}\n");
  const auto d = load_as<HandSpec>("derived.yaml");
  EXPECT_EQ(d.name, "derived");
  EXPECT_DOUBLE_EQ(joint(d, "knuckle").point_mm.x(), 200.0);
  // Own units: they apply to the values written here, the base's values keep theirs.
  write("derived_mm.yaml",
        "use: base.yaml\nunits: {length: mm}\nname: derived\nlinks: [palm, finger, tip]\njoints:\n"
        "  - {name: tip, type: fixed, parent: finger, child: tip, point: [20, 0, 0]}\n");
  const auto m = load_as<HandSpec>("derived_mm.yaml");
  EXPECT_DOUBLE_EQ(joint(m, "knuckle").point_mm.x(), 100.0);
  EXPECT_DOUBLE_EQ(joint(m, "tip").point_mm.x(), 20.0);
  EXPECT_DOUBLE_EQ(joint(m, "knuckle").angles[0].limits.hi, kPi / 2);  // angle unit from the base
}

TEST_F(Loader, InlineDocumentsUseTheirOwnUnits) {
  write("object.yaml", R"(kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - {name: top, degree: [1, 1], control_points: [[[0, 0, 10], [0, 10, 10]], [[10, 0, 10], [10, 10, 10]]]}
)");
  // The task declares no units; the inline hand declares its own (cm), except for angles,
  // which fall back to the task file's (here: none, so the limits carry their unit).
  const auto t = text_as<TaskSpec>(R"(kind: task
name: touch
hand:
  name: inline
  units: {length: cm}
  links: [palm, finger]
  joints:
    - {name: knuckle, type: revolute, parent: palm, child: finger, point: [0, 0, 5], axis: [0, 1, 0], limits: ["0 deg", "90 deg"]}
  patches:
    - {name: tip, link: finger, degree: [1, 1], control_points: [[[0, -1, 0], [0, 1, 0]], [[2, -1, 0], [2, 1, 0]]]}
object: object.yaml
contacts:
  - {hand: tip, object: top}
)");
  EXPECT_DOUBLE_EQ(joint(t.hand, "knuckle").point_mm.z(), 50.0);
  EXPECT_EQ(patch(t.hand.patches, "tip").patch.control_point(1, 1), Eigen::Vector3d(20, 10, 0));
  EXPECT_DOUBLE_EQ(joint(t.hand, "knuckle").angles[0].limits.hi, kPi / 2);
}

// ---- inheritance, overrides -------------------------------------------------------------------

const char* kTemplateHand = R"(kind: hand
name: param_mini
units: {length: mm, angle: deg}
parameters: {finger_length: 20, max_flexion: 90}
links: [palm, finger]
joints:
  - {name: knuckle, type: revolute, parent: palm, child: finger, point: [0, 0, 50], axis: [0, 1, 0], limits: [0, "${max_flexion}"]}
patches:
  - name: finger.tip
    link: finger
    degree: [1, 1]
    control_points:
      - [[0, -5, 0], [0, 5, 0]]
      - [["${finger_length}", -5, 0], ["${finger_length}", 5, 0]]
)";

TEST_F(Loader, UseWithSetsTheBasesParameters) {
  write("hands/param.yaml", kTemplateHand);
  EXPECT_DOUBLE_EQ(patch(load_as<HandSpec>("hands/param.yaml").patches, "finger.tip").patch.control_point(1, 0).x(), 20);
  write("hands/long.yaml", "use: param.yaml\nwith: {finger_length: 35}\nname: long\n");
  const auto h = load_as<HandSpec>("hands/long.yaml");
  EXPECT_EQ(h.name, "long");
  EXPECT_DOUBLE_EQ(patch(h.patches, "finger.tip").patch.control_point(1, 0).x(), 35);
  EXPECT_DOUBLE_EQ(joint(h, "knuckle").angles[0].limits.hi, kPi / 2);  // default kept
  // A reference with `with:` from a task, resolved through the ancestors of the task's directory.
  write("objects/block.yaml", R"(kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - {name: top, degree: [1, 1], control_points: [[[0, 0, 10], [0, 10, 10]], [[10, 0, 10], [10, 10, 10]]]}
)");
  write("tasks/deep/touch.yaml", R"(kind: task
name: touch
hand: {use: hands/long.yaml, with: {max_flexion: 45}}
object: objects/block.yaml
contacts:
  - {hand: finger.tip, object: top}
)");
  const auto t = load_as<TaskSpec>("tasks/deep/touch.yaml");
  EXPECT_DOUBLE_EQ(patch(t.hand.patches, "finger.tip").patch.control_point(1, 0).x(), 35);
  EXPECT_DOUBLE_EQ(joint(t.hand, "knuckle").angles[0].limits.hi, kPi / 4);
}

TEST_F(Loader, InheritedDocumentsCanDeclareMoreParameters) {
  write("param.yaml", kTemplateHand);
  write("derived.yaml", "use: param.yaml\nparameters: {scale: 2}\nwith: {finger_length: \"${10 * scale}\"}\nname: d\n");
  const auto h = load_as<HandSpec>("derived.yaml");
  EXPECT_DOUBLE_EQ(patch(h.patches, "finger.tip").patch.control_point(1, 0).x(), 20);
}

TEST_F(Loader, OverridesMergeMapsByKeyAndNamedListsByName) {
  write("hand.yaml", R"(kind: hand
name: mini
units: {length: mm, angle: deg}
links: [palm, a, b]
joints:
  - {name: ja, type: revolute, parent: palm, child: a, point: [0, 0, 50], axis: [0, 1, 0], limits: [0, 90]}
  - {name: jb, type: revolute, parent: a, child: b, point: [30, 0, 0], axis: [0, 1, 0], limits: [0, 90]}
collision:
  - {link: palm, box: [10, 20, 30], pose: {position: [1, 2, 3], rpy: [0, 0, 90]}}
)");
  write("object.yaml", R"(kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - {name: top, degree: [1, 1], control_points: [[[0, 0, 10], [0, 10, 10]], [[10, 0, 10], [10, 10, 10]]]}
)");
  write("task.yaml", R"(kind: task
name: touch
units: {length: mm, angle: deg}
hand:
  use: hand.yaml
  override:
    name: changed
    links: [palm, a, b, c]
    joints:
      - {name: jb, limits: [10, 20]}
      - {name: jc, type: fixed, parent: b, child: c, point: [20, 0, 0]}
    patches:
      - {name: tip, link: c, degree: [0, 0], control_points: [[[0, 0, 0]]]}
object: object.yaml
contacts:
  - {hand: tip, object: top}
)");
  const auto t = load_as<TaskSpec>("task.yaml");
  EXPECT_EQ(t.hand.name, "changed");
  // An unnamed list is replaced.
  EXPECT_EQ(link_names(t.hand), (std::vector<std::string>{"palm", "a", "b", "c"}));
  // Named items: merged key by key by name, in the base's order; new names appended.
  ASSERT_EQ(t.hand.joints.size(), 3u);
  EXPECT_EQ(t.hand.joints[0].name, "ja");
  EXPECT_EQ(t.hand.joints[1].name, "jb");
  EXPECT_EQ(t.hand.joints[2].name, "jc");
  EXPECT_DOUBLE_EQ(t.hand.joints[0].angles[0].limits.hi, kPi / 2);
  EXPECT_DOUBLE_EQ(t.hand.joints[1].angles[0].limits.lo, 10 * kDeg);
  EXPECT_DOUBLE_EQ(t.hand.joints[1].angles[0].limits.hi, 20 * kDeg);
  EXPECT_EQ(t.hand.joints[1].point_mm, Eigen::Vector3d(30, 0, 0));  // kept from the base
  EXPECT_EQ(t.hand.joints[1].type, JointType::kRevolute);
  EXPECT_EQ(t.hand.collision.size(), 1u);  // not overridden
}

TEST_F(Loader, InheritanceMergesTheDerivedDocumentOverItsBase) {
  write("base.yaml", R"(kind: scene
name: base
units: {length: mm, angle: deg}
object_pose: {position: [1, 2, 3], rpy: [0, 0, 90]}
obstacles:
  - {box: [1, 1, 1]}
)");
  write("derived.yaml", R"(use: base.yaml
name: derived
object_pose: {position: [4, 5, 6]}
obstacles:
  - {sphere: 7}
)");
  const auto s = load_as<SceneSpec>("derived.yaml");
  EXPECT_EQ(s.name, "derived");
  EXPECT_EQ(s.object_pose.position_mm, Eigen::Vector3d(4, 5, 6));
  EXPECT_NEAR(s.object_pose.rotation(1, 0), 1.0, 1e-15);  // rpy kept: maps merge key by key
  ASSERT_EQ(s.obstacles.size(), 1u);                        // unnamed list: replaced
  EXPECT_EQ(s.obstacles[0].shape, GeometrySpec::Shape::kSphere);
  EXPECT_EQ(s.obstacles[0].size_mm.x(), 7);
}

// ---- templates --------------------------------------------------------------------------------

// A hand whose only joint's point is given by `expr` (x) and the rest by parameters.
double point_x(Loader& self, const std::string& params, const std::string& expr) {
  (void)self;
  const std::string text = "kind: hand\nname: t\nunits: {length: mm, angle: deg}\nparameters: " + params +
                           "\nlinks: [palm, f]\njoints:\n  - {name: j, type: revolute, parent: palm, child: f, point: [\"" +
                           expr + "\", 0, 0], axis: [0, 1, 0], limits: [0, 90]}\n";
  return std::get<HandSpec>(load_spec_text(text, fs::temp_directory_path() / "t.yaml").spec).joints[0].point_mm.x();
}

TEST_F(Loader, ANullValueRemovesTheKeyABaseGave) {
  // tests/grammar/accepted/null_removes_inherited.yaml (which the schema accepts too) writes
  // null over its base's description, quality, region, solve settings and plan goal: each is as
  // if never given.
  const fs::path root = TASKGRASP_SOURCE_DIR;
  const auto base = std::get<TaskSpec>(load_spec_file(root / "tests/grammar/accepted/task_base.yaml").spec);
  ASSERT_TRUE(base.stage("plan") && base.stage("plan")->plan && base.stage("plan")->plan->goal);
  EXPECT_EQ(base.stage("solve")->solve->max_time_s, 5.0);
  const auto t = std::get<TaskSpec>(load_spec_file(root / "tests/grammar/accepted/null_removes_inherited.yaml").spec);
  EXPECT_EQ(t.description, "");
  EXPECT_TRUE(t.quality.criteria.empty());
  ASSERT_EQ(t.contacts.size(), 1u);
  EXPECT_EQ(t.contacts[0].object_s, (Range{0.0, 1.0}));
  const SolveBlockSpec defaults;
  ASSERT_TRUE(t.stage("solve") && t.stage("solve")->solve);
  EXPECT_EQ(t.stage("solve")->solve->max_time_s, defaults.max_time_s);
  EXPECT_EQ(t.stage("solve")->solve->sigma, defaults.sigma);
  EXPECT_TRUE(t.stage("solve")->solve->depth_first);
  EXPECT_TRUE(t.stage("solve")->parameters.empty());
  ASSERT_TRUE(t.stage("plan") && t.stage("plan")->plan);
  EXPECT_FALSE(t.stage("plan")->plan->goal);
  EXPECT_EQ(t.stage("plan")->plan->max_time_s, PlanBlockSpec{}.max_time_s);
}

TEST_F(Loader, TemplateArithmetic) {
  const std::string p = "{a: 3, b: 4, nested: {deep: {v: 10}}}";
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${a + b * 2}"), 11);
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${(a + b) * 2}"), 14);
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${a - b - 1}"), -2);       // left associative
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${24 / a / 2}"), 4);
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${2 ^ 3 ^ 2}"), 512);      // ^ is right associative
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${-2 ^ 2}"), -4);          // and binds tighter than unary minus
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${2 ^ -1}"), 0.5);
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${sqrt(a^2 + b^2)}"), 5);
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${nested.deep.v * 2}"), 20);  // dotted paths
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${max(a, b, 1) + min(a, b)}"), 7);
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${atan2(1, 1) * 4 / pi}"), 1);
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${floor(2.7) + ceil(2.2) + round(2.5) + abs(-1)}"), 9);
  EXPECT_NEAR(point_x(*this, p, "${sin(pi / 6) + cos(0) + tan(0) + asin(1) - acos(0) + atan(0)}"), 1.5, 1e-15);
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${a}${b}"), 34);                 // text concatenation
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${a * 10} mm"), 30);             // with a unit after it
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${a / 10} m"), 300);
}

TEST_F(Loader, ParameterValuesMayUseOtherParameters) {
  const std::string p = "{a: 3, b: \"${a * 2}\", c: \"${b + a}\", tip: \"${name}.tip\", name: index}";
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${c}"), 9);
  EXPECT_DOUBLE_EQ(point_x(*this, p, "${b * c}"), 54);
  const auto t = text_as<HandSpec>("kind: hand\nname: \"${tip}\"\nparameters: " + p + "\nlinks: [palm]\n");
  EXPECT_EQ(t.name, "index.tip");
}

TEST_F(Loader, AParameterCycleIsReportedAtTheValueOfTheParameterItNames) {
  // a's value uses b, b's uses a: "parameter 'a' ... (a -> b -> a)" is at a's value (4:24), not
  // at b's, where the use that closes the cycle is.
  write("c.yaml", "kind: object\nname: c\nunits: {length: mm}\nparameters: {r: 25, a: \"${b}\", b: \"${a * 2}\"}\n"
                  "patches:\n  - {name: p, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  const auto e = error_of("c.yaml");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->message(), "parameter 'a' is defined in terms of itself (a -> b -> a)");
  EXPECT_EQ(e->where().line, 4);
  EXPECT_EQ(e->where().column, 24);
}

TEST(NearMiss, KeepsAtLeastHalfOfTheLongerName) {
  EXPECT_EQ(closest_match("rr", {"r", "w"}), "r");
  EXPECT_EQ(closest_match("axsi", {"axis", "angle"}), "axis");
  // Any one-letter name is one edit from any other: no hint.
  EXPECT_EQ(closest_match("x", {"r", "w"}), "");
  EXPECT_EQ(closest_match("u", {"s", "t"}), "");
  EXPECT_EQ(closest_match("ab", {"cd"}), "");
}

TEST_F(Loader, NameValuedParametersAreSubstitutedAsText) {
  write("object.yaml", R"(kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - {name: side.left, degree: [1, 1], control_points: [[[0, 0, 10], [0, 10, 10]], [[10, 0, 10], [10, 10, 10]]]}
  - {name: side.right, degree: [1, 1], control_points: [[[0, 0, 0], [0, 0, 10]], [[10, 0, 0], [10, 0, 10]]]}
)");
  write("hand.yaml", kTemplateHand);
  write("task.yaml", R"(kind: task
name: "touch.${side}"
parameters:
  finger: finger
  side: left
  grip: {hand: finger.tip, object: side.right}
  more: [{hand: finger.tip, object: side.right}]
hand: hand.yaml
object: object.yaml
contacts:
  - {hand: "${finger}.tip", object: "side.${side}"}
  - ${grip}
)");
  const auto t = load_as<TaskSpec>("task.yaml");
  EXPECT_EQ(t.name, "touch.left");
  ASSERT_EQ(t.contacts.size(), 2u);
  EXPECT_EQ(t.contacts[0].hand_patch, "finger.tip");
  EXPECT_EQ(t.contacts[0].object_patch, "side.left");
  EXPECT_EQ(t.contacts[1].object_patch, "side.right");
  // A list-valued parameter replaces a whole list.
  write("task2.yaml", "use: task.yaml\ncontacts: ${more}\n");
  const auto t2 = load_as<TaskSpec>("task2.yaml");
  ASSERT_EQ(t2.contacts.size(), 1u);
  EXPECT_EQ(t2.contacts[0].object_patch, "side.right");
}

TEST_F(Loader, WholeValueParametersReplaceListsAndMaps) {
  const auto o = text_as<ObjectSpec>(R"(kind: object
name: block
units: {length: mm, angle: deg}
parameters:
  square: [[[0, 0, 0], [0, 10, 0]], [[10, 0, 0], [10, 10, 0]]]
  degree: [1, 1]
patches:
  - {name: top, degree: "${degree}", control_points: "${square}"}
)");
  EXPECT_EQ(o.patches[0].patch.control_point(1, 1), Eigen::Vector3d(10, 10, 0));
}

// ---- repetition -------------------------------------------------------------------------------

TEST_F(Loader, ForExpandsInOrderWithTheLastVariableFastest) {
  const auto h = text_as<HandSpec>(R"(kind: hand
name: grid
units: {length: mm, angle: deg}
parameters: {n: 3}
links:
  - palm
  - {for: {i: [1, 2], j: [1, "${n}"]}, item: "l${i}_${j}"}
  - {for: {k: {values: [5, 7]}}, item: {name: "v${k * 2}"}}
  - last
joints:
  - {for: {i: [1, 2], j: [1, "${n}"]}, item: {name: "j${i}_${j}", type: fixed, parent: palm, child: "l${i}_${j}"}}
  - {for: {k: {values: [5, 7]}}, item: {name: "jv${k}", type: fixed, parent: palm, child: "v${2 * k}"}}
  - {name: jlast, type: fixed, parent: palm, child: last}
)");
  EXPECT_EQ(link_names(h), (std::vector<std::string>{"palm", "l1_1", "l1_2", "l1_3", "l2_1", "l2_2", "l2_3", "v10",
                                                      "v14", "last"}));
  ASSERT_EQ(h.joints.size(), 9u);
  EXPECT_EQ(h.joints[3].name, "j2_1");
  EXPECT_EQ(h.joints[7].name, "jv7");
}

TEST_F(Loader, ForItemsNestAndLoopVariablesShadowParameters) {
  const auto h = text_as<HandSpec>(R"(kind: hand
name: grid
units: {length: mm, angle: deg}
parameters: {i: 100}
links:
  - palm
  - {for: {i: [1, 2]}, item: "a${i}"}
  - "b${i}"
joints:
  - for: {i: [1, 2]}
    item: {name: "j${i}", type: fixed, parent: palm, child: "a${i}", point: ["${i * 10}", 0, 0]}
  - {name: jb, type: fixed, parent: palm, child: "b${i}"}
)");
  EXPECT_EQ(link_names(h), (std::vector<std::string>{"palm", "a1", "a2", "b100"}));
  ASSERT_EQ(h.joints.size(), 3u);
  EXPECT_EQ(h.joints[1].name, "j2");
  EXPECT_EQ(h.joints[1].point_mm.x(), 20);
}

// ---- errors across files ----------------------------------------------------------------------

// An object with one point patch, `top`, for tests about references.
constexpr const char* kPointBlock = R"(kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - {name: top, degree: [0, 0], control_points: [[[0, 0, 0]]]}
)";

TEST_F(Loader, ErrorsInReferencedFilesReportTheIncludeChain) {
  write("hands/base.yaml", hand_text("units: {length: mm, angle: deg}\n", "[0, 0, 0]", "[0, 90]") +
                               "patches:\n  - {name: tip, link: fingr, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  write("hands/derived.yaml", "use: base.yaml\nname: derived\n");
  write("objects/block.yaml", kPointBlock);
  write("tasks/t.yaml", "kind: task\nname: t\nhand: hands/derived.yaml\nobject: objects/block.yaml\n"
                        "contacts:\n  - {hand: tip, object: top}\n");
  try {
    load_spec_file(dir_ / "tasks/t.yaml");
    FAIL() << "expected an error";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.where().file, (dir_ / "hands/base.yaml").string());
    EXPECT_EQ(e.where().line, 8);
    EXPECT_EQ(e.where().column, 23);
    EXPECT_EQ(e.message(), "patch 'tip' is on unknown link 'fingr' (did you mean 'finger'?)");
    ASSERT_EQ(e.chain().size(), 2u);
    const std::string base = (dir_ / "hands/base.yaml").string(), derived = (dir_ / "hands/derived.yaml").string(),
                      task = (dir_ / "tasks/t.yaml").string();
    EXPECT_EQ(e.report(), base + ":8:23: error: patch 'tip' is on unknown link 'fingr' (did you mean 'finger'?)\n" +
                              "  included from " + derived + ":1:6\n" +  //
                              "  included from " + task + ":3:7");
  }
}

TEST_F(Loader, AnErrorBehindAReferenceOfAnInheritedDocumentNamesTheUseToo) {
  // derived.yaml inherits base.yaml, whose object reference passes a parameter the object does
  // not declare: the report leads from the argument through the reference to the `use:`.
  write("objects/block.yaml", kPointBlock);
  write("hands/h.yaml", hand_text("units: {length: mm, angle: deg}\n", "[0, 0, 0]", "[0, 90]") +
                            "patches:\n  - {name: tip, link: finger, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  write("tasks/base.yaml", "kind: task\nname: b\nhand: ../hands/h.yaml\nobject: {use: ../objects/block.yaml, with: {depth: 5}}\n"
                           "contacts:\n  - {hand: tip, object: top}\n");
  write("tasks/derived.yaml", "use: base.yaml\nname: d\n");
  try {
    load_spec_file(dir_ / "tasks/derived.yaml");
    FAIL() << "expected an error";
  } catch (const SpecError& e) {
    const std::string base = (dir_ / "tasks/base.yaml").string(), derived = (dir_ / "tasks/derived.yaml").string();
    EXPECT_EQ(e.report(), base + ":4:45: error: no parameter 'depth' to set\n" +  //
                              "  included from " + base + ":4:15\n" +              //
                              "  included from " + derived + ":1:6");
  }
}

TEST_F(Loader, ReferencesNestingTooDeeplyAreAnErrorNotACrash) {
  // 5000 levels of `use:` overflowed the stack; the loader stops at 200.
  for (int i = 0; i < 300; ++i) write("c" + std::to_string(i) + ".yaml", "use: c" + std::to_string(i + 1) + ".yaml\nname: c\n");
  write("c300.yaml", "kind: object\nname: o\nunits: {length: mm, angle: deg}\npatches:\n"
                     "  - {name: p, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  try {
    load_spec_file(dir_ / "c0.yaml");
    FAIL() << "expected an error";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.message(), "references nest deeper than 200 files");
    EXPECT_EQ(e.where().file, (dir_ / "c199.yaml").string());
  }
}

// ---- going on after errors (LoadOptions::max_errors, what the CLI uses) ----------------------

LoadOptions going_on(int max_errors = 20) {
  LoadOptions o;
  o.max_errors = max_errors;
  return o;
}

TEST_F(Loader, GoingOnAfterErrorsTellsEveryJointThatBreaksTheTree) {
  // Two joints that each break the tree (a link given a second parent; the root moved): both
  // told, and the walk to the root, which only echoes them, is not made.
  write("hands/t.yaml", "kind: hand\nname: t\nunits: {length: mm, angle: deg}\nroot: base\nlinks: [base, a, b]\njoints:\n"
                        "  - {name: j1, type: revolute, parent: base, child: a, axis: [0, 1, 0], limits: [0, 90]}\n"
                        "  - {name: j2, type: revolute, parent: b, child: a, axis: [0, 1, 0], limits: [0, 90]}\n"
                        "  - {name: j3, type: revolute, parent: b, child: base, axis: [0, 1, 0], limits: [0, 90]}\n"
                        "patches:\n  - {name: pad, link: a, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  const auto e = error_of("hands/t.yaml", going_on());
  ASSERT_TRUE(e);
  const std::string hand = (dir_ / "hands/t.yaml").string();
  EXPECT_EQ(e->report(), hand + ":8:5: error: link 'a' is already the child of joint 'j1' (" + hand + ":7:5)\n" + hand +
                             ":9:5: error: joint 'j3' moves the root link 'base'");
}

TEST_F(Loader, GoingOnAfterErrorsReportsEachOnceInTheOrderOfTheFile) {
  // Two mistakes in the hand (a joint's limits, a patch's link), then in the task a contact
  // naming no patch of the object, a misspelt key, an unknown stage value and a bad order:
  // each reported once, by where it is (the hand's at the task's `hand:`), with its chain; the
  // checks across the hand's items, which a left-out joint would fail, are skipped.
  write("hands/h.yaml", "kind: hand\nname: mini\nunits: {length: mm, angle: deg}\nlinks: [palm, finger, tip]\njoints:\n"
                        "  - {name: knuckle, type: revolute, parent: palm, child: finger, axis: [0, 1, 0], limits: [90, 0]}\n"
                        "  - {name: distal, type: revolute, parent: finger, child: tip, axis: [0, 1, 0], limits: [0, 90]}\n"
                        "patches:\n  - {name: pad, link: fingr, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n"
                        "  - {name: nail, link: tip, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  write("objects/block.yaml", kPointBlock);
  write("tasks/t.yaml", "kind: task\nname: t\nhand: ../hands/h.yaml\nobject: ../objects/block.yaml\ncontacts:\n"
                        "  - {hand: nail, object: tpo}\n  - {hand: nail, objcet: top}\n"
                        "stages:\n  solve: {sigma: 0, order: sideways}\n");
  {
    const auto e = error_of("tasks/t.yaml", going_on());
    ASSERT_TRUE(e);
    const std::string hand = (dir_ / "hands/h.yaml").string(), task = (dir_ / "tasks/t.yaml").string();
    EXPECT_EQ(e->report(), hand + ":6:91: error: empty joint range: lower limit 90 > upper limit 0\n" +
                              "  included from " + task + ":3:7\n" +  //
                              hand + ":9:23: error: patch 'pad' is on unknown link 'fingr' (did you mean 'finger'?)\n" +
                              "  included from " + task + ":3:7\n" +  //
                              task + ":6:26: error: object 'block' has no patch 'tpo' (did you mean 'top'?)\n" +
                              task + ":7:18: error: unknown key 'objcet' in a contact (did you mean 'object'?)\n" +
                              task + ":9:18: error: solve.sigma must be positive\n" +  //
                              task + ":9:28: error: unknown search order 'sideways' (it is depth_first or breadth_first)");
    EXPECT_EQ(e->more().size(), 5u);
    EXPECT_FALSE(e->stopped());
  }
  // A stage's key written elsewhere names its stage; its value, meaningless there, is not
  // checked as well.
  write("tasks/k.yaml", "kind: task\nname: t\nhand: ../hands/h.yaml\nobject: ../objects/block.yaml\ncontacts:\n"
                        "  - {hand: nail, object: top}\ninterference: refuse\nstages:\n  plan: {interference: refuse, order: depth}\n");
  {
    const auto e = error_of("tasks/k.yaml", going_on());
    ASSERT_TRUE(e);
    const std::string task = (dir_ / "tasks/k.yaml").string();
    const std::string report = e->report();
    for (const std::string& line :
         {task + ":7:1: error: unknown key 'interference' in a task (it is a key of the solve stage: stages: {solve: {interference: ...}})",
          task + ":9:10: error: unknown key 'interference' in the plan stage (it is a key of the solve stage: stages: {solve: "
                 "{interference: ...}})",
          task + ":9:32: error: unknown key 'order' in the plan stage (it is a key of the solve stage: stages: {solve: {order: ...}})"})
      EXPECT_NE(report.find(line), std::string::npos) << line << "\nin\n" << report;
    EXPECT_EQ(report.find("unknown search order"), std::string::npos) << report;
  }
  // Stopping at the first error reports the same first error, alone.
  const auto first = error_of("tasks/t.yaml");
  ASSERT_TRUE(first);
  EXPECT_EQ(first->where().line, 6);
  EXPECT_EQ(first->where().column, 91);
  EXPECT_TRUE(first->more().empty());
}

TEST_F(Loader, AMisspeltKeyIsReportedAloneNotWithWhatItsAbsenceBreaks) {
  // Without `joints` the finger is not connected, and without `limits` the joint is
  // incomplete; both follow from the misspelling, which is the one error.
  write("h.yaml", "kind: hand\nname: mini\nunits: {length: mm, angle: deg}\nlinks: [palm, finger]\njionts:\n"
                  "  - {name: knuckle, type: revolute, parent: palm, child: finger, axis: [0, 1, 0], limits: [0, 90]}\n");
  write("j.yaml", "kind: hand\nname: mini\nunits: {length: mm, angle: deg}\nlinks: [palm, finger]\njoints:\n"
                  "  - {name: knuckle, type: revolute, parent: palm, child: finger, axis: [0, 1, 0], limmits: [0, 90]}\n");
  for (const auto& [file, line, column, message] :
       {std::tuple{"h.yaml", 5, 1, "unknown key 'jionts' in a hand (did you mean 'joints'?)"},
        std::tuple{"j.yaml", 6, 83, "unknown key 'limmits' in a joint (did you mean 'limits'?)"}}) {
    const auto e = error_of(file, going_on());
    ASSERT_TRUE(e);
    EXPECT_EQ(e->where().line, line) << file;
    EXPECT_EQ(e->where().column, column) << file;
    EXPECT_EQ(e->message(), message);
    EXPECT_TRUE(e->more().empty()) << e->report();
  }
}

TEST_F(Loader, WhatAMistakeBreaksIsNotReportedAgain) {
  write("h.yaml", hand_text("units: {length: mm, angle: deg}\n", "[0, 0, 0]", "[0, 90]") +
                      "patches:\n  - {name: tip, link: finger, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  write("block.yaml", kPointBlock);
  const auto report_of = [&](const std::string& file, const std::string& text) {
    write(file, text);
    const auto e = error_of(file, going_on());
    return e ? e->report() : "";
  };
  const std::string task = "kind: task\nname: t\n";
  // A misspelt `hand:` leaves the task without a hand: its patches and angles are not missing.
  EXPECT_EQ(report_of("a.yaml", task + "units: {length: mm, angle: deg}\nhadn: h.yaml\nobject: block.yaml\ncontacts:\n"
                                        "  - {hand: tip, object: top}\nstages:\n  plan: {start: {hand: {knuckle: 10}}}\n"),
            (dir_ / "a.yaml").string() + ":4:1: error: unknown key 'hadn' in a task (did you mean 'hand'?)");
  // A misspelt `units:` leaves every bare value without a unit: one error, not one per value.
  EXPECT_EQ(report_of("b.yaml", task + "unit: {length: mm, angle: deg}\nhand: h.yaml\nobject: block.yaml\ncontacts:\n"
                                        "  - {hand: tip, object: top}\nstages:\n  plan: {start: {hand: {knuckle: 10}}}\n"),
            (dir_ / "b.yaml").string() + ":3:1: error: unknown key 'unit' in a task (did you mean 'units'?)");
  // A YAML alias repeats a mistake's values, not the mistake.
  EXPECT_EQ(report_of("c.yaml", task + "hand: h.yaml\nobject: block.yaml\ncontacts:\n  - &c {hand: tip, object: tpo}\n  - *c\n"),
            (dir_ / "c.yaml").string() + ":6:28: error: object 'block' has no patch 'tpo' (did you mean 'top'?)");
  // Each value of a plan block's start is its own mistake; a bad strategy hides none of them.
  EXPECT_EQ(report_of("d.yaml", task + "units: {length: mm, angle: deg}\nhand: h.yaml\nobject: block.yaml\ncontacts:\n"
                                        "  - {hand: tip, object: top}\nstages:\n  plan:\n    strategy: linaer\n"
                                        "    start: {arm: [0, 0, 0, 0, 0], hand: {knuckle: 200, knuckel: 3}}\n"),
            (dir_ / "d.yaml").string() + ":10:15: error: unknown sampling strategy 'linaer' (did you mean 'linear'?)\n" +
                (dir_ / "d.yaml").string() + ":11:18: error: plan.start.arm must list the arm's 6 joint angles, not 5\n" +
                (dir_ / "d.yaml").string() + ":11:51: error: plan.start.hand.knuckle is 200 deg, outside its limits [0 deg, 90 deg]\n" +
                (dir_ / "d.yaml").string() + ":11:56: error: hand 'mini' has no angle 'knuckel' (did you mean 'knuckle'?)");
  // Two override items with misspelt names: each added item's error carries its own hint,
  // and the other's independent error stands alone.
  EXPECT_EQ(report_of("e.yaml", task + "units: {length: mm, angle: deg}\nhand:\n  use: h.yaml\n  override:\n    joints:\n      - {name: knuckel, limits: [0, 45]}\n"
                                        "      - {name: knuckle, limits: [90, 0]}\nobject: block.yaml\ncontacts:\n"
                                        "  - {hand: tip, object: top}\n"),
            (dir_ / "e.yaml").string() + ":8:16: error: override names 'knuckel', which matches nothing here, so it was added as a new "
                                         "item (did you mean 'knuckle'?); then, at " + (dir_ / "e.yaml").string() +
                ":8:9: a joint is missing required key 'type'\n" + (dir_ / "e.yaml").string() +
                ":9:33: error: empty joint range: lower limit 90 > upper limit 0\n  included from " + (dir_ / "e.yaml").string() + ":5:8");
}

TEST_F(Loader, AnOverrideItemAddedToANestedListIsNamedAsTheCause) {
  // A universal joint's angles, overridden by a misspelt name: the added third angle fails the
  // base's count check, reported at the base's list; the report names the override item, with
  // a hint when a name is close and the names there when none is.
  write("u.yaml", "kind: hand\nname: mini\nunits: {length: mm, angle: deg}\nlinks: [palm, finger]\njoints:\n"
                  "  - {name: knuckle, type: universal, parent: palm, child: finger, point: [0, 0, 0], axis: [1, 0, 0],\n"
                  "     child_axis: [0, 1, 0], angles: [{name: abduction, limits: [-15, 15]}, {name: flexion, limits: [0, 90]}]}\n"
                  "patches:\n  - {name: tip, link: finger, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  write("block.yaml", kPointBlock);
  for (const auto& [name, guess] : {std::pair{"flexon", "did you mean 'flexion'?"},
                                    std::pair{"flx", "the names there are 'abduction' and 'flexion'"}}) {
    write("t.yaml", std::string("kind: task\nname: t\nunits: {length: mm, angle: deg}\nhand:\n  use: u.yaml\n  override:\n"
                                "    joints: [{name: knuckle, angles: [{name: ") + name + ", limits: [0, 60]}]}]\n"
                                "object: block.yaml\ncontacts:\n  - {hand: tip, object: top}\n");
    const std::string expected = (dir_ / "t.yaml").string() + ":7:46: error: override names '" + name +
                                 "', which matches nothing here, so it was added as a new item (" + guess + "); then, at " +
                                 (dir_ / "u.yaml").string() + ":7:37: a universal joint has exactly two angles";
    for (const LoadOptions& options : {LoadOptions{}, going_on()}) {
      const auto e = error_of("t.yaml", options);
      ASSERT_TRUE(e) << name;
      EXPECT_EQ(e->report(), expected) << name << " max_errors " << options.max_errors;
    }
  }
}

TEST_F(Loader, ItemsMadeFromTheSameTextReportAMistakeOnce) {
  // Four patches from one `for:` item on a misspelt link: one report, for the first, though
  // each message names its own patch. Four more whose degree grows with i: the first is
  // right, the second's mistake is reported, and the third's and fourth's at the same place
  // are that mistake again.
  write("h.yaml", "kind: hand\nname: mini\nunits: {length: mm, angle: deg}\nlinks: [palm, finger]\njoints:\n"
                  "  - {name: knuckle, type: revolute, parent: palm, child: finger, point: [0, 0, 0], axis: [0, 1, 0], limits: [0, 90]}\n"
                  "patches:\n  - for: {i: [1, 4]}\n"
                  "    item: {name: \"pad${i}\", link: fingr, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n"
                  "  - for: {i: [1, 4]}\n"
                  "    item: {name: \"dot${i}\", link: finger, degree: [\"${i - 1}\", 0], control_points: [[[0, 0, 0]]]}\n");
  const auto e = error_of("h.yaml", going_on());
  ASSERT_TRUE(e);
  EXPECT_EQ(e->report(), (dir_ / "h.yaml").string() + ":9:35: error: patch 'pad1' is on unknown link 'fingr' (did you mean 'finger'?)\n" +
                             (dir_ / "h.yaml").string() + ":11:84: error: a degree [1, 0] patch needs 2 rows of control points, not 1");
}

TEST_F(Loader, AHandWithOtherErrorsStillHasItsPatchesLookedUp) {
  // The knuckle's limits are wrong; its patches are all there, so a contact naming none of
  // them is a mistake of its own. With a patch left out, the contact may have meant it.
  const std::string joint_error = hand_text("units: {length: mm, angle: deg}\n", "[0, 0, 0]", "[90, 0]");
  write("h1.yaml", joint_error + "patches:\n  - {name: tip, link: finger, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  write("h2.yaml", hand_text("units: {length: mm, angle: deg}\n", "[0, 0, 0]", "[0, 90]") +
                       "patches:\n  - {name: tip, link: finger, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n"
                       "  - {name: pad, link: finger, degree: [9, 99], control_points: []}\n");
  write("block.yaml", kPointBlock);
  for (const auto& [hand, reported] : {std::pair{"h1.yaml", true}, std::pair{"h2.yaml", false}}) {
    write("t.yaml", std::string("kind: task\nname: t\nhand: ") + hand + "\nobject: block.yaml\ncontacts:\n  - {hand: pda, object: top}\n");
    const auto e = error_of("t.yaml", going_on());
    ASSERT_TRUE(e) << hand;
    EXPECT_EQ(e->more().size(), reported ? 1u : 0u) << e->report();
    EXPECT_EQ(e->report().find("has no patch 'pda'") != std::string::npos, reported) << e->report();
  }
}

TEST_F(Loader, TheIndependentFieldsOfAnItemAreEachTheirOwnMistake) {
  // A joint's axis and its parent link, a contact's patch and region, a criterion's weight,
  // threshold and parameters: each mistake reported, none of what follows from them.
  write("h.yaml", "kind: hand\nname: mini\nunits: {length: mm, angle: deg}\nlinks: [palm, finger]\njoints:\n"
                  "  - {name: knuckle, type: revolute, parent: plam, child: finger, axis: [0, 0, 0], limits: [0, 90]}\n"
                  "patches:\n  - {name: tip, link: finger, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  write("block.yaml", kPointBlock);
  write("t.yaml", "kind: task\nname: t\nhand: h.yaml\nobject: block.yaml\ncontacts:\n"
                  "  - {hand: tpi, object: top, region: {s: [1, 0]}}\n"
                  "quality:\n  criteria:\n    - {index: manipulability, weight: -1, threshold: x, parameters: {foo: 1}}\n");
  const auto e = error_of("t.yaml", going_on());
  ASSERT_TRUE(e);
  const std::string h = (dir_ / "h.yaml").string(), t = (dir_ / "t.yaml").string();
  EXPECT_EQ(e->report(), h + ":6:45: error: joint 'knuckle': unknown parent link 'plam' (did you mean 'palm'?)\n  included from " + t +
                             ":3:7\n" + h + ":6:72: error: joint axis has zero length\n  included from " + t + ":3:7\n" + t +
                             ":6:12: error: hand 'mini' has no patch 'tpi' (did you mean 'tip'?)\n" + t +
                             ":6:42: error: region s must satisfy 0 <= first < last <= 1\n" + t +
                             ":9:39: error: weight must not be negative\n" + t + ":9:54: error: threshold must be a number, not 'x'\n" + t +
                             ":9:70: error: manipulability has no parameter 'foo' (it takes none)");
  // A plan goal's retreat and interest point.
  write("g.yaml", "kind: task\nname: g\nunits: {length: mm, angle: deg}\nhand: h.yaml\nobject: block.yaml\ncontacts:\n"
                  "  - {hand: tip, object: top}\nstages:\n  plan: {goal: {retreat: -5, interest_point: [1, 2]}}\n");
  const auto g = error_of("g.yaml", going_on());
  ASSERT_TRUE(g);
  const std::string gt = (dir_ / "g.yaml").string();
  EXPECT_NE(g->report().find(gt + ":9:26: error: plan.goal.retreat must not be negative (the palm is carried back along its -x)\n" + gt +
                             ":9:46: error: plan.goal.interest_point must be a list of three lengths [x, y, z]"),
            std::string::npos)
      << g->report();
}

TEST_F(Loader, AMisspeltSectionLeavesOutThatSectionOnly) {
  // `jionts:` leaves the hand without joints (so the finger is not connected: not reported),
  // but its patches, collision geometry and the plan block's hand-free values are still read.
  write("h.yaml", "kind: hand\nname: mini\nunits: {length: mm, angle: deg}\nlinks: [palm, finger]\njionts: []\n"
                  "patches:\n  - {name: tip, link: fingr, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n"
                  "collision:\n  - {link: finger, box: [1, -1, 1]}\n");
  write("block.yaml", kPointBlock);
  write("t.yaml", "kind: task\nname: t\nunits: {length: mm, angle: deg}\nhand: h.yaml\nobject: block.yaml\ncontacts:\n"
                  "  - {hand: tip, object: top}\nstages:\n  plan: {start: {arm: [0, 0, 0], hand: {knuckle: 500}}}\n");
  const auto e = error_of("t.yaml", going_on());
  ASSERT_TRUE(e);
  const std::string h = (dir_ / "h.yaml").string(), t = (dir_ / "t.yaml").string();
  EXPECT_EQ(e->report(), h + ":5:1: error: unknown key 'jionts' in a hand (did you mean 'joints'?)\n  included from " + t + ":4:7\n" + h +
                             ":7:23: error: patch 'tip' is on unknown link 'fingr' (did you mean 'finger'?)\n  included from " + t +
                             ":4:7\n" + h + ":9:25: error: box edges must be positive\n  included from " + t + ":4:7\n" + t +
                             ":9:23: error: plan.start.arm must list the arm's 6 joint angles, not 3");
}

TEST_F(Loader, TheLimitKeepsTheFirstErrorsOfTheFile) {
  // The stage block is read after the contacts, but its mistake is written before them.
  write("h.yaml", hand_text("units: {length: mm, angle: deg}\n", "[0, 0, 0]", "[0, 90]") +
                      "patches:\n  - {name: tip, link: finger, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  write("block.yaml", kPointBlock);
  std::string contacts;
  for (int i = 0; i < 6; ++i) contacts += "  - {hand: tip, object: bad" + std::to_string(i) + "}\n";
  write("t.yaml", "kind: task\nname: t\nhand: h.yaml\nobject: block.yaml\nstages:\n  solve: {sigma: -1}\ncontacts:\n" + contacts);
  const auto e = error_of("t.yaml", going_on(3));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->message(), "solve.sigma must be positive");
  ASSERT_EQ(e->more().size(), 2u);
  EXPECT_EQ(e->more()[1].where().line, 9);  // bad1
  EXPECT_TRUE(e->stopped());
}

TEST_F(Loader, GoingOnAfterErrorsStopsAtTheLimitAndSaysSo) {
  std::string contacts;
  for (int i = 0; i < 5; ++i) contacts += "  - {hand: nail" + std::to_string(i) + ", object: top}\n";
  write("h.yaml", hand_text("units: {length: mm, angle: deg}\n", "[0, 0, 0]", "[0, 90]") +
                      "patches:\n  - {name: nail, link: finger, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n");
  write("block.yaml", kPointBlock);
  write("t.yaml", "kind: task\nname: t\nhand: h.yaml\nobject: block.yaml\ncontacts:\n" + contacts);
  const auto at_three = error_of("t.yaml", going_on(3));
  ASSERT_TRUE(at_three);
  EXPECT_EQ(at_three->more().size(), 2u);
  EXPECT_TRUE(at_three->stopped());
  const std::string report = at_three->report();
  EXPECT_EQ(report.substr(report.rfind('\n') + 1), (dir_ / "t.yaml").string() + ": note: there are more errors; these are the first 3");
  // As many errors as the limit: all reported, and nothing stopped.
  const auto at_five = error_of("t.yaml", going_on(5));
  ASSERT_TRUE(at_five);
  EXPECT_EQ(at_five->more().size(), 4u);
  EXPECT_FALSE(at_five->stopped());
}

TEST_F(Loader, ErrorsInTemplateArgumentsPointAtTheArgument) {
  write("param.yaml", kTemplateHand);
  write("derived.yaml", "use: param.yaml\nwith: {finger_length: \"${1 / 0}\"}\nname: d\n");
  try {
    load_spec_file(dir_ / "derived.yaml");
    FAIL() << "expected an error";
  } catch (const SpecError& e) {
    // The argument is substituted where it is used, but reported where it was written.
    EXPECT_EQ(e.where().file, (dir_ / "derived.yaml").string()) << e.report();
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 23);
    EXPECT_EQ(e.message(), "in expression '${1 / 0}': division by zero");
  }
}

// ---- results ----------------------------------------------------------------------------------

TEST_F(Loader, ContentHashIsDeterministicAndDependsOnContentsOnly) {
  const std::string hand = hand_text("units: {length: mm, angle: deg}\n", "[0, 0, 0]", "[0, 90]");
  write("a/hand.yaml", hand);
  write("a/derived.yaml", "use: hand.yaml\nname: derived\n");
  write("b/deeper/hand.yaml", hand);
  write("b/deeper/derived.yaml", "use: hand.yaml\nname: derived\n");
  const auto first = load_spec_file(dir_ / "a/derived.yaml");
  const auto again = load_spec_file(dir_ / "a/derived.yaml");
  const auto moved = load_spec_file(dir_ / "b/deeper/derived.yaml");
  EXPECT_EQ(first.content_hash.size(), 64u);
  EXPECT_EQ(first.content_hash.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(first.content_hash, again.content_hash);
  EXPECT_EQ(first.content_hash, moved.content_hash);
  EXPECT_EQ(first.files, (std::vector<std::string>{(dir_ / "a/derived.yaml").string(), (dir_ / "a/hand.yaml").string()}));
  // In-memory text hashes like the same file.
  EXPECT_EQ(load_spec_text(hand, dir_ / "x.yaml").content_hash, load_spec_file(dir_ / "a/hand.yaml").content_hash);
  // Any change of a referenced file (even a comment) changes the hash.
  write("a/hand.yaml", hand + "# comment\n");
  EXPECT_NE(load_spec_file(dir_ / "a/derived.yaml").content_hash, first.content_hash);
  // The order of the contents matters, not just their concatenation.
  write("a/hand.yaml", hand);
  write("a/derived.yaml", "use: hand.yaml\nname: derived\n\n");
  EXPECT_NE(load_spec_file(dir_ / "a/derived.yaml").content_hash, first.content_hash);
}

// The files a spec reads besides its documents are in the hash too: a mesh scaled in place
// (a probe: the plan changed, the spec_hash did not), and a posture set.
TEST_F(Loader, ContentHashCoversMeshesAndPostureFiles) {
  const std::string mesh = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  write("meshes/block.off", mesh);
  write("object.yaml", std::string(kPointBlock) + "collision:\n  - {mesh: meshes/block.off}\n");
  const auto first = load_spec_file(dir_ / "object.yaml");
  EXPECT_EQ(first.content_hash, load_spec_file(dir_ / "object.yaml").content_hash);
  EXPECT_EQ(first.files, std::vector<std::string>{(dir_ / "object.yaml").string()});  // documents only
  write("meshes/block.off", "OFF\n3 1 0\n0 0 0\n2 0 0\n0 1 0\n3 0 1 2\n");  // one byte
  const auto scaled = load_spec_file(dir_ / "object.yaml");
  EXPECT_NE(scaled.content_hash, first.content_hash);
  write("meshes/block.off", mesh);
  EXPECT_EQ(load_spec_file(dir_ / "object.yaml").content_hash, first.content_hash);
  // A posture CSV named by a hand.
  write("postures.csv", "a\n0\n");
  write("hand.yaml", hand_text("units: {length: mm, angle: deg}\n", "[0, 0, 0]", "[0, 90]") + "postures: postures.csv\n");
  const auto hand = load_spec_file(dir_ / "hand.yaml");
  write("postures.csv", "a\n1\n");
  EXPECT_NE(load_spec_file(dir_ / "hand.yaml").content_hash, hand.content_hash);
}

TEST_F(Loader, TasksCollectContactsQualityAndStagesInPipelineOrder) {
  write("object.yaml", R"(kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - {name: top, degree: [1, 1], control_points: [[[0, 0, 10], [0, 10, 10]], [[10, 0, 10], [10, 10, 10]]]}
)");
  write("hand.yaml", kTemplateHand);
  write("task.yaml", R"(kind: task
name: touch
description: touch the block
hand: hand.yaml
object: object.yaml
contacts:
  - {hand: finger.tip, object: top, region: {s: [0.25, 0.75]}}
quality:
  combination: parallel
  criteria:
    - {index: force_closure, parameters: {mu: 0.5, cone_generators: 8}, threshold: 0.2, weight: 0}
stages:
  plan: {samples: 10}
  solve: {sigma: 0.10, order: breadth_first}
  optimize:
)");
  const auto loaded = load_spec_file(dir_ / "task.yaml");
  EXPECT_EQ(kind_of(loaded.spec), "task");
  const auto& t = std::get<TaskSpec>(loaded.spec);
  EXPECT_EQ(t.description, "touch the block");
  ASSERT_EQ(t.contacts.size(), 1u);
  EXPECT_EQ(t.contacts[0].name(), "finger.tip~top");
  EXPECT_EQ(t.contacts[0].object_s, (Range{0.25, 0.75}));
  EXPECT_EQ(t.contacts[0].object_t, (Range{0.0, 1.0}));
  EXPECT_EQ(t.quality.combination, QualitySpec::Combination::kParallel);
  ASSERT_EQ(t.quality.criteria.size(), 1u);
  EXPECT_EQ(t.quality.criteria[0].parameters.at("mu"), 0.5);
  EXPECT_EQ(t.quality.criteria[0].weight, 0.0);
  ASSERT_EQ(t.stages.size(), 3u);
  EXPECT_EQ(t.stages[0].name, "solve");
  EXPECT_EQ(t.stages[1].name, "optimize");
  EXPECT_EQ(t.stages[2].name, "plan");
  EXPECT_EQ(t.stage("solve")->parameters.at("sigma"), "0.1");  // canonical number text
  EXPECT_EQ(t.stage("solve")->parameters.at("order"), "breadth_first");
  EXPECT_TRUE(t.stage("optimize")->parameters.empty());
  EXPECT_EQ(t.stage("comply"), nullptr);
}

TEST_F(Loader, ARegionGivesOnlyTheParametersTheObjectPatchHas) {
  // A curve [0, N] runs along t (its v), so s would restrict nothing; a point has neither. A
  // curve [M, 0] takes s, a surface both.
  write("object.yaml", R"(kind: object
name: rod
units: {length: mm, angle: deg}
patches:
  - {name: along_v, degree: [0, 1], control_points: [[[0, 0, 10], [0, 10, 10]]]}
  - {name: along_u, degree: [1, 0], control_points: [[[0, 0, 10]], [[10, 0, 10]]]}
  - {name: tip, degree: [0, 0], control_points: [[[0, 0, 10]]]}
)");
  write("hand.yaml", kTemplateHand);
  const auto task = [&](const std::string& contact) {
    write("task.yaml", "kind: task\nname: touch\nhand: hand.yaml\nobject: object.yaml\ncontacts:\n  - " + contact + "\n");
  };
  task("{hand: finger.tip, object: along_v, region: {s: [0, 0.5]}}");
  auto e = error_of("task.yaml");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->message(), "region s restricts nothing: patch 'along_v' of object 'rod' is a curve (degree [0, 1]) with one parameter, t: remove s");
  EXPECT_EQ(e->where().column, 50);  // at the key
  task("{hand: finger.tip, object: tip, region: {t: [0, 0.5]}}");
  e = error_of("task.yaml");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->message(), "region t restricts nothing: patch 'tip' of object 'rod' is a point (degree [0, 0]), with no parameters: remove the region");
  task("{hand: finger.tip, object: along_v, region: {t: [0, 0.5]}}");
  EXPECT_EQ(load_as<TaskSpec>("task.yaml").contacts.at(0).object_t, (Range{0.0, 0.5}));
  task("{hand: finger.tip, object: along_u, region: {s: [0.5, 1]}}");
  EXPECT_EQ(load_as<TaskSpec>("task.yaml").contacts.at(0).object_s, (Range{0.5, 1.0}));
}

TEST_F(Loader, AFileHoldsOneDocument) {
  // yaml-cpp reads a stream's first document: the others were dropped without a word, even an
  // invalid one. A leading `---` and a trailing `...` still frame the one document.
  write("leading.yaml", std::string("---\n") + kPointBlock);
  write("trailing.yaml", std::string(kPointBlock) + "...\n");
  write("framed.yaml", std::string("--- # the block\n") + kPointBlock + "...\n# nothing after the end\n");
  for (const char* f : {"leading.yaml", "trailing.yaml", "framed.yaml"}) EXPECT_EQ(load_as<ObjectSpec>(f).name, "block") << f;
  const std::string second = "a spec file holds one document; a second one starts here (split it into its own file)";
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"second.yaml", std::string(kPointBlock) + "---\nkind: object\nname: other\n", ":6:1: error: " + second},
      {"invalid_second.yaml", std::string(kPointBlock) + "--- {unclosed: [\n", ":6:1: error: " + second},
      {"after_end.yaml", std::string(kPointBlock) + "...\nname: other\n", ":7:1: error: " + second},
      {"empty_second.yaml", std::string(kPointBlock) + "---\n",
       ":6:1: error: a spec file holds one document; a second, empty one starts here (remove this '---')"},
  };
  for (const auto& [rel, text, expected] : cases) {
    write(rel, text);
    for (const LoadOptions& options : {LoadOptions{}, going_on()}) {
      const auto e = error_of(rel, options);
      ASSERT_TRUE(e) << rel;
      EXPECT_EQ(e->report(), (dir_ / rel).string() + expected) << rel;
    }
  }
}

TEST_F(Loader, ASeedIsAnyUnsigned32BitNumber) {
  // The command line's --seed takes 0 to 4294967295 and manifest.json records it: a spec must
  // be able to give that seed back. The stages read the seed's text as a decimal number.
  write("hand.yaml", kTemplateHand);
  write("object.yaml", kPointBlock);
  const auto task = [&](const std::string& stages) {
    return "kind: task\nname: t\nhand: hand.yaml\nobject: object.yaml\ncontacts:\n  - {hand: finger.tip, object: top}\n"
           "stages:\n" + stages;
  };
  write("max.yaml", task("  solve: {seed: 4294967295}\n  plan: {seed: 4294967295}\n"));
  const auto max = load_as<TaskSpec>("max.yaml");
  EXPECT_EQ(max.stage("solve")->parameters.at("seed"), "4294967295");
  EXPECT_EQ(max.stage("plan")->parameters.at("seed"), "4294967295");
  EXPECT_EQ(max.stage("plan")->plan->seed, 4294967295u);
  write("round.yaml", task("  solve: {seed: 1000000000}\n  plan: {seed: 0}\n"));
  const auto round = load_as<TaskSpec>("round.yaml");
  EXPECT_EQ(round.stage("solve")->parameters.at("seed"), "1000000000");  // not "1e+09", which reads back as 1
  EXPECT_EQ(round.stage("plan")->plan->seed, 0u);
  // As --seed takes it: decimal digits, so not 1e3, 1.0, +7 or the string "7", which are numbers elsewhere.
  for (const char* bad : {"4294967296", "-1", "1.5", "1e10", "1e3", "1.0", "+7"}) {
    write("bad.yaml", task(std::string("  solve: {seed: ") + bad + "}\n"));
    const auto e = error_of("bad.yaml");
    ASSERT_TRUE(e) << bad;
    EXPECT_EQ(e->report(),
              (dir_ / "bad.yaml").string() + ":8:17: error: seed must be a whole number from 0 to 4294967295 in decimal, not '" + bad + "'");
  }
  write("quoted.yaml", task("  plan: {seed: \"7\"}\n"));
  const auto e = error_of("quoted.yaml");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->report(),
            (dir_ / "quoted.yaml").string() + ":8:16: error: seed must be a whole number from 0 to 4294967295 in decimal, not the string \"7\"");
}

TEST_F(Loader, AReferenceNamingADirectoryIsNotAMisspeltFile) {
  // "cannot find 'hands' (did you mean 'hands'?)": the hint named the directory that was written.
  write("hands/h.yaml", kTemplateHand);
  write("objects/block.yaml", kPointBlock);
  write("task.yaml", "kind: task\nname: t\nhand: hands\nobject: objects/block.yaml\ncontacts:\n  - {hand: finger.tip, object: top}\n");
  auto e = error_of("task.yaml");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->report(), (dir_ / "task.yaml").string() + ":3:7: error: 'hands' is a directory (" + (dir_ / "hands").string() + "), not a file");
  // Absolute: "no such file '/x/meshes' (did you mean '/x/meshes'?)".
  write("object.yaml", std::string(kPointBlock) + "collision:\n  - {mesh: " + (dir_ / "objects").string() + "}\n");
  e = error_of("object.yaml");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->report(), (dir_ / "object.yaml").string() + ":7:12: error: '" + (dir_ / "objects").string() + "' is a directory, not a file");
  // A file is not a directory: no directory is offered for a misspelt file name ('grips' for
  // 'grip'), going on after errors too.
  fs::create_directories(dir_ / "grips");
  write("task2.yaml", "kind: task\nname: t\nhand: grip\nobject: objects/block.yaml\ncontacts:\n  - {hand: finger.tip, object: top}\n");
  e = error_of("task2.yaml", going_on());
  ASSERT_TRUE(e);
  EXPECT_EQ(e->report(), (dir_ / "task2.yaml").string() + ":3:7: error: cannot find 'grip' in " + dir_.string() +
                             " or its ancestors (-I DIR searches another directory too)");
}

TEST_F(Loader, MissingTopLevelFileIsASpecError) {
  try {
    load_spec_file(dir_ / "nope.yaml");
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_EQ(e.message(), "no such file");
    EXPECT_EQ(e.where().line, 0);
  }
}

}  // namespace
