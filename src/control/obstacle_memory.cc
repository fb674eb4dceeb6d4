#include "mm/control/obstacle_memory.h"

#include <algorithm>
#include <cmath>

#include "mm/control/planar.h"

namespace mm::control {

ObstacleMemory::ObstacleMemory(int capacity)
    : capacity_(std::max(0, capacity)),
      obstacles_(static_cast<std::size_t>(capacity_)),
      seen_t_(static_cast<std::size_t>(capacity_)) {}

int ObstacleMemory::Update(const CircleObstacle* fresh, int num_fresh,
                           const Vector3d& sensor_W, double t, double half_angle_rad,
                           double memory_s) {
  const PlanarRotation R_SW = PlanarRotation(sensor_W.z()).inverse();
  int kept = 0;
  if (memory_s > 0.0) {
    for (int i = 0; i < size_; ++i) {
      const Eigen::Vector2d d_S = R_SW * (obstacles_[i].p_W - sensor_W.head<2>());
      const double bearing = std::atan2(d_S.y(), d_S.x());
      if (std::abs(bearing) > half_angle_rad && t - seen_t_[i] <= memory_s) {
        obstacles_[kept] = obstacles_[i];
        seen_t_[kept] = seen_t_[i];
        ++kept;
      }
    }
  }
  const int num_kept = kept;
  for (int j = 0; j < num_fresh; ++j) {
    const CircleObstacle& f = fresh[j];
    int match = -1;
    for (int i = 0; i < num_kept && match < 0; ++i) {
      const CircleObstacle& m = obstacles_[i];
      if ((m.p_W - f.p_W).norm() < m.r + f.r) match = i;
    }
    if (match >= 0) {
      if (f.r >= obstacles_[match].r) obstacles_[match] = f;
      seen_t_[match] = t;
    } else if (kept < capacity_) {
      obstacles_[kept] = f;
      seen_t_[kept] = t;
      ++kept;
    }
  }
  size_ = kept;
  return kept;
}

}  // namespace mm::control
