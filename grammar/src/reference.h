// Internal: a document's references to other documents, and each document's `kind:`.
//
// A task names its hand, object, arm and scene by a path, by {use, with, override}, or inline.
// read_reference() loads, merges and reads the one referred to, under the referring file's
// chain, so that its errors point back through the reference; and when an override's item
// matched no name and the result is then wrong, it reports the likely misspelling where the
// user wrote it. A template over the reader of the kind referred to, so header-visible.
#pragma once

#include "document_store.h"
#include "reader.h"
#include "taskgrasp/grammar/loader.h"

#include <cstddef>
#include <string>
#include <vector>

namespace taskgrasp::grammar::detail {

/// "'a', 'b' and 'c'"; past eight names, the first eight and how many more.
std::string quoted_list(const std::vector<std::string>& names);
/// The document's `kind`, checked to be a known kind and, unless `wanted` is empty, `wanted`.
std::string expect_kind(const Value& doc, const std::string& wanted);

// A `hand:`/`object:`/... value: a path, {use, with, override}, or an inline document.
template <typename Reader>
auto read_reference(const Value& v, ReadContext& ctx, const std::string& kind, Reader reader) {
  const Value* path = nullptr;
  const Value* with = nullptr;
  const Value* over = nullptr;
  if (v.is_scalar()) {
    path = &v;
  } else if (v.is_map() && v.find("use")) {
    MapReader r(v, "a reference to " + a_or_an(kind), keys_of("reference_to"), ctx);
    path = &r.require("use");
    with = r.get("with");
    over = r.get("override");
    if (!path->is_scalar()) throw SpecError(path->where, "'use' must name a file");
  } else if (v.is_map()) {
    Value doc = v;
    if (!doc.find("kind")) doc.entries.insert(doc.entries.begin(), {"kind", v.where, Value::scalar(kind, v.where)});
    expect_kind(doc, kind);
    doc.erase("kind");
    doc.entries.insert(doc.entries.begin(), {"kind", v.where, Value::scalar(kind, v.where)});
    // The inline document's own `units:` apply to its values (they carry the outer file's name);
    // what it does not declare falls back to the outer file's units.
    const std::string file = v.where.file;
    const Units saved = ctx.store.units(file);
    Units inner = read_units(doc);
    if (inner.to_mm == 0.0) inner.to_mm = saved.to_mm;
    if (inner.to_rad == 0.0) inner.to_rad = saved.to_rad;
    ctx.store.set_units(file, inner);
    try {
      auto out = reader(doc, ctx);
      ctx.store.set_units(file, saved);
      return out;
    } catch (...) {
      ctx.store.set_units(file, saved);
      throw;
    }
  } else {
    throw SpecError(v.where, kind + " must be a file name or {use: file, with: ..., override: ...}");
  }
  const auto file = ctx.store.resolve(path->text, path->where.file, path->where);
  Value doc = ctx.store.load(file, with, path->where);
  // A document of another kind: the mistake is the reference, so report it here.
  if (const Value* k = doc.find("kind"); k && k->is_scalar() && k->text != kind) {
    static const std::vector<std::string> kinds = {"hand", "object", "arm", "scene", "task"};
    if (std::find(kinds.begin(), kinds.end(), k->text) != kinds.end())
      throw SpecError(path->where, "expected " + a_or_an(kind) + " document, but '" + path->text + "' is " + a_or_an(k->text));
  }
  std::vector<AppendedNearMiss> near_misses;
  if (over) {
    if (!over->is_map()) throw SpecError(over->where, "'override' must be a map");
    deep_merge(doc, *over, &near_misses);
  }
  using Result = decltype(reader(doc, ctx));
  Result out;
  // An override item whose name matches nothing is added as a new item; when the result is
  // then wrong, the likely cause is a misspelt name: say so where the user wrote it. An error
  // on the added item's line is its own when its name is close to one there; an error at the
  // list it was added to (a count of items) is its own whatever its name.
  const auto cause = [&](const SpecError& e) -> const AppendedNearMiss* {
    for (const AppendedNearMiss& m : near_misses)
      if ((!m.hint.empty() && e.where().file == m.where.file && e.where().line == m.where.line) || e.where() == m.list) return &m;
    return nullptr;
  };
  const auto near_miss = [&](const AppendedNearMiss& m, const SpecError& e) {
    std::string guess;
    if (!m.hint.empty()) guess = "did you mean '" + m.hint + "'?";
    else guess = "the names there are " + quoted_list(m.names);
    return SpecError(m.where, "override names '" + m.name + "', which matches nothing here, so it was added as a new item (" + guess +
                                  "); then, at " + e.where().str() + ": " + e.message());
  };
  const std::size_t first_error = ctx.store.error_count();
  try {
    ctx.store.within(path->where, file.string(), [&] {
      expect_kind(doc, kind);
      out = reader(doc, ctx);
    });
  } catch (const SpecError& e) {
    if (ctx.store.collecting()) throw;
    if (const AppendedNearMiss* m = cause(e)) throw near_miss(*m, e);
    // Stopping at the first error, a close name elsewhere is still the likeliest cause.
    for (const AppendedNearMiss& m : near_misses)
      if (!m.hint.empty()) throw near_miss(m, e);
    throw;
  }
  // Going on after errors, each error is matched to its added item by place.
  for (std::size_t i = first_error; i < ctx.store.error_count(); ++i)
    if (const AppendedNearMiss* m = cause(ctx.store.collected()[i])) ctx.store.replace_collected(i, near_miss(*m, ctx.store.collected()[i]));
  return out;
}

}  // namespace taskgrasp::grammar::detail
