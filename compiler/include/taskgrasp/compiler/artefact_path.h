// How an artefact names another file: relative to the directory that holds the artefact.
//
// Run directories are diffed in review and in CI, on checkouts that live in different places.
// An absolute path (/home/a/repo/specs/arms/tx90.urdf) would make every such diff show a change
// that is not one; a path relative to the artefact's own directory (../../specs/arms/tx90.urdf)
// is the same on every checkout and still finds the file from where the artefact is.
#pragma once

#include <filesystem>
#include <string>

namespace taskgrasp::compiler {

/// `file` relative to `artefact_dir`, both made absolute (symbolic links resolved where they
/// exist), with '/' separators. Both may be relative to the working directory; `artefact_dir`
/// need not exist yet.
std::string artefact_path(const std::filesystem::path& file, const std::filesystem::path& artefact_dir);

}  // namespace taskgrasp::compiler
