#include "mm/sim/lidar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "fan_raycast.h"

namespace mm::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;
// Scan times are compared with this slack so that t = k / rate_hz computed by another route
// (tick * control_period) still counts as due.
constexpr double kTimeTolerance = 1e-9;
// The noise stream's id, mixed into the seed: any other sensor seeded from the same World seed
// draws from a different stream ("lidar" in ASCII).
constexpr std::uint32_t kNoiseStream = 0x6c696461u;
// A beam that hits the robot's own tree (a geom outside the excluded group) is continued past
// the hit, at most this many times; then it reports no return.
constexpr int kMaxPassThrough = 16;
constexpr double kPassThroughStep = 1e-6;  // m past a robot surface before casting again

}  // namespace

Lidar::Lidar(const mjModel* model, int site_id, const LidarConfig& config) : config_(config) {
  ValidateLidarConfig(config_);
  if (model == nullptr) throw std::invalid_argument("Lidar: model is null");
  if (site_id < 0 || site_id >= model->nsite) {
    throw std::invalid_argument("Lidar: site id " + std::to_string(site_id) +
                                " not in the model's [0, " + std::to_string(model->nsite) +
                                ") sites (is there a site named 'lidar'?)");
  }
  site_id_ = site_id;
  site_body_ = model->site_bodyid[site_id];
  // A laser on the world body is static: then every tree is "not the robot".
  robot_root_ = site_body_ > 0 ? model->body_rootid[site_body_] : -1;
  for (int g = 0; g < mjNGROUP; ++g) geom_group_[g] = g == config_.robot_geom_group ? 0 : 1;

  // Beams from -fov/2 in steps of the resolution up to +fov/2 (1081 for 270 deg / 0.25 deg);
  // a full circle leaves out the beam that would repeat the first.
  int n = static_cast<int>(std::floor(config_.fov_rad / config_.resolution_rad + 1e-9)) + 1;
  if ((n - 1) * config_.resolution_rad >= kTwoPi - 1e-9) n -= 1;
  scan_.num_beams = n;
  scan_.angle_min = -0.5 * config_.fov_rad;
  scan_.angle_increment = config_.resolution_rad;
  scan_.range_min = config_.range_min_m;
  scan_.range_max = config_.range_max_m;
  scan_.ranges.assign(n, kNoReturn);
  cos_.resize(n);
  sin_.resize(n);
  dirs_.resize(3 * static_cast<std::size_t>(n));
  first_x_.resize(n);
  first_geom_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double a = scan_.angle_min + i * scan_.angle_increment;
    cos_[i] = std::cos(a);
    sin_[i] = std::sin(a);
  }
  Reset();
}

void Lidar::Reset() {
  std::seed_seq seq{static_cast<std::uint32_t>(config_.seed),
                    static_cast<std::uint32_t>(config_.seed >> 32), kNoiseStream};
  engine_.seed(seq);
  normal_.reset();
  next_scan_ = 0;
  scan_.t = std::numeric_limits<double>::quiet_NaN();
  scan_.sequence = -1;
  std::fill(scan_.ranges.begin(), scan_.ranges.end(), kNoReturn);
  scan_.sensor_pose_W.setZero();
}

const LidarScan& Lidar::Update(const mjModel* model, const mjData* data, double t) {
  if (scan_.sequence >= 0 && t < scan_.t) next_scan_ = 0;  // time went back: a new episode
  const double period = 1.0 / config_.rate_hz;
  if (t >= next_scan_ * period - kTimeTolerance) {
    Capture(model, data, t);
    next_scan_ =
        std::max(next_scan_ + 1, static_cast<long>(std::floor((t + kTimeTolerance) / period)) + 1);
  }
  return scan_;
}

double Lidar::CastBeam(const mjModel* m, const mjData* d, const mjtNum origin[3],
                       const mjtNum dir[3], mjtNum x, int geom) const {
  mjtNum p[3] = {origin[0], origin[1], origin[2]};
  double travelled = 0.0;
  for (int pass = 0; pass <= kMaxPassThrough; ++pass) {
    if (pass > 0) x = mj_ray(m, d, p, dir, geom_group_, 1, site_body_, &geom);
    if (x < 0.0) return -1.0;
    // A hit on the robot itself (a geom left out of the robot group): continue behind it.
    if (robot_root_ >= 0 && geom >= 0 && m->body_rootid[m->geom_bodyid[geom]] == robot_root_) {
      const double step = x + kPassThroughStep;
      for (int k = 0; k < 3; ++k) p[k] += step * dir[k];
      travelled += step;
      if (travelled > config_.range_max_m) return -1.0;
      continue;
    }
    return travelled + x;
  }
  return -1.0;
}

void Lidar::Capture(const mjModel* m, const mjData* d, double t) {
  const mjtNum* origin = d->site_xpos + 3 * site_id_;
  const mjtNum* R = d->site_xmat + 9 * site_id_;  // row-major; columns are the site's axes
  const mjtNum x_axis[3] = {R[0], R[3], R[6]};
  const mjtNum y_axis[3] = {R[1], R[4], R[7]};
  const bool noisy = config_.noise_enabled && config_.noise_std_m > 0.0;
  const int n = scan_.num_beams;
  for (int i = 0; i < n; ++i) {
    // Unit length: x_axis and y_axis are orthonormal (mj_ray does not normalise).
    mjtNum* dir = dirs_.data() + 3 * i;
    for (int k = 0; k < 3; ++k) dir[k] = cos_[i] * x_axis[k] + sin_[i] * y_axis[k];
  }
  // The first hit of every beam: geom by geom (fan_raycast.h), or by mj_ray where the scene has
  // meshes or height fields. Both give mj_ray's hits to the last bit.
  detail::Fan fan;
  fan.origin = origin;
  fan.x_axis = x_axis;
  fan.y_axis = y_axis;
  fan.dirs = dirs_.data();
  fan.num_rays = n;
  fan.angle_min = scan_.angle_min;
  fan.angle_increment = scan_.angle_increment;
  fan.max_distance = config_.range_max_m;
  if (!detail::CastFan(m, d, fan, geom_group_, site_body_, first_x_.data(), first_geom_.data())) {
    for (int i = 0; i < n; ++i) {
      first_x_[i] =
          mj_ray(m, d, origin, dirs_.data() + 3 * i, geom_group_, 1, site_body_, &first_geom_[i]);
    }
  }
  for (int i = 0; i < n; ++i) {
    const double r = CastBeam(m, d, origin, dirs_.data() + 3 * i, first_x_[i], first_geom_[i]);
    // Detection is decided by the true distance (too near or too far: no echo); the reported
    // range then carries the noise, kept inside [range_min, range_max] so that every finite
    // range is valid to a LaserScan consumer.
    if (r < config_.range_min_m || r > config_.range_max_m) {
      scan_.ranges[i] = kNoReturn;
      continue;
    }
    const double noise = noisy ? config_.noise_std_m * normal_(engine_) : 0.0;
    scan_.ranges[i] = std::clamp(r + noise, config_.range_min_m, config_.range_max_m);
  }
  rays_cast_ += scan_.num_beams;
  scan_.t = t;
  ++scan_.sequence;
  scan_.sensor_pose_W = control::Vector3d(origin[0], origin[1], std::atan2(x_axis[1], x_axis[0]));
}

}  // namespace mm::sim
