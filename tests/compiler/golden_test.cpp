// Golden IR files for the shipped tasks: a change in generated equations shows up as a diff of
// tests/golden/<task>.eqs in review, and one in a planner configuration as a diff of
// tests/golden/approach.<task>.planner.yaml. Regenerate with TASKGRASP_UPDATE_GOLDEN=1 after checking
// that the change is intended.
#include "taskgrasp/compiler/ir_text.h"
#include "taskgrasp/compiler/planner_config.h"
#include "taskgrasp/compiler/transforms.h"
#include "taskgrasp/runtime/compiled_task.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace taskgrasp {
namespace {

const char* kTasks[] = {"scalpel/upholding", "scalpel/handling",     "scalpel/incision", "teapot/lid_lifting", "teapot/service",
                        "teapot/transportation", "guitar/tuning",   "guitar/playing",   "guitar/holding"};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Golden : public ::testing::TestWithParam<const char*> {};

TEST_P(Golden, OriginalAndCanonicalSystemsMatchTheGoldenFiles) {
  const std::string task = GetParam();
  const auto compiled = runtime::compile_task_file(testing::source_path("specs/tasks/" + task + ".yaml"), runtime::default_load_options());
  std::string stem = task;
  std::replace(stem.begin(), stem.end(), '/', '.');
  for (const auto& [suffix, sys] : {std::pair{".eqs", &compiled.original}, std::pair{".canonical.eqs", &compiled.canonical}}) {
    compiler::System pinned = *sys;
    pinned.tool_version = "golden";  // the tool version is provenance, not content
    const std::string text = compiler::print_system(pinned);
    const std::string path = testing::source_path("tests/golden/" + stem + suffix);
    if (std::getenv("TASKGRASP_UPDATE_GOLDEN")) {
      std::ofstream(path) << text;
      continue;
    }
    EXPECT_EQ(text, slurp(path)) << "generated equations differ from " << path
                                 << "; review the change, then regenerate with TASKGRASP_UPDATE_GOLDEN=1";
    EXPECT_TRUE(compiler::parse_system(text) == pinned);
  }
}

// The stage configurations (planner.yaml): of the approach tasks (thesis ch.7), where a change
// in the arm, the scene, the plan block or its defaults shows up as a diff of
// tests/golden/<task>.planner.yaml, and of a grasp task, with its solve and quality blocks.
TEST(GoldenPlanner, ApproachConfigurationsMatchTheGoldenFiles) {
  for (const std::string task : {"approach/can_on_table", "approach/cans_on_desk", "approach/can_in_box", "approach/cans_on_shelf",
                                 "approach/t_shape", "approach/sphere", "scalpel/upholding"}) {
    const auto compiled = runtime::compile_task_file(testing::source_path("specs/tasks/" + task + ".yaml"), runtime::default_load_options());
    // As written into <source>/out/x: the files it names are relative to that, the same on every checkout.
    const std::string text = compiler::planner_yaml(compiled.task(), "golden", testing::source_path("out/x"), compiler::stage_settings(compiled.task()));
    std::string stem = task;
    stem[stem.find('/')] = '.';
    const std::string path = testing::source_path("tests/golden/" + stem + ".planner.yaml");
    if (std::getenv("TASKGRASP_UPDATE_GOLDEN")) {
      std::ofstream(path) << text;
      continue;
    }
    EXPECT_EQ(text, slurp(path)) << "the stage configuration differs from " << path
                                 << "; review the change, then regenerate with TASKGRASP_UPDATE_GOLDEN=1";
  }
}

// A name or a path with a quote or a backslash in it, a path with a control character: planner.yaml
// still parses as YAML, and gives them back as written (a probe: `task: "say "hi""`).
TEST(GoldenPlanner, NamesAndPathsWithQuotesAndBackslashesReadBack) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("taskgrasp_quote_test_" + std::to_string(::getpid()));
  const fs::path odd = dir / "a \"quoted\" \\ dir\t";  // a tab: a control character, legal in a path
  fs::remove_all(dir);
  fs::create_directories(odd);
  fs::create_directories(dir / "out");
  fs::copy(testing::source_path("specs"), odd / "specs", fs::copy_options::recursive);
  std::string text = slurp(testing::source_path("specs/tasks/approach/can_in_box.yaml"));
  const std::string name = "say \"hi\" \\ C:\\dir";  // a name has no control characters
  const std::size_t at = text.find("\nname: ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at + 7, text.find('\n', at + 1) - at - 7, "\"say \\\"hi\\\" \\\\ C:\\\\dir\"");
  const fs::path task_file = odd / "specs/tasks/approach/quoted.yaml";
  std::ofstream(task_file) << text;
  const auto compiled = runtime::compile_task_file(task_file, runtime::default_load_options());
  ASSERT_EQ(compiled.task().name, name);
  const std::string yaml = compiler::planner_yaml(compiled.task(), "golden", dir / "out", compiler::stage_settings(compiled.task()));
  YAML::Node doc;
  ASSERT_NO_THROW(doc = YAML::Load(yaml)) << yaml;
  EXPECT_EQ(doc["task"].as<std::string>(), name);
  const std::string urdf = doc["arm"]["urdf"].as<std::string>();
  EXPECT_EQ(urdf, "../a \"quoted\" \\ dir\t/specs/arms/tx90.urdf");
  EXPECT_TRUE(fs::is_regular_file(dir / "out" / urdf)) << urdf;
  EXPECT_NE(yaml.find("dir\\x09/specs/arms/tx90.urdf\""), std::string::npos) << "the tab as \\x09";
  fs::remove_all(dir);
}

TEST_P(Golden, CompilingTwiceGivesTheSameText) {
  const std::string path = testing::source_path(std::string("specs/tasks/") + GetParam() + ".yaml");
  const auto a = runtime::compile_task_file(path, runtime::default_load_options());
  const auto b = runtime::compile_task_file(path, runtime::default_load_options());
  EXPECT_EQ(compiler::print_system(a.canonical), compiler::print_system(b.canonical));
  EXPECT_EQ(compiler::planner_yaml(a.task(), a.loaded.content_hash, "out/x", compiler::stage_settings(a.task())),
            compiler::planner_yaml(b.task(), b.loaded.content_hash, "out/x", compiler::stage_settings(b.task())));
}

INSTANTIATE_TEST_SUITE_P(ThesisTable32, Golden, ::testing::ValuesIn(kTasks), [](const auto& test_info) {
  std::string n = test_info.param;
  std::replace(n.begin(), n.end(), '/', '_');
  return n;
});

}  // namespace
}  // namespace taskgrasp
