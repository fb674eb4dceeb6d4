// Ground-truth contacts and arm clearance: the exact geom-post distance against dense sampling
// of the geom's surface, MuJoCo's contacts classified, and the metric's counting.
#include "mm/scenario/contact_metrics.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "mm/control/arm_collision.h"
#include "mm/control/link_kinematics.h"
#include "mm/control/solid_distance.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/scene.h"

namespace mm::scenario {
namespace {

sim::World WorldWithPost(double x, double y) {
  sim::SceneConfig scene;
  scene.obstacles.push_back({Eigen::Vector2d(x, y), 0.1, 2.0});
  sim::WorldConfig w;
  w.noise.enabled = false;
  w.scene_xml = sim::SceneXml(scene);
  sim::World world(w);
  control::Vector9d q0;
  q0 << 0, 0, 0, HomeArm("standard");
  world.Reset(q0);
  return world;
}

// The nearest of a grid of points on the cylinder's surface (side and caps) to the post.
double SampledDistance(const sim::World& world, int geom, int post) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  control::SolidObstacle o;
  o.shape = control::SolidObstacle::Shape::kUprightCylinder;
  o.p_W = Eigen::Vector3d(d->geom_xpos + 3 * post);
  o.half = Eigen::Vector3d(m->geom_size[3 * post], 0, m->geom_size[3 * post + 1]);
  const Eigen::Vector3d c(d->geom_xpos + 3 * geom);
  const mjtNum* R = d->geom_xmat + 9 * geom;
  const Eigen::Vector3d e1(R[0], R[3], R[6]), e2(R[1], R[4], R[7]), a(R[2], R[5], R[8]);
  const double r = m->geom_size[3 * geom], h = m->geom_size[3 * geom + 1];
  double best = INFINITY;
  Eigen::Vector3d n;
  for (int i = 0; i <= 400; ++i) {
    const double t = -h + 2 * h * i / 400.0;
    for (int k = 0; k < 720; ++k) {
      const double phi = 2 * M_PI * k / 720.0;
      for (const double rho : {r, 0.5 * r, 0.0}) {
        if (rho < r && i != 0 && i != 400) continue;  // the caps' insides only at the ends
        const Eigen::Vector3d p = c + t * a + rho * (std::cos(phi) * e1 + std::sin(phi) * e2);
        best = std::min(best, control::SignedDistance(o, p, &n));
      }
    }
  }
  return best;
}

TEST(GeomPostDistance, MatchesSamplingOfTheGeom) {
  const sim::World world = WorldWithPost(0.9, 0.3);
  const mjModel* m = world.model();
  const int post = mj_name2id(m, mjOBJ_GEOM, "obstacle0");
  ASSERT_GE(post, 0);
  for (const char* name : {"upper_arm", "forearm", "wrist_1", "wrist_2", "tool_rod", "shoulder"}) {
    const int g = mj_name2id(m, mjOBJ_GEOM, name);
    ASSERT_GE(g, 0) << name;
    const double exact = GeomPostDistance(world, g, post);
    const double sampled = SampledDistance(world, g, post);
    EXPECT_LE(exact, sampled + 1e-9) << name;  // the minimum is below every sample
    EXPECT_NEAR(exact, sampled, 2e-4) << name;
    EXPECT_GT(exact, 0.0) << name;
  }
  // The foam ball: its centre's distance minus its radius.
  const int foam = mj_name2id(m, mjOBJ_GEOM, "foam");
  const Eigen::Vector3d p(world.data()->geom_xpos + 3 * foam);
  EXPECT_NEAR(GeomPostDistance(world, foam, post),
              std::hypot(p.x() - 0.9, p.y() - 0.3) - 0.1 - 0.02, 1e-12);
}

TEST(ContactProbe, ClearArmHasNoContactAndItsNearestGeomsDistance) {
  const sim::World world = WorldWithPost(0.9, 0.3);
  const ContactProbe probe(world);
  EXPECT_EQ(probe.num_posts(), 1);
  const ContactSample s = probe.Measure(world);
  EXPECT_EQ(s.contacts, 0);
  const mjModel* m = world.model();
  const int post = mj_name2id(m, mjOBJ_GEOM, "obstacle0");
  double nearest = INFINITY;
  for (const char* name : {"ur10_base", "shoulder", "upper_arm", "forearm", "wrist_1", "wrist_2",
                           "wrist_3", "ft300", "tool_rod", "foam"}) {
    nearest = std::min(nearest, GeomPostDistance(world, mj_name2id(m, mjOBJ_GEOM, name), post));
  }
  // The probe takes the capsule's closed form where the nearest axis point is inside the
  // axis: the same distance as the search, to rounding.
  EXPECT_NEAR(s.arm_clearance_m, nearest, 1e-9);
  EXPECT_GT(s.arm_clearance_m, 0.1);
  // A later tick that cannot lower the run's minimum reports a bound that does not either.
  EXPECT_GE(probe.Measure(world).arm_clearance_m, s.arm_clearance_m - 1e-12);
}

TEST(ContactProbe, APostThroughTheForearmIsAContactAndANegativeClearance) {
  const sim::World world = WorldWithPost(0.9, 0.0);  // the forearm passes x = 0.9 at y = -0.04
  const ContactSample s = ContactProbe(world).Measure(world);
  EXPECT_GT(s.contacts, 0);
  EXPECT_LT(s.arm_clearance_m, -0.01);
}

// The controller's capsules (control/arm_collision.h) are the simulator's geoms: each capsule's
// segment is its MJCF cylinder's axis (the sphere's centre) and its radius the geom's, at random
// configurations; so the stated capsules' sizes and frames are the twin's.
TEST(ArmCapsules, AreTheMjcfGeoms) {
  const control::RobotModel model = control::RobotModel::FromUrdfFile(
      control::RobotModel::DefaultUrdfPath(), control::RobotModel::kDefaultEeFrame);
  sim::World world = WorldWithPost(5.0, 5.0);
  const mjModel* m = world.model();
  const std::map<std::string, std::string> geom_of = {
      {"shoulder_link", "shoulder"}, {"upper_arm_link", "upper_arm"}, {"forearm_link", "forearm"},
      {"wrist_1_link", "wrist_1"},   {"wrist_2_link", "wrist_2"},     {"wrist_3_link", "wrist_3"},
      {"ft300_link", "ft300"},       {"tool_rod", "tool_rod"},        {"foam", "foam"}};
  const std::vector<control::ArmCapsule> capsules = control::ArmCapsules(model);
  ASSERT_EQ(capsules.size(), geom_of.size());
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 10; ++k) {
    control::Vector9d q;
    for (int i = 0; i < 9; ++i) q[i] = u(rng);
    world.Reset(q);
    control::LinkFrames frames;
    control::ComputeLinkFrames(model, world.TrueQ(), &frames);
    for (const control::ArmCapsule& c : capsules) {
      const int g = mj_name2id(m, mjOBJ_GEOM, geom_of.at(c.name).c_str());
      ASSERT_GE(g, 0) << c.name;
      const Eigen::Vector3d centre(world.data()->geom_xpos + 3 * g);
      const mjtNum* R = world.data()->geom_xmat + 9 * g;
      const double h = m->geom_type[g] == mjGEOM_CYLINDER ? m->geom_size[3 * g + 1] : 0.0;
      const Eigen::Vector3d half = h * Eigen::Vector3d(R[2], R[5], R[8]);
      const Eigen::Vector3d a = control::LinkPoint(frames, c.joint, c.a_J);
      const Eigen::Vector3d b = control::LinkPoint(frames, c.joint, c.b_J);
      // Either end may be the axis's first: compare the unordered pair.
      const double err = std::min((a - (centre - half)).norm() + (b - (centre + half)).norm(),
                                  (a - (centre + half)).norm() + (b - (centre - half)).norm());
      // The foam rides on its slide, which sags under the ball's weight (~0.1 mm at 3000 N/m).
      EXPECT_LT(err, c.name == "foam" ? 5e-4 : 1e-6) << c.name;
      EXPECT_DOUBLE_EQ(c.radius, m->geom_size[3 * g]) << c.name;
    }
  }
}

TEST(ContactMetrics, CountsContactsAsTheyBeginAndTheTicksInContact) {
  ContactMetrics metrics(true);
  TickRecord tick;
  for (const int contacts : {0, 2, 2, 0, 1, 0}) {
    tick.obstacle_contacts = contacts;
    tick.arm_clearance_m = contacts > 0 ? -0.002 * contacts : 0.05;
    metrics.Add(tick);
  }
  const Metrics out = metrics.Finish();
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].first, "contacts_with_obstacles");
  EXPECT_EQ(out[0].second, 2.0);
  EXPECT_EQ(out[1].second, 3.0);
  EXPECT_EQ(out[2].first, "min_arm_clearance_m");
  EXPECT_DOUBLE_EQ(out[2].second, -0.004);
  EXPECT_EQ(ContactMetrics(false).Finish().size(), 2u);  // no posts: no clearance
}

}  // namespace
}  // namespace mm::scenario
