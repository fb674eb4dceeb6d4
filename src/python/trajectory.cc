// The reference trajectories of trajectory.h: desired pose, twist and acceleration at t.
#include <string>

#include "bindings.h"
#include "mm/control/kinematics.h"
#include "mm/control/robot_model.h"
#include "mm/control/trajectory.h"
#include "mm/scenario/robot/robot_runtime.h"
#include "mm/scenario/scenario.h"

namespace mm::python {
namespace {

using control::Trajectory;

Trajectory FromScenario(const scenario::Scenario& s) {
  const control::RobotModel model = scenario::ScenarioRobotModel(s);
  control::KinematicsData kin;
  control::ComputeKinematics(model, scenario::StartConfiguration(s, model.dims()), &kin);
  return Trajectory(s.task.trajectory, kin.X_WE);
}

Trajectory Make(const std::string& type, double duration_s, py::handle start_p,
                py::handle start_quat, int laps) {
  control::TrajectoryConfig config;
  try {
    config.type = control::ParseTrajectoryType(type);
  } catch (const std::exception& e) {
    throw py::value_error(std::string("type: ") + e.what());
  }
  config.duration_s = duration_s;
  config.laps = laps;
  control::Pose start;
  start.p = ToVector(start_p, "start_p", 3);
  start.q = ToQuaternion(start_quat, "start_quat");
  try {
    control::ValidateTrajectoryConfig(config);
  } catch (const std::exception& e) {
    throw py::value_error(e.what());
  }
  return Trajectory(config, start);
}

}  // namespace

void BindTrajectory(py::module_& m) {
  py::class_<Reference>(m, "Reference", "The task's reference at time t.")
      .def_readonly("t", &Reference::t, "s")
      .def_property_readonly("p", [](const Reference& r) { return Eigen::Vector3d(r.sample.pose.p); },
                             "(3,) m, desired EE position, world frame")
      .def_property_readonly("quat", [](const Reference& r) { return Wxyz(r.sample.pose.q); },
                             "(4,) desired EE orientation [w, x, y, z]")
      .def_property_readonly("twist", [](const Reference& r) { return r.sample.twist; },
                             "(6,) [v; omega] feed-forward, m/s and rad/s")
      .def_property_readonly("accel", [](const Reference& r) { return r.sample.accel; }, "(6,)")
      .def_readonly("w_d", &Reference::w_d, "(6,) desired wrench (tasks.h convention)");

  py::class_<Trajectory>(m, "Trajectory",
                         "A paper trajectory relative to a start pose (trajectory.h).")
      .def(py::init(&Make), py::arg("type"), py::arg("duration_s"), py::arg("start_p"),
           py::arg("start_quat") = Eigen::Vector4d(1.0, 0.0, 0.0, 0.0), py::arg("laps") = 1,
           "type: line, sine, figure8, square, ellipse, spiral, rotate or point, with the "
           "paper's shape parameters; start_p (3,), start_quat (4,) [w, x, y, z].")
      .def_static("from_scenario", &FromScenario, py::arg("scenario"),
                  "The scenario's task trajectory from the robot's start EE pose.")
      .def(
          "evaluate",
          [](const Trajectory& traj, double t) {
            Reference r;
            r.t = t;
            r.sample = traj.Evaluate(t);
            return r;
          },
          py::arg("t"), "The Reference at t (s); w_d is zero.")
      .def_property_readonly("type",
                             [](const Trajectory& t) { return std::string(ToString(t.config().type)); })
      .def_property_readonly("duration_s", &Trajectory::duration_s)
      .def_property_readonly("total_duration_s", &Trajectory::total_duration_s);
}

}  // namespace mm::python
