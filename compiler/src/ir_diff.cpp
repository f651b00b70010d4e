#include "taskgrasp/compiler/ir_diff.h"

#include "taskgrasp/compiler/ir_text.h"

#include <map>
#include <sstream>

namespace taskgrasp::compiler {
namespace {

/// Each equation's printed line (without the kind word), keyed by tag.
std::map<std::string, std::string> equation_lines(const System& s) {
  std::map<std::string, std::string> out;
  std::istringstream in(print_system(s));
  std::string line;
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    const std::string kw = line.substr(0, sp);
    if (kw != "eq" && kw != "sq" && kw != "mul" && kw != "bern") continue;
    const auto sp2 = line.find(' ', sp + 1);
    out[line.substr(sp + 1, sp2 - sp - 1)] = line;
  }
  return out;
}

std::string range_text(const Interval& r) { return "[" + std::to_string(r.lo) + ", " + std::to_string(r.hi) + "]"; }

}  // namespace

SystemDiff diff_systems(const System& before, const System& after) {
  SystemDiff d;
  auto header = [&](const std::string& what, const std::string& a, const std::string& b) {
    if (a != b) {
      d.lines.push_back("~ " + what + ": " + a + " -> " + b);
      ++d.changed;
    }
  };
  header("task", before.task, after.task);
  header("form", before.form == Form::kOriginal ? "original" : "canonical", after.form == Form::kOriginal ? "original" : "canonical");
  header("redundant", std::to_string(before.redundant), std::to_string(after.redundant));
  std::map<std::string, Interval> va, vb;
  for (const auto& v : before.variables) va[v.name] = v.range;
  for (const auto& v : after.variables) vb[v.name] = v.range;
  for (const auto& v : before.variables) {
    auto it = vb.find(v.name);
    if (it == vb.end()) {
      d.lines.push_back("- var " + v.name + " " + range_text(v.range));
      ++d.removed;
    } else if (!(it->second == v.range)) {
      d.lines.push_back("~ var " + v.name + ": " + range_text(v.range) + " -> " + range_text(it->second));
      ++d.changed;
    }
  }
  for (const auto& v : after.variables)
    if (!va.count(v.name)) {
      d.lines.push_back("+ var " + v.name + " " + range_text(v.range));
      ++d.added;
    }
  const auto ea = equation_lines(before), eb = equation_lines(after);
  for (const auto& e : before.equations) {
    auto it = eb.find(e.tag);
    if (it == eb.end()) {
      d.lines.push_back("- " + ea.at(e.tag));
      ++d.removed;
    } else if (it->second != ea.at(e.tag)) {
      d.lines.push_back("~ " + ea.at(e.tag));
      d.lines.push_back("  " + it->second);
      ++d.changed;
    }
  }
  for (const auto& e : after.equations)
    if (!ea.count(e.tag)) {
      d.lines.push_back("+ " + eb.at(e.tag));
      ++d.added;
    }
  return d;
}

}  // namespace taskgrasp::compiler
