// The values of a study's vary: entries (internal to mm::scenario): literals in which
// distributions stand ({uniform: [lo, hi]}, {integer: [lo, hi]}, {normal: {...}}, {choice: [...]})
// are checked once, at load, and drawn per trial as flow YAML text for a --set override.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <random>
#include <string>

namespace mm::scenario::detail {

// Called with the offending node and a message ("expected ..., found ...").
using ValueError = std::function<void(const YAML::Node&, const std::string&)>;

// Checks every distribution inside `value`; calls `fail` (which must throw) for a bad one.
void CheckStudyValue(const YAML::Node& value, const ValueError& fail);

// One draw of `value` from `rng`, as flow YAML ("0.123", "[1.5, -0.5]", "{a: 1}"). Numbers are
// written in shortest round-trip form, so the scenario gets exactly the double drawn.
std::string DrawStudyValue(const YAML::Node& value, std::mt19937_64& rng);

}  // namespace mm::scenario::detail
