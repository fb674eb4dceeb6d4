#include "mm/scenario/scenario.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "scenario/schema/scenario_loader.h"
#include "scenario/schema/yaml_text.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;

// Homes from the authors' mm_control/config/home.yaml (docs/sources.md §1).
struct Home {
  const char* name;
  double q[6];
};
constexpr Home kHomes[] = {
    {"standard", {0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708}},
    {"push", {0.0, -2.70526, -1.5708, -2.007128, -1.5708, 1.5708}},
    {"push_low", {0.0, -2.9671, -1.5708, -1.7453, -1.5708, 1.5708}},
};

}  // namespace

const std::vector<std::string>& HomeNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Home& h : kHomes) out.push_back(h.name);
    return out;
  }();
  return names;
}

control::Vector6d HomeArm(std::string_view name) {
  for (const Home& h : kHomes) {
    if (name == h.name) return Eigen::Map<const control::Vector6d>(h.q);
  }
  throw std::invalid_argument("unknown arm home '" + std::string(name) +
                              "'; valid: " + detail::Join(HomeNames()));
}

control::Vector6d DesiredWrench(const TaskSettings& task, double t) {
  const WrenchStep* current = nullptr;
  for (const WrenchStep& step : task.wrench_schedule) {
    if (step.t_s > t) break;
    current = &step;
  }
  return current ? current->wrench : task.wrench_d;
}

ScenarioError::ScenarioError(const std::string& message, std::string file, int line, int column,
                             std::string key_path)
    : std::runtime_error(message),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_path_(std::move(key_path)) {}

namespace detail {

std::string ReadInputFile(const std::string& path, const std::string& what) {
  // A scenario is a few kB; a device (/dev/zero) or a huge file would be read until memory
  // ran out. A path whose status cannot be read falls through to the open's message.
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) {
    throw ScenarioError(path + ": expected a " + what + " file, found a directory", path, 0, 0,
                        "");
  }
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    throw ScenarioError(path + ": expected a " + what + " file, found a special file", path, 0, 0,
                        "");
  }
  constexpr std::uintmax_t kMaxInputBytes = 16u << 20;
  if (const std::uintmax_t size = fs::file_size(path, ec); !ec && size > kMaxInputBytes) {
    throw ScenarioError(path + ": " + std::to_string(size) + " bytes is too large for a " +
                            what + " file (at most 16 MiB)",
                        path, 0, 0, "");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ScenarioError(path + ": cannot open " + what + " file (" +
                            std::string(std::strerror(errno)) + ")",
                        path, 0, 0, "");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace detail

Scenario LoadScenarioFile(const std::string& path, const std::vector<std::string>& overrides) {
  return detail::LoadFromText(detail::ReadInputFile(path, "scenario"), path, overrides,
                              fs::path(path).parent_path());
}

Scenario LoadScenarioString(const std::string& yaml, const std::string& source_name,
                            const std::vector<std::string>& overrides) {
  return detail::LoadFromText(yaml, source_name, overrides, fs::path());
}

}  // namespace mm::scenario
