#include "common_flags.h"

#include <CLI/CLI.hpp>

namespace mm::cli {

void AddSetOption(CLI::App* app, std::vector<std::string>* overrides, const std::string& scope) {
  app->add_option("--set,-s", *overrides,
                  "Override a scenario key, applied on top of the file: key.path=value, the value "
                  "in YAML (e.g. --set duration_s=5 --set controller.Q=[1,1,1,0,0,0] --set "
                  "controller.Q[2]=5); repeatable" +
                      scope)
      ->allow_extra_args(false);
}

void AddJobsOption(CLI::App* app, int* jobs) {
  app->add_option("--jobs,-j", *jobs, "Worker threads (default: hardware cores)")
      ->check(CLI::Range(1, 1024));
}

void AddNoProgressFlag(CLI::App* app, bool* quiet) {
  app->add_flag("--no-progress", *quiet, "Do not draw the progress line");
}

}  // namespace mm::cli
