// Ground-truth contacts and arm clearance: the exact geom-post distance against dense sampling
// of the geom's surface, and MuJoCo's contacts classified.
#include "mm/sim/contact_probe.h"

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
#include "mm/sim/scene.h"

namespace mm::sim {
namespace {

World WorldWithPost(double x, double y, double radius = 0.1, double height = 2.0) {
  SceneConfig scene;
  ObstacleConfig post;
  post.position_m = Eigen::Vector2d(x, y);
  post.radius_m = radius;
  post.height_m = height;
  scene.obstacles.push_back(post);
  WorldConfig w;
  w.noise.enabled = false;
  w.scene_xml = SceneXml(scene);
  World world(w);
  control::Vector9d q0;
  // The paper's standard home (docs/sources.md §1).
  q0 << 0, 0, 0, 0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  world.Reset(q0);
  return world;
}

// The nearest of a grid of points on the cylinder's surface (side and caps) to the post.
double SampledDistance(const World& world, int geom, int post) {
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
  const World world = WorldWithPost(0.9, 0.3);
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

control::SolidObstacle PostOf(const World& world, int post) {
  control::SolidObstacle o;
  o.shape = control::SolidObstacle::Shape::kUprightCylinder;
  o.p_W = Eigen::Vector3d(world.data()->geom_xpos + 3 * post);
  o.half = Eigen::Vector3d(world.model()->geom_size[3 * post], 0,
                           world.model()->geom_size[3 * post + 1]);
  return o;
}

// An independent reference: the minimum of the post's signed distance over the cylinder geom
// by three nested golden-section searches (along the axis, across the disc, along the chord),
// each over a convex partial minimum, to 1e-10 m.
double NestedSearchDistance(const World& world, int geom, int post) {
  const control::SolidObstacle o = PostOf(world, post);
  const mjModel* m = world.model();
  const Eigen::Vector3d c(world.data()->geom_xpos + 3 * geom);
  const mjtNum* R = world.data()->geom_xmat + 9 * geom;
  const Eigen::Vector3d e1(R[0], R[3], R[6]), e2(R[1], R[4], R[7]), a(R[2], R[5], R[8]);
  const double r = m->geom_size[3 * geom], h = m->geom_size[3 * geom + 1];
  constexpr double kTol = 1e-10;
  Eigen::Vector3d n;
  auto chord = [&](double t, double u) {
    const double w = std::sqrt(std::max(0.0, r * r - u * u));
    auto f = [&](double v) { return control::SignedDistance(o, c + t * a + u * e1 + v * e2, &n); };
    return f(control::GoldenMinimum(f, -w, w, kTol));
  };
  auto disc = [&](double t) {
    auto f = [&](double u) { return chord(t, u); };
    return f(control::GoldenMinimum(f, -r, r, kTol));
  };
  return disc(control::GoldenMinimum(disc, -h, h, kTol));
}

// Random arm configurations beside posts of several heights (the caps and rims matter when
// short), clear, touching or through the geom: the exact distance is never above the reference
// and agrees with it to its accuracy.
TEST(GeomPostDistance, MatchesANestedSearchAtRandomConfigurations) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int num_near = 0, num_cap_nearest = 0, num_touching = 0;
  const char* kGeoms[] = {"shoulder", "upper_arm", "forearm", "wrist_1",
                          "wrist_2",  "wrist_3",   "ft300",   "tool_rod"};
  for (int k = 0; k < 16; ++k) {
    control::Vector9d q;
    q << 0, 0, 0, 0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;  // the standard home
    for (int i = 3; i < 9; ++i) q[i] += 1.2 * u(rng);
    // The post at a random geom of this configuration, its top near the geom's height.
    World probe = WorldWithPost(5.0, 5.0);
    probe.Reset(q);
    const int near = mj_name2id(probe.model(), mjOBJ_GEOM, kGeoms[k % 8]);
    const Eigen::Vector3d p(probe.data()->geom_xpos + 3 * near);
    const double radius = 0.1 + 0.05 * u(rng);
    const double offset = k % 2 == 0 ? 0.08 : 0.25;  // m: through the geom or beside it
    World world = WorldWithPost(p.x() + offset * u(rng), p.y() + offset * u(rng), radius,
                                     std::max(0.2, p.z() + 0.15 * u(rng)));
    world.Reset(q);
    const mjModel* m = world.model();
    const int post = mj_name2id(m, mjOBJ_GEOM, "obstacle0");
    for (const char* name : kGeoms) {
      const int g = mj_name2id(m, mjOBJ_GEOM, name);
      // Far (the centre's xy distance less both sizes): not worth the reference's time.
      const Eigen::Vector3d c(world.data()->geom_xpos + 3 * g);
      if (std::hypot(c.x() - world.data()->geom_xpos[3 * post],
                     c.y() - world.data()->geom_xpos[3 * post + 1]) -
              m->geom_size[3 * g] - m->geom_size[3 * g + 1] - radius >
          0.2) {
        continue;
      }
      const double reference = NestedSearchDistance(world, g, post);
      ++num_near;
      const double exact = GeomPostDistance(world, g, post);
      const mjtNum* R = world.data()->geom_xmat + 9 * g;
      const Eigen::Vector3d half = m->geom_size[3 * g + 1] * Eigen::Vector3d(R[2], R[5], R[8]);
      const control::SegmentClosest axis =
          control::ClosestOnSegment(c - half, c + half, PostOf(world, post));
      num_cap_nearest += reference > 0.0 && (axis.s == 0.0 || axis.s == 1.0);
      const bool touching = axis.distance <= m->geom_size[3 * g];  // the capsule touches the post
      num_touching += touching;
      // With the capsule clear of the post the distance is exact; else both are searches.
      EXPECT_LE(exact, reference + (touching ? 1e-10 : 1e-12)) << name << " at " << k;
      EXPECT_NEAR(exact, reference, 1e-8) << name << " at " << k;
    }
  }
  EXPECT_GT(num_near, 40);
  EXPECT_GT(num_cap_nearest, 20);  // clear, nearest on a cap or rim
  EXPECT_GT(num_touching, 10);     // the capsule (and maybe the geom) touching or through it
}

TEST(ContactProbe, ClearArmHasNoContactAndItsNearestGeomsDistance) {
  const World world = WorldWithPost(0.9, 0.3);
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
  const World world = WorldWithPost(0.9, 0.0);  // the forearm passes x = 0.9 at y = -0.04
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
  World world = WorldWithPost(5.0, 5.0);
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

}  // namespace
}  // namespace mm::sim
