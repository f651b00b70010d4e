// Internal: typed reading of Value trees with precise errors.
//
// MapReader checks a map's keys against the allowed set up front (unknown key -> error with a
// "did you mean"; in a load that goes on after errors, every unknown key is recorded and the
// rest read), then hands out required and optional values. The scalar readers convert
// numbers, lengths (to mm) and angles (to rad) using the units of the file each value came from.
// Beside them, what every document reader shares: a document's name, the "did you mean" hint,
// and the check for duplicate names.
#pragma once

#include "document_store.h"

#include <Eigen/Core>

#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

namespace taskgrasp::grammar::detail {

struct ReadContext {
  DocumentStore& store;
  DiagnosticSink& sink;
  /// Set by the hand and object readers of a load that goes on after errors: whether the
  /// document just read holds every patch, and (hands) every joint angle, it was written with,
  /// so that names looked up in them may be reported as missing.
  bool patches_complete = true;
  bool angles_complete = true;
};

/// Keys a map does not allow that are a known confusion, each with what to write instead: said
/// in the unknown key's message in place of a "did you mean" (`u` in a contact region means s).
using KeyAdvice = std::vector<std::pair<std::string, std::string>>;

class MapReader {
 public:
  /// `store`, when it collects errors, records the unknown keys instead of stopping at the first.
  /// `advice` (may be null) explains some unknown keys; `override`, a key of references, is
  /// explained in every map that does not allow it.
  MapReader(const Value& v, std::string what, std::vector<std::string> allowed, DocumentStore* store = nullptr,
            const KeyAdvice* advice = nullptr);
  MapReader(const Value& v, std::string what, std::vector<std::string> allowed, ReadContext& ctx, const KeyAdvice* advice = nullptr)
      : MapReader(v, std::move(what), std::move(allowed), &ctx.store, advice) {}
  /// Asking for a missing key that a recorded unknown key was a near miss of throws
  /// ItemAbandoned: the misspelling is the one mistake to report, not what its absence causes.
  const Value* get(std::string_view key) const;
  const Value& require(std::string_view key) const;
  const Value& value() const { return v_; }

 private:
  void abandon_if_misspelt(std::string_view key) const;
  const Value& v_;
  std::string what_;
  std::vector<std::string> misspelt_;  ///< keys the recorded unknown keys were near misses of
};

std::string read_string(const Value& v, const std::string& what);
/// A name that becomes part of the equation system's variable names (links, joints, angles,
/// patches): letters, digits, '_' and '.', starting with a letter or '_'.
std::string read_identifier(const Value& v, const std::string& what);
double read_number(const Value& v, const std::string& what);
int read_int(const Value& v, const std::string& what);
/// A random seed: a whole number from 0 to 4294967295, as the command line's --seed, so that a
/// seed recorded in a run's manifest.json can be written in a spec.
std::uint32_t read_seed(const Value& v, const std::string& what);
bool read_bool(const Value& v, const std::string& what);
double read_length(const Value& v, const ReadContext& ctx, const std::string& what);
double read_angle(const Value& v, const ReadContext& ctx, const std::string& what);
/// A direction: three unitless numbers.
Eigen::Vector3d read_vector(const Value& v, const std::string& what);
/// A point: three lengths.
Eigen::Vector3d read_point(const Value& v, const ReadContext& ctx, const std::string& what);
const Value& require_sequence(const Value& v, const std::string& what);

/// " (did you mean 'x'?)" for the name in `names` closest to `word`; empty when none is close.
std::string hint(const std::string& word, const std::vector<std::string>& names);
/// A document's `name`, and its `description` (free text) when `description` is given.
void read_common(const MapReader& r, std::string& name, std::string* description);
/// Throws at the second of two items with the same name.
/// "(first defined at FILE:L:C)"; for an item repeated from the same text (a YAML alias, a
/// `for:` whose items share a name), which has no other place, say so instead.
inline std::string first_place(const SourceLocation& first, const SourceLocation& again, const std::string& words) {
  if (first == again) return "(the same text makes it twice: a YAML alias, or a for: item whose name does not change)";
  return "(" + words + " " + first.str() + ")";
}

/// Where an item of a list was written, for what is said of the item as a whole (that it is a
/// duplicate): for an item a YAML alias repeats, the alias, not its anchor.
inline const SourceLocation& item_where(const Value& v) { return v.alias.file.empty() ? v.where : v.alias; }

template <typename T>
void check_unique(const std::vector<T>& items, const std::string& what) {
  std::map<std::string, SourceLocation> seen;
  for (const auto& it : items) {
    auto [pos, fresh] = seen.emplace(it.name, it.where);
    if (!fresh) throw SpecError(it.where, "duplicate " + what + " '" + it.name + "' " + first_place(pos->second, it.where, "first defined at"));
  }
}

/// Allowed keys per element, shared with the schema test.
const std::vector<std::pair<std::string, std::vector<std::string>>>& key_table();
std::vector<std::string> keys_of(const std::string& element);
/// For a task ("task") or a stage block ("stage.plan"): the keys of the other stage blocks that
/// it does not take, each with where it goes ("it is a key of the solve stage: ...").
const KeyAdvice* stage_key_advice(const std::string& element);

}  // namespace taskgrasp::grammar::detail
