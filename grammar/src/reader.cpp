#include "reader.h"

#include "taskgrasp/grammar/expression.h"

#include <algorithm>
#include <map>
#include <cctype>
#include <cmath>

namespace taskgrasp::grammar::detail {

namespace {
// `override:` written where a reference's long form is not: at the top of a document (the
// keys beside a `use:` override its base), or in an item.
const KeyAdvice kEverywhere = {
    {"override", "override goes in a reference, as in hand: {use: FILE, override: {...}}; a document that starts with "
                 "`use: FILE` overrides FILE by the keys written beside the `use:`"},
};

const std::string* advice_for(const std::string& key, const KeyAdvice* advice) {
  for (const KeyAdvice* list : {advice, &kEverywhere})
    if (list)
      for (const auto& [k, why] : *list)
        if (k == key) return &why;
  return nullptr;
}
}  // namespace

MapReader::MapReader(const Value& v, std::string what, std::vector<std::string> allowed, DocumentStore* store, const KeyAdvice* advice)
    : v_(v), what_(std::move(what)) {
  if (!v.is_map()) throw SpecError(v.where, what_ + " must be a map, not " + v.kind_name());
  for (const auto& e : v.entries) {
    bool ok = false;
    for (const auto& a : allowed) ok |= a == e.key;
    if (!ok) {
      if (const std::string* why = advice_for(e.key, advice)) {
        SpecError error(e.key_where, "unknown key '" + e.key + "' in " + what_ + " (" + *why + ")");
        if (!store || !store->collecting()) throw error;
        store->collect(error);
        continue;
      }
      // Near misses among the keys not written already beside it: {s: .., u: ..} means t, not
      // s (a key a base document gave still counts: `jionts` may mean to override `joints`).
      std::vector<std::string> absent;
      for (const auto& a : allowed)
        if (std::none_of(v.entries.begin(), v.entries.end(),
                         [&](const Value::Entry& x) { return x.key == a && x.key_where.file == e.key_where.file; }))
          absent.push_back(a);
      const std::string hint = closest_match(e.key, absent);
      SpecError error(e.key_where, "unknown key '" + e.key + "' in " + what_ + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      if (!store || !store->collecting()) throw error;
      store->collect(error);
      if (!hint.empty()) misspelt_.push_back(hint);
      if (hint == "units") store->note_misspelt_units(e.key_where.file);
    }
  }
}

const Value* MapReader::get(std::string_view key) const {
  const Value* v = v_.find(key);
  if (!v) abandon_if_misspelt(key);
  return v && !v->is_null() ? v : nullptr;
}

const Value& MapReader::require(std::string_view key) const {
  const Value* v = get(key);
  // Written as null (`contacts: ~`, or over a base to remove its value): told at the key, not
  // at the map's start.
  if (!v)
    for (const auto& e : v_.entries) {
      if (e.key != key || !e.value.is_null() || e.key_where.line <= 0) continue;
      // Over a base the entry keeps the base's key, and the null is the override's.
      const bool overridden = e.value.where.line > 0 && e.value.where.file != e.key_where.file;
      throw SpecError(overridden ? e.value.where : e.key_where,
                      what_ + " requires '" + e.key + "', which is null here (a null cannot remove a required key)");
    }
  if (!v) throw SpecError(v_.where, what_ + " is missing required key '" + std::string(key) + "'");
  return *v;
}

void MapReader::abandon_if_misspelt(std::string_view key) const {
  if (std::find(misspelt_.begin(), misspelt_.end(), key) != misspelt_.end()) throw ItemAbandoned{};
}

std::string read_string(const Value& v, const std::string& what) {
  if (!v.is_scalar()) throw SpecError(v.where, what + " must be a name, not " + v.kind_name());
  if (v.text.empty()) throw SpecError(v.where, what + " must not be empty");
  for (const unsigned char c : v.text)
    if (c < 0x20 || c == 0x7f) throw SpecError(v.where, what + " must not contain control characters (a line break, a tab, ...)");
  return v.text;
}

std::string read_identifier(const Value& v, const std::string& what) {
  std::string s = read_string(v, what);
  const auto ok = [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '.'; };
  if (!(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_') || !std::all_of(s.begin(), s.end(), ok))
    throw SpecError(v.where, what + " '" + s + "' must be letters, digits, '_' and '.', starting with a letter or '_' "
                                     "(it names variables of the equation system)");
  return s;
}

double read_number(const Value& v, const std::string& what) {
  if (!v.is_scalar()) throw SpecError(v.where, what + " must be a number, not " + v.kind_name());
  auto x = parse_number(v.text);
  if (!x) throw SpecError(v.where, what + " must be a number, not '" + v.text + "'");
  return *x;
}

int read_int(const Value& v, const std::string& what) {
  // A count is never text: "8" is a string in YAML (as for seeds, read_seed).
  if (v.is_scalar() && v.quoted) throw SpecError(v.where, what + " must be a whole number, not the string \"" + v.text + "\"");
  const double x = read_number(v, what);
  if (x != std::floor(x)) throw SpecError(v.where, what + " must be a whole number");
  if (std::abs(x) > 1e9) throw SpecError(v.where, what + " must be a whole number of at most 1e9 in size");
  return static_cast<int>(x);
}

std::uint32_t read_seed(const Value& v, const std::string& what) {
  // As --seed takes it, so that one seed reads the same in both: decimal digits, not 1e3, 1.0
  // or "7" (a string), which the number reader would take.
  if (!v.is_scalar()) throw SpecError(v.where, what + " must be a number, not " + v.kind_name());
  const bool digits = !v.quoted && !v.text.empty() && v.text.size() <= 10 &&
                      std::all_of(v.text.begin(), v.text.end(), [](unsigned char c) { return std::isdigit(c); });
  if (!digits || std::stoull(v.text) > 4294967295ULL)
    throw SpecError(v.where, what + " must be a whole number from 0 to 4294967295 in decimal, not " +
                                 (v.quoted ? "the string \"" + v.text + "\"" : "'" + v.text + "'"));
  return static_cast<std::uint32_t>(std::stoull(v.text));
}

bool read_bool(const Value& v, const std::string& what) {
  if (v.is_scalar() && !v.quoted) {
    if (v.text == "true" || v.text == "yes" || v.text == "on") return true;
    if (v.text == "false" || v.text == "no" || v.text == "off") return false;
  }
  throw SpecError(v.where, what + " must be true or false");
}

namespace {
// "12.5 mm" -> (12.5, "mm"); "12.5" -> (12.5, "").
std::pair<double, std::string> split_quantity(const Value& v, const std::string& what) {
  if (!v.is_scalar()) throw SpecError(v.where, what + " must be a number, not " + v.kind_name());
  const std::string& t = v.text;
  std::size_t end = t.size();
  while (end > 0 && std::isalpha(static_cast<unsigned char>(t[end - 1]))) --end;
  const std::string unit = t.substr(end);
  auto x = parse_number(std::string_view(t).substr(0, end));
  if (!x) throw SpecError(v.where, what + " must be a number, not '" + t + "'");
  return {*x, unit};
}
}  // namespace

namespace {
double length_in_mm(const Value& v, const ReadContext& ctx, const std::string& what) {
  auto [x, unit] = split_quantity(v, what);
  if (unit.empty()) {
    const double f = ctx.store.units(v.where.file).to_mm;
    if (f == 0.0 && ctx.store.units_misspelt(v.where.file)) throw ItemAbandoned{};  // that is the mistake, reported
    if (f == 0.0)
      throw SpecError(v.where, what + " has no unit: write e.g. '" + format_number(x) +
                                   " mm' or declare 'units: {length: mm}' at the top of the file");
    return x * f;
  }
  if (unit == "mm") return x;
  if (unit == "cm") return x * 10.0;
  if (unit == "m") return x * 1000.0;
  throw SpecError(v.where, "unknown length unit '" + unit + "' in " + what + " (use mm, cm or m)");
}

double angle_in_rad(const Value& v, const ReadContext& ctx, const std::string& what) {
  auto [x, unit] = split_quantity(v, what);
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  if (unit.empty()) {
    const double f = ctx.store.units(v.where.file).to_rad;
    if (f == 0.0 && ctx.store.units_misspelt(v.where.file)) throw ItemAbandoned{};
    if (f == 0.0)
      throw SpecError(v.where, what + " has no unit: write e.g. '" + format_number(x) +
                                   " deg' or declare 'units: {angle: deg}' at the top of the file");
    return x * f;
  }
  if (unit == "deg") return x * kDeg;
  if (unit == "rad") return x;
  throw SpecError(v.where, "unknown angle unit '" + unit + "' in " + what + " (use deg or rad)");
}

// 1e306 m is a number, but not in millimetres: inf would only fail later, and obscurely.
double finite(double x, const Value& v, const std::string& what) {
  if (!std::isfinite(x)) throw SpecError(v.where, what + " '" + v.text + "' is too large");
  return x;
}
}  // namespace

// The equations hold lengths up to the fourth power (a patch normal is a product of two
// differences, and its squared norm is an equation, thesis Eqs. 3.20-3.21; a prismatic joint's
// range squared and multiplied): 1e200 mm is a number, but a normal of it overflowed and read
// as vanishing, and prismatic limits of +-1e300 mm crashed the LP solver. 1 km bounds any
// grasp, scene and arm, with room.
constexpr double kMaxLengthMm = 1e6;

double read_length(const Value& v, const ReadContext& ctx, const std::string& what) {
  const double x = finite(length_in_mm(v, ctx, what), v, what);
  if (!(std::abs(x) <= kMaxLengthMm))
    throw SpecError(v.where, what + " '" + v.text + "' is too large: lengths are at most 1e6 mm (1 km) in size");
  return x;
}

double read_angle(const Value& v, const ReadContext& ctx, const std::string& what) {
  return finite(angle_in_rad(v, ctx, what), v, what);
}

const Value& require_sequence(const Value& v, const std::string& what) {
  if (!v.is_sequence()) throw SpecError(v.where, what + " must be a list, not " + v.kind_name());
  return v;
}

Eigen::Vector3d read_vector(const Value& v, const std::string& what) {
  if (!v.is_sequence() || v.items.size() != 3)
    throw SpecError(v.where, what + " must be a list of three numbers [x, y, z]");
  return {read_number(v.items[0], what), read_number(v.items[1], what), read_number(v.items[2], what)};
}

Eigen::Vector3d read_point(const Value& v, const ReadContext& ctx, const std::string& what) {
  if (!v.is_sequence() || v.items.size() != 3)
    throw SpecError(v.where, what + " must be a list of three lengths [x, y, z]");
  return {read_length(v.items[0], ctx, what), read_length(v.items[1], ctx, what),
          read_length(v.items[2], ctx, what)};
}

const std::vector<std::pair<std::string, std::vector<std::string>>>& key_table() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> table = {
      {"document", {"kind", "name", "description", "units", "use", "with", "parameters"}},
      {"hand", {"kind", "name", "description", "units", "root", "links", "joints", "couplings", "patches",
                "collision", "urdf", "universal", "postures"}},
      {"link", {"name"}},
      {"joint", {"name", "type", "parent", "child", "point", "axis", "child_axis", "reference", "limits", "angles"}},
      {"reference", {"x", "y"}},
      {"angle", {"name", "limits"}},
      {"coupling", {"leader", "follower", "ratio", "offset"}},
      {"patch", {"name", "link", "degree", "control_points"}},
      {"geometry", {"link", "mesh", "scale", "box", "cylinder", "sphere", "capsule", "patches", "pose"}},
      {"cylinder", {"radius", "length"}},
      {"sphere", {"radius"}},
      {"pose", {"position", "rpy", "rotation"}},
      {"object", {"kind", "name", "description", "units", "patches", "collision"}},
      {"arm", {"kind", "name", "description", "units", "urdf", "base_link", "flange_link", "hand_mount"}},
      {"scene", {"kind", "name", "description", "units", "obstacles", "object_pose", "arm_base"}},
      {"task", {"kind", "name", "description", "units", "hand", "object", "contacts", "quality", "stages", "arm",
                "scene"}},
      {"reference_to", {"use", "with", "override"}},
      {"contact", {"hand", "object", "region"}},
      {"region", {"s", "t"}},
      {"quality", {"combination", "criteria"}},
      {"criterion", {"index", "parameters", "threshold", "weight"}},
      {"stages", {"solve", "optimize", "comply", "plan"}},
      {"stage.solve", {"sigma", "order", "max_time", "max_boxes", "threads", "seed", "eliminate_positions", "root_attempts", "lp", "interference", "reach"}},
      {"stage.optimize", {"synergies", "atlas_radius", "epsilon", "max_charts", "threads", "seed", "max_time"}},
      {"stage.comply", {"stiffness_joint", "stiffness_contact", "friction", "torque_min", "torque_max",
                        "configuration", "max_time"}},
      {"stage.plan", {"rho_a", "neighbours", "samples", "n_a", "n_h", "strategy", "seed", "max_time", "pmds",
                      "instances", "postures", "start", "goal"}},
      {"plan.start", {"arm", "hand"}},
      {"plan.goal", {"arm", "hand", "palm", "retreat", "interest_point"}},
  };
  return table;
}

const KeyAdvice* stage_key_advice(const std::string& element) {
  static const std::map<std::string, KeyAdvice> advice = [] {
    std::map<std::string, KeyAdvice> out;
    const char* stages[] = {"solve", "optimize", "comply", "plan"};
    for (const std::string here : {"task", "stage.solve", "stage.optimize", "stage.comply", "stage.plan"}) {
      const std::vector<std::string> allowed = keys_of(here);
      KeyAdvice& a = out[here];
      for (const char* stage : stages) {
        if ("stage." + std::string(stage) == here) continue;
        for (const auto& key : keys_of(std::string("stage.") + stage)) {
          if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
          if (std::any_of(a.begin(), a.end(), [&](const auto& x) { return x.first == key; })) continue;
          a.emplace_back(key, "it is a key of the " + std::string(stage) + " stage: stages: {" + stage + ": {" + key + ": ...}}");
        }
      }
    }
    return out;
  }();
  const auto it = advice.find(element);
  return it == advice.end() ? nullptr : &it->second;
}

std::vector<std::string> keys_of(const std::string& element) {
  for (const auto& [name, keys] : key_table())
    if (name == element) return keys;
  return {};
}

std::string hint(const std::string& word, const std::vector<std::string>& names) {
  const std::string h = closest_match(word, names);
  return h.empty() ? "" : " (did you mean '" + h + "'?)";
}

void read_common(const MapReader& r, std::string& name, std::string* description) {
  name = read_string(r.require("name"), "name");
  if (description)
    if (const Value* d = r.get("description")) {  // free text: line breaks allowed
      if (!d->is_scalar()) throw SpecError(d->where, "description must be text, not " + std::string(d->kind_name()));
      *description = d->text;
    }
}

}  // namespace taskgrasp::grammar::detail
