// taskgrasp: the command line. Thin by design: parses arguments, calls the runtime, maps
// outcomes to exit codes (0 ok, 1 `diff` found a difference, 2 bad input or usage, 3 proven
// infeasible, 4 limit reached without an answer, 70 internal error) and prints errors once, here.
#include "taskgrasp/compiler/ir_diff.h"
#include "taskgrasp/compiler/ir_text.h"
#include "taskgrasp/compiler/planner_config.h"
#include "taskgrasp/grammar/expression.h"
#include "taskgrasp/grammar/utf8.h"
#include "taskgrasp/runtime/compiled_task.h"
#include "taskgrasp/runtime/run_directory.h"
#include "taskgrasp/runtime/stage.h"

#ifdef TASKGRASP_HAS_PLANNER
#include "taskgrasp/planner/approach_planner.h"
#endif

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>

#include <unistd.h>

namespace {

using namespace taskgrasp;
namespace fs = std::filesystem;

// kInternal is EX_SOFTWARE (sysexits.h), apart from diff's 1 as in diff(1).
enum Exit { kOk = 0, kDifferent = 1, kBadInput = 2, kInfeasible = 3, kLimit = 4, kInternal = 70 };
// Errors one spec load reports before it stops (every verb, not only validate).
constexpr int kMaxErrors = 20;

// Progress lines on stderr, each over the last, when stderr is a terminal; none otherwise.
runtime::Progress terminal_progress() {
  if (!isatty(fileno(stderr))) return {};
  return [](const std::string& line) {
    static std::size_t shown = 0;
    std::cerr << '\r' << line << std::string(shown > line.size() ? shown - line.size() : 0, ' ') << (line.empty() ? "\r" : "")
              << std::flush;
    shown = line.size();
  };
}

void print_warnings(const grammar::LoadedSpec& s) {
  for (const auto& w : s.warnings) std::cerr << w.str() << "\n";
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw runtime::UsageError("cannot read " + p.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int exit_for(runtime::StageStatus s) {
  switch (s) {
    case runtime::StageStatus::kOk: return kOk;
    case runtime::StageStatus::kInfeasible: return kInfeasible;
    case runtime::StageStatus::kLimit:
    case runtime::StageStatus::kUnreachable:
    case runtime::StageStatus::kRejected: return kLimit;
  }
  return kInternal;
}

// An equation file: named .eqs, or (renamed) opening with the IR's first line.
bool is_eqs(const std::string& path) {
  if (path.size() > 4 && path.substr(path.size() - 4) == ".eqs") return true;
  std::error_code ec;
  if (path == "-" || !fs::is_regular_file(path, ec)) return false;  // a pipe is read once, by its reader
  std::string first_line;
  if (std::ifstream in(path); in) std::getline(in, first_line);
  return first_line.rfind("taskgrasp-eqs ", 0) == 0;
}

// One side of `taskgrasp diff`: an equation system, and for a task its planner configuration.
struct DiffSide {
  compiler::System system;
  std::string planner_yaml;  ///< empty for an .eqs file
};

DiffSide diff_side(const std::string& path, const grammar::LoadOptions& opts, bool canonical) {
  if (is_eqs(path)) return {compiler::parse_system(read_file(path), path), ""};
  // An artefact is not a spec: say what diff compares rather than "missing key 'kind'".
  std::string first_line;
  if (std::ifstream in(path); in) std::getline(in, first_line);
  if (!first_line.empty() && first_line[0] == '{')  // grasp.json, path.json, manifest.json, summary.json
    throw runtime::UsageError(path + " is a JSON artefact, not a spec; diff compares two task specs or two .eqs files");
  if (first_line.rfind("# taskgrasp stage configuration", 0) == 0 || first_line.rfind("# taskgrasp planner configuration", 0) == 0)
    throw runtime::UsageError(path + " is a planner.yaml artefact, not a spec; diff compares two task specs (which includes their "
                              "planner.yaml) or two .eqs files; compare two planner.yaml files with diff(1)");
  grammar::LoadedSpec loaded = grammar::load_spec_file(path, opts);
  if (!std::holds_alternative<grammar::TaskSpec>(loaded.spec))
    throw runtime::UsageError("diff compares two tasks or two .eqs files; " + path + " is " + grammar::a_or_an(grammar::kind_of(loaded.spec)) +
                              " (diff two tasks that use it)");
  runtime::CompiledTask t = runtime::compile_task(std::move(loaded));
  print_warnings(t.loaded);
  // Paths in it relative to the task file's own directory (the file as loaded: absolute, links
  // resolved), as a run directory's are relative to it: the same task in two checkouts names
  // the same files wherever the checkouts are and wherever diff runs.
  const fs::path task_dir = fs::path(t.loaded.files.front()).parent_path();
  std::string yaml = compiler::planner_yaml(t.task(), t.loaded.content_hash, task_dir, compiler::stage_settings(t.task()));
  return {canonical ? t.canonical : t.original, std::move(yaml)};
}

// The files a run reads, as its JSON artefacts would name them, must be UTF-8 (JSON is):
// said before the stages run rather than after a solve (json_text refuses one too).
void require_utf8_paths(const runtime::CompiledTask& t, const runtime::RunDirectory& out) {
  for (const auto& f : t.loaded.files)
    if (const std::string named = out.path_to(f); grammar::invalid_utf8_at(named) != std::string::npos)
      throw runtime::UsageError(grammar::escape_invalid_utf8(f) + ": this path is not UTF-8, and the run's JSON artefacts (UTF-8) would name it (" +
                                grammar::escape_invalid_utf8(named) + "); rename the file or directory");
}

// The planner configuration's provenance line (the spec's hash) and its task name (the
// system diff's header has it) are not part of what a diff reports.
bool provenance_line(const std::string& line) { return line.rfind("spec: ", 0) == 0 || line.rfind("task: ", 0) == 0; }

}  // namespace

int main(int argc, char** argv) {
  const CLI::Validator positive(
      [](std::string& v) {
        try {
          std::size_t used = 0;
          const double x = std::stod(v, &used);
          if (used == v.size() && x > 0 && std::isfinite(x)) return std::string();
        } catch (const std::exception&) {
        }
        return "must be a positive number, not '" + v + "'";
      },
      "POSITIVE");
  // Decimal digits only: CLI11 reads 010 as octal 8 and 0x10 as 16, where a spec refuses both.
  const CLI::Validator decimal(
      [](std::string& v) {
        const bool ok = !v.empty() && v.size() <= 10 && std::all_of(v.begin(), v.end(), [](unsigned char c) { return std::isdigit(c); }) &&
                        std::stoull(v) <= 4294967295ULL;
        if (!ok) return "must be a whole number from 0 to 4294967295 in decimal, not '" + v + "'";
        v = std::to_string(std::stoull(v));  // 010 is ten: no leading zero reaches CLI11's octal
        return std::string();
      },
      "SEED");
  // The spec's max_boxes, as grammar::detail::read_int reads it: a whole number (1e3 is one),
  // positive, at most 1e9; CLI11 alone capped 99999999999999999999 at 2^63 - 1.
  const CLI::Validator box_count(
      [](std::string& v) {
        const std::optional<double> parsed = grammar::parse_number(v);
        if (!parsed) return "must be a number, not '" + v + "'";
        const double x = *parsed;
        if (x != std::floor(x)) return "must be a whole number, not '" + v + "'";
        if (std::abs(x) > 1e9) return "must be a whole number of at most 1e9 in size, not '" + v + "'";
        if (!(x > 0)) return "must be positive, not '" + v + "'";
        v = std::to_string(static_cast<long>(x));
        return std::string();
      },
      "BOXES");
  CLI::App app{"taskgrasp " + runtime::tool_version() +
               ": compiles grasp-task specs into polynomial equation systems (Rosales 2012) and runs the solver pipeline"};
  app.require_subcommand(1);
  app.fallthrough();  // -I after the verb, too: `taskgrasp validate -I specs my_task.yaml`
  app.set_version_flag("--version", runtime::tool_version());
  std::vector<std::string> include_dirs;
  app.add_option("-I,--include", include_dirs, "extra directory to search for referenced specs (repeatable)")
      ->check(CLI::ExistingDirectory)
      ->allow_extra_args(false);  // one directory per -I: `-I specs task.yaml` leaves task.yaml to the verb

  std::vector<std::string> validate_specs;
  auto* validate = app.add_subcommand("validate", "check spec files; reports their errors as file:line:col (at most 20 per file)");
  validate->add_option("SPEC", validate_specs, "spec files (hand, object, arm, scene or task; or .eqs equation files, as diff reads them); - reads standard input")->required();

  std::string spec, out_dir;
  bool force = false;
  std::optional<unsigned> seed;  // given: overrides every stage block's seed
  auto* compile = app.add_subcommand("compile", "compile a task into DIR/system.eqs, system.canonical.eqs, planner.yaml, summary.json");
  compile->add_option("SPEC", spec, "task spec")->required();
  compile->add_option("-o,--output", out_dir, "output directory")->required();
  compile->add_flag("--force", force, "replace an earlier run in the output directory");

  auto* run = app.add_subcommand("run", "run the task's stages into a run directory: compile, solve (grasp.json), quality (quality.json, when the task has criteria), plan (path.json, when it has an arm, a scene and a plan block)");
  run->add_option("SPEC", spec, "task spec")->required();
  run->add_option("-o,--output", out_dir, "run directory")->required();
  run->add_flag("--force", force, "replace an earlier run in the output directory");
  run->add_option("--seed", seed, "random seed of every stage (default: each stage block's, else 1)")->transform(decimal);

  runtime::SolveLimits limits;
  auto* solve = app.add_subcommand("solve", "find a kinematically feasible grasp (thesis §3.3) into DIR/grasp.json, or prove none exists");
  solve->add_option("SPEC", spec, "task spec")->required();
  solve->add_option("-o,--output", out_dir, "output directory")->required();
  solve->add_flag("--force", force, "replace an earlier run in the output directory");
  solve->add_option("--max-time", limits.max_seconds, "seconds before giving up (exit 4); default: the spec's, else 60")
      ->check(positive);
  solve->add_option("--max-boxes", limits.max_boxes, "boxes before giving up (exit 4), at most 1e9")->transform(box_count);
  solve->add_option("--seed", seed, "random seed (default: the spec's, else 1)")->transform(decimal);
  const CLI::Range thread_count(1, grammar::kMaxThreads);
  solve->add_option("--threads", limits.threads, "worker threads (default 2, on any machine); same seed and threads, same bytes")
      ->check(thread_count);
  run->add_option("--max-time", limits.max_seconds, "seconds before each stage (solve, plan) gives up")->check(positive);
  run->add_option("--max-boxes", limits.max_boxes, "solve stage: boxes before giving up, at most 1e9")->transform(box_count);
  run->add_option("--threads", limits.threads, "solve stage: worker threads")->check(thread_count);

  runtime::PlanLimits plan_limits;
  auto* plan = app.add_subcommand("plan", "plan an approach path for the hand on the arm (thesis ch.7) into DIR/path.json");
  plan->add_option("SPEC", spec, "approach task spec (arm, scene, stages.plan)")->required();
  plan->add_option("-o,--output", out_dir, "output directory")->required();
  plan->add_flag("--force", force, "replace an earlier run in the output directory");
  plan->add_option("--max-time", plan_limits.max_seconds, "seconds before giving up (exit 4); default: the spec's, else 10")
      ->check(positive);
  plan->add_option("--seed", seed, "random seed (default: the spec's, else 1); same seed, same path")->transform(decimal);
  plan->add_option("--grasp", plan_limits.grasp_file, "grasp.json to take the goal from (when the plan block has no goal)")
      ->check(CLI::ExistingFile);

  std::string diff_a, diff_b;
  bool canonical = false;
  auto* diff = app.add_subcommand("diff", "semantic diff of two tasks (equations, then planner configuration) or two .eqs files; exit 0 when equal, 1 when different");
  diff->add_option("A", diff_a, "task spec or .eqs file")->required();
  diff->add_option("B", diff_b, "task spec or .eqs file")->required();
  diff->add_flag("--canonical", canonical, "compare the canonical forms (specs only)");
  compiler::DiffOptions diff_options;
  diff->add_option("--tolerance", diff_options.tolerance,
                   "treat ranges and coefficients within this tolerance as equal (e.g. 1e-12 for rounding noise): a coefficient relative to its "
                   "equation's largest, any other number to max(1, |a|, |b|); whole numbers (seeds, counts) stay exact; default exact")
      ->check(positive);

  // A misspelt verb or option, said before CLI11 parses: it would say only "A subcommand is
  // required" for a verb or for `taskgrasp --bogus`, and "not expected: 3 --seed" (backwards)
  // for `compile --seed 3`.
  std::vector<std::string> verbs;
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) verbs.push_back(sub->get_name());
  const auto option_names = [](const CLI::App& a) {
    std::vector<std::string> names;
    for (const CLI::Option* o : a.get_options()) {
      for (const auto& n : o->get_lnames()) names.push_back("--" + n);
      for (const auto& n : o->get_snames()) names.push_back("-" + n);
    }
    return names;
  };
  const CLI::App* verb = nullptr;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;  // positionals only from here
    if (a.size() > 1 && a[0] == '-') {
      std::string name = a.substr(0, a.find('='));               // --seed=3
      if (name.rfind("--", 0) != 0 && name.size() > 2) name.resize(2);  // -ofoo, -Ispecs
      const CLI::Option* o = verb ? verb->get_option_no_throw(name) : nullptr;
      if (!o) o = app.get_option_no_throw(name);
      if (o) {
        if (o->get_items_expected_min() > 0 && name.size() == a.size()) ++i;  // its value is the next argument
        continue;
      }
      if (!verb) {
        const std::string hint = grammar::closest_match(name, option_names(app));
        std::cerr << "taskgrasp: error: unknown option '" << name << "'" << (hint.empty() ? "" : " (did you mean '" + hint + "'?)")
                  << "; an option of a command goes after it, e.g. taskgrasp run SPEC -o DIR --seed 3 (taskgrasp --help)\n";
        return kBadInput;
      }
      std::vector<std::string> takers;
      for (const auto& v : verbs)
        if (app.get_subcommand(v)->get_option_no_throw(name)) takers.push_back(v);
      std::cerr << "taskgrasp: error: " << verb->get_name() << " takes no " << name;
      if (!takers.empty()) {
        std::string list;
        for (std::size_t k = 0; k < takers.size(); ++k) list += (k == 0 ? "" : k + 1 == takers.size() ? " and " : ", ") + takers[k];
        std::cerr << " (" << list << (takers.size() == 1 ? " takes it" : " take it") << ")";
      } else {
        std::vector<std::string> names = option_names(*verb);
        const std::vector<std::string> global = option_names(app);
        names.insert(names.end(), global.begin(), global.end());
        const std::string hint = grammar::closest_match(name, names);
        std::cerr << (hint.empty() ? "" : " (did you mean '" + hint + "'?)");
      }
      std::cerr << "; taskgrasp " << verb->get_name() << " --help lists its options\n";
      return kBadInput;
    }
    if (verb) continue;  // a positional of the verb
    if (std::find(verbs.begin(), verbs.end(), a) == verbs.end()) {
      const std::string hint = grammar::closest_match(a, verbs);
      std::cerr << "taskgrasp: error: unknown command '" << a << "'" << (hint.empty() ? "" : " (did you mean '" + hint + "'?)")
                << "; the commands are";
      for (const auto& v : verbs) std::cerr << " " << v;
      std::cerr << " (taskgrasp --help)\n";
      return kBadInput;
    }
    verb = app.get_subcommand(a);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }

  runtime::RunDirectory::remove_staging_on_interrupt();
#ifdef TASKGRASP_HAS_PLANNER
  planner::set_ompl_logging(planner::OmplLogging::kWarnings);  // OMPL's INFO lines are not for our users
#endif
  for (const auto* arg : {&spec, &diff_a, &diff_b})
    if (*arg == "-") {
      std::cerr << "taskgrasp: error: - (standard input) is read by validate only; give " << app.get_subcommands().front()->get_name()
                << " a spec file\n";
      return kBadInput;
    }
  std::vector<fs::path> dirs(include_dirs.begin(), include_dirs.end());
  grammar::LoadOptions opts = runtime::default_load_options(dirs);
  opts.max_errors = kMaxErrors;
  try {
    if (*validate) {
      int status = kOk;
      if (std::count(validate_specs.begin(), validate_specs.end(), "-") > 1)
        throw runtime::UsageError("- (standard input) can be validated once");
      std::set<std::string> warned;
      for (const auto& s : validate_specs) {
        try {
          if (is_eqs(s)) {  // an equation file (a system.eqs edited by hand): read as diff reads it
            const compiler::System system = compiler::parse_system(read_file(s), s);
            std::cout << s << ": ok (equation system: " << system.variables.size() << " variables, " << system.equations.size()
                      << " equations)\n";
            continue;
          }
          // - is standard input; its references are found from the working directory.
          const auto loaded = s == "-" ? grammar::load_spec_text(std::string(std::istreambuf_iterator<char>(std::cin), {}), "<stdin>", opts)
                                       : grammar::load_spec_file(s, opts);
          for (const auto& w : loaded.warnings)  // once: an object validated with a task that uses it
            if (warned.insert(w.str()).second) std::cerr << w.str() << "\n";
          runtime::check_runnable(loaded);
          std::cout << s << ": ok (" << grammar::kind_of(loaded.spec) << ")\n";
        } catch (const grammar::SpecError& e) {
          std::vector<grammar::Diagnostic> fresh;  // each warning once across the files
          for (const auto& w : e.warnings())
            if (warned.insert(w.str()).second) fresh.push_back(w);
          std::cerr << e.report_with(fresh) << "\n";
          status = kBadInput;
        }
      }
      return status;
    }
    if (*plan) {
#ifdef TASKGRASP_HAS_PLANNER
      runtime::RunDirectory out(out_dir, force);
      const runtime::CompiledTask task = runtime::compile_task_file(spec, opts);
      print_warnings(task.loaded);
      require_utf8_paths(task, out);
      if (!task.task().arm || !task.task().scene)
        throw runtime::UsageError(spec + ": the plan verb needs a task with `arm:` and `scene:`");
      std::vector<std::unique_ptr<runtime::Stage>> stages;
      stages.push_back(runtime::make_plan_stage(plan_limits));
      const runtime::PipelineResult r = runtime::run_pipeline(task, stages, out, seed, terminal_progress());
      out.commit();
      if (!r.message.empty()) std::cerr << "taskgrasp: " << r.message << "\n";
      for (const auto& line : r.summaries) std::cout << line << "\n";
      std::cout << "wrote " << out.target().string() << "/path.json\n";
      return exit_for(r.status);
#else
      throw runtime::UsageError("this taskgrasp was built without the planner (TASKGRASP_PLANNER=OFF)");
#endif
    }
    if (*compile || *run || *solve) {
      runtime::RunDirectory out(out_dir, force);
      const runtime::CompiledTask task = runtime::compile_task_file(spec, opts);
      print_warnings(task.loaded);
      // What validate refuses in the plan block (a scene that cannot be, a colliding start) is
      // refused here too, before any stage runs: the solve stage may need it (reach: refuse).
      runtime::check_plan_stage_inputs(task.task());
      require_utf8_paths(task, out);
      std::vector<std::unique_ptr<runtime::Stage>> stages;
      if (*compile) stages.push_back(runtime::make_compile_stage());
      else if (*solve) stages.push_back(runtime::make_solve_stage(limits));
      else {
        runtime::PlanLimits run_plan_limits;
        run_plan_limits.max_seconds = limits.max_seconds;
        stages = runtime::available_stages(task.task(), limits, run_plan_limits);
      }
      const runtime::PipelineResult r = runtime::run_pipeline(task, stages, out, seed, terminal_progress());
      out.commit();
      if (!r.message.empty()) std::cerr << "taskgrasp: " << r.message << "\n";
      for (const auto& line : r.summaries) std::cout << line << "\n";
      std::cout << "wrote " << out.target().string() << "/ (" << task.original.nv() << " variables, " << task.original.ne()
                << " equations, d = " << task.original.predicted_dimension() << ")\n";
      return exit_for(r.status);
    }
    if (*diff) {
      // A missing file first: "no such file" says more than what kinds diff compares.
      for (const auto& p : {diff_a, diff_b})
        if (std::error_code ec; !fs::exists(p, ec)) throw runtime::UsageError(p + ": no such file");
      if (is_eqs(diff_a) != is_eqs(diff_b)) throw runtime::UsageError("diff compares two tasks or two .eqs files, not one of each");
      if (canonical && is_eqs(diff_a))
        throw runtime::UsageError("--canonical chooses which system of two tasks to compare; .eqs files are compared as they are");
      const DiffSide a = diff_side(diff_a, opts, canonical);
      const DiffSide b = diff_side(diff_b, opts, canonical);
      compiler::SystemDiff d = compiler::diff_systems(a.system, b.system, diff_options);
      const compiler::SystemDiff p =
          compiler::diff_lines("planner.yaml", a.planner_yaml, b.planner_yaml, provenance_line, diff_options.tolerance);
      d.lines.insert(d.lines.end(), p.lines.begin(), p.lines.end());
      d.added += p.added;
      d.removed += p.removed;
      d.changed += p.changed;
      for (const auto& l : d.lines) std::cout << l << "\n";
      if (!d.equal())
        std::cout << d.added << " added, " << d.removed << " removed, " << d.changed << " changed\n";
      return d.equal() ? kOk : kDifferent;
    }
  } catch (const grammar::SpecError& e) {
    std::cerr << e.report_with(e.warnings()) << "\n";
    return kBadInput;
  } catch (const runtime::UsageError& e) {
    std::cerr << "taskgrasp: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "taskgrasp: internal error: " << e.what() << "\n";
    return kInternal;
  }
  return kOk;
}
