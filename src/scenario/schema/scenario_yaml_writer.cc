// ToYaml: the effective scenario as a file that loads back to the same Scenario, written by the
// archive that walks the one declaration of the schema (scenario_fields.h): every key, in the
// declaration's order, numbers in shortest round-trip form, sections as blocks and list items
// in flow style.
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

#include "mm/scenario/robot/robot_file.h"
#include "mm/scenario/scenario.h"
#include "scenario/schema/scenario_fields.h"
#include "scenario/schema/yaml_text.h"

namespace mm::scenario {
namespace detail {
namespace {

// Whether the start's arm is the home it is named after, exactly: the default robot's homes,
// or those of the robot file robot.model names.
bool IsNamedHome(const RobotStart& r, const std::vector<std::string>& default_homes) {
  if (r.arm_name.empty()) return false;
  if (r.model.empty()) {
    return std::find(default_homes.begin(), default_homes.end(), r.arm_name) !=
               default_homes.end() &&
           r.arm.size() == 6 && HomeArm(r.arm_name) == r.arm;
  }
  for (const sim::ArmHome& h : LoadRobot(r.model).spec.homes) {
    if (h.name != r.arm_name || h.q.size() != static_cast<std::size_t>(r.arm.size())) continue;
    return std::equal(h.q.begin(), h.q.end(), r.arm.data());
  }
  return false;
}

class YamlWriter {
 public:
  YamlWriter(std::ostringstream* os, int indent, bool flow)
      : os_(os), indent_(indent), flow_(flow) {}

  void Number(const char* k, double* v, const NumberSpec&) { Put(k, FormatNumber(*v)); }
  void Integer(const char* k, int* v, const IntSpec&) { Put(k, std::to_string(*v)); }
  void Seed(const char* k, std::uint64_t* v, const char*) { Put(k, std::to_string(*v)); }
  void Bool(const char* k, bool* v, const char*) { Put(k, *v ? "true" : "false"); }
  void OptionalBool(const char* k, std::optional<bool>* v, bool resolved, const char* follows,
                    const char*) {
    if (v->has_value()) return Put(k, **v ? "true" : "false");
    Put(k, "null",
        std::string("null: as ") + follows + " (" + (resolved ? "true" : "false") + " here)");
  }
  void String(const char* k, std::string* v, const char*) { Put(k, Quote(*v)); }
  void Path(const char* k, std::string* v, const char*) { Put(k, Quote(*v)); }
  template <typename E>
  void Enum(const char* k, E* v, const char*, const std::vector<std::pair<std::string, E>>& choices,
            const char*) {
    for (const auto& c : choices) {
      if (c.second == *v) return Put(k, c.first);
    }
    throw std::invalid_argument(std::string("ToYaml: ") + k + " holds a value with no name");
  }
  template <int N>
  void Vector(const char* k, Eigen::Matrix<double, N, 1>* v, const VectorSpec&) {
    Put(k, FormatList<N>(*v));
  }
  void Arm(const char* k, RobotStart* r, const char*) {
    const std::vector<std::string>& homes = HomeNames();
    Put(k, IsNamedHome(*r, homes) ? r->arm_name : FormatDynamicList(r->arm));
  }
  template <typename F>
  void Section(const char* k, const char*, F fields) {
    *os_ << std::string(indent_, ' ') << k << ":\n";
    YamlWriter inner(os_, indent_ + 2, false);
    fields(inner);
  }
  template <typename T, typename F>
  void List(const char* k, std::vector<T>* items, const ListSpec&, F item_fields) {
    std::ostringstream text;
    text << "[";
    for (std::size_t i = 0; i < items->size(); ++i) {
      text << (i ? ", " : "") << "{";
      YamlWriter inner(&text, 0, true);
      item_fields(inner, (*items)[i]);
      text << "}";
    }
    Put(k, text.str() + "]");
  }
  template <int N>
  void VectorList(const char* k, std::vector<Eigen::Matrix<double, N, 1>>* items, const ListSpec&,
                  const VectorSpec&) {
    std::string text = "[";
    for (std::size_t i = 0; i < items->size(); ++i) {
      text += (i ? ", " : "") + FormatList<N>((*items)[i]);
    }
    Put(k, text + "]");
  }
  template <typename F>
  void Rule(const char*, F) {}

 private:
  void Put(const char* key, const std::string& value, const std::string& comment = "") {
    if (flow_) {
      *os_ << (first_ ? "" : ", ") << key << ": " << value;
      first_ = false;
      return;
    }
    *os_ << std::string(indent_, ' ') << key << ": " << value;
    if (!comment.empty()) *os_ << "  # " << comment;
    *os_ << "\n";
  }

  std::ostringstream* os_;
  int indent_;
  bool flow_;
  bool first_ = true;
};

}  // namespace
}  // namespace detail

std::string ToYaml(const Scenario& scenario) {
  const control::ObstacleExtractionConfig& x = scenario.lidar.extraction;
  if (x.clusters.max_distance_m != x.buckets.max_distance_m) {
    throw std::invalid_argument(
        "ToYaml: lidar max_distance_m differs between the cluster and bucket methods");
  }
  std::ostringstream os;
  os << "# Effective scenario (defaults + file + --set overrides), written by mmsim.\n";
  if (!scenario.source.empty()) {
    std::string src = scenario.source;
    std::replace(src.begin(), src.end(), '\n', ' ');
    os << "# Loaded from: " << src << "\n";
  }
  Scenario s = scenario;  // the archive takes members by pointer; nothing is changed
  detail::YamlWriter writer(&os, 0, false);
  detail::ScenarioFields(writer, s);
  return os.str();
}

}  // namespace mm::scenario
