// The MuJoCo testbed: the simulated robot behind the same interface as the real one. It takes
// velocity commands u (n_u, the robot's inputs) once per control period, follows them like the real robot (latency,
// acceleration limits, a stiff joint servo with gravity compensation), and returns measurements
// (encoders, motion capture, FT 300) with the sensors' noise and rates.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "mm/control/se3.h"
#include "mm/sim/config.h"

namespace mm::sim {

class Lidar;
struct LidarConfig;
struct LidarScan;

/// What the controller sees at one control tick.
struct Measurement {
  double t = 0.0;  ///< s, simulated time of the tick
  /// Joint positions, n_q: [x_b, y_b, theta_b (m, m, rad, world frame, from motion capture,
  /// noisy; none for a fixed base); the arm's joints (rad, encoders, exact)].
  control::VectorNd q = control::VectorNd::Zero(control::kNumJoints);
  /// Wrench [f; tau] (N, N m) that the end effector applies to the environment, world frame
  /// (the convention of mm/control/tasks.h): the FT 300 reading, bias-zeroed at Reset, rotated to
  /// the world frame and negated. tau is about the FT frame origin (0.02 m past the flange), not
  /// the tool tip. Sampled at WorldConfig::ft_rate_hz and held between samples.
  control::Vector6d w_ee = control::Vector6d::Zero();
  double t_ft = 0.0;  ///< s, time stamp of the FT sample held in w_ee
};

/// Throws std::invalid_argument ("WorldConfig: ...") for a configuration World would refuse
/// before loading the model: step sizes, latency, limits, noise, and the servo's stability
/// bound (omega h <= 0.3). The scenario loader calls it so that a bad `sim` section is a file
/// error; World's constructor checks the model-dependent bounds (the foam spring) as well.
void ValidateWorldConfig(const WorldConfig& config);

/// One simulated robot in one MuJoCo world. Not copyable (owns the mjModel and mjData).
///
/// Typical loop: Reset(q0); then every control period Measure(), SetCommand(u), Step().
/// Step, Measure and SetCommand never allocate.
class World {
 public:
  /// Loads the MJCF (config.model_path, or models/ur10_ridgeback.xml) plus config.scene_xml and
  /// resets to q = 0. The robot's joints, motors and sites are config.robot's names. Throws
  /// std::runtime_error naming the file and MuJoCo's message when the model does not load,
  /// listing the joints/sites/sensors/actuators it misses, and
  /// std::invalid_argument for a bad config (e.g. a timestep that does not divide the control
  /// period). Installs process-wide MuJoCo error/warning handlers on first use.
  explicit World(const WorldConfig& config);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Puts the robot at rest at q0 (foam at its static deflection), time 0, no pending commands,
  /// RNG streams reseeded from config.seed (so a reset episode repeats exactly), servo gains
  /// recomputed from the mass matrix at q0, and the FT sensor zeroed there (its bias estimated
  /// from 100 samples at rest, like the authors' wrench.py).
  /// q0 has n_q entries (std::invalid_argument otherwise).
  void Reset(const control::VectorNd& q0);

  /// u (n_u) = [the base's inputs in the BASE frame: vx, vy (m/s), wz (rad/s) for an omni base,
  /// v (m/s), wz for a diff-drive one, none for a fixed one; the arm's joint rates (rad/s)],
  /// clamped to the hardware velocity limits. Held (zero-order hold) until the next call; takes
  /// effect actuation.latency_ticks control periods after the tick at which it is set. Entries
  /// past n_u are ignored; missing ones count as 0.
  void SetCommand(const control::VectorNd& u);

  /// The delay (control periods, clamped into [kMinLatencyTicks, kMaxLatencyTicks]) of the
  /// commands the coming Steps store, until changed again; Reset restores
  /// actuation.latency_ticks. With varying delays the servo follows the newest command that has
  /// arrived (an older one arriving later is stale and ignored), as a driver that drops
  /// out-of-order packets. For injected latency jitter; a constant value changes nothing.
  void SetLatencyTicks(int ticks);

  /// Advances exactly one control period (control_period_s / timestep_s physics steps).
  void Step();

  /// The sensors at the current tick. Noise is drawn once per tick: calling again at the same
  /// tick returns the same values.
  const Measurement& Measure();

  // ---- ground truth, for metrics and later layers -------------------------------------------
  control::Pose TrueEePose() const;  ///< site tool_tip (the foam's surface, moves as it deflects)
  /// The FT sensor's site (the FT 300 measurement frame); the EE's pose without an FT sensor.
  control::Pose TrueFtPose() const;
  control::VectorNd TrueQ() const;  ///< exact [x_b, y_b, theta_b, q_arm], n_q
  control::VectorNd TrueQdot() const;  ///< n_q
  /// The velocity the actuation currently follows (input space, n_u: base frame for the base),
  /// after latency and acceleration limits.
  const control::VectorNd& FollowedVelocity() const { return v_follow_; }
  control::Dims dims() const { return dims_; }  ///< the robot's sizes (config.robot)
  int n_q() const { return dims_.n_q(); }
  int n_u() const { return dims_.n_u(); }
  bool has_ft_sensor() const { return site_ft_ >= 0; }
  double foam_deflection() const;  ///< m, foam slide position (< 0: compressed)
  double time() const { return data_->time; }
  long tick() const { return tick_; }
  int substeps() const { return substeps_; }

  const WorldConfig& config() const { return config_; }
  /// The compiled model. Its collision pairs are listed explicitly where that reproduces
  /// MuJoCo's broadphase (opt.collision = predefined; src/sim/contact_pairs.h): code that
  /// changes geoms' collision bitmasks or contact parameters at run time must set
  /// opt.collision back to mjCOL_ALL first.
  const mjModel* model() const { return model_.get(); }
  /// The state, read-only: the world changes only through its own calls (Step, Reset, the
  /// two setters below), so nothing else can leave it inconsistent.
  const mjData* data() const { return data_.get(); }
  /// Moves mocap body `mocap_id` (a moving post) to (x, y); its height stays the MJCF's.
  void SetMocapXY(int mocap_id, double x, double y);
  /// The force (N) and torque (N m) on `body`, in the world frame at its centre of mass, from
  /// now until the next call (mjData::xfrc_applied): a shove, the virtual human's hand.
  void SetAppliedWrench(int body, const Eigen::Vector3d& force_N, const Eigen::Vector3d& torque_Nm);
  int ee_site_id() const { return site_tool_tip_; }
  int ft_site_id() const { return site_ft_; }
  int lidar_site_id() const { return site_lidar_; }  ///< -1: the robot has no lidar

  /// MuJoCo warnings reported (through mju_user_warning) in this process since start-up.
  static long warning_count();

  // ---- for the layers above, so that they make no MuJoCo call of their own -----------------
  /// The warnings MuJoCo counted in this world's mjData, all kinds summed: this world's own,
  /// even when other worlds run in parallel threads.
  long data_warning_count() const;
  /// Whether the simulation has blown up: MuJoCo found a bad position, velocity or acceleration
  /// (it then resets the state and warns, so a run would go on from the reset pose), or a
  /// position or velocity is not finite.
  bool Diverged() const;
  /// MuJoCo's size parameters (m) of the geom `name` (for a box, its half extents about the
  /// geom's frame), or nullopt when the model has no geom of that name.
  std::optional<Eigen::Vector3d> GeomSize(const std::string& name) const;
  /// A lidar on this world's laser site (Lidar's constructor: throws std::invalid_argument for
  /// a bad config). Needs mm/sim/lidar.h.
  Lidar MakeLidar(const LidarConfig& config) const;
  /// lidar.Update on this world's current state at time t (s). Never allocates.
  const LidarScan& UpdateLidar(Lidar* lidar, double t);
  /// The laser site's position (m, world) at the current state.
  Eigen::Vector3d LidarSitePosition() const;
  /// The x-y extent of the scene's objects at the current state, as {lo, hi} corners (m,
  /// world): every geom but the floor planes and the robot (geom group 2), each grown by its
  /// bounding radius capped at `max_radius_m`, z as the geoms' centres. lo > hi when the scene
  /// has no such geom. For framing cameras.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> SceneExtent(double max_radius_m) const;
  /// The MuJoCo library's version, e.g. "2.2.2" (for provenance records).
  static std::string MujocoVersion();

  /// Servo gains of joint i (0 <= i < n_q) computed at the last Reset (N/m or N m/rad, N s/m or N m s/rad).
  double servo_kp(int i) const { return kp_[i]; }
  double servo_kd(int i) const { return kd_[i]; }

  static constexpr int kMaxLatencyTicks = sim::kMaxLatencyTicks;  // config.h
  static constexpr int kBiasSamples = 100;  ///< FT zeroing at Reset (wrench.py)

 private:
  // The white-box tests (tests/sim/world_test.cc) write into the state to provoke what a run
  // cannot reach on purpose (a non-finite velocity, a MuJoCo warning).
  friend class WorldTestPeer;
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };

  void ResolveIds(const std::string& source);
  void ValidateStability() const;
  void SampleFt(double t);
  void ComputeFtSensors();  // the FT sensors at the current state (sensors are off otherwise)
  control::Vector6d RawFtReading() const;  // sensor frame, sign of the real FT 300

  WorldConfig config_;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  int substeps_ = 0;

  void ResolveJoints(const std::string& source, std::vector<std::string>* missing);
  void ResolveSensors(const std::string& source, std::vector<std::string>* missing);
  void SetAccelerationLimits();
  void HoldWheelsSideways();
  void ZeroFt();           // the FT sensor's bias estimated at rest (Reset)
  double BaseYaw() const;  // rad, 0 for a fixed base  // a diff-drive base's no-slip wheels, after each physics step

  // The robot's sizes, and its state in fixed-capacity vectors (control::VectorNd: no heap,
  // so Step, Measure and SetCommand allocate nothing for any robot). Joint-space vectors have
  // n_q entries, input-space ones n_u.
  control::Dims dims_;
  std::vector<std::string> joint_names_;  // n_q, the controller's order (set-up only)
  // MuJoCo ids and addresses, robot joints in the controller's order.
  std::array<int, control::kMaxDofs> qpos_adr_{}, dof_adr_{}, actuator_{};
  std::array<double, control::kMaxDofs> model_damping_{};  // the MJCF's own joint damping
  int foam_qpos_adr_ = -1, foam_dof_adr_ = -1;
  int site_tool_tip_ = -1, site_ft_ = -1, site_lidar_ = -1;
  int force_adr_ = -1, torque_adr_ = -1;
  control::VectorNd velocity_limit_;  // n_u

  // Actuation state.
  std::array<control::VectorNd, kMaxLatencyTicks + 1> pending_{};  // ring (n_u), by tick
  std::array<int, kMaxLatencyTicks + 1> pending_latency_{};        // each pending command's delay
  int latency_ = 1;                                         // delay of the next stored command
  control::VectorNd command_;   // n_u, the latest SetCommand
  control::VectorNd v_follow_;  // n_u, followed input velocity
  control::VectorNd q_target_;  // n_q, servo reference position
  control::VectorNd qdot_ref_;  // n_q, servo reference velocity
  std::vector<double> accel_scratch_, inertial_scratch_, qvel_scratch_;  // nv, sized once
  control::VectorNd accel_limit_;  // n_u
  control::VectorNd kp_, kd_;      // n_q
  control::VectorNd effort_;       // n_q: N, N m (the MJCF's ctrlrange)
  control::VectorNd max_error_;    // n_q: anti-windup, effort / kp
  long tick_ = 0;

  // Sensors. One RNG stream per sensor, so that enabling one leaves the others unchanged.
  // Each has its own distribution too: std::normal_distribution caches a second variate.
  struct NoiseStream {
    std::mt19937_64 engine;
    std::normal_distribution<double> normal{0.0, 1.0};
    void Seed(std::uint64_t seed, std::uint64_t stream);
    double operator()() { return normal(engine); }
  };
  NoiseStream mocap_noise_, ft_noise_, ft_bias_noise_;
  control::Vector6d ft_bias_ = control::Vector6d::Zero();  // true sensor bias
  control::Vector6d ft_zero_ = control::Vector6d::Zero();  // offset removed by zeroing
  long ft_next_sample_ = 0;  // index k of the next FT sample, due at k / ft_rate_hz
  control::Vector6d ft_held_ = control::Vector6d::Zero();  // latest sample, as w_ee
  double ft_held_t_ = 0.0;
  Measurement measurement_;
  long measured_tick_ = -1;
};

}  // namespace mm::sim
