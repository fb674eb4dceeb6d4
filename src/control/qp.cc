// QpSolver's public face (include/mm/control/qp.h): the problem's constructor, the status
// names and the forwarding to the private workspace, where the method lives
// (src/control/qp/workspace.h lists its steps and files).
#include "mm/control/qp.h"

#include <utility>

#include "qp/workspace.h"

namespace mm::control {

std::string_view ToString(QpStatus status) { return kQpStatusNames.ToString(status); }

QpProblem::QpProblem(int n, int max_in, int max_eq)
    : H(Eigen::MatrixXd::Zero(n, n)),
      g(Eigen::VectorXd::Zero(n)),
      lb(Eigen::VectorXd::Constant(n, -qp::kInf)),
      ub(Eigen::VectorXd::Constant(n, qp::kInf)),
      A_in(Eigen::MatrixXd::Zero(max_in, n)),
      b_in(Eigen::VectorXd::Zero(max_in)),
      A_eq(Eigen::MatrixXd::Zero(max_eq, n)),
      b_eq(Eigen::VectorXd::Zero(max_eq)) {}

QpSolver::QpSolver() : QpSolver(0, 0, 0) {}

QpSolver::QpSolver(int n, int max_in, int max_eq, QpSettings settings)
    : workspace_(std::make_unique<qp::Workspace>()) {
  Setup(n, max_in, max_eq, settings);
}

QpSolver::~QpSolver() = default;

QpSolver::QpSolver(const QpSolver& other)
    : settings_(other.settings_), workspace_(std::make_unique<qp::Workspace>(*other.workspace_)) {}

QpSolver& QpSolver::operator=(const QpSolver& other) {
  if (this != &other) {
    settings_ = other.settings_;
    workspace_ = std::make_unique<qp::Workspace>(*other.workspace_);
  }
  return *this;
}

QpSolver::QpSolver(QpSolver&& other) noexcept = default;
QpSolver& QpSolver::operator=(QpSolver&& other) noexcept = default;

void QpSolver::Setup(int n, int max_in, int max_eq, QpSettings settings) {
  settings_ = settings;
  workspace_->Setup(n, max_in, max_eq);
}

const QpSolution& QpSolver::Solve(const QpProblem& problem) {
  return workspace_->Solve(problem, settings_);
}

void QpSolver::ResetWarmStart() { workspace_->ResetWarmStart(); }

void QpSolver::UseGramPath(bool on) { workspace_->set_gram_path(on); }

}  // namespace mm::control
