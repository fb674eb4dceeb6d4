// The archive that reads a robot file (internal to mm::scenario): the declaration of
// mm/sim/mjcf_robot_spec.h walked over the parsed YAML, on YamlReader's strict reads and
// FILE:LINE:COL: key messages. Every declared key is required except the few in kOptional.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "mm/sim/mjcf_robot_spec.h"
#include "scenario/schema/key_collector.h"
#include "scenario/schema/yaml_reader.h"

namespace mm::scenario::detail {

class RobotReader {
 public:
  RobotReader(std::string source, std::filesystem::path dir)
      : r_(std::move(source), {}), dir_(std::move(dir)) {}

  // Reads the whole file into `out` (its rules included).
  void Read(const YAML::Node& root, sim::RobotSpec* out);
  // Fails at the key `path` (where it is in the file).
  [[noreturn]] void FailAt(const std::string& path, const std::string& message) const {
    r_.FailAt(r_.KeyMark(path), path, message);
  }

  void Number(const char* key, double* out, const NumberSpec& spec);
  void String(const char* key, std::string* out, const char* doc);
  void Path(const char* key, std::string* out, const char* doc);
  void Numbers(const char* key, std::vector<double>* out, const VectorSpec& spec);
  template <typename E, typename C>
  void Enum(const char* key, E* out, const char* what, const C& choices, const char*) {
    if (Mine(key)) *out = r_.Enum(Value(), Here(), what, choices);
  }
  template <int N>
  void Vector(const char* key, Eigen::Matrix<double, N, 1>* out, const VectorSpec& spec) {
    if (Mine(key)) *out = r_.Vector<N>(Value(), Here(), spec.range);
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
      out->push_back(r_.Vector<N>(n[i], item_path, item.range));
    }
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
      ReadMap(n[i], item_path, [&](auto& a) { item_fields(a, item); });
      out->push_back(std::move(item));
    }
  }
  template <typename F>
  void Rule(const char*, F rule) {
    if (!frame_.rules) return;
    const RuleError e = rule();
    if (!e.path.empty()) FailAt(ChildPath(frame_.path, e.path), e.message);
  }

 private:
  struct Frame {
    std::string path, key;
    const YAML::Node* value = nullptr;
    bool rules = false;
  };
  bool Mine(const char* key) const { return !frame_.rules && frame_.key == key; }
  std::string Here() const { return ChildPath(frame_.path, frame_.key); }
  const YAML::Node& Value() const { return *frame_.value; }

  template <typename F>
  void ReadMap(const YAML::Node& n, const std::string& path, F fields) {
    KeyCollector keys;
    fields(keys);
    r_.CheckMap(n, path, keys.keys);
    RequireKeys(n, path, keys.keys);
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
  void RequireKeys(const YAML::Node& n, const std::string& path, const Keys& keys) const;

  YamlReader r_;
  std::filesystem::path dir_;
  Frame frame_;
};

// The keys a robot file may leave out (their defaults then hold): the key paths.
extern const std::vector<std::string> kOptionalRobotKeys;

}  // namespace mm::scenario::detail
