// `mmsim view --replay RUN_DIR`: a finished run played from its files, scenario.yaml and
// states.bin (outputs.states: true), with no simulation: play, pause, step and seek (keys,
// a click on the time bar, a script's `seek T`), the speed, the same overlays, panel and
// plots as the live window. At the same time and camera the picture is the live run's (the
// trails excepted: the live window adds to them once a frame, the replay once a tick).
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "view/viewer.h"

namespace mm::view {

class Replay {
 public:
  /// Reads the run (throws std::runtime_error naming the file) and opens the window
  /// (NoDisplayError without a display).
  Replay(const std::string& run_dir, ViewOptions options);
  ~Replay();
  Replay(const Replay&) = delete;
  Replay& operator=(const Replay&) = delete;

  /// Plays until the window is closed (as Viewer::Run). Returns the tick on screen.
  long Run(const std::atomic<bool>* stop);

 private:
  struct Loop;
  std::unique_ptr<Loop> loop_;
};

}  // namespace mm::view
