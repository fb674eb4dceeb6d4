// DrawTrial: a trial's seed and draws, with [*] expanded against the scenario as drawn so far.
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "mm/scenario/study/study.h"
#include "scenario/schema/scenario_overrides.h"
#include "scenario/study/study_distribution.h"
#include "scenario/schema/yaml_text.h"

namespace mm::scenario {
namespace {

using detail::PathStep;

// Writes `value` at `steps` under `root` as an override would (a map merged key by key), so
// that a later [*] sees the list a choice drew. A path the tree does not have is left alone:
// the loader reports it.
void SetAt(YAML::Node root, const std::vector<PathStep>& steps, const YAML::Node& value) {
  YAML::Node node = root;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const bool last = i + 1 == steps.size();
    if (steps[i].index >= 0) {
      if (!node.IsSequence() || static_cast<std::size_t>(steps[i].index) >= node.size()) return;
      if (last) {
        node[steps[i].index] = value;
        return;
      }
      node.reset(node[steps[i].index]);
      continue;
    }
    if (!node.IsMap() && !node.IsNull()) return;
    if (last) {
      YAML::Node old = node[steps[i].key];
      if (old.IsMap() && value.IsMap()) {
        for (const auto& kv : value) old[kv.first.Scalar()] = kv.second;
      } else {
        node[steps[i].key] = value;
      }
      return;
    }
    node.reset(node[steps[i].key]);
  }
}

// The steps of a key path without wildcards (LoadStudyFile checked its syntax).
std::vector<PathStep> Steps(const std::string& path) {
  std::vector<PathStep> steps;
  detail::ParseKeyPath(path, &steps);
  return steps;
}

// The node at `path` (no wildcards), or an undefined node.
YAML::Node Lookup(const YAML::Node& root, const std::string& path) {
  YAML::Node node = root;
  for (const PathStep& step : Steps(path)) {
    const YAML::Node& c = node;
    if (step.index >= 0) {
      if (!c.IsSequence() || static_cast<std::size_t>(step.index) >= c.size()) return YAML::Node(YAML::NodeType::Undefined);
      node.reset(c[step.index]);
    } else {
      if (!c.IsMap() || !c[step.key]) return YAML::Node(YAML::NodeType::Undefined);
      node.reset(c[step.key]);
    }
  }
  return node;
}

// `path` with its first [*] replaced by each index of the list there, recursively.
void Expand(const YAML::Node& tree, const std::string& path, const Study& study,
            const StudyParameter& p, std::vector<std::string>* out) {
  const std::size_t star = path.find("[*]");
  if (star == std::string::npos) {
    out->push_back(path);
    return;
  }
  const std::string prefix = path.substr(0, star);
  const YAML::Node list = Lookup(tree, prefix);
  if (!list.IsSequence()) {
    throw ScenarioError(study.source + ":" + std::to_string(p.line) + ": vary." + p.path +
                            ": [*] needs a list at '" + prefix + "' in " + study.scenario_file +
                            " (after the overrides), found " +
                            (list.IsDefined() ? detail::Describe(list) : "nothing"),
                        study.source, p.line, 0, "vary." + p.path);
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    Expand(tree, prefix + "[" + std::to_string(i) + "]" + path.substr(star + 3), study, p, out);
  }
}

// "[a, b, c]" with every double written to round-trip exactly.
std::string FlowList(const double* v, int n) {
  std::string out = "[";
  char buf[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    out += (i ? ", " : "") + std::string(buf);
  }
  return out + "]";
}

// An ensemble member's overrides: its variant's, then (start > 0) its perturbed start, so that
// the trial is a scenario file plus overrides like any other (shards and replays need nothing
// else).
void AppendMemberOverrides(const Study& study, const EnsembleMember& m,
                           std::vector<std::string>* overrides) {
  const StudyEnsemble& e = *study.ensemble;
  if (!e.variants.empty()) {
    const std::vector<std::string>& variant = e.variants[static_cast<std::size_t>(m.variant)];
    overrides->insert(overrides->end(), variant.begin(), variant.end());
  }
  if (m.start == 0) return;
  RobotStart start = LoadScenarioFile(study.scenario_file, *overrides).robot;
  PerturbStart(m.seed, m.start, e.perturbation_m, e.perturbation_rad, &start);
  overrides->push_back("robot.base=" + FlowList(start.base.data(), 3));
  overrides->push_back("robot.arm=" + FlowList(start.arm.data(), static_cast<int>(start.arm.size())));
}

bool HasWildcard(const Study& study) {
  for (const StudyParameter& p : study.parameters) {
    if (p.path.find("[*]") != std::string::npos) return true;
  }
  return false;
}

}  // namespace

std::string TrialName(const Study& study, int index) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%05d", index);
  return study.name + "_" + digits;
}

TrialDraw DrawTrial(const Study& study, int index) {
  TrialDraw d;
  d.index = index;
  // Trial i's own stream: seed_seq's mixing and mt19937_64 are both fixed by the standard.
  std::seed_seq seq{static_cast<std::uint32_t>(study.seed), static_cast<std::uint32_t>(study.seed >> 32),
                    static_cast<std::uint32_t>(index), 0x5eedu};
  std::mt19937_64 rng(seq);
  d.seed = (rng() >> 34) + 1;  // in [1, 2^30]: any seed the schema takes
  if (study.ensemble) {
    d.member = MemberOf(*study.ensemble, index);
    d.seed = d.member.seed;
  }
  // The working tree (only a [*] needs it): the base file with every override so far.
  YAML::Node tree;
  if (HasWildcard(study)) {
    try {
      tree = YAML::LoadFile(study.scenario_file);
    } catch (const YAML::Exception&) {
      LoadScenarioFile(study.scenario_file);  // throws the loader's error, naming file and line
      throw;
    }
    for (const detail::Override& o : detail::ParseOverrides(study.overrides, study.source)) {
      SetAt(tree, o.steps, o.value);
    }
  }
  for (std::size_t k = 0; k < study.parameters.size(); ++k) {
    const StudyParameter& p = study.parameters[k];
    std::vector<std::string> paths;
    if (tree) {
      Expand(tree, p.path, study, p, &paths);
    } else {
      paths.push_back(p.path);
    }
    for (const std::string& path : paths) {
      const std::string value = detail::DrawStudyValue(p.value, rng);
      if (tree) {
        SetAt(tree, Steps(path), YAML::Load(value));
      }
      d.values.emplace_back(path, value);
      d.parameter_of.push_back(static_cast<int>(k));
    }
  }
  d.overrides = study.overrides;
  if (study.ensemble) AppendMemberOverrides(study, d.member, &d.overrides);
  d.overrides.push_back("seed=" + std::to_string(d.seed));  // a vary: seed still wins
  for (const auto& [path, value] : d.values) d.overrides.push_back(path + "=" + value);
  d.overrides.push_back("name=" + TrialName(study, index));
  d.overrides.push_back("outputs.metrics=true");
  d.overrides.push_back(std::string("outputs.timeseries=") + (study.timeseries ? "true" : "false"));
  return d;
}

Scenario TrialScenario(const Study& study, const TrialDraw& draw) {
  return LoadScenarioFile(study.scenario_file, draw.overrides);
}

}  // namespace mm::scenario
