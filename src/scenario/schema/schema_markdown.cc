// ScenarioReferenceMarkdown: the archive that walks the one declaration of the schema
// (scenario_fields.h) into docs/scenario-reference.md, one table per section (key, type,
// allowed values, default, description with unit) and the section's cross-field rules.
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "mm/scenario/schema/schema.h"
#include "scenario/schema/scenario_fields.h"
#include "scenario/schema/schema_describe.h"

namespace mm::scenario {
namespace detail {
namespace {

struct Table {
  std::string path;  // "controller.obstacles"; "" for the top level
  std::string doc;
  std::vector<std::string> rows;
  std::vector<std::string> rules;
};

std::string Code(const std::string& s) { return "`" + s + "`"; }

std::string Row(const std::string& key, const std::string& type, const std::string& allowed,
                const std::string& def, const std::string& doc) {
  return "| " + Code(key) + " | " + type + " | " + allowed + " | " + def + " | " + doc + " |";
}

std::string VectorType(int n, bool scalar_ok) {
  return "list of " + std::to_string(n) + " numbers" + (scalar_ok ? " (or one for all)" : "");
}

class DocWriter {
 public:
  DocWriter(std::vector<Table>* tables, std::size_t index) : tables_(tables), index_(index) {}

  void Number(const char* k, double* v, const NumberSpec& s) {
    Put(k, "number", Allowed(s.range, s.limit), FormatNumber(*v), WithUnit(s.doc, s.unit));
  }
  void Integer(const char* k, int* v, const IntSpec& s) {
    std::string allowed = "[" + std::to_string(s.lo) + ", " + std::to_string(s.hi) + "]";
    if (!s.only.empty()) {
      allowed.clear();
      for (const long long v : s.only) allowed += (allowed.empty() ? "" : ", ") + std::to_string(v);
    }
    Put(k, "integer", allowed, std::to_string(*v), s.doc);
  }
  void Seed(const char* k, std::uint64_t* v, const char* doc) {
    Put(k, "integer", "[0, 2^64 - 1]", std::to_string(*v), doc);
  }
  void Bool(const char* k, bool* v, const char* doc) {
    Put(k, "boolean", "true, false", *v ? "true" : "false", doc);
  }
  void OptionalBool(const char* k, std::optional<bool>*, bool, const char* follows,
                    const char* doc) {
    Put(k, "boolean or null", "true, false, null", std::string("as ") + follows, doc);
  }
  void String(const char* k, std::string* v, const char* doc) {
    Put(k, "string", "", v->empty() ? "\"\"" : Code(*v), doc);
  }
  void Path(const char* k, std::string* v, const char* doc) { String(k, v, doc); }
  template <typename E>
  void Enum(const char* k, E* v, const char*, const std::vector<std::pair<std::string, E>>& choices,
            const char* doc) {
    std::string names, def;
    for (const auto& c : choices) {
      names += (names.empty() ? "" : ", ") + Code(c.first);
      if (c.second == *v) def = Code(c.first);
    }
    Put(k, "name", names, def, doc);
  }
  template <int N>
  void Vector(const char* k, Eigen::Matrix<double, N, 1>* v, const VectorSpec& s) {
    const std::string allowed = s.range.Describe() + " each" + (s.nonzero ? ", not all 0" : "");
    Put(k, VectorType(N, s.scalar_ok), allowed, Code(FormatList<N>(*v)), WithUnit(s.doc, s.unit));
  }
  void Arm(const char* k, RobotStart* r, const char* doc) {
    std::string homes;
    for (const std::string& h : HomeNames()) homes += (homes.empty() ? "" : ", ") + Code(h);
    Put(k, "name or list of numbers",
        homes + " (the default robot; another robot: its file's homes), or one angle per arm "
                "joint within the joint limits",
        Code(r->arm_name), doc);
  }
  template <typename F>
  void Section(const char* k, const char* doc, F fields) {
    const std::size_t child = Open(k, doc);
    Put(k, "map", "see " + Code(Child(k)), "", doc);
    DocWriter inner(tables_, child);
    fields(inner);
  }
  template <typename T, typename F>
  void List(const char* k, std::vector<T>*, const ListSpec& s, F item_fields) {
    const std::string item = Child(k) + "[i]";
    Put(k, "list of maps",
        "at most " + std::to_string(s.max_items) + " " + s.item_what + "; see " + Code(item), "[]",
        s.doc);
    const std::string what = s.all_keys_required ? "one item; every key required"
                             : s.required_key    ? "one item; " + Code(s.required_key) + " required"
                                                 : "one item";
    const std::size_t child = Open(std::string(k) + "[i]", what);
    T defaults;
    DocWriter inner(tables_, child);
    item_fields(inner, defaults);
  }
  template <int N>
  void VectorList(const char* k, std::vector<Eigen::Matrix<double, N, 1>>*, const ListSpec& s,
                  const VectorSpec& item) {
    Put(k, "list of lists of " + std::to_string(N) + " numbers",
        "at most " + std::to_string(s.max_items) + " " + s.item_what + "; " +
            item.range.Describe() + " each",
        "[]", WithUnit(s.doc, item.unit));
  }
  template <typename F>
  void Rule(const char* doc, F) {
    (*tables_)[index_].rules.push_back(doc);
  }

 private:
  std::string Child(const std::string& key) const {
    return ChildPath((*tables_)[index_].path, key);
  }
  std::size_t Open(const std::string& key, const std::string& doc) {
    tables_->push_back(Table{Child(key), doc, {}, {}});
    return tables_->size() - 1;
  }
  void Put(const char* key, const std::string& type, const std::string& allowed,
           const std::string& def, const std::string& doc) {
    (*tables_)[index_].rows.push_back(Row(key, type, allowed, def, doc));
  }

  std::vector<Table>* tables_;
  std::size_t index_;
};

const char* const kIntro = R"(# Scenario reference

<!-- Generated by mm::scenario::ScenarioReferenceMarkdown() from src/scenario/schema/scenario_fields.h;
do not edit. Regenerate: MMSIM_UPDATE_REFERENCE=1 build/schema_test (or, with the CLI,
build/mmsim schema --reference > docs/scenario-reference.md). -->

A scenario file is YAML. Every key is optional: an absent key keeps the default below, which is
the paper's value from the config struct the key maps to. Unknown keys, wrong types, wrong list
lengths and out-of-range values are errors that name the file, line, column and key path. A
`--set key.path=value` override is applied on top of the file before validation, and its errors
name the override. `mmsim schema` prints the same schema as JSON Schema (draft 2020-12) for
editors.

Ranges: "a finite number" refuses .nan and .inf. A scenario limit is a bound far beyond any
experiment, refused because a count or a period derived from the value would leave its type.
Each config of `mm::control` and `mm::sim` declares its fields, ranges and rules once, next to
its struct (`Fields`); the library validators (`sim::ValidateWorldConfig`,
`sim::ValidateSceneConfig`, `control::Validate`, ...) and this reader walk the same
declarations, so a file's error names its key. Rules are cross-field checks, reported at the
key they name.

The control period is fixed at 0.008 s (125 Hz). A key whose default follows another key
(`lidar.enabled`, `lidar.noise`) may be null: it then follows that key, and the written
`scenario.yaml` of a run keeps it null with the resolved value in a comment.
)";

}  // namespace
}  // namespace detail

std::string ScenarioReferenceMarkdown() {
  std::vector<detail::Table> tables{{"", "keys at the top level of the file", {}, {}}};
  Scenario defaults;
  {
    detail::DocWriter writer(&tables, 0);
    detail::ScenarioFields(writer, defaults);
  }
  std::string out = detail::kIntro;
  for (const detail::Table& t : tables) {
    out += "\n## " + (t.path.empty() ? std::string("Top level") : detail::Code(t.path)) + "\n\n";
    std::string doc = t.doc;
    if (!doc.empty()) doc[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(doc[0])));
    out += doc + ".\n\n";
    out += "| Key | Type | Allowed | Default | Description |\n|---|---|---|---|---|\n";
    for (const std::string& row : t.rows) out += row + "\n";
    if (!t.rules.empty()) {
      out += "\nRules:\n\n";
      for (const std::string& rule : t.rules) out += "- " + rule + "\n";
    }
  }
  return out;
}

}  // namespace mm::scenario
