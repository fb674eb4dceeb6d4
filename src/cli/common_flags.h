// Flags that several subcommands take with the same meaning: --set, --jobs, --no-progress.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace mm::cli {

/// --set,-s key.path=value (repeatable); `scope` ends the help, e.g. " (every run)".
void AddSetOption(CLI::App* app, std::vector<std::string>* overrides, const std::string& scope);

/// --jobs,-j N in 1..1024; `jobs` stays 0 (the hardware's cores) when not given.
void AddJobsOption(CLI::App* app, int* jobs);

/// --no-progress: sets `*quiet`.
void AddNoProgressFlag(CLI::App* app, bool* quiet);

}  // namespace mm::cli
