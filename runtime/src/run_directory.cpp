#include "taskgrasp/runtime/run_directory.h"

#include "taskgrasp/compiler/artefact_path.h"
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
// existing target first moves the earlier files into …-N.earlier; if it died there, the files
// not replaced are put back.
std::string staging_prefix(const fs::path& target_abs) { return "." + target_abs.filename().string() + ".staging-"; }

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// The PID in a staging directory's name, exactly as this file makes them
// (.TARGET.staging-PID-N, or that plus .earlier); 0 for any other name (the user's).
long staging_pid(const std::string& name, const std::string& prefix, bool& earlier) {
  if (name.rfind(prefix, 0) != 0) return 0;
  std::string rest = name.substr(prefix.size());
  earlier = rest.size() > 8 && rest.compare(rest.size() - 8, 8, ".earlier") == 0;
  if (earlier) rest.resize(rest.size() - 8);
  const auto dash = rest.find('-');
  const auto digits = [](const std::string& t) { return !t.empty() && t.size() <= 20 && std::all_of(t.begin(), t.end(), ::isdigit); };
  if (dash == std::string::npos || !digits(rest.substr(0, dash)) || !digits(rest.substr(dash + 1))) return 0;
  return std::strtol(rest.c_str(), nullptr, 10);
}

void remove_stale_staging(const fs::path& target_abs) {
  const std::string prefix = staging_prefix(target_abs);
  std::error_code ec;
  std::vector<std::pair<fs::path, bool>> stale;  // (directory, is an .earlier)
  for (fs::directory_iterator it(target_abs.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    bool earlier = false;
    const long pid = staging_pid(it->path().filename().string(), prefix, earlier);
    if (pid > 0 && it->is_directory(ec) && !it->is_symlink(ec) && !process_alive(pid)) stale.push_back({it->path(), earlier});
  }
  std::sort(stale.begin(), stale.end());
  for (const auto& [p, earlier] : stale) {
    // A commit killed midway: the earlier run's files go back whole, over any the dead run had
    // moved in, so that the directory is that run again (a file of the dead run's that the
    // earlier manifest does not list then stops the next --force, as any stranger would).
    if (earlier && fs::is_directory(target_abs, ec))
      for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path back = target_abs / it->path().filename();
        if (!fs::exists(back, ec) || (fs::is_regular_file(back, ec) && !fs::is_symlink(back, ec))) fs::rename(it->path(), back, ec);
      }
    if (earlier) fs::remove(p, ec);  // only once empty: what could not go back stays for the user
    else fs::remove_all(p, ec);      // the dead run's own files
  }
}

// The files an earlier run wrote into `dir`, as its manifest.json records them (its stages'
// outputs, and itself); nothing when `dir` holds no manifest.json of taskgrasp's. Only these
// may be replaced: a file of the same name that the manifest does not list is the user's.
std::optional<std::vector<std::string>> recorded_files(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_symlink(dir / "manifest.json", ec)) return std::nullopt;  // a run writes files, never links
  std::ifstream in(dir / "manifest.json", std::ios::binary);
  if (!in) return std::nullopt;
  const nlohmann::json m = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!m.is_object() || m.value("tool", nlohmann::json()) != "taskgrasp" || !m.contains("stages") || !m["stages"].is_array())
    return std::nullopt;
  std::vector<std::string> files{"manifest.json"};
  const std::vector<std::string> ours = artefact_names();
  for (const auto& stage : m["stages"]) {
    if (!stage.is_object() || !stage.contains("outputs") || !stage["outputs"].is_array()) continue;
    for (const auto& o : stage["outputs"])
      if (o.is_string() && std::find(ours.begin(), ours.end(), o.get<std::string>()) != ours.end()) files.push_back(o.get<std::string>());
  }
  return files;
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

// What SIGINT / SIGTERM remove: the one staging directory being written, as fixed paths (a
// signal handler may only unlink and rmdir, so the names are made in advance).
constexpr std::size_t kMaxPath = 4096;
struct InterruptCleanup {
  std::array<std::array<char, kMaxPath>, 16> files{};
  std::array<char, kMaxPath> dir{};
  std::array<std::array<char, kMaxPath>, 8> parents{};  ///< directories the run created for it, deepest first
  std::atomic<bool> armed{false};
};
InterruptCleanup g_cleanup;

void on_interrupt(int sig) {
  if (g_cleanup.armed.load()) {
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
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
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
      const auto recorded = recorded_files(target_abs_);
      const bool empty = fs::is_empty(target_abs_);
      if (!empty && !recorded)
        throw UsageError(target_.string() + " is not empty and is not a taskgrasp run directory (it has no manifest.json of taskgrasp's); " +
                         "refusing to write into it");
      if (recorded) recorded_ = *recorded;
      // --force replaces what the earlier run wrote, never a file the user added to the run.
      if (const auto foreign = foreign_entries(target_abs_, recorded_); !foreign.empty())
        throw UsageError(target_.string() + " holds files taskgrasp did not write (" + joined(foreign) +
                         "); move them away or choose another output directory");
      if (!empty && !force) throw UsageError(target_.string() + " holds an earlier run; pass --force to replace it");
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

void RunDirectory::commit() {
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
      const fs::path earlier = staging_.string() + ".earlier";
      fs::create_directory(earlier);
      std::vector<std::string> moved_out, moved_in;
      try {
        for (const auto& e : fs::directory_iterator(target_abs_)) {
          fs::rename(e.path(), earlier / e.path().filename());
          moved_out.push_back(e.path().filename().string());
        }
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
      std::error_code ec;
      fs::remove_all(earlier, ec);  // a leftover (a read-only file system, say) is cleaned up next time
      fs::remove_all(staging_, ec);
    }
  } catch (const fs::filesystem_error& e) {
    throw UsageError("cannot write " + target_.string() + ": " + e.code().message() + "; nothing was written");
  }
  committed_ = true;
}

}  // namespace taskgrasp::runtime
