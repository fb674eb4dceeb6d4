#include "scenario/schema/scenario_overrides.h"

#include <utility>

#include "mm/scenario/scenario.h"
#include "scenario/schema/yaml_text.h"

namespace mm::scenario::detail {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

bool IsKeyChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace

bool ParseKeyPath(const std::string& path, std::vector<PathStep>* steps) {
  std::size_t i = 0;
  while (true) {
    const std::size_t start = i;
    while (i < path.size() && IsKeyChar(path[i])) ++i;
    if (i == start) return false;
    steps->push_back({path.substr(start, i - start), -1});
    while (i < path.size() && path[i] == '[') {
      const std::size_t digits = ++i;
      while (i < path.size() && path[i] >= '0' && path[i] <= '9') ++i;
      if (i == digits || i - digits > 6 || i == path.size() || path[i] != ']') return false;
      steps->push_back({"", std::stoi(path.substr(digits, i - digits))});
      ++i;
    }
    if (i == path.size()) return true;
    if (path[i] != '.') return false;
    ++i;
  }
}

void FailOverride(const std::string& text, const std::string& message, const std::string& source,
                  const std::string& path) {
  throw ScenarioError("--set " + Abbreviate(text) + ": " + message, source, 0, 0, path);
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
    if (!ParseKeyPath(o.path, &o.steps)) {
      FailOverride(text,
                   "expected key.path=value with keys of letters, digits and '_' separated by "
                   "'.', each optionally followed by list indices like [0], found key path '" +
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

}  // namespace mm::scenario::detail
