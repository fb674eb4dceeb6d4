// Dimensions of the mobile manipulator, shared by every layer: the generalized coordinates
// q = [x_b, y_b, theta_b, q_arm] and the inputs u = [vx, vy, wz, u_arm] both have kNumJoints
// entries, the planar base first.
#pragma once

namespace mm::control {

inline constexpr int kNumBaseJoints = 3;  // x_b, y_b, theta_b (inputs: vx, vy, wz)
inline constexpr int kNumArmJoints = 6;   // the UR10's six revolute joints
inline constexpr int kNumJoints = kNumBaseJoints + kNumArmJoints;

}  // namespace mm::control
