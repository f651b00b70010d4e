// A YAML document as a tree of values that remember their source location.
//
// yaml-cpp's nodes know their line and column but not their file, and merging documents
// (inheritance, overrides) mixes nodes from several files; so every spec is first converted
// into this tree, where each value carries its own file:line:col. Templates, merges and the
// typed readers all work on it.
#pragma once

#include "taskgrasp/grammar/diagnostics.h"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace taskgrasp::grammar {

struct Value {
  enum class Kind { kNull, kScalar, kSequence, kMap };

  struct Entry;

  Kind kind = Kind::kNull;
  std::string text;      ///< scalar text, as written (unquoted)
  bool quoted = false;   ///< the scalar was quoted ('' or "")
  std::vector<Value> items;    ///< sequence items
  std::vector<Entry> entries;  ///< map entries, in document order
  SourceLocation where;
  /// For a value a YAML alias (`*name`) repeats: where that alias is written (`where` stays the
  /// anchor's, whose text it is). An empty file otherwise.
  SourceLocation alias;

  bool is_null() const { return kind == Kind::kNull; }
  bool is_scalar() const { return kind == Kind::kScalar; }
  bool is_sequence() const { return kind == Kind::kSequence; }
  bool is_map() const { return kind == Kind::kMap; }

  const Value* find(std::string_view key) const;
  Value* find(std::string_view key);
  void erase(std::string_view key);
  /// "a scalar", "a list", "a map" or "nothing", for messages.
  const char* kind_name() const;

  static Value scalar(std::string text, SourceLocation where);
};

struct Value::Entry {
  std::string key;
  SourceLocation key_where;
  Value value;
};

/// Parses YAML text into a Value tree. Syntax errors, duplicate keys, non-scalar keys and
/// runaway aliases throw SpecError at the offending position.
Value parse_yaml(std::string_view text, const std::string& file);

}  // namespace taskgrasp::grammar
