// Internal: going on after errors, item by item.
//
// A load with LoadOptions::max_errors > 1 reports every mistake it finds, not just the first:
// each reader wraps what may fail (a value, a list item, a section of a document) in one of
// these helpers, which record the error and leave out only what it spoils. A load that stops
// at the first error runs the same code and just throws. Templates, so header-visible to
// every document reader.
#pragma once

#include "document_store.h"
#include "reader.h"

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace taskgrasp::grammar::detail {

// A load that goes on after errors (LoadOptions::max_errors > 1) reads item by item: an error
// inside `read` is recorded and what `read` would have produced is left out. True when `read`
// recorded no error; the checks across items run only then, so a left-out item does not make
// errors of its own. A load that stops at the first error just runs `read`.
template <typename F>
bool recover(ReadContext& ctx, F&& read) {
  if (!ctx.store.collecting()) {
    read();
    return true;
  }
  const std::size_t before = ctx.store.error_count();
  try {
    read();
  } catch (const SpecError& e) {
    ctx.store.collect(e);
  } catch (const ItemAbandoned&) {
    return false;  // for a mistake recorded before `read` began (a misspelt key of its map)
  }
  return ctx.store.error_count() == before;
}

// Each item of a list, under recover(); true when none had an error. Items made from the same
// text (a `for:` item's expansions, a YAML alias) share their place: an error of a later one
// at a place where an earlier one already had an error is that mistake again, and is not
// reported again, even when its message names the item ('pad2' after 'pad1').
template <typename F>
bool each_item(ReadContext& ctx, const Value& list, F&& read) {
  bool ok = true;
  std::vector<std::pair<SourceLocation, std::size_t>> first_errors;  // (item's place, first error of its first copy)
  for (const auto& item : list.items) {
    const std::size_t before = ctx.store.error_count();
    ok &= recover(ctx, [&] { read(item); });
    const auto earlier = std::find_if(first_errors.begin(), first_errors.end(), [&](const auto& f) { return f.first == item.where; });
    if (earlier == first_errors.end()) {
      first_errors.push_back({item.where, before});
      continue;
    }
    for (std::size_t i = ctx.store.error_count(); i-- > before;)
      if (ctx.store.has_error_at(ctx.store.collected()[i], earlier->second, before)) ctx.store.drop_collected(i);
  }
  return ok;
}

// A section of a document (its links, its patches, ...) under recover(), so that a mistake in
// finding it (a misspelt key it needs) leaves out that section only; `read` returns whether
// its items were all read. True when the whole section was.
template <typename F>
bool section(ReadContext& ctx, F&& read) {
  bool items_ok = true;
  const bool ok = recover(ctx, [&] { items_ok = read(); });
  return ok && items_ok;
}

// The optional list `key` of a map as a section: each item under each_item(). True when the
// list is absent or the whole section was read.
template <typename F>
bool each_listed(ReadContext& ctx, const MapReader& r, const char* key, F&& read) {
  return section(ctx, [&] {
    const Value* list = r.get(key);
    return !list || each_item(ctx, require_sequence(*list, key), read);
  });
}

}  // namespace taskgrasp::grammar::detail
