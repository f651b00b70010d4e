// Run directories: all or nothing, never over the user's files, and naming other files
// relative to themselves so that the same run reads the same on every checkout.
#include "taskgrasp/compiler/artefact_path.h"
#include "taskgrasp/runtime/run_directory.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <vector>

namespace taskgrasp {
namespace {
namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() : path(fs::temp_directory_path() / ("tg_run_directory_" + std::to_string(std::random_device{}()))) {
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Commits `out` as a pipeline would: with a manifest.json that lists what it wrote.
void commit_run(runtime::RunDirectory& out) {
  std::string outputs;
  for (const auto& n : out.written()) outputs += (outputs.empty() ? "\"" : ", \"") + n + "\"";
  out.write("manifest.json", "{\"tool\": \"taskgrasp\", \"stages\": [{\"stage\": \"compile\", \"outputs\": [" + outputs + "]}]}");
  out.commit();
}

// Why opening `target` as a run directory is refused; empty if it is not.
std::string refusal(const fs::path& target, bool force) {
  try {
    runtime::RunDirectory out(target, force);
  } catch (const runtime::UsageError& e) {
    return e.what();
  }
  return "";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(ArtefactPath, IsRelativeToTheArtefactsDirectory) {
  EXPECT_EQ(compiler::artefact_path("/repo/specs/arms/tx90.urdf", "/repo/out/box"), "../../specs/arms/tx90.urdf");
  EXPECT_EQ(compiler::artefact_path("/repo/specs/arms/tx90.urdf", "/repo/out/box/"), "../../specs/arms/tx90.urdf");
  EXPECT_EQ(compiler::artefact_path("/repo/out/box/grasp.json", "/repo/out/box"), "grasp.json");
  EXPECT_EQ(compiler::artefact_path("/a/./b/../c.yaml", "/a/x"), "../c.yaml");
}

TEST(ArtefactPath, IsTheSameForTwoCheckoutsInDifferentPlaces) {
  EXPECT_EQ(compiler::artefact_path("/home/a/repo/specs/x.yaml", "/home/a/repo/out/r"),
            compiler::artefact_path("/builds/ci/7/repo/specs/x.yaml", "/builds/ci/7/repo/out/r"));
}

TEST(RunDirectory, ATrailingSeparatorNamesTheSameDirectory) {
  TempDir tmp;
  for (int round = 0; round < 2; ++round) {  // the second replaces the first
    runtime::RunDirectory out((tmp.path / "x").string() + "/", /*force=*/true);
    EXPECT_EQ(out.target(), tmp.path / "x");
    out.write("summary.json", std::to_string(round));
    commit_run(out);
    EXPECT_EQ(slurp(tmp.path / "x/summary.json"), std::to_string(round));
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path), fs::directory_iterator()), 1) << "no staging left behind";
}

TEST(RunDirectory, NamesFilesRelativeToTheTarget) {
  TempDir tmp;
  fs::create_directories(tmp.path / "specs");
  std::ofstream(tmp.path / "specs/t.yaml") << "x";
  const runtime::RunDirectory out(tmp.path / "out/r", false);
  EXPECT_EQ(out.path_to(tmp.path / "specs/t.yaml"), "../../specs/t.yaml");
}

TEST(RunDirectory, AnUncommittedRunLeavesNothingAndKeepsTheEarlierOne) {
  TempDir tmp;
  {
    runtime::RunDirectory out(tmp.path / "r", false);
    out.write("summary.json", "earlier");
    commit_run(out);
  }
  {
    runtime::RunDirectory out(tmp.path / "r", true);
    out.write("summary.json", "later");
  }  // not committed: a failed run
  EXPECT_EQ(slurp(tmp.path / "r/summary.json"), "earlier");
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path), fs::directory_iterator()), 1);
  {
    runtime::RunDirectory out(tmp.path / "a/b/c", false);  // a and b made for it
    out.write("summary.json", "failed");
  }
  EXPECT_FALSE(fs::exists(tmp.path / "a")) << "a failed run leaves the directories it made";
}

TEST(RunDirectory, RefusesTheUsersDirectoriesAndAnEarlierRunWithoutForce) {
  TempDir tmp;
  fs::create_directories(tmp.path / "mine");
  std::ofstream(tmp.path / "mine/notes.txt") << "keep";
  EXPECT_THROW(runtime::RunDirectory(tmp.path / "mine", true), runtime::UsageError);
  EXPECT_EQ(slurp(tmp.path / "mine/notes.txt"), "keep");
  {
    runtime::RunDirectory out(tmp.path / "r", false);
    out.write("summary.json", "{}");
    commit_run(out);
  }
  EXPECT_THROW(runtime::RunDirectory(tmp.path / "r", false), runtime::UsageError);
  EXPECT_THROW(runtime::RunDirectory("/", true), runtime::UsageError);
}

TEST(RunDirectory, ForceNeverRemovesAFileTheUserAddedToARun) {
  TempDir tmp;
  {
    runtime::RunDirectory out(tmp.path / "r", false);
    out.write("path.json", "{}");
    commit_run(out);
  }
  std::ofstream(tmp.path / "r/notes.txt") << "mine";
  EXPECT_EQ(refusal(tmp.path / "r", true), (tmp.path / "r").string() +
                                              " holds files taskgrasp did not write (notes.txt); move them away or choose another "
                                              "output directory");
  EXPECT_EQ(slurp(tmp.path / "r/notes.txt"), "mine");
  fs::remove(tmp.path / "r/notes.txt");
  EXPECT_NO_THROW(runtime::RunDirectory(tmp.path / "r", true));  // its own artefacts only: replaceable
}

TEST(RunDirectory, OnlyAManifestOfTaskgraspsMakesARunAndOnlyItsFilesAreReplaced) {
  // A manifest.json of the user's own is not a run; nor does a taskgrasp manifest make a file
  // it does not list (the user's own system.eqs) replaceable.
  TempDir tmp;
  fs::create_directories(tmp.path / "mine");
  std::ofstream(tmp.path / "mine/manifest.json") << "{\"name\": \"other\"}";
  EXPECT_EQ(refusal(tmp.path / "mine", true), (tmp.path / "mine").string() +
                                                 " is not empty and is not a taskgrasp run directory (it has no manifest.json of "
                                                 "taskgrasp's); refusing to write into it");
  EXPECT_EQ(slurp(tmp.path / "mine/manifest.json"), "{\"name\": \"other\"}");
  {
    runtime::RunDirectory out(tmp.path / "r", false);
    out.write("summary.json", "{}");
    commit_run(out);
  }
  std::ofstream(tmp.path / "r/system.eqs") << "mine";
  for (const bool force : {false, true})
    EXPECT_EQ(refusal(tmp.path / "r", force), (tmp.path / "r").string() +
                                                  " holds files taskgrasp did not write (system.eqs); move them away or choose another "
                                                  "output directory")
        << "force " << force;
  EXPECT_EQ(slurp(tmp.path / "r/system.eqs"), "mine");
}

TEST(RunDirectory, OnlyItsOwnDeadStagingIsCleanedUpAndAnEarlierRunComesBackWhole) {
  // A dead process's staging directories are cleaned up; names that only look like them are
  // the user's. A commit killed midway (its .earlier holds the earlier run) is undone: the
  // earlier files come back over the dead run's, so the directory is not a mix of two runs.
  TempDir tmp;
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // a PID no process has now
  const std::string dead = std::to_string(child);
  {
    runtime::RunDirectory out(tmp.path / "r", false);
    out.write("summary.json", "new");
    commit_run(out);
  }
  fs::create_directories(tmp.path / (".r.staging-" + dead + "-7.earlier"));
  std::ofstream(tmp.path / (".r.staging-" + dead + "-7.earlier/summary.json")) << "old";
  fs::create_directories(tmp.path / (".r.staging-" + dead + "-7"));
  std::ofstream(tmp.path / (".r.staging-" + dead + "-7/grasp.json")) << "unfinished";
  fs::create_directories(tmp.path / ".r.staging-notes");
  std::ofstream(tmp.path / ".r.staging-notes/data") << "mine";
  std::ofstream(tmp.path / ".r.staging-0") << "mine too";
  { runtime::RunDirectory again(tmp.path / "r", true); }
  EXPECT_EQ(slurp(tmp.path / "r/summary.json"), "old");
  EXPECT_FALSE(fs::exists(tmp.path / (".r.staging-" + dead + "-7.earlier")));
  EXPECT_FALSE(fs::exists(tmp.path / (".r.staging-" + dead + "-7")));
  EXPECT_EQ(slurp(tmp.path / ".r.staging-notes/data"), "mine");
  EXPECT_EQ(slurp(tmp.path / ".r.staging-0"), "mine too");
}

TEST(RunDirectory, ACommitKilledAtAnyStepLeavesOneRunWholeNeverAMix) {
  // The three steps of a commit into an earlier run (run_directory.cpp): a process killed in
  // each leaves a state that the next RunDirectory on the target (even one that is refused)
  // turns into one run, whole. The earlier run wrote system.eqs and manifest.json; the dead
  // one, system.eqs, grasp.json and manifest.json.
  TempDir tmp;
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // a PID no process has now
  const fs::path r = tmp.path / "r";
  const std::string stem = ".r.staging-" + std::to_string(child) + "-3";
  const fs::path staging = tmp.path / stem, earlier = tmp.path / (stem + ".earlier"), done = tmp.path / (stem + ".done");
  const auto put = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
  const std::string old_manifest = "{\"tool\": \"taskgrasp\", \"stages\": [{\"stage\": \"compile\", \"outputs\": [\"system.eqs\"]}]}";
  const auto listing = [&] {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(r)) names.push_back(e.path().filename().string() + "=" + slurp(e.path()));
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<std::string> old_run = {"manifest.json=" + old_manifest, "system.eqs=old"};
  const auto reset = [&] {
    for (const auto& p : {r, staging, earlier, done}) fs::remove_all(p);
    fs::create_directories(r);
    fs::create_directories(staging);
  };

  // Step 1, midway: system.eqs moved out, manifest.json not yet.
  reset();
  fs::create_directories(earlier);
  put(earlier / "system.eqs", "old");
  put(r / "manifest.json", old_manifest);
  put(staging / "grasp.json", "new");
  EXPECT_EQ(refusal(r, false), r.string() + " holds an earlier run; pass --force to replace it");
  EXPECT_EQ(listing(), old_run);

  // Step 2, midway: every earlier file out (.all-out), two of the new ones in.
  reset();
  fs::create_directories(earlier);
  put(earlier / "system.eqs", "old");
  put(earlier / "manifest.json", old_manifest);
  put(earlier / ".all-out", "");
  put(r / "system.eqs", "new");
  put(r / "grasp.json", "new");
  put(staging / "manifest.json", "new");
  EXPECT_EQ(refusal(r, false), r.string() + " holds an earlier run; pass --force to replace it");
  EXPECT_EQ(listing(), old_run);

  // Step 3: the commit was complete; only its leftovers go.
  reset();
  fs::create_directories(done);
  put(done / "system.eqs", "old");
  put(done / ".all-out", "");
  put(r / "system.eqs", "new");
  put(r / "grasp.json", "new");
  const std::string new_manifest = "{\"tool\": \"taskgrasp\", \"stages\": [{\"stage\": \"solve\", \"outputs\": [\"system.eqs\", \"grasp.json\"]}]}";
  put(r / "manifest.json", new_manifest);
  { runtime::RunDirectory again(r, true); }
  EXPECT_EQ(listing(), (std::vector<std::string>{"grasp.json=new", "manifest.json=" + new_manifest, "system.eqs=new"}));
  for (const auto& p : {staging, earlier, done}) EXPECT_FALSE(fs::exists(p)) << p;
}

TEST(RunDirectory, AnExistingTargetKeepsItsDirectory) {
  // -o . from an empty directory: a shell sitting in it must see the files, so the directory
  // itself (its inode) stays and only its contents change, also when --force replaces a run.
  TempDir tmp;
  fs::create_directories(tmp.path / "here");
  struct stat before {};
  ASSERT_EQ(::stat((tmp.path / "here").c_str(), &before), 0);
  for (int round = 0; round < 2; ++round) {
    runtime::RunDirectory out(tmp.path / "here", /*force=*/true);
    out.write("summary.json", std::to_string(round));
    commit_run(out);
    struct stat after {};
    ASSERT_EQ(::stat((tmp.path / "here").c_str(), &after), 0);
    EXPECT_EQ(after.st_ino, before.st_ino) << "round " << round;
    EXPECT_EQ(slurp(tmp.path / "here/summary.json"), std::to_string(round));
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path), fs::directory_iterator()), 1) << "nothing left beside it";
}

TEST(RunDirectory, ARunNeverReplacesWhatAnotherWroteMeanwhile) {
  // Both begin while the target is absent; the second to commit must not replace the first.
  TempDir tmp;
  runtime::RunDirectory a(tmp.path / "r", false), b(tmp.path / "r", false);
  a.write("summary.json", "a");
  b.write("summary.json", "b");
  commit_run(a);
  try {
    b.commit();
    ADD_FAILURE() << "the second run replaced the first";
  } catch (const runtime::UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              (tmp.path / "r").string() + " was created while this run was writing (another taskgrasp run?); nothing was written");
  }
  EXPECT_EQ(slurp(tmp.path / "r/summary.json"), "a");
}

TEST(RunDirectory, TwoRunsIntoOneExistingTargetDoNotInterleave) {
  // Two --force runs into the same earlier run would mix their files; the second is refused
  // while the first holds the directory, and may go once the first is done.
  TempDir tmp;
  {
    runtime::RunDirectory first(tmp.path / "r", false);
    first.write("summary.json", "0");
    commit_run(first);
  }
  {
    runtime::RunDirectory a(tmp.path / "r", /*force=*/true);
    a.write("summary.json", "a");
    try {
      runtime::RunDirectory b(tmp.path / "r", /*force=*/true);
      ADD_FAILURE() << "a second run began writing into the same directory";
    } catch (const runtime::UsageError& e) {
      EXPECT_EQ(std::string(e.what()), (tmp.path / "r").string() +
                                           " is being written by another taskgrasp run; wait for it or choose another output directory");
    }
    commit_run(a);
  }
  EXPECT_EQ(slurp(tmp.path / "r/summary.json"), "a");
  runtime::RunDirectory c(tmp.path / "r", /*force=*/true);
  c.write("summary.json", "c");
  commit_run(c);
  EXPECT_EQ(slurp(tmp.path / "r/summary.json"), "c");
}

TEST(RunDirectory, AnUnusableLocationIsAUsageError) {
  TempDir tmp;
  std::ofstream(tmp.path / "file") << "x";
  EXPECT_THROW(runtime::RunDirectory(tmp.path / "file/sub", false), runtime::UsageError);
  fs::create_symlink(tmp.path / "missing", tmp.path / "dangling");
  EXPECT_THROW(runtime::RunDirectory(tmp.path / "dangling", false), runtime::UsageError);
  EXPECT_THROW(runtime::RunDirectory(tmp.path / std::string(300, 'x'), false), runtime::UsageError);
  EXPECT_FALSE(fs::exists(tmp.path / "missing"));
}

}  // namespace
}  // namespace taskgrasp
