// The video flags that run, suite and reproduce share (--fps, --size, --camera), and their
// checks: a bad value is a UsageError (exit 2) found before anything runs.
#pragma once

#include <string>

#include "mm/scenario/scenario.h"
#include "video_observer.h"

namespace CLI {
class App;
}  // namespace CLI

namespace mm::cli {

class VideoFlags {
 public:
  /// Adds --fps, --size (default `default_size`, "WIDTHxHEIGHT") and --camera to `app`; the
  /// flags write into this object, which must outlive the parse.
  void Register(CLI::App* app, const std::string& default_size);
  /// The options as parsed (path empty). Throws UsageError for a bad --size.
  VideoOptions Options() const;

 private:
  double fps_ = 30.0;
  std::string size_;
  std::string camera_ = "follow";
};

/// An unknown --camera is a UsageError naming the choices, found before anything is written.
void CheckCameraOrThrowUsage(const std::string& camera, const scenario::Scenario& s);

}  // namespace mm::cli
