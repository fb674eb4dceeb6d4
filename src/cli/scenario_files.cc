#include "scenario_files.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "mm/scenario/scenario.h"

namespace mm::cli {

namespace fs = std::filesystem;

std::vector<std::string> FindScenarioFiles(const std::string& dir, bool recursive) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw scenario::ScenarioError(dir + ": expected a folder of *.yaml scenario files", dir, 0, 0,
                                  "");
  }
  const fs::path plan = (fs::path(dir) / kPlanFileName).lexically_normal();
  std::vector<std::string> files;
  // A *.yaml entry whose status cannot be read (a symlink loop, no permission) is kept: its
  // load then fails with a message of its own, and the other scenarios still run.
  auto add = [&](const fs::directory_entry& e) {
    if (e.path().extension() != ".yaml" || e.path().lexically_normal() == plan) return;
    std::error_code status_ec;
    if (e.is_regular_file(status_ec) || status_ec) files.push_back(e.path().string());
  };
  if (recursive) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) add(e);
  } else {
    for (const auto& e : fs::directory_iterator(dir)) add(e);
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    throw scenario::ScenarioError(
        dir + ": no *.yaml scenario files" + (recursive ? "" : " (try --recursive)"), dir, 0, 0,
        "");
  }
  return files;
}

}  // namespace mm::cli
