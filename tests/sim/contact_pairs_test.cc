// World lists the broadphase's geom pairs explicitly (src/sim/contact_pairs.h): the contacts,
// their parameters and their order must be exactly those of MuJoCo's dynamic detection.
#include "sim/contact_pairs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "common/quiet_scene.h"
#include "mm/sim/world.h"

namespace mm::sim {
namespace {

using ::mm::test::QuietScene;

using control::Vector9d;

Vector9d Home() {
  Vector9d q;
  q << 0.0, 0.0, 0.0, 0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  return q;
}

// Every kind of collider the testbed builds, with parameters that make the mixing rules
// matter: a static post (a world geom), a mocap post, a free two-part crate in front of the
// chassis (own friction, solref and solmix), one part on the floor and one on a plinth, so
// that one body pair (world, crate) has contacts of several geom pairs, and a wall of higher
// priority beside the arm.
constexpr const char* kScene = R"(
<geom name="post" type="cylinder" pos="1.5 1.2 0.5" size="0.1 0.5"/>
<body name="mover" mocap="true" pos="-1.5 0 0.5">
  <geom name="mover" type="cylinder" size="0.1 0.5"/>
</body>
<geom name="plinth" type="box" pos="0.75 0.15 0.05" size="0.15 0.15 0.05"/>
<body name="crate" pos="0.75 0 0.15">
  <freejoint/>
  <geom name="crate" type="box" pos="0 -0.15 0" size="0.15 0.15 0.15" mass="6"
        friction="0.3 0.01 0.001" solref="0.01 0.8" solmix="3"/>
  <geom name="crate_top" type="box" pos="0 0.15 0.05" size="0.15 0.15 0.1" mass="2"/>
</body>
<geom name="wall" type="box" pos="0.4 -0.75 0.6" size="0.6 0.05 0.6" priority="1"
      friction="0.8 0.005 0.0001" solimp="0.8 0.9 0.002 0.5 2"/>
)";

bool SameContact(const mjContact& a, const mjContact& b) {
  return a.geom1 == b.geom1 && a.geom2 == b.geom2 && a.dim == b.dim && a.exclude == b.exclude &&
         a.dist == b.dist && a.includemargin == b.includemargin &&
         std::memcmp(a.pos, b.pos, sizeof a.pos) == 0 &&
         std::memcmp(a.frame, b.frame, sizeof a.frame) == 0 &&
         std::memcmp(a.friction, b.friction, sizeof a.friction) == 0 &&
         std::memcmp(a.solref, b.solref, sizeof a.solref) == 0 &&
         std::memcmp(a.solimp, b.solimp, sizeof a.solimp) == 0;
}

TEST(ContactPairs, WorldListsThePairsTheBroadphaseWouldTest) {
  World world(QuietScene(kScene));
  const mjModel* m = world.model();
  ASSERT_EQ(m->opt.collision, mjCOL_PAIR);
  const auto pairs = detail::DynamicGeomPairs(m);
  ASSERT_EQ(m->npair, static_cast<int>(pairs.size()));
  for (int i = 0; i < m->npair; ++i) {
    EXPECT_EQ(m->pair_geom1[i], pairs[i].geom1) << "pair " << i << ": the broadphase's order";
    EXPECT_EQ(m->pair_geom2[i], pairs[i].geom2) << "pair " << i;
  }
  auto listed = [&](const char* a, const char* b) {
    const int ga = mj_name2id(m, mjOBJ_GEOM, a), gb = mj_name2id(m, mjOBJ_GEOM, b);
    for (const auto& p : pairs) {
      if ((p.geom1 == ga && p.geom2 == gb) || (p.geom1 == gb && p.geom2 == ga)) return true;
    }
    return false;
  };
  EXPECT_TRUE(listed("chassis", "crate"));
  EXPECT_TRUE(listed("floor", "crate"));
  EXPECT_TRUE(listed("foam", "wall"));
  EXPECT_TRUE(listed("forearm", "floor"));
  EXPECT_TRUE(listed("mover", "chassis"));
  EXPECT_FALSE(listed("floor", "post")) << "both welded to the world";
  EXPECT_FALSE(listed("floor", "chassis")) << "bitmasks: the base is not on wheels";
  EXPECT_FALSE(listed("forearm", "wrist_1")) << "robot geoms have conaffinity 0";
}

// Two worlds, one compiled without the list: the chassis shoves the crate, the arm sweeps down
// through the wall and the crate to the floor. Every tick, every contact and the whole state
// must agree to the last bit. The reference keeps the broadphase because of one unnamed geom
// (far below the floor, touching nothing); the listed world has the same geom, named.
TEST(ContactPairs, SameContactsAndStateAsTheBroadphaseToTheLastBit) {
  const std::string far = R"(type="sphere" size="0.01" pos="0 0 -50"/>)";
  World listed(QuietScene(std::string(kScene) + "<geom name=\"far\" " + far));
  World dynamic(QuietScene(std::string(kScene) + "<geom " + far));
  ASSERT_EQ(listed.model()->opt.collision, mjCOL_PAIR);
  ASSERT_EQ(dynamic.model()->opt.collision, mjCOL_ALL);
  ASSERT_EQ(dynamic.model()->npair, 0);
  listed.Reset(Home());
  dynamic.Reset(Home());
  const mjModel* m = listed.model();
  int contacts = 0, max_ncon = 0, ordered_ticks = 0;
  for (int tick = 0; tick < 500; ++tick) {
    Vector9d u = Vector9d::Zero();
    if (tick < 200) u[0] = 0.4;    // chassis into the crate
    if (tick >= 100) u[3] = -0.6;  // pan toward the wall
    if (tick >= 150) u[4] = 0.5;   // lift: the arm comes down
    listed.SetCommand(u);
    dynamic.SetCommand(u);
    listed.Step();
    dynamic.Step();
    const mjData* a = listed.data();
    const mjData* b = dynamic.data();
    ASSERT_EQ(a->ncon, b->ncon) << "tick " << tick;
    for (int c = 0; c < a->ncon; ++c) {
      ASSERT_TRUE(SameContact(a->contact[c], b->contact[c])) << "tick " << tick << " contact " << c;
    }
    ASSERT_EQ(std::memcmp(a->qpos, b->qpos, sizeof(mjtNum) * m->nq), 0) << "tick " << tick;
    ASSERT_EQ(std::memcmp(a->qvel, b->qvel, sizeof(mjtNum) * m->nv), 0) << "tick " << tick;
    contacts += a->ncon;
    max_ncon = std::max(max_ncon, a->ncon);
    // Order matters where one body pair has contacts of two geom pairs (world: floor, wall).
    for (int c = 1; c < a->ncon; ++c) {
      const mjContact &p = a->contact[c - 1], &q = a->contact[c];
      const bool same_bodies = m->geom_bodyid[p.geom1] == m->geom_bodyid[q.geom1] &&
                               m->geom_bodyid[p.geom2] == m->geom_bodyid[q.geom2];
      if (same_bodies && (p.geom1 != q.geom1 || p.geom2 != q.geom2)) ++ordered_ticks;
    }
  }
  std::printf("max ncon %d, contacts %d, ordered %d\n", max_ncon, contacts, ordered_ticks);
  // It compared something: the crate on the floor and under the shove, the arm in contact.
  EXPECT_GE(max_ncon, 6);
  EXPECT_GT(contacts, 2000);
  EXPECT_GT(ordered_ticks, 0);
}

TEST(ContactPairs, DynamicDetectionStaysWhereAListCouldNotReproduceIt) {
  // An unnamed collider cannot be named in a <pair>.
  World unnamed(
      QuietScene("<body pos=\"2 0 0.5\"><geom type=\"box\" size=\"0.1 0.1 0.5\"/></body>"));
  EXPECT_EQ(unnamed.model()->opt.collision, mjCOL_ALL);
  EXPECT_EQ(unnamed.model()->npair, 0);
  // Too many candidate pairs: each robot geom against each of 30 mocap posts.
  std::string many;
  for (int i = 0; i < 30; ++i) {
    many += "<body name=\"p" + std::to_string(i) + "\" mocap=\"true\" pos=\"" +
            std::to_string(3 + i) + " 3 0.5\"><geom name=\"p" + std::to_string(i) +
            "\" type=\"cylinder\" size=\"0.1 0.5\"/></body>";
  }
  World crowded(QuietScene(many));
  EXPECT_GT(detail::DynamicGeomPairs(crowded.model()).size(), detail::kMaxExplicitPairs);
  EXPECT_EQ(crowded.model()->opt.collision, mjCOL_ALL);
  // A model's own pairs (and so any <default> pair class) are left as they are.
  World own(
      QuietScene("<geom name=\"a\" type=\"box\" pos=\"2 0 0.5\" size=\"0.1 0.1 0.5\"/>"
                 "</worldbody><contact><pair geom1=\"a\" geom2=\"chassis\"/></contact>"
                 "<worldbody>"));
  EXPECT_EQ(own.model()->opt.collision, mjCOL_ALL);
  EXPECT_EQ(own.model()->npair, 1);
}

}  // namespace
}  // namespace mm::sim
