#include "view/teleop.h"

#include <algorithm>
#include <cmath>

#include "mm/scenario/experiment/run_configs.h"

namespace mm::view {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTurnPerPixel = 0.5 * kPi / 180.0;

// MuJoCo's free camera: azimuth about world z, elevation (negative: looking down).
void ViewAxes(const sim::CameraView& c, Eigen::Vector3d* right, Eigen::Vector3d* up) {
  const double az = c.azimuth * kPi / 180.0, el = c.elevation * kPi / 180.0;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
  *right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  *up = right->cross(forward);
}

}  // namespace

Eigen::Vector3d ViewPlaneMove(const sim::CameraView& camera, double fovy_deg, int height_px,
                              double depth_m, double dx, double dy) {
  Eigen::Vector3d right, up;
  ViewAxes(camera, &right, &up);
  const double metres_per_pixel =
      2.0 * depth_m * std::tan(0.5 * fovy_deg * kPi / 180.0) / std::max(1, height_px);
  return metres_per_pixel * (dx * right - dy * up);
}

Eigen::Vector3d ViewPlaneTurn(const sim::CameraView& camera, double dx, double dy) {
  Eigen::Vector3d right, up;
  ViewAxes(camera, &right, &up);
  return kTurnPerPixel * (dx * up + dy * right);
}

void Teleop::Reset() {
  active_ = false;
  dragging_ = false;
  controller_.reset();
}

void Teleop::Begin(scenario::Experiment& experiment) {
  if (active_) return;
  if (!model_) {
    model_ = std::make_unique<control::RobotModel>(control::RobotModel::FromUrdfFile(
        control::RobotModel::DefaultUrdfPath(), control::RobotModel::kDefaultEeFrame));
  }
  controller_ = std::make_unique<control::WholeBodyController>(
      *model_, scenario::DeriveRunConfigs(experiment.scenario()).controller);
  target_ = experiment.ReferenceAt(experiment.tick() * experiment.dt()).pose;
  active_ = true;
}

void Teleop::Nudge(const Eigen::Vector3d& dp, const Eigen::Vector3d& dr) {
  dragging_ = false;
  target_.p += dp;
  const double angle = dr.norm();
  if (angle > 0.0) {
    target_.q = (Eigen::AngleAxisd(angle, dr / angle) * target_.q).normalized();
  }
}

void Teleop::DragTo(const Eigen::Vector3d& to, double seconds, double t_now) {
  drag_from_ = target_.p;
  drag_to_ = to;
  drag_t0_ = t_now;
  drag_s_ = seconds;
  dragging_ = true;
}

void Teleop::Tick(scenario::Experiment& experiment, scenario::RunObserver* observer) {
  const double t = experiment.tick() * experiment.dt();
  if (dragging_) {
    const double s = drag_s_ > 0.0 ? std::clamp((t - drag_t0_) / drag_s_, 0.0, 1.0) : 1.0;
    target_.p = drag_from_ + s * (drag_to_ - drag_from_);
    if (s >= 1.0) dragging_ = false;
  }
  input_ = experiment.Sense();
  input_.desired = target_;
  input_.V_d.setZero();
  experiment.Act(controller_->Update(input_), observer);
}

}  // namespace mm::view
