// Template expressions: the `${...}` of the spec language (docs/spec-language.md, Templates).
//
// Arithmetic over numbers and named parameters, evaluated in double precision at load time.
// Kept deliberately small: no assignment, no strings, no loops; a spec stays data.
#pragma once

#include "taskgrasp/grammar/diagnostics.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace taskgrasp::grammar {

/// Looks a parameter up by dotted name; nullopt when it does not exist or is not a number.
using NumberLookup = std::function<std::optional<double>(const std::string& name)>;
/// The names an expression may use there (parameters, loop variables), asked for only when a
/// name is unknown, for the "did you mean" of its message.
using KnownNames = std::function<std::vector<std::string>()>;

/// Evaluates one expression (the text between `${` and `}`). Errors throw SpecError at `where`;
/// an unknown name gets a hint from `known`, when given.
double evaluate_expression(std::string_view expression, const NumberLookup& lookup, const SourceLocation& where,
                           const KnownNames& known = {});

/// Shortest decimal text that parses back to exactly `x` (std::to_chars), e.g. 0.1, 145.43, 1e-07.
std::string format_number(double x);

/// A number for a message line, `digits` significant digits (%g): "30", "0.3512", "1.1e-16".
std::string format_significant(double x, int digits);

/// An angle in radians as degrees for a message, six significant digits, no unit: "133.5".
std::string format_degrees(double rad);

/// Parses a decimal number (whole text); nullopt when it is not one.
std::optional<double> parse_number(std::string_view text);

}  // namespace taskgrasp::grammar
