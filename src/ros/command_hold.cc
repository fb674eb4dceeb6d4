#include "ros/command_hold.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mm::ros {

CommandHold::CommandHold(double hold_s) : hold_s_(hold_s) {
  if (!(hold_s >= 0.0) || !std::isfinite(hold_s)) {
    throw std::invalid_argument("the command hold time must be finite and >= 0 s, got " +
                                std::to_string(hold_s));
  }
}

const control::ControllerOutput& CommandHold::Next(double t,
                                                   const control::ControllerOutput* answer,
                                                   bool on_time, bool fresh) {
  if (answer != nullptr && fresh) last_fresh_t_ = t;
  if (on_time && answer != nullptr) {
    applied_ = *answer;
    return applied_;
  }
  ++missing_;
  // A late answer that came in meanwhile is what the robot now follows.
  if (answer != nullptr && fresh) applied_ = *answer;
  if (answer != nullptr && t - last_fresh_t_ < hold_s_) {
    ++held_;
    return applied_;
  }
  ++braked_;
  if (std::isnan(brake_start_s_)) brake_start_s_ = t;
  applied_ = control::ControllerOutput{};  // u = 0, no QP ran
  return applied_;
}

}  // namespace mm::ros
