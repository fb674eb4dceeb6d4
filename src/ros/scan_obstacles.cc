#include "ros/scan_obstacles.h"

#include <cmath>

namespace mm::ros {
namespace {

// LaserScan's geometry fields are float32. A field equal to the scenario's sensor value
// rounded to float is taken as that value, the one the scan was made with (on Fig. 8's
// wide-gates slalom the rounded angles alone move 8 of metrics.csv's columns in the 7th
// to 9th digit, docs/ros.md); any other value is the sensor's own and is used as sent.
double Exact(float field, double configured) {
  return field == static_cast<float>(configured) ? configured : static_cast<double>(field);
}

}  // namespace

ScanObstacles::ScanObstacles(const scenario::PerceptionConfig& config,
                             const control::WatchdogConfig& watchdog)
    : config_(config),
      extractor_(config.extraction),
      memory_(scenario::MemoryOf(config)),
      estimator_(watchdog),
      fresh_(static_cast<std::size_t>(config.capacity)),
      ranges_(static_cast<std::size_t>(
          std::floor(config.sensor.fov_rad / config.sensor.resolution_rad + 1e-9) + 1)) {}

void ScanObstacles::Update(const sensor_msgs::LaserScan& scan, double dt,
                           const control::VectorNd& u_prev, control::ControllerInput* in) {
  // As Experiment::Sense: the scan is placed before the estimate takes this tick's reading.
  const control::Vector3d base = estimator_.BaseEstimate(*in, u_prev);
  if (!any_scan_ || scan.header.stamp != last_stamp_) {
    any_scan_ = true;
    last_stamp_ = scan.header.stamp;
    Take(scan, base, in->t);
    stamp_ = std::round(scan.header.stamp.toSec() / dt) * dt;
  }
  in->obstacles = memory_.obstacles();
  in->num_obstacles = memory_.size();
  in->stamp.obstacles = stamp_;
  estimator_.Check(*in, u_prev);
}

void ScanObstacles::Take(const sensor_msgs::LaserScan& scan, const control::Vector3d& base,
                         double t) {
  const std::size_t n = scan.ranges.size();
  if (ranges_.size() < n) ranges_.resize(n);
  for (std::size_t i = 0; i < n; ++i) ranges_[i] = scan.ranges[i];
  control::ScanView view;
  view.ranges = ranges_.data();
  view.num_beams = static_cast<int>(n);
  const sim::LidarConfig& sensor = config_.sensor;
  view.angle_min = Exact(scan.angle_min, -0.5 * sensor.fov_rad);
  view.angle_increment = Exact(scan.angle_increment, sensor.resolution_rad);
  view.range_min = Exact(scan.range_min, sensor.range_min_m);
  view.range_max = Exact(scan.range_max, sensor.range_max_m);
  view.sensor_pose_W = control::SensorPoseFromBase(base);
  const int fresh = extractor_.Extract(view, fresh_.data(), config_.capacity);
  for (int i = 0; i < fresh; ++i) fresh_[i].r += config_.inflation_m;
  memory_.Update(fresh_.data(), fresh, view.sensor_pose_W, base.head<2>(), t);
}

}  // namespace mm::ros
