#include "taskgrasp/grammar/diagnostics.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace taskgrasp::grammar {

std::string display_path(const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path p(file);
  if (!p.is_absolute()) return file;
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (ec) return file;
  const fs::path rel = p.lexically_relative(cwd);
  if (rel.empty() || *rel.begin() == "..") return file;
  return rel.string();
}

std::string SourceLocation::str() const {
  const std::string shown = display_path(file);
  if (line <= 0) return shown;
  if (column <= 0) return shown + ":" + std::to_string(line);  // a line alone (TinyXML-2 gives no column)
  return shown + ":" + std::to_string(line) + ":" + std::to_string(column);
}

SpecError::SpecError(SourceLocation where, std::string message, IncludeChain chain)
    : std::runtime_error(where.str() + ": error: " + message),
      where_(std::move(where)),
      message_(std::move(message)),
      chain_(std::move(chain)) {}

namespace {

// One error's lines: the error, then the `use:` chain that led to its file.
std::string error_lines(const SourceLocation& where, const std::string& message, const IncludeChain& chain) {
  std::string out = where.str() + ": error: " + message;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) out += "\n  included from " + it->str();
  return out;
}

// An error and those attached after it, depth first, in report order.
void flatten(const SpecError& e, std::vector<const SpecError*>& out) {
  out.push_back(&e);
  for (const auto& m : e.more()) flatten(m, out);
}

bool before(const SourceLocation& a, const SourceLocation& b) {
  return a.file == b.file && (a.line < b.line || (a.line == b.line && a.column < b.column));
}

}  // namespace

std::string SpecError::report() const { return report_with({}); }

std::string SpecError::report_with(const std::vector<Diagnostic>& warnings) const {
  std::vector<const SpecError*> errors;
  flatten(*this, errors);
  std::string out;
  std::size_t w = 0;
  auto line = [&out](const std::string& text) { out += (out.empty() ? "" : "\n") + text; };
  for (const SpecError* e : errors) {
    // The warnings before this error: those of another file, and those earlier in its own.
    for (; w < warnings.size() && (warnings[w].where.file != e->where_.file || before(warnings[w].where, e->where_)); ++w)
      line(warnings[w].str());
    line(error_lines(e->where_, e->message_, e->chain_));
  }
  for (; w < warnings.size(); ++w) line(warnings[w].str());
  if (stopped_) line(display_path(where_.file) + ": note: there are more errors; these are the first " + std::to_string(1 + more_.size()));
  return out;
}

void SpecError::set_more(std::vector<SpecError> more, bool stopped) {
  more_ = std::move(more);
  stopped_ = stopped;
}

std::string Diagnostic::str() const {
  return where.str() + (severity == Severity::kWarning ? ": warning: " : ": note: ") + message;
}

void DiagnosticSink::warn(SourceLocation where, std::string message) {
  for (std::size_t k = 0; k < diagnostics_.size(); ++k) {
    if (!(diagnostics_[k].where == where)) continue;
    Raised& r = raised_[k];
    if (message == r.first_message) return;  // the very same warning again
    ++r.repeats;
    diagnostics_[k].message = r.first_message + " (and " + std::to_string(r.repeats) + " more like it at this place: " +
                              (r.repeats == 1 ? "an item" : "items") + " made from the same text)";
    return;
  }
  raised_.push_back({message, 0});
  diagnostics_.push_back({Severity::kWarning, std::move(where), std::move(message)});
}

namespace {
// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
// adjacent letters each cost 1, so the common typo "axsi" is as close to "axis" as "axes".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t w = b.size() + 1;
  std::vector<std::size_t> d((a.size() + 1) * w);
  for (std::size_t i = 0; i <= a.size(); ++i) d[i * w] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = d[(i - 1) * w + j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      std::size_t best = std::min({d[(i - 1) * w + j] + 1, d[i * w + j - 1] + 1, sub});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) best = std::min(best, d[(i - 2) * w + j - 2] + 1);
      d[i * w + j] = best;
    }
  }
  return d[a.size() * w + b.size()];
}
}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  constexpr std::size_t kMaxLength = 256;  // no hints for absurdly long names (the table is quadratic)
  if (word.size() > kMaxLength) return best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    if (c.size() > kMaxLength) continue;
    const std::size_t longer = std::max(word.size(), c.size()), shorter = std::min(word.size(), c.size());
    if (longer - shorter >= best_distance) continue;  // the distance is at least the length difference
    const std::size_t d = edit_distance(word, c);
    // And at least half of the longer name kept: any one-letter name is one edit from any other
    // ('x' is no near miss of 'r'), while 'rr' is one of 'r'.
    if (d < best_distance && 2 * d <= longer) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace taskgrasp::grammar
