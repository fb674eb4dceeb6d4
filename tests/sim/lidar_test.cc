#include "mm/sim/lidar.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "common/allocation_counter.h"
#include "common/random_config.h"
#include "mm/control/obstacle_extraction.h"
#include "mm/sim/world.h"

namespace mm::sim {
namespace {

using control::Vector2d;
using control::Vector3d;
using control::Vector9d;
using ::testing::HasSubstr;

// ---- a small test rig: a laser on a yawing body, static obstacles ------------------------

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// The laser's site at (0, 0, 0.3) on body "rig" (hinge "yaw" about z), its own housing box in
// group 2 (like the robot's geoms), a floor, and `scene` (world-body geoms or bodies).
struct Rig {
  std::unique_ptr<mjModel, ModelDeleter> model;
  std::unique_ptr<mjData, DataDeleter> data;
  int site = -1;

  explicit Rig(const std::string& scene, const std::string& on_rig = "") {
    const std::string xml =
        "<mujoco><worldbody>"
        "<geom name='floor' type='plane' size='30 30 0.1'/>"
        "<body name='rig' pos='0 0 0.3'>"
        "<joint name='yaw' type='hinge' axis='0 0 1'/>"
        "<inertial pos='0 0 0' mass='1' diaginertia='0.01 0.01 0.01'/>"
        "<geom name='housing' type='box' size='0.03 0.03 0.04' group='2'/>"
        "<site name='lidar'/>" +
        on_rig + "</body>" + scene + "</worldbody></mujoco>";
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), "rig.xml", static_cast<int>(xml.size())), 0);
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "rig.xml")], xml.data(), xml.size());
    char error[1000] = "";
    model.reset(mj_loadXML("rig.xml", vfs.get(), error, sizeof error));
    mj_deleteVFS(vfs.get());
    if (!model) throw std::runtime_error(std::string("rig model: ") + error);
    data.reset(mj_makeData(model.get()));
    site = mj_name2id(model.get(), mjOBJ_SITE, "lidar");
    SetYaw(0.0);
  }
  void SetYaw(double yaw) {
    data->qpos[0] = yaw;
    mj_forward(model.get(), data.get());
  }
};

LidarConfig Quiet() {
  LidarConfig c;
  c.noise_enabled = false;
  return c;
}

double BeamAngle(const LidarScan& s, int i) { return s.angle_min + i * s.angle_increment; }

// Nearest t > 0 with |o + t u - c| = r, or +inf.
double RayCircle(const Vector2d& o, const Vector2d& u, const Vector2d& c, double r) {
  const Vector2d w = o - c;
  const double b = w.dot(u), disc = b * b - (w.squaredNorm() - r * r);
  if (disc < 0.0) return kNoReturn;
  const double t = -b - std::sqrt(disc);
  return t > 0.0 ? t : kNoReturn;
}

// ---- beams and geometry -----------------------------------------------------------------

TEST(Lidar, BeamLayoutIsTheUst10lx) {
  Rig rig("");
  Lidar lidar(rig.model.get(), rig.site);
  const LidarScan& s = lidar.scan();
  EXPECT_EQ(s.num_beams, 1081);
  EXPECT_EQ(static_cast<int>(s.ranges.size()), 1081);
  EXPECT_NEAR(s.angle_min, -135.0 * kDeg, 1e-15);
  EXPECT_NEAR(s.angle_increment, 0.25 * kDeg, 1e-15);
  EXPECT_NEAR(BeamAngle(s, 540), 0.0, 1e-15);  // straight ahead
  EXPECT_NEAR(BeamAngle(s, 1080), 135.0 * kDeg, 1e-12);
  EXPECT_EQ(s.range_min, 0.06);
  EXPECT_EQ(s.range_max, 10.0);
  EXPECT_EQ(s.sequence, -1);
  EXPECT_TRUE(std::isnan(s.t));
  EXPECT_DOUBLE_EQ(lidar.period(), 0.025);
}

// A wall whose face is the plane x = 2 for |y| <= 3, and a post of radius 0.1 at (-0.5, 1.5):
// every beam's range against the analytic one, at two yaws of the rig.
TEST(Lidar, RangesAndBearingsToAWallAndACylinderAreExact) {
  Rig rig(
      "<geom name='wall' type='box' pos='2.05 0 0.5' size='0.05 3 0.5'/>"
      "<geom name='post' type='cylinder' pos='-0.5 1.5 0.5' size='0.1 0.5'/>");
  Lidar lidar(rig.model.get(), rig.site, Quiet());
  const Vector2d post(-0.5, 1.5);
  for (const double yaw : {0.0, 0.7}) {
    rig.SetYaw(yaw);
    lidar.Reset();
    const LidarScan& s = lidar.Update(rig.model.get(), rig.data.get(), 0.0);
    ASSERT_EQ(s.sequence, 0);
    EXPECT_NEAR(s.sensor_pose_W[0], 0.0, 1e-12);
    EXPECT_NEAR(s.sensor_pose_W[1], 0.0, 1e-12);
    EXPECT_NEAR(s.sensor_pose_W[2], yaw, 1e-12);
    double worst = 0.0;
    int wall_hits = 0, post_hits = 0;
    for (int i = 0; i < s.num_beams; ++i) {
      const double a = yaw + BeamAngle(s, i);
      const Vector2d u(std::cos(a), std::sin(a));
      double expected = kNoReturn;
      if (u.x() > 0.0 && std::abs(2.0 * u.y() / u.x()) <= 3.0) expected = 2.0 / u.x();
      // Near the wall's ends a beam may hit its 0.1 m thick side instead: skip those.
      if (std::abs(std::abs(std::atan2(3.0, 2.0)) - std::abs(a)) < 0.5 * kDeg) continue;
      const double to_post = RayCircle(Vector2d::Zero(), u, post, 0.1);
      if (to_post < expected) expected = to_post;
      if (!std::isfinite(expected)) {
        EXPECT_EQ(s.ranges[i], kNoReturn) << "beam " << i;
        continue;
      }
      (expected == to_post ? post_hits : wall_hits)++;
      ASSERT_TRUE(std::isfinite(s.ranges[i])) << "beam " << i;
      worst = std::max(worst, std::abs(s.ranges[i] - expected));
    }
    EXPECT_LT(worst, 1e-6) << "yaw " << yaw;
    EXPECT_GT(wall_hits, 200);
    EXPECT_GT(post_hits, 15);
    std::printf("yaw %.1f: %d wall and %d post beams, worst range error %.2e m\n", yaw, wall_hits,
                post_hits, worst);
  }
  // Beam 540 lies along the site's +x: straight at the wall's face, 2 / cos(yaw).
  rig.SetYaw(0.7);
  lidar.Reset();
  EXPECT_NEAR(lidar.Update(rig.model.get(), rig.data.get(), 0.0).ranges[540], 2.0 / std::cos(0.7),
              1e-9);
}

TEST(Lidar, TargetsOutsideTheFieldOfViewAreUnseen) {
  // Posts of radius 0.1 at 2 m, bearings 140, -140 and 180 deg (outside +-135) and 130 deg.
  auto post = [](double deg) {
    const double a = deg * kDeg;
    return "<geom type='cylinder' pos='" + std::to_string(2.0 * std::cos(a)) + " " +
           std::to_string(2.0 * std::sin(a)) + " 0.5' size='0.1 0.5'/>";
  };
  Rig rig(post(140.0) + post(-140.0) + post(180.0) + post(130.0));
  Lidar lidar(rig.model.get(), rig.site, Quiet());
  const LidarScan& s = lidar.Update(rig.model.get(), rig.data.get(), 0.0);
  int seen = 0;
  for (int i = 0; i < s.num_beams; ++i) {
    if (!std::isfinite(s.ranges[i])) continue;
    ++seen;
    // Only the 130 deg post, within its half-width asin(0.1 / 2) = 2.87 deg.
    EXPECT_LT(std::abs(BeamAngle(s, i) - 130.0 * kDeg), 2.9 * kDeg) << "beam " << i;
  }
  EXPECT_GT(seen, 15);
}

TEST(Lidar, TargetsBeyondTheRangeLimitsGiveNoReturn) {
  // Beam 540 (+x): a post whose face is at 10.4 m; beam 900 (+y): one at 9.4 m; beam 180 (-y):
  // a box face at 0.04 m (below range_min 0.06 m).
  Rig near_far(
      "<geom type='cylinder' pos='10.5 0 0.5' size='0.1 0.5'/>"
      "<geom type='cylinder' pos='0 9.5 0.5' size='0.1 0.5'/>"
      "<geom type='box' pos='0 -0.09 0.3' size='0.01 0.05 0.1'/>");
  Lidar lidar(near_far.model.get(), near_far.site, Quiet());
  const LidarScan& s = lidar.Update(near_far.model.get(), near_far.data.get(), 0.0);
  EXPECT_EQ(s.ranges[540], kNoReturn);
  EXPECT_NEAR(s.ranges[900], 9.4, 1e-6);
  EXPECT_EQ(s.ranges[180], kNoReturn);
  // The same box with its face at 0.08 m is seen.
  Rig near("<geom type='box' pos='0 -0.13 0.3' size='0.01 0.05 0.1'/>");
  Lidar lidar2(near.model.get(), near.site, Quiet());
  EXPECT_NEAR(lidar2.Update(near.model.get(), near.data.get(), 0.0).ranges[180], 0.08, 1e-6);
  // Noise cannot push a return outside [range_min, range_max].
  LidarConfig loud;
  loud.noise_std_m = 1.0;
  Lidar lidar3(near_far.model.get(), near_far.site, loud);
  for (int k = 0; k < 20; ++k) {
    const LidarScan& n = lidar3.Update(near_far.model.get(), near_far.data.get(), k * 0.025);
    EXPECT_GE(n.ranges[900], 0.06);
    EXPECT_LE(n.ranges[900], 10.0);
  }
}

TEST(Lidar, RobotGroupIsInvisibleAndTheRobotsOwnTreeIsSeenThrough) {
  // A group-2 box on the world at x = 1 (in front of the wall at 2): invisible by default,
  // seen when no group is excluded. A group-0 geom on the rig's own tree (the robot, to the
  // lidar) at x = 0.5 is cast through either way.
  Rig rig(
      "<geom name='wall' type='box' pos='2.05 0 0.5' size='0.05 3 0.5'/>"
      "<geom name='ghost' type='box' pos='1.05 0 0.3' size='0.05 0.05 0.05' group='2'/>",
      "<body name='arm' pos='0.5 0 0'><geom type='box' size='0.05 0.05 0.05'/></body>");
  Lidar lidar(rig.model.get(), rig.site, Quiet());
  EXPECT_NEAR(lidar.Update(rig.model.get(), rig.data.get(), 0.0).ranges[540], 2.0, 1e-9);
  LidarConfig all = Quiet();
  all.robot_geom_group = -1;
  Lidar lidar_all(rig.model.get(), rig.site, all);
  EXPECT_NEAR(lidar_all.Update(rig.model.get(), rig.data.get(), 0.0).ranges[540], 1.0, 1e-9);
}

// ---- the real robot -----------------------------------------------------------------------

WorldConfig QuietWorld(const std::string& scene = "") {
  WorldConfig c;
  c.noise.enabled = false;
  c.scene_xml = scene;
  return c;
}

Vector9d Home(double x, double y, double yaw, bool push = false) {
  Vector9d q;
  if (push) {
    q << x, y, yaw, 0.0, -2.70526, -1.5708, -2.007128, -1.5708, 1.5708;
  } else {
    q << x, y, yaw, 0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  }
  return q;
}

TEST(LidarOnRobot, NoSelfHitsAndNoFloorInAnyArmPose) {
  // The robot alone: every beam must see nothing. The laser sits inside the chassis box and the
  // arm can reach down in front of it; the floor is parallel to the beams. Checked with the
  // robot group excluded (the default) and without it (then the robot-tree pass-through must
  // do the work alone).
  World world(QuietWorld());
  LidarConfig all = Quiet();
  all.robot_geom_group = -1;
  Lidar lidar(world.model(), world.lidar_site_id(), Quiet());
  Lidar lidar_all(world.model(), world.lidar_site_id(), all);
  std::vector<Vector9d> poses = {Home(0, 0, 0), Home(1.0, -2.0, 2.5, true), Vector9d::Zero()};
  Vector9d down = Home(0, 0, 0);  // the tool hanging low in front of the laser
  down.tail<6>() << 0.0, -0.5, 2.4, -0.4, -1.5708, 0.0;
  poses.push_back(down);
  std::mt19937_64 rng(3);
  for (int k = 0; k < 8; ++k) poses.push_back(control::testing::RandomConfiguration(rng));
  for (const Vector9d& q : poses) {
    world.Reset(q);
    lidar.Reset();
    lidar_all.Reset();
    const LidarScan& a = lidar.Update(world.model(), world.data(), world.time());
    const LidarScan& b = lidar_all.Update(world.model(), world.data(), world.time());
    int hits_a = 0, hits_b = 0;
    for (int i = 0; i < a.num_beams; ++i) {
      hits_a += std::isfinite(a.ranges[i]);
      hits_b += std::isfinite(b.ranges[i]);
    }
    EXPECT_EQ(hits_a, 0) << q.transpose();
    EXPECT_EQ(hits_b, 0) << q.transpose();
  }
  // The beams are horizontal: the sensor frame's z is the world's.
  const double* R = world.data()->site_xmat + 9 * world.lidar_site_id();
  EXPECT_NEAR(R[8], 1.0, 1e-12);
}

TEST(LidarOnRobot, SeesPostsWhereTheyAreFromAMovedAndTurnedBase) {
  // Static posts of radius 0.1 m around a base at (1, 0.5, yaw 0.4): the scan's sensor pose is
  // the mount (0.3932 m ahead of the base), and every beam matches the analytic range.
  const std::vector<Vector2d> posts = {Vector2d(3.0, 1.5), Vector2d(2.0, -0.5), Vector2d(1.5, 2.5),
                                       Vector2d(-0.5, 0.5)};
  std::string scene;
  for (const Vector2d& p : posts) {
    scene += "<geom type='cylinder' pos='" + std::to_string(p.x()) + " " + std::to_string(p.y()) +
             " 0.5' size='0.1 0.5'/>";
  }
  World world(QuietWorld(scene));
  Lidar lidar(world.model(), world.lidar_site_id(), Quiet());
  const Vector3d q_b(1.0, 0.5, 0.4);
  world.Reset(Home(q_b[0], q_b[1], q_b[2]));
  const LidarScan& s = lidar.Update(world.model(), world.data(), world.time());
  const Vector3d pose = control::SensorPoseFromBase(q_b);
  EXPECT_LT((s.sensor_pose_W - pose).norm(), 1e-9);
  double worst = 0.0;
  int hits = 0;
  for (int i = 0; i < s.num_beams; ++i) {
    const double a = pose[2] + BeamAngle(s, i);
    const Vector2d u(std::cos(a), std::sin(a));
    double expected = kNoReturn;
    for (const Vector2d& p : posts) {
      expected = std::min(expected, RayCircle(pose.head<2>(), u, p, 0.1));
    }
    if (!std::isfinite(expected)) {
      EXPECT_EQ(s.ranges[i], kNoReturn) << "beam " << i;
      continue;
    }
    ++hits;
    ASSERT_TRUE(std::isfinite(s.ranges[i])) << "beam " << i;
    worst = std::max(worst, std::abs(s.ranges[i] - expected));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(hits, 40);  // the post at (-0.5, 0.5) is behind the laser, outside +-135 deg

  // End to end with the default extraction: each post in front within 2 m of the base centre
  // is one obstacle within 1 cm of its centre.
  const control::ObstacleExtractor extractor;
  control::CircleObstacle out[16];
  const int n = extractor.Extract(ToScanView(s), out, 16);
  int matched = 0;
  for (const Vector2d& p : posts) {
    const double surface = (p - q_b.head<2>()).norm() - 0.1;
    if (surface > 2.0) continue;
    const double bearing =
        std::remainder(std::atan2(p.y() - pose[1], p.x() - pose[0]) - pose[2], 2.0 * M_PI);
    if (std::abs(bearing) > 130.0 * kDeg) continue;
    for (int k = 0; k < n; ++k) {
      if ((out[k].p_W - p).norm() < 0.01 && std::abs(out[k].r - 0.1) < 0.01) ++matched;
    }
  }
  EXPECT_EQ(matched, 2);  // (2.0, -0.5) and (1.5, 2.5) are in view and near
  EXPECT_EQ(n, 2);
}

TEST(LidarOnRobot, ScansAt40HzAndHoldsBetween) {
  // Noise on, a post in view: every scan differs from the last; between scans the held one is
  // returned bit for bit. Scan k is taken at the first 8 ms tick at or after k * 25 ms.
  World world(QuietWorld("<geom type='cylinder' pos='1.5 0 0.5' size='0.1 0.5'/>"));
  Lidar lidar(world.model(), world.lidar_site_id());  // noise on
  world.Reset(Home(0, 0, 0));
  std::vector<double> held;
  long k_next = 0;
  int scans = 0;
  for (int tick = 0; tick < 200; ++tick) {
    const double t = world.time();
    const LidarScan& s = lidar.Update(world.model(), world.data(), t);
    const bool due = tick * 0.008 >= k_next * 0.025 - 1e-9;
    if (due) {
      ++k_next;
      ++scans;
      EXPECT_EQ(s.sequence, scans - 1) << "tick " << tick;
      EXPECT_EQ(s.t, t);
      EXPECT_NE(held, s.ranges) << "tick " << tick;
      held = s.ranges;
    } else {
      EXPECT_EQ(s.sequence, scans - 1) << "tick " << tick;
      EXPECT_EQ(held, s.ranges) << "tick " << tick;
    }
    world.Step();
  }
  EXPECT_EQ(scans, 64);  // 1.6 s at 40 Hz: 0, 25, ..., 1575 ms
}

// ---- noise, determinism, allocation, errors ---------------------------------------------

TEST(Lidar, NoiseHasTheConfiguredStandardDeviation) {
  Rig rig("<geom name='wall' type='box' pos='2.05 0 0.5' size='0.05 30 0.5'/>");
  Lidar lidar(rig.model.get(), rig.site);  // sigma 0.03 m
  double sum = 0.0, sum2 = 0.0;
  long n = 0;
  for (int k = 0; k < 200; ++k) {
    const LidarScan& s = lidar.Update(rig.model.get(), rig.data.get(), k * 0.025);
    ASSERT_EQ(s.sequence, k);
    for (int i = 0; i < s.num_beams; ++i) {
      const double a = BeamAngle(s, i);
      if (std::abs(a) > 60.0 * kDeg) continue;  // the face at x = 2: 2 / cos(a) <= 4 m
      const double e = s.ranges[i] - 2.0 / std::cos(a);
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n, std = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(std, 0.03, 0.003);  // within 10 %
  EXPECT_NEAR(mean, 0.0, 5 * 0.03 / std::sqrt(static_cast<double>(n)));
  std::printf("noise over %ld returns: mean %.2e m, std %.5f m\n", n, mean, std);
}

TEST(Lidar, SameSeedSameScansOtherSeedOther) {
  Rig rig("<geom type='cylinder' pos='1.5 0 0.5' size='0.1 0.5'/>");
  LidarConfig c;
  c.seed = 42;
  Lidar a(rig.model.get(), rig.site, c), b(rig.model.get(), rig.site, c);
  c.seed = 43;
  Lidar other(rig.model.get(), rig.site, c);
  std::vector<std::vector<double>> first;
  for (int k = 0; k < 5; ++k) {
    const double t = k * 0.025;
    first.push_back(a.Update(rig.model.get(), rig.data.get(), t).ranges);
    EXPECT_EQ(first.back(), b.Update(rig.model.get(), rig.data.get(), t).ranges);
    EXPECT_NE(first.back(), other.Update(rig.model.get(), rig.data.get(), t).ranges);
  }
  a.Reset();  // an episode after Reset repeats exactly
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(first[k], a.Update(rig.model.get(), rig.data.get(), k * 0.025).ranges);
  }
}

TEST(Lidar, TimeGoingBackRestartsTheSchedule) {
  Rig rig("");
  Lidar lidar(rig.model.get(), rig.site, Quiet());
  lidar.Update(rig.model.get(), rig.data.get(), 0.0);
  lidar.Update(rig.model.get(), rig.data.get(), 0.030);
  EXPECT_EQ(lidar.scan().sequence, 1);
  EXPECT_EQ(lidar.Update(rig.model.get(), rig.data.get(), 0.040).sequence, 1);  // held
  EXPECT_EQ(lidar.Update(rig.model.get(), rig.data.get(), 0.0).sequence, 2);    // restarted
  EXPECT_EQ(lidar.Update(rig.model.get(), rig.data.get(), 0.010).sequence, 2);
  EXPECT_EQ(lidar.Update(rig.model.get(), rig.data.get(), 0.025).sequence, 3);
  // A jump skips the missed scans: the next is due at the next multiple of 25 ms.
  EXPECT_EQ(lidar.Update(rig.model.get(), rig.data.get(), 1.01).sequence, 4);
  EXPECT_EQ(lidar.Update(rig.model.get(), rig.data.get(), 1.024).sequence, 4);
  EXPECT_EQ(lidar.Update(rig.model.get(), rig.data.get(), 1.025).sequence, 5);
}

// The scan is mj_ray's, beam for beam, to the last bit: cast geom by geom (fan_raycast.h) in a
// scene of primitives, by mj_ray itself where there is a mesh.
TEST(Lidar, EveryRangeIsMjRaysWithOrWithoutAMesh) {
  const std::string primitives =
      "<geom type='cylinder' pos='1.5 0.4 0.5' size='0.1 0.5'/>"
      "<geom type='box' pos='-1 1 0.3' size='0.3 0.1 0.3' euler='0 0 0.5'/>"
      "<geom type='sphere' pos='0.5 -2 0.3' size='0.2'/>";
  const std::string mesh =
      "</worldbody><asset><mesh name='tetra' vertex='0 0 0 0.5 0 0 0 0.5 0 0 0 0.5'/></asset>"
      "<worldbody><geom type='mesh' mesh='tetra' pos='-1.5 -0.5 0.1'/>";
  for (const std::string& scene : {primitives, primitives + mesh}) {
    Rig rig(scene);
    Lidar lidar(rig.model.get(), rig.site, Quiet());
    const mjtByte groups[mjNGROUP] = {1, 1, 0, 1, 1, 1};  // Quiet()'s robot group 2 left out
    const int body = rig.model->site_bodyid[rig.site];
    for (double yaw : {0.0, 0.7}) {
      rig.SetYaw(yaw);
      lidar.Reset();
      const LidarScan& scan = lidar.Update(rig.model.get(), rig.data.get(), 0.0);
      const mjtNum* o = rig.data->site_xpos + 3 * rig.site;
      const mjtNum* R = rig.data->site_xmat + 9 * rig.site;
      int seen = 0;
      for (int i = 0; i < scan.num_beams; ++i) {
        const double a = BeamAngle(scan, i);
        mjtNum dir[3];
        for (int k = 0; k < 3; ++k) dir[k] = std::cos(a) * R[3 * k] + std::sin(a) * R[3 * k + 1];
        int geom = -1;
        const mjtNum r = mj_ray(rig.model.get(), rig.data.get(), o, dir, groups, 1, body, &geom);
        const double want = r < scan.range_min || r > scan.range_max ? kNoReturn : r;
        ASSERT_EQ(scan.ranges[i], want) << "beam " << i << ", yaw " << yaw;
        seen += want != kNoReturn;
      }
      EXPECT_GT(seen, 50) << "the posts are in view";
    }
  }
}

TEST(Lidar, UpdateDoesNotAllocate) {
  World world(WorldConfig{});
  Lidar lidar(world.model(), world.lidar_site_id());
  world.Reset(Home(0, 0, 0));
  const long before = mm::test::AllocationCount();
  for (int k = 0; k < 20; ++k) {
    lidar.Update(world.model(), world.data(), world.time());
    world.Step();
  }
  EXPECT_EQ(mm::test::AllocationCount() - before, 0);
  EXPECT_GE(lidar.scan().sequence, 5);
}

TEST(LidarErrors, BadSiteAndConfigAreNamed) {
  Rig rig("");
  auto message = [&](int site, const LidarConfig& c) {
    try {
      Lidar lidar(rig.model.get(), site, c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message(-1, {}), HasSubstr("Lidar: site id -1 not in the model's [0, 1) sites"));
  EXPECT_THAT(message(5, {}), HasSubstr("site id 5"));
  LidarConfig c;
  c.fov_rad = 0.0;
  EXPECT_THAT(message(rig.site, c), HasSubstr("LidarConfig.fov_rad: expected a finite number in (0, 6.28"));
  c = LidarConfig();
  c.range_max_m = 0.01;
  EXPECT_THAT(message(rig.site, c), HasSubstr("LidarConfig.range_max_m: expected a range > range_min_m = 0.06, found 0.01"));
  c = LidarConfig();
  c.rate_hz = -1.0;
  EXPECT_THAT(message(rig.site, c), HasSubstr("LidarConfig.rate_hz: expected a finite number > 0 (Hz), found -1"));
  c = LidarConfig();
  c.resolution_rad = 1e-7;
  EXPECT_THAT(message(rig.site, c),
              HasSubstr("LidarConfig.resolution_rad: expected fov_rad / resolution_rad <= 1e6"));
  c = LidarConfig();
  c.resolution_rad = 5.0;
  EXPECT_THAT(message(rig.site, c),
              HasSubstr("LidarConfig.resolution_rad: expected at most fov_rad = 4.71"));
  c = LidarConfig();
  c.robot_geom_group = 6;
  EXPECT_THAT(message(rig.site, c), HasSubstr("LidarConfig.robot_geom_group: expected an integer in [-1, 5], found 6"));
  EXPECT_EQ(message(rig.site, {}), "no error");
}

// The sensor-rate limits of config.h, shared with the scenario loader's lidar.rate_hz.
TEST(LidarErrors, RateWithinTheSensorLimits) {
  Rig rig("");
  auto message = [&](double rate_hz) {
    LidarConfig c;
    c.rate_hz = rate_hz;
    try {
      Lidar lidar(rig.model.get(), rig.site, c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(kMinSensorRateHz), "no error");
  EXPECT_EQ(message(kMaxSensorRateHz), "no error");
  EXPECT_THAT(message(0.099),
              HasSubstr("LidarConfig.rate_hz: expected a value in [0.1, 10000] Hz (scenario limit: a sample every 10 s to every 0.1 ms), found 0.099"));
  EXPECT_THAT(message(10001),
              HasSubstr("LidarConfig.rate_hz: expected a value in [0.1, 10000] Hz (scenario limit: a sample every 10 s to every 0.1 ms), found 10001"));
}

}  // namespace
}  // namespace mm::sim
