// The whole-body controller (controller.h) from Python: build it from a scenario's controller
// section, feed it a ControllerInput each control period, read u and the QP's diagnostics.
#include <memory>
#include <string>

#include "bindings.h"
#include "mm/control/controller.h"
#include "mm/control/robot_model.h"
#include "mm/scenario/experiment/run_configs.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/world.h"

namespace mm::python {
namespace {

using control::ControllerInput;
using control::ControllerOutput;

// Array attributes with checked setters: a wrong shape is a ValueError, not a TypeError.
template <int N, typename Get>
auto Setter(const char* name, Get get) {
  return [name, get](Input& in, py::handle v) { get(in.in) = ToVector(v, name, N); };
}

std::vector<control::CircleObstacle> ToObstacles(py::handle v) {
  const bool five = py::isinstance<py::array>(v) &&
                    py::reinterpret_borrow<py::array>(v).ndim() == 2 &&
                    py::reinterpret_borrow<py::array>(v).shape(1) == 5;
  const Eigen::MatrixXd M = ToMatrix(v, five ? "obstacles (n, 5)" : "obstacles", -1, five ? 5 : 3);
  std::vector<control::CircleObstacle> obstacles(M.rows());
  for (Eigen::Index k = 0; k < M.rows(); ++k) {
    if (!M.row(k).allFinite() || !(M(k, 2) >= 0.0)) {
      throw py::value_error("obstacles: row " + std::to_string(k) +
                            " must be finite with a radius >= 0");
    }
    obstacles[k].p_W = M.row(k).head<2>().transpose();
    obstacles[k].r = M(k, 2);
    if (five) obstacles[k].v_W = M.row(k).tail<2>().transpose();
  }
  return obstacles;
}

Input FromMeasurement(const Measurement& ms, const Reference& ref) {
  Input input;  // as the scenario's Experiment fills it (experiment.cc, Sense)
  control::ControllerInput& in = input.in;
  in.t = ref.t;
  in.stamp = ms.stamps;
  in.q = ms.m.q;
  in.w_ee = ms.m.w_ee;
  in.desired = ref.sample.pose;
  in.V_d = ref.sample.twist;
  in.w_d = ref.w_d;
  input.obstacles = ms.obstacles;
  input.solids = ms.solids;
  return input;
}

}  // namespace

py::array_t<double> ObstacleArray(const std::vector<control::CircleObstacle>& obstacles) {
  py::array_t<double> a(std::vector<py::ssize_t>{static_cast<py::ssize_t>(obstacles.size()), 5});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const control::CircleObstacle& o = obstacles[k];
    const double row[5] = {o.p_W.x(), o.p_W.y(), o.r, o.v_W.x(), o.v_W.y()};
    for (int c = 0; c < 5; ++c) w(k, c) = row[c];
  }
  return a;
}

Controller::Controller(const control::RobotModel& model, const scenario::Scenario& s)
    : controller_(model, scenario::DeriveRunConfigs(s).controller), n_q_(model.n_q()) {}

Controller::Controller(const control::RobotModel& model)
    : controller_(model, control::ControllerConfigFor(model)), n_q_(model.n_q()) {}

control::ControllerOutput Controller::Update(Input& input) {
  const control::ControllerInput& in = input.Bound();
  if (in.q.size() != n_q_) {
    throw py::value_error("input.q has " + std::to_string(in.q.size()) +
                          " entries; this controller's robot has n_q = " + std::to_string(n_q_) +
                          " (ControllerInput(model))");
  }
  py::gil_scoped_release release;
  return controller_.Update(in);
}

namespace {

void BindInput(py::module_& m) {
  py::class_<Input>(m, "ControllerInput",
                    "One control period's input: measurements, obstacles and the reference.")
      .def(py::init<>())
      .def_static("from_measurement", &FromMeasurement, py::arg("measurement"),
                  py::arg("reference"),
                  "The input the scenario runner builds from World.measure() and "
                  "World.reference(): stamps, obstacles and the arm's solids from the "
                  "measurement.")
      .def_property("t", [](const Input& in) { return in.in.t; },
                    [](Input& in, double t) { in.in.t = t; }, "s, the controller's clock")
      .def(py::init([](const control::RobotModel& model) {
             Input input;
             input.in.q.setZero(model.n_q());
             return input;
           }),
           py::arg("model"), "An input for `model`'s robot: q (n_q,) zero.")
      .def_property(
          "q", [](const Input& in) { return in.in.q; },
          [](Input& in, py::handle v) {
            in.in.q = ToVector(v, "q", static_cast<int>(in.in.q.size()));
          },
          "(n_q,) [x_b, y_b, theta_b (a moving base), q_arm] m, rad; n_q is the robot's "
          "(ControllerInput(model)), 9 for ControllerInput() and from_measurement")
      .def_property("w_ee", [](const Input& in) { return in.in.w_ee; },
                    Setter<6>("w_ee", [](control::ControllerInput& in) -> auto& { return in.w_ee; }),
                    "(6,) measured wrench, world frame")
      .def_property("V_d", [](const Input& in) { return in.in.V_d; },
                    Setter<6>("V_d", [](control::ControllerInput& in) -> auto& { return in.V_d; }),
                    "(6,) feed-forward twist [v; omega], world frame")
      .def_property("w_d", [](const Input& in) { return in.in.w_d; },
                    Setter<6>("w_d", [](control::ControllerInput& in) -> auto& { return in.w_d; }),
                    "(6,) desired wrench")
      .def_property("desired_p", [](const Input& in) { return in.in.desired.p; },
                    Setter<3>("desired_p", [](control::ControllerInput& in) -> auto& { return in.desired.p; }),
                    "(3,) desired EE position, world frame")
      .def_property(
          "desired_quat", [](const ControllerInput& in) { return Wxyz(in.desired.q); },
          [](Input& in, py::handle v) { in.in.desired.q = ToQuaternion(v, "desired_quat"); },
          "(4,) desired EE orientation [w, x, y, z]")
      .def_property(
          "stamps",
          [](const Input& in) {
            return py::make_tuple(in.in.stamp.base, in.in.stamp.joints, in.in.stamp.wrench,
                                  in.in.stamp.obstacles);
          },
          [](Input& in, py::handle v) {
            const Eigen::VectorXd s = ToVector(v, "stamps", 4);
            in.in.stamp = {s[0], s[1], s[2], s[3]};
          },
          "(base, joints, wrench, obstacles) s: when each measurement was taken; the watchdog "
          "holds stale ones against t")
      .def_property(
          "obstacles", [](const Input& in) { return ObstacleArray(in.obstacles); },
          [](Input& in, py::handle v) { in.obstacles = ToObstacles(v); },
          "(n, 5) [x, y, r, vx, vy] world-frame circles for the base's dampers (8); set (n, 3) "
          "[x, y, r] or (n, 5)")
      .def_property_readonly("num_solids", [](const Input& in) { return in.solids.size(); },
                             "the arm's known solids (table, barrel) from the measurement");
}

void BindOutput(py::module_& m) {
  py::class_<ControllerOutput>(m, "ControllerOutput", "u and the diagnostics of one Update.")
      .def_readonly("u", &ControllerOutput::u,
                    "(n_u,) the base's inputs in the base frame ((vx, vy, wz) omni, (v, wz) "
                    "diff drive, none fixed), then the arm's rates")
      .def_readonly("V_ref", &ControllerOutput::V_ref, "(6,) the reference twist of (4)")
      .def_readonly("pose_error", &ControllerOutput::pose_error, "(6,) dP of (5)")
      .def_readonly("manipulability", &ControllerOutput::manipulability)
      .def_property_readonly("qp_status", [](const ControllerOutput& o) {
        return std::string(ToString(o.qp1_status)); }, "QP (4)'s status")
      .def_readonly("qp_iterations", &ControllerOutput::qp1_iterations)
      .def_readonly("qp_solved", &ControllerOutput::qp1_solved,
                    "QP (4) ran this tick (False: the watchdog's safe stop, or q not finite)")
      .def_readonly("qp2_solved", &ControllerOutput::qp2_solved)
      .def_property_readonly("qp2_status", [](const ControllerOutput& o) {
        return std::string(ToString(o.qp2_status)); })
      .def_readonly("qp2_iterations", &ControllerOutput::qp2_iterations)
      .def_readonly("num_active", &ControllerOutput::num_active)
      .def_property_readonly("fallback", [](const ControllerOutput& o) {
        return std::string(ToString(o.fallback)); }, "'none' or the safe command used")
      .def_readonly("input_faults", &ControllerOutput::input_faults,
                    "bits of the watchdog's InputFault (watchdog.h) seen this tick")
      .def_readonly("num_obstacle_rows", &ControllerOutput::num_obstacle_rows,
                    "base damper rows (8) in the QP")
      .def_readonly("num_arm_rows", &ControllerOutput::num_arm_rows, "arm damper rows")
      .def_readonly("min_arm_distance_m", &ControllerOutput::min_arm_distance_m,
                    "m, the nearest arm-solid distance within d_i (inf: none)")
      .def_readonly("push_contact", &ControllerOutput::push_contact, "the push task's contact")
      .def_readonly("n_push", &ControllerOutput::n_push, "(2,) the push direction")
      .def_readonly("solve_time_s", &ControllerOutput::solve_time_s);
}

}  // namespace

void BindController(py::module_& m) {
  BindInput(m);
  BindOutput(m);
  py::class_<Controller>(m, "Controller",
                         "The whole-body controller configured by a scenario's controller "
                         "section (the scenario's task, weights, limits, control period).")
      .def(py::init<const control::RobotModel&, const scenario::Scenario&>(), py::arg("model"),
           py::arg("scenario"))
      .def(py::init<const control::RobotModel&>(), py::arg("model"),
           "The paper's defaults sized for `model`'s robot (n_u inputs): pose tracking, R = I, "
           "the velocity bounds per input. A scenario's controller section is sized for the "
           "default robot.")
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
