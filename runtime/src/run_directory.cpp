#include "taskgrasp/runtime/run_directory.h"

#include "taskgrasp/compiler/artefact_path.h"
#include "taskgrasp/runtime/stage.h"

#include <algorithm>
#include <fstream>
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
}  // namespace

RunDirectory::RunDirectory(fs::path target, bool force) : target_(without_trailing_separator(std::move(target))) {
  if (target_.empty()) throw UsageError("no output directory given");
  target_abs_ = without_trailing_separator(fs::weakly_canonical(fs::absolute(target_)));
  if (!target_abs_.has_relative_path()) throw UsageError("refusing to use " + target_.string() + " as an output directory");
  if (fs::exists(target_)) {
    if (!fs::is_directory(target_)) throw UsageError(target_.string() + " exists and is not a directory");
    const bool ours = fs::exists(target_ / "manifest.json") || fs::exists(target_ / "summary.json");
    const bool empty = fs::is_empty(target_);
    if (!empty && !ours)
      throw UsageError(target_.string() + " is not empty and is not a taskgrasp run directory; refusing to write into it");
    if (!empty && !force)
      throw UsageError(target_.string() + " holds an earlier run; pass --force to replace it");
    // --force replaces what taskgrasp wrote, never a file the user added to the run.
    std::vector<std::string> foreign;
    const std::vector<std::string> ours_names = artefact_names();
    for (const auto& e : fs::directory_iterator(target_)) {
      const std::string n = e.path().filename().string();
      if (!e.is_regular_file() || std::find(ours_names.begin(), ours_names.end(), n) == ours_names.end()) foreign.push_back(n);
    }
    std::sort(foreign.begin(), foreign.end());
    if (!foreign.empty()) {
      std::string list;
      for (const auto& n : foreign) list += (list.empty() ? "" : ", ") + n;
      throw UsageError(target_.string() + " holds files taskgrasp did not write (" + list +
                       "); move them away or choose another output directory");
    }
  }
  const fs::path parent = target_abs_.parent_path();
  fs::create_directories(parent);
  std::random_device rd;
  staging_ = parent / ("." + target_abs_.filename().string() + ".staging-" + std::to_string(rd()));
  fs::create_directories(staging_);
}

RunDirectory::~RunDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void RunDirectory::write(const std::string& name, const std::string& contents) {
  std::ofstream out(staging_ / name, std::ios::binary);
  out << contents;
  if (!out) throw std::runtime_error("cannot write " + (staging_ / name).string());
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
  // An earlier run (checked in the constructor: ours, and --force) is moved aside first and
  // removed only once the new one is in place, so a failed rename loses neither.
  fs::path earlier;
  if (fs::exists(target_abs_)) {
    earlier = fs::path(staging_.string() + ".earlier");
    fs::rename(target_abs_, earlier);
  }
  try {
    fs::rename(staging_, target_abs_);
  } catch (...) {
    if (!earlier.empty()) fs::rename(earlier, target_abs_);
    throw;
  }
  committed_ = true;
  if (!earlier.empty()) fs::remove_all(earlier);
}

}  // namespace taskgrasp::runtime
