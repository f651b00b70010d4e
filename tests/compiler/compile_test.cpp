// The compiled equations against forward kinematics: random SA hand configurations satisfy the
// hand equations, planted objects satisfy the contact equations, in both forms and after
// loop-closure elimination; the predicted dimension matches the Jacobian's rank.
#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/compiler/ir_text.h"
#include "taskgrasp/compiler/transforms.h"
#include "taskgrasp/runtime/compiled_task.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace taskgrasp {
namespace {

using compiler::CompileOptions;
using compiler::Configuration;

const std::vector<std::string> kAllTips = {"index.tip", "thumb.tip", "middle.tip", "ring.tip", "palm.center"};

TEST(Compile, HandEquationsHoldAtRandomConfigurations) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  for (unsigned seed = 1; seed <= 25; ++seed) {
    Configuration cfg;
    const auto task = testing::planted_task(hand, kAllTips, compiler::random_angles(hand, seed), cfg);
    const auto built = compiler::build_system(task, CompileOptions{}, &cfg);
    ASSERT_TRUE(built.point);
    for (const auto& e : built.system.equations) {
      const double r = std::abs(e.residual(*built.point));
      EXPECT_LT(r, 1e-9) << "seed " << seed << ": " << e.tag << " residual " << r;
    }
  }
}

TEST(Compile, ResidualsDetectAWrongConfiguration) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  Configuration cfg;
  const auto task = testing::planted_task(hand, {"index.tip", "thumb.tip"}, compiler::random_angles(hand, 7), cfg);
  Configuration wrong = cfg;
  wrong.object_position_mm += Eigen::Vector3d(0.5, 0, 0);
  const auto built = compiler::build_system(task, CompileOptions{}, &wrong);
  EXPECT_GT(compiler::max_residual(built.system, *built.point), 0.4);
}

TEST(Compile, CanonicalAndEliminatedFormsHoldToo) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  for (unsigned seed = 100; seed < 110; ++seed) {
    Configuration cfg;
    const auto task = testing::planted_task(hand, {"index.tip", "thumb.tip", "middle.tip"}, compiler::random_angles(hand, seed), cfg);
    const auto built = compiler::build_system(task, CompileOptions{}, &cfg);
    const auto canonical = compiler::to_canonical(built.system);
    const auto xc = compiler::extend_point(built.system, *built.point, canonical);
    EXPECT_LT(compiler::max_residual(canonical, xc), 1e-9);
    for (const auto& e : canonical.equations)
      if (e.kind == compiler::Equation::Kind::kPolynomial) {
        EXPECT_LE(e.poly.degree(), 1) << e.tag;
      }
    const auto eliminated = compiler::eliminate_positions(built.system);
    EXPECT_EQ(eliminated.index_of("object.r.x"), -1);
    EXPECT_EQ(eliminated.index_of("index.distal.r.x"), -1);
    const auto xe = compiler::extend_point(built.system, *built.point, eliminated);
    EXPECT_LT(compiler::max_residual(eliminated, xe), 1e-9);
    EXPECT_EQ(eliminated.predicted_dimension(), built.system.predicted_dimension());
  }
}

TEST(Compile, PredictedDimensionMatchesJacobianRank) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  const std::vector<std::vector<std::string>> cases = {
      {"index.tip", "thumb.tip"}, {"middle.tip", "thumb.tip", "palm.center"}, {"index.tip", "middle.tip", "thumb.tip", "palm.center"}};
  for (const auto& patches : cases) {
    Configuration cfg;
    const auto task = testing::planted_task(hand, patches, compiler::random_angles(hand, 42), cfg);
    const auto built = compiler::build_system(task, CompileOptions{}, &cfg);
    EXPECT_EQ(compiler::numerical_dimension(built.system, *built.point), built.system.predicted_dimension())
        << patches.size() << " contacts";
  }
}

TEST(Compile, TwoFingertipSystemHasTheExpectedSize) {
  // index (U,R,R) + thumb (R,U,R,R), both with coupled distal joints, 2 surface contacts:
  // 8 links x 12, 9 limited angles x 7, 4 coupled angles x 11, 2 contacts x 24 variables.
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  Configuration cfg;
  const auto task = testing::planted_task(hand, {"index.tip", "thumb.tip"}, compiler::random_angles(hand, 1), cfg);
  const auto s = compiler::build_system(task, CompileOptions{}).system;
  EXPECT_EQ(s.nv(), 96 + 63 + 44 + 48);
  EXPECT_EQ(s.ne(), 48 + 38 + 63 + 48 + 52);
  EXPECT_EQ(s.predicted_dimension(), 11);  // 7 independent joint angles + 6 object dof - 2 contacts
}

TEST(Compile, IrRoundTripsExactly) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  Configuration cfg;
  const auto task = testing::planted_task(hand, kAllTips, compiler::random_angles(hand, 3), cfg);
  CompileOptions o;
  o.tool_version = "test";
  o.spec_hash = "abc";
  const auto s = compiler::build_system(task, o).system;
  for (const auto& sys : {s, compiler::to_canonical(s), compiler::eliminate_positions(s)}) {
    const std::string text = compiler::print_system(sys);
    const auto back = compiler::parse_system(text);
    EXPECT_TRUE(back == sys);
    EXPECT_EQ(compiler::print_system(back), text);
  }
}

TEST(Compile, IrQuotesATaskNameThatIsNotPlain) {
  // A task's name is any text without control characters: the header quotes it unless it is
  // letters, digits, '_', '.' and '-', and the parser reads both forms back.
  const std::string body = "form original\nredundant 0\nvar a [0, 1]\n";
  const std::string quoted = "taskgrasp-eqs 1\ntool t\nspec s\ntask \"my \\\"task\\\": v2 # draft \\\\ x\"\n" + body;
  const auto s = compiler::parse_system(quoted, "x.eqs");
  EXPECT_EQ(s.task, "my \"task\": v2 # draft \\ x");
  EXPECT_EQ(compiler::print_system(s), quoted);
  const std::string plain = "taskgrasp-eqs 1\ntool t\nspec s\ntask scalpel.upholding\n" + body;
  EXPECT_EQ(compiler::parse_system(plain, "x.eqs").task, "scalpel.upholding");
  EXPECT_EQ(compiler::print_system(compiler::parse_system(plain, "x.eqs")), plain);
  EXPECT_EQ(compiler::quoted_task_name("a b"), "\"a b\"");
  try {
    compiler::parse_system("taskgrasp-eqs 1\ntool t\nspec s\ntask \"open\n" + body, "x.eqs");
    FAIL() << "no error";
  } catch (const grammar::SpecError& e) {
    EXPECT_EQ(e.where().line, 4);
    EXPECT_EQ(e.message(), "the task name's closing '\"' is missing");
  }
}

TEST(Compile, IrParserReportsLocations) {
  try {
    compiler::parse_system("taskgrasp-eqs 1\nvar a [0, 1]\neq t @1: a + b = 0\n", "x.eqs");
    FAIL() << "no error";
  } catch (const grammar::SpecError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.message(), "unknown variable 'b'");
  }
}

TEST(Compile, IrParserRefusesValuesThePrinterNeverWrites) {
  const std::string head = "taskgrasp-eqs 1\ntool t\nspec s\ntask x\nform original\n";
  const auto error_of = [](const std::string& text) {
    try {
      compiler::parse_system(text, "x.eqs");
    } catch (const grammar::SpecError& e) {
      return std::to_string(e.where().line) + ": " + e.message();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of(head + "redundant 0\nvar a [0, 1]\n"), "no error");
  EXPECT_EQ(error_of(head + "redundant 99999999999999999999\n"), "6: the redundant count must be a whole number in [0, 1e+09]");
  EXPECT_EQ(error_of(head + "redundant -1\n"), "6: the redundant count must be a whole number in [0, 1e+09]");
  EXPECT_EQ(error_of(head + "redundant 0\nvar a [1, -1]\n"), "7: variable 'a' has an empty range (1 > -1)");
  EXPECT_EQ(error_of(head + "redundant 0\nvar a [0, 1]\neq t @1: a = 0\neq t @1: a - 1 = 0\n"), "9: duplicate equation tag 't'");
  EXPECT_EQ(error_of(head + "redundant 0\nvar a [0, 1]\neq t @1: a^1e300 = 0\n"),
            "8: the exponent in 'a^1e300' must be a whole number in [1, 64]");
  EXPECT_EQ(error_of("taskgrasp-eqs 1\ntool t\nspec s\nform original\nredundant 0\n"), "1: the header has no 'task' line");
}

TEST(Compile, IrParserTellsTheColumnOfTheMistake) {
  // The error is at the token in error, not at the start of what holds it: a reviewer who
  // edits a system.eqs by hand is sent to the word to fix.
  const std::string head = "taskgrasp-eqs 1\ntool t\nspec s\ntask x\nform original\nredundant 0\nvar a.x [0, 1]\nvar b [0, 1]\n";
  const auto where_of = [&](const std::string& line) {
    try {
      compiler::parse_system(head + line + "\n", "x.eqs");
    } catch (const grammar::SpecError& e) {
      return std::to_string(e.where().line) + ":" + std::to_string(e.where().column) + ": " + e.message();
    }
    return std::string("no error");
  };
  EXPECT_EQ(where_of("eq t @1: a.x^2 + b - a.zz = 0"), "9:22: unknown variable 'a.zz'");
  EXPECT_EQ(where_of("eq t @1: a.x^2 + b * a.x = 0"), "9:20: expected '+' or '-' between terms, got '*'");
  EXPECT_EQ(where_of("eq t @1: a.x^2.5 + b = 0"), "9:14: the exponent in 'a.x^2.5' must be a whole number in [1, 64]");
  EXPECT_EQ(where_of("eq t @1: b - 1e-400 = 0"), "9:14: the number '1e-400' is out of the range of a double");
  EXPECT_EQ(where_of("eq t @1: 2*b + -3*a.zz = 0"), "9:19: unknown variable 'a.zz'");
  EXPECT_EQ(where_of("eq t @1: b + = 0"), "9:12: polynomial ends with an operator");
  EXPECT_EQ(where_of("var c [-4.3, -4.3x]"), "9:14: expected a number, got '-4.3x'");
  EXPECT_EQ(where_of("var b [0, 1]"), "9:5: duplicate variable 'b'");
  EXPECT_EQ(where_of("sq t @1: b = a.y^2"), "9:14: unknown variable 'a.y'");
  EXPECT_EQ(where_of("mul t @1: b = a.x * c"), "9:21: unknown variable 'c'");
  EXPECT_EQ(where_of("bern t @1: b = B(a.x; 2.5; 0 0.5 1)"), "9:23: a Bernstein degree must be a whole number in [0, 64]");
}

TEST(Compile, IrParserRefusesTextAfterALinesEnd) {
  // A damaged line is an error, never read as if the damage were not there: every kind of
  // line ends where the printer ends it.
  const std::string head = "taskgrasp-eqs 1\ntool t\nspec s\ntask x\n";
  const std::string body = "form original\nredundant 0\nvar a [-1, 1]\n";
  const auto error_of = [](const std::string& text) {
    try {
      compiler::parse_system(text, "x.eqs");
    } catch (const grammar::SpecError& e) {
      return std::to_string(e.where().line) + ":" + std::to_string(e.where().column) + ": " + e.message();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of(head + body), "no error");
  for (const std::string damage : {" garbage", "]", "0", ";", ")", ":"}) {
    EXPECT_EQ(error_of(head + "form original\nredundant 0\nvar a [-1, 1]" + damage + "\n"),
              "7:" + std::to_string(14 + (damage[0] == ' ')) + ": unexpected text at end of line")
        << damage;
  }
  EXPECT_EQ(error_of(head + "form original junk\nredundant 0\n"), "5:15: unexpected text at end of line");
  EXPECT_EQ(error_of(head + "form original\nredundant 9 junk\n"), "6:13: unexpected text at end of line");
  EXPECT_EQ(error_of("taskgrasp-eqs 1\ntool t x\nspec s\ntask x\n" + body), "2:8: unexpected text at end of line");
  EXPECT_EQ(error_of(head + body + "sq t @1: a = a^2 x\n"), "8:18: unexpected text at end of line");
}

TEST(Compile, IrParserReadsCommentsAnywhereAndCrlfLines) {
  const std::string text = "taskgrasp-eqs 1\ntool t\nspec s\ntask x\nform original\nredundant 0\nvar a [-1, 1]\neq t @1: a^2 - 1 = 0\n";
  const auto s = compiler::parse_system(text, "x.eqs");
  EXPECT_TRUE(compiler::parse_system("# reviewed by A.\n\n" + text, "x.eqs") == s);
  std::string crlf;
  for (const char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_TRUE(compiler::parse_system(crlf, "x.eqs") == s);
}

}  // namespace
}  // namespace taskgrasp

namespace taskgrasp {
namespace {

TEST(Compile, UrdfAndYamlHandsCompileToTheSameEquations) {
  const auto yaml = testing::load_hand("specs/hands/sah.yaml");
  const auto urdf = std::get<grammar::HandSpec>(
      grammar::load_spec_file(testing::source_path("specs/hands/sah_urdf.yaml"), runtime::default_load_options()).spec);
  compiler::Configuration cfg;
  const auto angles = compiler::random_angles(yaml, 11);
  const auto ty = testing::planted_task(yaml, kAllTips, angles, cfg);
  auto tu = ty;
  tu.hand = urdf;
  const auto sy = compiler::build_system(ty, {}).system;
  const auto su = compiler::build_system(tu, {}).system;
  ASSERT_EQ(sy.nv(), su.nv());
  ASSERT_EQ(sy.ne(), su.ne());
  // Same names, same equation tags, coefficients equal up to rounding of the URDF's rpy angles.
  for (int i = 0; i < sy.nv(); ++i) {
    EXPECT_EQ(sy.variables[i].name, su.variables[i].name);
    EXPECT_NEAR(sy.variables[i].range.lo, su.variables[i].range.lo, 1e-9);
    EXPECT_NEAR(sy.variables[i].range.hi, su.variables[i].range.hi, 1e-9);
  }
  for (int k = 0; k < sy.ne(); ++k) {
    const auto& a = sy.equations[k];
    const auto& b = su.equations[k];
    ASSERT_EQ(a.tag, b.tag);
    if (a.kind != compiler::Equation::Kind::kPolynomial) continue;
    auto diff = a.poly - b.poly;
    for (const auto& [m, c] : diff.terms()) EXPECT_NEAR(c, 0.0, 1e-9) << a.tag;
  }
}

}  // namespace
}  // namespace taskgrasp

#include "taskgrasp/compiler/configuration.h"

namespace taskgrasp {
namespace {

TEST(Configuration, RecoversAnglesObjectPoseAndParametersFromAPoint) {
  const auto hand = testing::load_hand("specs/hands/sah.yaml");
  for (unsigned seed = 200; seed < 220; ++seed) {
    compiler::Configuration cfg;
    const auto task = testing::planted_task(hand, kAllTips, compiler::random_angles(hand, seed), cfg);
    const auto built = compiler::build_system(task, {}, &cfg);
    const auto back = compiler::configuration_from_point(task, built.system, *built.point);
    for (const auto& [name, q] : cfg.angles) EXPECT_NEAR(back.angles.at(name), q, 1e-9) << name;
    EXPECT_LT((back.object_position_mm - cfg.object_position_mm).norm(), 1e-9);
    // The same from the eliminated system (object position from the first contact).
    const auto elim = compiler::eliminate_positions(built.system);
    const auto xe = compiler::extend_point(built.system, *built.point, elim);
    const auto back2 = compiler::configuration_from_point(task, elim, xe);
    EXPECT_LT((back2.object_position_mm - cfg.object_position_mm).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace taskgrasp
