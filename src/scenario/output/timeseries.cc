#include "mm/scenario/output/timeseries.h"

#include <initializer_list>
#include <utility>

namespace mm::scenario {
namespace {

using Getter = double (*)(const TickRecord&, int);

// Status codes in the CSV: the enums' values (0 = optimal / none).
double Code(control::QpStatus s) { return static_cast<double>(static_cast<int>(s)); }
double Code(control::Fallback f) { return static_cast<double>(static_cast<int>(f)); }

// Component i of a pose as logged: x, y, z (m), then the quaternion w, x, y, z.
double PoseComponent(const control::Pose& pose, int i) {
  switch (i) {
    case 3:
      return pose.q.w();
    case 4:
      return pose.q.x();
    case 5:
      return pose.q.y();
    case 6:
      return pose.q.z();
    default:
      return pose.p[i];
  }
}

class Registry {
 public:
  void Add(std::string name, Getter get, int i = 0, ColumnKind kind = ColumnKind::kReal) {
    columns_.push_back(TimeseriesColumn{std::move(name), get, i, kind});
  }
  // One column per name, the name's index passed to the getter.
  void AddEach(std::initializer_list<const char*> names, Getter get,
               ColumnKind kind = ColumnKind::kReal) {
    int i = 0;
    for (const char* name : names) Add(name, get, i++, kind);
  }
  std::vector<TimeseriesColumn> Take() { return std::move(columns_); }

 private:
  std::vector<TimeseriesColumn> columns_;
};

constexpr ColumnKind kInt = ColumnKind::kInteger;

void AddRobotColumns(Registry* r) {
  r->Add(
      "t_s", [](const TickRecord& k, int) { return k.t; }, 0, ColumnKind::kTime);
  r->AddEach({"q_base_x_m", "q_base_y_m", "q_base_yaw_rad", "q_pan_rad", "q_lift_rad",
              "q_elbow_rad", "q_wrist1_rad", "q_wrist2_rad", "q_wrist3_rad"},
             [](const TickRecord& k, int i) { return k.q[i]; });
  r->AddEach({"u_base_vx_mps", "u_base_vy_mps", "u_base_wz_radps", "u_pan_radps", "u_lift_radps",
              "u_elbow_radps", "u_wrist1_radps", "u_wrist2_radps", "u_wrist3_radps"},
             [](const TickRecord& k, int i) { return k.output->u[i]; });
  r->AddEach({"ee_des_x_m", "ee_des_y_m", "ee_des_z_m", "ee_des_qw", "ee_des_qx", "ee_des_qy",
              "ee_des_qz"},
             [](const TickRecord& k, int i) { return PoseComponent(k.ee_desired, i); });
  r->AddEach({"ee_x_m", "ee_y_m", "ee_z_m", "ee_qw", "ee_qx", "ee_qy", "ee_qz"},
             [](const TickRecord& k, int i) { return PoseComponent(k.ee, i); });
  r->Add("ee_pos_err_m", [](const TickRecord& k, int) { return k.pos_err_m; });
  r->Add("ee_ori_err_rad", [](const TickRecord& k, int) { return k.ori_err_rad; });
  r->AddEach({"fx_N", "fy_N", "fz_N"}, [](const TickRecord& k, int i) { return k.w_measured[i]; });
}

void AddControllerColumns(Registry* r) {
  using Out = control::ControllerOutput;
  r->Add("manipulability", [](const TickRecord& k, int) { return k.output->manipulability; });
  r->Add(
      "qp1_status", [](const TickRecord& k, int) { return Code(k.output->qp1_status); }, 0, kInt);
  r->Add(
      "qp1_iterations", [](const TickRecord& k, int) { return 1.0 * k.output->qp1_iterations; }, 0,
      kInt);
  // -1: the Constraint form did not run this tick.
  r->Add(
      "qp2_status",
      [](const TickRecord& k, int) {
        const Out& o = *k.output;
        return o.qp2_solved ? Code(o.qp2_status) : -1.0;
      },
      0, kInt);
  r->Add(
      "qp2_iterations", [](const TickRecord& k, int) { return 1.0 * k.output->qp2_iterations; }, 0,
      kInt);
  r->Add(
      "active_constraints", [](const TickRecord& k, int) { return 1.0 * k.output->num_active; }, 0,
      kInt);
  r->Add(
      "obstacle_rows", [](const TickRecord& k, int) { return 1.0 * k.output->num_obstacle_rows; },
      0, kInt);
  r->Add(
      "fallback", [](const TickRecord& k, int) { return Code(k.output->fallback); }, 0, kInt);
}

// Pressing forces (N, > 0 down): desired, and the true contact normal force on the table.
void AddTableColumns(Registry* r) {
  r->Add("fd_press_N", [](const TickRecord& k, int) { return k.f_desired_N; });
  r->Add("f_table_true_N", [](const TickRecord& k, int) { return k.f_table_N; });
}

void AddBarrelColumns(Registry* r) {
  r->AddEach({"barrel_x_m", "barrel_y_m"},
             [](const TickRecord& k, int i) { return k.barrel.p[i]; });
  r->Add("barrel_yaw_rad", [](const TickRecord& k, int) { return k.barrel_yaw_rad; });
  r->Add("f_barrel_true_N", [](const TickRecord& k, int) { return k.f_barrel_N; });
  r->Add(
      "push_contact", [](const TickRecord& k, int) { return k.push_contact ? 1.0 : 0.0; }, 0, kInt);
  r->AddEach({"n_push_x", "n_push_y"}, [](const TickRecord& k, int i) { return k.n_push[i]; });
  r->Add(
      "perturbation_on", [](const TickRecord& k, int) { return k.perturbation_on ? 1.0 : 0.0; }, 0,
      kInt);
}

// Obstacle posts: the ground-truth clearance of the base circle to the nearest post and how
// many obstacles the controller was given (from the lidar) this tick.
void AddObstacleColumns(Registry* r) {
  r->Add("clearance_m", [](const TickRecord& k, int) { return k.clearance_m; });
  r->Add(
      "obstacles_seen", [](const TickRecord& k, int) { return 1.0 * k.obstacles_seen; }, 0, kInt);
}

void AddHumanColumns(Registry* r) {
  r->AddEach({"human_fx_N", "human_fy_N", "human_fz_N"},
             [](const TickRecord& k, int i) { return k.f_human_N[i]; });
  r->AddEach({"leader_x_m", "leader_y_m", "leader_z_m"},
             [](const TickRecord& k, int i) { return k.leader_m[i]; });
}

// Injected faults: which of the scenario's faults act (bit i: faults[i]) and what the
// controller's watchdog found (bits of control::InputFault).
void AddFaultColumns(Registry* r) {
  r->Add(
      "fault_active", [](const TickRecord& k, int) { return static_cast<double>(k.fault_active); },
      0, kInt);
  r->Add(
      "input_faults", [](const TickRecord& k, int) { return 1.0 * k.output->input_faults; }, 0,
      kInt);
}

std::vector<std::string> NamesOf(const std::vector<TimeseriesColumn>& columns) {
  std::vector<std::string> names;
  names.reserve(columns.size());
  for (const TimeseriesColumn& c : columns) names.push_back(c.name);
  return names;
}

}  // namespace

std::vector<TimeseriesColumn> TimeseriesColumns(const RunParts& parts) {
  Registry r;
  AddRobotColumns(&r);
  AddControllerColumns(&r);
  if (parts.table) AddTableColumns(&r);
  if (parts.barrel) AddBarrelColumns(&r);
  if (parts.posts) AddObstacleColumns(&r);
  if (parts.human) AddHumanColumns(&r);
  if (parts.faults) AddFaultColumns(&r);
  return r.Take();
}

std::vector<TimeseriesColumn> TimingColumns() {
  Registry r;
  r.Add(
      "t_s", [](const TickRecord& k, int) { return k.t; }, 0, ColumnKind::kTime);
  r.Add("solve_time_us", [](const TickRecord& k, int) { return 1e6 * k.output->solve_time_s; });
  return r.Take();
}

Timeseries::Timeseries(std::string path, std::vector<TimeseriesColumn> columns)
    : columns_(std::move(columns)),
      row_(columns_.size()),
      writer_(std::move(path), NamesOf(columns_)) {}

void Timeseries::Append(const TickRecord& tick) {
  for (std::size_t c = 0; c < columns_.size(); ++c) row_[c] = columns_[c].get(tick, columns_[c].i);
  writer_.AppendRow(row_.data(), row_.size());
}

}  // namespace mm::scenario
