#include "taskgrasp/runtime/run_directory.h"

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>

namespace taskgrasp::runtime {
namespace fs = std::filesystem;

RunDirectory::RunDirectory(fs::path target, bool force) : target_(std::move(target)) {
  if (target_.empty()) throw UsageError("no output directory given");
  if (fs::exists(target_)) {
    if (!fs::is_directory(target_)) throw UsageError(target_.string() + " exists and is not a directory");
    const bool ours = fs::exists(target_ / "manifest.json") || fs::exists(target_ / "summary.json");
    const bool empty = fs::is_empty(target_);
    if (!empty && !ours)
      throw UsageError(target_.string() + " is not empty and is not a taskgrasp run directory; refusing to write into it");
    if (!empty && !force)
      throw UsageError(target_.string() + " holds an earlier run; pass --force to replace it");
  }
  const fs::path parent = fs::absolute(target_).parent_path();
  fs::create_directories(parent);
  std::random_device rd;
  staging_ = parent / ("." + target_.filename().string() + ".staging-" + std::to_string(rd()));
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

void RunDirectory::commit() {
  if (fs::exists(target_)) fs::remove_all(target_);  // checked in the constructor: ours, and --force
  fs::rename(staging_, target_);
  committed_ = true;
}

}  // namespace taskgrasp::runtime
