// The robot model and its kinematics: EE pose, the 6x9 world-frame Jacobian (2), the input map
// B (1), the manipulability index (9) and its analytic gradient.
#include <array>
#include <string>

#include "bindings.h"
#include "mm/control/kinematics.h"
#include "mm/control/manipulability.h"
#include "mm/control/robot_model.h"

namespace mm::python {
namespace {

using control::RobotModel;

control::KinematicsData Kinematics(const RobotModel& model, py::handle q) {
  control::KinematicsData kin;
  const control::Vector9d q9 = ToVector(q, "q", control::kNumJoints);
  control::ComputeKinematics(model, q9, &kin);
  return kin;
}

}  // namespace

void BindModel(py::module_& m) {
  py::class_<RobotModel>(m, "RobotModel",
                         "The controller's immutable robot model, built from a URDF: planar base "
                         "(x, y, yaw) then the six arm joints.")
      .def_static("from_urdf", &RobotModel::FromUrdfFile, py::arg("path"),
                  py::arg("ee_frame") = RobotModel::kDefaultEeFrame)
      .def_static("from_urdf_string", &RobotModel::FromUrdfString, py::arg("urdf_xml"),
                  py::arg("ee_frame") = RobotModel::kDefaultEeFrame,
                  py::arg("source_name") = "<urdf string>")
      .def_static(
          "default",
          [] { return RobotModel::FromUrdfFile(RobotModel::DefaultUrdfPath(),
                                               RobotModel::kDefaultEeFrame); },
          "The UR10 on Ridgeback of models/ (the one the scenarios use).")
      .def_property_readonly("ee_frame", &RobotModel::ee_frame)
      .def_property_readonly("source", &RobotModel::source)
      .def_property_readonly("joint_names",
                             [](const RobotModel& model) {
                               std::vector<std::string> names;
                               for (const auto& j : model.joints()) names.push_back(j.name);
                               return names;
                             })
      .def_property_readonly("lower_limits", [](const RobotModel& model) {
        return Eigen::VectorXd(model.lower_limits()); }, "(9,)")
      .def_property_readonly("upper_limits", [](const RobotModel& model) {
        return Eigen::VectorXd(model.upper_limits()); }, "(9,)");

  m.def(
      "ee_pose",
      [](const RobotModel& model, py::handle q) {
        const control::KinematicsData kin = Kinematics(model, q);
        return py::make_tuple(Eigen::Vector3d(kin.X_WE.p), Wxyz(kin.X_WE.q));
      },
      py::arg("model"), py::arg("q"),
      "EE pose at q (9,): (p (3,) m in the world, quaternion (4,) [w, x, y, z]).");
  m.def(
      "jacobian",
      [](const RobotModel& model, py::handle q) {
        return Eigen::MatrixXd(Kinematics(model, q).J_WE);
      },
      py::arg("model"), py::arg("q"),
      "The (6, 9) world-frame geometric Jacobian: [v; omega] = J qdot, v at the EE point.");
  m.def(
      "input_map",
      [](double yaw) { return Eigen::MatrixXd(control::InputMap(yaw)); }, py::arg("base_yaw"),
      "B (9, 9) of (1): qdot = B u, base inputs (vx, vy, wz) in the base frame.");
  m.def(
      "manipulability",
      [](const RobotModel& model, py::handle q) {
        return control::ManipulabilityIndex(Kinematics(model, q).J_WE);
      },
      py::arg("model"), py::arg("q"), "m(q) = sqrt(det(J_a J_a')) of (9), arm block only.");
  m.def(
      "manipulability_gradient",
      [](const RobotModel& model, py::handle q) {
        const control::KinematicsData kin = Kinematics(model, q);
        std::array<control::Matrix69d, control::kNumJoints> dJ;
        control::ComputeJacobianDerivatives(model, kin, &dJ);
        control::Vector9d grad;
        const double value = control::ManipulabilityGradient(kin.J_WE, dJ, &grad);
        return py::make_tuple(value, Eigen::VectorXd(grad));
      },
      py::arg("model"), py::arg("q"), "(m, dm/dq (9,)) at q (9,), analytic.");
}

}  // namespace mm::python
