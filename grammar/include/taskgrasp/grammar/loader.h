// Loading spec documents: YAML text -> resolved, validated, unit-converted spec values.
//
// load_spec_file() reads a document and everything it references (`use:`, `hand:`, `object:`,
// ...), applies inheritance, overrides and templates (docs/spec-language.md), converts units
// and validates. Bad input throws SpecError with file:line:col and the include chain; warnings
// are returned with the spec. Nothing here writes files.
#pragma once

#include "taskgrasp/grammar/diagnostics.h"
#include "taskgrasp/grammar/spec.h"

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace taskgrasp::grammar {

/// What a `kind: hand` document with `urdf:` asks of the URDF importer.
struct UrdfRequest {
  std::filesystem::path path;           ///< absolute path of the .urdf file
  std::string root;                     ///< palm link name (empty: the URDF root link)
  std::vector<std::string> universal;   ///< joint names J to fuse from URDF joints "J.<a1>", "J.<a2>"
  std::vector<SourceLocation> universal_where;  ///< where each is written (missing: `where`), for its errors
  SourceLocation where;                 ///< the `urdf:` key, for errors
  SourceLocation root_where;            ///< where `root` is written (empty: `where`), for its errors
  std::string root_key = "root";        ///< its name there, for messages (an arm's is "base_link")
  /// The use sites leading to the document of `where`, outermost first: an error at a line of
  /// the URDF itself is included from them and then from `where`.
  IncludeChain chain;
};

/// Builds links, joints, couplings and collision geometry of a hand from URDF. The importer
/// lives in the compiler (it needs urdfdom); the CLI passes it in, so grammar stays light.
using UrdfHandImporter = std::function<HandSpec(const UrdfRequest&)>;

struct LoadOptions {
  std::vector<std::filesystem::path> include_dirs;  ///< searched after the referencing file's ancestors
  UrdfHandImporter urdf_importer;                   ///< needed only by specs that use `urdf:`
  /// How many errors a load reports before it stops. With 1 it stops at the first; with more
  /// it leaves out each list item (a link, a joint, a patch, a contact, a stage, ...) that has
  /// an error and goes on, skipping the checks across items that a left-out item would fail.
  int max_errors = 1;
};

struct LoadedSpec {
  Spec spec;
  /// Hex SHA-256 over the contents of every file read, in reading order (not their paths).
  std::string content_hash;
  std::vector<std::string> files;  ///< absolute paths, in reading order
  std::vector<Diagnostic> warnings;
};

/// Loads and validates one document and what it references.
LoadedSpec load_spec_file(const std::filesystem::path& path, const LoadOptions& options = {});
/// The same from text; `virtual_path` names it in messages and anchors relative references.
LoadedSpec load_spec_text(std::string_view text, const std::filesystem::path& virtual_path,
                          const LoadOptions& options = {});

/// Kind name of a loaded spec: "hand", "object", "arm", "scene" or "task".
std::string kind_of(const Spec& spec);
/// A kind name with its article, for messages: "an object", "an arm", "a hand".
std::string a_or_an(const std::string& kind);

}  // namespace taskgrasp::grammar
