// What the sim applies on a tick whose answer did not come, as the robot's drivers would: the
// last command is held for `hold_s` (the Ridgeback's cmd_vel_timeout, 0.25 s: FACTS §2,
// ridgeback_control/config/control.yaml), then the commands go to zero and the actuation's
// acceleration limits brake the base and the arm to rest. (The UR driver's velocity controller
// has no timeout at all, FACTS-wave3 W3.4: the sim's arm brakes with the base, the safe choice
// a bridge on the robot must make too.) No ROS here: a plain state machine, unit-tested.
#pragma once

#include <limits>

#include "mm/control/controller.h"

namespace mm::ros {

class CommandHold {
 public:
  /// hold_s >= 0: how long the last answer is held (s). Throws std::invalid_argument else.
  explicit CommandHold(double hold_s);

  /// The command for the tick at t (s). answer: the latest answer received (null: none yet);
  /// on_time: it is this tick's; fresh: it came since the last tick (on time or late: either
  /// restarts a driver's timeout). Missing ticks hold it, then brake (u = 0).
  const control::ControllerOutput& Next(double t, const control::ControllerOutput* answer,
                                        bool on_time, bool fresh);

  long missing() const { return missing_; }  ///< ticks without their answer
  long held() const { return held_; }        ///< of those, ticks that held the last answer
  long braked() const { return braked_; }    ///< of those, ticks that commanded zero
  /// s: the first tick that braked, or NaN.
  double brake_start_s() const { return brake_start_s_; }

 private:
  double hold_s_;
  double last_fresh_t_ = -std::numeric_limits<double>::infinity();
  control::ControllerOutput applied_;
  long missing_ = 0, held_ = 0, braked_ = 0;
  double brake_start_s_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace mm::ros
