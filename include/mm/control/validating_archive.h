// The archive that checks a config against its one declaration (fields.h): every number in its
// range (and limit), every integer, vector, enum and list as declared, then the declared rules
// across fields. A config's constructor (or Validate) runs it, so the library refuses exactly
// what the scenario reader refuses, with the same words, prefixed by the config and field:
// "ObstacleDamperConfig.xi: expected a finite number > 0 (m/s), found -1". It runs at
// construction only, never per tick.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mm/control/dims.h"
#include "mm/control/fields.h"

namespace mm::control {

class ValidatingArchive {
 public:
  /// `path` names the config in messages ("ObstacleDamperConfig", "circles[0]").
  explicit ValidatingArchive(std::string path) : path_(std::move(path)) {}

  void Number(const char* key, const double* v, const NumberSpec& s) const {
    CheckNumber(Child(key), *v, s.range, s.unit);
    if (s.limit.IsSet() && !s.limit.Contains(*v)) {
      Fail(Child(key),
           "expected " + s.limit.Describe() + " (" + s.limit.why + "), found " + FormatNumber(*v));
    }
    if (s.check) {
      const std::string expected = s.check(*v);
      if (!expected.empty())
        Fail(Child(key), "expected " + expected + ", found " + FormatNumber(*v));
    }
  }

  void Integer(const char* key, const int* v, const IntSpec& s) const {
    if (!s.Contains(*v))
      Fail(Child(key), "expected " + s.Describe() + ", found " + std::to_string(*v));
  }

  void Bool(const char*, const bool*, const char*) const {}

  template <typename E>
  void Enum(const char* key, const E* v, const char* what,
            const std::vector<std::pair<std::string, E>>& choices, const char*) const {
    std::string valid;
    for (const auto& c : choices) {
      if (c.second == *v) return;
      valid += (valid.empty() ? "" : ", ") + c.first;
    }
    Fail(Child(key), std::string("expected ") + what + ", found value " +
                         std::to_string(static_cast<long long>(*v)) + " [valid: " + valid + "]");
  }

  template <int N>
  void Vector(const char* key, const Eigen::Matrix<double, N, 1>* v, const VectorSpec& s) const {
    for (int i = 0; i < N; ++i) {
      std::string at = Child(key) + "[" + std::to_string(i) + "]";
      if (s.entry_name != nullptr) at += " (" + std::string(s.entry_name(i)) + ")";
      CheckNumber(at, (*v)[i], s.range, s.unit);
    }
    if (s.nonzero && !(v->norm() > 0.0)) Fail(Child(key), "expected a non-zero axis, found 0");
  }

  /// A robot-sized vector (dims.h): every entry it has.
  void Vector(const char* key, const VectorNd* v, const VectorSpec& s) const {
    for (int i = 0; i < v->size(); ++i) {
      std::string at = Child(key) + "[" + std::to_string(i) + "]";
      if (s.entry_name != nullptr) at += " (" + std::string(s.entry_name(i)) + ")";
      CheckNumber(at, (*v)[i], s.range, s.unit);
    }
    if (s.nonzero && !(v->norm() > 0.0)) Fail(Child(key), "expected a non-zero axis, found 0");
  }

  template <typename T, typename F>
  void List(const char* key, const std::vector<T>* items, const ListSpec& s, F item_fields) const {
    if (s.max_items > 0 && items->size() > s.max_items) {
      Fail(Child(key), "expected at most " + std::to_string(s.max_items) + " " + s.item_what +
                           ", found " + std::to_string(items->size()));
    }
    for (std::size_t i = 0; i < items->size(); ++i) {
      const ValidatingArchive item(Child(key) + "[" + std::to_string(i) + "]");
      // The archive only reads; Fields takes a mutable config because the reader writes it.
      item_fields(item, const_cast<T&>((*items)[i]));
    }
  }

  template <int N>
  void VectorList(const char* key, const std::vector<Eigen::Matrix<double, N, 1>>* items,
                  const ListSpec& s, const VectorSpec& item) const {
    if (s.max_items > 0 && items->size() > s.max_items) {
      Fail(Child(key), "expected at most " + std::to_string(s.max_items) + " " + s.item_what +
                           ", found " + std::to_string(items->size()));
    }
    for (std::size_t i = 0; i < items->size(); ++i) {
      const std::string at = Child(key) + "[" + std::to_string(i) + "]";
      for (int k = 0; k < N; ++k) {
        CheckNumber(at + "[" + std::to_string(k) + "]", (*items)[i][k], item.range, item.unit);
      }
    }
  }

  template <typename F>
  void Section(const char* key, const char*, F fields) const {
    const ValidatingArchive section(Child(key));
    fields(section);
  }

  template <typename F>
  void Rule(const char*, F rule) const {
    const RuleError e = rule();
    if (!e.path.empty()) Fail(Child(e.path), e.message);
  }

 private:
  std::string Child(const std::string& key) const { return path_ + "." + key; }

  static void CheckNumber(const std::string& at, double v, const Range& r, const char* unit) {
    if (r.Contains(v)) return;
    const std::string u = *unit ? std::string(" (") + unit + ")" : "";
    Fail(at, "expected " + r.Describe() + u + ", found " + FormatNumber(v));
  }

  [[noreturn]] static void Fail(const std::string& at, const std::string& message) {
    throw std::invalid_argument(at + ": " + message);
  }

  std::string path_;
};

/// Throws std::invalid_argument naming `name` and the field unless `config` satisfies its
/// declaration Fields(archive, config) (found by ADL).
template <typename Config>
void ValidateFields(const char* name, const Config& config) {
  const ValidatingArchive a(name);
  // The archive only reads; Fields takes a mutable config because the reader writes it.
  Fields(a, const_cast<Config&>(config));
}

}  // namespace mm::control
