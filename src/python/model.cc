// The robot model and its kinematics: EE pose, the 6 x n_q world-frame Jacobian (2), the input
// map B (1), the manipulability index (9) and its analytic gradient, at the robot's sizes.
#include <array>
#include <string>

#include "bindings.h"
#include "mm/control/kinematics.h"
#include "mm/control/manipulability.h"
#include "mm/control/robot_model.h"
#include "mm/scenario/robot/robot_file.h"

namespace mm::python {
namespace {

using control::RobotModel;

// The controller's model of models/robots/<name>/: the base type, the URDF, the arm's mount
// link and the EE frame its robot file names (the file checked as `mmsim robots` does).
RobotModel FromRobot(const std::string& name) {
  return RobotModel::FromDescription(scenario::ControllerDescription(scenario::LoadRobot(name)));
}

control::KinematicsData Kinematics(const RobotModel& model, py::handle q) {
  control::KinematicsData kin;
  const control::VectorNd q_n = ToVector(q, "q", model.n_q());
  control::ComputeKinematics(model, q_n, &kin);
  return kin;
}

void BindRobotModel(py::module_& m) {
  py::class_<RobotModel>(m, "RobotModel",
                         "The controller's immutable robot model, built from a URDF: the base's "
                         "coordinates (x, y, yaw; none for a fixed base) then the arm's joints.")
      .def_static("from_urdf", &RobotModel::FromUrdfFile, py::arg("path"),
                  py::arg("ee_frame") = RobotModel::kDefaultEeFrame)
      .def_static("from_urdf_string", &RobotModel::FromUrdfString, py::arg("urdf_xml"),
                  py::arg("ee_frame") = RobotModel::kDefaultEeFrame,
                  py::arg("source_name") = "<urdf string>")
      .def_static("from_robot", &FromRobot, py::arg("name"),
                  "A shipped robot (models/robots/<name>/, `mmsim robots` lists them) from its "
                  "robot file; its arrays are (n_q,) and (n_u,). An unknown name or a bad file "
                  "raises ScenarioError.")
      .def_static(
          "default",
          [] { return RobotModel::FromUrdfFile(RobotModel::DefaultUrdfPath(),
                                               RobotModel::kDefaultEeFrame); },
          "The UR10 on Ridgeback of models/ (the one the scenarios use).")
      .def_property_readonly("ee_frame", &RobotModel::ee_frame)
      .def_property_readonly("n_q", &RobotModel::n_q, "entries of q")
      .def_property_readonly("n_u", &RobotModel::n_u, "entries of u")
      .def_property_readonly("n_arm", &RobotModel::n_arm, "arm joints")
      .def_property_readonly("source", &RobotModel::source)
      .def_property_readonly("joint_names",
                             [](const RobotModel& model) {
                               std::vector<std::string> names;
                               for (const auto& j : model.joints()) names.push_back(j.name);
                               return names;
                             })
      .def_property_readonly("lower_limits", [](const RobotModel& model) {
        return Eigen::VectorXd(model.lower_limits()); }, "(n_q,)")
      .def_property_readonly("upper_limits", [](const RobotModel& model) {
        return Eigen::VectorXd(model.upper_limits()); }, "(n_q,)");
}

}  // namespace

void BindModel(py::module_& m) {
  BindRobotModel(m);

  m.def(
      "ee_pose",
      [](const RobotModel& model, py::handle q) {
        const control::KinematicsData kin = Kinematics(model, q);
        return py::make_tuple(Eigen::Vector3d(kin.X_WE.p), Wxyz(kin.X_WE.q));
      },
      py::arg("model"), py::arg("q"),
      "EE pose at q (n_q,): (p (3,) m in the world, quaternion (4,) [w, x, y, z]).");
  m.def(
      "jacobian",
      [](const RobotModel& model, py::handle q) {
        return Eigen::MatrixXd(Kinematics(model, q).J_WE);
      },
      py::arg("model"), py::arg("q"),
      "The (6, n_q) world-frame geometric Jacobian: [v; omega] = J qdot, v at the EE point.");
  m.def(
      "input_map",
      [](double yaw) {
        static const RobotModel model =
            RobotModel::FromDescription(control::DefaultRobotDescription());
        return Eigen::MatrixXd(control::InputMap(model, yaw));
      },
      py::arg("base_yaw"), "B (9, 9) of (1) for the default robot (the UR10 on the omni base).");
  m.def(
      "input_map",
      [](const RobotModel& model, double yaw) {
        return Eigen::MatrixXd(control::InputMap(model, yaw));
      },
      py::arg("model"), py::arg("base_yaw"),
      "B (n_q, n_u) of (1): qdot = B u, base inputs in the base frame ((vx, vy, wz) omni, "
      "(v, omega) diff drive).");
  m.def(
      "manipulability",
      [](const RobotModel& model, py::handle q) {
        return control::ManipulabilityIndex(Kinematics(model, q).J_WE, model.n_arm());
      },
      py::arg("model"), py::arg("q"), "m(q) = sqrt(det(J_a J_a')) of (9), arm block only.");
  m.def(
      "manipulability_gradient",
      [](const RobotModel& model, py::handle q) {
        const control::KinematicsData kin = Kinematics(model, q);
        std::array<control::Matrix6Nd, control::kMaxDofs> dJ;
        control::ComputeJacobianDerivatives(model, kin, &dJ);
        control::VectorNd grad;
        const double value = control::ManipulabilityGradient(kin.J_WE, model.n_arm(), dJ, &grad);
        return py::make_tuple(value, Eigen::VectorXd(grad));
      },
      py::arg("model"), py::arg("q"), "(m, dm/dq (n_q,)) at q (n_q,), analytic.");
}

}  // namespace mm::python
