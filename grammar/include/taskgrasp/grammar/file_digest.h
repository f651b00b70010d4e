// Content digests of the files a spec reads besides its YAML documents (meshes, URDFs, posture
// CSVs): the spec's content hash covers them, and planner.yaml prints each beside its path, so
// that a changed file is a changed spec and a one-line diff.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace taskgrasp::grammar {

/// Lower-case hex SHA-256 of `bytes`.
std::string sha256_hex(std::string_view bytes);

/// Lower-case hex SHA-256 of the file's bytes. Throws std::runtime_error naming the file when
/// it cannot be read.
std::string file_sha256(const std::filesystem::path& file);

}  // namespace taskgrasp::grammar
