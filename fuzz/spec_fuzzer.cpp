// libFuzzer target: arbitrary bytes as a spec document. The loader must either load it or throw
// SpecError; any other exception escaping, a crash, a sanitizer report, a hang or runaway memory
// is a finding.
//
// The text stands for a file in fuzz/virtual/ (which does not exist); references resolve through
// the -I directories specs/ and tests/bad_input/, so seeds taken from there (fuzz/run.sh) reach
// real hands and objects and the fuzzer explores tasks, not just reference errors. The load goes
// on after errors, as the CLI's does, so the paths that leave items out are explored too.
#include "taskgrasp/grammar/loader.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace {

const taskgrasp::grammar::LoadOptions& options() {
  static const taskgrasp::grammar::LoadOptions o = [] {
    taskgrasp::grammar::LoadOptions x;
    const std::filesystem::path root = TASKGRASP_SOURCE_DIR;
    x.include_dirs = {root / "specs", root / "tests" / "bad_input"};
    x.max_errors = 20;
    return x;
  }();
  return o;
}

const std::filesystem::path& virtual_path() {
  static const std::filesystem::path p = std::filesystem::path(TASKGRASP_SOURCE_DIR) / "fuzz" / "virtual" / "spec.yaml";
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)taskgrasp::grammar::load_spec_text(text, virtual_path(), options());
  } catch (const taskgrasp::grammar::SpecError& e) {
    // Bad input, reported properly: the expected outcome for most inputs.
    (void)e.report();
  }
  return 0;
}
