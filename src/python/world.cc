// The scenario's simulated world, stepped by hand: measure, apply a command, step one control
// period. It is the scenario runner's Experiment split at the controller (Sense, then Act), so
// everything between the world and the controller in `mmsim run` is here too: the faults, the
// lidar and its perception, the virtual human, the arm's solids, moving posts, the metrics.
// World + Controller with ControllerInput.from_measurement therefore reproduce mmsim.run
// exactly, and a Python controller is scored by the same metrics (finish()).
#include <chrono>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "mm/control/kinematics.h"
#include "mm/scenario/experiment/experiment.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/world.h"
#ifdef MMSIM_HAVE_RENDERER
#include "mm/sim/renderer.h"
#endif

namespace mm::python {
namespace {

using scenario::Scenario;

class World {
 public:
  explicit World(const Scenario& s) : scenario_(s) { Reset(); }

  void Reset() {
    run_.reset();
    run_ = std::make_unique<scenario::Experiment>(scenario_, "");
    recorder_.emplace(scenario_, run_->num_ticks());
    command_ = control::ControllerOutput{};
    command_.qp1_status = control::QpStatus::kOptimal;  // a plain u reports no QP failure
    finished_ = false;
    start_ = std::chrono::steady_clock::now();
  }

  // The first call of a tick senses (faults, scan); later ones return the same readings.
  Measurement Measure() {
    CheckOpen();
    const control::ControllerInput* sensed = nullptr;
    {
      py::gil_scoped_release release;
      sensed = &run_->Sense();
    }
    const control::ControllerInput& in = *sensed;
    Measurement ms;
    ms.m = run_->measured();
    ms.stamps = in.stamp;
    ms.obstacles.assign(in.obstacles, in.obstacles + in.num_obstacles);
    ms.solids.assign(in.solids, in.solids + in.num_solids);
    if (const sim::LidarScan* scan = run_->scan()) ms.scan = *scan;
    ms.faults_active = run_->active_faults();
    return ms;
  }

  Reference CurrentReference() const {
    Reference r;
    r.t = t();
    r.sample = run_->ReferenceAt(r.t);
    r.w_d = run_->DesiredWrenchAt(r.t);
    return r;
  }

  // A ControllerOutput of ours (recorded whole) or a plain u (n_u,).
  void Apply(py::handle u) {
    if (py::isinstance<control::ControllerOutput>(u)) {
      command_ = u.cast<control::ControllerOutput>();
      return;
    }
    const Eigen::VectorXd v = ToVector(u, "u", run_->world().n_u());
    command_ = control::ControllerOutput{};
    command_.qp1_status = control::QpStatus::kOptimal;
    command_.u = v;
  }

  void Step() {
    CheckOpen();
    if (run_->done()) {
      throw py::value_error("mmsim.World: the scenario's " + std::to_string(run_->num_ticks()) +
                            " ticks are done; finish() or reset()");
    }
    const long k = run_->tick();
    {
      py::gil_scoped_release release;
      run_->Act(command_);  // throws when the simulation becomes unstable
      recorder_->Add(k, run_->last_record());
    }
  }

  Result Finish() {
    CheckOpen();
    finished_ = true;
    const scenario::RunSummary summary = run_->Finish();
    return recorder_->ToResult(
        summary, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }

#ifdef MMSIM_HAVE_RENDERER
  py::array_t<std::uint8_t> Render(const std::string& camera, int width, int height) {
    const sim::World& world = run_->world();
    if (!renderer_ || renderer_->width() != width || renderer_->height() != height) {
      sim::RendererConfig config;
      config.width = width;
      config.height = height;
      renderer_ = std::make_unique<sim::Renderer>(world.model(), config);
    }
    sim::SceneBounds bounds;
    const control::VectorNd q = world.TrueQ();
    bounds.Extend(Eigen::Vector3d(q[0], q[1], 0.0));
    bounds.Extend(world.TrueEePose().p);
    const sim::CameraView view = sim::ResolveCamera(camera, world.model(), bounds, q.head<3>(),
                                                    static_cast<double>(width) / height);
    {
      py::gil_scoped_release release;
      renderer_->Render(world.data(), view, sim::SceneOverlay{});
    }
    py::array_t<std::uint8_t> image(std::vector<py::ssize_t>{height, width, 3});
    std::memcpy(image.mutable_data(), renderer_->rgb().data(), renderer_->rgb().size());
    return image;
  }
#endif

  const sim::World& world() const { return run_->world(); }
  double t() const { return run_->tick() * run_->dt(); }
  long tick() const { return run_->tick(); }
  long num_ticks() const { return run_->num_ticks(); }
  double dt() const { return run_->dt(); }

 private:
  void CheckOpen() const {
    if (finished_) throw py::value_error("mmsim.World: finish() was called; reset() first");
  }

  const Scenario scenario_;
  std::unique_ptr<scenario::Experiment> run_;  // not movable: held by pointer
  std::optional<TimeseriesRecorder> recorder_;
  control::ControllerOutput command_;  // held until the next apply (zero-order hold)
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
#ifdef MMSIM_HAVE_RENDERER
  std::unique_ptr<sim::Renderer> renderer_;
#endif
};

void BindScan(py::module_& m) {
  py::class_<sim::LidarScan>(m, "Scan", "One planar lidar scan, as the sensor took it.")
      .def_readonly("t", &sim::LidarScan::t, "s, when it was taken")
      .def_property_readonly(
          "ranges",
          [](const sim::LidarScan& sc) {
            return py::array_t<double>(static_cast<py::ssize_t>(sc.ranges.size()),
                                       sc.ranges.data());
          },
          "(num_beams,) m, with noise; a beam with no return reads +inf")
      .def_property_readonly(
          "angles",
          [](const sim::LidarScan& sc) {
            Eigen::VectorXd a(sc.num_beams);
            for (int i = 0; i < sc.num_beams; ++i) a[i] = sc.angle_min + i * sc.angle_increment;
            return a;
          },
          "(num_beams,) rad, sensor frame")
      .def_readonly("range_min", &sim::LidarScan::range_min, "m")
      .def_readonly("range_max", &sim::LidarScan::range_max, "m")
      .def_readonly("sensor_pose", &sim::LidarScan::sensor_pose_W,
                    "(3,) x, y, yaw of the sensor in the world (the true pose)");
}

void BindMeasurement(py::module_& m) {
  py::class_<Measurement>(m, "Measurement",
                          "One tick as the controller sees it: the sensor readings after the "
                          "scenario's faults, the obstacles perception extracted.")
      .def_property_readonly("t", [](const Measurement& ms) { return ms.m.t; },
                             "s, simulated time of the tick")
      .def_property_readonly("q", [](const Measurement& ms) { return ms.m.q; },
                             "(9,) encoders, with the base x, y, yaw from motion capture")
      .def_property_readonly(
          "base_pose", [](const Measurement& ms) { return control::Vector3d(ms.m.q.head<3>()); },
          "(3,) x, y, yaw of the base from motion capture (noisy)")
      .def_property_readonly("wrench", [](const Measurement& ms) { return ms.m.w_ee; },
                             "(6,) FT wrench the EE applies, world frame (100 Hz, held)")
      .def_property_readonly("t_ft", [](const Measurement& ms) { return ms.m.t_ft; },
                             "s, stamp of the FT sample held")
      .def_property_readonly(
          "stamps",
          [](const Measurement& ms) {
            return py::make_tuple(ms.stamps.base, ms.stamps.joints, ms.stamps.wrench,
                                  ms.stamps.obstacles);
          },
          "(base, joints, wrench, obstacles) s, after the faults (a hold keeps an old stamp)")
      .def_property_readonly("scan", [](const Measurement& ms) -> py::object {
            return ms.scan ? py::cast(*ms.scan) : py::none();
          }, "the latest Scan (None without a lidar)")
      .def_property_readonly("obstacles",
                             [](const Measurement& ms) { return ObstacleArray(ms.obstacles); },
                             "(n, 5) [x, y, r, vx, vy]: the circles perception holds")
      .def_property_readonly("faults_active",
                             [](const Measurement& ms) { return ms.faults_active; },
                             "bit i: the scenario's fault i is active this tick");
}

void BindWorldClass(py::module_& m) {
  py::class_<World>(m, "World",
                    "The scenario's MuJoCo world at the robot's start, stepped by hand.")
      .def(py::init<const Scenario&>(), py::arg("scenario"))
      .def("reset", &World::Reset, "Back to t = 0 with the same noise seed.")
      .def("measure", &World::Measure,
           "The Measurement at the current tick. The tick's first call takes it (faults, the "
           "scan, placed at the watchdog's base estimate as in the runner); later calls return "
           "the same.")
      .def("reference", &World::CurrentReference,
           "The scenario's task reference (pose, twist, wrench) at the current tick.")
      .def("apply", &World::Apply, py::arg("u"),
           "The command for the coming step and after (held until the next apply): u (9,), "
           "base (vx, vy, wz) in the base frame and arm rates, or a ControllerOutput (recorded "
           "whole, QP diagnostics included). The scenario's latency, acceleration limits and "
           "command faults apply.")
      .def("step", &World::Step,
           "Advances one control period (GIL released): scripted forces, the human, metrics, "
           "physics. Senses first if measure() was not called this tick.")
      .def("finish", &World::Finish,
           "The Result of the ticks so far (metrics, timeseries), as mmsim.run gives it; once, "
           "then reset().")
      .def("true_q", [](const World& w) { return Eigen::VectorXd(w.world().TrueQ()); }, "(n_q,) exact joint positions")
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
}

}  // namespace

void BindWorld(py::module_& m) {
  BindScan(m);
  BindMeasurement(m);
  BindWorldClass(m);
  m.attr("HAVE_RENDERER") =
#ifdef MMSIM_HAVE_RENDERER
      true;
#else
      false;
#endif
}

}  // namespace mm::python
