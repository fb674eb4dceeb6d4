// The archive that only lists a section's keys, in declaration order: the scenario reader and
// the robot-file reader check a section's keys (unknown, duplicate, required) with it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mm/scenario/scenario.h"
#include "scenario/schema/field_spec.h"
#include "scenario/schema/yaml_reader.h"

namespace mm::scenario::detail {

struct KeyCollector {
  Keys keys;
  void Add(const char* key) { keys.emplace_back(key); }
  void Number(const char* k, double*, const NumberSpec&) { Add(k); }
  void Integer(const char* k, int*, const IntSpec&) { Add(k); }
  void Seed(const char* k, std::uint64_t*, const char*) { Add(k); }
  void Bool(const char* k, bool*, const char*) { Add(k); }
  void OptionalBool(const char* k, std::optional<bool>*, bool, const char*, const char*) { Add(k); }
  void String(const char* k, std::string*, const char*) { Add(k); }
  void Path(const char* k, std::string*, const char*) { Add(k); }
  template <typename E, typename C>
  void Enum(const char* k, E*, const char*, const C&, const char*) {
    Add(k);
  }
  template <int N>
  void Vector(const char* k, Eigen::Matrix<double, N, 1>*, const VectorSpec&) {
    Add(k);
  }
  void Arm(const char* k, RobotStart*, const char*) { Add(k); }
  void Numbers(const char* k, std::vector<double>*, const VectorSpec&) { Add(k); }
  template <typename F>
  void Section(const char* k, const char*, F) {
    Add(k);
  }
  template <typename T, typename F>
  void List(const char* k, std::vector<T>*, const ListSpec&, F) {
    Add(k);
  }
  template <int N>
  void VectorList(const char* k, std::vector<Eigen::Matrix<double, N, 1>>*, const ListSpec&,
                  const VectorSpec&) {
    Add(k);
  }
  template <typename F>
  void Rule(const char*, F) {}
};

}  // namespace mm::scenario::detail
