// The numpy checks of bindings.h: one place that turns bad input into a ValueError.
#include <cmath>
#include <string>

#include "bindings.h"

namespace mm::python {
namespace {

std::string ShapeText(int rows, int cols) {
  auto dim = [](int d) { return d < 0 ? std::string("n") : std::to_string(d); };
  return cols == 0 ? "(" + dim(rows) + ",)" : "(" + dim(rows) + ", " + dim(cols) + ")";
}

std::string GotShape(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    s += (i ? ", " : "") + std::to_string(a.shape(i));
  }
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// A float64 array of `obj`, or a ValueError. cols == 0: a vector.
py::array_t<double> AsFloat64(py::handle obj, const char* name, int rows, int cols) {
  const std::string expected = "float64 array of shape " + ShapeText(rows, cols);
  if (py::isinstance<py::array>(obj)) {
    py::array a = py::reinterpret_borrow<py::array>(obj);
    if (!py::isinstance<py::array_t<double>>(a)) {  // ints are refused, not converted
      throw py::value_error(std::string(name) + ": expected a " + expected + ", got dtype " +
                            py::str(a.dtype()).cast<std::string>());
    }
  }
  py::array_t<double> a = py::array_t<double>::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw py::value_error(std::string(name) + ": expected a " + expected + ", got " +
                          py::str(py::type::of(obj)).cast<std::string>());
  }
  const int ndim = cols == 0 ? 1 : 2;
  bool ok = a.ndim() == ndim && (rows < 0 || a.shape(0) == rows) &&
            (ndim == 1 || cols < 0 || a.shape(1) == cols);
  if (!ok) {
    throw py::value_error(std::string(name) + ": expected a " + expected + ", got shape " +
                          GotShape(a));
  }
  return a;
}

}  // namespace

Eigen::VectorXd ToVector(py::handle obj, const char* name, int n) {
  py::array_t<double> a = AsFloat64(obj, name, n, 0);
  auto r = a.unchecked<1>();
  Eigen::VectorXd v(r.shape(0));
  for (py::ssize_t i = 0; i < r.shape(0); ++i) v[i] = r(i);
  return v;
}

Eigen::MatrixXd ToMatrix(py::handle obj, const char* name, int rows, int cols) {
  py::array_t<double> a = AsFloat64(obj, name, rows, cols);
  auto r = a.unchecked<2>();
  Eigen::MatrixXd M(r.shape(0), r.shape(1));
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    for (py::ssize_t j = 0; j < r.shape(1); ++j) M(i, j) = r(i, j);
  }
  return M;
}

Eigen::Quaterniond ToQuaternion(py::handle obj, const char* name) {
  const Eigen::VectorXd v = ToVector(obj, name, 4);
  Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
  const double norm = q.norm();
  if (!(norm > 1e-12) || !std::isfinite(norm)) {
    throw py::value_error(std::string(name) + ": expected a quaternion [w, x, y, z] of non-zero "
                          "finite norm");
  }
  q.normalize();
  return q;
}

Eigen::Vector4d Wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

}  // namespace mm::python
