#include "ros/controller_status.h"

#include <vector>

namespace mm::ros {
namespace {

// One list for both directions (Out is const for packing), so that the packing and the
// unpacking cannot disagree about the order.
template <typename Out, typename Visit>
void VisitFields(Out& out, Visit& visit) {
  visit.Flag(out.qp1_solved);
  visit.Number(out.qp1_status);
  visit.Number(out.qp1_iterations);
  visit.Flag(out.qp2_solved);
  visit.Number(out.qp2_status);
  visit.Number(out.qp2_iterations);
  visit.Number(out.num_active);
  visit.Number(out.num_obstacle_rows);
  visit.Number(out.joint_dampers_active);
  visit.Number(out.fallback);
  visit.Number(out.input_faults);
  visit.Number(out.solve_time_s);
  visit.Number(out.num_arm_rows);
  visit.Number(out.min_arm_distance_m);
  visit.Flag(out.push_contact);
  visit.Number(out.n_push[0]);
  visit.Number(out.n_push[1]);
  visit.Number(out.manipulability);
  for (int i = 0; i < 6; ++i) visit.Number(out.V_ref[i]);
  for (int i = 0; i < 6; ++i) visit.Number(out.pose_error[i]);
  for (int i = 0; i < 3; ++i) visit.Number(out.X_WE.p[i]);
  visit.Number(out.X_WE.q.w());
  visit.Number(out.X_WE.q.x());
  visit.Number(out.X_WE.q.y());
  visit.Number(out.X_WE.q.z());
}

// Enums and integers go as their int value: exact in a double.
template <typename T>
double ToDouble(T v) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<double>(static_cast<int>(v));
  } else {
    return static_cast<double>(v);
  }
}

template <typename T>
T FromDouble(double v) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<T>(static_cast<int>(v));
  } else {
    return static_cast<T>(v);
  }
}

struct Packer {
  std::vector<double>* data;
  void Flag(bool v) { data->push_back(v ? 1.0 : 0.0); }
  template <typename T>
  void Number(const T& v) {
    data->push_back(ToDouble(v));
  }
};

// A short message (another controller's [t]) leaves the defaults.
struct Unpacker {
  const std::vector<double>& data;
  std::size_t next = 1;
  void Flag(bool& v) {
    if (next < data.size()) v = data[next++] != 0.0;
  }
  template <typename T>
  void Number(T& v) {
    if (next < data.size()) v = FromDouble<T>(data[next++]);
  }
};

}  // namespace

void PackStatus(double t, const control::ControllerOutput& out, std_msgs::Float64MultiArray* msg) {
  if (msg->layout.dim.empty()) {
    msg->layout.dim.resize(1);
    msg->layout.dim[0].label = kStatusLayout;
  }
  msg->data.clear();
  msg->data.reserve(kStatusFields);
  msg->data.push_back(t);
  Packer pack{&msg->data};
  VisitFields(out, pack);
  msg->layout.dim[0].size = static_cast<uint32_t>(msg->data.size());
  msg->layout.dim[0].stride = msg->layout.dim[0].size;
}

bool UnpackStatus(const std_msgs::Float64MultiArray& msg, double* t,
                  control::ControllerOutput* out) {
  if (msg.data.empty()) return false;
  *t = msg.data[0];
  const control::Vector9d u = out->u;
  *out = control::ControllerOutput{};
  out->u = u;
  Unpacker unpack{msg.data};
  VisitFields(*out, unpack);
  return true;
}

}  // namespace mm::ros
