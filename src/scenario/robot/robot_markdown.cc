// RobotReferenceMarkdown: the declaration of mm/sim/mjcf_robot_spec.h walked into the key
// tables of docs/robots.md (key, type, allowed values, required, description with unit).
#include <algorithm>
#include <string>
#include <vector>

#include "mm/scenario/robot/robot_file.h"
#include "scenario/robot/robot_reader.h"
#include "scenario/schema/yaml_text.h"

namespace mm::scenario {
namespace detail {
namespace {

struct Table {
  std::string path, doc;
  std::vector<std::string> rows;
};

class RobotDocWriter {
 public:
  RobotDocWriter(std::vector<Table>* tables, std::size_t index) : tables_(tables), index_(index) {}

  void Number(const char* k, double*, const NumberSpec& s) {
    Put(k, "number", s.range.Describe(), Unit(s.doc, s.unit));
  }
  void String(const char* k, std::string*, const char* doc) { Put(k, "string", "", doc); }
  void Path(const char* k, std::string*, const char* doc) { Put(k, "file path", "", doc); }
  template <typename E, typename C>
  void Enum(const char* k, E*, const char*, const C& choices, const char* doc) {
    std::string names;
    for (const auto& c : choices) names += (names.empty() ? "`" : ", `") + c.first + "`";
    Put(k, "name", names, doc);
  }
  template <int N>
  void Vector(const char* k, Eigen::Matrix<double, N, 1>*, const VectorSpec& s) {
    Put(k, "list of " + std::to_string(N) + " numbers", s.range.Describe() + " each",
        Unit(s.doc, s.unit));
  }
  void Numbers(const char* k, std::vector<double>*, const VectorSpec& s) {
    Put(k, "list of numbers", s.range.Describe() + " each", Unit(s.doc, s.unit));
  }
  template <int N>
  void VectorList(const char* k, std::vector<Eigen::Matrix<double, N, 1>>*, const ListSpec& l,
                  const VectorSpec& s) {
    Put(k, "list of [x, y]", "at least 3, at most " + std::to_string(l.max_items),
        Unit(l.doc, s.unit));
  }
  template <typename F>
  void Section(const char* k, const char* doc, F fields) {
    Put(k, "section", "", doc);
    Nested(k, doc, fields);
  }
  template <typename T, typename F>
  void List(const char* k, std::vector<T>*, const ListSpec& l, F item_fields) {
    Put(k, "list of maps", "at most " + std::to_string(l.max_items), l.doc);
    T item;
    Nested((std::string(k) + "[]").c_str(), l.expected, [&](auto& a) { item_fields(a, item); });
  }
  template <typename F>
  void Rule(const char*, F) {}

 private:
  static std::string Unit(const char* doc, const char* unit) {
    return *unit ? std::string(doc) + " (" + unit + ")" : std::string(doc);
  }
  std::string Path(const char* k) const { return ChildPath((*tables_)[index_].path, k); }
  template <typename F>
  void Nested(const char* k, const char* doc, F fields) {
    tables_->push_back({Path(k), doc, {}});
    RobotDocWriter inner(tables_, tables_->size() - 1);
    fields(inner);
  }
  void Put(const char* k, const std::string& type, const std::string& allowed,
           const std::string& doc) {
    const std::string path = ChildPath((*tables_)[index_].path, k);
    const bool optional = std::find(kOptionalRobotKeys.begin(), kOptionalRobotKeys.end(), path) !=
                          kOptionalRobotKeys.end();
    (*tables_)[index_].rows.push_back("| `" + std::string(k) + "` | " + type + " | " + allowed +
                                      " | " + (optional ? "no" : "yes") + " | " + doc + " |");
  }

  std::vector<Table>* tables_;
  std::size_t index_;
};

}  // namespace
}  // namespace detail

std::string RobotReferenceMarkdown() {
  std::vector<detail::Table> tables = {{"", "The top level of robot.yaml.", {}}};
  sim::RobotSpec spec;
  detail::RobotDocWriter writer(&tables, 0);
  sim::Fields(writer, spec);
  std::string out =
      "<!-- Generated from the declaration in include/mm/sim/mjcf_robot_spec.h by "
      "`mmsim robots --reference`; tests/scenario/robot/robot_file_test.cc checks it. -->\n";
  for (const detail::Table& t : tables) {
    out += "\n#### " + (t.path.empty() ? std::string("top level") : "`" + t.path + "`") + "\n\n" +
           t.doc + "\n\n| key | type | allowed | required | description |\n|---|---|---|---|---|\n";
    for (const std::string& row : t.rows) out += row + "\n";
  }
  return out;
}

}  // namespace mm::scenario
