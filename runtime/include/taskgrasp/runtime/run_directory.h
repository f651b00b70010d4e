// A run directory: where a command writes its artefacts, all or nothing.
//
// Files are written into a hidden staging directory next to the target and moved into place
// only by commit(), so a failed run leaves no partial artefacts. A new target appears whole
// (one rename, which fails rather than replace what another run wrote meanwhile). An existing
// target is written into only if it is empty, or is a taskgrasp run directory (a manifest.json
// of taskgrasp's) holding nothing but the files its manifest says it wrote, and the user
// passed --force; its
// directory stays, its files are replaced, and a second run into it meanwhile is refused (an
// advisory lock on the directory, held from the checks to the end of the run). Anything else
// is never touched. Problems with the location are UsageErrors (exit 2). Files that artefacts
// name are written relative to the target (path_to), so a run reads the same on every
// checkout.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace taskgrasp::runtime {

class RunDirectory {
 public:
  /// Checks that `target` may be written; throws UsageError otherwise. `out/x/` and `out/x`
  /// are the same target.
  RunDirectory(std::filesystem::path target, bool force);
  ~RunDirectory();  ///< removes the staging directory if commit() was not called
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  void write(const std::string& name, const std::string& contents);
  bool has(const std::string& name) const;
  std::string read(const std::string& name) const;
  /// Moves every written file into the target directory, with the interrupt signals held off
  /// until it is done. Into an existing target it takes steps that a run killed outright
  /// midway leaves recognisable, so that the next RunDirectory on the target puts the
  /// earlier run back whole.
  void commit();
  /// Installs SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE and SIGXFSZ handlers (those not
  /// ignored) that remove the staging directory of the run being written before the process
  /// dies of the signal (the CLI calls it once); after a commit, they say the run is complete.
  /// A run killed outright leaves its staging directory, which the next run into the same
  /// target removes.
  static void remove_staging_on_interrupt();
  /// The target as the user named it, without a trailing separator.
  const std::filesystem::path& target() const { return target_; }
  /// How an artefact in this directory names `file` (compiler/artefact_path.h).
  std::string path_to(const std::filesystem::path& file) const;
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path target_abs_;  ///< absolute, normal, what is created and replaced
  std::filesystem::path staging_;
  std::vector<std::string> written_;
  bool existed_ = false;  ///< the target existed when the run began (empty, or a run to replace)
  std::vector<std::filesystem::path> created_parents_;  ///< made for the staging directory, deepest first
  std::vector<std::string> recorded_;  ///< the files the earlier run's manifest.json says it wrote, with itself
  bool committed_ = false;
  bool owns_cleanup_ = false;
  /// An existing target, opened and flock()ed for the whole run; a member, so that it is
  /// released when the constructor throws too.
  struct Lock {
    int fd = -1;
    Lock() = default;
    Lock(const Lock&) = delete;
    Lock& operator=(const Lock&) = delete;
    ~Lock();
  } lock_;
};

/// Misuse of the command line or of the output location: exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace taskgrasp::runtime
