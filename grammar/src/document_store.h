// Internal: reading spec files and resolving them into Value trees.
//
// DocumentStore owns everything that crosses file boundaries: path resolution, include-cycle
// detection, the include chain for error reports, per-file units, inheritance (`use:` at the
// top of a document), templates (`parameters:`, `with:`, `${...}`, `for:`) and the content hash.
#pragma once

#include "taskgrasp/grammar/loader.h"
#include "taskgrasp/grammar/value.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace taskgrasp::grammar::detail {

/// The units a file declared (factors to mm and rad); 0 where it declared none.
struct Units {
  double to_mm = 0.0;
  double to_rad = 0.0;
};

/// The units the `units:` map of `doc` declares (0 where it declares none). Throws on bad units.
Units read_units(const Value& doc);

/// The whole content of `path` (a regular file, a pipe, a device). Throws "cannot read" with
/// the system's reason at `use_site`, or at the file itself when that is empty (the top document).
std::string read_text_file(const std::filesystem::path& path, const SourceLocation& use_site);

class DocumentStore {
 public:
  explicit DocumentStore(const LoadOptions& options) : options_(options) {}

  /// Absolute path of the document `name` referenced from `from_file` (see spec-language.md).
  std::filesystem::path resolve(const std::string& name, const std::string& from_file, const SourceLocation& where) const;

  /// Reads, merges and expands a document. `with` (may be null) holds template arguments;
  /// `use_site` is where the reference was written (empty file for the top document).
  Value load(const std::filesystem::path& path, const Value* with, const SourceLocation& use_site);
  /// The same for in-memory text standing for `virtual_path`.
  Value load_text(std::string_view text, const std::filesystem::path& virtual_path);

  /// Runs `fn` as if inside the document `doc_file`, referenced at `use_site` (no file: the top
  /// document), so errors carry the chain - including the `use:` lines through which `doc_file`
  /// inherits from the file an error is in.
  void within(const SourceLocation& use_site, const std::string& doc_file, const std::function<void()>& fn);

  const Units& units(const std::string& file) const;
  /// Replaces the units of `file`: for a document written inline in it (`hand: {units: ...}`),
  /// whose values carry that file's name. The caller restores the previous units afterwards.
  void set_units(const std::string& file, const Units& units) { units_[file] = units; }
  std::string content_hash() const;
  /// Adds a file the spec reads besides its documents (a mesh, a URDF, a posture CSV) to the
  /// content hash: its SHA-256, after what was read so far. An unreadable file is an error at `where`.
  void hash_data_file(const std::filesystem::path& file, const SourceLocation& where);
  const std::vector<std::string>& files() const { return files_; }
  const LoadOptions& options() const { return options_; }
  /// The use sites leading to the document being read, outermost first: the chain of an error
  /// found in a data file that document names (a URDF), with that name's site after it.
  const std::vector<SourceLocation>& chain() const { return chain_; }

  /// A load that goes on after errors (options().max_errors > 1) records them here; within()
  /// gives each its chain as an exception passing through would get it.
  bool collecting() const { return options_.max_errors > 1; }
  /// Records `e`; throws ErrorLimitReached instead when a margin beyond max_errors is recorded
  /// already (finish() reports the first max_errors by place).
  void collect(const SpecError& e);
  const std::vector<SpecError>& collected() const { return collected_; }
  std::size_t error_count() const { return collected_.size(); }
  /// Replaces collected error `i` (an override's near miss explains it better).
  void replace_collected(std::size_t i, SpecError e) { collected_[i] = std::move(e); }
  /// Forgets collected error `i` (the same mistake, reported already).
  void drop_collected(std::size_t i) { collected_.erase(collected_.begin() + static_cast<std::ptrdiff_t>(i)); }
  /// True when one of collected errors [from, to) is at e's place, with e's chain.
  bool has_error_at(const SpecError& e, std::size_t from, std::size_t to) const {
    return std::any_of(collected_.begin() + static_cast<std::ptrdiff_t>(from), collected_.begin() + static_cast<std::ptrdiff_t>(to),
                       [&](const SpecError& c) { return c.where() == e.where() && c.chain() == e.chain(); });
  }
  /// A file whose `units:` key was misspelt (and reported): its values without a unit are not
  /// reported again, one by one.
  void note_misspelt_units(const std::string& file) { misspelt_units_.push_back(file); }
  bool units_misspelt(const std::string& file) const {
    return std::find(misspelt_units_.begin(), misspelt_units_.end(), file) != misspelt_units_.end();
  }

 private:
  Value raw(const std::filesystem::path& path, std::string_view text, Value* with_out);
  Value raw_file(const std::filesystem::path& path, const SourceLocation& use_site, Value* with_out);
  Value finish(Value tree, const Value* with, const SourceLocation& use_site);
  [[noreturn]] void rethrow_with_chain(const SpecError& e, const std::string& doc_file) const;
  SpecError chained(const SpecError& e, const std::string& doc_file) const;

  const LoadOptions& options_;
  std::map<std::string, Units> units_;
  std::vector<std::string> files_;
  std::string hashed_;  // concatenated contents, hashed on demand
  std::vector<std::string> open_;      // files being resolved (cycle detection)
  std::vector<SourceLocation> chain_;  // use sites leading to the current file
  std::map<std::string, std::pair<std::string, SourceLocation>> base_of_;  // file -> (its `use:` base, where)
  std::vector<SpecError> collected_;
  std::vector<std::string> misspelt_units_;
};


/// Thrown by DocumentStore::collect at the error limit: the load stops and reports what it has.
struct ErrorLimitReached {};
/// Thrown where an item cannot be read because of an error already recorded (a misspelt key
/// the item then misses): the item is left out without a second report.
struct ItemAbandoned {};

/// An item of a named list in `over` whose name no item of the base list has, so it was
/// appended: a likely misspelling when a base item's name is close to it (`hint`), or when
/// the list then has the wrong number of items (reported at `list`).
struct AppendedNearMiss {
  std::string name, hint;          ///< hint: empty when no base name is close
  std::vector<std::string> names;  ///< the base list's names, in order
  SourceLocation where;            ///< the item's `name:` value
  SourceLocation list;             ///< the list it was appended to
};

/// Deep merge of `over` into `base` (maps by key, named lists by name, else replace).
/// `near_misses`, if given, collects the items appended to a non-empty base list.
void deep_merge(Value& base, const Value& over, std::vector<AppendedNearMiss>* near_misses = nullptr);

}  // namespace taskgrasp::grammar::detail
