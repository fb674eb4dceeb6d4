// `--set key.path=value` overrides (internal to mm::scenario). They are parsed before the file
// (a malformed override is reported before any error in the file) and applied to the parsed
// file by YamlReader::ApplyOverrides.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace mm::scenario::detail {

struct Override {
  std::string text;               // as given: "controller.Q=[1,1,1,0,0,0]"
  std::string path;               // "controller.Q"
  std::vector<std::string> keys;  // {"controller", "Q"}
  YAML::Node value;
};

// Throws the ScenarioError for a bad override: "--set TEXT: MESSAGE", with `source` as the file.
[[noreturn]] void FailOverride(const std::string& text, const std::string& message,
                               const std::string& source, const std::string& path = "");

// Splits each "key.path=value" at the first '=' and parses the value as YAML. Throws
// ScenarioError (via FailOverride) for a missing '=', a bad key path or a value that is not YAML.
std::vector<Override> ParseOverrides(const std::vector<std::string>& texts,
                                     const std::string& source);

}  // namespace mm::scenario::detail
