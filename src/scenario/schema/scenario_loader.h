// The scenario reader (internal to mm::scenario): the archive that walks the one declaration of
// the schema (scenario_fields.h) over a parsed file, on YamlReader's strict reads and messages.
// A section's keys are checked first (unknown, duplicate), then read in the file's order, then
// the section's rules are checked; Load runs the library validators last.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenario/schema/field_spec.h"
#include "scenario/schema/key_collector.h"
#include "mm/scenario/robot/robot_file.h"
#include "mm/scenario/scenario.h"
#include "scenario/schema/scenario_loader_limits.h"
#include "scenario/schema/scenario_overrides.h"
#include "scenario/schema/yaml_reader.h"

namespace mm::scenario::detail {

class Loader {
 public:
  Loader(std::string source, std::vector<Override> overrides, std::filesystem::path base_dir)
      : r_(std::move(source), std::move(overrides)), base_dir_(std::move(base_dir)) {}

  void ApplyOverrides(YAML::Node root) { r_.ApplyOverrides(root); }

  // Reads and validates `root`; `default_name` is used when the file gives no name.
  Scenario Load(const YAML::Node& root, const std::string& default_name);

  // ---- The archive: each call reads its key when it is the one being dispatched ----

  void Number(const char* key, double* out, const NumberSpec& spec);
  void Integer(const char* key, int* out, const IntSpec& spec);
  void Seed(const char* key, std::uint64_t* out, const char* doc);
  void Bool(const char* key, bool* out, const char* doc);
  // null (or the key absent) leaves the default that follows another key.
  void OptionalBool(const char* key, std::optional<bool>* out, bool resolved, const char* follows,
                    const char* doc);
  void String(const char* key, std::string* out, const char* doc);
  // A file path, resolved against the scenario file's folder; must exist.
  void Path(const char* key, std::string* out, const char* doc);
  void Arm(const char* key, RobotStart* out, const char* doc);

  template <typename E>
  void Enum(const char* key, E* out, const char* what,
            const std::vector<std::pair<std::string, E>>& choices, const char*) {
    if (Mine(key)) *out = r_.Enum(Value(), Here(), what, choices);
  }

  template <int N>
  void Vector(const char* key, Eigen::Matrix<double, N, 1>* out, const VectorSpec& spec) {
    if (!Mine(key)) return;
    const std::string path = Here();
    const Eigen::Matrix<double, N, 1> v = r_.Vector<N>(Value(), path, spec.range, spec.scalar_ok);
    if (spec.nonzero && !(v.norm() > 0.0)) r_.Expected(Value(), path, "a non-zero axis");
    *out = v;
  }

  template <typename F>
  void Section(const char* key, const char*, F fields) {
    if (Mine(key)) ReadMap(Value(), Here(), fields);
  }

  template <typename T, typename F>
  void List(const char* key, std::vector<T>* out, const ListSpec& spec, F item_fields) {
    if (!Mine(key)) return;
    const YAML::Node n = Value();
    const std::string path = Here();
    CheckList(n, path, spec);
    out->clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string item_path = IndexPath(path, static_cast<int>(i));
      r_.RecordMark(item_path, n[i].Mark());
      T item;
      auto fields = [&](auto& a) { item_fields(a, item); };
      ReadMap(n[i], item_path, fields);
      if (spec.all_keys_required) {
        KeyCollector keys;
        fields(keys);
        RequireAll(n[i], item_path, keys.keys);
      }
      if (spec.required_key) RequireAll(n[i], item_path, {spec.required_key});
      out->push_back(std::move(item));
    }
  }

  template <int N>
  void VectorList(const char* key, std::vector<Eigen::Matrix<double, N, 1>>* out,
                  const ListSpec& spec, const VectorSpec& item) {
    if (!Mine(key)) return;
    const YAML::Node n = Value();
    const std::string path = Here();
    CheckList(n, path, spec);
    out->clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string item_path = IndexPath(path, static_cast<int>(i));
      r_.RecordMark(item_path, n[i].Mark());
      out->push_back(r_.Vector<N>(n[i], item_path, item.range, item.scalar_ok));
    }
  }

  template <typename F>
  void Rule(const char*, F rule) {
    if (!frame_.rules) return;
    const RuleError e = rule();
    if (e.path.empty()) return;
    const std::string path = ChildPath(frame_.path, e.path);
    r_.FailAt(r_.KeyMark(path), path, e.message);
  }

 private:
  // Where the walk is: the section's path and the key being read, or the rules pass.
  struct Frame {
    std::string path;
    std::string key;
    // Not a YAML::Node: assigning one node handle to another writes through into the tree.
    const YAML::Node* value = nullptr;
    bool rules = false;
  };

  bool Mine(const char* key) const { return !frame_.rules && frame_.key == key; }
  std::string Here() const { return ChildPath(frame_.path, frame_.key); }
  const YAML::Node& Value() const { return *frame_.value; }

  // Checks the map's keys, reads each present key in the file's order, then the rules.
  template <typename F>
  void ReadMap(const YAML::Node& n, const std::string& path, F fields) {
    KeyCollector keys;
    fields(keys);
    r_.CheckMap(n, path, keys.keys);
    const Frame saved = frame_;
    for (const auto& kv : n) {
      const YAML::Node value = kv.second;
      frame_ = Frame{path, kv.first.Scalar(), &value, false};
      fields(*this);
    }
    frame_ = Frame{path, "", nullptr, true};
    fields(*this);
    frame_ = saved;
  }

  void CheckList(const YAML::Node& n, const std::string& path, const ListSpec& spec) const;
  void RequireAll(const YAML::Node& item, const std::string& path, const Keys& keys) const;
  void CheckName(const Scenario& s, bool name_given) const;
  // The robot section (scenario_robot_checks.cc): the robot the file names is loaded before
  // its keys are read, as robot.arm's size and homes are the robot's.
  void PeekRobot(const YAML::Node& root);
  void DefaultArm(RobotStart* robot) const;
  void ReadArmList(const YAML::Node& v, const std::string& path, RobotStart* robot);
  void CheckArm(const Scenario& s) const;
  void CheckArmInUrdf(const Scenario& s) const;
  void CheckRobotSizedKeys(const Scenario& s) const;
  void RunValidators(const Scenario& s, const YAML::Node& root) const;

  YamlReader r_;
  std::filesystem::path base_dir_;
  std::optional<RobotFile> robot_;  // robot.model's file; none: the default robot
  bool arm_given_ = false;          // robot.arm is in the file (or an override)
  Frame frame_;
};

// Parses `yaml` (from `source`, which names it in messages) and `override_texts`, applies the
// overrides and loads the result. Throws ScenarioError.
// The text of an input file (`what`: "scenario", "study"), refusing folders, devices and
// files over 16 MiB with a ScenarioError naming the file.
std::string ReadInputFile(const std::string& path, const std::string& what);

Scenario LoadFromText(const std::string& yaml, const std::string& source,
                      const std::vector<std::string>& override_texts,
                      const std::filesystem::path& base_dir);

}  // namespace mm::scenario::detail
