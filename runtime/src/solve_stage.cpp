// The solve stage (thesis §3.3): solver::solve_grasp on the compiled task, then an independent
// re-verification of the answer (check_grasp: forward kinematics, the original equations,
// joint limits) before anything is called feasible; then the overlaps of the hand's collision
// geometry at that grasp, which the equations do not exclude (grasp_interference.h): reported,
// or with `interference: refuse` made an acceptance test inside the search, which then goes on
// past overlapping grasps; and for a task that plans from its grasp, whether the arm reaches it
// (grasp_reach.h), refused by default (`reach: refuse`). Writes grasp.json.
#include "taskgrasp/grammar/expression.h"
#include "taskgrasp/runtime/grasp_artefact.h"
#include "taskgrasp/runtime/grasp_interference.h"
#include "taskgrasp/runtime/grasp_reach.h"
#include "taskgrasp/runtime/stage.h"
#include "taskgrasp/solver/grasp_solver.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

namespace taskgrasp::runtime {
namespace {

// A refusal's reason begins with its kind, so that the first of a search that refused both
// kinds says which it was.
constexpr const char* kOverlapTag = "overlap: ";
constexpr const char* kReachTag = "reach: ";
// Root draws once a grasp out of the arm's reach was refused (reach: refuse), if more than
// the block's root_attempts.
constexpr int kReachRootAttempts = 4096;

// The grasps the acceptance test refused, by kind, and how the stage's line words them.
struct Refusals {
  long overlapping = 0;  // interference: refuse
  long unreachable = 0;  // reach: refuse
  std::map<std::string, long> unreachable_by_kind;  // GraspReach::kind

  // "300 out of the arm's reach, 250 with every IK solution in collision, 194 with the hand against itself"
  std::string unreachable_kinds() const {
    static const std::pair<const char*, const char*> kWords[] = {{"out_of_reach", "out of the arm's reach"},
                                                                 {"in_collision", "with every IK solution in collision"},
                                                                 {"hand_self_collision", "with the hand against itself"},
                                                                 {"approach_blocked", "with the hand's way in from the pre-grasp blocked"}};
    std::string out;
    for (const auto& [kind, words] : kWords)
      if (const auto it = unreachable_by_kind.find(kind); it != unreachable_by_kind.end())
        out += (out.empty() ? "" : ", ") + std::to_string(it->second) + " " + words;
    return out;
  }

  // "1 grasp", "31 overlapping grasps".
  static std::string grasps(long n, const std::string& kind = "") {
    return std::to_string(n) + " " + kind + (kind.empty() ? "" : " ") + "grasp" + (n == 1 ? "" : "s");
  }

  // After a feasible grasp: "31 overlapping grasps refused first".
  std::string refused_first(long total) const {
    if (unreachable == 0) return grasps(total, "overlapping") + " refused first";
    if (overlapping == 0) return grasps(total, "unreachable") + " refused first";
    return grasps(total) + " refused first: " + std::to_string(overlapping) + " overlapping, " + std::to_string(unreachable) +
           " unreachable";
  }

  // After a limit, with the search's first refusal (tagged).
  std::string were_refused(long total, const std::string& first) const {
    const std::string head = grasps(total) + " satisfied the equations but were refused";
    const auto untagged = [&](const char* tag) { return first.rfind(tag, 0) == 0 ? first.substr(std::string(tag).size()) : first; };
    if (unreachable == 0) return head + ": the hand's collision geometry overlapped (first: " + untagged(kOverlapTag) + ")";
    if (overlapping == 0)
      return head + " as unreachable, the plan stage having no goal at them (" + unreachable_kinds() + "; first: " + untagged(kReachTag) + ")";
    return head + ": " + std::to_string(overlapping) + " for overlapping collision geometry, " + std::to_string(unreachable) +
           " unreachable (" + unreachable_kinds() + "; first: " + first + ")";
  }
};

class SolveStage final : public Stage {
 public:
  explicit SolveStage(SolveLimits limits) : limits_(limits) {}
  std::string name() const override { return "solve"; }
  std::vector<std::string> inputs() const override { return {}; }
  std::vector<std::string> outputs() const override { return {"grasp.json"}; }

  StageOutcome run(StageContext& ctx) const override {
    const CompiledTask& t = ctx.task;
    const compiler::StageSettings settings = settings_in_effect(t.task(), ctx.seed, limits_, {});
    const grammar::SolveBlockSpec& block = settings.solve;
    solver::GraspSolveOptions o;
    o.search.sigma = block.sigma;
    o.search.max_seconds = block.max_time_s;
    o.search.max_boxes = block.max_boxes;
    o.search.depth_first = block.depth_first;
    o.search.threads = block.threads;
    o.root_attempts = block.root_attempts;
    o.use_lp = block.lp;
    o.seed = block.seed;
    // The hand's collision bodies, built when first needed: by the refusals during the search
    // (interference: refuse) or by the report on the grasp found.
    std::optional<GraspInterferenceCheck> interference;
    auto check_interference = [&](const compiler::Configuration& c) {
      if (!interference) interference.emplace(t.task());
      return (*interference)(c);
    };
    // The arm's reach, for a task whose plan stage takes its goal from this grasp (reach:
    // refuse by default): the plan stage's approach, set up once (before the search when it
    // refuses, else for the report on the grasp found).
    const bool reach_applies = t.task().plans_from_grasp() && GraspReachCheck::available();
    const bool refuse_unreachable = reach_applies && block.refuse_unreachable;
    std::optional<GraspReachCheck> reach;
    auto check_reach = [&](const compiler::Configuration& c) {
      if (!reach) reach.emplace(t.task());
      return (*reach)(c);
    };
    if (block.refuse_interference && !GraspInterferenceCheck::available())
      throw std::runtime_error("solve: interference: refuse needs the collision checker, and this build has none (it was configured without the planner library, FCL)");
    // Built before the search, whose worker threads call the acceptance test: a mistake in the
    // task they read (an unreadable mesh, a scene whose obstacle passes into the object) is the
    // spec's error, exit 2, not something for a worker thread to meet.
    if (block.refuse_interference) interference.emplace(t.task());
    if (refuse_unreachable) reach.emplace(t.task());
    // A grasp the arm reaches is rarer than one free of overlaps (1 in 120-1400 of the root
    // draws of examples/pick_can.yaml, seeds 1-8, against 1 in 10-40 for overlaps), and the
    // tree search finds further grasps some 25 times slower than the draws do: so more draws,
    // 3-10 ms each, before the tree.
    if (refuse_unreachable) o.refused_root_attempts = kReachRootAttempts;
    Refusals refusals;  // counted by the acceptance test, which the solver calls one at a time
    if (block.refuse_interference || refuse_unreachable) {
      o.accept = [&](const compiler::Configuration& c) -> std::optional<std::string> {
        if (block.refuse_interference) {
          const std::optional<GraspInterference> i = check_interference(c);
          if (!i->pairs.empty()) {
            ++refusals.overlapping;
            return std::string(kOverlapTag) + i->pairs.front().first + " / " + i->pairs.front().second;
          }
        }
        if (refuse_unreachable) {
          const std::optional<GraspReach> r = check_reach(c);
          if (!r->reachable) {
            ++refusals.unreachable;
            ++refusals.unreachable_by_kind[r->kind];
            return std::string(kReachTag) + r->reason;
          }
        }
        return std::nullopt;
      };
    }

    auto progress = [&](const solver::SearchStats& s, int depth) {
      if (!ctx.progress) return;
      char line[160];
      std::snprintf(line, sizeof line, "solve: %ld boxes (%.0f/s), depth %d, %ld discarded", s.boxes,
                    static_cast<double>(s.boxes) / std::max(1e-9, s.seconds), depth, s.discarded);
      ctx.progress(line);
    };
    const solver::GraspSolveResult res = solver::solve_grasp(t.task(), t.original, t.canonical, o, progress);
    if (ctx.progress) ctx.progress("");

    GraspReport report;
    report.stats = {{"threads", double(o.search.threads)},
                    {"root_attempt", double(res.root_attempt)},
                    {"posture_searches", double(res.posture_runs)},
                    {"boxes", double(res.stats.boxes)},
                    {"splits", double(res.stats.splits)},
                    {"discarded", double(res.stats.discarded)},
                    {"local_attempts", double(res.stats.local_attempts)},
                    {"max_depth", double(res.stats.max_depth)},
                    {"lps", double(res.lps)},
                    {"nv", double(t.canonical.nv())},
                    {"ne", double(t.canonical.ne())}};
    if (block.refuse_interference || refuse_unreachable) report.stats["refused"] = double(res.refused);
    if (block.refuse_interference && refuse_unreachable) {
      report.stats["refused_overlapping"] = double(refusals.overlapping);
      report.stats["refused_unreachable"] = double(refusals.unreachable);
    }
    for (const auto& [name, n] : res.stats.contractions) report.stats["contractions." + name] = double(n);
    for (const auto& [name, n] : res.stats.emptied) report.stats["emptied." + name] = double(n);
    StageOutcome out;
    out.timings = {{"solver_seconds", res.stats.seconds}};
    switch (res.status) {
      case solver::SearchStatus::kFound: {
        // Independent re-verification; a failure here is a solver bug, never a grasp.
        const GraspCheck chk = check_grasp(t.task(), *res.config);
        if (!chk.ok(1e-8)) {
          char msg[256];
          std::snprintf(msg, sizeof msg,
                        "solve: the solver's point fails the independent check (relative residual %.3g, gap %.3g mm, "
                        "misalignment %.3g, limits %.3g rad)",
                        chk.max_relative_residual, chk.max_gap_mm, chk.max_misalignment, chk.max_limit_violation);
          throw std::logic_error(msg);
        }
        report.status = "feasible";
        report.config = &*res.config;
        report.interference = check_interference(*res.config);
        if (report.interference) report.interference->refused_overlaps = block.refuse_interference;
        // kind: krawczyk (every equation in the proof), krawczyk-reduced (a square subsystem
        // proven, the dropped equations only shown tight on the box), residual (not proven).
        const auto& cert = res.certificate;
        report.certificate = !cert.proven ? "residual" : cert.dropped.empty() ? "krawczyk" : "krawczyk-reduced";
        const std::string dropped = cert.proven && !cert.dropped.empty()
                                        ? " (" + std::to_string(cert.dropped.size()) + " redundant equations not in the proof)"
                                        : "";
        if (reach_applies) {
          report.reach = check_reach(*res.config);
          report.reach->refused_unreachable = refuse_unreachable;
        }
        {
          const std::string refused = res.refused == 0 ? std::string() : "; " + refusals.refused_first(res.refused);
          char line[300];
          std::snprintf(line, sizeof line, "feasible grasp in %.3f s (%s%s), certificate: %s%s", res.stats.seconds,
                        res.root_attempt >= 0 ? "root sampling" : "branch and prune", refused.c_str(), report.certificate.c_str(),
                        dropped.c_str());
          out.message = line;
        }

        // "3 bodies ... (hand:palm, ...)": how many, and the first of them.
        const auto counted = [](std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
        const auto first_of = [](const std::string& first, std::size_t n) { return first + (n > 1 ? ", ..." : ""); };
        if (report.interference && !report.interference->without_geometry.empty()) {
          const auto& bare = report.interference->without_geometry;
          out.message += "; " + counted(bare.size(), "body", "bodies") + " without collision geometry, not checked (" +
                         first_of(bare.front(), bare.size()) + ")";
        }
        if (report.interference && !report.interference->contact_links_unchecked.empty()) {
          // A contact link is checked against the object with its solids shrunk by the contact
          // margin: a mesh, or a solid no thicker than twice the margin, cannot be.
          const auto& links = report.interference->contact_links_unchecked;
          out.message += "; " + counted(links.size(), "contact link", "contact links") + " not checked against the object (" +
                         first_of(links.front(), links.size()) +
                         ": a mesh, or a solid at most " + grammar::format_number(2 * kContactMarginMm) +
                         " mm thick, cannot be shrunk by the contact margin)";
        }
        if (report.reach && !report.reach->reachable)
          out.message += "; but the arm cannot reach it in the scene (" + report.reach->reason + "): see grasp.json's reach";
        if (report.interference && !report.interference->pairs.empty()) {
          const auto& pairs = report.interference->pairs;
          out.message += "; but the hand's collision geometry overlaps at " + counted(pairs.size(), "pair", "pairs") + " (" +
                         first_of(pairs.front().first + " / " + pairs.front().second, pairs.size()) +
                         "), which the contact equations do not exclude: see grasp.json's interference";
        }
        report.certificate_detail =
            cert.proven
                ? "a true solution of the square subsystem (d = " + std::to_string(cert.dimension) +
                      " variables fixed at the reported values) exists, unique, within relative radius " +
                      grammar::format_number(cert.box_radius) + " of the reported point" +
                      (cert.dropped.empty()
                           ? std::string()
                           : "; " + std::to_string(cert.dropped.size()) +
                                 " redundant equations are not in the proof, their residual enclosures over its box within " +
                                 grammar::format_number(cert.dropped_residual) + " of their scale")
                : "verified on the original equations and joint limits to 1e-8; Krawczyk not proven: " + cert.reason;
        break;
      }
      case solver::SearchStatus::kExhausted:
        report.status = "infeasible";
        report.certificate = "proof-of-infeasibility";
        report.certificate_detail = "every box of the search was discarded by a rigorous contractor";
        out.status = StageStatus::kInfeasible;
        out.message = "proven infeasible: no grasp satisfies the contacts within the joint limits";
        break;
      case solver::SearchStatus::kLimit:
        report.status = "limit";
        report.certificate = "none";
        report.certificate_detail = res.reason;
        out.status = StageStatus::kLimit;
        out.message = "no grasp found before the limit (" + res.reason + ")";
        if (res.refused > 0) {
          const std::string why = refusals.were_refused(res.refused, res.first_refusal);
          report.certificate_detail += "; " + why;
          out.message += "; " + why;
        }
        out.message += "; nothing was proven";
        break;
    }
    ctx.out.write("grasp.json", grasp_json(t.task(), report));
    out.seed = o.seed;
    return out;
  }

 private:
  SolveLimits limits_;
};

}  // namespace

std::unique_ptr<Stage> make_solve_stage(SolveLimits limits) { return std::make_unique<SolveStage>(limits); }

}  // namespace taskgrasp::runtime
