#include "mm/scenario/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include "mm/control/limits.h"
#include "mm/control/push.h"
#include "mm/control/tasks.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;
using control::Vector6d;
using control::Vector9d;
using Keys = std::vector<std::string_view>;

// ---- Names and formatting -----------------------------------------------------------------

// Homes from the authors' mm_control/config/home.yaml (FACTS 1).
struct Home {
  const char* name;
  double q[6];
};
constexpr Home kHomes[] = {
    {"standard", {0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708}},
    {"push", {0.0, -2.70526, -1.5708, -2.007128, -1.5708, 1.5708}},
    {"push_low", {0.0, -2.9671, -1.5708, -1.7453, -1.5708, 1.5708}},
};

std::string Join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += sep;
    out += items[i];
  }
  return out;
}

std::string Join(const Keys& items) {
  std::vector<std::string> s(items.begin(), items.end());
  return Join(s);
}

// Shortest text that parses back to the same double (std::to_chars), in YAML's spelling for
// the non-finite values.
std::string FormatNumber(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

template <int N>
std::string FormatList(const Eigen::Matrix<double, N, 1>& v) {
  std::string out = "[";
  for (int i = 0; i < N; ++i) {
    if (i) out += ", ";
    out += FormatNumber(v[i]);
  }
  return out + "]";
}

std::string Quote(const std::string& s) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << s;
  return e.c_str();
}

int EditDistance(std::string_view a, std::string_view b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      // Case differences count half as much as other edits ("kp" for "Kp" is the likeliest).
      const bool same = a[i - 1] == b[j - 1];
      const bool same_ci = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                           std::tolower(static_cast<unsigned char>(b[j - 1]));
      const int sub = same ? 0 : (same_ci ? 1 : 2);
      cur[j] = std::min({prev[j] + 2, cur[j - 1] + 2, prev[j - 1] + sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// The closest valid name, if it is close enough to be a plausible typo: at most two edits
// (case changes count half) and fewer edits than the word has letters.
std::string Suggest(std::string_view word, const Keys& valid) {
  std::string best;
  int best_d = 1 << 30;
  for (std::string_view v : valid) {
    const int d = EditDistance(word, v);
    if (d < best_d) {
      best_d = d;
      best = std::string(v);
    }
  }
  const int limit = std::min(4, static_cast<int>(std::max(word.size(), best.size())) * 2 - 1);
  return best_d <= limit ? best : std::string();
}

std::string ChildPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string IndexPath(const std::string& parent, int i) {
  return parent + "[" + std::to_string(i) + "]";
}

bool IsQuoted(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "!"; }

// YAML 1.2 core-schema floats: decimal or exponent notation, and .inf / .nan spellings.
bool ParseDouble(const std::string& s, double* out) {
  static const char* const kPosInf[] = {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"};
  static const char* const kNegInf[] = {"-.inf", "-.Inf", "-.INF"};
  static const char* const kNan[] = {".nan", ".NaN", ".NAN"};
  for (const char* w : kPosInf) {
    if (s == w) return *out = std::numeric_limits<double>::infinity(), true;
  }
  for (const char* w : kNegInf) {
    if (s == w) return *out = -std::numeric_limits<double>::infinity(), true;
  }
  for (const char* w : kNan) {
    if (s == w) return *out = std::numeric_limits<double>::quiet_NaN(), true;
  }
  // strtod alone would also take "inf", "nan" and hex floats; YAML calls those strings.
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  if (s.find_first_of("0123456789") == std::string::npos) return false;
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// "found ..." text for a node of the wrong kind or value.
std::string Describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing (null)";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  if (n.IsMap()) return "a map";
  if (IsQuoted(n)) return "the string " + Quote(n.Scalar());
  double number = 0.0;
  if (ParseDouble(n.Scalar(), &number)) return n.Scalar();
  return "'" + n.Scalar() + "'";
}

// ---- Value ranges ------------------------------------------------------------------------

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool allow_inf = false;  // +inf allowed (e.g. "no saturation")

  bool Contains(double v) const {
    if (std::isnan(v)) return false;
    if (std::isinf(v)) return allow_inf && v > 0 && hi == std::numeric_limits<double>::infinity();
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
  std::string Describe() const {
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    std::string s = allow_inf ? "a number" : "a finite number";
    if (has_lo && has_hi) {
      s += std::string(" in ") + (lo_open ? "(" : "[") + FormatNumber(lo) + ", " +
           FormatNumber(hi) + (hi_open ? ")" : "]");
    } else if (has_lo) {
      s += std::string(lo_open ? " > " : " >= ") + FormatNumber(lo);
    } else if (has_hi) {
      s += std::string(hi_open ? " < " : " <= ") + FormatNumber(hi);
    }
    if (allow_inf) s += " or .inf";
    return s;
  }
};

const Range kAny{};
const Range kPositive{0.0, std::numeric_limits<double>::infinity(), true, false, false};
const Range kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, false, false};
const Range kPositiveOrInf{0.0, std::numeric_limits<double>::infinity(), true, false, true};
Range Between(double lo, double hi) { return Range{lo, hi, false, false, false}; }

// ---- Overrides ---------------------------------------------------------------------------

struct Override {
  std::string text;               // as given: "controller.Q=[1,1,1,0,0,0]"
  std::string path;               // "controller.Q"
  std::vector<std::string> keys;  // {"controller", "Q"}
  YAML::Node value;
};

[[noreturn]] void FailOverride(const std::string& text, const std::string& message,
                               const std::string& source, const std::string& path = "") {
  throw ScenarioError("--set " + text + ": " + message, source, 0, 0, path);
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<Override> ParseOverrides(const std::vector<std::string>& texts,
                                     const std::string& source) {
  std::vector<Override> out;
  for (const std::string& text : texts) {
    Override o;
    o.text = text;
    const auto eq = text.find('=');
    if (eq == std::string::npos) {
      FailOverride(text, "expected key.path=value, found no '='", source);
    }
    o.path = Trim(text.substr(0, eq));
    if (o.path.empty())
      FailOverride(text, "expected key.path=value, found an empty key path", source);
    std::stringstream ss(o.path);
    for (std::string key; std::getline(ss, key, '.');) o.keys.push_back(key);
    const bool bad_key =
        o.path.back() == '.' || std::any_of(o.keys.begin(), o.keys.end(), [](const std::string& k) {
          return k.empty() || k.find_first_not_of(
                                  "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLM"
                                  "NOPQRSTUVWXYZ0123456789_") != std::string::npos;
        });
    if (bad_key) {
      FailOverride(text,
                   "expected key.path=value with keys of letters, digits and '_' separated by "
                   "'.', found key path '" +
                       o.path + "'",
                   source);
    }
    try {
      o.value = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      FailOverride(text, "the value is not valid YAML: " + e.msg, source, o.path);
    }
    out.push_back(std::move(o));
  }
  return out;
}

// ---- The loader ----------------------------------------------------------------------------

class Loader {
 public:
  Loader(std::string source, std::vector<Override> overrides)
      : source_(std::move(source)), overrides_(std::move(overrides)) {}

  // Applies the overrides to `root` (a map), recording which paths each one wrote.
  void ApplyOverrides(YAML::Node root) {
    for (std::size_t i = 0; i < overrides_.size(); ++i) {
      const Override& o = overrides_[i];
      YAML::Node cur = root;
      std::string path;
      for (std::size_t k = 0; k + 1 < o.keys.size(); ++k) {
        const std::string& key = o.keys[k];
        path = ChildPath(path, key);
        if (!cur[key] || cur[key].IsNull()) {
          cur[key] = YAML::Node(YAML::NodeType::Map);
          written_.emplace_back(path, i);
        } else if (!cur[key].IsMap()) {
          FailOverride(o.text,
                       path + ": expected a map to set '" + o.keys[k + 1] + "' in, found " +
                           Describe(cur[key]),
                       source_, path);
        }
        YAML::Node next = cur[key];
        cur.reset(next);
      }
      Merge(cur, o.keys.back(), o.value, o.path, i);
    }
  }

  Scenario Load(const YAML::Node& root, const std::string& default_name, const fs::path& base_dir);

 private:
  // A map value is merged key by key into an existing map (so --set controller={Q: 1} keeps
  // the file's other controller keys); anything else replaces.
  void Merge(YAML::Node parent, const std::string& key, const YAML::Node& value,
             const std::string& path, std::size_t index) {
    if (value.IsMap() && parent[key] && parent[key].IsMap()) {
      YAML::Node target = parent[key];
      for (const auto& kv : value) {  // *it is a temporary pair of node handles
        const std::string child = kv.first.Scalar();
        Merge(target, child, kv.second, ChildPath(path, child), index);
      }
      return;
    }
    parent[key] = value;
    written_.emplace_back(path, index);
  }

  // The override that wrote `path` (or a map containing it), if any; the last one wins.
  const Override* OverrideFor(const std::string& path) const {
    for (auto it = written_.rbegin(); it != written_.rend(); ++it) {
      const std::string& w = it->first;
      if (path == w || (path.size() > w.size() && path.compare(0, w.size(), w) == 0 &&
                        (path[w.size()] == '.' || path[w.size()] == '['))) {
        return &overrides_[it->second];
      }
    }
    return nullptr;
  }

  YAML::Mark MarkOf(const YAML::Node& n, const std::string& path) const {
    // A null value's mark points at the next token; its key's mark is where the reader looks.
    if (n.IsDefined() && !n.IsNull() && !n.Mark().is_null()) return n.Mark();
    return KeyMark(path);
  }

  // The mark of the key at `path`, or of its nearest ancestor present in the file.
  YAML::Mark KeyMark(std::string path) const {
    while (!path.empty()) {
      if (auto it = key_marks_.find(path); it != key_marks_.end()) return it->second;
      const auto cut = path.find_last_of(".[");
      path = cut == std::string::npos ? "" : path.substr(0, cut);
    }
    return YAML::Mark::null_mark();
  }

  [[noreturn]] void FailAt(const YAML::Mark& mark, const std::string& path,
                           const std::string& message) const {
    if (const Override* o = OverrideFor(path)) {
      const std::string where = path == o->path ? "" : path + ": ";
      throw ScenarioError("--set " + o->text + ": " + where + message, source_, 0, 0, path);
    }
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

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& path,
                         const std::string& message) const {
    FailAt(MarkOf(n, path), path, message);
  }

  [[noreturn]] void Expected(const YAML::Node& n, const std::string& path,
                             const std::string& expected) const {
    Fail(n, path, "expected " + expected + ", found " + Describe(n));
  }

  // Runs a mm::control validator and turns its std::invalid_argument into a ScenarioError at
  // the nearest key.
  void Validate(const std::string& path, const std::function<void()>& check) const {
    try {
      check();
    } catch (const std::invalid_argument& e) {
      FailAt(KeyMark(path), path, e.what());
    }
  }

  // Checks that `n` is a map with only `valid` keys, no duplicates; records the key marks.
  void CheckMap(const YAML::Node& n, const std::string& path, const Keys& valid) {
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
        FailAt(k.Mark(), child,
               "duplicate key '" + key + "' (first at line " + std::to_string(s->second.line + 1) +
                   ")");
      }
      seen.emplace(key, k.Mark());
      key_marks_[child] = k.Mark();
      if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
        std::string msg = "unknown key '" + key + "' " +
                          (path.empty() ? std::string("at the top level") : "in " + path);
        const std::string hint = Suggest(key, valid);
        if (!hint.empty()) msg += "; did you mean '" + hint + "'?";
        msg += " [valid: " + Join(valid) + "]";
        FailAt(k.Mark(), child, msg);
      }
    }
  }

  // ---- Typed readers ----

  double Number(const YAML::Node& n, const std::string& path, const Range& r) const {
    double v = 0.0;
    if (!n.IsScalar() || IsQuoted(n) || !ParseDouble(n.Scalar(), &v) || !r.Contains(v)) {
      Expected(n, path, r.Describe());
    }
    return v;
  }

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

  long long Integer(const YAML::Node& n, const std::string& path, long long lo,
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

  std::uint64_t Unsigned(const YAML::Node& n, const std::string& path) const {
    const std::string what = "an integer in [0, 18446744073709551615]";
    std::uint64_t v = 0;
    if (!n.IsScalar() || IsQuoted(n)) Expected(n, path, what);
    const std::string& s = n.Scalar();
    const auto res = std::from_chars(s.c_str(), s.c_str() + s.size(), v);
    if (res.ec != std::errc() || res.ptr != s.c_str() + s.size()) Expected(n, path, what);
    return v;
  }

  bool Bool(const YAML::Node& n, const std::string& path) const {
    if (n.IsScalar() && !IsQuoted(n)) {
      const std::string& s = n.Scalar();
      if (s == "true" || s == "True" || s == "TRUE") return true;
      if (s == "false" || s == "False" || s == "FALSE") return false;
    }
    Expected(n, path, "true or false");
  }

  std::string String(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Expected(n, path, "a string");
    return n.Scalar();
  }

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

  // ---- Sections ----

  void LoadRobot(const YAML::Node& n, RobotStart* robot);
  void CheckArm(const Scenario& s);
  void LoadController(const YAML::Node& n, control::ControllerConfig* c);
  void LoadTask(const YAML::Node& n, TaskSettings* t);
  void LoadTrajectory(const YAML::Node& n, const std::string& path, control::TrajectoryConfig* t);
  void LoadSim(const YAML::Node& n, const fs::path& base_dir, sim::WorldConfig* w);
  void LoadNoise(const YAML::Node& n, sim::NoiseConfig* noise);
  void LoadOutputs(const YAML::Node& n, OutputSettings* o);
  void LoadEnvironment(const YAML::Node& n, sim::SceneConfig* e);
  void LoadHuman(const YAML::Node& n, sim::HumanConfig* h);
  void LoadLidar(const YAML::Node& n, LidarSettings* l);
  bool lidar_enabled_given_ = false, lidar_noise_given_ = false;
  void LoadWrenchSchedule(const YAML::Node& n, const std::string& path,
                          std::vector<WrenchStep>* schedule);

  std::string source_;
  std::vector<Override> overrides_;
  std::vector<std::pair<std::string, std::size_t>> written_;  // (path, override index)
  // Marks of every key (and list element) read, by key path, for messages about values that
  // are checked after reading (cross-field ranges, the validators).
  mutable std::map<std::string, YAML::Mark> key_marks_;
};

// Calls fn(child, path) for each key of `n` present in the file.
template <typename Fn>
void ForEach(const YAML::Node& n, const std::string& path, Fn fn) {
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    const YAML::Node value = kv.second;
    fn(key, value, ChildPath(path, key));
  }
}

template <typename E, int Count>
std::vector<std::pair<std::string, E>> EnumChoices() {
  std::vector<std::pair<std::string, E>> out;
  for (int i = 0; i < Count; ++i) {
    const E e = static_cast<E>(i);
    out.emplace_back(std::string(control::ToString(e)), e);
  }
  return out;
}

const Keys kTopKeys = {"name", "description", "duration_s", "seed",        "robot", "controller",
                       "task", "sim",         "noise",      "environment", "human", "outputs",
                       "lidar"};

Scenario Loader::Load(const YAML::Node& root, const std::string& default_name,
                      const fs::path& base_dir) {
  Scenario s;
  s.source = source_;
  s.name = default_name;
  CheckMap(root, "", kTopKeys);
  bool name_given = false;
  ForEach(root, "", [&](const std::string& key, const YAML::Node& v, const std::string& path) {
    if (key == "name") {
      s.name = String(v, path);
      name_given = true;
    } else if (key == "description") {
      s.description = String(v, path);
    } else if (key == "duration_s") {
      s.duration_s = Number(v, path, kPositive);
    } else if (key == "seed") {
      s.seed = Unsigned(v, path);
    } else if (key == "robot") {
      LoadRobot(v, &s.robot);
    } else if (key == "controller") {
      LoadController(v, &s.controller);
    } else if (key == "task") {
      LoadTask(v, &s.task);
    } else if (key == "sim") {
      LoadSim(v, base_dir, &s.world);
    } else if (key == "noise") {
      LoadNoise(v, &s.world.noise);
    } else if (key == "outputs") {
      LoadOutputs(v, &s.outputs);
    } else if (key == "environment") {
      LoadEnvironment(v, &s.environment);
    } else if (key == "human") {
      LoadHuman(v, &s.human);
    } else if (key == "lidar") {
      LoadLidar(v, &s.lidar);
    }
  });
  // The lidar's defaults follow the scene and the world's noise switch.
  if (!lidar_enabled_given_) s.lidar.enabled = !s.environment.obstacles.empty();
  if (!lidar_noise_given_) s.lidar.noise = s.world.noise.enabled;
  s.lidar.sensor.noise_enabled = s.lidar.noise;
  s.lidar.sensor.seed = s.seed;

  // The name becomes a folder under --out: keep it to one portable path component.
  const bool name_ok =
      !s.name.empty() && s.name.size() <= 128 && s.name[0] != '.' &&
      s.name.find_first_not_of(
          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") == std::string::npos;
  if (!name_ok) {
    const std::string what =
        "a name of letters, digits, '_', '-' and '.' (not starting with '.'; it names the run "
        "folder), found " +
        Quote(s.name);
    if (name_given) {
      FailAt(KeyMark("name"), "name", "expected " + what);
    }
    FailAt(YAML::Mark::null_mark(), "name",
           "the default name (the file stem) is not usable; set 'name:' to " + what);
  }

  s.controller.task = s.task.mode;
  s.world.seed = s.seed;

  // The mm::control validators: the readers above already enforce most of their ranges, but
  // they are the authority on what the controller accepts.
  const control::ControllerConfig& c = s.controller;
  Validate("controller", [&] { control::Validate(c); });
  Validate("controller.bounds", [&] { control::Validate(c.bounds); });
  Validate("controller.Kp", [&] { control::PoseTask task(c.pose); });
  Validate("controller.Kf", [&] { control::AdmittanceTask task(c.admittance); });
  Validate("controller.push", [&] { control::PushTask task(c.push); });
  Validate("controller.obstacles", [&] { control::ObstacleDamper damper(c.obstacles); });
  Validate("controller.joint_limits", [&] { control::JointLimitDamper damper(c.joint_limits); });
  Validate("task.trajectory", [&] { control::ValidateTrajectoryConfig(s.task.trajectory); });
  Validate("environment", [&] { sim::ValidateSceneConfig(s.environment); });
  Validate("human", [&] { sim::ValidateHumanConfig(s.human); });
  Validate("lidar", [&] { control::Validate(s.lidar.extraction); });
  CheckArm(s);
  return s;
}

void Loader::LoadRobot(const YAML::Node& n, RobotStart* robot) {
  CheckMap(n, "robot", {"base", "arm"});
  ForEach(n, "robot", [&](const std::string& key, const YAML::Node& v, const std::string& path) {
    if (key == "base") {
      robot->base = Vector<3>(v, path, kAny);
    } else if (key == "arm") {
      if (v.IsSequence()) {
        robot->arm = Vector<6>(v, path, kAny);
        robot->arm_name.clear();
        return;
      }
      Keys names;
      for (const Home& h : kHomes) names.push_back(h.name);
      if (v.IsScalar()) {
        for (const Home& h : kHomes) {
          if (v.Scalar() == h.name) {
            robot->arm_name = h.name;
            robot->arm = HomeArm(h.name);
            return;
          }
        }
      }
      std::string msg =
          "expected a home name or a list of 6 joint angles (rad), found " + Describe(v);
      if (v.IsScalar()) {
        const std::string hint = Suggest(v.Scalar(), names);
        if (!hint.empty()) msg += "; did you mean '" + hint + "'?";
      }
      Fail(v, path, msg + " [valid: " + Join(names) + "]");
    }
  });
}

// The start must be inside the controller's position limits: the joint dampers assume it,
// and a start outside them is a typo (degrees for radians, a sign) far more often than intent.
void Loader::CheckArm(const Scenario& s) {
  const control::JointLimitDamperConfig& lim = s.controller.joint_limits;
  for (int j = 0; j < 6; ++j) {
    const double q = s.robot.arm[j];
    if (q >= lim.q_min[j] && q <= lim.q_max[j]) continue;
    std::ostringstream msg;
    msg << "expected " << control::InputName(3 + j) << " within the controller's position limits ["
        << FormatNumber(lim.q_min[j]) << ", " << FormatNumber(lim.q_max[j]) << "] rad, found "
        << FormatNumber(q);
    if (!s.robot.arm_name.empty()) {
      msg << " (home '" << s.robot.arm_name << "')";
      FailAt(KeyMark("robot.arm"), "robot.arm", msg.str());
    }
    const std::string path = IndexPath("robot.arm", j);
    FailAt(KeyMark(path), path, msg.str());
  }
}

void Loader::LoadController(const YAML::Node& n, control::ControllerConfig* c) {
  CheckMap(n, "controller",
           {"Q", "R", "Kp", "Kf", "max_force_error_N", "max_torque_error_Nm", "bounds",
            "manipulability", "obstacles", "joint_limits", "push", "qp"});
  ForEach(
      n, "controller", [&](const std::string& key, const YAML::Node& v, const std::string& path) {
        if (key == "Q") {
          c->Q_diag = Vector<6>(v, path, kNonNegative, true);
        } else if (key == "R") {
          c->R_diag = Vector<9>(v, path, kPositive, true);
        } else if (key == "Kp") {
          // One gain for all three tasks: a scenario runs one task, and the paper uses one Kp.
          const Vector6d kp = Vector<6>(v, path, kNonNegative, true);
          c->pose.Kp = kp.asDiagonal();
          c->admittance.Kp = kp.asDiagonal();
          c->push.Kp = kp.asDiagonal();
        } else if (key == "Kf") {
          c->admittance.Kf = Vector<6>(v, path, kNonNegative, true).asDiagonal();
        } else if (key == "max_force_error_N") {
          c->admittance.max_force_error = Number(v, path, kPositive);
        } else if (key == "max_torque_error_Nm") {
          c->admittance.max_torque_error = Number(v, path, kPositiveOrInf);
        } else if (key == "bounds") {
          CheckMap(v, path, {"base", "arm"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& b, const std::string& p) {
            if (k == "base") {
              c->bounds.u_max.head<3>() = Vector<3>(b, p, kNonNegative);
            } else {
              c->bounds.u_max.tail<6>() = Vector<6>(b, p, kNonNegative, true);
            }
          });
          c->bounds.u_min = -c->bounds.u_max;
        } else if (key == "manipulability") {
          CheckMap(v, path, {"mode", "weight"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& m, const std::string& p) {
            if (k == "mode") {
              c->manipulability = Enum(m, p, "a manipulability mode",
                                       EnumChoices<control::ManipulabilityMode, 3>());
            } else {
              c->manipulability_weight = Number(m, p, kNonNegative);
            }
          });
        } else if (key == "obstacles") {
          CheckMap(v, path,
                   {"enabled", "influence_m", "safety_m", "xi", "base_radius_m", "max_rows"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& o, const std::string& p) {
            if (k == "enabled") c->avoid_obstacles = Bool(o, p);
            if (k == "influence_m") c->obstacles.influence_distance = Number(o, p, kPositive);
            if (k == "safety_m") c->obstacles.safety_distance = Number(o, p, kPositive);
            if (k == "xi") c->obstacles.xi = Number(o, p, kPositive);
            if (k == "base_radius_m") c->obstacles.base_radius = Number(o, p, kNonNegative);
            if (k == "max_rows") c->max_obstacle_rows = static_cast<int>(Integer(o, p, 0, 256));
          });
          if (!(c->obstacles.safety_distance < c->obstacles.influence_distance)) {
            const std::string p = ChildPath(path, "safety_m");
            FailAt(KeyMark(p), p,
                   "expected safety_m < influence_m = " +
                       FormatNumber(c->obstacles.influence_distance) + ", found " +
                       FormatNumber(c->obstacles.safety_distance));
          }
        } else if (key == "joint_limits") {
          CheckMap(v, path,
                   {"enabled", "influence_rad", "safety_rad", "xi", "q_min_rad", "q_max_rad"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& o, const std::string& p) {
            if (k == "enabled") c->limit_joints = Bool(o, p);
            if (k == "influence_rad") c->joint_limits.influence = Number(o, p, kPositive);
            if (k == "safety_rad") c->joint_limits.safety = Number(o, p, kNonNegative);
            if (k == "xi") c->joint_limits.xi = Number(o, p, kPositive);
            if (k == "q_min_rad") c->joint_limits.q_min = Vector<6>(o, p, kAny);
            if (k == "q_max_rad") c->joint_limits.q_max = Vector<6>(o, p, kAny);
          });
          const control::JointLimitDamperConfig& jl = c->joint_limits;
          if (!(jl.safety < jl.influence)) {
            const std::string p = ChildPath(path, "safety_rad");
            FailAt(KeyMark(p), p,
                   "expected safety_rad < influence_rad = " + FormatNumber(jl.influence) +
                       ", found " + FormatNumber(jl.safety));
          }
          for (int j = 0; j < 6; ++j) {
            if (jl.q_max[j] - jl.q_min[j] > 2.0 * jl.safety) continue;
            const std::string p = IndexPath(ChildPath(path, "q_max_rad"), j);
            FailAt(KeyMark(p), p,
                   "expected q_max_rad[" + std::to_string(j) + "] > q_min_rad[" +
                       std::to_string(j) +
                       "] + 2 safety_rad = " + FormatNumber(jl.q_min[j] + 2.0 * jl.safety) +
                       ", found " + FormatNumber(jl.q_max[j]));
          }
        } else if (key == "push") {
          CheckMap(
              v, path,
              {"v_push", "alpha_push", "alpha_f", "f_threshold_N", "goal", "goal_tolerance_m"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& o, const std::string& p) {
            if (k == "v_push") c->push.v_push = Number(o, p, kNonNegative);
            if (k == "alpha_push") c->push.alpha_push = Number(o, p, Between(-1.0, 0.0));
            if (k == "alpha_f") c->push.alpha_f = Number(o, p, Between(0.0, 1.0));
            if (k == "f_threshold_N") c->push.f_threshold = Number(o, p, kNonNegative);
            if (k == "goal") c->push.goal_xy = Vector<2>(o, p, kAny);
            if (k == "goal_tolerance_m") c->push.goal_tolerance = Number(o, p, kPositive);
          });
        } else if (key == "qp") {
          CheckMap(v, path, {"max_iterations", "warm_start"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& o, const std::string& p) {
            if (k == "max_iterations") {
              c->qp.max_iterations = static_cast<int>(Integer(o, p, 1, 1000000));
            } else {
              c->qp.warm_start = Bool(o, p);
            }
          });
        }
      });
}

void Loader::LoadTask(const YAML::Node& n, TaskSettings* t) {
  CheckMap(n, "task", {"mode", "trajectory", "wrench_d", "wrench_schedule"});
  ForEach(n, "task", [&](const std::string& key, const YAML::Node& v, const std::string& path) {
    if (key == "mode") {
      t->mode = Enum(v, path, "a task mode", EnumChoices<control::TaskMode, 3>());
    } else if (key == "trajectory") {
      LoadTrajectory(v, path, &t->trajectory);
    } else if (key == "wrench_d") {
      t->wrench_d = Vector<6>(v, path, kAny);
    } else if (key == "wrench_schedule") {
      LoadWrenchSchedule(v, path, &t->wrench_schedule);
    }
  });
}

void Loader::LoadWrenchSchedule(const YAML::Node& n, const std::string& path,
                                std::vector<WrenchStep>* schedule) {
  if (!n.IsSequence()) {
    Expected(n, path, "a list of steps {t_s: seconds, wrench: [fx, fy, fz, tx, ty, tz]}");
  }
  schedule->clear();
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = IndexPath(path, static_cast<int>(i));
    key_marks_[p] = n[i].Mark();
    CheckMap(n[i], p, {"t_s", "wrench"});
    WrenchStep step;
    bool has_t = false, has_wrench = false;
    ForEach(n[i], p, [&](const std::string& k, const YAML::Node& v, const std::string& kp) {
      if (k == "t_s") {
        step.t_s = Number(v, kp, kNonNegative);
        has_t = true;
      } else {
        step.wrench = Vector<6>(v, kp, kAny);
        has_wrench = true;
      }
    });
    if (!has_t || !has_wrench) {
      Fail(n[i], p, std::string("expected both t_s and wrench, found no ") +
                        (has_t ? "wrench" : "t_s"));
    }
    if (!schedule->empty() && !(step.t_s > schedule->back().t_s)) {
      const std::string tp = ChildPath(p, "t_s");
      FailAt(KeyMark(tp), tp,
             "expected t_s > " + FormatNumber(schedule->back().t_s) +
                 " (steps in increasing time), found " + FormatNumber(step.t_s));
    }
    schedule->push_back(step);
  }
}

void Loader::LoadEnvironment(const YAML::Node& n, sim::SceneConfig* e) {
  CheckMap(n, "environment", {"table", "barrel", "obstacles", "perturbation"});
  ForEach(n, "environment", [&](const std::string& key, const YAML::Node& v,
                                const std::string& path) {
    if (key == "table") {
      sim::TableConfig& t = e->table;
      CheckMap(v, path, {"enabled", "center_m", "size_m", "height_m", "thickness_m", "friction"});
      ForEach(v, path, [&](const std::string& k, const YAML::Node& x, const std::string& p) {
        if (k == "enabled") t.enabled = Bool(x, p);
        if (k == "center_m") t.center_m = Vector<2>(x, p, kAny);
        if (k == "size_m") t.size_m = Vector<2>(x, p, kPositive);
        if (k == "height_m") t.height_m = Number(x, p, kPositive);
        if (k == "thickness_m") t.thickness_m = Number(x, p, kPositive);
        if (k == "friction") t.friction = Number(x, p, kNonNegative);
      });
      if (!(t.height_m > t.thickness_m)) {
        const std::string p = ChildPath(path, "height_m");
        FailAt(KeyMark(p), p,
               "expected height_m > thickness_m = " + FormatNumber(t.thickness_m) + ", found " +
                   FormatNumber(t.height_m));
      }
    } else if (key == "barrel") {
      sim::BarrelConfig& b = e->barrel;
      CheckMap(v, path, {"enabled", "position_m", "radius_m", "height_m", "mass_kg", "friction",
                         "contact_friction"});
      ForEach(v, path, [&](const std::string& k, const YAML::Node& x, const std::string& p) {
        if (k == "enabled") b.enabled = Bool(x, p);
        if (k == "position_m") b.position_m = Vector<2>(x, p, kAny);
        if (k == "radius_m") b.radius_m = Number(x, p, kPositive);
        if (k == "height_m") b.height_m = Number(x, p, kPositive);
        if (k == "mass_kg") b.mass_kg = Number(x, p, kPositive);
        if (k == "friction") b.friction = Number(x, p, kNonNegative);
        if (k == "contact_friction") b.contact_friction = Number(x, p, kNonNegative);
      });
    } else if (key == "obstacles") {
      if (!v.IsSequence()) {
        Expected(v, path, "a list of {position_m: [x, y], radius_m: r, height_m: h} posts");
      }
      e->obstacles.clear();
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string ip = IndexPath(path, static_cast<int>(i));
        key_marks_[ip] = v[i].Mark();
        sim::ObstacleConfig o;
        CheckMap(v[i], ip, {"position_m", "radius_m", "height_m"});
        ForEach(v[i], ip, [&](const std::string& k, const YAML::Node& x, const std::string& p) {
          if (k == "position_m") o.position_m = Vector<2>(x, p, kAny);
          if (k == "radius_m") o.radius_m = Number(x, p, kPositive);
          if (k == "height_m") o.height_m = Number(x, p, kPositive);
        });
        e->obstacles.push_back(o);
      }
    } else if (key == "perturbation") {
      sim::PerturbationConfig& q = e->perturbation;
      CheckMap(v, path, {"enabled", "time_s", "duration_s", "force_N"});
      ForEach(v, path, [&](const std::string& k, const YAML::Node& x, const std::string& p) {
        if (k == "enabled") q.enabled = Bool(x, p);
        if (k == "time_s") q.time_s = Number(x, p, kNonNegative);
        if (k == "duration_s") q.duration_s = Number(x, p, kPositive);
        if (k == "force_N") q.force_N = Vector<3>(x, p, kAny);
      });
    }
  });
  if (e->perturbation.enabled && !e->barrel.enabled) {
    const std::string p = "environment.perturbation.enabled";
    FailAt(KeyMark(p), p,
           "expected a barrel to perturb (environment.barrel.enabled: true), found no barrel");
  }
}

void Loader::LoadHuman(const YAML::Node& n, sim::HumanConfig* h) {
  CheckMap(n, "human",
           {"enabled", "stiffness_N_per_m", "damping_Ns_per_m", "max_force_N", "path_m",
            "speed_mps", "start_time_s", "noise_N", "noise_time_constant_s"});
  ForEach(n, "human", [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "enabled") h->enabled = Bool(v, p);
    if (k == "stiffness_N_per_m") h->stiffness_N_per_m = Number(v, p, kNonNegative);
    if (k == "damping_Ns_per_m") h->damping_Ns_per_m = Number(v, p, kNonNegative);
    if (k == "max_force_N") h->max_force_N = Number(v, p, kPositive);
    if (k == "speed_mps") h->speed_mps = Number(v, p, kPositive);
    if (k == "start_time_s") h->start_time_s = Number(v, p, kNonNegative);
    if (k == "noise_N") h->noise_N = Number(v, p, kNonNegative);
    if (k == "noise_time_constant_s") h->noise_time_constant_s = Number(v, p, kPositive);
    if (k == "path_m") {
      if (!v.IsSequence()) Expected(v, p, "a list of [x, y, z] offsets (m)");
      h->path_m.clear();
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string ip = IndexPath(p, static_cast<int>(i));
        key_marks_[ip] = v[i].Mark();
        h->path_m.push_back(Vector<3>(v[i], ip, kAny));
      }
    }
  });
}

void Loader::LoadLidar(const YAML::Node& n, LidarSettings* l) {
  CheckMap(n, "lidar",
           {"enabled", "noise", "rate_hz", "noise_std_m", "range_max_m", "method",
            "max_distance_m", "gap_m", "max_object_size_m", "num_buckets", "bucket_radius_m",
            "capacity", "memory_s", "inflation_m"});
  ForEach(n, "lidar", [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "enabled") {
      l->enabled = Bool(v, p);
      lidar_enabled_given_ = true;
    }
    if (k == "noise") {
      l->noise = Bool(v, p);
      lidar_noise_given_ = true;
    }
    if (k == "rate_hz") l->sensor.rate_hz = Number(v, p, kPositive);
    if (k == "noise_std_m") l->sensor.noise_std_m = Number(v, p, kNonNegative);
    if (k == "range_max_m") {
      l->sensor.range_max_m = Number(v, p, kPositive);
      if (!(l->sensor.range_max_m > l->sensor.range_min_m)) {
        Expected(v, p, "a range > range_min_m = " + FormatNumber(l->sensor.range_min_m));
      }
    }
    if (k == "method") {
      l->extraction.method =
          Enum(v, p, "an extraction method",
               std::vector<std::pair<std::string, control::ExtractionMethod>>{
                   {"buckets", control::ExtractionMethod::kBuckets},
                   {"clusters", control::ExtractionMethod::kClusters}});
    }
    if (k == "max_distance_m") {
      const double d = Number(v, p, kPositive);
      l->extraction.clusters.max_distance_m = d;
      l->extraction.buckets.max_distance_m = d;
    }
    if (k == "gap_m") l->extraction.clusters.gap_m = Number(v, p, kPositive);
    if (k == "max_object_size_m") {
      l->extraction.clusters.max_object_size_m = Number(v, p, kPositive);
    }
    if (k == "num_buckets") l->extraction.buckets.num_buckets = static_cast<int>(Integer(v, p, 1, 1081));
    if (k == "bucket_radius_m") {
      l->extraction.buckets.obstacle_radius_m = Number(v, p, kNonNegative);
    }
    if (k == "capacity") l->capacity = static_cast<int>(Integer(v, p, 1, 256));
    if (k == "memory_s") l->memory_s = Number(v, p, kNonNegative);
    if (k == "inflation_m") l->inflation_m = Number(v, p, kNonNegative);
  });
}

void Loader::LoadTrajectory(const YAML::Node& n, const std::string& path,
                            control::TrajectoryConfig* t) {
  CheckMap(n, path,
           {"type", "duration_s", "laps", "line_offset_m", "line_segments", "sine_length_m",
            "sine_amplitude_m", "sine_cycles", "figure8_radius_m", "square_side_m", "ellipse_rx_m",
            "ellipse_ry_m", "spiral_length_m", "spiral_radius_m", "spiral_turns", "rotate_axis1",
            "rotate_angle1_rad", "rotate_axis2", "rotate_angle2_rad"});
  auto axis = [&](const YAML::Node& v, const std::string& p) {
    const control::Vector3d a = Vector<3>(v, p, kAny);
    if (!(a.norm() > 0.0)) Expected(v, p, "a non-zero axis");
    return a;
  };
  ForEach(n, path, [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "type") {
      t->type = Enum(v, p, "a trajectory type", EnumChoices<control::TrajectoryType, 8>());
    }
    if (k == "duration_s") t->duration_s = Number(v, p, kPositive);
    if (k == "laps") t->laps = static_cast<int>(Integer(v, p, 1, 1000));
    if (k == "line_offset_m") t->line_offset = Vector<3>(v, p, kAny);
    if (k == "line_segments") {
      const long long segments = Integer(v, p, 1, 3);
      if (segments == 2) Expected(v, p, "1 or 3 (there and back and there again)");
      t->line_segments = static_cast<int>(segments);
    }
    if (k == "sine_length_m") t->sine_length_m = Number(v, p, kAny);
    if (k == "sine_amplitude_m") t->sine_amplitude_m = Number(v, p, kAny);
    if (k == "sine_cycles") t->sine_cycles = Number(v, p, kAny);
    if (k == "figure8_radius_m") t->figure8_radius_m = Number(v, p, kPositive);
    if (k == "square_side_m") t->square_side_m = Number(v, p, kPositive);
    if (k == "ellipse_rx_m") t->ellipse_rx_m = Number(v, p, kPositive);
    if (k == "ellipse_ry_m") t->ellipse_ry_m = Number(v, p, kPositive);
    if (k == "spiral_length_m") t->spiral_length_m = Number(v, p, kAny);
    if (k == "spiral_radius_m") t->spiral_radius_m = Number(v, p, kAny);
    if (k == "spiral_turns") t->spiral_turns = Number(v, p, kAny);
    if (k == "rotate_axis1") t->rotate_axis1 = axis(v, p);
    if (k == "rotate_angle1_rad") t->rotate_angle1_rad = Number(v, p, kAny);
    if (k == "rotate_axis2") t->rotate_axis2 = axis(v, p);
    if (k == "rotate_angle2_rad") t->rotate_angle2_rad = Number(v, p, kAny);
  });
}

void Loader::LoadSim(const YAML::Node& n, const fs::path& base_dir, sim::WorldConfig* w) {
  CheckMap(n, "sim",
           {"model_path", "scene_xml", "timestep_s", "latency_ticks", "base_accel_limit",
            "arm_accel_limit", "servo_frequency_hz", "servo_damping_ratio", "ft_rate_hz"});
  ForEach(n, "sim", [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "model_path") {
      std::string model = String(v, p);
      if (!model.empty()) {
        // Relative to the scenario file, so a scenario and its model can move together; the
        // written scenario.yaml then holds the absolute path and still works from the run dir.
        fs::path mp(model);
        if (mp.is_relative()) mp = fs::absolute(base_dir / mp).lexically_normal();
        std::error_code ec;
        if (!fs::is_regular_file(mp, ec)) {
          Fail(v, p,
               "expected an existing MJCF file, found " + Quote(model) +
                   (mp.string() != model ? " (" + mp.string() + ")" : ""));
        }
        model = mp.string();
      }
      w->model_path = model;
    }
    if (k == "scene_xml") w->scene_xml = String(v, p);
    if (k == "timestep_s") {
      const double ts = Number(v, p, kPositive);
      const double ratio = w->control_period_s / ts;
      const double substeps = std::round(ratio);
      if (substeps < 1.0 || std::abs(ratio - substeps) > 1e-9 * ratio) {
        Fail(v, p,
             "expected a physics step that divides the control period " +
                 FormatNumber(w->control_period_s) + " s (e.g. 0.001, 0.002, 0.004), found " +
                 v.Scalar());
      }
      w->timestep_s = ts;
    }
    if (k == "latency_ticks") {
      w->actuation.latency_ticks = static_cast<int>(Integer(v, p, 1, 1000));
    }
    if (k == "base_accel_limit") w->actuation.base_accel_limit = Vector<3>(v, p, kPositive);
    if (k == "arm_accel_limit") w->actuation.arm_accel_limit = Number(v, p, kPositive);
    if (k == "servo_frequency_hz") w->actuation.servo_frequency_hz = Number(v, p, kPositive);
    if (k == "servo_damping_ratio") w->actuation.servo_damping_ratio = Number(v, p, kPositive);
    if (k == "ft_rate_hz") w->ft_rate_hz = Number(v, p, kPositive);
  });
}

void Loader::LoadNoise(const YAML::Node& n, sim::NoiseConfig* noise) {
  CheckMap(n, "noise",
           {"enabled", "mocap_position_m", "mocap_yaw_rad", "ft_force_N", "ft_torque_Nm",
            "ft_bias_force_N", "ft_bias_torque_Nm"});
  ForEach(n, "noise", [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "enabled") noise->enabled = Bool(v, p);
    if (k == "mocap_position_m") noise->mocap_position_m = Number(v, p, kNonNegative);
    if (k == "mocap_yaw_rad") noise->mocap_yaw_rad = Number(v, p, kNonNegative);
    if (k == "ft_force_N") noise->ft_force_N = Vector<3>(v, p, kNonNegative, true);
    if (k == "ft_torque_Nm") noise->ft_torque_Nm = Vector<3>(v, p, kNonNegative, true);
    if (k == "ft_bias_force_N") noise->ft_bias_force_N = Number(v, p, kNonNegative);
    if (k == "ft_bias_torque_Nm") noise->ft_bias_torque_Nm = Number(v, p, kNonNegative);
  });
}

void Loader::LoadOutputs(const YAML::Node& n, OutputSettings* o) {
  CheckMap(n, "outputs", {"timeseries", "metrics", "timeseries_every"});
  ForEach(n, "outputs", [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "timeseries") o->timeseries = Bool(v, p);
    if (k == "metrics") o->metrics = Bool(v, p);
    if (k == "timeseries_every") {
      o->timeseries_every = static_cast<int>(Integer(v, p, 1, 1000000));
    }
  });
}

// The default scenario name: the file stem ("paper/fig8.yaml" -> "fig8"); "scenario" for a
// source that is not a path ("<string>").
std::string DefaultName(const std::string& source) {
  if (source.empty() || source.front() == '<') return "scenario";
  return fs::path(source).stem().string();
}

Scenario LoadFromText(const std::string& yaml, const std::string& source,
                      const std::vector<std::string>& override_texts, const fs::path& base_dir) {
  std::vector<Override> overrides = ParseOverrides(override_texts, source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    const int column = e.mark.is_null() ? 0 : e.mark.column + 1;
    std::string where = source;
    if (line > 0) where += ":" + std::to_string(line) + ":" + std::to_string(column);
    throw ScenarioError(where + ": YAML syntax error: " + e.msg, source, line, column, "");
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // empty file
  Loader loader(source, std::move(overrides));
  if (root.IsMap()) loader.ApplyOverrides(root);
  return loader.Load(root, DefaultName(source), base_dir);
}

}  // namespace

// ---- Public API ------------------------------------------------------------------------------

const std::vector<std::string>& HomeNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Home& h : kHomes) out.push_back(h.name);
    return out;
  }();
  return names;
}

control::Vector6d HomeArm(std::string_view name) {
  for (const Home& h : kHomes) {
    if (name == h.name) return Eigen::Map<const control::Vector6d>(h.q);
  }
  throw std::invalid_argument("unknown arm home '" + std::string(name) +
                              "'; valid: " + Join(HomeNames()));
}

control::Vector6d DesiredWrench(const TaskSettings& task, double t) {
  const WrenchStep* current = nullptr;
  for (const WrenchStep& step : task.wrench_schedule) {
    if (step.t_s > t) break;
    current = &step;
  }
  return current ? current->wrench : task.wrench_d;
}

ScenarioError::ScenarioError(const std::string& message, std::string file, int line, int column,
                             std::string key_path)
    : std::runtime_error(message),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_path_(std::move(key_path)) {}

Scenario LoadScenarioFile(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw ScenarioError(path + ": expected a scenario file, found a directory", path, 0, 0, "");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ScenarioError(
        path + ": cannot open scenario file (" + std::string(std::strerror(errno)) + ")", path, 0,
        0, "");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return LoadFromText(text.str(), path, overrides, fs::path(path).parent_path());
}

Scenario LoadScenarioString(const std::string& yaml, const std::string& source_name,
                            const std::vector<std::string>& overrides) {
  return LoadFromText(yaml, source_name, overrides, fs::path());
}

std::string ToYaml(const Scenario& s) {
  const control::ControllerConfig& c = s.controller;
  const control::TrajectoryConfig& t = s.task.trajectory;
  const sim::WorldConfig& w = s.world;
  const sim::NoiseConfig& noise = w.noise;
  const sim::SceneConfig& env = s.environment;

  // Refuse what the schema cannot say rather than write a file that runs something else.
  auto require = [](bool ok, const std::string& what) {
    if (!ok)
      throw std::invalid_argument("ToYaml: " + what + " cannot be expressed in a scenario file");
  };
  auto is_diagonal = [](const control::Matrix6d& m) {
    return (m - control::Matrix6d(m.diagonal().asDiagonal())).isZero(0.0);
  };
  require(is_diagonal(c.pose.Kp), "a non-diagonal controller.pose.Kp");
  require(is_diagonal(c.admittance.Kf), "a non-diagonal controller.admittance.Kf");
  require(c.admittance.Kp == c.pose.Kp && c.push.Kp == c.pose.Kp,
          "pose, admittance and push Kp that differ");
  require(c.bounds.u_min == -c.bounds.u_max, "velocity bounds with u_min != -u_max");
  require(c.task == s.task.mode, "controller.task != task.mode");
  require(w.seed == s.seed, "world.seed != seed");
  require(c.dt == control::ControllerConfig{}.dt &&
              w.control_period_s == sim::WorldConfig{}.control_period_s,
          "a control period other than the default");

  std::string arm;
  if (!s.robot.arm_name.empty() &&
      std::find(HomeNames().begin(), HomeNames().end(), s.robot.arm_name) != HomeNames().end() &&
      HomeArm(s.robot.arm_name) == s.robot.arm) {
    arm = s.robot.arm_name;
  } else {
    arm = FormatList<6>(s.robot.arm);
  }
  auto num = FormatNumber;
  auto b = [](bool v) { return v ? "true" : "false"; };
  const Vector6d kp = c.pose.Kp.diagonal();
  const Vector6d kf = c.admittance.Kf.diagonal();

  std::ostringstream os;
  os << "# Effective scenario (defaults + file + --set overrides), written by mmsim.\n";
  if (!s.source.empty()) {
    std::string src = s.source;
    std::replace(src.begin(), src.end(), '\n', ' ');
    os << "# Loaded from: " << src << "\n";
  }
  os << "name: " << Quote(s.name) << "\n"
     << "description: " << Quote(s.description) << "\n"
     << "duration_s: " << num(s.duration_s) << "\n"
     << "seed: " << s.seed << "\n"
     << "robot:\n"
     << "  base: " << FormatList<3>(s.robot.base) << "  # x m, y m, yaw rad\n"
     << "  arm: " << arm << "\n"
     << "controller:\n"
     << "  Q: " << FormatList<6>(c.Q_diag) << "\n"
     << "  R: " << FormatList<9>(c.R_diag) << "\n"
     << "  Kp: " << FormatList<6>(kp) << "\n"
     << "  Kf: " << FormatList<6>(kf) << "\n"
     << "  max_force_error_N: " << num(c.admittance.max_force_error) << "\n"
     << "  max_torque_error_Nm: " << num(c.admittance.max_torque_error) << "\n"
     << "  bounds:\n"
     << "    base: " << FormatList<3>(c.bounds.u_max.head<3>()) << "\n"
     << "    arm: " << FormatList<6>(c.bounds.u_max.tail<6>()) << "\n"
     << "  manipulability:\n"
     << "    mode: " << control::ToString(c.manipulability) << "\n"
     << "    weight: " << num(c.manipulability_weight) << "\n"
     << "  obstacles:\n"
     << "    enabled: " << b(c.avoid_obstacles) << "\n"
     << "    influence_m: " << num(c.obstacles.influence_distance) << "\n"
     << "    safety_m: " << num(c.obstacles.safety_distance) << "\n"
     << "    xi: " << num(c.obstacles.xi) << "\n"
     << "    base_radius_m: " << num(c.obstacles.base_radius) << "\n"
     << "    max_rows: " << c.max_obstacle_rows << "\n"
     << "  joint_limits:\n"
     << "    enabled: " << b(c.limit_joints) << "\n"
     << "    influence_rad: " << num(c.joint_limits.influence) << "\n"
     << "    safety_rad: " << num(c.joint_limits.safety) << "\n"
     << "    xi: " << num(c.joint_limits.xi) << "\n"
     << "    q_min_rad: " << FormatList<6>(c.joint_limits.q_min) << "\n"
     << "    q_max_rad: " << FormatList<6>(c.joint_limits.q_max) << "\n"
     << "  push:\n"
     << "    v_push: " << num(c.push.v_push) << "\n"
     << "    alpha_push: " << num(c.push.alpha_push) << "\n"
     << "    alpha_f: " << num(c.push.alpha_f) << "\n"
     << "    f_threshold_N: " << num(c.push.f_threshold) << "\n"
     << "    goal: " << FormatList<2>(c.push.goal_xy) << "\n"
     << "    goal_tolerance_m: " << num(c.push.goal_tolerance) << "\n"
     << "  qp:\n"
     << "    max_iterations: " << c.qp.max_iterations << "\n"
     << "    warm_start: " << b(c.qp.warm_start) << "\n"
     << "task:\n"
     << "  mode: " << control::ToString(s.task.mode) << "\n"
     << "  trajectory:\n"
     << "    type: " << control::ToString(t.type) << "\n"
     << "    duration_s: " << num(t.duration_s) << "\n"
     << "    laps: " << t.laps << "\n"
     << "    line_offset_m: " << FormatList<3>(t.line_offset) << "\n"
     << "    line_segments: " << t.line_segments << "\n"
     << "    sine_length_m: " << num(t.sine_length_m) << "\n"
     << "    sine_amplitude_m: " << num(t.sine_amplitude_m) << "\n"
     << "    sine_cycles: " << num(t.sine_cycles) << "\n"
     << "    figure8_radius_m: " << num(t.figure8_radius_m) << "\n"
     << "    square_side_m: " << num(t.square_side_m) << "\n"
     << "    ellipse_rx_m: " << num(t.ellipse_rx_m) << "\n"
     << "    ellipse_ry_m: " << num(t.ellipse_ry_m) << "\n"
     << "    spiral_length_m: " << num(t.spiral_length_m) << "\n"
     << "    spiral_radius_m: " << num(t.spiral_radius_m) << "\n"
     << "    spiral_turns: " << num(t.spiral_turns) << "\n"
     << "    rotate_axis1: " << FormatList<3>(t.rotate_axis1) << "\n"
     << "    rotate_angle1_rad: " << num(t.rotate_angle1_rad) << "\n"
     << "    rotate_axis2: " << FormatList<3>(t.rotate_axis2) << "\n"
     << "    rotate_angle2_rad: " << num(t.rotate_angle2_rad) << "\n"
     << "  wrench_d: " << FormatList<6>(s.task.wrench_d) << "\n";
  os << "  wrench_schedule: [";
  for (std::size_t i = 0; i < s.task.wrench_schedule.size(); ++i) {
    const WrenchStep& step = s.task.wrench_schedule[i];
    os << (i ? ", " : "") << "{t_s: " << num(step.t_s) << ", wrench: " << FormatList<6>(step.wrench)
       << "}";
  }
  os << "]\n"
     << "sim:\n"
     << "  model_path: " << Quote(w.model_path) << "\n"
     << "  scene_xml: " << Quote(w.scene_xml) << "\n"
     << "  timestep_s: " << num(w.timestep_s) << "\n"
     << "  latency_ticks: " << w.actuation.latency_ticks << "\n"
     << "  base_accel_limit: " << FormatList<3>(w.actuation.base_accel_limit) << "\n"
     << "  arm_accel_limit: " << num(w.actuation.arm_accel_limit) << "\n"
     << "  servo_frequency_hz: " << num(w.actuation.servo_frequency_hz) << "\n"
     << "  servo_damping_ratio: " << num(w.actuation.servo_damping_ratio) << "\n"
     << "  ft_rate_hz: " << num(w.ft_rate_hz) << "\n"
     << "noise:\n"
     << "  enabled: " << b(noise.enabled) << "\n"
     << "  mocap_position_m: " << num(noise.mocap_position_m) << "\n"
     << "  mocap_yaw_rad: " << num(noise.mocap_yaw_rad) << "\n"
     << "  ft_force_N: " << FormatList<3>(noise.ft_force_N) << "\n"
     << "  ft_torque_Nm: " << FormatList<3>(noise.ft_torque_Nm) << "\n"
     << "  ft_bias_force_N: " << num(noise.ft_bias_force_N) << "\n"
     << "  ft_bias_torque_Nm: " << num(noise.ft_bias_torque_Nm) << "\n"
     << "environment:\n"
     << "  table:\n"
     << "    enabled: " << b(env.table.enabled) << "\n"
     << "    center_m: " << FormatList<2>(env.table.center_m) << "\n"
     << "    size_m: " << FormatList<2>(env.table.size_m) << "\n"
     << "    height_m: " << num(env.table.height_m) << "\n"
     << "    thickness_m: " << num(env.table.thickness_m) << "\n"
     << "    friction: " << num(env.table.friction) << "\n"
     << "  barrel:\n"
     << "    enabled: " << b(env.barrel.enabled) << "\n"
     << "    position_m: " << FormatList<2>(env.barrel.position_m) << "\n"
     << "    radius_m: " << num(env.barrel.radius_m) << "\n"
     << "    height_m: " << num(env.barrel.height_m) << "\n"
     << "    mass_kg: " << num(env.barrel.mass_kg) << "\n"
     << "    friction: " << num(env.barrel.friction) << "\n"
     << "    contact_friction: " << num(env.barrel.contact_friction) << "\n"
     << "  obstacles: [";
  for (std::size_t i = 0; i < env.obstacles.size(); ++i) {
    const sim::ObstacleConfig& o = env.obstacles[i];
    os << (i ? ", " : "") << "{position_m: " << FormatList<2>(o.position_m)
       << ", radius_m: " << num(o.radius_m) << ", height_m: " << num(o.height_m) << "}";
  }
  const LidarSettings& lidar = s.lidar;
  if (lidar.extraction.clusters.max_distance_m != lidar.extraction.buckets.max_distance_m) {
    throw std::invalid_argument(
        "ToYaml: lidar max_distance_m differs between the cluster and bucket methods");
  }
  os << "]\n"
     << "  perturbation:\n"
     << "    enabled: " << b(env.perturbation.enabled) << "\n"
     << "    time_s: " << num(env.perturbation.time_s) << "\n"
     << "    duration_s: " << num(env.perturbation.duration_s) << "\n"
     << "    force_N: " << FormatList<3>(env.perturbation.force_N) << "\n"
     << "human:\n"
     << "  enabled: " << b(s.human.enabled) << "\n"
     << "  stiffness_N_per_m: " << num(s.human.stiffness_N_per_m) << "\n"
     << "  damping_Ns_per_m: " << num(s.human.damping_Ns_per_m) << "\n"
     << "  max_force_N: " << num(s.human.max_force_N) << "\n"
     << "  path_m: [";
  for (std::size_t i = 0; i < s.human.path_m.size(); ++i) {
    os << (i ? ", " : "") << FormatList<3>(s.human.path_m[i]);
  }
  os << "]\n"
     << "  speed_mps: " << num(s.human.speed_mps) << "\n"
     << "  start_time_s: " << num(s.human.start_time_s) << "\n"
     << "  noise_N: " << num(s.human.noise_N) << "\n"
     << "  noise_time_constant_s: " << num(s.human.noise_time_constant_s) << "\n"
     << "lidar:\n"
     << "  enabled: " << b(lidar.enabled) << "\n"
     << "  noise: " << b(lidar.noise) << "\n"
     << "  rate_hz: " << num(lidar.sensor.rate_hz) << "\n"
     << "  noise_std_m: " << num(lidar.sensor.noise_std_m) << "\n"
     << "  range_max_m: " << num(lidar.sensor.range_max_m) << "\n"
     << "  method: "
     << (lidar.extraction.method == control::ExtractionMethod::kBuckets ? "buckets" : "clusters")
     << "\n"
     << "  max_distance_m: " << num(lidar.extraction.clusters.max_distance_m) << "\n"
     << "  gap_m: " << num(lidar.extraction.clusters.gap_m) << "\n"
     << "  max_object_size_m: " << num(lidar.extraction.clusters.max_object_size_m) << "\n"
     << "  num_buckets: " << lidar.extraction.buckets.num_buckets << "\n"
     << "  bucket_radius_m: " << num(lidar.extraction.buckets.obstacle_radius_m) << "\n"
     << "  capacity: " << lidar.capacity << "\n"
     << "  memory_s: " << num(lidar.memory_s) << "\n"
     << "  inflation_m: " << num(lidar.inflation_m) << "\n"
     << "outputs:\n"
     << "  timeseries: " << b(s.outputs.timeseries) << "\n"
     << "  metrics: " << b(s.outputs.metrics) << "\n"
     << "  timeseries_every: " << s.outputs.timeseries_every << "\n";
  return os.str();
}

}  // namespace mm::scenario
