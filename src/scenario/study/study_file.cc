// LoadStudyFile: the study file's keys, each checked where it is written, with the scenario
// reader's typed reads and messages (yaml_reader.h).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "mm/scenario/study/study.h"
#include "scenario/schema/scenario_loader.h"
#include "scenario/study/study_distribution.h"
#include "scenario/schema/yaml_text.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;
using detail::Describe;
using detail::YamlReader;

constexpr long long kMaxTrials = 10000000;

const detail::Keys kStudyKeys = {"study", "description", "scenario", "trials",     "seed",
                                 "set",   "vary",        "pass",     "metrics",    "timeseries",
                                 "ensemble"};
const detail::Keys kEnsembleKeys = {"seeds", "variants", "starts", "perturbation_m",
                                    "perturbation_rad"};

YAML::Node ParseStudyText(const std::string& path, const YamlReader& r) {
  const std::string text = detail::ReadInputFile(path, "study");
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    r.FailAt(e.mark, "", "not valid YAML: " + e.msg);
  }
}

std::vector<std::string> Strings(const YAML::Node& n, const std::string& key, const YamlReader& r) {
  if (!n.IsSequence()) r.Expected(n, key, "a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(r.String(n[i], detail::IndexPath(key, static_cast<int>(i))));
  }
  return out;
}

// A vary: key path: the override syntax, with [*] for every item of a list.
void CheckKeyPath(const std::string& path, const YAML::Node& key, const YamlReader& r) {
  std::string concrete = path;
  for (std::size_t at = concrete.find("[*]"); at != std::string::npos;
       at = concrete.find("[*]", at)) {
    concrete.replace(at, 3, "[0]");
  }
  std::vector<detail::PathStep> steps;
  if (!detail::ParseKeyPath(concrete, &steps)) {
    r.Fail(key, "vary",
           "expected a key path of keys separated by '.', each optionally followed by [N] or [*], "
           "found '" + path + "'");
  }
  if (path == "name" || path.rfind("outputs", 0) == 0) {
    r.Fail(key, "vary." + path, "the study sets this key itself (trial names and outputs)");
  }
}

// Trial 0, loaded: a bad key path or value is reported at the vary: or set: entry that wrote it.
void CheckTrialZero(const Study& study, const YAML::Node& root, const YamlReader& r) {
  const TrialDraw draw = DrawTrial(study, 0);
  try {
    TrialScenario(study, draw);
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    for (std::size_t k = 0; k < draw.values.size(); ++k) {
      if (message.rfind("--set " + draw.values[k].first + "=", 0) != 0) continue;
      const StudyParameter& p = study.parameters[static_cast<std::size_t>(draw.parameter_of[k])];
      for (const auto& kv : root["vary"]) {
        if (kv.first.Scalar() == p.path) {
          r.Fail(kv.first, "vary." + p.path,
                 "in trial 0 (" + draw.values[k].second + "): " + message);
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

void ReadVary(const YAML::Node& vary, const YamlReader& r, Study* s) {
  if (!vary.IsMap()) r.Expected(vary, "vary", "a map of key path: value");
  for (const auto& kv : vary) {
    StudyParameter p;
    p.path = kv.first.Scalar();
    p.value = kv.second;
    p.line = kv.first.Mark().line + 1;
    CheckKeyPath(p.path, kv.first, r);
    detail::CheckStudyValue(p.value, [&](const YAML::Node& n, const std::string& message) {
      r.Fail(n, "vary." + p.path, message);
    });
    s->parameters.push_back(std::move(p));
  }
}

// ensemble: {seeds: [1, 2], variants: [[k=v, ...], ...], starts: 2, perturbation_m: 1e-9,
// perturbation_rad: 1e-9}: the trials are every (variant, seed, start).
StudyEnsemble ReadEnsemble(const YAML::Node& n, YamlReader& r) {
  if (!n.IsMap()) r.Expected(n, "ensemble", "a map of seeds, variants, starts, perturbation_m/rad");
  r.CheckMap(n, "ensemble", kEnsembleKeys);
  StudyEnsemble e;
  if (n["seeds"]) {
    if (!n["seeds"].IsSequence() || n["seeds"].size() == 0) {
      r.Expected(n["seeds"], "ensemble.seeds", "a non-empty list of seeds");
    }
    e.seeds.clear();
    for (std::size_t i = 0; i < n["seeds"].size(); ++i) {
      e.seeds.push_back(static_cast<std::uint64_t>(r.Integer(
          n["seeds"][i], detail::IndexPath("ensemble.seeds", static_cast<int>(i)), 1, 1LL << 30)));
    }
  }
  if (n["variants"]) {
    if (!n["variants"].IsSequence()) {
      r.Expected(n["variants"], "ensemble.variants", "a list of override lists");
    }
    for (std::size_t i = 0; i < n["variants"].size(); ++i) {
      e.variants.push_back(Strings(n["variants"][i],
                                   detail::IndexPath("ensemble.variants", static_cast<int>(i)), r));
    }
  }
  if (n["starts"]) e.starts = static_cast<int>(r.Integer(n["starts"], "ensemble.starts", 1, 1000));
  const control::Range tiny = control::Between(0.0, 1e-3);
  if (n["perturbation_m"]) e.perturbation_m = r.Number(n["perturbation_m"], "ensemble.perturbation_m", tiny);
  if (n["perturbation_rad"]) {
    e.perturbation_rad = r.Number(n["perturbation_rad"], "ensemble.perturbation_rad", tiny);
  }
  return e;
}

void ReadPass(const YAML::Node& pass, const YamlReader& r, Study* s) {
  if (!pass.IsMap()) r.Expected(pass, "pass", "a map of name: 'metric OP number'");
  for (const auto& kv : pass) {
    const std::string key = "pass." + kv.first.Scalar();
    StudyPredicate p;
    std::string error;
    if (!ParseStudyPredicate(kv.first.Scalar(), r.String(kv.second, key), &p, &error)) {
      r.Fail(kv.second, key, error);
    }
    s->predicates.push_back(std::move(p));
  }
}

}  // namespace

Study LoadStudyFile(const std::string& path, const std::vector<std::string>& overrides) {
  YamlReader r(path, {});
  const YAML::Node root = ParseStudyText(path, r);
  r.CheckMap(root, "", kStudyKeys);  // unknown and duplicate keys, with suggestions
  Study s;
  s.source = path;
  s.name = fs::path(path).stem().string();
  if (root["study"]) s.name = r.String(root["study"], "study");
  if (s.name.empty() || s.name[0] == '.' ||
      s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") !=
          std::string::npos) {
    r.FailAt(root["study"] ? root["study"].Mark() : YAML::Mark::null_mark(), "study",
             "expected a name of letters, digits, '_', '-' and '.' (it names the output folder), "
             "found '" + s.name + "'");
  }
  if (!root["scenario"]) r.FailAt(root.Mark(), "scenario", "missing: the base scenario file");
  const fs::path base = r.String(root["scenario"], "scenario");
  s.scenario_file = (base.is_absolute() ? base : fs::path(path).parent_path() / base).string();
  if (root["trials"]) s.trials = static_cast<int>(r.Integer(root["trials"], "trials", 1, kMaxTrials));
  if (root["ensemble"]) {
    s.ensemble = ReadEnsemble(root["ensemble"], r);
    if (root["trials"] && s.trials != s.ensemble->size()) {
      r.Fail(root["trials"], "trials",
             "an ensemble has variants x seeds x starts = " + std::to_string(s.ensemble->size()) +
                 " trials, found " + std::to_string(s.trials) + " (leave trials out)");
    }
    s.trials = s.ensemble->size();
  }
  if (root["seed"]) {
    s.seed = static_cast<std::uint64_t>(r.Integer(root["seed"], "seed", 0, 1LL << 53));
  }
  if (root["set"]) s.overrides = Strings(root["set"], "set", r);
  s.overrides.insert(s.overrides.end(), overrides.begin(), overrides.end());
  if (root["timeseries"]) s.timeseries = r.Bool(root["timeseries"], "timeseries");
  if (root["metrics"]) s.metrics = Strings(root["metrics"], "metrics", r);
  if (root["vary"]) ReadVary(root["vary"], r, &s);
  if (root["pass"]) ReadPass(root["pass"], r, &s);
  CheckTrialZero(s, root, r);
  return s;
}

}  // namespace mm::scenario
