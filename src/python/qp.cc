// The controller's dense QP solver (qp.h) on any small problem:
//   min 1/2 x'Hx + g'x  s.t.  A x <= b,  C x = d,  lo <= x <= hi.
#include <limits>

#include "bindings.h"
#include "mm/control/qp.h"

namespace mm::python {
namespace {

using control::QpSolution;

// Rows of an optional constraint block, checked against n and its right-hand side.
int Rows(py::handle M, py::handle v, const char* m_name, const char* v_name, int n,
         Eigen::MatrixXd* out_M, Eigen::VectorXd* out_v) {
  if (M.is_none() != v.is_none()) {
    throw py::value_error(std::string(m_name) + " and " + v_name + " go together");
  }
  if (M.is_none()) return 0;
  *out_M = ToMatrix(M, m_name, -1, n);
  *out_v = ToVector(v, v_name, static_cast<int>(out_M->rows()));
  return static_cast<int>(out_M->rows());
}

QpSolution Solve(py::handle H_in, py::handle g_in, py::handle A, py::handle b, py::handle C,
                 py::handle d, py::handle lo, py::handle hi, int max_iterations) {
  const Eigen::VectorXd g = ToVector(g_in, "g", -1);
  const int n = static_cast<int>(g.size());
  if (n < 1) throw py::value_error("g: expected a float64 array of shape (n,) with n >= 1");
  Eigen::MatrixXd A_in, C_eq;
  Eigen::VectorXd b_in, d_eq;
  const int num_in = Rows(A, b, "A", "b", n, &A_in, &b_in);
  const int num_eq = Rows(C, d, "C", "d", n, &C_eq, &d_eq);
  control::QpProblem problem(n, num_in, num_eq);
  problem.H = ToMatrix(H_in, "H", n, n);
  problem.g = g;
  const double inf = std::numeric_limits<double>::infinity();
  problem.lb = lo.is_none() ? Eigen::VectorXd::Constant(n, -inf) : ToVector(lo, "lo", n);
  problem.ub = hi.is_none() ? Eigen::VectorXd::Constant(n, inf) : ToVector(hi, "hi", n);
  if (num_in) problem.A_in = A_in, problem.b_in = b_in;
  if (num_eq) problem.A_eq = C_eq, problem.b_eq = d_eq;
  problem.num_in = num_in;
  problem.num_eq = num_eq;
  if (max_iterations < 1) throw py::value_error("max_iterations: expected >= 1");
  control::QpSettings settings;
  settings.max_iterations = max_iterations;
  settings.warm_start = false;
  py::gil_scoped_release release;
  control::QpSolver solver(n, num_in, num_eq, settings);
  QpSolution solution = solver.Solve(problem);
  // Multipliers of the rows in use only (the solver sizes them for its capacity).
  solution.y_in.conservativeResize(num_in);
  solution.y_eq.conservativeResize(num_eq);
  return solution;
}

}  // namespace

void BindQp(py::module_& m) {
  py::class_<QpSolution>(m, "QpSolution", "What mmsim.solve returns.")
      .def_property_readonly("status",
                             [](const QpSolution& s) { return std::string(ToString(s.status)); },
                             "'optimal', 'infeasible', 'iteration_limit' or 'bad_input'")
      .def_readonly("x", &QpSolution::x, "(n,)")
      .def_readonly("y_bounds", &QpSolution::y_bounds, "(n,) multipliers of the bounds")
      .def_readonly("y_in", &QpSolution::y_in, "(rows of A,)")
      .def_readonly("y_eq", &QpSolution::y_eq, "(rows of C,)")
      .def_readonly("objective", &QpSolution::objective)
      .def_readonly("iterations", &QpSolution::iterations)
      .def_readonly("active_set", &QpSolution::active_set);
  m.def("solve", &Solve, py::arg("H"), py::arg("g"), py::arg("A") = py::none(),
        py::arg("b") = py::none(), py::arg("C") = py::none(), py::arg("d") = py::none(),
        py::arg("lo") = py::none(), py::arg("hi") = py::none(), py::arg("max_iterations") = 100,
        "min 1/2 x'Hx + g'x s.t. A x <= b, C x = d, lo <= x <= hi (Goldfarb-Idnani, qp.h). "
        "H (n, n) positive definite, g (n,), A (m, n), b (m,), C (p, n), d (p,), lo and hi (n,) "
        "(None: unbounded). No solution is a status, not an exception.");
}

}  // namespace mm::python
