// The video flags that run, suite and reproduce share (--fps, --size, --camera, --quality), and
// their checks: a bad value is a UsageError (exit 2) found before anything runs.
#pragma once

#include <string>

#include "mm/scenario/scenario.h"
#include "mm/sim/render_quality.h"
#include "video_observer.h"

namespace CLI {
class App;
}  // namespace CLI

namespace mm::cli {

class VideoFlags {
 public:
  /// Adds --fps, --quality (default `default_quality`), --size ("WIDTHxHEIGHT", default the
  /// quality's) and --camera to `app`; the flags write into this object, which must outlive
  /// the parse.
  void Register(CLI::App* app, sim::RenderQuality default_quality);
  /// The options as parsed (path empty): the quality's renderer settings, its size unless
  /// --size gives one. Throws UsageError for a bad --size or --quality.
  VideoOptions Options() const;

 private:
  double fps_ = 30.0;
  std::string quality_;
  std::string size_;  // empty: the quality's
  std::string camera_ = "follow";
};

/// An unknown --camera is a UsageError naming the choices, found before anything is written.
void CheckCameraOrThrowUsage(const std::string& camera, const scenario::Scenario& s);

}  // namespace mm::cli
