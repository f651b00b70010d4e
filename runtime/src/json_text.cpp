#include "json_text.h"

#include "taskgrasp/grammar/file_digest.h"
#include "taskgrasp/grammar/utf8.h"
#include "taskgrasp/runtime/run_directory.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace taskgrasp::runtime::detail {

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  // The shortest round-trip digits d1.d2...dk and exponent e: x = 0.d1...dk * 10^n, n = e + 1.
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
  std::string text(buf, r.ptr);
  std::string out;
  if (text[0] == '-') {
    out = "-";
    text.erase(0, 1);
  }
  const std::size_t e_at = text.find('e');
  std::string digits = text.substr(0, e_at);
  if (digits.size() > 1) digits.erase(1, 1);  // the '.'
  const int n = std::atoi(text.c_str() + e_at + 1) + 1;
  const int k = static_cast<int>(digits.size());
  constexpr int kMinExp = -4, kMaxExp = 15;  // nlohmann's bounds for fixed notation
  if (k <= n && n <= kMaxExp) return out + digits + std::string(static_cast<std::size_t>(n - k), '0') + ".0";
  if (0 < n && n <= kMaxExp) return out + digits.substr(0, static_cast<std::size_t>(n)) + "." + digits.substr(static_cast<std::size_t>(n));
  if (kMinExp < n && n <= 0) return out + "0." + std::string(static_cast<std::size_t>(-n), '0') + digits;
  out += digits.substr(0, 1);
  if (k > 1) out += "." + digits.substr(1);
  const int exponent = n - 1;
  const std::string magnitude = std::to_string(std::abs(exponent));
  return out + "e" + (exponent < 0 ? "-" : "+") + (magnitude.size() < 2 ? "0" : "") + magnitude;
}

namespace {
// nlohmann's escaping; a string not UTF-8 (a path under a Latin-1 directory name) made it
// throw type_error 316, an internal error. JSON holds only UTF-8, and a path written with
// U+FFFD in its place would name another file: the run is refused (exit 2).
std::string string_text(const std::string& s) {
  if (grammar::invalid_utf8_at(s) != std::string::npos)
    throw UsageError("an artefact would name '" + grammar::escape_invalid_utf8(s) +
                     "', which is not UTF-8 as JSON must be; rename the file or directory");
  return nlohmann::ordered_json(s).dump();
}

void write(const nlohmann::ordered_json& j, int depth, std::string& out) {
  const std::string indent(static_cast<std::size_t>(2 * (depth + 1)), ' '), close(static_cast<std::size_t>(2 * depth), ' ');
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::object: {
      if (j.empty()) {
        out += "{}";
        return;
      }
      out += "{\n";
      bool first = true;
      for (const auto& [key, value] : j.items()) {
        out += (first ? "" : ",\n") + indent + string_text(key) + ": ";
        write(value, depth + 1, out);
        first = false;
      }
      out += "\n" + close + "}";
      return;
    }
    case nlohmann::ordered_json::value_t::array: {
      if (j.empty()) {
        out += "[]";
        return;
      }
      out += "[\n";
      for (std::size_t i = 0; i < j.size(); ++i) {
        out += (i ? ",\n" : "") + indent;
        write(j[i], depth + 1, out);
      }
      out += "\n" + close + "]";
      return;
    }
    case nlohmann::ordered_json::value_t::number_float: out += json_number(j.get<double>()); return;
    case nlohmann::ordered_json::value_t::string: out += string_text(j.get_ref<const std::string&>()); return;
    default: out += j.dump();  // integers, booleans, null
  }
}
}  // namespace

std::string json_text(const nlohmann::ordered_json& j) {
  std::string out;
  write(j, 0, out);
  return out + "\n";
}

namespace {
constexpr std::string_view kSealKey = "\"manifest_sha256\": \"";
constexpr std::size_t kDigestChars = 64;
}  // namespace

std::string sealed_manifest_text(nlohmann::ordered_json manifest) {
  manifest.erase("manifest_sha256");
  manifest["manifest_sha256"] = std::string(kDigestChars, '0');
  std::string text = json_text(manifest);
  const std::size_t at = text.rfind(kSealKey);
  text.replace(at + kSealKey.size(), kDigestChars, grammar::sha256_hex(text));
  return text;
}

std::optional<bool> manifest_seal_holds(std::string text) {
  const std::size_t at = text.rfind(kSealKey);
  if (at == std::string::npos || text.size() < at + kSealKey.size() + kDigestChars) return std::nullopt;
  const std::string digest = text.substr(at + kSealKey.size(), kDigestChars);
  text.replace(at + kSealKey.size(), kDigestChars, std::string(kDigestChars, '0'));
  return grammar::sha256_hex(text) == digest;
}

}  // namespace taskgrasp::runtime::detail
