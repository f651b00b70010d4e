#include "reference.h"

#include <algorithm>

namespace taskgrasp::grammar::detail {

// "'a', 'b' and 'c'"; past eight names, the first eight and how many more.
std::string quoted_list(const std::vector<std::string>& names) {
  constexpr std::size_t kShown = 8;
  std::string out;
  const std::size_t shown = std::min(names.size(), kShown);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i > 0) out += i + 1 == shown && names.size() <= kShown ? " and " : ", ";
    out += "'" + names[i] + "'";
  }
  if (names.size() > kShown) out += " and " + std::to_string(names.size() - kShown) + " more";
  return out;
}

std::string expect_kind(const Value& doc, const std::string& wanted) {
  const Value* k = doc.find("kind");
  if (!k) throw SpecError(doc.where, "document is missing required key 'kind'");
  const std::string kind = read_string(*k, "kind");
  static const std::vector<std::string> kinds = {"hand", "object", "arm", "scene", "task"};
  if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end())
    throw SpecError(k->where, "unknown kind '" + kind + "'" + hint(kind, kinds));
  if (!wanted.empty() && kind != wanted) throw SpecError(k->where, "expected " + a_or_an(wanted) + " document, found kind '" + kind + "'");
  return kind;
}

}  // namespace taskgrasp::grammar::detail
