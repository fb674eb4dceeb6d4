#include "mm/control/obstacle_memory.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "mm/control/planar.h"

namespace mm::control {
namespace {

bool Overlap(const CircleObstacle& a, const CircleObstacle& b) {
  return (a.p_W - b.p_W).norm() < a.r + b.r;
}

ObstacleMemoryConfig Clean(ObstacleMemoryConfig c) {
  c.capacity = std::max(0, c.capacity);
  c.confirm_scans = std::max(1, c.confirm_scans);
  return c;
}

}  // namespace

ObstacleMemory::ObstacleMemory(const ObstacleMemoryConfig& config)
    : config_(Clean(config)),
      obstacles_(static_cast<std::size_t>(config_.capacity)),
      seen_t_(static_cast<std::size_t>(config_.capacity)),
      candidates_(static_cast<std::size_t>(config_.capacity)),
      next_candidates_(static_cast<std::size_t>(config_.capacity)),
      previous_(static_cast<std::size_t>(config_.capacity)),
      in_view_(static_cast<std::size_t>(config_.capacity)) {}

ObstacleMemory::Kept ObstacleMemory::Keep(int i, const Vector3d& sensor_W,
                                          const Eigen::Vector2d& base_W, double t) const {
  const CircleObstacle& o = obstacles_[i];
  const Eigen::Vector2d d_S = PlanarRotation(sensor_W.z()).inverse() * (o.p_W - sensor_W.head<2>());
  const bool out_of_view = std::abs(std::atan2(d_S.y(), d_S.x())) > config_.half_angle_rad;
  if (out_of_view && config_.memory_s > 0.0 && t - seen_t_[i] <= config_.memory_s) {
    return Kept::kOutOfView;
  }
  const bool near =
      config_.keep_within_m > 0.0 && (o.p_W - base_W).norm() - o.r < config_.keep_within_m;
  if (!near) return Kept::kNo;
  return out_of_view ? Kept::kOutOfView : Kept::kNearInView;
}

void ObstacleMemory::Add(const CircleObstacle& f, int num_kept, double t) {
  for (int i = 0; i < num_kept; ++i) {
    if (!Overlap(obstacles_[i], f)) continue;
    // In view the scan's fit is the newest word; out of view a smaller one is a partial view.
    if (in_view_[i] || f.r >= obstacles_[i].r) obstacles_[i] = f;
    seen_t_[i] = t;
    return;
  }
  // At the place of an obstacle of the previous scan (in view, so not kept above): still
  // confirmed. The gate, not an overlap: a ghost overlapping a post must not pass as it.
  int sightings = 1;
  for (int i = 0; i < num_previous_; ++i) {
    if ((previous_[i].p_W - f.p_W).norm() < config_.confirm_gate_m) {
      sightings = config_.confirm_scans;
    }
  }
  for (int c = 0; c < num_candidates_; ++c) {
    if ((candidates_[c].circle.p_W - f.p_W).norm() < config_.confirm_gate_m)
      sightings = std::max(sightings, candidates_[c].sightings + 1);
  }
  if (sightings >= config_.confirm_scans) {
    if (size_ < config_.capacity) {
      obstacles_[size_] = f;
      seen_t_[size_] = t;
      ++size_;
    }
  } else if (num_next_ < config_.capacity) {
    next_candidates_[num_next_++] = Candidate{f, sightings};
  }
}

int ObstacleMemory::Update(const CircleObstacle* fresh, int num_fresh, const Vector3d& sensor_W,
                           const Eigen::Vector2d& base_W, double t) {
  std::copy_n(obstacles_.begin(), size_, previous_.begin());
  num_previous_ = size_;
  int kept = 0;
  for (int i = 0; i < size_; ++i) {
    const Kept k = Keep(i, sensor_W, base_W, t);
    if (k == Kept::kNo) continue;
    obstacles_[kept] = obstacles_[i];
    seen_t_[kept] = seen_t_[i];
    in_view_[kept] = k == Kept::kNearInView;
    ++kept;
  }
  size_ = kept;
  num_next_ = 0;
  for (int j = 0; j < num_fresh; ++j) Add(fresh[j], kept, t);
  std::swap(candidates_, next_candidates_);
  num_candidates_ = num_next_;
  return size_;
}

}  // namespace mm::control
