// `--set key.path=value` overrides (internal to mm::scenario). They are parsed before the file
// (a malformed override is reported before any error in the file) and applied to the parsed
// file by YamlReader::ApplyOverrides.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace mm::scenario::detail {

// One step down the key path: a map key, or (index >= 0) an item of a list.
struct PathStep {
  std::string key;
  int index = -1;
};

struct Override {
  std::string text;             // as given: "environment.obstacles[1].radius_m=0.2"
  std::string path;             // "environment.obstacles[1].radius_m"
  std::vector<PathStep> steps;  // {"environment"}, {"obstacles"}, {index 1}, {"radius_m"}
  YAML::Node value;
};

// "a.b[2][0].c" -> a, b, [2], [0], c. False for anything else (empty keys, "[x]", "a[", ...).
bool ParseKeyPath(const std::string& path, std::vector<PathStep>* steps);

// Throws the ScenarioError for a bad override: "--set TEXT: MESSAGE", with `source` as the file.
[[noreturn]] void FailOverride(const std::string& text, const std::string& message,
                               const std::string& source, const std::string& path = "");

// Splits each "key.path=value" at the first '=' and parses the value as YAML. A key path is
// keys of letters, digits and '_' separated by '.', each optionally followed by list indices
// ("Q[2]", "obstacles[0].position_m"). Throws ScenarioError (via FailOverride) for a missing
// '=', a bad key path or a value that is not YAML.
std::vector<Override> ParseOverrides(const std::vector<std::string>& texts,
                                     const std::string& source);

}  // namespace mm::scenario::detail
