// The bad-input corpus (tests/bad_input/): every case must fail to load with exactly the first
// error line listed in tests/bad_input/expected.txt - the same file, line, column and message -
// and, in a load that goes on after errors, with that error alone.
#include "taskgrasp/grammar/loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using taskgrasp::grammar::load_spec_file;
using taskgrasp::grammar::SpecError;

namespace {

const fs::path& corpus_dir() {
  static const fs::path dir = fs::canonical(fs::path(TASKGRASP_SOURCE_DIR) / "tests" / "bad_input");
  return dir;
}

struct Case {
  std::string file;        // relative to tests/bad_input
  std::string error_file;  // where the error is expected (usually == file)
  int line = 0;
  int column = 0;
  std::string message;     // with {dir} replaced
};

// For test names and messages: the case's file, not the bytes of the struct.
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size()) s.replace(p, from.size(), to);
  return s;
}

// "<file>|[<other file>:]<line>:<col>|<message>"
std::vector<Case> read_cases() {
  std::vector<Case> cases;
  std::ifstream in(corpus_dir() / "expected.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto bar1 = line.find('|');
    const auto bar2 = line.find('|', bar1 + 1);
    if (bar1 == std::string::npos || bar2 == std::string::npos) {
      ADD_FAILURE() << "malformed line in expected.txt: " << line;
      continue;
    }
    Case c;
    c.file = line.substr(0, bar1);
    std::string loc = line.substr(bar1 + 1, bar2 - bar1 - 1);
    c.message = replace_all(line.substr(bar2 + 1), "{dir}", taskgrasp::grammar::display_path(corpus_dir().string()));  // as messages show it
    const auto colon2 = loc.rfind(':');
    const auto colon1 = colon2 == std::string::npos ? std::string::npos : loc.rfind(':', colon2 - 1);
    if (colon2 == std::string::npos) {
      ADD_FAILURE() << "malformed location in expected.txt: " << line;
      continue;
    }
    c.column = std::stoi(loc.substr(colon2 + 1));
    if (colon1 == std::string::npos) {
      c.line = std::stoi(loc.substr(0, colon2));
      c.error_file = c.file;
    } else {
      c.line = std::stoi(loc.substr(colon1 + 1, colon2 - colon1 - 1));
      c.error_file = loc.substr(0, colon1);
    }
    cases.push_back(c);
  }
  return cases;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = read_cases();
  return all;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

class BadInput : public testing::TestWithParam<Case> {};

TEST_P(BadInput, FailsWithTheExpectedFirstError) {
  const Case& c = GetParam();
  const fs::path path = corpus_dir() / c.file;
  ASSERT_TRUE(fs::is_regular_file(path)) << path;
  try {
    load_spec_file(path);
    FAIL() << c.file << " loaded without error; expected " << c.line << ":" << c.column << ": " << c.message;
  } catch (const SpecError& e) {
    EXPECT_TRUE(ends_with(e.where().file, "/" + c.error_file)) << "error in " << e.where().file << ", expected "
                                                                << c.error_file << "\n" << e.report();
    EXPECT_EQ(e.where().line, c.line) << e.report();
    EXPECT_EQ(e.where().column, c.column) << e.report();
    EXPECT_EQ(e.message(), c.message) << e.report();
    // The first line of the report is the compiler-style error line.
    const std::string report = e.report();
    EXPECT_EQ(report.substr(0, report.find('\n')), e.where().str() + ": error: " + e.message());
    EXPECT_EQ(std::string(e.what()), e.where().str() + ": error: " + e.message());
  } catch (const std::exception& e) {
    FAIL() << c.file << " threw a non-SpecError exception: " << e.what();
  }
}

TEST_P(BadInput, GoingOnAfterErrorsFindsTheSameErrorAndNoOther) {
  // What the CLI does (max_errors > 1): each case holds one mistake, so going on must report
  // that one, with the same chain, and nothing that only follows from it.
  const Case& c = GetParam();
  taskgrasp::grammar::LoadOptions going_on;
  going_on.max_errors = 20;
  std::string first;
  try {
    load_spec_file(corpus_dir() / c.file);
  } catch (const SpecError& e) {
    first = e.report();
  }
  try {
    load_spec_file(corpus_dir() / c.file, going_on);
    FAIL() << c.file << " loaded without error";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.report(), first);
    EXPECT_TRUE(e.more().empty()) << e.report();
  } catch (const std::exception& e) {
    FAIL() << c.file << " threw a non-SpecError exception: " << e.what();
  }
}

std::string case_name(const testing::TestParamInfo<Case>& info) {
  std::string n = info.param.file;
  if (ends_with(n, ".yaml")) n.resize(n.size() - 5);
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(cases()), case_name);

TEST(BadInputCorpus, EveryCaseFileHasExactlyOneExpectation) {
  std::multiset<std::string> listed;
  for (const auto& c : cases()) listed.insert(c.file);
  std::set<std::string> on_disk;
  for (const auto& entry : fs::directory_iterator(corpus_dir()))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") on_disk.insert(entry.path().filename().string());
  for (const auto& f : on_disk) EXPECT_EQ(listed.count(f), 1u) << f << " needs exactly one line in expected.txt";
  for (const auto& f : listed) EXPECT_TRUE(on_disk.count(f)) << "expected.txt lists " << f << ", which does not exist";
  EXPECT_GE(on_disk.size(), 35u);
}

TEST(BadInputCorpus, SupportFilesAreValid) {
  for (const auto& entry : fs::directory_iterator(corpus_dir() / "support")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_spec_file(entry.path())) << entry.path();
  }
}

TEST(BadInputCorpus, IncludedErrorsCarryTheIncludeChain) {
  // The wrong-kind reference is reported where it is written, the cycle inside the other file,
  // with the use: that led there.
  try {
    load_spec_file(corpus_dir() / "include_cycle_a.yaml");
    FAIL();
  } catch (const SpecError& e) {
    ASSERT_EQ(e.chain().size(), 1u) << e.report();
    EXPECT_TRUE(ends_with(e.chain()[0].file, "/include_cycle_a.yaml"));
    EXPECT_EQ(e.chain()[0].line, 2);
    EXPECT_NE(e.report().find("\n  included from " + e.chain()[0].str()), std::string::npos) << e.report();
  }
  // An error in a base document names the `use:` that inherited it.
  try {
    load_spec_file(corpus_dir() / "inherited_error_chain.yaml");
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_TRUE(ends_with(e.where().file, "/support/param_hand.yaml"));
    ASSERT_EQ(e.chain().size(), 1u) << e.report();
    EXPECT_EQ(e.chain()[0], (taskgrasp::grammar::SourceLocation{(corpus_dir() / "inherited_error_chain.yaml").string(), 3, 6}));
  }
}

}  // namespace
