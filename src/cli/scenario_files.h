// The scenario files of a folder, for suite and reproduce.
#pragma once

#include <string>
#include <vector>

namespace mm::cli {

/// The reproduce plan's file name (reproduce_plan.h). At the top of a folder it is the plan,
/// not a scenario, and FindScenarioFiles leaves it out.
constexpr const char* kPlanFileName = "reproduce.yaml";

/// The *.yaml files of `dir` (and below it if `recursive`), sorted, without `dir`/reproduce.yaml.
/// Throws ScenarioError if `dir` is not a folder or holds none.
std::vector<std::string> FindScenarioFiles(const std::string& dir, bool recursive);

}  // namespace mm::cli
