// The strict YAML reader under the scenario loader (internal to mm::scenario): typed reads
// with range checks, unknown and duplicate keys, and errors (ScenarioError) that name the file,
// line, column and key path, or the --set override that wrote the bad value. It knows nothing of
// the scenario schema; Loader (scenario_loader.h) does.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "scenario/schema/field_spec.h"
#include "scenario/schema/scenario_overrides.h"
#include "scenario/schema/yaml_text.h"

namespace mm::scenario::detail {

// ---- The reader ---------------------------------------------------------------------------------

class YamlReader {
 public:
  // `source` names the file in messages; `overrides` are applied by ApplyOverrides.
  YamlReader(std::string source, std::vector<Override> overrides)
      : source_(std::move(source)), overrides_(std::move(overrides)) {}

  const std::string& source() const { return source_; }

  // Applies the overrides to `root` (a map), recording which paths each one wrote.
  void ApplyOverrides(YAML::Node root);

  // ---- Errors ----

  // The mark of the key at `path`, or of its nearest ancestor present in the file.
  YAML::Mark KeyMark(std::string path) const;

  // Throws the ScenarioError for `path`: "FILE:LINE:COL: path: message", or
  // "--set TEXT: ..." when an override wrote `path`.
  [[noreturn]] void FailAt(const YAML::Mark& mark, const std::string& path,
                           const std::string& message) const;
  // Same, at the node `n` (or at its key, for a null value).
  [[noreturn]] void Fail(const YAML::Node& n, const std::string& path,
                         const std::string& message) const;
  // "expected EXPECTED, found <what n is>".
  [[noreturn]] void Expected(const YAML::Node& n, const std::string& path,
                             const std::string& expected) const;

  // Runs a mm::control validator and turns its std::invalid_argument into a ScenarioError at
  // the nearest key.
  void Validate(const std::string& path, const std::function<void()>& check) const;

  // Checks that `n` is a map with only `valid` keys, no duplicates; records the key marks.
  void CheckMap(const YAML::Node& n, const std::string& path, const Keys& valid);

  // Whether a --set override wrote `path` (or a map holding it).
  bool SetByOverride(const std::string& path) const { return OverrideFor(path) != nullptr; }

  // Records where the list element (or key) at `path` is, for messages about it later.
  void RecordMark(const std::string& path, const YAML::Mark& mark) const {
    key_marks_[path] = mark;
  }

  // ---- Typed readers ----

  double Number(const YAML::Node& n, const std::string& path, const Range& r) const;
  // Same, then within `limit`.
  double Number(const YAML::Node& n, const std::string& path, const Range& r,
                const Limit& limit) const;
  // Fails unless the list `n` (at `path`, of `what`: "steps") has at most `max_items` items.
  void CheckListLength(const YAML::Node& n, const std::string& path, std::size_t max_items,
                       const std::string& what, const std::string& why) const;

  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const YAML::Node& n, const std::string& path, const Range& r,
                                     bool scalar_ok = false) const {
    Eigen::Matrix<double, N, 1> v;
    const std::string what = "a list of " + std::to_string(N) + " numbers" +
                             (scalar_ok ? " or one number for all" : "") + " (each " +
                             r.Describe() + ")";
    if (scalar_ok && n.IsScalar()) {
      double x = 0.0;
      if (IsQuoted(n) || !ParseDouble(n.Scalar(), &x)) Expected(n, path, what);
      v.setConstant(Number(n, path, r));
      return v;
    }
    if (!n.IsSequence() || n.size() != static_cast<std::size_t>(N)) Expected(n, path, what);
    for (int i = 0; i < N; ++i) {
      const std::string element = IndexPath(path, i);
      key_marks_[element] = n[i].Mark();
      v[i] = Number(n[i], element, r);
    }
    return v;
  }

  long long Integer(const YAML::Node& n, const std::string& path, long long lo, long long hi) const;
  std::uint64_t Unsigned(const YAML::Node& n, const std::string& path) const;
  bool Bool(const YAML::Node& n, const std::string& path) const;
  std::string String(const YAML::Node& n, const std::string& path) const;

  // One of `choices` (name, value), with a suggestion for a near miss.
  template <typename E>
  E Enum(const YAML::Node& n, const std::string& path, const std::string& what,
         const std::vector<std::pair<std::string, E>>& choices) const {
    Keys names;
    for (const auto& c : choices) names.push_back(c.first);
    if (n.IsScalar()) {
      for (const auto& c : choices) {
        if (c.first == n.Scalar()) return c.second;
      }
    }
    std::string msg = "expected " + what + ", found " + Describe(n);
    if (n.IsScalar()) {
      const std::string hint = Suggest(n.Scalar(), names);
      if (!hint.empty()) msg += "; did you mean '" + hint + "'?";
    }
    Fail(n, path, msg + " [valid: " + Join(names) + "]");
  }

 private:
  // A map value is merged key by key into an existing map (so --set controller={Q: 1} keeps
  // the file's other controller keys); anything else replaces.
  void Merge(YAML::Node parent, const PathStep& step, const YAML::Node& value,
             const std::string& path, std::size_t index);
  // parent[key] or parent[index]: the node one step down (a handle that assignment writes
  // through).
  static YAML::Node At(YAML::Node parent, const PathStep& step);
  // Fails unless `list` (at `path`) is a list with an item `index`.
  void CheckItem(const Override& o, const YAML::Node& list, const std::string& path,
                 int index) const;

  // The override that wrote `path` (or a map containing it), if any; the last one wins.
  const Override* OverrideFor(const std::string& path) const;

  YAML::Mark MarkOf(const YAML::Node& n, const std::string& path) const;
  // The file's position and key, never an override's.
  [[noreturn]] void FailInFile(const YAML::Mark& mark, const std::string& path,
                               const std::string& message) const;

  std::string source_;
  std::vector<Override> overrides_;
  std::vector<std::pair<std::string, std::size_t>> written_;  // (path, override index)
  // Marks of every key (and list element) read, by key path, for messages about values that
  // are checked after reading (cross-field ranges, the validators).
  mutable std::map<std::string, YAML::Mark> key_marks_;
};

// Calls fn(key, value, path) for each key of `n` present in the file.
template <typename Fn>
void ForEach(const YAML::Node& n, const std::string& path, Fn fn) {
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    const YAML::Node value = kv.second;
    fn(key, value, ChildPath(path, key));
  }
}

}  // namespace mm::scenario::detail
