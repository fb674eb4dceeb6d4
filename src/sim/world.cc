#include "mm/sim/world.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mm/control/data_dir.h"
#include "mm/control/planar.h"
#include "mm/sim/lidar.h"
#include "contact_pairs.h"
#include "model_cache.h"

namespace mm::sim {
namespace {

using control::BaseType;
using control::VectorNd;
using control::Vector6d;

// A moving base's joints, first in the controller's order (mjcf_robot.cc writes them); the
// MJCF's actuators carry the joints' names.
constexpr std::array<const char*, 3> kBaseJointNames = {"base_x_joint", "base_y_joint",
                                                        "base_yaw_joint"};
constexpr const char* kFoamJoint = "foam_joint";  // optional: a rigid tool has none
constexpr const char* kForceSensor = "ft_force";
constexpr const char* kTorqueSensor = "ft_torque";
constexpr const char* kVelocityLimit = "mm_velocity_limit";

// The foam's stability bound, checked at construction (see ValidateStability); the servo's,
// kMaxServoOmegaH, is WorldConfig's rule (config.h).
constexpr double kMaxFoamOmegaH = 1.0;

// MuJoCo's handlers take a message only, no user pointer, so the count is process-wide.
std::atomic<long> g_warning_count{0};

// MuJoCo 2.2's default error handler waits for Enter; a batch run must fail instead. Throwing
// through MuJoCo's C frames is undefined, so report and exit.
void ErrorHandler(const char* message) {
  std::fprintf(stderr, "mujoco error: %s\n", message);
  std::fflush(stderr);
  std::exit(2);
}

void WarningHandler(const char* message) {
  g_warning_count.fetch_add(1, std::memory_order_relaxed);
  std::fprintf(stderr, "mujoco warning: %s\n", message);
}

// Once per process, and only where the application has not installed its own.
void InstallHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (mju_user_error == nullptr) mju_user_error = ErrorHandler;
    if (mju_user_warning == nullptr) mju_user_warning = WarningHandler;
  });
}

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string DefaultModelPath() { return control::DataDir() + "/models/ur10_ridgeback.xml"; }

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("mujoco model '" + path + "': cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Compiles MJCF `text` as if it were the file `path`: a virtual file of the same name, so that
// relative asset paths still resolve from the model's folder. nullptr and `error` on failure.
mjModel* CompileText(const std::string& path, const std::string& text, char* error, int size) {
  // mjVFS holds 2000 file names of 1000 chars: too big for the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), path.c_str(), static_cast<int>(text.size())) != 0) {
    std::snprintf(error, size, "cannot create a virtual file (a path of 1000 chars or more?)");
    return nullptr;
  }
  const int index = mj_findFileVFS(vfs.get(), path.c_str());
  std::memcpy(vfs->filedata[index], text.data(), text.size());
  mjModel* model = mj_loadXML(path.c_str(), vfs.get(), error, size);
  mj_deleteVFS(vfs.get());
  return model;
}

// The model file, with `scene_xml` inserted before its last </worldbody>; then compiled once
// more with its collision pairs listed explicitly (contact_pairs.h), where that reproduces
// MuJoCo's dynamic detection.
mjModel* CompileModel(const std::string& path, const std::string& scene_xml, std::string text,
                      bool from_text) {
  char error[1024] = "";
  if (!scene_xml.empty()) {
    const size_t at = text.rfind("</worldbody>");
    if (at == std::string::npos) {
      throw std::runtime_error("mujoco model '" + path +
                               "': no </worldbody> to insert WorldConfig::scene_xml before");
    }
    text.insert(at, scene_xml + "\n");
  }
  mjModel* model = scene_xml.empty() && !from_text
                       ? mj_loadXML(path.c_str(), nullptr, error, sizeof error)
                       : CompileText(path, text, error, sizeof error);
  if (model == nullptr) {
    throw std::runtime_error("mujoco model '" + path + "'" +
                             (scene_xml.empty() ? "" : " (with WorldConfig::scene_xml inserted)") +
                             ": " + error);
  }
  const std::string pairs = detail::ExplicitPairsXml(model);
  const size_t end = text.rfind("</mujoco>");
  if (pairs.empty() || end == std::string::npos) return model;
  text.insert(end, pairs);
  mjModel* listed = CompileText(path, text, error, sizeof error);
  // Neither can fail for pairs of named geoms of a model that compiled; if one did, dynamic
  // detection is still right, only slower.
  if (listed == nullptr) return model;
  if (!detail::MatchDynamicDetection(listed)) {
    mj_deleteModel(listed);
    return model;
  }
  mj_deleteModel(model);
  listed->opt.collision = mjCOL_PAIR;
  return listed;
}

// The model file (or `model_xml`, named `path`) with the scene inserted, compiled once per
// process (model_cache.h).
mjModel* LoadModel(const std::string& path, const std::string& model_xml,
                   const std::string& scene_xml) {
  const bool from_text = !model_xml.empty();
  // Reading the file also gives a clear message for a missing one.
  std::string text = from_text ? model_xml : ReadFile(path);
  const std::string key = text + '\0' + scene_xml;
  return detail::CachedModelCopy(
      path, key, [&] { return CompileModel(path, scene_xml, text, from_text); });
}

bool OnlyForceTorqueSensors(const mjModel* m) {
  for (int i = 0; i < m->nsensor; ++i) {
    if (m->sensor_type[i] != mjSENS_FORCE && m->sensor_type[i] != mjSENS_TORQUE) return false;
  }
  return true;
}

Eigen::Matrix3d SiteRotation(const mjData* d, int site) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
}

control::Pose SitePose(const mjData* d, int site) {
  control::Pose X;
  X.p = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  X.q = control::Quaterniond(SiteRotation(d, site)).normalized();
  return X;
}

}  // namespace

void World::NoiseStream::Seed(std::uint64_t seed, std::uint64_t stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stream)};
  engine.seed(seq);
  normal.reset();
}

World::World(const WorldConfig& config) : config_(config) {
  InstallHandlers();
  ValidateWorldConfig(config_);
  const std::string path = config_.model_path.empty() ? DefaultModelPath() : config_.model_path;
  model_.reset(LoadModel(path, config_.model_xml, config_.scene_xml));
  model_->opt.timestep = config_.timestep_s;
  // The FT sensors, read only at the FT rate (SampleFt), are evaluated then (ComputeFtSensors):
  // the acceleration stage they need (mj_rnePostConstraint) would otherwise run in every physics
  // step. Only where they are the model's only sensors (ours): no other state depends on them.
  if (OnlyForceTorqueSensors(model_.get())) model_->opt.disableflags |= mjDSBL_SENSOR;
  substeps_ = static_cast<int>(std::lround(config_.control_period_s / config_.timestep_s));
  dims_ = config_.robot.dims();
  if (dims_.n_q() > control::kMaxDofs || dims_.n_u() > control::kMaxDofs) {
    throw std::invalid_argument("WorldConfig.robot: expected at most " +
                                std::to_string(control::kMaxDofs) + " joints, found " +
                                std::to_string(dims_.n_q()));
  }
  for (int i = 0; i < dims_.n_q_base(); ++i) joint_names_.push_back(kBaseJointNames[i]);
  for (const std::string& j : config_.robot.arm_joints) joint_names_.push_back(j);
  ResolveIds(path);
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw std::runtime_error("mujoco model '" + path + "': mj_makeData failed");
  accel_scratch_.assign(model_->nv, 0.0);
  inertial_scratch_.assign(model_->nv, 0.0);
  qvel_scratch_.assign(model_->nv, 0.0);

  SetAccelerationLimits();
  Reset(VectorNd::Zero(dims_.n_q()));
  ValidateStability();
}

// The robot file's limits where config.robot has them, else the scenario's actuation section
// (the default robot's).
void World::SetAccelerationLimits() {
  const ActuationConfig& a = config_.actuation;
  const WorldRobot& r = config_.robot;
  const int n_ub = dims_.n_u_base(), n_arm = dims_.n_arm;
  auto check = [](const char* key, std::size_t found, int expected) {
    if (found == 0 || found == static_cast<std::size_t>(expected)) return;
    throw std::invalid_argument("WorldConfig.robot." + std::string(key) + ": expected " +
                                std::to_string(expected) + " values, found " +
                                std::to_string(found));
  };
  check("base_accel_limit", r.base_accel_limit.size(), n_ub);
  check("arm_accel_limit", r.arm_accel_limit.size(), n_arm);
  accel_limit_.resize(dims_.n_u());
  if (!r.base_accel_limit.empty()) {
    for (int i = 0; i < n_ub; ++i) accel_limit_[i] = r.base_accel_limit[i];
  } else if (dims_.base == BaseType::kOmni) {
    accel_limit_.head<3>() = a.base_accel_limit;
  } else if (dims_.base == BaseType::kDiffDrive) {
    accel_limit_.head<2>() << a.base_accel_limit[0], a.base_accel_limit[2];
  }
  for (int j = 0; j < n_arm; ++j) {
    accel_limit_[n_ub + j] = r.arm_accel_limit.empty() ? a.arm_accel_limit : r.arm_accel_limit[j];
  }
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

namespace {

// World writes joint torques into ctrl: a unit-gear motor on joint `j`.
void CheckMotor(const mjModel* m, int act, int j, const char* joint, const std::string& source) {
  if (m->actuator_trntype[act] != mjTRN_JOINT || m->actuator_trnid[2 * act] != j ||
      m->actuator_gear[6 * act] != 1.0 || m->actuator_dyntype[act] != mjDYN_NONE ||
      m->actuator_gaintype[act] != mjGAIN_FIXED || m->actuator_gainprm[mjNGAIN * act] != 1.0 ||
      m->actuator_biastype[act] != mjBIAS_NONE) {
    throw std::runtime_error("mujoco model '" + source + "': actuator '" + joint +
                             "' must be <motor joint=\"" + joint + "\"/> with gear 1");
  }
}

[[noreturn]] void ThrowMissing(const std::vector<std::string>& missing,
                               const std::string& source, const WorldRobot& r, int n_q, int n_u) {
  std::string list;
  for (size_t i = 0; i < missing.size(); ++i) list += (i ? ", " : "") + missing[i];
  const std::string ft = r.ft_site.empty() ? "" : ", sensors ft_force (force) and ft_torque "
                                                  "(torque) at site " + r.ft_site;
  throw std::runtime_error(
      "mujoco model '" + source + "': missing " + list + "; mm::sim needs the robot's " +
      std::to_string(n_q) + " joints, a unit-gear <motor> named like each joint, the sites of "
      "WorldConfig::robot" + ft + ", and <numeric name=\"mm_velocity_limit\"> with " +
      std::to_string(n_u) + " values");
}

void CheckFtSensors(const mjModel* m, int force, int torque, int site_ft,
                    const std::string& source, const std::string& site) {
  if (m->sensor_type[force] != mjSENS_FORCE || m->sensor_type[torque] != mjSENS_TORQUE ||
      m->sensor_objid[force] != site_ft || m->sensor_objid[torque] != site_ft) {
    throw std::runtime_error("mujoco model '" + source +
                             "': ft_force / ft_torque must be force / torque sensors at site " +
                             site);
  }
}

}  // namespace

void World::ResolveIds(const std::string& source) {
  std::vector<std::string> missing;
  ResolveJoints(source, &missing);
  ResolveSensors(source, &missing);
}

void World::ResolveJoints(const std::string& source, std::vector<std::string>* missing) {
  const mjModel* m = model_.get();
  effort_.resize(dims_.n_q());
  for (int i = 0; i < dims_.n_q(); ++i) {
    const char* name = joint_names_[i].c_str();
    const int j = mj_name2id(m, mjOBJ_JOINT, name);
    if (j < 0) {
      missing->push_back(std::string("joint '") + name + "'");
      continue;
    }
    if (m->jnt_type[j] != mjJNT_SLIDE && m->jnt_type[j] != mjJNT_HINGE) {
      throw std::runtime_error("mujoco model '" + source + "': joint '" + name +
                               "' must be a slide or hinge joint");
    }
    qpos_adr_[i] = m->jnt_qposadr[j];
    dof_adr_[i] = m->jnt_dofadr[j];
    model_damping_[i] = m->dof_damping[dof_adr_[i]];
    const int act = mj_name2id(m, mjOBJ_ACTUATOR, name);
    if (act < 0) {
      missing->push_back(std::string("actuator '") + name + "'");
      continue;
    }
    CheckMotor(m, act, j, name, source);
    actuator_[i] = act;
    // The MJCF's ctrlrange is the joint's effort. World saturates the servo torque itself (see
    // Step: ctrl also carries the kd v term that cancels the implicit damping), so MuJoCo must
    // not clamp ctrl.
    effort_[i] = m->actuator_ctrllimited[act]
                     ? std::min(-m->actuator_ctrlrange[2 * act], m->actuator_ctrlrange[2 * act + 1])
                     : std::numeric_limits<double>::infinity();
    model_->actuator_ctrllimited[act] = 0;
  }
}

void World::ResolveSensors(const std::string& source, std::vector<std::string>* missing) {
  const mjModel* m = model_.get();
  const WorldRobot& r = config_.robot;
  auto find = [&](int type, const std::string& name, const char* kind) {
    const int id = mj_name2id(m, type, name.c_str());
    if (id < 0) missing->push_back(std::string(kind) + " '" + name + "'");
    return id;
  };
  site_tool_tip_ = find(mjOBJ_SITE, r.ee_site, "site");
  int force = -1, torque = -1;
  if (!r.ft_site.empty()) {
    site_ft_ = find(mjOBJ_SITE, r.ft_site, "site");
    force = find(mjOBJ_SENSOR, kForceSensor, "force sensor");
    torque = find(mjOBJ_SENSOR, kTorqueSensor, "torque sensor");
  }
  if (!r.lidar_site.empty()) site_lidar_ = find(mjOBJ_SITE, r.lidar_site, "site");
  const int limit = find(mjOBJ_NUMERIC, kVelocityLimit, "custom numeric");
  if (!missing->empty()) ThrowMissing(*missing, source, r, dims_.n_q(), dims_.n_u());
  if (site_ft_ >= 0) {
    CheckFtSensors(m, force, torque, site_ft_, source, r.ft_site);
    force_adr_ = m->sensor_adr[force];
    torque_adr_ = m->sensor_adr[torque];
  }
  const int n_u = dims_.n_u();
  if (m->numeric_size[limit] != n_u) {
    throw std::runtime_error("mujoco model '" + source + "': mm_velocity_limit has " +
                             std::to_string(m->numeric_size[limit]) + " values, expected " +
                             std::to_string(n_u) + " (the robot's inputs)");
  }
  velocity_limit_.resize(n_u);
  for (int i = 0; i < n_u; ++i) velocity_limit_[i] = m->numeric_data[m->numeric_adr[limit] + i];

  const int foam = mj_name2id(m, mjOBJ_JOINT, kFoamJoint);
  if (foam >= 0) {
    if (m->jnt_type[foam] != mjJNT_SLIDE) {
      throw std::runtime_error("mujoco model '" + source + "': foam_joint must be a slide joint");
    }
    foam_qpos_adr_ = m->jnt_qposadr[foam];
    foam_dof_adr_ = m->jnt_dofadr[foam];
    if (config_.foam_stiffness_N_per_m > 0.0) {
      model_->jnt_stiffness[foam] = config_.foam_stiffness_N_per_m;
    }
  } else if (config_.foam_stiffness_N_per_m > 0.0) {
    throw std::runtime_error("mujoco model '" + source +
                             "': foam_stiffness_N_per_m is set but the model has no foam_joint");
  }
}

// Explicit integration of the servo's stiffness: each mode of the coupled arm obeys
// e'' = -lambda w^2 e with lambda an eigenvalue of M^-1 diag(M) (at most ~18 over 2000 random
// arm configurations of this robot, 3.9 at the standard home), so the effective w h is up to
// sqrt(18) w h; semi-implicit Euler is stable below 2. The bound w h <= 0.3 (10 Hz: h <= 4.8 ms)
// keeps that at <= 1.3. The damping is implicit (see Reset) and needs no bound. The foam's spring
// is explicit too: w_f = sqrt(k / m_axial) must satisfy w_f h <= 1.
void World::ValidateStability() const {
  const mjModel* m = model_.get();
  const double h = m->opt.timestep;
  if (foam_dof_adr_ >= 0) {
    const int joint = m->dof_jntid[foam_dof_adr_];
    const double mass = data_->qM[m->dof_Madr[foam_dof_adr_]];
    const double wf = std::sqrt(m->jnt_stiffness[joint] / mass) * h;
    if (wf > kMaxFoamOmegaH) {
      throw std::invalid_argument("WorldConfig: timestep_s = " + Num(h) +
                                  " s is too long for the foam spring (omega h = " + Num(wf) +
                                  " > " + Num(kMaxFoamOmegaH) + "); use 0.002 or 0.001");
    }
  }
}

void World::Reset(const VectorNd& q0) {
  const int n_q = dims_.n_q();
  if (q0.size() != n_q) {
    throw std::invalid_argument("World::Reset: expected q0 of " + std::to_string(n_q) +
                                " entries (the robot's n_q), found " + std::to_string(q0.size()));
  }
  const mjModel* m = model_.get();
  mjModel* mutable_model = model_.get();  // World owns it: gains live in dof_damping
  mjData* d = data_.get();
  mj_resetData(m, d);
  for (int i = 0; i < n_q; ++i) d->qpos[qpos_adr_[i]] = q0[i];
  mj_forward(m, d);

  // Foam at its static deflection under its own weight: gravity on a slide is independent of
  // its position, so one step of -k (x - x_spring) = bias is exact.
  if (foam_qpos_adr_ >= 0) {
    const int joint = m->dof_jntid[foam_dof_adr_];
    const double k = m->jnt_stiffness[joint];
    if (k > 0.0) {
      d->qpos[foam_qpos_adr_] = m->qpos_spring[foam_qpos_adr_] - d->qfrc_bias[foam_dof_adr_] / k;
      mj_forward(m, d);
    }
  }

  // Decentralised servo gains, like an industrial joint controller tuned per axis: each joint is
  // a critically damped (by default) second-order system of the configured bandwidth about its
  // own inertia M_ii at q0. The derivative gain is installed as joint damping, which MuJoCo's
  // Euler integrator treats implicitly: the stiff damping of the light wrist joints (coupled to
  // the heavy ones, see ValidateStability) then cannot destabilise the step. Step adds the rest
  // of the servo torque (stiffness, velocity error, feed-forward) through ctrl.
  const double w = 2.0 * M_PI * config_.actuation.servo_frequency_hz;
  const double zeta = config_.actuation.servo_damping_ratio;
  kp_.resize(n_q);
  kd_.resize(n_q);
  max_error_.resize(n_q);
  for (int i = 0; i < n_q; ++i) {
    const int dof = dof_adr_[i];
    const double inertia = d->qM[m->dof_Madr[dof]];
    kp_[i] = inertia * w * w;
    kd_[i] = 2.0 * zeta * w * inertia;
    mutable_model->dof_damping[dof] = model_damping_[i] + kd_[i];
    max_error_[i] = effort_[i] / kp_[i];        // anti-windup bound, see Step
    d->ctrl[actuator_[i]] = d->qfrc_bias[dof];  // gravity held from the start: at rest, qacc = 0
  }
  mj_forward(m, d);  // static state: the FT reading below is the tool's weight alone
  ComputeFtSensors();

  tick_ = 0;
  const int n_u = dims_.n_u();
  for (auto& u : pending_) u.setZero(n_u);
  latency_ = config_.actuation.latency_ticks;
  pending_latency_.fill(latency_);
  command_.setZero(n_u);
  v_follow_.setZero(n_u);
  qdot_ref_.setZero(n_q);
  q_target_.resize(n_q);
  for (int i = 0; i < n_q; ++i) q_target_[i] = d->qpos[qpos_adr_[i]];
  measured_tick_ = -1;

  mocap_noise_.Seed(config_.seed, 1);
  ft_noise_.Seed(config_.seed, 2);
  ft_bias_noise_.Seed(config_.seed, 3);

  ZeroFt();
}

// FT zeroing, as on the real robot: the sensor has an unknown constant bias; at rest, the mean
// of kBiasSamples readings (weight + bias + noise) is subtracted from every later reading.
void World::ZeroFt() {
  const NoiseConfig& z = config_.noise;
  ft_zero_ = RawFtReading();
  ft_bias_.setZero();
  if (z.enabled) {
    Vector6d sigma_bias, sigma;
    sigma_bias << Eigen::Vector3d::Constant(z.ft_bias_force_N),
        Eigen::Vector3d::Constant(z.ft_bias_torque_Nm);
    sigma << z.ft_force_N, z.ft_torque_Nm;
    for (int k = 0; k < 6; ++k) ft_bias_[k] = sigma_bias[k] * ft_bias_noise_();
    Vector6d mean_noise = Vector6d::Zero();
    for (int s = 0; s < kBiasSamples; ++s) {
      for (int k = 0; k < 6; ++k) mean_noise[k] += sigma[k] * ft_bias_noise_();
    }
    ft_zero_ += ft_bias_ + mean_noise / kBiasSamples;
  }
  ft_next_sample_ = 0;
  SampleFt(0.0);
}

// The base's yaw for B(q); a fixed base has none (its map ignores the rotation).
double World::BaseYaw() const { return dims_.n_q_base() == 3 ? data_->qpos[qpos_adr_[2]] : 0.0; }

void World::SetCommand(const VectorNd& u) {
  for (int i = 0; i < dims_.n_u(); ++i) {
    // A non-finite command would poison the physics state for good; the real drivers reject it
    // too. Treat it as a stop on that axis.
    const double v = i < u.size() && std::isfinite(u[i]) ? u[i] : 0.0;
    command_[i] = std::clamp(v, -velocity_limit_[i], velocity_limit_[i]);
  }
}

void World::SetLatencyTicks(int ticks) {
  latency_ = std::clamp(ticks, kMinLatencyTicks, kMaxLatencyTicks);
}

namespace {

constexpr int kCommandRing = World::kMaxLatencyTicks + 1;

// The newest command that has arrived: set `age` ticks ago with a delay <= age. With one
// constant delay L that is the command of tick - L (zero before it).
VectorNd ArrivedCommand(const std::array<VectorNd, kCommandRing>& pending,
                        const std::array<int, kCommandRing>& delays, long tick, int n_u) {
  for (long age = kMinLatencyTicks; age <= World::kMaxLatencyTicks && age <= tick; ++age) {
    const long slot = (tick - age) % kCommandRing;
    if (delays[slot] <= age) return pending[slot];
  }
  return VectorNd::Zero(n_u);
}

// mj_step2 computed the acceleration-stage sensors with the explicit qacc, before Euler's
// implicit damping correction; with the servo's stiff damping they would see a wrong
// acceleration of the tool (up to several times the real one in the coupled modes). This sets
// qacc to the acceleration actually integrated from qvel_before over h, to recompute them.
void SetIntegratedAcceleration(const mjModel* m, mjData* d, const double* qvel_before,
                               double h) {
  for (int k = 0; k < m->nv; ++k) d->qacc[k] = (d->qvel[k] - qvel_before[k]) / h;
}

}  // namespace

void World::Step() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  pending_[tick_ % kCommandRing] = command_;
  pending_latency_[tick_ % kCommandRing] = latency_;
  const int n_q = dims_.n_q(), n_u = dims_.n_u();
  const VectorNd u = ArrivedCommand(pending_, pending_latency_, tick_, n_u);

  const double h = m->opt.timestep;
  const double ft_period = 1.0 / config_.ft_rate_hz;
  for (int s = 0; s < substeps_; ++s) {
    const double t0 = d->time;
    mj_step1(m, d);  // positions, velocities, qfrc_bias at t0

    // Followed velocity: toward the delayed command, at most at the acceleration limits (the
    // base's in its own frame).
    for (int i = 0; i < n_u; ++i) {
      const double dv_max = accel_limit_[i] * h;
      v_follow_[i] += std::clamp(u[i] - v_follow_[i], -dv_max, dv_max);
    }
    // qdot_ref(t0 + h) = B(yaw) v, (1), with the yaw the base really has, and the reference
    // acceleration that takes qdot_ref(t0) there in this step. A diff-drive base's B has no
    // sideways column: its reference never slides sideways, and the stiff servo holds it there.
    const VectorNd qdot_next =
        control::ApplyInputMap(dims_.base, control::PlanarRotation(BaseYaw()), v_follow_);
    const VectorNd qddot_ref = (qdot_next - qdot_ref_) / h;

    // Inertial feed-forward M(q) qddot_ref (robot dofs only; the passive foam and any free
    // objects get zero): like the model-based feed-forward of the UR controller, it cancels
    // the coupling between joints (a heavy joint's acceleration would otherwise shake the light
    // wrists, whose own diag(M) gains are small), so in free motion the joints follow the
    // acceleration-limited command exactly and the PD only rejects disturbances (contact,
    // foam, saturation).
    for (int i = 0; i < n_q; ++i) accel_scratch_[dof_adr_[i]] = qddot_ref[i];
    mj_mulM(m, d, inertial_scratch_.data(), accel_scratch_.data());

    for (int i = 0; i < n_q; ++i) {
      const int dof = dof_adr_[i];
      const double q = d->qpos[qpos_adr_[i]], v = d->qvel[dof];
      // Stiff PD on the reference at t0, feed-forward, bias compensation; saturated at the
      // joint's effort as a drive would.
      const double tau = std::clamp(kp_[i] * (q_target_[i] - q) + kd_[i] * (qdot_ref_[i] - v) +
                                        inertial_scratch_[dof] + d->qfrc_bias[dof],
                                    -effort_[i], effort_[i]);
      // The joint damping kd applies -kd v(t0 + h), implicitly; adding kd (v + h qddot_ref)
      // makes the net force tau - kd (v(t0 + h) - v - h qddot_ref): the servo torque, plus an
      // implicit damping of only the deviation from the predicted velocity. That is what keeps
      // the stiff damping of the light joints stable, and it vanishes while tracking exactly.
      d->ctrl[actuator_[i]] = tau + kd_[i] * (v + h * qddot_ref[i]);
      // Reference at t0 + h, semi-implicit like MuJoCo's Euler. Anti-windup: while blocked
      // (contact), the target stops where the servo saturates instead of integrating on
      // (docs/sources.md §4, the intvelocity pitfall), so the arm does not jump when released.
      // The bound is on the servo's error at t0, before the target advances: bounding
      // q_target(t0 + h) - q(t0) instead also capped the reference speed at max_error / h in
      // free motion (the base's 0.75 m/s at h = 2 ms, under its 1.1 m/s limit; 0.38 at 4 ms).
      const double error = q_target_[i] - q;
      q_target_[i] += h * qdot_next[i];
      if (std::abs(error) > max_error_[i]) {
        q_target_[i] = q + std::copysign(max_error_[i], error) + h * qdot_next[i];
      }
    }
    qdot_ref_ = qdot_next;
    const bool sample_ft = t0 >= ft_next_sample_ * ft_period - 1e-9;
    if (sample_ft) std::copy(d->qvel, d->qvel + m->nv, qvel_scratch_.begin());
    mj_step2(m, d);  // integrate to t0 + h
    if (dims_.base == BaseType::kDiffDrive) HoldWheelsSideways();
    if (sample_ft) {
      SetIntegratedAcceleration(m, d, qvel_scratch_.data(), h);
      ComputeFtSensors();
      SampleFt(t0);
    }
  }
  ++tick_;
  // Exact tick times (summing h drifts by rounding), and positions consistent with qpos for
  // the ground-truth accessors and later layers (mj_step2 leaves them at t0 of the last step).
  d->time = tick_ * config_.control_period_s;
  mj_kinematics(m, d);
  mj_comPos(m, d);
}

// The servo's reference never moves a differential-drive base sideways (B(q) has no sideways
// column), but its x-y feedback corrects errors in any direction and the arm's reactions push
// the base: left alone it slid at up to 1.3e-5 m/s on a figure 8. Real wheels do not slip
// sideways: their no-slip constraint's impulse removes the base's sideways velocity, which this
// applies after each physics step (MuJoCo 2.2 has no nonholonomic constraint), and the servo's
// target drops the sideways offset the wheels will not let it reach.
void World::HoldWheelsSideways() {
  mjData* d = data_.get();
  const double yaw = d->qpos[qpos_adr_[2]];
  const double c = std::cos(yaw), s = std::sin(yaw);  // sideways axis n = (-s, c)
  double& vx = d->qvel[dof_adr_[0]];
  double& vy = d->qvel[dof_adr_[1]];
  const double v_side = -s * vx + c * vy;
  vx += s * v_side;
  vy -= c * v_side;
  const double e_side = -s * (q_target_[0] - d->qpos[qpos_adr_[0]]) +
                        c * (q_target_[1] - d->qpos[qpos_adr_[1]]);
  q_target_[0] += s * e_side;
  q_target_[1] -= c * e_side;
}

void World::ComputeFtSensors() {
  mjModel* m = model_.get();
  if (!(m->opt.disableflags & mjDSBL_SENSOR)) {
    mj_sensorAcc(m, data_.get());  // a model with other sensors: every step computes them all
    return;
  }
  m->opt.disableflags &= ~mjDSBL_SENSOR;
  mj_sensorAcc(m, data_.get());
  m->opt.disableflags |= mjDSBL_SENSOR;
}

Vector6d World::RawFtReading() const {
  if (site_ft_ < 0) return Vector6d::Zero();
  // MuJoCo reads the wrench the parent applies to the tool; the FT 300 (and the convention the
  // authors' wrench.py negates) reports the wrench the tool side receives from outside, i.e.
  // the opposite. At rest both include the tool's weight.
  const mjData* d = data_.get();
  Vector6d w;
  for (int k = 0; k < 3; ++k) {
    w[k] = -d->sensordata[force_adr_ + k];
    w[3 + k] = -d->sensordata[torque_adr_ + k];
  }
  return w;
}

void World::SampleFt(double t) {
  Vector6d w_S = RawFtReading() + ft_bias_ - ft_zero_;
  const NoiseConfig& z = config_.noise;
  if (z.enabled) {
    for (int k = 0; k < 3; ++k) {
      w_S[k] += z.ft_force_N[k] * ft_noise_();
      w_S[3 + k] += z.ft_torque_Nm[k] * ft_noise_();
    }
  }
  // Rotate to the world and negate: the wrench the EE applies to the environment (tasks.h).
  // Without an FT sensor the reading is zero in any frame.
  const Eigen::Matrix3d R_WS = site_ft_ >= 0 ? SiteRotation(data_.get(), site_ft_)
                                             : Eigen::Matrix3d::Identity().eval();
  ft_held_.head<3>() = -(R_WS * w_S.head<3>());
  ft_held_.tail<3>() = -(R_WS * w_S.tail<3>());
  ft_held_t_ = t;
  // Next due sample after t (skips any that a rate above 1 / timestep would ask for).
  const double period = 1.0 / config_.ft_rate_hz;
  ft_next_sample_ =
      std::max(ft_next_sample_ + 1, static_cast<long>(std::floor((t + 1e-9) / period)) + 1);
}

const Measurement& World::Measure() {
  if (measured_tick_ == tick_) return measurement_;
  measured_tick_ = tick_;
  measurement_.t = time();
  measurement_.q = TrueQ();
  const NoiseConfig& z = config_.noise;
  if (z.enabled && dims_.n_q_base() == 3) {
    measurement_.q[0] += z.mocap_position_m * mocap_noise_();
    measurement_.q[1] += z.mocap_position_m * mocap_noise_();
    measurement_.q[2] += z.mocap_yaw_rad * mocap_noise_();
  }
  measurement_.w_ee = ft_held_;
  measurement_.t_ft = ft_held_t_;
  return measurement_;
}

control::Pose World::TrueEePose() const { return SitePose(data_.get(), site_tool_tip_); }
control::Pose World::TrueFtPose() const {
  return SitePose(data_.get(), site_ft_ >= 0 ? site_ft_ : site_tool_tip_);
}

VectorNd World::TrueQ() const {
  VectorNd q(dims_.n_q());
  for (int i = 0; i < dims_.n_q(); ++i) q[i] = data_->qpos[qpos_adr_[i]];
  return q;
}

VectorNd World::TrueQdot() const {
  VectorNd v(dims_.n_q());
  for (int i = 0; i < dims_.n_q(); ++i) v[i] = data_->qvel[dof_adr_[i]];
  return v;
}

double World::foam_deflection() const {
  return foam_qpos_adr_ >= 0 ? data_->qpos[foam_qpos_adr_] : 0.0;
}

long World::warning_count() { return g_warning_count.load(std::memory_order_relaxed); }

long World::data_warning_count() const {
  long warnings = 0;
  for (int i = 0; i < mjNWARNING; ++i) warnings += data_->warning[i].number;
  return warnings;
}

bool World::Diverged() const {
  const mjData* d = data_.get();
  if (d->warning[mjWARN_BADQPOS].number > 0 || d->warning[mjWARN_BADQVEL].number > 0 ||
      d->warning[mjWARN_BADQACC].number > 0) {
    return true;
  }
  for (int i = 0; i < model_->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return true;
  }
  for (int i = 0; i < model_->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return true;
  }
  return false;
}

std::optional<Eigen::Vector3d> World::GeomSize(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_GEOM, name.c_str());
  if (id < 0) return std::nullopt;
  const mjtNum* size = model_->geom_size + 3 * id;
  return Eigen::Vector3d(size[0], size[1], size[2]);
}

Lidar World::MakeLidar(const LidarConfig& config) const {
  return Lidar(model_.get(), site_lidar_, config);
}

const LidarScan& World::UpdateLidar(Lidar* lidar, double t) {
  return lidar->Update(model_.get(), data_.get(), t);
}

Eigen::Vector3d World::LidarSitePosition() const {
  if (site_lidar_ < 0) return Eigen::Vector3d::Zero();
  const mjtNum* p = data_->site_xpos + 3 * site_lidar_;
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> World::SceneExtent(double max_radius_m) const {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(inf), hi = Eigen::Vector3d::Constant(-inf);
  for (int g = 0; g < model_->ngeom; ++g) {
    if (model_->geom_type[g] == mjGEOM_PLANE || model_->geom_group[g] == 2) continue;
    const mjtNum* x = data_->geom_xpos + 3 * g;
    const Eigen::Vector3d c(x[0], x[1], x[2]);
    const double r = std::min(model_->geom_rbound[g], max_radius_m);
    lo = lo.cwiseMin(c - Eigen::Vector3d(r, r, 0.0));
    hi = hi.cwiseMax(c + Eigen::Vector3d(r, r, 0.0));
  }
  return {lo, hi};
}

std::string World::MujocoVersion() { return mj_versionString(); }

void World::SetMocapXY(int mocap_id, double x, double y) {
  mjtNum* p = data_->mocap_pos + 3 * mocap_id;
  p[0] = x;
  p[1] = y;
}

void World::SetAppliedWrench(int body, const Eigen::Vector3d& force_N,
                             const Eigen::Vector3d& torque_Nm) {
  mjtNum* w = data_->xfrc_applied + 6 * body;
  for (int k = 0; k < 3; ++k) {
    w[k] = force_N[k];
    w[3 + k] = torque_Nm[k];
  }
}

}  // namespace mm::sim
