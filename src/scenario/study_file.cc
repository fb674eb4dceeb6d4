// LoadStudyFile: the study file's keys, each checked where it is written.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mm/scenario/study.h"
#include "scenario_overrides.h"
#include "study_distribution.h"
#include "yaml_text.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;
using detail::Describe;

constexpr int kMaxTrials = 10000000;
constexpr std::uintmax_t kMaxStudyBytes = 1 << 20;  // a study is a few kB

const detail::Keys kStudyKeys = {"study",   "description", "scenario", "trials",  "seed",
                                 "set",     "vary",        "pass",     "metrics", "timeseries"};

class StudyReader {
 public:
  explicit StudyReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& key,
                         const std::string& message) const {
    std::string where = source_;
    int line = 0, column = 0;
    if (!mark.is_null()) {
      line = mark.line + 1;
      column = mark.column + 1;
      where += ":" + std::to_string(line) + ":" + std::to_string(column);
    }
    throw ScenarioError(where + ": " + (key.empty() ? "" : key + ": ") + message, source_, line,
                        column, key);
  }
  [[noreturn]] void Fail(const YAML::Node& n, const std::string& key,
                         const std::string& message) const {
    Fail(n.Mark(), key, message);
  }

  std::string String(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) Fail(n, key, "expected a string, found " + Describe(n));
    return n.Scalar();
  }
  long long Integer(const YAML::Node& n, const std::string& key, long long lo, long long hi) const {
    double v = 0;
    if (!n.IsScalar() || detail::IsQuoted(n) || !detail::ParseDouble(n.Scalar(), &v) ||
        v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
      Fail(n, key,
           "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
               "], found " + Describe(n));
    }
    return static_cast<long long>(v);
  }
  bool Bool(const YAML::Node& n, const std::string& key) const {
    if (n.IsScalar() && !detail::IsQuoted(n) && (n.Scalar() == "true" || n.Scalar() == "false"))
      return n.Scalar() == "true";
    Fail(n, key, "expected true or false, found " + Describe(n));
  }
  std::vector<std::string> Strings(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) Fail(n, key, "expected a list of strings, found " + Describe(n));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(String(n[i], detail::IndexPath(key, i)));
    return out;
  }

 private:
  std::string source_;
};

YAML::Node ParseStudyText(const std::string& path, const StudyReader& r) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!ec && fs::exists(status) && !fs::is_regular_file(status)) {
    r.Fail(YAML::Mark::null_mark(), "", "not a regular file");
  }
  if (!ec && fs::is_regular_file(status) && fs::file_size(path, ec) > kMaxStudyBytes) {
    r.Fail(YAML::Mark::null_mark(), "", "larger than 1 MiB: not a study file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) r.Fail(YAML::Mark::null_mark(), "", "cannot open the study file");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    r.Fail(e.mark, "", "not valid YAML: " + e.msg);
  }
}

// A vary: key path: the override syntax, with [*] for every item of a list.
void CheckKeyPath(const std::string& path, const YAML::Node& key, const StudyReader& r) {
  std::string concrete = path;
  for (std::size_t at = concrete.find("[*]"); at != std::string::npos;
       at = concrete.find("[*]", at)) {
    concrete.replace(at, 3, "[0]");
  }
  try {
    detail::ParseOverrides({concrete + "=0"}, "");
  } catch (const ScenarioError&) {
    r.Fail(key, "vary",
           "expected a key path of keys separated by '.', each optionally followed by [N] or [*], "
           "found '" + path + "'");
  }
  if (path == "name" || path.rfind("outputs", 0) == 0) {
    r.Fail(key, "vary." + path, "the study sets this key itself (trial names and outputs)");
  }
}

// Trial 0, loaded: a bad key path or value is reported at the vary: or set: entry that wrote it.
void CheckTrialZero(const Study& study, const YAML::Node& root, const StudyReader& r) {
  const TrialDraw draw = DrawTrial(study, 0);
  try {
    TrialScenario(study, draw);
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    for (std::size_t k = 0; k < draw.values.size(); ++k) {
      const std::string text = draw.values[k].first + "=";
      if (message.rfind("--set " + text, 0) != 0) continue;
      const StudyParameter& p = study.parameters[static_cast<std::size_t>(draw.parameter_of[k])];
      for (const auto& kv : root["vary"]) {
        if (kv.first.Scalar() == p.path) {
          r.Fail(kv.first, "vary." + p.path, "in trial 0 (" + draw.values[k].second + "): " + message);
        }
      }
    }
    if (root["set"] && root["set"].IsSequence()) {
      for (std::size_t k = 0; k < root["set"].size(); ++k) {
        if (message.rfind("--set " + root["set"][k].Scalar(), 0) == 0) {
          r.Fail(root["set"][k], detail::IndexPath("set", static_cast<int>(k)), message);
        }
      }
    }
    throw;  // the base scenario's own error names its file, line and key
  }
}

}  // namespace

Study LoadStudyFile(const std::string& path, const std::vector<std::string>& overrides) {
  const StudyReader r(path);
  const YAML::Node root = ParseStudyText(path, r);
  if (!root.IsMap()) r.Fail(root, "", "expected a map of study keys, found " + Describe(root));
  Study s;
  s.source = path;
  s.name = fs::path(path).stem().string();
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (std::find(kStudyKeys.begin(), kStudyKeys.end(), key) == kStudyKeys.end()) {
      const std::string hint = detail::Suggest(key, kStudyKeys);
      r.Fail(kv.first, key,
             "unknown key" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                 " [valid: " + detail::Join(kStudyKeys) + "]");
    }
  }
  if (root["study"]) s.name = r.String(root["study"], "study");
  if (s.name.empty() || s.name[0] == '.' ||
      s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") !=
          std::string::npos) {
    r.Fail(root["study"] ? root["study"].Mark() : YAML::Mark::null_mark(), "study",
           "expected a name of letters, digits, '_', '-' and '.' (it names the output folder), "
           "found '" + s.name + "'");
  }
  if (!root["scenario"]) r.Fail(root.Mark(), "scenario", "missing: the base scenario file");
  const fs::path base = r.String(root["scenario"], "scenario");
  s.scenario_file = (base.is_absolute() ? base : fs::path(path).parent_path() / base).string();
  if (root["trials"]) s.trials = static_cast<int>(r.Integer(root["trials"], "trials", 1, kMaxTrials));
  if (root["seed"]) {
    s.seed = static_cast<std::uint64_t>(r.Integer(root["seed"], "seed", 0, 1LL << 53));
  }
  if (root["set"]) s.overrides = r.Strings(root["set"], "set");
  s.overrides.insert(s.overrides.end(), overrides.begin(), overrides.end());
  if (root["timeseries"]) s.timeseries = r.Bool(root["timeseries"], "timeseries");
  if (root["metrics"]) s.metrics = r.Strings(root["metrics"], "metrics");

  if (root["vary"]) {
    const YAML::Node vary = root["vary"];
    if (!vary.IsMap()) r.Fail(vary, "vary", "expected a map of key path: value, found " + Describe(vary));
    for (const auto& kv : vary) {
      StudyParameter p;
      p.path = kv.first.Scalar();
      p.value = kv.second;
      p.line = kv.first.Mark().line + 1;
      CheckKeyPath(p.path, kv.first, r);
      detail::CheckStudyValue(p.value, [&](const YAML::Node& n, const std::string& message) {
        r.Fail(n, "vary." + p.path, message);
      });
      s.parameters.push_back(std::move(p));
    }
  }
  if (root["pass"]) {
    const YAML::Node pass = root["pass"];
    if (!pass.IsMap()) {
      r.Fail(pass, "pass", "expected a map of name: 'metric OP number', found " + Describe(pass));
    }
    for (const auto& kv : pass) {
      const std::string key = "pass." + kv.first.Scalar();
      StudyPredicate p;
      std::string error;
      if (!ParseStudyPredicate(kv.first.Scalar(), r.String(kv.second, key), &p, &error)) {
        r.Fail(kv.second, key, error);
      }
      s.predicates.push_back(std::move(p));
    }
  }
  CheckTrialZero(s, root, r);
  return s;
}

}  // namespace mm::scenario
