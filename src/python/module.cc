// The Python module `mmsim`: one Bind* per concept (bindings.h); no logic of its own.
#include <pybind11/pybind11.h>

#include "bindings.h"

PYBIND11_MODULE(mmsim, m) {
  m.doc() = "mmsim: the whole-body controller, the MuJoCo testbed and the scenarios from numpy";
  m.attr("__version__") = MMSIM_VERSION;
  mm::python::SetDataDir();
  mm::python::BindScenario(m);
  mm::python::BindModel(m);
  mm::python::BindQp(m);
  mm::python::BindTrajectory(m);
  mm::python::BindWorld(m);
  mm::python::BindController(m);
}
