// ScenarioJsonSchema: the archive that walks the one declaration of the schema
// (scenario_fields.h) into a JSON Schema (draft 2020-12) of scenario files. Every map is
// closed (additionalProperties: false), as the reader refuses unknown keys; numbers carry the
// reader's ranges and scenario limits, lists their lengths, enums their names. The cross-field
// rules are in the sections' descriptions (JSON Schema cannot compare two fields).
#include "mm/scenario/schema/schema.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>
#include <vector>

#include "mm/scenario/robot/robot_file.h"
#include "scenario/schema/json_value.h"
#include "scenario/schema/scenario_fields.h"
#include "scenario/schema/schema_describe.h"

namespace mm::scenario {
namespace detail {
namespace {

Json Described(Json schema, const std::string& description) {
  return schema.Set("description", Json::String(description));
}

// A number within `range` and `limit`; a finite one unless .inf is allowed (JSON Schema cannot
// say "finite", but a bound of +-DBL_MAX refuses YAML's .inf).
Json NumberSchema(const Range& range, const Limit& limit = {}) {
  const Bounds b = Effective(range, limit);
  Json j = Json::Object().Set("type", Json::String("number"));
  j.Set(b.lo_open ? "exclusiveMinimum" : "minimum",
        Json::Number(std::isinf(b.lo) ? -DBL_MAX : b.lo));
  if (!b.allow_inf) {
    j.Set(b.hi_open ? "exclusiveMaximum" : "maximum",
          Json::Number(std::isinf(b.hi) ? DBL_MAX : b.hi));
  }
  return j;
}

Json ListOf(Json item, std::size_t min_items, std::size_t max_items) {
  Json j = Json::Object().Set("type", Json::String("array")).Set("items", std::move(item));
  if (min_items > 0) j.Set("minItems", Json::Integer(static_cast<long long>(min_items)));
  j.Set("maxItems", Json::Integer(static_cast<long long>(max_items)));
  return j;
}

Json ClosedObject() {
  return Json::Object()
      .Set("type", Json::String("object"))
      .Set("additionalProperties", Json::Bool(false))
      .Set("properties", Json::Object());
}

class SchemaWriter {
 public:
  explicit SchemaWriter(Json* object) : object_(object), properties_(Json::Object()) {}
  ~SchemaWriter() { Finish(); }

  void Number(const char* k, double* v, const NumberSpec& s) {
    Json j = NumberSchema(s.range, s.limit);
    if (std::isfinite(*v)) j.Set("default", Json::Number(*v));
    Add(k, Described(std::move(j), WithUnit(s.doc, s.unit)));
  }
  void Integer(const char* k, int* v, const IntSpec& s) {
    Json j = Json::Object().Set("type", Json::String("integer"));
    j.Set("minimum", Json::Integer(s.lo));
    if (s.hi != std::numeric_limits<long long>::max()) j.Set("maximum", Json::Integer(s.hi));
    if (!s.only.empty()) {
      Json only = Json::Array();
      for (const long long value : s.only) only.Push(Json::Integer(value));
      j.Set("enum", std::move(only));
    }
    j.Set("default", Json::Integer(*v));
    Add(k, Described(std::move(j), s.doc));
  }
  void Seed(const char* k, std::uint64_t* v, const char* doc) {
    Json j = Json::Object().Set("type", Json::String("integer")).Set("minimum", Json::Integer(0));
    j.Set("maximum", Json::Unsigned(std::numeric_limits<std::uint64_t>::max()));
    Add(k, Described(j.Set("default", Json::Unsigned(*v)), doc));
  }
  void Bool(const char* k, bool* v, const char* doc) {
    Json j = Json::Object().Set("type", Json::String("boolean")).Set("default", Json::Bool(*v));
    Add(k, Described(std::move(j), doc));
  }
  void OptionalBool(const char* k, std::optional<bool>*, bool, const char* follows,
                    const char* doc) {
    Json types = Json::Array().Push(Json::String("boolean")).Push(Json::String("null"));
    Add(k, Described(Json::Object().Set("type", std::move(types)),
                     std::string(doc) + "; absent or null: as " + follows));
  }
  void String(const char* k, std::string* v, const char* doc) {
    Json j = Json::Object().Set("type", Json::String("string")).Set("default", Json::String(*v));
    Add(k, Described(std::move(j), doc));
  }
  void Path(const char* k, std::string* v, const char* doc) { String(k, v, doc); }
  template <typename E>
  void Enum(const char* k, E* v, const char*, const std::vector<std::pair<std::string, E>>& choices,
            const char* doc) {
    Json names = Json::Array();
    Json j = Json::Object().Set("type", Json::String("string"));
    for (const auto& c : choices) {
      names.Push(Json::String(c.first));
      if (c.second == *v) j.Set("default", Json::String(c.first));
    }
    Add(k, Described(j.Set("enum", std::move(names)), doc));
  }
  template <int N>
  void Vector(const char* k, Eigen::Matrix<double, N, 1>*, const VectorSpec& s) {
    Add(k, Described(VectorSchema<N>(s), WithUnit(s.doc, s.unit)));
  }
  void Arm(const char* k, RobotStart*, const char* doc) {
    // The homes of the default robot and of every shipped robot file: which of them the
    // scenario's robot.model has is checked when the scenario is loaded.
    std::vector<std::string> names = HomeNames();
    for (const std::string& robot : RobotNames()) {
      for (const sim::ArmHome& h : LoadRobot(robot).spec.homes) {
        if (std::find(names.begin(), names.end(), h.name) == names.end()) names.push_back(h.name);
      }
    }
    Json homes = Json::Array();
    for (const std::string& h : names) homes.Push(Json::String(h));
    Json any = Json::Array()
                   .Push(Json::Object().Set("type", Json::String("string")).Set("enum", homes))
                   .Push(ListOf(NumberSchema(kAny), 6, control::kMaxDofs - 3));
    Add(k, Described(Json::Object().Set("anyOf", std::move(any)), doc));
  }
  template <typename F>
  void Section(const char* k, const char* doc, F fields) {
    Json section = ClosedObject();
    std::string rules;
    {
      SchemaWriter inner(&section);
      fields(inner);
      rules = inner.rules_;
    }
    Add(k, Described(std::move(section), doc + rules));
  }
  template <typename T, typename F>
  void List(const char* k, std::vector<T>*, const ListSpec& s, F item_fields) {
    Json item = ClosedObject();
    {
      T defaults;
      SchemaWriter inner(&item);
      inner.require_all_ = s.all_keys_required;
      inner.required_key_ = s.required_key;
      item_fields(inner, defaults);
    }
    Add(k, Described(ListOf(std::move(item), 0, s.max_items), s.doc));
  }
  // A fault's keys depend on its type: one closed object per type (its type a constant, its
  // window and its own parameters), so that an editor refuses another type's parameter.
  template <typename F>
  void List(const char* k, std::vector<FaultSpec>*, const ListSpec& s, F item_fields) {
    Json types = Json::Array();
    for (const auto& [name, params] : FaultTypeChoices(FaultParams{})) {
      FaultSpec fault;
      fault.params = params;
      Json item = ClosedObject();
      {
        SchemaWriter inner(&item);
        inner.required_key_ = s.required_key;
        item_fields(inner, fault);
        inner.properties_.Set("type", Json::Object().Set("const", Json::String(name)));
      }
      types.Push(std::move(item));
    }
    Json item = Json::Object().Set("oneOf", std::move(types));
    Add(k, Described(ListOf(std::move(item), 0, s.max_items), s.doc));
  }
  template <int N>
  void VectorList(const char* k, std::vector<Eigen::Matrix<double, N, 1>>*, const ListSpec& s,
                  const VectorSpec& item) {
    Add(k, Described(ListOf(VectorSchema<N>(item), 0, s.max_items), s.doc));
  }
  template <typename F>
  void Rule(const char* doc, F) {
    rules_ += std::string(rules_.empty() ? "; rules: " : ", ") + doc;
  }

 private:
  template <int N>
  static Json VectorSchema(const VectorSpec& s) {
    Json list = ListOf(NumberSchema(s.range), N, N);
    if (s.nonzero)
      list.Set("not", Json::Object().Set("items", Json::Object().Set("const", Json::Integer(0))));
    if (!s.scalar_ok) return list;
    return Json::Object().Set("anyOf", Json::Array().Push(NumberSchema(s.range)).Push(list));
  }

  void Add(const char* key, Json schema) {
    properties_.Set(key, std::move(schema));
    required_.Push(Json::String(key));
  }

  void Finish() {
    object_->Set("properties", std::move(properties_));
    if (require_all_) {
      object_->Set("required", std::move(required_));
    } else if (required_key_) {
      object_->Set("required", Json::Array().Push(Json::String(required_key_)));
    }
  }

  Json* object_;
  Json properties_;
  Json required_ = Json::Array();
  bool require_all_ = false;
  const char* required_key_ = nullptr;
  std::string rules_;
};

}  // namespace
}  // namespace detail

std::string ScenarioJsonSchema() {
  using detail::Json;
  Json root = detail::ClosedObject();
  root.Set("$schema", Json::String("https://json-schema.org/draft/2020-12/schema"));
  root.Set("title", Json::String("mmsim scenario"));
  root.Set("description",
           Json::String("A scenario file of mmsim (docs/scenario-reference.md). Every key is "
                        "optional; an absent key keeps its default."));
  Scenario defaults;
  {
    detail::SchemaWriter writer(&root);
    detail::ScenarioFields(writer, defaults);
  }
  return root.Dump() + "\n";
}

}  // namespace mm::scenario
