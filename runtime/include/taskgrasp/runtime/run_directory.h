// A run directory: where a command writes its artefacts, all or nothing.
//
// Files are written into a hidden staging directory next to the target and moved into place
// only by commit(), so a failed run leaves no partial artefacts. An existing target is replaced
// only if it is itself a taskgrasp run directory (it has manifest.json or summary.json) and the
// user passed --force; anything else there is never touched.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace taskgrasp::runtime {

class RunDirectory {
 public:
  /// Checks that `target` may be written; throws UsageError otherwise.
  RunDirectory(std::filesystem::path target, bool force);
  ~RunDirectory();  ///< removes the staging directory if commit() was not called
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  void write(const std::string& name, const std::string& contents);
  bool has(const std::string& name) const;
  std::string read(const std::string& name) const;
  /// Moves every written file into the target directory.
  void commit();
  const std::filesystem::path& target() const { return target_; }
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::vector<std::string> written_;
  bool committed_ = false;
};

/// Misuse of the command line or of the output location: exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace taskgrasp::runtime
