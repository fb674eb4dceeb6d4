// The pieces of the Python module `mmsim`, one Bind* per concept, and the numpy checks they
// share. Arrays cross as float64 numpy arrays; a wrong shape or dtype is a ValueError naming
// the argument and the expected shape (never a crash, never a silent conversion of ints).
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mm/control/controller.h"
#include "mm/control/trajectory.h"
#include "mm/scenario/experiment/experiment.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/lidar.h"
#include "mm/sim/world.h"

namespace mm::python {

namespace py = pybind11;

/// Points mm::control::DataDir() at the data beside this module (data_dir.cc).
void SetDataDir();

void BindScenario(py::module_& m);    // scenario.cc: Scenario, load_scenario, run, Result
void BindModel(py::module_& m);       // model.cc: RobotModel, kinematics, manipulability
void BindQp(py::module_& m);          // qp.cc: solve
void BindTrajectory(py::module_& m);  // trajectory.cc: Trajectory, Reference
void BindController(py::module_& m);  // controller.cc: ControllerInput/Output, Controller
void BindWorld(py::module_& m);       // world.cc: World, Measurement

/// The task's reference at t: the trajectory's sample and the desired wrench (tasks.h sign).
struct Reference {
  double t = 0.0;
  control::TrajectorySample sample;
  control::Vector6d w_d = control::Vector6d::Zero();
};

/// What World.measure() returns: one tick as the controller sees it, after the scenario's
/// faults, with the obstacles perception extracted and the arm's known solids.
struct Measurement {
  sim::Measurement m;
  control::InputStamps stamps;
  std::vector<control::CircleObstacle> obstacles;
  std::vector<control::SolidObstacle> solids;
  std::optional<sim::LidarScan> scan;  // the latest scan as taken; none without a lidar
  std::uint64_t faults_active = 0;
};

/// A ControllerInput with the storage its obstacle and solid pointers point at.
struct Input {
  control::ControllerInput in;
  std::vector<control::CircleObstacle> obstacles;
  std::vector<control::SolidObstacle> solids;
  /// `in` with its pointers set to this object's vectors (valid while it is not changed).
  const control::ControllerInput& Bound() {
    in.obstacles = obstacles.data();
    in.num_obstacles = static_cast<int>(obstacles.size());
    in.solids = solids.data();
    in.num_solids = static_cast<int>(solids.size());
    return in;
  }
};

/// The whole-body controller of a scenario (controller.cc).
class Controller {
 public:
  Controller(const control::RobotModel& model, const scenario::Scenario& s);
  /// The paper's defaults sized for `model` (ControllerConfigFor): any robot's sizes.
  explicit Controller(const control::RobotModel& model);
  control::ControllerOutput Update(Input& input);
  void Reset() { controller_.Reset(); }
  double dt() const { return controller_.config().dt; }

 private:
  control::WholeBodyController controller_;
  Eigen::Index n_q_;  // the model's: an input of another size is a ValueError
};

/// What mmsim.run and World.finish return.
struct Result {
  py::dict metrics;     // name -> float, in metrics.csv's order
  py::dict timeseries;  // column name -> (rows,) float64
  std::string status;   // RunSummary::status: "ok", "qp_failures", "watchdog_stop", ...
  long ticks = 0, qp_failures = 0, watchdog_stops = 0;
  double sim_time_s = 0.0, wall_time_s = 0.0;
};

/// timeseries.csv's columns kept in memory (scenario.cc): Add after each tick.
class TimeseriesRecorder {
 public:
  TimeseriesRecorder(const scenario::Scenario& s, long num_ticks);
  /// The tick just taken (`tick` is its index): kept every outputs.timeseries_every ticks.
  void Add(long tick, const scenario::TickRecord& record);
  /// Fills r.timeseries (and the rest of r from the summary).
  Result ToResult(const scenario::RunSummary& summary, double wall_time_s) const;

 private:
  std::vector<scenario::TimeseriesColumn> columns_;
  std::vector<std::vector<double>> values_;
  long every_ = 1;
};

/// Circles as an (n, 5) [x, y, r, vx, vy] array, world frame (controller.cc).
py::array_t<double> ObstacleArray(const std::vector<control::CircleObstacle>& obstacles);

/// `obj` as a float64 vector of length n (n < 0: any length). Lists of numbers are accepted;
/// an ndarray must already be float64. Throws py::value_error naming `name`.
Eigen::VectorXd ToVector(py::handle obj, const char* name, int n);

/// `obj` as a float64 rows x cols matrix (a negative size: any). Same rules as ToVector.
Eigen::MatrixXd ToMatrix(py::handle obj, const char* name, int rows, int cols);

/// A unit quaternion [w, x, y, z] from a (4,) array (normalised; zero norm: ValueError).
Eigen::Quaterniond ToQuaternion(py::handle obj, const char* name);

/// [w, x, y, z] of q, as a (4,) array.
Eigen::Vector4d Wxyz(const Eigen::Quaterniond& q);

}  // namespace mm::python
