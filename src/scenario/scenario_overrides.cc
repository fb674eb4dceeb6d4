#include "scenario_overrides.h"

#include <algorithm>
#include <sstream>
#include <utility>

#include "mm/scenario/scenario.h"

namespace mm::scenario::detail {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

void FailOverride(const std::string& text, const std::string& message, const std::string& source,
                  const std::string& path) {
  throw ScenarioError("--set " + text + ": " + message, source, 0, 0, path);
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

}  // namespace mm::scenario::detail
