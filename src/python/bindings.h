// The pieces of the Python module `mmsim`, one Bind* per concept, and the numpy checks they
// share. Arrays cross as float64 numpy arrays; a wrong shape or dtype is a ValueError naming
// the argument and the expected shape (never a crash, never a silent conversion of ints).
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>

#include "mm/control/trajectory.h"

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
