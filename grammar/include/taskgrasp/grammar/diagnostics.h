// Diagnostics for the task-spec language: where in which file something is wrong, and why.
//
// Misuse and bad input are reported as a SpecError exception carrying a SourceLocation
// (file:line:col, 1-based) and the chain of `use:` references that led to the file, so the
// CLI can print `file:line:col: error: message` once, at the top. A load that goes on after
// errors (LoadOptions::max_errors) throws the first with the others attached, in the order
// found. Suspicious but legal input goes to a DiagnosticSink as a warning and loading
// continues.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace taskgrasp::grammar {

/// A file as the user would name it in a message: relative to the working directory when it
/// lies under it (the loader resolves every path to an absolute one, and `validate
/// specs/x.yaml` should answer `specs/x.yaml:3:1`, as a compiler does), else as it is.
std::string display_path(const std::string& file);

/// A position in a spec file. line and column are 1-based; line 0 means "whole file", column 0
/// "the whole line".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  /// "file:line:col" ("file:line" when column is 0, "file" when line is 0), the file as
  /// display_path shows it.
  std::string str() const;
  friend bool operator==(const SourceLocation&, const SourceLocation&) = default;
};

/// One link of an include chain: `location` is where `use:` names the next file.
using IncludeChain = std::vector<SourceLocation>;

enum class Severity { kWarning, kNote };

struct Diagnostic {
  Severity severity = Severity::kWarning;
  SourceLocation where;
  std::string message;
  std::string str() const;  ///< "file:line:col: warning: message"
};

/// Bad input: a message anchored at a source location. Caught once, at the CLI.
class SpecError : public std::runtime_error {
 public:
  SpecError(SourceLocation where, std::string message, IncludeChain chain = {});

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }
  const IncludeChain& chain() const { return chain_; }
  /// The full report: "file:line:col: error: message" plus one "  included from" line per
  /// link; then the same for each of more(), and a note if the load stopped at its limit.
  std::string report() const;
  /// report() with `warnings` among its lines in the order of the file: within one file by
  /// line and column, a warning in another file than the next error before it, as raised
  /// (a compiler's order, so that a warning at line 3 is not read after an error at line 40).
  std::string report_with(const std::vector<Diagnostic>& warnings) const;

  /// The errors after this one in the same load, in the order of the file (empty unless the
  /// load went on after errors). `stopped`: there were more than the load's limit; these are
  /// the first by place.
  const std::vector<SpecError>& more() const { return more_; }
  bool stopped() const { return stopped_; }
  void set_more(std::vector<SpecError> more, bool stopped);
  /// The warnings the load raised before it failed, in order: printed with the errors, as a
  /// compiler prints both (a follower's ignored value is news beside a typo elsewhere).
  const std::vector<Diagnostic>& warnings() const { return warnings_; }
  void set_warnings(std::vector<Diagnostic> warnings) { warnings_ = std::move(warnings); }

 private:
  SourceLocation where_;
  std::string message_;
  IncludeChain chain_;
  std::vector<SpecError> more_;
  bool stopped_ = false;
  std::vector<Diagnostic> warnings_;
};

/// Collects warnings in the order they were raised. Warnings at one place (the items a `for:`
/// makes from one text, a value a YAML alias repeats) are one warning, the first, which says
/// how many more there were: the text is fixed once.
class DiagnosticSink {
 public:
  void warn(SourceLocation where, std::string message);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  bool empty() const { return diagnostics_.empty(); }

 private:
  struct Raised {
    std::string first_message;  ///< as first raised at its place
    int repeats = 0;            ///< how many more were raised there
  };
  std::vector<Diagnostic> diagnostics_;
  std::vector<Raised> raised_;  ///< one per diagnostic
};

/// Closest candidate by edit distance, for "did you mean" hints; empty when nothing is close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace taskgrasp::grammar
