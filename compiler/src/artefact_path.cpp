#include "taskgrasp/compiler/artefact_path.h"

namespace taskgrasp::compiler {
namespace fs = std::filesystem;

namespace {
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  if (ec) return p.lexically_normal();
  fs::path c = fs::weakly_canonical(abs, ec);
  return (ec ? abs : c).lexically_normal();
}
}  // namespace

std::string artefact_path(const fs::path& file, const fs::path& artefact_dir) {
  const fs::path f = resolved(file);
  fs::path dir = resolved(artefact_dir);
  if (!dir.has_filename()) dir = dir.parent_path();  // "out/x/" is the directory out/x
  const fs::path rel = f.lexically_relative(dir);
  return (rel.empty() ? f : rel).generic_string();
}

}  // namespace taskgrasp::compiler
