// The text form of the equation-system IR: one module prints it and parses it back.
//
// Made for review: a header (format version, tool version, spec hash, task, form), then one
// `var` line per variable and one line per equation, in the system's deterministic order,
// numbers in the shortest form that parses back bit-exactly. parse_system(print_system(S)) == S.
//
//   taskgrasp-eqs 1
//   tool 0.1.0
//   spec 3f2a...
//   task scalpel.upholding           (a name with other characters in quotes: task "my task: v2")
//   form original
//   redundant 9
//   var index.proximal.r.x [-180.7, 180.7]
//   eq link.unit_c[index.proximal] @3.4: index.proximal.R.c.x^2 + index.proximal.R.c.y^2 + ... - 1 = 0
//   sq aux.sq[x] @3.27: sq[x] = x^2           (canonical form)
//   mul aux.mul[a,b] @3.28: mul[a,b] = a*b
//   bern contact.hand_patch[...].x @3.17: h.x = B(u, v; 2, 2; 8 8 8; 18 18 18; 28 28 28)
#pragma once

#include "taskgrasp/compiler/system.h"

#include <string>
#include <string_view>

namespace taskgrasp::compiler {

std::string print_system(const System& system);
/// Parses IR text; throws grammar::SpecError with file:line:col on malformed input.
System parse_system(std::string_view text, const std::string& file = "<ir>");
/// The polynomial as IR prints it (terms by descending degree, then by names).
std::string print_polynomial(const Polynomial& p, const System& system);
/// A task name as the header prints it: as it is when made of letters, digits, '_', '.' and
/// '-' (scalpel.upholding), else in double quotes with '"' and '\' escaped by a backslash.
std::string quoted_task_name(const std::string& name);

}  // namespace taskgrasp::compiler
