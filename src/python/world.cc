// The scenario's simulated world, stepped by hand: measure, apply a command, step one control
// period. It does what the scenario runner's Experiment does around the controller (start
// pose, scripted disturbances, moving posts, the stability check), so World + Controller with
// ControllerInput.from_measurement reproduce mmsim.run exactly. Parts that live between the
// world and the controller in the runner (lidar perception, the virtual human, injected faults,
// the arm's solids) are not here yet: such scenarios are refused, not silently run differently.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "mm/control/kinematics.h"
#include "mm/control/robot_model.h"
#include "mm/scenario/run_configs.h"
#include "mm/scenario/runner.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/scene.h"
#include "mm/sim/world.h"
#ifdef MMSIM_HAVE_RENDERER
#include "mm/sim/renderer.h"
#endif

namespace mm::python {
namespace {

using scenario::Scenario;

void CheckSupported(const Scenario& s) {
  const char* part = nullptr;
  if (scenario::DeriveRunConfigs(s).lidar_enabled) part = "a lidar (or obstacles)";
  if (s.human.enabled) part = "the virtual human";
  if (!s.faults.empty()) part = "injected faults";
  if (s.controller.arm_avoidance.enabled) part = "controller.arm_avoidance";
  if (part != nullptr) {
    throw py::value_error("mmsim.World: scenario '" + s.name + "' has " + part +
                          ", which World does not simulate yet; run it with mmsim.run");
  }
}

class World {
 public:
  explicit World(const Scenario& s) : scenario_(s) {
    CheckSupported(scenario_);
    Reset();
  }

  void Reset() {
    scene_.reset();
    world_.reset();
    world_ = std::make_unique<sim::World>(scenario::MakeWorld(scenario_));
    control::Vector9d q0;
    q0 << scenario_.robot.base, scenario_.robot.arm;
    world_->Reset(q0);
    scene_ = std::make_unique<sim::Scene>(scenario_.environment, *world_);
    const control::RobotModel model = control::RobotModel::FromUrdfFile(
        control::RobotModel::DefaultUrdfPath(), control::RobotModel::kDefaultEeFrame);
    control::KinematicsData kin;
    control::ComputeKinematics(model, q0, &kin);
    trajectory_.emplace(scenario_.task.trajectory, kin.X_WE);
    dt_ = scenario::DeriveRunConfigs(scenario_).world.control_period_s;
    num_ticks_ = std::lround(scenario_.duration_s / dt_);
    tick_ = 0;
  }

  sim::Measurement Measure() { return world_->Measure(); }

  Reference CurrentReference() const {
    Reference r;
    r.t = tick_ * dt_;
    r.sample = trajectory_->Evaluate(r.t);
    r.w_d = scenario::DesiredWrench(scenario_.task, r.t);
    return r;
  }

  void Apply(py::handle u) { world_->SetCommand(ToVector(u, "u", control::kNumJoints)); }

  void Step() {
    const double t = tick_ * dt_;
    {
      py::gil_scoped_release release;
      scene_->ApplyDisturbances(t, world_.get());
      scene_->MoveObstacles(t + dt_, world_.get());
      world_->Step();
    }
    ++tick_;
    if (world_->Diverged()) {
      char when[64];
      std::snprintf(when, sizeof when, "%.3f", t + dt_);
      throw std::runtime_error(std::string("the simulation became unstable at t = ") + when +
                               " s; reset() the world");
    }
  }

#ifdef MMSIM_HAVE_RENDERER
  py::array_t<std::uint8_t> Render(const std::string& camera, int width, int height) {
    if (!renderer_ || renderer_->width() != width || renderer_->height() != height) {
      sim::RendererConfig config;
      config.width = width;
      config.height = height;
      renderer_ = std::make_unique<sim::Renderer>(world_->model(), config);
    }
    sim::SceneBounds bounds;
    const control::Vector9d q = world_->TrueQ();
    bounds.Extend(Eigen::Vector3d(q[0], q[1], 0.0));
    bounds.Extend(world_->TrueEePose().p);
    const sim::CameraView view = sim::ResolveCamera(camera, world_->model(), bounds, q.head<3>(),
                                                    static_cast<double>(width) / height);
    {
      py::gil_scoped_release release;
      renderer_->Render(world_->data(), view, sim::SceneOverlay{});
    }
    py::array_t<std::uint8_t> image(std::vector<py::ssize_t>{height, width, 3});
    std::memcpy(image.mutable_data(), renderer_->rgb().data(), renderer_->rgb().size());
    return image;
  }
#endif

  const sim::World& world() const { return *world_; }
  double t() const { return tick_ * dt_; }
  long tick() const { return tick_; }
  long num_ticks() const { return num_ticks_; }
  double dt() const { return dt_; }

 private:
  const Scenario scenario_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::Scene> scene_;
  std::optional<control::Trajectory> trajectory_;
#ifdef MMSIM_HAVE_RENDERER
  std::unique_ptr<sim::Renderer> renderer_;
#endif
  double dt_ = 0.0;
  long num_ticks_ = 0, tick_ = 0;
};

}  // namespace

void BindWorld(py::module_& m) {
  py::class_<sim::Measurement>(m, "Measurement", "The sensor readings of one tick.")
      .def_readonly("t", &sim::Measurement::t, "s, simulated time of the tick")
      .def_readonly("q", &sim::Measurement::q,
                    "(9,) encoders, with the base x, y, yaw from motion capture")
      .def_property_readonly("base_pose",
                             [](const sim::Measurement& ms) { return control::Vector3d(ms.q.head<3>()); },
                             "(3,) x, y, yaw of the base from motion capture (noisy)")
      .def_readonly("wrench", &sim::Measurement::w_ee,
                    "(6,) FT wrench the EE applies, world frame (100 Hz, held)")
      .def_readonly("t_ft", &sim::Measurement::t_ft, "s, stamp of the FT sample held");

  py::class_<World>(m, "World",
                    "The scenario's MuJoCo world at the robot's start, stepped by hand.")
      .def(py::init<const Scenario&>(), py::arg("scenario"))
      .def("reset", &World::Reset, "Back to t = 0 with the same noise seed.")
      .def("measure", &World::Measure, "The Measurement at the current tick.")
      .def("reference", &World::CurrentReference,
           "The scenario's task reference (pose, twist, wrench) at the current tick.")
      .def("apply", &World::Apply, py::arg("u"),
           "The command u (9,) for the coming step: base (vx, vy, wz) in the base frame, arm "
           "rates (zero-order hold, latency and acceleration limits of the scenario).")
      .def("step", &World::Step, "Advances one control period (GIL released).")
      .def("true_q", [](const World& w) { return w.world().TrueQ(); }, "(9,) exact joint positions")
      .def(
          "true_ee_pose",
          [](const World& w) {
            const control::Pose X = w.world().TrueEePose();
            return py::make_tuple(Eigen::Vector3d(X.p), Wxyz(X.q));
          },
          "(p (3,), quat (4,) [w, x, y, z]) of the tool tip")
#ifdef MMSIM_HAVE_RENDERER
      .def("render", &World::Render, py::arg("camera") = "fixed", py::arg("width") = 640,
           py::arg("height") = 480,
           "An (height, width, 3) uint8 image; camera: 'fixed', 'follow', 'top' or an MJCF "
           "camera; even sizes in 16..4096.")
#endif
      .def_property_readonly("t", &World::t, "s")
      .def_property_readonly("tick", &World::tick)
      .def_property_readonly("num_ticks", &World::num_ticks, "ticks in the scenario's duration")
      .def_property_readonly("done", [](const World& w) { return w.tick() >= w.num_ticks(); })
      .def_property_readonly("dt", &World::dt, "s, the control period");
  m.attr("HAVE_RENDERER") =
#ifdef MMSIM_HAVE_RENDERER
      true;
#else
      false;
#endif
}

}  // namespace mm::python
