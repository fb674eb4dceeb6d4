#include "scenario/schema/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "scenario/schema/key_renames.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario::detail {

// ---- Overrides and where they wrote -------------------------------------------------------------

void YamlReader::ApplyOverrides(YAML::Node root) {
  for (std::size_t i = 0; i < overrides_.size(); ++i) {
    const Override& o = overrides_[i];
    YAML::Node cur = root;
    std::string path;
    for (std::size_t k = 0; k < o.steps.size(); ++k) {
      const PathStep& step = o.steps[k];
      if (step.index >= 0) CheckItem(o, cur, path, step.index);
      const std::string here =
          step.index >= 0 ? IndexPath(path, step.index) : ChildPath(path, step.key);
      if (k + 1 == o.steps.size()) {
        Merge(cur, step, o.value, here, i);
        break;
      }
      // A missing map on the way to a key is made; a list is never made (which item is it?).
      const PathStep& next = o.steps[k + 1];
      YAML::Node child = At(cur, step);
      if (next.index < 0 && (!child || child.IsNull())) {
        child = YAML::Node(YAML::NodeType::Map);  // assigns through to cur's entry
        written_.emplace_back(here, i);
      } else if (next.index < 0 && !child.IsMap()) {
        FailOverride(
            o.text,
            here + ": expected a map to set '" + next.key + "' in, found " + Describe(child),
            source_, here);
      }
      cur.reset(child);
      path = here;
    }
  }
}

YAML::Node YamlReader::At(YAML::Node parent, const PathStep& step) {
  // An index is only used after CheckItem: yaml-cpp turns a list indexed past its end into a
  // map.
  return step.index >= 0 ? parent[static_cast<std::size_t>(step.index)] : parent[step.key];
}

void YamlReader::CheckItem(const Override& o, const YAML::Node& list, const std::string& path,
                           int index) const {
  const std::string item = "[" + std::to_string(index) + "]";
  if (!list.IsSequence()) {
    // Defaults are not in the file's tree: an index can only change a list the file wrote.
    FailOverride(o.text,
                 path + ": expected a list to take item " + item + " of, found " + Describe(list) +
                     " (an index changes an item of a list written in the file or an earlier "
                     "--set; give the whole value instead: --set " +
                     path + "=[...])",
                 source_, path);
  }
  if (static_cast<std::size_t>(index) >= list.size()) {
    FailOverride(o.text,
                 path + ": no item " + item + ", the list has " + std::to_string(list.size()) +
                     (list.size() == 1 ? " item" : " items") +
                     " (--set changes items, it does not add them)",
                 source_, path);
  }
}

void YamlReader::Merge(YAML::Node parent, const PathStep& step, const YAML::Node& value,
                       const std::string& path, std::size_t index) {
  YAML::Node target = At(parent, step);
  if (value.IsMap() && target && target.IsMap()) {
    for (const auto& kv : value) {  // *it is a temporary pair of node handles
      if (!kv.first.IsScalar()) {
        FailOverride(overrides_[index].text,
                     path + ": expected key names in the map, found " + Describe(kv.first), source_,
                     path);
      }
      const std::string child = kv.first.Scalar();
      Merge(target, PathStep{child, -1}, kv.second, ChildPath(path, child), index);
    }
    return;
  }
  target = value;  // assigns through to parent's entry
  written_.emplace_back(path, index);
}

const Override* YamlReader::OverrideFor(const std::string& path) const {
  for (auto it = written_.rbegin(); it != written_.rend(); ++it) {
    const std::string& w = it->first;
    if (path == w || (path.size() > w.size() && path.compare(0, w.size(), w) == 0 &&
                      (path[w.size()] == '.' || path[w.size()] == '['))) {
      return &overrides_[it->second];
    }
  }
  return nullptr;
}

// ---- Errors -------------------------------------------------------------------------------------

YAML::Mark YamlReader::MarkOf(const YAML::Node& n, const std::string& path) const {
  // A null value's mark points at the next token; its key's mark is where the reader looks.
  if (n.IsDefined() && !n.IsNull() && !n.Mark().is_null()) return n.Mark();
  return KeyMark(path);
}

YAML::Mark YamlReader::KeyMark(std::string path) const {
  while (!path.empty()) {
    if (auto it = key_marks_.find(path); it != key_marks_.end()) return it->second;
    const auto cut = path.find_last_of(".[");
    path = cut == std::string::npos ? "" : path.substr(0, cut);
  }
  return YAML::Mark::null_mark();
}

void YamlReader::FailAt(const YAML::Mark& mark, const std::string& path,
                        const std::string& message) const {
  if (const Override* o = OverrideFor(path)) {
    const std::string where = path == o->path ? "" : path + ": ";
    throw ScenarioError("--set " + Abbreviate(o->text) + ": " + where + message, source_, 0, 0,
                        path);
  }
  FailInFile(mark, path, message);
}

void YamlReader::FailInFile(const YAML::Mark& mark, const std::string& path,
                            const std::string& message) const {
  std::string msg = source_;
  int line = 0, column = 0;
  if (!mark.is_null()) {
    line = mark.line + 1;
    column = mark.column + 1;
    msg += ":" + std::to_string(line) + ":" + std::to_string(column);
  }
  msg += ": " + (path.empty() ? "" : path + ": ") + message;
  throw ScenarioError(msg, source_, line, column, path);
}

void YamlReader::Fail(const YAML::Node& n, const std::string& path,
                      const std::string& message) const {
  FailAt(MarkOf(n, path), path, message);
}

void YamlReader::Expected(const YAML::Node& n, const std::string& path,
                          const std::string& expected) const {
  Fail(n, path, "expected " + expected + ", found " + Describe(n));
}

void YamlReader::Validate(const std::string& path, const std::function<void()>& check) const {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    FailAt(KeyMark(path), path, e.what());
  }
}

void YamlReader::CheckMap(const YAML::Node& n, const std::string& path, const Keys& valid) {
  if (!n.IsMap()) {
    Expected(n, path, "a map with keys " + Join(valid));
  }
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : n) {  // *it is a temporary: copy the handles, never bind references
    const YAML::Node k = kv.first;
    if (!k.IsScalar()) Fail(k, path, "expected a key name, found " + Describe(k));
    const std::string key = k.Scalar();
    const std::string child = ChildPath(path, key);
    if (auto s = seen.find(key); s != seen.end()) {
      // Always the file's mistake, even where a --set later wrote the same key.
      FailInFile(
          k.Mark(), child,
          "duplicate key '" + key + "' (first at line " + std::to_string(s->second.line + 1) + ")");
    }
    seen.emplace(key, k.Mark());
    key_marks_[child] = k.Mark();
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
      FailAt(k.Mark(), child, UnknownKeyMessage(key, path, valid));
    }
  }
}

// ---- Typed readers ------------------------------------------------------------------------------

double YamlReader::Number(const YAML::Node& n, const std::string& path, const Range& r) const {
  double v = 0.0;
  if (!n.IsScalar() || IsQuoted(n) || !ParseDouble(n.Scalar(), &v) || !r.Contains(v)) {
    Expected(n, path, r.Describe());
  }
  // 1e400 parses as inf: where .inf is allowed it must be written so, not overflow into it.
  if (std::isinf(v) && n.Scalar().find_first_of("iI") == std::string::npos) {
    Expected(n, path, r.Describe() + " (" + n.Scalar() + " overflows a double)");
  }
  return v;
}

double YamlReader::Number(const YAML::Node& n, const std::string& path, const Range& r,
                          const Limit& limit) const {
  const double v = Number(n, path, r);
  if (v < limit.lo || v > limit.hi) {
    Fail(n, path,
         "expected " + limit.Describe() + " (" + limit.why + "), found " + Abbreviate(n.Scalar()));
  }
  return v;
}

void YamlReader::CheckListLength(const YAML::Node& n, const std::string& path,
                                 std::size_t max_items, const std::string& what,
                                 const std::string& why) const {
  if (n.size() <= max_items) return;
  Fail(n, path,
       "expected at most " + std::to_string(max_items) + " " + what + " (" + why +
           "), found a list of " + std::to_string(n.size()));
}

long long YamlReader::Integer(const YAML::Node& n, const std::string& path, long long lo,
                              long long hi) const {
  std::string what = "an integer";
  if (hi == std::numeric_limits<long long>::max()) {
    what += " >= " + std::to_string(lo);
  } else {
    what += " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  }
  long long v = 0;
  if (!n.IsScalar() || IsQuoted(n)) Expected(n, path, what);
  const std::string& s = n.Scalar();
  const char* first = s.c_str() + (s.size() > 1 && s[0] == '+' ? 1 : 0);
  const auto res = std::from_chars(first, s.c_str() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.c_str() + s.size() || v < lo || v > hi) {
    Expected(n, path, what);
  }
  return v;
}

std::uint64_t YamlReader::Unsigned(const YAML::Node& n, const std::string& path) const {
  const std::string what = "an integer in [0, 18446744073709551615]";
  std::uint64_t v = 0;
  if (!n.IsScalar() || IsQuoted(n)) Expected(n, path, what);
  const std::string& s = n.Scalar();
  const auto res = std::from_chars(s.c_str(), s.c_str() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.c_str() + s.size()) Expected(n, path, what);
  return v;
}

bool YamlReader::Bool(const YAML::Node& n, const std::string& path) const {
  if (n.IsScalar() && !IsQuoted(n)) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  Expected(n, path, "true or false");
}

std::string YamlReader::String(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) Expected(n, path, "a string");
  return n.Scalar();
}

}  // namespace mm::scenario::detail
