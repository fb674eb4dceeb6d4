// The controller node's parameters: every private parameter under ~controller/ (a launch
// file's <param> or <rosparam>, `_controller/Q:=50` on the command line) becomes a scenario
// override, controller.Q=50, read and checked by the same loader as `--set`. So the scenario's
// controller section is the node's parameters, with the file's values as their defaults.
#pragma once

#include <string>
#include <vector>

namespace mm::ros {

/// "controller.<key path>=<value>" for each private parameter of this node under `section`
/// (after ros::init), sorted by name. Throws std::runtime_error for a parameter whose value
/// has no YAML form here (a struct, binary data).
std::vector<std::string> ParamOverrides(const std::string& section = "controller");

}  // namespace mm::ros
