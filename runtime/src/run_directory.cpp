#include "taskgrasp/runtime/run_directory.h"

#include "json_text.h"

#include "taskgrasp/compiler/artefact_path.h"
#include "taskgrasp/grammar/file_digest.h"
#include "taskgrasp/runtime/stage.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <random>
#include <sstream>

namespace taskgrasp::runtime {
namespace fs = std::filesystem;

namespace {
// Without a trailing separator: "out/x/" names the directory out/x, whose parent is out.
fs::path without_trailing_separator(fs::path p) {
  p = p.lexically_normal();
  while (!p.empty() && !p.has_filename() && p.has_relative_path()) p = p.parent_path();
  return p;
}

// Staging directories are named .TARGET.staging-PID-N: a run killed before its commit leaves
// one, which the next run into the same target removes once PID is gone. A commit into an
// existing target (signals held off, so only a kill or a crash stops it midway) goes in three
// steps, each leaving a state the next run can tell apart and undo:
//   1. the earlier files move into …-N.earlier (the target: earlier files only);
//   2. kAllOut is created in it, then the new files move in (the target: new files only);
//   3. …-N.earlier is renamed …-N.done (the commit is complete), then removed.
// A dead run's .earlier is put back whole: without kAllOut, its files return beside the
// earlier files still in the target; with it, the target's files are the dead run's and go
// first. A .done is only removed.
std::string staging_prefix(const fs::path& target_abs) { return "." + target_abs.filename().string() + ".staging-"; }
constexpr const char* kAllOut = ".all-out";  // in …-N.earlier: step 1 is complete

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

enum class Staging { kRun, kEarlier, kDone };

// The PID in a staging directory's name, exactly as this file makes them
// (.TARGET.staging-PID-N, or that plus .earlier or .done); 0 for any other name (the user's).
long staging_pid(const std::string& name, const std::string& prefix, Staging& kind) {
  if (name.rfind(prefix, 0) != 0) return 0;
  std::string rest = name.substr(prefix.size());
  const auto ends_with = [&](const std::string& suffix) {
    return rest.size() > suffix.size() && rest.compare(rest.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  kind = ends_with(".earlier") ? Staging::kEarlier : ends_with(".done") ? Staging::kDone : Staging::kRun;
  if (kind == Staging::kEarlier) rest.resize(rest.size() - 8);
  if (kind == Staging::kDone) rest.resize(rest.size() - 5);
  const auto dash = rest.find('-');
  const auto digits = [](const std::string& t) { return !t.empty() && t.size() <= 20 && std::all_of(t.begin(), t.end(), ::isdigit); };
  if (dash == std::string::npos || !digits(rest.substr(0, dash)) || !digits(rest.substr(dash + 1))) return 0;
  return std::strtol(rest.c_str(), nullptr, 10);
}

void remove_stale_staging(const fs::path& target_abs) {
  const std::string prefix = staging_prefix(target_abs);
  std::error_code ec;
  std::vector<std::pair<fs::path, Staging>> stale;
  for (fs::directory_iterator it(target_abs.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    Staging kind = Staging::kRun;
    const long pid = staging_pid(it->path().filename().string(), prefix, kind);
    if (pid > 0 && it->is_directory(ec) && !it->is_symlink(ec) && !process_alive(pid)) stale.push_back({it->path(), kind});
  }
  std::sort(stale.begin(), stale.end());
  const std::vector<std::string> ours = artefact_names();
  for (const auto& [p, kind] : stale) {
    if (kind == Staging::kEarlier && fs::is_directory(target_abs, ec)) {
      // A commit killed midway: the earlier run comes back whole, so that the directory is
      // that run again, never a mix of two.
      if (fs::exists(p / kAllOut, ec)) {  // the target's files are the dead run's (taskgrasp's names only)
        for (const auto& n : ours)
          if (fs::is_regular_file(target_abs / n, ec) && !fs::is_symlink(target_abs / n, ec) && !fs::exists(p / n, ec))
            fs::remove(target_abs / n, ec);
        fs::remove(p / kAllOut, ec);
      }
      for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path back = target_abs / it->path().filename();
        if (!fs::exists(back, ec) || (fs::is_regular_file(back, ec) && !fs::is_symlink(back, ec))) fs::rename(it->path(), back, ec);
      }
    }
    if (kind == Staging::kEarlier) fs::remove(p, ec);  // only once empty: what could not go back stays for the user
    else fs::remove_all(p, ec);                        // the dead run's own files, or a complete commit's leftovers
  }
}

// What an earlier run in `dir` wrote, as its manifest.json records it; nothing when `dir` holds
// no manifest.json of taskgrasp's.
struct EarlierRun {
  /// Its stages' outputs, and the manifest itself (and timings.json). Only these may be
  /// replaced: a file of the same name that the manifest does not list is the user's.
  std::vector<std::string> files;
  /// Each artefact's SHA-256 as written (a run since 2026-12-23; an older manifest records none).
  std::map<std::string, std::string> sha256;
  /// The manifest edited since it was written: its seal (json_text.h) no longer holds.
  bool manifest_edited = false;
};

std::optional<EarlierRun> earlier_run(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_symlink(dir / "manifest.json", ec)) return std::nullopt;  // a run writes files, never links
  std::ifstream in(dir / "manifest.json", std::ios::binary);
  if (!in) return std::nullopt;
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  const nlohmann::json m = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!m.is_object() || m.value("tool", nlohmann::json()) != "taskgrasp" || !m.contains("stages") || !m["stages"].is_array())
    return std::nullopt;
  EarlierRun run;
  run.files = {"manifest.json"};
  run.manifest_edited = detail::manifest_seal_holds(text) == false;
  // A manifest with digests came with a timings.json, which is in no stage's outputs.
  if (m.contains("sha256")) run.files.push_back("timings.json");
  const std::vector<std::string> ours = artefact_names();
  for (const auto& stage : m["stages"]) {
    if (!stage.is_object() || !stage.contains("outputs") || !stage["outputs"].is_array()) continue;
    for (const auto& o : stage["outputs"])
      if (o.is_string() && std::find(ours.begin(), ours.end(), o.get<std::string>()) != ours.end()) run.files.push_back(o.get<std::string>());
  }
  if (m.contains("sha256") && m["sha256"].is_object())
    for (const auto& [name, digest] : m["sha256"].items())
      if (digest.is_string() && std::find(run.files.begin(), run.files.end(), name) != run.files.end())
        run.sha256[name] = digest.get<std::string>();
  return run;
}

// The files of an earlier run in `dir` that differ from what it wrote (their SHA-256 is not the
// one its manifest records), sorted. A file the run wrote but that is gone is not changed.
std::vector<std::string> edited_files(const fs::path& dir, const EarlierRun& run) {
  std::vector<std::string> edited;
  for (const auto& [name, digest] : run.sha256) {  // std::map: sorted by name
    std::error_code ec;
    if (!fs::is_regular_file(dir / name, ec)) continue;
    std::string now;
    try {
      now = grammar::file_sha256(dir / name);
    } catch (const std::runtime_error&) {
      now.clear();  // unreadable: not what the run wrote either
    }
    if (now != digest) edited.push_back(name);
  }
  if (run.manifest_edited) edited.insert(std::lower_bound(edited.begin(), edited.end(), std::string("manifest.json")), "manifest.json");
  return edited;
}

// The entries of an existing target that its earlier run did not write, sorted.
std::vector<std::string> foreign_entries(const fs::path& dir, const std::vector<std::string>& recorded) {
  std::vector<std::string> foreign;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (e.is_symlink() || !e.is_regular_file() || std::find(recorded.begin(), recorded.end(), n) == recorded.end()) foreign.push_back(n);
  }
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

// rename(2) that fails instead of replacing an existing target (renameat2 RENAME_NOREPLACE;
// where the file system lacks it, a check just before, which leaves a narrow race).
void rename_no_replace(const fs::path& from, const fs::path& to) {
#ifdef RENAME_NOREPLACE
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS) throw fs::filesystem_error("cannot rename", from, to, std::error_code(errno, std::generic_category()));
#endif
  if (fs::exists(to)) throw fs::filesystem_error("cannot rename", from, to, std::make_error_code(std::errc::file_exists));
  fs::rename(from, to);
}

// What the signals of remove_staging_on_interrupt remove: the one staging directory being
// written, as fixed paths (a signal handler may only unlink and rmdir, so the names are made
// in advance).
constexpr std::size_t kMaxPath = 4096;
struct InterruptCleanup {
  std::array<std::array<char, kMaxPath>, 16> files{};
  std::array<char, kMaxPath> dir{};
  std::array<std::array<char, kMaxPath>, 8> parents{};  ///< directories the run created for it, deepest first
  std::atomic<bool> armed{false};
  std::atomic<bool> written{false};  ///< a signal held off during commit() arrives after it
};
InterruptCleanup g_cleanup;

// The signals the clean-up handles, and that commit() holds off until it is done.
constexpr std::array<int, 6> kInterrupts{SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGXFSZ};

void on_interrupt(int sig) {
  if (g_cleanup.written.load()) {
    static const char kSaid[] = "\ntaskgrasp: interrupted after the run was written; it is complete\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kSaid, sizeof kSaid - 1);
  } else if (g_cleanup.armed.load()) {
    for (const auto& f : g_cleanup.files)
      if (f[0]) ::unlink(f.data());
    ::rmdir(g_cleanup.dir.data());
    for (const auto& d : g_cleanup.parents)
      if (d[0]) ::rmdir(d.data());  // only while empty
    static const char kSaid[] = "\ntaskgrasp: interrupted; nothing was written\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kSaid, sizeof kSaid - 1);  // async-signal-safe
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void copy_path(std::array<char, kMaxPath>& out, const fs::path& p) {
  const std::string s = p.string();
  if (s.size() >= kMaxPath) return;
  std::memcpy(out.data(), s.c_str(), s.size() + 1);
}
}  // namespace

void RunDirectory::remove_staging_on_interrupt() {
  // Every signal whose default ends the process and that a user, a terminal or the system
  // sends to one that runs too long or whose output went away: ^C, kill, a closed terminal
  // (SIGHUP), ^\ (SIGQUIT, which still dumps core after), a reader gone (SIGPIPE), a
  // `ulimit -f` reached (SIGXFSZ). One that is ignored stays ignored (nohup, a shell's
  // trap '' PIPE): the handler would turn it into a death.
  for (const int sig : kInterrupts) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    std::signal(sig, on_interrupt);
  }
}

RunDirectory::RunDirectory(fs::path target, bool force) : target_(without_trailing_separator(std::move(target))) {
  if (target_.empty()) throw UsageError("no output directory given");
  try {
    if (fs::is_symlink(target_) && !fs::exists(target_))
      throw UsageError(target_.string() + " is a symbolic link to a directory that does not exist");
    target_abs_ = without_trailing_separator(fs::weakly_canonical(fs::absolute(target_)));
    if (!target_abs_.has_relative_path()) throw UsageError("refusing to use " + target_.string() + " as an output directory");
    remove_stale_staging(target_abs_);
    existed_ = fs::exists(target_abs_);
    if (existed_) {
      if (!fs::is_directory(target_abs_)) throw UsageError(target_.string() + " exists and is not a directory");
      // One run at a time into an existing target: two --force runs would interleave their
      // files. The lock is on the directory itself, which a commit keeps, and ends with us.
      lock_.fd = ::open(target_abs_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      if (lock_.fd < 0) throw fs::filesystem_error("cannot open", target_abs_, std::error_code(errno, std::generic_category()));
      if (::flock(lock_.fd, LOCK_EX | LOCK_NB) != 0) {
        if (errno == EWOULDBLOCK)
          throw UsageError(target_.string() + " is being written by another taskgrasp run; wait for it or choose another output directory");
        throw fs::filesystem_error("cannot lock", target_abs_, std::error_code(errno, std::generic_category()));
      }
      const auto earlier = earlier_run(target_abs_);
      const bool empty = fs::is_empty(target_abs_);
      if (!empty && !earlier)
        throw UsageError(target_.string() + " is not empty and is not a taskgrasp run directory (it has no manifest.json of taskgrasp's); " +
                         "refusing to write into it");
      if (earlier) recorded_ = earlier->files;
      // --force replaces what the earlier run wrote, never a file the user added to the run.
      if (const auto foreign = foreign_entries(target_abs_, recorded_); !foreign.empty())
        throw UsageError(target_.string() + " holds files taskgrasp did not write (" + joined(foreign) +
                         "); move them away or choose another output directory");
      if (!empty && !force) throw UsageError(target_.string() + " holds an earlier run; pass --force to replace it");
      // --force replaces the run as it was written, never a change made to it since.
      if (const auto edited = earlier ? edited_files(target_abs_, *earlier) : std::vector<std::string>{}; !edited.empty())
        throw UsageError(target_.string() + " holds " + joined(edited) + " changed since taskgrasp wrote " +
                         (edited.size() == 1 ? "it" : "them") + " (not the SHA-256 its manifest.json records" +
                         (std::find(edited.begin(), edited.end(), "manifest.json") != edited.end() ? ", for itself in manifest_sha256" : "") +
                         "); --force would lose " +
                         (edited.size() == 1 ? "that change" : "those changes") + ": move " + (edited.size() == 1 ? "it" : "them") +
                         " away first, or choose another output directory");
    }
    const fs::path parent = target_abs_.parent_path();
    // The parents this run creates go again if it fails (-o out/a/b/c with out absent).
    for (fs::path p = parent; !p.empty() && !fs::exists(p); p = p.parent_path()) created_parents_.push_back(p);
    fs::create_directories(parent);
    std::random_device rd;
    staging_ = parent / (staging_prefix(target_abs_) + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    fs::create_directory(staging_);
  } catch (const fs::filesystem_error& e) {
    throw UsageError("cannot write to " + target_.string() + ": " + e.code().message());
  }
  if (!g_cleanup.armed.load()) {  // one run directory per process is covered; the CLI has one
    const std::vector<std::string> names = artefact_names();
    for (std::size_t i = 0; i < names.size() && i < g_cleanup.files.size(); ++i) copy_path(g_cleanup.files[i], staging_ / names[i]);
    copy_path(g_cleanup.dir, staging_);
    for (std::size_t i = 0; i < created_parents_.size() && i < g_cleanup.parents.size(); ++i) copy_path(g_cleanup.parents[i], created_parents_[i]);
    g_cleanup.armed = true;
    owns_cleanup_ = true;
  }
}

RunDirectory::Lock::~Lock() {
  if (fd >= 0) ::close(fd);  // closing the last descriptor releases the flock
}

RunDirectory::~RunDirectory() {
  if (owns_cleanup_) g_cleanup.armed = false;
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
    for (const auto& p : created_parents_) fs::remove(p, ec);  // deepest first; only while empty
  }
}

void RunDirectory::write(const std::string& name, const std::string& contents) {
  std::ofstream out(staging_ / name, std::ios::binary);
  out << contents;
  if (!out)  // a full disk, a quota: the location's problem, like commit's (exit 2)
    throw UsageError("cannot write " + (staging_ / name).string() + ": " + (errno ? std::strerror(errno) : "write failed") +
                     "; nothing was written");
  if (std::find(written_.begin(), written_.end(), name) == written_.end()) written_.push_back(name);
}

bool RunDirectory::has(const std::string& name) const { return fs::exists(staging_ / name); }

std::string RunDirectory::read(const std::string& name) const {
  std::ifstream in(staging_ / name, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string RunDirectory::path_to(const fs::path& file) const { return compiler::artefact_path(file, target_abs_); }

namespace {
// Holds off the interrupt signals for its lifetime: a commit, a few renames, is not stopped
// midway by Ctrl-C, which arrives once it is done (and says that the run is complete).
class InterruptsHeld {
 public:
  InterruptsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (const int sig : kInterrupts) sigaddset(&set, sig);
    ::pthread_sigmask(SIG_BLOCK, &set, &before_);
  }
  ~InterruptsHeld() { ::pthread_sigmask(SIG_SETMASK, &before_, nullptr); }
  InterruptsHeld(const InterruptsHeld&) = delete;
  InterruptsHeld& operator=(const InterruptsHeld&) = delete;

 private:
  sigset_t before_;
};
}  // namespace

void RunDirectory::commit() {
  const InterruptsHeld held;
  if (owns_cleanup_) g_cleanup.armed = false;  // from here the staging directory becomes the run
  try {
    if (!existed_) {
      // Absent when this run began: if it is there now, something else wrote it meanwhile.
      try {
        rename_no_replace(staging_, target_abs_);
      } catch (const fs::filesystem_error& e) {
        if (e.code() != std::errc::file_exists && e.code() != std::errc::directory_not_empty) throw;
        throw UsageError(target_.string() + " was created while this run was writing (another taskgrasp run?); nothing was written");
      }
    } else {
      // An existing target (empty, or an earlier run and --force) keeps its directory: a shell
      // may sit in it, and its permissions are the user's. Its files move aside, the new ones
      // in, and the earlier ones are removed only then; on a failure they are put back.
      if (const auto foreign = foreign_entries(target_abs_, recorded_); !foreign.empty())
        throw UsageError(target_.string() + " gained files taskgrasp did not write while this run was writing (" + joined(foreign) +
                         "); nothing was written");
      // The three steps of the note at staging_prefix().
      const fs::path earlier = staging_.string() + ".earlier";
      fs::create_directory(earlier);
      std::vector<std::string> moved_out, moved_in;
      try {
        for (const auto& e : fs::directory_iterator(target_abs_)) {
          fs::rename(e.path(), earlier / e.path().filename());
          moved_out.push_back(e.path().filename().string());
        }
        std::ofstream(earlier / kAllOut).close();
        if (!fs::exists(earlier / kAllOut)) throw fs::filesystem_error("cannot write", earlier / kAllOut, std::make_error_code(std::errc::io_error));
        for (const auto& n : written_) {
          fs::rename(staging_ / n, target_abs_ / n);
          moved_in.push_back(n);
        }
      } catch (...) {
        std::error_code ec;
        for (const auto& n : moved_in) fs::rename(target_abs_ / n, staging_ / n, ec);
        for (const auto& n : moved_out) fs::rename(earlier / n, target_abs_ / n, ec);
        fs::remove_all(earlier, ec);
        throw;
      }
      const fs::path done = staging_.string() + ".done";
      fs::rename(earlier, done);  // the commit is complete
      std::error_code ec;
      fs::remove_all(done, ec);  // a leftover (a read-only file system, say) is cleaned up next time
      fs::remove_all(staging_, ec);
    }
  } catch (...) {
    if (owns_cleanup_) g_cleanup.armed = true;  // nothing was written: the staging directory is ours to remove again
    try {
      throw;
    } catch (const fs::filesystem_error& e) {
      throw UsageError("cannot write " + target_.string() + ": " + e.code().message() + "; nothing was written");
    }
  }
  committed_ = true;
  if (owns_cleanup_) g_cleanup.written = true;
}

}  // namespace taskgrasp::runtime
