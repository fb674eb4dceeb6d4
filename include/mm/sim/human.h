// A virtual human pulling the end effector, for admittance experiments (the slalom of Fig. 9
// is driven by a person's hand on the tool) and for tests: a leader point walks along a path at
// a set speed, and the "hand" applies a saturated spring-damper force toward it, plus noise, at
// the tool tip. The force enters the physics through xfrc_applied, so the FT sensor measures it
// like any other contact; the controller is not told about it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "mm/control/fields.h"
#include "mm/sim/config.h"
#include "mm/sim/world.h"

namespace mm::sim {

struct HumanConfig {
  bool enabled = false;
  double stiffness_N_per_m = 300.0;  ///< hand spring toward the leader, >= 0
  double damping_Ns_per_m = 30.0;    ///< on the tip's velocity relative to the leader's, >= 0
  double max_force_N = 40.0;         ///< the force's norm is saturated here, > 0
  /// Leader path: offsets (m, world frame) from the tool tip's position at the start; the
  /// leader starts at the tip itself and walks to path[0], path[1], ... at speed_mps, then
  /// stays at the last point. Empty: the leader stands at the start (the hand holds the tool).
  std::vector<Eigen::Vector3d> path_m;
  double speed_mps = 0.2;     ///< > 0
  double start_time_s = 0.0;  ///< the leader waits at the start until then, >= 0
  /// Hand tremor: each force axis gets a first-order low-pass filtered Gaussian noise of this
  /// standard deviation (N, >= 0) and time constant (s, > 0), seeded.
  double noise_N = 1.0;
  double noise_time_constant_s = 0.2;
};

/// The declaration (mm/control/fields.h): the scenario's human keys, in their order.
template <class A>
void Fields(A& a, HumanConfig& h) {
  using namespace control;
  a.Bool("enabled", &h.enabled, "a virtual human pulling the EE");
  a.Number("stiffness_N_per_m", &h.stiffness_N_per_m, {kNonNegative, "N/m", "hand spring"});
  a.Number("damping_Ns_per_m", &h.damping_Ns_per_m, {kNonNegative, "N s/m", "hand damping"});
  a.Number("max_force_N", &h.max_force_N, {kPositive, "N", "the force's norm is saturated here"});
  a.template VectorList<3>("path_m", &h.path_m,
                           ListSpec{"points", "a list of [x, y, z] offsets (m)",
                                    "leader path, offsets from the start", kMaxListItems, false},
                           VectorSpec{kAny, "m", "offset from the tool tip's start"});
  a.Number("speed_mps", &h.speed_mps, {kPositive, "m/s", "leader speed"});
  a.Number("start_time_s", &h.start_time_s, {kNonNegative, "s", "the leader waits until then"});
  a.Number("noise_N", &h.noise_N, {kNonNegative, "N", "hand tremor std dev"});
  a.Number("noise_time_constant_s", &h.noise_time_constant_s,
           {kPositive, "s", "hand tremor time constant"});
}

/// Throws std::invalid_argument("HumanConfig.<field>: expected ..., found ...") unless the
/// config satisfies its declaration.
void ValidateHumanConfig(const HumanConfig& config);

/// The virtual human in one World (which must outlive it). Never allocates after construction.
class VirtualHuman {
 public:
  /// Resolves the tool body in the world's model; throws std::runtime_error if missing.
  VirtualHuman(const HumanConfig& config, const World& world, std::uint64_t seed);

  /// Starts over: the leader at p_tip_start (world), the noise streams reseeded.
  void Reset(const Eigen::Vector3d& p_tip_start);

  /// The leader's position (world) at time t (s).
  Eigen::Vector3d Leader(double t) const;
  Eigen::Vector3d LeaderVelocity(double t) const;

  /// The hand force for the tip at p_tip with velocity v_tip (world) at time t, noise drawn
  /// once per call; does not touch the world. Saturated to max_force_N.
  Eigen::Vector3d Force(double t, const Eigen::Vector3d& p_tip, const Eigen::Vector3d& v_tip,
                        double dt);

  /// Computes Force() from the world's true tip state and writes it to xfrc_applied of the
  /// tool body as a wrench acting at the tip (a no-op returning zero when disabled). Call once
  /// per control tick before World::Step(); dt is the control period.
  Eigen::Vector3d Apply(double t, double dt, World* world);

  const HumanConfig& config() const { return config_; }
  const Eigen::Vector3d& last_force() const { return last_force_; }

 private:
  HumanConfig config_;
  int tool_body_ = -1;
  int tip_site_ = -1;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> points_;  // absolute leader waypoints, start first
  std::vector<double> arrive_s_;         // leader time at each point
  std::uint64_t seed_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector3d noise_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_force_ = Eigen::Vector3d::Zero();
};

}  // namespace mm::sim
