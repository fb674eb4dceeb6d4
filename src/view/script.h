// `mmsim view --script FILE`: timed input for tests and demos. One event a line,
//   TIME ACTION [ARGUMENT]      # comment
// TIME is simulated seconds, or `end` (when the run has reached its duration). An event fires
// once the run's time is at or past TIME and the events before it have fired; the events at
// the time of the last one fired follow it in order, also while paused and after a reload
// took the run back to t = 0. Actions:
//   pause | resume              stop or restart simulated time
//   step N                      take N control ticks (N >= 1), then stay paused
//   speed S                     1/8 .. 8 or max (speed.h)
//   screenshot PATH             save what the window shows as a PNG
//   reload                      read the scenario file again and restart (as F5)
//   report                      print "view: t=... tick=... window=WxH" on stdout
//   wait S                      let S wall seconds pass (the window keeps drawing)
//   overlay NAME                switch an overlay (layers.h) or `plots` on or off, as its key
//   seek T                      a replay: show the state at T simulated seconds (live: nothing)
//   drag X Y Z over S           move the EE target to (X, Y, Z) (m, world) in S simulated
//                               seconds, then hold it there (teleop.h)
//   quit                        close the window
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace mm::view {

struct ScriptEvent {
  enum class Action {
    kPause, kResume, kStep, kSpeed, kScreenshot, kReport, kReload, kWait, kQuit, kOverlay,
    kDrag, kSeek
  };
  double t_s = 0.0;  ///< +inf for `end`
  Action action = Action::kPause;
  long count = 0;        ///< kStep: ticks
  double seconds = 0.0;  ///< kWait: wall seconds; kDrag, kSeek: simulated seconds
  double point[3] = {0.0, 0.0, 0.0};  ///< kDrag: where to, m, world
  std::string text;      ///< kScreenshot: the path; kSpeed: the speed; kOverlay: the name
  int line = 0;          ///< in the file, for messages
};

/// Parses a script's text; `source` names it in errors. Throws std::invalid_argument
/// "FILE:LINE: ..." naming what was expected. Events must be in non-decreasing time.
std::vector<ScriptEvent> ParseScript(const std::string& text, const std::string& source);

/// Reads and parses a script file (a missing file is an std::invalid_argument naming it).
std::vector<ScriptEvent> LoadScript(const std::string& path);

constexpr double kAtEnd = std::numeric_limits<double>::infinity();

}  // namespace mm::view
