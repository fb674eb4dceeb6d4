// The Python module `mmsim`: one Bind* per concept (bindings.h); no logic of its own.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "mm/control/data_dir.h"

PYBIND11_MODULE(mmsim, m) {
  m.doc() = "mmsim: the whole-body controller, the MuJoCo testbed and the scenarios from numpy";
  m.attr("__version__") = MMSIM_VERSION;
  mm::python::SetDataDir();
  m.def("data_dir", &mm::control::DataDir,
        "The folder models/ and scenarios/ are read from ($MMSIM_DATA_DIR, else beside the "
        "module: the source tree in a build, <prefix>/share/mmsim installed).");
  mm::python::BindScenario(m);
  mm::python::BindModel(m);
  mm::python::BindQp(m);
  mm::python::BindTrajectory(m);
  mm::python::BindWorld(m);
  mm::python::BindController(m);
}
