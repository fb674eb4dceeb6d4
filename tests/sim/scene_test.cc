#include "mm/sim/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mm/control/kinematics.h"
#include "mm/control/robot_model.h"
#include "mm/sim/lidar.h"
#include "mm/sim/obstacle_motion.h"

namespace mm::sim {
namespace {

using control::Vector6d;
using control::Vector9d;
using ::testing::HasSubstr;

// The tool pointing straight down (world -z); tip at (1.075, -0.154, 0.601) m.
Vector9d ToolDown() {
  Vector9d q;
  q << 0, 0, 0, 0, -2.3, -1.3, -4.253982, -1.5708, 1.5708;
  return q;
}

constexpr double kFoamStiffness = 3000.0;  // N/m, models/ur10_ridgeback.xml (the one place)

SceneConfig TableUnderTip(double gap_m) {
  SceneConfig c;
  c.table.enabled = true;
  c.table.center_m = Eigen::Vector2d(1.075, -0.154);
  c.table.size_m = Eigen::Vector2d(0.6, 0.6);
  c.table.height_m = 0.6012 - gap_m;
  return c;
}

WorldConfig Quiet(const SceneConfig& scene) {
  WorldConfig w;
  w.noise.enabled = false;
  w.scene_xml = SceneXml(scene);
  return w;
}

// Arm joint rates that move the tip straight down at v (m/s), orientation held.
Vector9d DownCommand(const World& world, double v) {
  static const control::RobotModel model = control::RobotModel::FromUrdfFile(
      control::RobotModel::DefaultUrdfPath(), control::RobotModel::kDefaultEeFrame);
  control::KinematicsData kin;
  control::ComputeKinematics(model, world.TrueQ(), &kin);
  const Eigen::Matrix<double, 6, 6> J = kin.J_WE.rightCols<6>();
  Vector6d twist = Vector6d::Zero();
  twist[2] = -v;
  Vector9d u = Vector9d::Zero();
  u.tail<6>() = J.fullPivLu().solve(twist);
  return u;
}

TEST(SceneXml, IsEmptyWithNothingEnabledAndNamesTheParts) {
  EXPECT_EQ(SceneXml(SceneConfig{}), "");
  SceneConfig c;
  c.table.enabled = true;
  c.barrel.enabled = true;
  const std::string xml = SceneXml(c);
  EXPECT_THAT(xml, HasSubstr("name=\"table_top\""));
  EXPECT_THAT(xml, HasSubstr("name=\"barrel\""));
  EXPECT_THAT(xml, HasSubstr("freejoint"));
  EXPECT_THAT(xml, HasSubstr("priority=\"1\""));
}

TEST(SceneXml, RejectsBadValuesNamingTheField) {
  SceneConfig c;
  c.table.height_m = 0.01;
  try {
    SceneXml(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("table.height_m"));
  }
  SceneConfig p;
  p.perturbation.enabled = true;
  EXPECT_THROW(SceneXml(p), std::invalid_argument);
  SceneConfig b;
  b.barrel.mass_kg = -1.0;
  EXPECT_THROW(ValidateSceneConfig(b), std::invalid_argument);
}

// ---- Moving posts ------------------------------------------------------------------------

ObstacleConfig PostAt(double x, double y) {
  ObstacleConfig o;
  o.position_m = Eigen::Vector2d(x, y);
  return o;
}

TEST(ObstacleMotion, ConstantVelocityAndAPiecewiseLinearPathHeldAtItsEnds) {
  ObstacleConfig v = PostAt(1.0, 2.0);
  EXPECT_FALSE(ObstacleMoves(v));
  EXPECT_EQ(ObstacleAt(v, 5.0).p_W, Eigen::Vector2d(1.0, 2.0));
  v.velocity_mps = Eigen::Vector2d(-0.1, 0.2);
  EXPECT_TRUE(ObstacleMoves(v));
  EXPECT_TRUE(ObstacleAt(v, 3.0).p_W.isApprox(Eigen::Vector2d(0.7, 2.6), 1e-15));
  EXPECT_EQ(ObstacleAt(v, 3.0).v_W, v.velocity_mps);
  ObstacleConfig p;
  p.path = {{1.0, Eigen::Vector2d(0.0, 0.0)},
            {3.0, Eigen::Vector2d(2.0, 0.0)},
            {4.0, Eigen::Vector2d(2.0, -1.0)}};
  EXPECT_TRUE(ObstacleMoves(p));
  EXPECT_EQ(ObstacleAt(p, 0.0).p_W, Eigen::Vector2d(0.0, 0.0));  // held before the first
  EXPECT_EQ(ObstacleAt(p, 0.0).v_W, Eigen::Vector2d::Zero());
  EXPECT_TRUE(ObstacleAt(p, 2.0).p_W.isApprox(Eigen::Vector2d(1.0, 0.0)));
  EXPECT_TRUE(ObstacleAt(p, 2.0).v_W.isApprox(Eigen::Vector2d(1.0, 0.0)));
  EXPECT_TRUE(ObstacleAt(p, 3.5).p_W.isApprox(Eigen::Vector2d(2.0, -0.5)));
  EXPECT_TRUE(ObstacleAt(p, 3.5).v_W.isApprox(Eigen::Vector2d(0.0, -1.0)));
  EXPECT_EQ(ObstacleAt(p, 9.0).p_W, Eigen::Vector2d(2.0, -1.0));  // held after the last
  EXPECT_EQ(ObstacleAt(p, 9.0).v_W, Eigen::Vector2d::Zero());
}

TEST(SceneXml, AStaticPostIsTheSameGeomAsBeforeAMovingOneAMocapBody) {
  SceneConfig c;
  c.obstacles = {PostAt(1.0, -0.5), PostAt(2.0, 0.5)};
  c.obstacles[1].velocity_mps = Eigen::Vector2d(-0.1, 0.0);
  const std::string xml = SceneXml(c);
  EXPECT_THAT(xml, HasSubstr("<geom name=\"obstacle0\" type=\"cylinder\" pos=\"1 -0.5 0.5\" "
                             "size=\"0.10000000000000001 0.5\" rgba=\"0.85 0.45 0.1 1\"/>\n"));
  EXPECT_THAT(xml, HasSubstr("<body name=\"obstacle1_body\" mocap=\"true\" pos=\"2 0.5 0.5\">"));
  EXPECT_EQ(xml.find("obstacle0_body"), std::string::npos);
}

TEST(SceneXml, RejectsABadPathNamingTheKey) {
  auto message = [](const ObstacleConfig& o) {
    SceneConfig c;
    c.obstacles = {PostAt(0.0, 0.0), o};
    try {
      ValidateSceneConfig(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ObstacleConfig o;
  o.path = {{1.0, Eigen::Vector2d(0.0, 1.0)}, {1.0, Eigen::Vector2d(1.0, 1.0)}};
  EXPECT_THAT(message(o), HasSubstr("obstacles[1].path[1].t_s: expected a time > the previous"));
  o.path[1].t_s = 2.0;
  o.velocity_mps = Eigen::Vector2d(0.1, 0.0);
  EXPECT_THAT(message(o), HasSubstr("obstacles[1].velocity_mps"));
  o.velocity_mps.setZero();
  o.position_m = Eigen::Vector2d(0.5, 0.5);
  EXPECT_THAT(message(o), HasSubstr("obstacles[1].position_m: with a path"));
  o.position_m = Eigen::Vector2d(0.0, 1.0);  // the path's start: fine
  EXPECT_EQ(message(o), "no error");
  o.path[0].position_m.x() = std::nan("");
  EXPECT_THAT(message(o), HasSubstr("obstacles[1].path[0].position_m"));
}

// The scene moves a moving post each tick; the physics and the lidar meet it where
// ObstacleAt puts it at the end of the step.
TEST(Scene, MovesAMovingPostWhereObstacleAtSaysAndTheLidarSeesIt) {
  SceneConfig c;
  c.obstacles = {PostAt(2.0, 0.0)};
  c.obstacles[0].velocity_mps = Eigen::Vector2d(-0.25, 0.0);
  WorldConfig w;
  w.noise.enabled = false;
  w.scene_xml = SceneXml(c);
  World world(w);
  world.Reset(Vector9d::Zero());
  const Scene scene(c, world);
  ASSERT_TRUE(scene.has_moving_obstacles());
  LidarConfig lc;
  lc.noise_enabled = false;
  Lidar lidar = world.MakeLidar(lc);
  const int geom = mj_name2id(world.model(), mjOBJ_GEOM, "obstacle0");
  double t = 0.0;
  for (int k = 0; k < 250; ++k) {  // 2 s
    scene.MoveObstacles(t + 0.008, &world);
    world.Step();
    t += 0.008;
  }
  const Eigen::Vector2d expected = ObstacleAt(c.obstacles[0], t).p_W;  // (1.5, 0)
  EXPECT_NEAR(world.data()->geom_xpos[3 * geom], expected.x(), 1e-12);
  EXPECT_NEAR(world.data()->geom_xpos[3 * geom + 1], expected.y(), 1e-12);
  // The beam straight ahead hits the post's near face: 1.5 - 0.1 m from the axis, less the
  // laser's offset ahead of the base centre.
  const LidarScan& scan = world.UpdateLidar(&lidar, t);
  const double ahead = scan.ranges[scan.ranges.size() / 2];
  EXPECT_NEAR(ahead + world.LidarSitePosition().x(), expected.x() - 0.1, 0.01);
}

TEST(Scene, ThrowsWhenTheWorldLacksAnEnabledPart) {
  World world(WorldConfig{});
  SceneConfig c;
  c.barrel.enabled = true;
  EXPECT_THROW(Scene(c, world), std::runtime_error);
}

// Press the tip onto the table, then hold still: the contact force is the foam's spring force
// k * (compression from its rest deflection), and the FT reading (world frame, the force the EE
// applies, tasks.h) is the same force pointing down.
class TableContact : public ::testing::Test {
 protected:
  void Press(double depth_m) {
    const SceneConfig scene = TableUnderTip(0.001);
    world_ = std::make_unique<World>(Quiet(scene));
    world_->Reset(ToolDown());
    scene_ = std::make_unique<Scene>(scene, *world_);
    rest_deflection_ = world_->foam_deflection();
    const double v = 0.02;
    const int ticks = static_cast<int>(std::lround((depth_m + 0.001) / v / 0.008));
    for (int k = 0; k < ticks; ++k) {
      world_->SetCommand(DownCommand(*world_, v));
      world_->Step();
    }
    world_->SetCommand(Vector9d::Zero());
    for (int k = 0; k < 250; ++k) world_->Step();  // 2 s to settle
  }
  std::unique_ptr<World> world_;
  std::unique_ptr<Scene> scene_;
  double rest_deflection_ = 0.0;
};

TEST_F(TableContact, ForceAtEquilibriumIsStiffnessTimesCompression) {
  Press(0.008);
  const double compression = rest_deflection_ - world_->foam_deflection();
  const double force = scene_->TableContactForce(*world_);
  EXPECT_GT(compression, 0.003);  // the servo yields part of the 8 mm
  EXPECT_NEAR(force, kFoamStiffness * compression, 0.02 * force);
  EXPECT_GT(force, 9.0);
}

TEST_F(TableContact, FtReadsTheContactForceInTheWorldFramePointingDown) {
  Press(0.008);
  const double force = scene_->TableContactForce(*world_);
  world_->Step();
  const Measurement& m = world_->Measure();
  EXPECT_NEAR(m.w_ee[2], -force, 0.3);  // the EE pushes down on the table
  EXPECT_NEAR(m.w_ee[0], 0.0, 0.5);
  EXPECT_NEAR(m.w_ee[1], 0.0, 0.5);
  EXPECT_EQ(mjNWARNING > 0 ? world_->data()->warning[mjWARN_BADQACC].number : 0, 0);
}

TEST(Scene, BarrelRestsOnTheFloorAndThePulseShovesIt) {
  SceneConfig c;
  c.barrel.enabled = true;
  c.barrel.position_m = Eigen::Vector2d(3.0, 1.0);
  c.perturbation.enabled = true;
  c.perturbation.time_s = 0.5;
  c.perturbation.duration_s = 0.3;
  c.perturbation.force_N = Eigen::Vector3d(0.0, 60.0, 0.0);
  WorldConfig w;
  w.scene_xml = SceneXml(c);
  World world(w);
  world.Reset(Vector9d::Zero());
  const Scene scene(c, world);
  ASSERT_TRUE(scene.has_barrel());
  EXPECT_FALSE(scene.has_table());
  for (int k = 0; k < 60; ++k) {  // 0.48 s: before the pulse
    scene.ApplyDisturbances(world.time(), &world);
    world.Step();
  }
  control::Pose X = scene.BarrelPose(world);
  EXPECT_NEAR(X.p.x(), 3.0, 1e-3);
  EXPECT_NEAR(X.p.y(), 1.0, 1e-3);
  EXPECT_NEAR(X.p.z(), 0.425, 2e-3);
  EXPECT_FALSE(scene.PerturbationActive(0.49));
  EXPECT_TRUE(scene.PerturbationActive(0.5));
  EXPECT_FALSE(scene.PerturbationActive(0.8));
  for (int k = 0; k < 250; ++k) {
    scene.ApplyDisturbances(world.time(), &world);
    world.Step();
  }
  X = scene.BarrelPose(world);
  // 60 N against 0.4 * 8 kg * g = 31 N of friction for 0.3 s, then it slides to a stop.
  EXPECT_GT(X.p.y(), 1.05);
  EXPECT_LT(X.p.y(), 1.5);
  EXPECT_NEAR(X.p.x(), 3.0, 0.01);
  EXPECT_NEAR(X.p.z(), 0.425, 2e-3);  // upright
  EXPECT_EQ(world.data()->xfrc_applied[6 * mj_name2id(world.model(), mjOBJ_BODY, "barrel") + 1],
            0.0);
  EXPECT_DOUBLE_EQ(scene.BarrelContactForce(world), 0.0);
}

}  // namespace
}  // namespace mm::sim
