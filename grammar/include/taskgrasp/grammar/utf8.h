// UTF-8 checks: a spec file must be UTF-8 (YAML is), and so must every path a JSON artefact
// names (JSON is; nlohmann::json throws on any other byte).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace taskgrasp::grammar {

/// Offset of the first byte of `s` that does not begin a well-formed UTF-8 character
/// (overlong forms, surrogates and code points past U+10FFFF are not); npos when there is none.
std::size_t invalid_utf8_at(std::string_view s);

/// `s` with each byte that is not part of well-formed UTF-8 written as \xHH, for a message.
std::string escape_invalid_utf8(std::string_view s);

}  // namespace taskgrasp::grammar
