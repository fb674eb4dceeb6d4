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

}  // namespace

ObstacleMemory::ObstacleMemory(const ObstacleMemoryConfig& config)
    : config_((Validate(config), config)),
      obstacles_(static_cast<std::size_t>(config_.capacity)),
      seen_t_(static_cast<std::size_t>(config_.capacity)),
      candidates_(static_cast<std::size_t>(config_.capacity)),
      next_candidates_(static_cast<std::size_t>(config_.capacity)),
      previous_(static_cast<std::size_t>(config_.capacity)),
      in_view_(static_cast<std::size_t>(config_.capacity)),
      tracks_(static_cast<std::size_t>(config_.capacity)),
      match_(static_cast<std::size_t>(config_.capacity)),
      used_(static_cast<std::size_t>(config_.capacity)) {}

bool ObstacleMemory::OutOfView(const Eigen::Vector2d& p_W, const Vector3d& sensor_W) const {
  const Eigen::Vector2d d_S = PlanarRotation(sensor_W.z()).inverse() * (p_W - sensor_W.head<2>());
  return std::abs(std::atan2(d_S.y(), d_S.x())) > config_.half_angle_rad;
}

ObstacleMemory::Kept ObstacleMemory::Keep(int i, const Vector3d& sensor_W,
                                          const Eigen::Vector2d& base_W, double t) const {
  const CircleObstacle& o = obstacles_[i];
  const bool out_of_view = OutOfView(o.p_W, sensor_W);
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
  if (config_.tracking.enabled) return UpdateTracks(fresh, num_fresh, sensor_W, base_W, t);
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

// ---- tracking.enabled: tracks of moving obstacles ----------------------------------------

void ObstacleMemory::Predict(int i, double t) {
  const Track& k = tracks_[i];
  const double dt = std::max(0.0, t - seen_t_[i]);
  const bool moving = dt < config_.tracking.predict_s;
  obstacles_[i].p_W = k.p + std::min(dt, config_.tracking.predict_s) * k.v;
  obstacles_[i].v_W = moving ? k.v : Eigen::Vector2d::Zero();
}

void ObstacleMemory::Measure(int i, const CircleObstacle& f, const Vector3d& sensor_W, double t) {
  Track& k = tracks_[i];
  const double dt = std::max(0.0, t - seen_t_[i]);
  // Prediction: constant velocity, white acceleration noise (the discrete model's Q).
  const double q = config_.tracking.accel_mps2 * config_.tracking.accel_mps2;
  const double dt2 = dt * dt;
  k.p += std::min(dt, config_.tracking.predict_s) * k.v;  // as Predict placed it
  k.P00 += 2.0 * dt * k.P01 + dt2 * k.P11 + 0.25 * q * dt2 * dt2;
  k.P01 += dt * k.P11 + 0.5 * q * dt2 * dt;
  k.P11 += q * dt2;
  CircleObstacle& o = obstacles_[i];
  seen_t_[i] = t;
  // Near the edge of the view a post may be cut, its fit smaller and off by up to its radius:
  // still a measure (dead reckoning alone drifts by the velocity's error, ~1 cm/s, which over
  // the seconds a post spends beside the base was 8 cm inside d_s), but a weak one, with
  // half the radius as its std dev; the radius is then the largest seen (a partial view).
  const bool partial = OutOfView(f.p_W, sensor_W);
  const double noise = partial ? std::max(config_.tracking.noise_m, 0.5 * std::max(o.r, f.r))
                               : config_.tracking.noise_m;
  const double S = k.P00 + noise * noise;  // > 0
  const double K0 = k.P00 / S, K1 = k.P01 / S;
  const Eigen::Vector2d e = f.p_W - k.p;
  k.p += K0 * e;
  k.v += K1 * e;
  k.P11 -= K1 * k.P01;
  k.P00 *= 1.0 - K0;
  k.P01 *= 1.0 - K0;
  o.r = partial ? std::max(o.r, f.r) : f.r;
  const double speed = k.v.norm();
  if (speed > config_.tracking.max_speed_mps) k.v *= config_.tracking.max_speed_mps / speed;
  o.p_W = k.p;
  o.v_W = k.v;
}

void ObstacleMemory::AddCandidate(const CircleObstacle& f, double t) {
  int sightings = 1;
  for (int c = 0; c < num_candidates_; ++c) {
    if ((candidates_[c].circle.p_W - f.p_W).norm() < config_.confirm_gate_m)
      sightings = std::max(sightings, candidates_[c].sightings + 1);
  }
  if (sightings < config_.confirm_scans) {
    if (num_next_ < config_.capacity) next_candidates_[num_next_++] = Candidate{f, sightings};
    return;
  }
  if (size_ >= config_.capacity) return;
  // A new track starts at rest, its velocity unknown up to about half the largest speed.
  const double v0 = 0.5 * config_.tracking.max_speed_mps;
  Track& k = tracks_[size_];
  k.p = f.p_W;
  k.v.setZero();
  k.P00 = config_.tracking.noise_m * config_.tracking.noise_m;
  k.P01 = 0.0;
  k.P11 = v0 * v0;
  obstacles_[size_] = CircleObstacle{f.p_W, f.r, Eigen::Vector2d::Zero()};
  seen_t_[size_] = t;
  ++size_;
}

int ObstacleMemory::UpdateTracks(const CircleObstacle* fresh, int num_fresh,
                                 const Vector3d& sensor_W, const Eigen::Vector2d& base_W,
                                 double t) {
  num_fresh = std::min(num_fresh, config_.capacity);
  for (int i = 0; i < size_; ++i) {
    Predict(i, t);
    match_[i] = -1;
  }
  std::fill_n(used_.begin(), num_fresh, 0);
  // Gated nearest neighbour, one-to-one: the globally nearest free pair first, so that of two
  // posts crossing, each keeps the circle nearest its own prediction. O(n^2 m): n, m ~ 10.
  const double gate2 = config_.tracking.gate_m * config_.tracking.gate_m;
  for (;;) {
    double best = gate2;
    int bi = -1, bj = -1;
    for (int i = 0; i < size_; ++i) {
      if (match_[i] >= 0) continue;
      for (int j = 0; j < num_fresh; ++j) {
        if (used_[j]) continue;
        const double d2 = (fresh[j].p_W - obstacles_[i].p_W).squaredNorm();
        if (d2 < best) best = d2, bi = i, bj = j;
      }
    }
    if (bi < 0) break;
    match_[bi] = bj;
    used_[bj] = 1;
  }
  int kept = 0;
  for (int i = 0; i < size_; ++i) {
    if (match_[i] >= 0) {
      Measure(i, fresh[match_[i]], sensor_W, t);
    } else if (Keep(i, sensor_W, base_W, t) == Kept::kNo) {
      continue;
    }
    obstacles_[kept] = obstacles_[i];
    seen_t_[kept] = seen_t_[i];
    tracks_[kept] = tracks_[i];
    ++kept;
  }
  size_ = kept;
  // The unmatched circles: candidates, confirmed by persistence as in the static memory (no
  // shortcut for overlapping a track: that would be a merge).
  num_next_ = 0;
  for (int j = 0; j < num_fresh; ++j) {
    if (!used_[j]) AddCandidate(fresh[j], t);
  }
  std::swap(candidates_, next_candidates_);
  num_candidates_ = num_next_;
  return size_;
}

}  // namespace mm::control
