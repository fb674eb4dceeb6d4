#include "mm/scenario/experiment/perception.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mm/sim/scene.h"

namespace mm::scenario {
namespace {

// The robot at the origin, a post 2 m ahead of it; no range noise.
sim::World WorldWithAPost() {
  sim::SceneConfig scene;
  sim::ObstacleConfig post;
  post.position_m = Eigen::Vector2d(2.0, 0.0);
  post.radius_m = 0.1;
  scene.obstacles.push_back(post);
  sim::WorldConfig config;
  config.noise.enabled = false;
  config.scene_xml = sim::SceneXml(scene);
  sim::World world(config);
  control::Vector9d q0;
  q0 << 0.0, 0.0, 0.0, 0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  world.Reset(q0);
  return world;
}

PerceptionConfig Quiet(double inflation_m = 0.0) {
  PerceptionConfig config;
  config.sensor.noise_enabled = false;
  config.capacity = 8;
  config.inflation_m = inflation_m;
  config.confirm_scans = 1;  // every return at once: these tests are about one scan
  return config;
}

// The distance (m) from `p` to the nearest obstacle centre perceived.
double NearestCentre(const Perception& perception, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < perception.num_obstacles(); ++i) {
    best = std::min(best, (perception.obstacles()[i].p_W - p).norm());
  }
  return best;
}

TEST(Perception, ScansAtTheLidarsRateAndFindsThePost) {
  sim::World world = WorldWithAPost();
  Perception perception(Quiet(), world);
  EXPECT_TRUE(perception.Update(&world, control::Vector3d::Zero(), 0.0));
  EXPECT_EQ(perception.scan().sequence, 0);
  ASSERT_GE(perception.num_obstacles(), 1);
  EXPECT_LT(NearestCentre(perception, Eigen::Vector2d(2.0, 0.0)), 0.1);
  // 40 Hz: the next scan is due at 25 ms; between scans the obstacles are held.
  const int seen = perception.num_obstacles();
  EXPECT_FALSE(perception.Update(&world, control::Vector3d::Zero(), 0.008));
  EXPECT_EQ(perception.num_obstacles(), seen);
  EXPECT_FALSE(perception.Update(&world, control::Vector3d::Zero(), 0.024));
  EXPECT_TRUE(perception.Update(&world, control::Vector3d::Zero(), 0.032));
  EXPECT_EQ(perception.scan().sequence, 1);
}

FaultSpec LidarFault(FaultType type, double t_s, double duration_s) {
  FaultSpec f;
  f.params = DefaultParams(type);
  f.t_s = t_s;
  f.duration_s = duration_s;
  return f;
}

// Through a blackout no scan reaches the memory: Update says so, the obstacles and their stamp
// stay those of the last scan; after it, scans come again.
TEST(Perception, BlackoutKeepsTheLastScansObstaclesAndStamp) {
  sim::World world = WorldWithAPost();
  Perception perception(Quiet(), world);
  FaultInjector faults({LidarFault(FaultType::kLidarBlackout, 0.03, 0.1)}, 1, 1.0);
  faults.BeginTick(0.0);
  EXPECT_TRUE(perception.Update(&world, control::Vector3d::Zero(), 0.0, &faults));
  EXPECT_EQ(perception.stamp(), 0.0);
  const int seen = perception.num_obstacles();
  ASSERT_GE(seen, 1);
  for (double t = 0.032; t < 0.13; t += 0.008) {
    faults.BeginTick(t);
    EXPECT_FALSE(perception.Update(&world, control::Vector3d::Zero(), t, &faults)) << t;
    EXPECT_EQ(perception.stamp(), 0.0) << t;
    EXPECT_EQ(perception.num_obstacles(), seen) << t;
  }
  faults.BeginTick(0.136);  // the scan of 0.125 s went to the blackout; 0.15 s is next
  EXPECT_FALSE(perception.Update(&world, control::Vector3d::Zero(), 0.136, &faults));
  faults.BeginTick(0.152);
  EXPECT_TRUE(perception.Update(&world, control::Vector3d::Zero(), 0.152, &faults));
  EXPECT_EQ(perception.stamp(), perception.scan().t);
  EXPECT_GT(perception.stamp(), 0.13);
}

// An occluded sector hides the post ahead from the extraction; the sensor's own scan is not
// changed (the faults act on a copy).
TEST(Perception, OcclusionHidesThePostAheadOnACopy) {
  sim::World world = WorldWithAPost();
  PerceptionConfig config = Quiet();
  config.memory_s = 0.0;
  Perception perception(config, world);
  FaultInjector faults({MakeFault(LidarOcclusionParams{Eigen::Vector2d(-0.3, 0.3)}, 0.0, 1.0)}, 1,
                       1.0);
  faults.BeginTick(0.0);
  EXPECT_TRUE(perception.Update(&world, control::Vector3d::Zero(), 0.0, &faults));
  EXPECT_EQ(perception.num_obstacles(), 0);
  const sim::LidarScan& scan = perception.scan();
  const int ahead = static_cast<int>(std::lround(-scan.angle_min / scan.angle_increment));
  EXPECT_NEAR(scan.ranges[ahead], 2.0 - 0.1 - 0.3932, 0.02);  // the laser is 0.39 m ahead
}

TEST(Perception, PlacesTheObstaclesFromTheMeasuredBasePose) {
  // The scan is taken at the true pose; the circles go where the measured pose says.
  sim::World world = WorldWithAPost();
  Perception perception(Quiet(), world);
  perception.Update(&world, control::Vector3d(0.5, 0.0, 0.0), 0.0);
  EXPECT_LT(NearestCentre(perception, Eigen::Vector2d(2.5, 0.0)), 0.1);
  EXPECT_GT(NearestCentre(perception, Eigen::Vector2d(2.0, 0.0)), 0.4);
}

TEST(Perception, InflationAddsToEveryRadius) {
  sim::World world = WorldWithAPost();
  Perception plain(Quiet(), world), inflated(Quiet(0.05), world);
  plain.Update(&world, control::Vector3d::Zero(), 0.0);
  inflated.Update(&world, control::Vector3d::Zero(), 0.0);
  ASSERT_EQ(plain.num_obstacles(), inflated.num_obstacles());
  ASSERT_GE(plain.num_obstacles(), 1);
  for (int i = 0; i < plain.num_obstacles(); ++i) {
    EXPECT_NEAR(inflated.obstacles()[i].r - plain.obstacles()[i].r, 0.05, 1e-12);
  }
}

TEST(Perception, ABadSensorConfigIsRefused) {
  sim::World world = WorldWithAPost();
  PerceptionConfig config = Quiet();
  config.sensor.rate_hz = -1.0;
  EXPECT_THROW(Perception(config, world), std::invalid_argument);
}

}  // namespace
}  // namespace mm::scenario
