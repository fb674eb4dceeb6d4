// The whole-body controller (controller.h) from Python: build it from a scenario's controller
// section, feed it a ControllerInput each control period, read u and the QP's diagnostics.
#include <memory>
#include <string>

#include "bindings.h"
#include "mm/control/controller.h"
#include "mm/control/robot_model.h"
#include "mm/scenario/run_configs.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/world.h"

namespace mm::python {
namespace {

using control::ControllerInput;
using control::ControllerOutput;

// The controller refers to nothing outside itself (it copies the model), so a plain holder.
class Controller {
 public:
  Controller(const control::RobotModel& model, const scenario::Scenario& s)
      : controller_(model, scenario::DeriveRunConfigs(s).controller) {
    if (s.controller.arm_avoidance.enabled) {
      // The arm's dampers need the scene's solids, which only the scenario run provides.
      throw py::value_error("mmsim.Controller: controller.arm_avoidance is not supported from "
                            "Python yet; run the scenario with mmsim.run");
    }
  }
  ControllerOutput Update(const ControllerInput& input) {
    py::gil_scoped_release release;
    return controller_.Update(input);
  }
  void Reset() { controller_.Reset(); }
  double dt() const { return controller_.config().dt; }

 private:
  control::WholeBodyController controller_;
};

// Array attributes with checked setters: a wrong shape is a ValueError, not a TypeError.
template <int N, typename Get>
auto Setter(const char* name, Get get) {
  return [name, get](ControllerInput& in, py::handle v) { get(in) = ToVector(v, name, N); };
}

ControllerInput FromMeasurement(const sim::Measurement& m, const Reference& ref) {
  ControllerInput in;  // as the scenario's Experiment fills it (experiment.cc, Tick)
  in.t = ref.t;
  in.stamp.base = m.t;
  in.stamp.joints = m.t;
  in.stamp.wrench = m.t_ft;
  in.q = m.q;
  in.w_ee = m.w_ee;
  in.desired = ref.sample.pose;
  in.V_d = ref.sample.twist;
  in.w_d = ref.w_d;
  return in;
}

}  // namespace

void BindController(py::module_& m) {
  py::class_<ControllerInput>(m, "ControllerInput",
                              "One control period's input: measurements and the reference. "
                              "Obstacles are not settable from Python yet.")
      .def(py::init<>())
      .def_static("from_measurement", &FromMeasurement, py::arg("measurement"),
                  py::arg("reference"),
                  "The input the scenario runner builds from World.measure() and "
                  "World.reference() (stamps from the measurement).")
      .def_readwrite("t", &ControllerInput::t, "s, the controller's clock")
      .def_property("q", [](const ControllerInput& in) { return in.q; },
                    Setter<9>("q", [](ControllerInput& in) -> auto& { return in.q; }),
                    "(9,) [x_b, y_b, theta_b, q_arm] m, rad")
      .def_property("w_ee", [](const ControllerInput& in) { return in.w_ee; },
                    Setter<6>("w_ee", [](ControllerInput& in) -> auto& { return in.w_ee; }),
                    "(6,) measured wrench, world frame")
      .def_property("V_d", [](const ControllerInput& in) { return in.V_d; },
                    Setter<6>("V_d", [](ControllerInput& in) -> auto& { return in.V_d; }),
                    "(6,) feed-forward twist [v; omega], world frame")
      .def_property("w_d", [](const ControllerInput& in) { return in.w_d; },
                    Setter<6>("w_d", [](ControllerInput& in) -> auto& { return in.w_d; }),
                    "(6,) desired wrench")
      .def_property("desired_p", [](const ControllerInput& in) { return in.desired.p; },
                    Setter<3>("desired_p", [](ControllerInput& in) -> auto& { return in.desired.p; }),
                    "(3,) desired EE position, world frame")
      .def_property(
          "desired_quat", [](const ControllerInput& in) { return Wxyz(in.desired.q); },
          [](ControllerInput& in, py::handle v) { in.desired.q = ToQuaternion(v, "desired_quat"); },
          "(4,) desired EE orientation [w, x, y, z]")
      .def_property(
          "stamps",
          [](const ControllerInput& in) {
            return py::make_tuple(in.stamp.base, in.stamp.joints, in.stamp.wrench,
                                  in.stamp.obstacles);
          },
          [](ControllerInput& in, py::handle v) {
            const Eigen::VectorXd s = ToVector(v, "stamps", 4);
            in.stamp = {s[0], s[1], s[2], s[3]};
          },
          "(base, joints, wrench, obstacles) s: when each measurement was taken; the watchdog "
          "holds stale ones against t");

  py::class_<ControllerOutput>(m, "ControllerOutput", "u and the diagnostics of one Update.")
      .def_readonly("u", &ControllerOutput::u, "(9,) base (vx, vy, wz) in the base frame, arm rates")
      .def_readonly("V_ref", &ControllerOutput::V_ref, "(6,) the reference twist of (4)")
      .def_readonly("pose_error", &ControllerOutput::pose_error, "(6,) dP of (5)")
      .def_readonly("manipulability", &ControllerOutput::manipulability)
      .def_property_readonly("qp_status", [](const ControllerOutput& o) {
        return std::string(ToString(o.qp1_status)); }, "QP (4)'s status")
      .def_readonly("qp_iterations", &ControllerOutput::qp1_iterations)
      .def_readonly("qp2_solved", &ControllerOutput::qp2_solved)
      .def_property_readonly("qp2_status", [](const ControllerOutput& o) {
        return std::string(ToString(o.qp2_status)); })
      .def_readonly("qp2_iterations", &ControllerOutput::qp2_iterations)
      .def_readonly("num_active", &ControllerOutput::num_active)
      .def_property_readonly("fallback", [](const ControllerOutput& o) {
        return std::string(ToString(o.fallback)); }, "'none' or the safe command used")
      .def_readonly("input_faults", &ControllerOutput::input_faults)
      .def_readonly("solve_time_s", &ControllerOutput::solve_time_s);

  py::class_<Controller>(m, "Controller",
                         "The whole-body controller configured by a scenario's controller "
                         "section (the scenario's task, weights, limits, control period).")
      .def(py::init<const control::RobotModel&, const scenario::Scenario&>(), py::arg("model"),
           py::arg("scenario"))
      .def(py::init([](const scenario::Scenario& s) {
             return std::make_unique<Controller>(control::RobotModel::FromUrdfFile(
                                   control::RobotModel::DefaultUrdfPath(),
                                   control::RobotModel::kDefaultEeFrame),
                               s);
           }),
           py::arg("scenario"))
      .def("update", &Controller::Update, py::arg("input"),
           "One control period: the ControllerOutput (u, QP status, fallback, iterations).")
      .def("reset", &Controller::Reset)
      .def_property_readonly("dt", &Controller::dt, "s, the control period");
}

}  // namespace mm::python
