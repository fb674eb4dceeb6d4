// The exit codes of mmsim and the one error type that maps to "bad command line" (internal to
// the mmsim executable). main() is the one place that turns exceptions into these codes.
#pragma once

#include <stdexcept>

namespace mm::cli {

constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;  ///< a run threw (model, output folder, ...)
constexpr int kExitUsage = 2;      ///< bad command line, scenario file or reproduce plan
// 130 / 143 (128 + SIGINT / SIGTERM): interrupted; see interrupt.h.

/// A command-line mistake found only after parsing (e.g. a --camera the model does not have):
/// main() reports it with exit code 2, like CLI11's own errors.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mm::cli
