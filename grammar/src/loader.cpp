#include "taskgrasp/grammar/loader.h"

#include "document_store.h"
#include "hand_reader.h"
#include "object_arm_scene_readers.h"
#include "reader.h"
#include "reference.h"
#include "task_reader.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <vector>

namespace taskgrasp::grammar {

const char* to_string(JointType t) {
  switch (t) {
    case JointType::kRevolute: return "revolute";
    case JointType::kUniversal: return "universal";
    case JointType::kPrismatic: return "prismatic";
    case JointType::kFixed: return "fixed";
  }
  return "?";
}

const StageSpec* TaskSpec::stage(const std::string& stage_name) const {
  for (const auto& s : stages)
    if (s.name == stage_name) return &s;
  return nullptr;
}

bool TaskSpec::plans_from_grasp() const {
  const StageSpec* plan = stage("plan");
  return arm && scene && plan && (!plan->plan || plan->plan->goal_from_grasp());
}

Eigen::Matrix3d rotation_from_rpy(double roll_rad, double pitch_rad, double yaw_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::string kind_of(const Spec& spec) {
  static const char* names[] = {"hand", "object", "arm", "scene", "task"};
  return names[spec.index()];
}

std::string a_or_an(const std::string& kind) { return (kind == "object" || kind == "arm" ? "an " : "a ") + kind; }

namespace detail {
namespace {

Spec read_document(const Value& doc, ReadContext& ctx) {
  const std::string kind = expect_kind(doc, "");
  if (kind == "hand") return read_hand(doc, ctx);
  if (kind == "object") return read_object(doc, ctx);
  if (kind == "arm") return read_arm(doc, ctx);
  if (kind == "scene") return read_scene(doc, ctx);
  return read_task(doc, ctx);
}

// The errors of a load that went on after errors, as a reader meets them: by their place in
// the top file (the `use:` or reference that leads to an error in another file), then in the
// next file along the chain, and so on down to the error's own place; an error written in a
// file of its chain (an override's value, say) is at its own place there. Ties keep the order
// found.
std::vector<SpecError> in_file_order(const std::vector<SpecError>& found) {
  using Path = std::vector<std::pair<int, int>>;
  std::vector<std::pair<Path, std::size_t>> order;
  for (std::size_t i = 0; i < found.size(); ++i) {
    const SpecError& e = found[i];
    Path path;
    for (const auto& link : e.chain()) {
      if (link.file == e.where().file) break;
      path.push_back({link.line, link.column});
    }
    path.push_back({e.where().line, e.where().column});
    order.push_back({std::move(path), i});
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<SpecError> out;
  for (const auto& [path, i] : order) out.push_back(found[i]);
  return out;
}

LoadedSpec finish(DocumentStore& store, DiagnosticSink& sink, const Value& doc, const std::string& file) {
  ReadContext ctx{store, sink};
  std::optional<Spec> spec;
  bool stopped = false;
  try {
    store.within({}, file, [&] { spec = read_document(doc, ctx); });
  } catch (const SpecError& e) {
    if (!store.collecting()) {
      SpecError with_warnings = e;
      with_warnings.set_warnings(sink.diagnostics());
      throw with_warnings;
    }
    try {
      store.collect(e);  // the error that ended the load comes last
    } catch (const ErrorLimitReached&) {
      stopped = true;
    }
  } catch (const ErrorLimitReached&) {
    stopped = true;
  } catch (const ItemAbandoned&) {  // the document itself misses a misspelt key: reported
  }
  if (!store.collected().empty()) {
    std::vector<SpecError> errors = in_file_order(store.collected());  // one report per mistake already
    if (static_cast<int>(errors.size()) > store.options().max_errors) {
      errors.erase(errors.begin() + store.options().max_errors, errors.end());
      stopped = true;
    }
    SpecError first = errors.front();
    first.set_more({errors.begin() + 1, errors.end()}, stopped);
    first.set_warnings(sink.diagnostics());
    throw first;
  }
  LoadedSpec out{std::move(*spec), store.content_hash(), store.files(), sink.diagnostics()};
  return out;
}

}  // namespace
}  // namespace detail

LoadedSpec load_spec_file(const std::filesystem::path& path, const LoadOptions& options) {
  detail::DocumentStore store(options);
  DiagnosticSink sink;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) {
    // Not there; or a directory on its way the user may not search (EACCES), a loop, ...
    if (!ec || ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory)
      throw SpecError({path.string(), 0, 0}, "no such file");
    throw SpecError({path.string(), 0, 0}, "cannot read: " + ec.message());
  }
  if (fs::is_directory(st)) throw SpecError({path.string(), 0, 0}, "is a directory, not a spec file");
  if (!fs::is_regular_file(st)) {
    // A pipe (validate <(...)), a FIFO, a device: read once, under the name given (a
    // canonical /dev/fd/63 is pipe:[...]); its references are found as any file's.
    fs::path named = fs::absolute(path, ec).lexically_normal();
    if (ec) named = path;
    const Value doc = store.load_text(detail::read_text_file(path, {}), named);
    return detail::finish(store, sink, doc, named.string());
  }
  const auto abs = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) throw SpecError({path.string(), 0, 0}, "cannot read: " + ec.message());
  const Value doc = store.load(abs, nullptr, {});
  return detail::finish(store, sink, doc, abs.string());
}

LoadedSpec load_spec_text(std::string_view text, const std::filesystem::path& virtual_path, const LoadOptions& options) {
  detail::DocumentStore store(options);
  DiagnosticSink sink;
  const Value doc = store.load_text(text, virtual_path);
  return detail::finish(store, sink, doc, virtual_path.string());
}

}  // namespace taskgrasp::grammar
