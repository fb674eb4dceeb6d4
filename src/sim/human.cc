#include "mm/sim/human.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace mm::sim {
namespace {

// The body that carries the hand's force: the tool rod (in the FT sensor's subtree, so the FT
// 300 measures it; not the foam, whose slide would soak up the axial part).
constexpr const char* kToolBody = "tool_rod";
constexpr const char* kTipSite = "tool_tip";

}  // namespace

VirtualHuman::VirtualHuman(const HumanConfig& config, const World& world, std::uint64_t seed)
    : config_(config), seed_(seed) {
  ValidateHumanConfig(config_);
  tool_body_ = mj_name2id(world.model(), mjOBJ_BODY, kToolBody);
  tip_site_ = mj_name2id(world.model(), mjOBJ_SITE, kTipSite);
  if (tool_body_ < 0 || tip_site_ < 0) {
    throw std::runtime_error(std::string("VirtualHuman: the world's model has no body '") +
                             kToolBody + "' or site '" + kTipSite + "'");
  }
  points_.resize(config_.path_m.size() + 1);
  arrive_s_.resize(points_.size());
  Reset(world.TrueEePose().p);
}

void VirtualHuman::Reset(const Eigen::Vector3d& p_tip_start) {
  start_ = p_tip_start;
  points_[0] = start_;
  arrive_s_[0] = config_.start_time_s;
  for (std::size_t i = 0; i < config_.path_m.size(); ++i) {
    points_[i + 1] = start_ + config_.path_m[i];
    arrive_s_[i + 1] = arrive_s_[i] + (points_[i + 1] - points_[i]).norm() / config_.speed_mps;
  }
  // A stream of its own (distinct from World's sensor streams for the same seed).
  std::seed_seq seq{static_cast<std::uint32_t>(seed_), static_cast<std::uint32_t>(seed_ >> 32),
                    std::uint32_t{101}};
  engine_.seed(seq);
  normal_.reset();
  noise_.setZero();
  last_force_.setZero();
}

Eigen::Vector3d VirtualHuman::Leader(double t) const {
  if (!(t > arrive_s_[0])) return points_[0];
  for (std::size_t i = 1; i < points_.size(); ++i) {
    if (t < arrive_s_[i]) {
      const double span = arrive_s_[i] - arrive_s_[i - 1];
      const double a = span > 0.0 ? (t - arrive_s_[i - 1]) / span : 1.0;
      return points_[i - 1] + a * (points_[i] - points_[i - 1]);
    }
  }
  return points_.back();
}

Eigen::Vector3d VirtualHuman::LeaderVelocity(double t) const {
  if (!(t > arrive_s_[0])) return Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i < points_.size(); ++i) {
    if (t < arrive_s_[i]) {
      const Eigen::Vector3d d = points_[i] - points_[i - 1];
      const double n = d.norm();
      return n > 0.0 ? Eigen::Vector3d(config_.speed_mps * d / n) : Eigen::Vector3d::Zero();
    }
  }
  return Eigen::Vector3d::Zero();
}

Eigen::Vector3d VirtualHuman::Force(double t, const Eigen::Vector3d& p_tip,
                                    const Eigen::Vector3d& v_tip, double dt) {
  // Low-pass filtered noise with a stationary standard deviation of noise_N: x <- a x + b w,
  // a = exp(-dt / tau), b = sigma sqrt(1 - a^2).
  const double a = std::exp(-dt / config_.noise_time_constant_s);
  const double b = config_.noise_N * std::sqrt(std::max(0.0, 1.0 - a * a));
  for (int k = 0; k < 3; ++k) noise_[k] = a * noise_[k] + b * normal_(engine_);
  Eigen::Vector3d f = config_.stiffness_N_per_m * (Leader(t) - p_tip) +
                      config_.damping_Ns_per_m * (LeaderVelocity(t) - v_tip) + noise_;
  const double n = f.norm();
  if (n > config_.max_force_N) f *= config_.max_force_N / n;  // saturated hand
  if (!f.allFinite()) f.setZero();
  last_force_ = f;
  return f;
}

Eigen::Vector3d VirtualHuman::Apply(double t, double dt, World* world) {
  if (!config_.enabled) {
    world->SetAppliedWrench(tool_body_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    last_force_.setZero();
    return last_force_;
  }
  const mjModel* m = world->model();
  const mjData* d = world->data();
  const Eigen::Vector3d p_tip = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * tip_site_);
  // Tip velocity: the tool body's linear velocity at the tip (mj_objectVelocity, world frame).
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, tip_site_, vel, 0);
  const Eigen::Vector3d v_tip(vel[3], vel[4], vel[5]);
  const Eigen::Vector3d f = Force(t, p_tip, v_tip, dt);
  // xfrc_applied acts at the body's centre of mass: add the moment that moves it to the tip.
  const Eigen::Vector3d com = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * tool_body_);
  world->SetAppliedWrench(tool_body_, f, (p_tip - com).cross(f));
  return f;
}

}  // namespace mm::sim
