// grammar/schema/taskgrasp.schema.json against the loader: the schema's keys per element are
// exactly the loader's allowed keys (detail::key_table() in grammar/src/reader.h), every key is
// documented, and the schema's enumerations are the values the loader accepts.
#include "reader.h"  // internal: grammar/src (the test's include path)

#include "taskgrasp/grammar/loader.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace taskgrasp::grammar;

namespace {

const fs::path kRoot = TASKGRASP_SOURCE_DIR;

const json& schema() {
  static const json s = [] {
    std::ifstream in(kRoot / "grammar" / "schema" / "taskgrasp.schema.json");
    if (!in) throw std::runtime_error("cannot read grammar/schema/taskgrasp.schema.json");
    return json::parse(in);
  }();
  return s;
}

const json& definition(const std::string& name) { return schema().at("definitions").at(name); }

std::set<std::string> property_names(const json& def) {
  std::set<std::string> out;
  for (const auto& [key, value] : def.at("properties").items()) out.insert(key);
  return out;
}

std::set<std::string> as_set(const std::vector<std::string>& v) { return {v.begin(), v.end()}; }

// The values of the `enum` inside a property schema of the form {anyOf: [{enum: [...]}, template]}.
std::set<std::string> enum_of(const json& property) {
  std::set<std::string> out;
  std::vector<const json*> todo{&property};
  while (!todo.empty()) {
    const json* s = todo.back();
    todo.pop_back();
    if (s->contains("enum"))
      for (const auto& v : s->at("enum")) out.insert(v.get<std::string>());
    for (const char* k : {"anyOf", "allOf", "oneOf"})
      if (s->contains(k))
        for (const auto& sub : s->at(k)) todo.push_back(&sub);
  }
  return out;
}

TEST(Schema, IsDraft07WithDefinitions) {
  EXPECT_EQ(schema().at("$schema"), "http://json-schema.org/draft-07/schema#");
  EXPECT_TRUE(schema().at("definitions").is_object());
}

TEST(Schema, EveryElementHasExactlyTheLoadersKeys) {
  ASSERT_FALSE(detail::key_table().empty());
  for (const auto& [element, keys] : detail::key_table()) {
    SCOPED_TRACE(element);
    ASSERT_TRUE(schema().at("definitions").contains(element)) << "the schema has no definition '" << element << "'";
    const json& def = definition(element);
    EXPECT_EQ(property_names(def), as_set(keys));
    EXPECT_EQ(def.value("additionalProperties", json(true)), json(false)) << "unknown keys must be rejected";
  }
}

TEST(Schema, TopLevelDocumentsAddUseWithAndParameters) {
  const auto common = as_set(detail::keys_of("document"));
  for (const std::string kind : {"hand", "object", "arm", "scene", "task"}) {
    SCOPED_TRACE(kind);
    std::set<std::string> want = as_set(detail::keys_of(kind));
    want.insert(common.begin(), common.end());
    const json& def = definition(kind + "_document");
    EXPECT_EQ(property_names(def), want);
    EXPECT_EQ(def.value("additionalProperties", json(true)), json(false));
    // The top level dispatches on kind to this definition.
    bool dispatched = false;
    for (const auto& branch : schema().at("allOf"))
      dispatched |= branch.at("if").dump().find("\"const\":\"" + kind + "\"") != std::string::npos &&
                    branch.at("then").at("$ref") == "#/definitions/" + kind + "_document";
    EXPECT_TRUE(dispatched);
  }
}

TEST(Schema, UnitsHaveLengthAndAngle) {
  const json& units = definition("units");  // read by document_store.cpp, not by a MapReader
  EXPECT_EQ(property_names(units), (std::set<std::string>{"length", "angle"}));
  EXPECT_EQ(units.value("additionalProperties", json(true)), json(false));
  EXPECT_EQ(enum_of(units.at("properties").at("length")), (std::set<std::string>{"mm", "cm", "m"}));
  EXPECT_EQ(enum_of(units.at("properties").at("angle")), (std::set<std::string>{"deg", "rad"}));
}

TEST(Schema, EveryKeyIsDocumented) {
  for (const auto& [name, def] : schema().at("definitions").items()) {
    if (!def.contains("properties")) continue;
    for (const auto& [key, prop] : def.at("properties").items()) {
      // A bare $ref is documented by its target.
      if (prop.contains("$ref")) {
        const std::string target = prop.at("$ref").get<std::string>().substr(std::string("#/definitions/").size());
        EXPECT_TRUE(definition(target).contains("description")) << name << "." << key << " -> " << target;
      } else {
        EXPECT_TRUE(prop.contains("description")) << name << "." << key << " has no description";
      }
    }
  }
}

// A key written as null is as if not given (MapReader::get), which in a `use:` document or an
// override removes the base's value: every optional key admits null. Not a required key, nor
// `kind` and `units`, nor a document's `use`, `with` and `parameters` (read before any reader).
bool admits_null(const json& s) {
  bool constrained = false;  // a schema of nothing but a description takes any value
  for (const char* k : {"type", "anyOf", "allOf", "oneOf", "$ref", "const", "enum"}) constrained |= s.contains(k);
  if (!constrained) return true;
  if (s.contains("type")) {
    const json& t = s.at("type");
    if (t == "null" || (t.is_array() && std::find(t.begin(), t.end(), json("null")) != t.end())) return true;
  }
  if (s.contains("anyOf"))
    for (const auto& sub : s.at("anyOf"))
      if (admits_null(sub)) return true;
  return false;
}

TEST(Schema, EveryOptionalKeyMayBeNull) {
  for (const auto& [name, def] : schema().at("definitions").items()) {
    if (!def.contains("properties") || name == "units") continue;
    const bool document = name == "document" || name.ends_with("_document");
    const std::string base = name.ends_with("_document") ? name.substr(0, name.size() - std::string("_document").size()) : name;
    std::set<std::string> required;
    for (const json* d : {&def, &definition(base)})
      if (d->contains("required"))
        for (const auto& k : d->at("required")) required.insert(k.get<std::string>());
    for (const auto& [key, prop] : def.at("properties").items()) {
      const bool may_be_null = !required.count(key) && key != "kind" && key != "units" &&
                               !(document && (key == "use" || key == "with" || key == "parameters" || key == "name"));
      EXPECT_EQ(admits_null(prop), may_be_null) << name << "." << key;
    }
  }
}

// The specs of tests/grammar/accepted/ (which schema_validate.py checks against the schema)
// load: they show what the schema must accept because the loader does.
TEST(Schema, TheAcceptedExamplesLoad) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(kRoot / "tests" / "grammar" / "accepted")) {
    if (entry.path().extension() != ".yaml") continue;
    ++n;
    try {
      load_spec_file(entry.path());
    } catch (const SpecError& e) {
      ADD_FAILURE() << e.report();
    }
  }
  EXPECT_GE(n, 2);
}

TEST(Schema, EnumerationsMatchTheLoader) {
  EXPECT_EQ(enum_of(definition("joint").at("properties").at("type")),
            (std::set<std::string>{"revolute", "universal", "prismatic", "fixed"}));
  EXPECT_EQ(enum_of(definition("document").at("properties").at("kind")),
            (std::set<std::string>{"hand", "object", "arm", "scene", "task"}));
  EXPECT_EQ(enum_of(definition("stage.solve").at("properties").at("order")),
            (std::set<std::string>{"depth_first", "breadth_first"}));
  EXPECT_EQ(enum_of(definition("stage.plan").at("properties").at("strategy")), (std::set<std::string>{"linear", "sphere"}));
  EXPECT_EQ(enum_of(definition("quality").at("properties").at("combination")), (std::set<std::string>{"serial", "parallel"}));
  EXPECT_EQ(enum_of(definition("criterion").at("properties").at("index")),
            (std::set<std::string>{"force_closure", "manipulability", "isotropy", "grasp_volume"}));
}

// Each schema enum value is accepted by the loader, and a near miss is rejected: the lists in
// the schema and in the readers (grammar/src/*_reader*.cpp) cannot drift apart unnoticed.
std::string task_with(const std::string& extra) {
  return "kind: task\nname: t\nhand: support/hand.yaml\nobject: support/object.yaml\ncontacts:\n"
         "  - {hand: finger.tip, object: block.top}\n" +
         extra;
}
void expect_loads(const std::string& text, const std::string& what) {
  const fs::path virtual_path = kRoot / "tests" / "bad_input" / "schema_test.yaml";
  try {
    load_spec_text(text, virtual_path);
  } catch (const SpecError& e) {
    ADD_FAILURE() << what << ": " << e.report();
  }
}
void expect_rejected(const std::string& text, const std::string& what) {
  const fs::path virtual_path = kRoot / "tests" / "bad_input" / "schema_test.yaml";
  EXPECT_THROW(load_spec_text(text, virtual_path), SpecError) << what;
}

TEST(Schema, EnumValuesAreAcceptedByTheLoader) {
  for (const auto& v : enum_of(definition("stage.solve").at("properties").at("order"))) {
    expect_loads(task_with("stages: {solve: {order: " + v + "}}\n"), v);
    expect_rejected(task_with("stages: {solve: {order: " + v + "x}}\n"), v + "x");
  }
  for (const auto& v : enum_of(definition("stage.plan").at("properties").at("strategy"))) {
    expect_loads(task_with("stages: {plan: {strategy: " + v + "}}\n"), v);
    expect_rejected(task_with("stages: {plan: {strategy: " + v + "x}}\n"), v + "x");
  }
  for (const auto& v : enum_of(definition("quality").at("properties").at("combination"))) {
    expect_loads(task_with("quality: {combination: " + v + "}\n"), v);
    expect_rejected(task_with("quality: {combination: " + v + "x}\n"), v + "x");
  }
  for (const auto& v : enum_of(definition("criterion").at("properties").at("index"))) {
    expect_loads(task_with("quality: {criteria: [{index: " + v + "}]}\n"), v);
    expect_rejected(task_with("quality: {criteria: [{index: " + v + "x}]}\n"), v + "x");
  }
  const std::string head = "kind: hand\nname: h\nunits: {length: mm, angle: deg}\nlinks: [palm, f]\njoints:\n  - ";
  const std::map<std::string, std::string> joint_of = {
      {"revolute", "{name: j, type: revolute, parent: palm, child: f, axis: [0, 1, 0], limits: [0, 90]}"},
      {"prismatic", "{name: j, type: prismatic, parent: palm, child: f, axis: [0, 1, 0], limits: [0, 10]}"},
      {"fixed", "{name: j, type: fixed, parent: palm, child: f}"},
      {"universal", "{name: j, type: universal, parent: palm, child: f, axis: [1, 0, 0], child_axis: [0, 1, 0], "
                    "angles: [{name: a, limits: [0, 9]}, {name: b, limits: [0, 9]}]}"}};
  for (const auto& v : enum_of(definition("joint").at("properties").at("type"))) {
    ASSERT_TRUE(joint_of.count(v)) << "no example joint for type " << v;
    expect_loads(head + joint_of.at(v) + "\n", v);
  }
  for (const auto& v : enum_of(definition("document").at("properties").at("kind")))
    expect_rejected("kind: " + v + "x\nname: n\n", v + "x");
}

}  // namespace
