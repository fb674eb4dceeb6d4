#include "mm/sim/world.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <new>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "common/random_config.h"
#include "mm/control/kinematics.h"
#include "mm/control/robot_model.h"
#include "mm/sim/lidar.h"

namespace mm::sim {

// The test's own access to the world's state (World befriends it).
class WorldTestPeer {
 public:
  static mjData* Data(World& world) { return world.data_.get(); }
};
namespace {

using control::Vector6d;
using control::Vector9d;
using ::testing::HasSubstr;

constexpr std::array<const char*, control::kNumJoints> kJoints = {
    "base_x_joint", "base_y_joint",  "base_yaw_joint", "shoulder_pan_joint", "shoulder_lift_joint",
    "elbow_joint",  "wrist_1_joint", "wrist_2_joint",  "wrist_3_joint"};

Vector9d StandardHome(double x = 0.0, double y = 0.0, double yaw = 0.0) {
  Vector9d q;
  q << x, y, yaw, 0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  return q;
}

WorldConfig Quiet() {
  WorldConfig c;
  c.noise.enabled = false;
  return c;
}

// ---- URDF (controller) vs MJCF (simulator) ----------------------------------------------

struct Agreement {
  double position = 0.0, rotation = 0.0, jacobian = 0.0;
};

// Sets the 9 joints (foam undeflected), runs MuJoCo's kinematics and compares the site `site`
// with the controller's frame of the same name: position, rotation matrix and the 6x9 Jacobian
// (MuJoCo columns mapped by joint name).
Agreement Compare(const char* site, int samples) {
  World world(Quiet());
  const mjModel* m = world.model();
  mjData* d = WorldTestPeer::Data(world);
  const control::RobotModel robot =
      control::RobotModel::FromUrdfFile(control::RobotModel::DefaultUrdfPath(), site);
  std::array<int, control::kNumJoints> qadr{}, dadr{};
  for (int i = 0; i < control::kNumJoints; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, kJoints[i]);
    qadr[i] = m->jnt_qposadr[j];
    dadr[i] = m->jnt_dofadr[j];
  }
  const int site_id = mj_name2id(m, mjOBJ_SITE, site);
  EXPECT_GE(site_id, 0) << site;
  std::vector<double> jacp(3 * m->nv), jacr(3 * m->nv);
  std::mt19937_64 rng(7);
  control::KinematicsData kin;
  Agreement worst;
  for (int k = 0; k < samples; ++k) {
    const Vector9d q = control::testing::RandomConfiguration(rng);
    mj_resetData(m, d);
    for (int i = 0; i < control::kNumJoints; ++i) d->qpos[qadr[i]] = q[i];
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_jacSite(m, d, jacp.data(), jacr.data(), site_id);
    control::ComputeKinematics(robot, q, &kin);

    const Eigen::Vector3d p(d->site_xpos + 3 * site_id);
    const Eigen::Matrix3d R =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site_id);
    worst.position = std::max(worst.position, (p - kin.X_WE.p).cwiseAbs().maxCoeff());
    worst.rotation =
        std::max(worst.rotation, (R - kin.X_WE.q.toRotationMatrix()).cwiseAbs().maxCoeff());
    for (int i = 0; i < control::kNumJoints; ++i) {
      for (int r = 0; r < 3; ++r) {
        worst.jacobian =
            std::max(worst.jacobian, std::abs(jacp[r * m->nv + dadr[i]] - kin.J_WE(r, i)));
        worst.jacobian =
            std::max(worst.jacobian, std::abs(jacr[r * m->nv + dadr[i]] - kin.J_WE(3 + r, i)));
      }
    }
  }
  return worst;
}

TEST(ModelAgreement, ToolTipPoseAndJacobianMatchUrdf) {
  const Agreement e = Compare("tool_tip", 1000);
  std::printf("tool_tip: max |dp| %.3g m, max |dR| %.3g, max |dJ| %.3g\n", e.position, e.rotation,
              e.jacobian);
  EXPECT_LT(e.position, 1e-9);
  EXPECT_LT(e.rotation, 1e-9);
  EXPECT_LT(e.jacobian, 1e-9);
}

TEST(ModelAgreement, FtSensorPoseAndJacobianMatchUrdf) {
  const Agreement e = Compare("ft_sensor", 1000);
  std::printf("ft_sensor: max |dp| %.3g m, max |dR| %.3g, max |dJ| %.3g\n", e.position, e.rotation,
              e.jacobian);
  EXPECT_LT(e.position, 1e-9);
  EXPECT_LT(e.rotation, 1e-9);
  EXPECT_LT(e.jacobian, 1e-9);
}

TEST(ModelAgreement, DofOrderIsTheControllersWithTheFoamLast) {
  World world(Quiet());
  const mjModel* m = world.model();
  ASSERT_EQ(m->nv, 10);
  for (int i = 0; i < control::kNumJoints; ++i) {
    EXPECT_EQ(m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, kJoints[i])], i) << kJoints[i];
  }
  EXPECT_EQ(m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "foam_joint")], 9);
}

TEST(ModelAgreement, LidarSiteAtTheLaserMount) {
  World world(Quiet());
  world.Reset(StandardHome(1.0, 2.0, M_PI / 2));
  const mjData* d = world.data();
  const int s = world.lidar_site_id();
  // 0.3932 m ahead (world +y at yaw 90 deg), 0.259 m above the floor.
  EXPECT_NEAR(d->site_xpos[3 * s + 0], 1.0, 1e-12);
  EXPECT_NEAR(d->site_xpos[3 * s + 1], 2.0 + 0.3932, 1e-12);
  EXPECT_NEAR(d->site_xpos[3 * s + 2], 0.259, 1e-12);
}

// ---- actuation -----------------------------------------------------------------------------

class Latency : public ::testing::TestWithParam<int> {};

TEST_P(Latency, CommandStepShowsLatencyThenAccelerationLimitedRamp) {
  WorldConfig config = Quiet();
  config.actuation.latency_ticks = GetParam();
  World world(config);
  const Vector9d q0 = StandardHome(0.5, -0.5, M_PI / 2);
  world.Reset(q0);
  Vector9d u = Vector9d::Zero();
  u[0] = 0.3;  // base vx (base frame): world +y at yaw 90 deg
  u[3] = 0.2;  // shoulder pan
  const double T = config.control_period_s;
  const int L = config.actuation.latency_ticks;
  double worst_arm_lag = 0.0, worst_base_lag = 0.0, worst_base_x = 0.0;
  for (int n = 0; n < 200; ++n) {
    world.SetCommand(u);
    world.Step();
    const double t_active = (n + 1 - L) * T;  // time the command has been in effect
    const Vector9d qd = world.TrueQdot();
    if (n + 1 <= L) {
      EXPECT_LT((world.TrueQ() - q0).cwiseAbs().maxCoeff(), 1e-12) << "tick " << n;
      EXPECT_LT(qd.cwiseAbs().maxCoeff(), 1e-9) << "tick " << n;
      EXPECT_EQ(world.FollowedVelocity().cwiseAbs().maxCoeff(), 0.0) << "tick " << n;
      continue;
    }
    // The followed velocity is exactly the acceleration-limited ramp.
    EXPECT_NEAR(world.FollowedVelocity()[3], std::min(0.2, 8.0 * t_active), 1e-12) << n;
    EXPECT_NEAR(world.FollowedVelocity()[0], std::min(0.3, 1.0 * t_active), 1e-12) << n;
    // The joints follow it through the servo.
    worst_arm_lag = std::max(worst_arm_lag, std::abs(qd[3] - world.FollowedVelocity()[3]));
    worst_base_lag = std::max(worst_base_lag, std::abs(qd[1] - world.FollowedVelocity()[0]));
    // Along world y at yaw 90 deg; the shoulder pan's 8 rad/s^2 start would push the base along
    // x (~200 N) but for the feed-forward.
    worst_base_x = std::max(worst_base_x, std::abs(qd[0]));
  }
  std::printf("latency %d: worst servo lag arm %.3g rad/s, base %.3g m/s, base x %.3g m/s\n", L,
              worst_arm_lag, worst_base_lag, worst_base_x);
  EXPECT_LT(worst_base_x, 1e-4);
  // With the inertial feed-forward the joints follow the ramp up to the foam's ringing (without
  // it, a 10 Hz servo would lag by up to a / (w e): 0.047 rad/s for the arm).
  EXPECT_LT(worst_arm_lag, 1e-4);
  EXPECT_LT(worst_base_lag, 1e-4);
  const Vector9d qd = world.TrueQdot();  // 1.6 s: long settled
  EXPECT_NEAR(qd[3], 0.2, 1e-6);
  EXPECT_NEAR(qd[1], 0.3, 1e-6);
  const Vector9d dq = world.TrueQ() - q0;
  EXPECT_GT(dq[1], 0.3);
  EXPECT_LT(std::abs(dq[0]), 1e-3 * dq[1]);
}

INSTANTIATE_TEST_SUITE_P(Ticks, Latency, ::testing::Values(1, 3));

// Varying delays (latency jitter): the servo follows the newest command that has arrived, the
// command of the largest tick j <= n with j + delay_j <= n. Commands small enough that the
// followed velocity reaches each within one tick tell which one acts.
TEST(Latency, SetLatencyTicksFollowsTheNewestArrivedCommand) {
  World world(Quiet());
  world.Reset(StandardHome(0.0, 0.0, 0.0));
  std::mt19937_64 rng(11);
  std::vector<int> delay;
  for (int n = 0; n < 120; ++n) {
    delay.push_back(n < 40 ? 2 : 1 + static_cast<int>(rng() % 6));
    world.SetLatencyTicks(delay.back());
    Vector9d u = Vector9d::Zero();
    u[3] = 1e-3 * (n + 1);
    world.SetCommand(u);
    world.Step();
    // After the step of tick n: the command that acted during it.
    int applied = -1;
    for (int j = n; j >= 0 && applied < 0; --j) {
      if (j + delay[j] <= n) applied = j;
    }
    // Among the commands that arrived, the newest: no later tick may have arrived earlier.
    const double expected = applied < 0 ? 0.0 : 1e-3 * (applied + 1);
    EXPECT_NEAR(world.FollowedVelocity()[3], expected, 1e-12) << "tick " << n;
  }
  // Reset restores the configured delay.
  world.Reset(StandardHome(0.0, 0.0, 0.0));
  Vector9d u = Vector9d::Zero();
  u[3] = 0.01;
  world.SetCommand(u);
  world.Step();
  EXPECT_EQ(world.FollowedVelocity()[3], 0.0);
  world.Step();
  EXPECT_NEAR(world.FollowedVelocity()[3], 0.01, 1e-12);
}

// The servo's stiffness is explicit and its gains come from diag(M) only; the coupled modes
// are up to ~18 times stiffer than a joint alone (ValidateStability). Over random arm
// configurations and commands the joints must stay stable and, thanks to the inertial
// feed-forward, follow the acceleration-limited command closely.
TEST(Actuation, StableAndTrackingAtRandomConfigurations) {
  for (double h : {0.002, 0.001}) {
    WorldConfig config = Quiet();
    config.timestep_s = h;
    World world(config);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    double worst = 0.0;
    int tested = 0;
    for (int k = 0; k < 20; ++k) {
      const Vector9d q0 = control::testing::RandomConfiguration(rng);
      world.Reset(q0);
      if (world.data()->ncon > 0) continue;  // arm through the floor: not a free-motion test
      ++tested;
      Vector9d u;
      u << 0.5 * unit(rng), 0.5 * unit(rng), 0.25 * unit(rng), 0.25 * unit(rng), 0.25 * unit(rng),
          0.25 * unit(rng), 0.25 * unit(rng), 0.25 * unit(rng), 0.25 * unit(rng);
      for (int n = 0; n < 100; ++n) {
        world.SetCommand(n < 60 ? u : Vector9d::Zero());
        world.Step();
        const Vector9d qd = world.TrueQdot();
        ASSERT_TRUE(qd.allFinite()) << "config " << k << ", h " << h;
        // Joint rates implied by the followed input velocity, base rotated by the yaw.
        Vector9d v = world.FollowedVelocity();
        const double yaw = world.TrueQ()[2];
        v.head<2>() = Eigen::Rotation2Dd(yaw) * world.FollowedVelocity().head<2>();
        if (n > 10) worst = std::max(worst, (qd - v).cwiseAbs().maxCoeff());
      }
    }
    std::printf("random configurations, h = %g s (%d free of contact): worst |qdot - B v| %.3g\n",
                h, tested, worst);
    EXPECT_GE(tested, 15);
    // What remains is the passive foam ringing against the tool (and any floor contact made
    // while moving): measured 4e-4.
    EXPECT_LT(worst, 1e-3);
  }
}

// The servo's anti-windup bound must not cap a free joint's speed: it once bounded the target
// one step ahead, which held the base to max_error / h (0.75 m/s at h = 2 ms) under its
// 1.1 m/s limit. At every step, the base and the shoulder follow their limits (no yaw rate:
// the rotation of B(yaw) within a step would add a first-order lag of its own).
TEST(Actuation, FreeJointsReachTheirVelocityLimits) {
  for (double h : {0.004, 0.002, 0.001}) {
    WorldConfig config = Quiet();
    config.timestep_s = h;
    World world(config);
    world.Reset(StandardHome());
    Vector9d u = Vector9d::Zero();
    u << 1.1, 1.1, 0.0, 2.094, 0.0, 0.0, 0.0, 0.0, 0.0;  // the Ridgeback's and UR10's limits
    double worst = 0.0;
    for (int n = 0; n < 250; ++n) {  // 2 s: the 1 m/s^2 ramp ends at 1.1 s
      world.SetCommand(u);
      world.Step();
      if (n < 150) continue;
      Vector9d v = world.FollowedVelocity();
      v.head<2>() = Eigen::Rotation2Dd(world.TrueQ()[2]) * v.head<2>();
      worst = std::max(worst, (world.TrueQdot() - v).cwiseAbs().maxCoeff());
    }
    std::printf("h = %g s: at the velocity limits, worst |qdot - B v| %.3g\n", h, worst);
    EXPECT_NEAR(world.FollowedVelocity()[0], 1.1, 1e-12) << "h " << h;
    EXPECT_LT(worst, 1e-3) << "h " << h;
  }
}

// And while a joint is blocked, the bound keeps the target within max_error of it: the base,
// pushed into a post for 1 s and then commanded back, follows its (acceleration-limited)
// reversed command as a free base would, instead of first unwinding 0.3 m of target.
TEST(Actuation, ABlockedJointDoesNotWindUp) {
  WorldConfig config = Quiet();
  config.scene_xml =
      "<body name=\"post\" pos=\"0.7 0 0.5\"><geom type=\"box\" size=\"0.1 0.1 0.5\"/></body>";
  World world(config);
  world.Reset(StandardHome());  // chassis front at 0.48, post face at 0.6
  Vector9d u = Vector9d::Zero();
  u[0] = 0.3;
  for (int n = 0; n < 125; ++n) {
    world.SetCommand(u);
    world.Step();
  }
  const double blocked_at = world.TrueQ()[0];
  EXPECT_LT(blocked_at, 0.13) << "stopped by the post";
  u[0] = -0.3;
  double worst = 0.0;
  for (int n = 0; n < 125; ++n) {
    world.SetCommand(u);
    world.Step();
    // From 0.1 s past the ramp's zero crossing (0.3 s at 1 m/s^2, then off the post's contact)
    // the base moves with its command; without the bound it stays on the post.
    if (n > 60) {
      worst = std::max(worst, std::abs(world.TrueQdot()[0] - world.FollowedVelocity()[0]));
    }
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(world.TrueQ()[0], blocked_at - 0.05) << "moved back off the post";
}

TEST(Actuation, CommandsAreClampedToHardwareVelocityLimits) {
  World world(Quiet());
  world.Reset(StandardHome());
  Vector9d u = Vector9d::Zero();
  u[3] = 10.0;          // shoulder pan: 2.094 rad/s hardware limit
  u[8] = std::nan("");  // non-finite: a stop
  for (int n = 0; n < 150; ++n) {
    world.SetCommand(u);
    world.Step();
  }
  EXPECT_NEAR(world.FollowedVelocity()[3], 2.094, 1e-12);
  EXPECT_EQ(world.FollowedVelocity()[8], 0.0);
}

TEST(Actuation, GravityHeldWithZeroCommand) {
  World world(Quiet());
  world.Reset(StandardHome());
  const Eigen::Vector3d p0 = world.TrueEePose().p;
  double drift = 0.0;
  for (int n = 0; n < 1250; ++n) {  // 10 s
    world.SetCommand(Vector9d::Zero());
    world.Step();
    drift = std::max(drift, (world.TrueEePose().p - p0).norm());
  }
  std::printf("gravity: max EE drift over 10 s %.3g m\n", drift);
  RecordProperty("ee_drift_m", std::to_string(drift));
  EXPECT_LT(drift, 1e-4);
}

TEST(Actuation, ResetRepeatsAnEpisodeExactly) {
  WorldConfig config;  // noise on
  World world(config);
  auto run = [&] {
    world.Reset(StandardHome());
    std::vector<double> out;
    Vector9d u = Vector9d::Zero();
    u[0] = 0.2;
    u[4] = -0.1;
    for (int n = 0; n < 50; ++n) {
      const Measurement& y = world.Measure();
      out.insert(out.end(), y.q.data(), y.q.data() + 9);
      out.insert(out.end(), y.w_ee.data(), y.w_ee.data() + 6);
      world.SetCommand(u);
      world.Step();
    }
    return out;
  };
  EXPECT_EQ(run(), run());
}

// ---- force/torque sensor -------------------------------------------------------------------

TEST(FtSensor, ReadsWhatTheTipAppliesToTheEnvironment) {
  World world(Quiet());
  world.Reset(StandardHome());  // tool axis along world +x
  EXPECT_LT(world.Measure().w_ee.cwiseAbs().maxCoeff(), 1e-9);
  mjData* d = WorldTestPeer::Data(world);
  const int foam = mj_name2id(world.model(), mjOBJ_BODY, "foam");
  // The environment pushes the tip back (-x) and up (+z).
  const Eigen::Vector3d f_env(-20.0, 0.0, 5.0);
  for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * foam + k] = f_env[k];
  for (int n = 0; n < 250; ++n) world.Step();  // 2 s: settled
  const Measurement& y = world.Measure();
  const Eigen::Vector3d r =
      Eigen::Vector3d(d->xipos + 3 * foam) - world.TrueFtPose().p;  // FT origin -> load point
  std::printf("ft: w_ee = [%.4f %.4f %.4f | %.4f %.4f %.4f], foam %.5f m\n", y.w_ee[0], y.w_ee[1],
              y.w_ee[2], y.w_ee[3], y.w_ee[4], y.w_ee[5], world.foam_deflection());
  // The tool's weight changes direction in the sensor frame only by the servo's deflection
  // under load (a few mrad): about 0.05 N of error.
  EXPECT_LT((y.w_ee.head<3>() + f_env).norm(), 0.1);
  EXPECT_LT((y.w_ee.tail<3>() + r.cross(f_env)).norm(), 0.02);
  // Foam: 20 N along the tool axis over 3000 N/m, plus its static deflection (none here).
  EXPECT_NEAR(world.foam_deflection(), -20.0 / 3000.0, 2e-4);
}

// Accelerating the base at 1 m/s^2, the tool (FT body 0.3 + rod 0.15 + foam 0.02 kg) must be
// pushed by the sensor with m a: the sensor sees the acceleration actually integrated, not the
// one MuJoCo computes before Euler's implicit damping correction (that one reads 2 % low here).
TEST(FtSensor, SeesTheToolsInertiaUnderAcceleration) {
  World world(Quiet());
  world.Reset(StandardHome());
  Vector9d u = Vector9d::Zero();
  u[0] = 0.3;  // ramps for 0.3 s after one tick of latency
  std::vector<double> fx;
  for (int n = 0; n < 60; ++n) {
    world.SetCommand(u);
    world.Step();
    const Measurement& y = world.Measure();
    // Samples well inside the ramp (t in [0.05, 0.28] s), after the foam's short transient.
    if (y.t_ft > 0.05 && y.t_ft < 0.28) fx.push_back(y.w_ee[0]);
  }
  ASSERT_GT(fx.size(), 10u);
  const double expected = 0.47 * 1.0;  // EE applies m a forward to what holds it: +x
  for (double f : fx) EXPECT_NEAR(f, expected, 0.002 * expected);
}

TEST(FtSensor, HeldBetweenSamplesAtItsRate) {
  WorldConfig config;  // noise on: every new sample differs
  World world(config);
  world.Reset(StandardHome());
  Vector6d last = world.Measure().w_ee;
  double last_t = world.Measure().t_ft;
  int changes = 0;
  for (int n = 0; n < 125; ++n) {  // 1 s
    world.Step();
    const Measurement& y = world.Measure();
    const double k = y.t_ft / 0.01;
    EXPECT_NEAR(k, std::round(k), 1e-6) << "samples every 10 ms";
    EXPECT_GE(y.t - y.t_ft, -1e-12);
    EXPECT_LE(y.t - y.t_ft, 0.01 + 1e-9);
    EXPECT_EQ(y.w_ee != last, y.t_ft != last_t) << "w_ee changes exactly with a new sample";
    changes += (y.t_ft != last_t);
    last = y.w_ee;
    last_t = y.t_ft;
  }
  EXPECT_EQ(changes, 99);  // samples at 0.01 .. 0.99 s; the one at 1.00 s comes with the next step
}

// ---- noise ---------------------------------------------------------------------------------

TEST(Noise, OffIsExact) {
  World world(Quiet());
  world.Reset(StandardHome(0.3, -0.2, 0.4));
  for (int n = 0; n < 20; ++n) {
    world.Step();
    const Measurement& y = world.Measure();
    EXPECT_EQ(y.q, world.TrueQ());
    EXPECT_LT(y.w_ee.cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_DOUBLE_EQ(y.t, (n + 1) * 0.008);
  }
}

double Std(const std::vector<double>& x) {
  double mean = 0.0, var = 0.0;
  for (double v : x) mean += v;
  mean /= x.size();
  for (double v : x) var += (v - mean) * (v - mean);
  return std::sqrt(var / (x.size() - 1));
}

TEST(Noise, StandardDeviationsMatchTheConfig) {
  WorldConfig config;
  World world(config);
  world.Reset(StandardHome());
  const Eigen::Matrix3d R_WS = world.TrueFtPose().q.toRotationMatrix();  // at rest: constant
  std::array<std::vector<double>, 3> mocap;
  std::array<std::vector<double>, 6> ft;
  double last_t = -1.0;
  for (int n = 0; n < 4000; ++n) {
    const Measurement& y = world.Measure();
    const Vector9d e = y.q - world.TrueQ();
    for (int k = 0; k < 3; ++k) mocap[k].push_back(e[k]);
    EXPECT_EQ(e.tail<6>(), Vector9d::Zero().tail<6>()) << "encoders are exact";
    if (y.t_ft != last_t) {  // one entry per FT sample, back in the sensor frame
      const Eigen::Vector3d f = R_WS.transpose() * y.w_ee.head<3>();
      const Eigen::Vector3d tau = R_WS.transpose() * y.w_ee.tail<3>();
      for (int k = 0; k < 3; ++k) {
        ft[k].push_back(f[k]);
        ft[3 + k].push_back(tau[k]);
      }
      last_t = y.t_ft;
    }
    world.Step();
  }
  const NoiseConfig& z = config.noise;
  EXPECT_NEAR(Std(mocap[0]), z.mocap_position_m, 0.1 * z.mocap_position_m);
  EXPECT_NEAR(Std(mocap[1]), z.mocap_position_m, 0.1 * z.mocap_position_m);
  EXPECT_NEAR(Std(mocap[2]), z.mocap_yaw_rad, 0.1 * z.mocap_yaw_rad);
  ASSERT_GT(ft[0].size(), 3000u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(Std(ft[k]), z.ft_force_N[k], 0.1 * z.ft_force_N[k]) << "force axis " << k;
    EXPECT_NEAR(Std(ft[3 + k]), z.ft_torque_Nm[k], 0.1 * z.ft_torque_Nm[k]) << "torque axis " << k;
  }
}

std::vector<double> Record(const WorldConfig& config, int ticks) {
  World world(config);
  world.Reset(StandardHome());
  std::vector<double> out;
  for (int n = 0; n < ticks; ++n) {
    const Measurement& y = world.Measure();
    out.insert(out.end(), y.q.data(), y.q.data() + 3);
    out.insert(out.end(), y.w_ee.data(), y.w_ee.data() + 6);
    world.Step();
  }
  return out;
}

TEST(Noise, SameSeedSameSequenceOtherSeedOther) {
  WorldConfig a;
  a.seed = 42;
  WorldConfig b = a;
  b.seed = 43;
  EXPECT_EQ(Record(a, 100), Record(a, 100));
  EXPECT_NE(Record(a, 100), Record(b, 100));
}

TEST(Noise, StreamsAreIndependentPerSensor) {
  WorldConfig a;
  WorldConfig b = a;
  b.noise.ft_force_N.setZero();  // silencing the FT must leave the motion capture unchanged
  b.noise.ft_torque_Nm.setZero();
  const std::vector<double> ra = Record(a, 100), rb = Record(b, 100);
  for (size_t i = 0; i < ra.size(); i += 9) {
    for (int k = 0; k < 3; ++k) ASSERT_EQ(ra[i + k], rb[i + k]) << "row " << i / 9;
  }
}

TEST(Noise, MeasureIsIdempotentWithinATick) {
  World world{WorldConfig{}};
  world.Step();
  const Measurement first = world.Measure();
  EXPECT_EQ(world.Measure().q, first.q);
}

// ---- errors and set-up ---------------------------------------------------------------------

TEST(WorldErrors, TimestepThatDoesNotDivideTheControlPeriod) {
  WorldConfig config;
  config.timestep_s = 0.003;
  try {
    World world(config);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("0.003"));
    EXPECT_THAT(e.what(), HasSubstr("0.008"));
  }
}

TEST(WorldErrors, TimestepTooLongForTheServo) {
  WorldConfig config;
  config.timestep_s = 0.008;
  EXPECT_THROW(World world(config), std::invalid_argument);
}

// The limits of config.h, shared with the scenario loader: at each bound the config is valid,
// just beyond it ValidateWorldConfig names the field and the bound.
TEST(WorldErrors, ConfigLimitsHoldAtTheirBoundsAndFailBeyond) {
  auto message = [](const WorldConfig& c) {
    try {
      ValidateWorldConfig(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("valid");
  };
  struct Case {
    void (*at)(WorldConfig*);
    void (*beyond)(WorldConfig*);
    const char* says;
  };
  const Case cases[] = {
      {[](WorldConfig* c) { c->timestep_s = kMinTimestepS; },
       [](WorldConfig* c) { c->timestep_s = 1e-300; },
       "WorldConfig.timestep_s: expected at least 1e-05 s (scenario limit: at most 800 physics "
       "steps per control period), found 1e-300"},
      {[](WorldConfig* c) { c->ft_rate_hz = kMinSensorRateHz; },
       [](WorldConfig* c) { c->ft_rate_hz = 0.099; },
       "WorldConfig.ft_rate_hz: expected a value in [0.1, 10000] Hz"},
      {[](WorldConfig* c) { c->ft_rate_hz = kMaxSensorRateHz; },
       [](WorldConfig* c) { c->ft_rate_hz = 10001; },
       "WorldConfig.ft_rate_hz: expected a value in [0.1, 10000] Hz"},
      {[](WorldConfig* c) { c->actuation.latency_ticks = 1; },
       [](WorldConfig* c) { c->actuation.latency_ticks = 0; },
       "WorldConfig.actuation.latency_ticks: expected an integer in [1, 16], found 0"},
      {[](WorldConfig* c) { c->actuation.latency_ticks = World::kMaxLatencyTicks; },
       [](WorldConfig* c) { c->actuation.latency_ticks = World::kMaxLatencyTicks + 1; },
       "WorldConfig.actuation.latency_ticks: expected an integer in [1, 16], found 17"},
      {[](WorldConfig* c) { c->actuation.servo_frequency_hz = kMinServoFrequencyHz; },
       [](WorldConfig* c) { c->actuation.servo_frequency_hz = 0.099; },
       "WorldConfig.actuation.servo_frequency_hz: expected at least 0.1 Hz"},
      {[](WorldConfig* c) { c->noise.ft_bias_torque_Nm = 0.0; },
       [](WorldConfig* c) { c->noise.ft_bias_torque_Nm = std::nan(""); },
       "WorldConfig.noise.ft_bias_torque_Nm: expected a finite number >= 0 (N m), found .nan"},
      {[](WorldConfig* c) { c->actuation.servo_damping_ratio = 1e-9; },
       [](WorldConfig* c) { c->actuation.servo_damping_ratio = 0.0; },
       "WorldConfig.actuation.servo_damping_ratio: expected a finite number > 0, found 0"},
  };
  for (const Case& k : cases) {
    WorldConfig at, beyond;
    k.at(&at);
    k.beyond(&beyond);
    EXPECT_EQ(message(at), "valid") << k.says;
    EXPECT_THAT(message(beyond), HasSubstr(k.says));
  }
}

TEST(WorldErrors, MissingModelFileIsNamed) {
  WorldConfig config;
  config.model_path = "/nonexistent/robot.xml";
  try {
    World world(config);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.xml"));
  }
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(WorldErrors, InvalidMjcfReportsFileAndMujocoMessage) {
  WorldConfig config;
  config.model_path = WriteTemp("bad.xml",
                                "<mujoco><worldbody><body><geom type=\"nope\"/>"
                                "</body></worldbody></mujoco>");
  try {
    World world(config);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.xml"));
    EXPECT_THAT(e.what(), HasSubstr("nope"));
  }
}

TEST(WorldErrors, ModelWithoutTheRobotListsWhatIsMissing) {
  WorldConfig config;
  config.model_path = WriteTemp("empty.xml",
                                "<mujoco><worldbody><geom type=\"plane\" "
                                "size=\"1 1 1\"/></worldbody></mujoco>");
  try {
    World world(config);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("empty.xml"));
    EXPECT_THAT(e.what(), HasSubstr("joint 'base_x_joint'"));
    EXPECT_THAT(e.what(), HasSubstr("site 'tool_tip'"));
    EXPECT_THAT(e.what(), HasSubstr("force sensor 'ft_force'"));
  }
}

TEST(World, SceneXmlIsInsertedIntoTheWorld) {
  WorldConfig config = Quiet();
  config.scene_xml =
      "<body name=\"barrel\" pos=\"1.2 0 0.425\"><freejoint/>"
      "<geom type=\"cylinder\" size=\"0.28 0.425\" mass=\"8\" friction=\"0.4\"/></body>";
  World world(config);
  EXPECT_GE(mj_name2id(world.model(), mjOBJ_BODY, "barrel"), 0);
  EXPECT_EQ(world.model()->nv, 16);
  // It stands on the floor (3 rim contacts, docs/sources.md §4) and the robot keeps its place.
  world.Reset(StandardHome(-1.0, 0.0, 0.0));
  for (int n = 0; n < 60; ++n) world.Step();
  EXPECT_LT(
      std::abs(world.data()->qpos[mj_name2id(world.model(), mjOBJ_JOINT, "base_x_joint")] + 1.0),
      1e-9);
  const int barrel = mj_name2id(world.model(), mjOBJ_BODY, "barrel");
  EXPECT_NEAR(world.data()->xpos[3 * barrel + 2], 0.425, 2e-3);

  config.scene_xml = "<body><geom type=\"nope\"/></body>";
  try {
    World bad(config);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("ur10_ridgeback.xml"));
    EXPECT_THAT(e.what(), HasSubstr("scene_xml"));
  }
}

TEST(World, ChassisHitsObstaclesButNotTheFloor) {
  WorldConfig config = Quiet();
  config.scene_xml =
      "<body name=\"post\" pos=\"0.7 0 0.5\"><geom type=\"box\" size=\"0.1 0.1 0.5\"/></body>";
  World world(config);
  world.Reset(StandardHome(0.0, 0.0, 0.0));  // chassis front at 0.48, post face at 0.6
  const mjModel* m = world.model();
  auto chassis_contacts = [&] {
    int n = 0;
    const int chassis = mj_name2id(m, mjOBJ_GEOM, "chassis");
    for (int c = 0; c < world.data()->ncon; ++c) {
      const mjContact& con = world.data()->contact[c];
      n += (con.geom1 == chassis || con.geom2 == chassis);
    }
    return n;
  };
  world.Step();
  EXPECT_EQ(chassis_contacts(), 0) << "no contact with the floor at rest";
  Vector9d u = Vector9d::Zero();
  u[0] = 0.3;
  int max_contacts = 0;
  for (int n = 0; n < 100; ++n) {
    world.SetCommand(u);
    world.Step();
    mj_forward(m, WorldTestPeer::Data(world));
    max_contacts = std::max(max_contacts, chassis_contacts());
  }
  EXPECT_GT(max_contacts, 0);
  EXPECT_LT(world.TrueQ()[0], 0.13);  // stopped by the post (0.12 m of free travel)
}

// Step, Measure and SetCommand must not allocate (a global operator new counter; MuJoCo's own
// mj_step works in mjData's preallocated stack).
std::atomic<long> g_news{0};

TEST(World, HotLoopDoesNotAllocate) {
  WorldConfig config;  // noise on
  World world(config);
  world.Reset(StandardHome());
  Vector9d u = Vector9d::Zero();
  u[0] = 0.2;
  u[5] = 0.1;
  const long before = g_news.load();
  for (int n = 0; n < 200; ++n) {
    world.Measure();
    world.SetCommand(u);
    world.Step();
  }
  EXPECT_EQ(g_news.load(), before);
}

TEST(World, WarningsAreCounted) {
  World world(Quiet());  // installs the handlers
  const long before = World::warning_count();
  mju_warning("test warning from world_test");
  EXPECT_EQ(World::warning_count(), before + 1);
}

// ---- what the layers above ask of the world instead of MuJoCo ------------------------------

TEST(World, GeomSizeIsTheMjcfsSizeByName) {
  World world(Quiet());
  const std::optional<Eigen::Vector3d> chassis = world.GeomSize("chassis");
  ASSERT_TRUE(chassis.has_value());
  EXPECT_EQ(*chassis, Eigen::Vector3d(0.48, 0.3965, 0.144));  // models/ur10_ridgeback.xml
  EXPECT_FALSE(world.GeomSize("no_such_geom").has_value());
}

TEST(World, SceneExtentCoversTheSceneButNotTheRobot) {
  WorldConfig config = Quiet();
  config.scene_xml =
      "<body name=\"post\" pos=\"2 -1 0.5\"><geom type=\"cylinder\" size=\"0.1 0.5\"/></body>";
  World world(config);
  world.Reset(StandardHome(-3.0, 0.0, 0.0));
  const auto [lo, hi] = world.SceneExtent(2.0);
  // The post's bounding sphere (radius hypot(0.1, 0.5)) about its centre, in x-y; the robot at
  // x = -3 is left out.
  const double r = std::hypot(0.1, 0.5);
  EXPECT_NEAR(lo.x(), 2.0 - r, 1e-9);
  EXPECT_NEAR(hi.x(), 2.0 + r, 1e-9);
  EXPECT_NEAR(lo.y(), -1.0 - r, 1e-9);
  EXPECT_NEAR(hi.y(), -1.0 + r, 1e-9);
  EXPECT_NEAR(lo.z(), 0.5, 1e-9);
  // The cap on the radius.
  EXPECT_NEAR(world.SceneExtent(0.2).first.x(), 1.8, 1e-9);
  // No scene: an empty extent.
  World bare(Quiet());
  bare.Reset(StandardHome());
  const auto [bare_lo, bare_hi] = bare.SceneExtent(2.0);
  EXPECT_TRUE((bare_lo.array() > bare_hi.array()).all());
}

TEST(World, DataWarningCountIsThisWorldsOwn) {
  World a(Quiet()), b(Quiet());
  a.Reset(StandardHome());
  b.Reset(StandardHome());
  EXPECT_EQ(a.data_warning_count(), 0);
  mj_warning(WorldTestPeer::Data(a), mjWARN_CONTACTFULL, 1);
  mj_warning(WorldTestPeer::Data(a), mjWARN_BADCTRL, 2);
  EXPECT_EQ(a.data_warning_count(), 2);
  EXPECT_EQ(b.data_warning_count(), 0);
}

TEST(World, DivergedOnANonFiniteStateOrMuJoCosBadStateWarnings) {
  World world(Quiet());
  world.Reset(StandardHome());
  world.Step();
  EXPECT_FALSE(world.Diverged());
  WorldTestPeer::Data(world)->qvel[0] = std::nan("");
  EXPECT_TRUE(world.Diverged());
  world.Reset(StandardHome());
  EXPECT_FALSE(world.Diverged());
  WorldTestPeer::Data(world)->qpos[3] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(world.Diverged());
  world.Reset(StandardHome());
  mj_warning(WorldTestPeer::Data(world), mjWARN_BADQACC, 0);
  EXPECT_TRUE(world.Diverged());
}

TEST(World, ItsLidarScansAsOneBuiltOnTheModel) {
  WorldConfig config = Quiet();
  config.scene_xml = "<geom type=\"cylinder\" pos=\"2 0 0.5\" size=\"0.1 0.5\"/>";
  World world(config);
  world.Reset(StandardHome());
  LidarConfig lidar_config;
  lidar_config.noise_enabled = false;
  Lidar own = world.MakeLidar(lidar_config);
  Lidar direct(world.model(), world.lidar_site_id(), lidar_config);
  const LidarScan& a = world.UpdateLidar(&own, 0.0);
  const LidarScan& b = direct.Update(world.model(), world.data(), 0.0);
  EXPECT_EQ(a.sequence, 0);
  EXPECT_EQ(a.ranges, b.ranges);
  int returns = 0;
  for (double r : a.ranges) returns += std::isfinite(r);
  EXPECT_GT(returns, 0);  // the post
  const mjtNum* p = world.data()->site_xpos + 3 * world.lidar_site_id();
  EXPECT_EQ(world.LidarSitePosition(), Eigen::Vector3d(p[0], p[1], p[2]));
  EXPECT_EQ(World::MujocoVersion(), std::string(mj_versionString()));
}

}  // namespace
}  // namespace mm::sim

__attribute__((noinline)) void* operator new(std::size_t size) {
  mm::sim::g_news.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
// Out of line: inlined into new/delete-expressions, GCC's -Wmismatched-new-delete would pair
// malloc with operator delete or the built-in operator new with free().
__attribute__((noinline)) void operator delete(void* p) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete(void* p, std::size_t) noexcept { std::free(p); }
