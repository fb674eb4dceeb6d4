// The controller's tick stamp and diagnostics on one std_msgs/Float64MultiArray
// (topics.h: kStatusTopic). Twist and Float64MultiArray have no header, so the lock-step
// stamp travels here: element 0 is the time t (s, the exact double of the tick) the commands
// answer. The rest is mm::control's ControllerOutput (QP statuses, manipulability, ...) so that
// the sim scores a ROS controller with the metrics of `mmsim run`. Another controller may send
// [t] alone: its diagnostics then read as "no QP ran" (fallback none).
#pragma once

#include <std_msgs/Float64MultiArray.h>

#include "mm/control/controller.h"

namespace mm::ros {

/// Values after t, in this order (layout.dim[0].label names the version).
inline constexpr int kStatusFields = 1 + 37;
inline constexpr const char* kStatusLayout = "mmsim_controller_status_v1";

/// `msg` keeps its buffer between calls (no allocation after the first).
void PackStatus(double t, const control::ControllerOutput& out, std_msgs::Float64MultiArray* msg);

/// The stamp t and the diagnostics (u is left as it is: it comes on the command topics).
/// False for an empty message; a message of [t] alone gives the defaults.
bool UnpackStatus(const std_msgs::Float64MultiArray& msg, double* t,
                  control::ControllerOutput* out);

}  // namespace mm::ros
