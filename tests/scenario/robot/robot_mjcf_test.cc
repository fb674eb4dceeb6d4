// The MJCF generated from a robot file (mm/sim/mjcf_robot.h) against the curated UR10 model:
// the same sites at the same poses with the same Jacobians (mj_jacSite) at 1000 random
// configurations, to 1e-12; and every shipped robot's generated model compiles with the sizes
// its robot file gives.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "mm/scenario/robot/robot_file.h"

namespace mm::scenario {
namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text through a virtual file.
ModelPtr Compile(const std::string& text) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "generated.xml";
  EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(text.size())), 0);
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], text.data(), text.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  EXPECT_NE(m, nullptr) << error << "\n" << text;
  return ModelPtr(m);
}

ModelPtr CompileFile(const std::string& path) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << error;
  return ModelPtr(m);
}

int Id(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  EXPECT_GE(id, 0) << name;
  return id;
}

TEST(RobotMjcf, Ur10MatchesTheCuratedModelAt1000Configurations) {
  const RobotFile robot = LoadRobot("ur10_ridgeback");
  ModelPtr gen = Compile(GeneratedMjcf(robot));
  ModelPtr cur = CompileFile(robot.spec.curated_mjcf);
  ASSERT_TRUE(gen && cur);
  ASSERT_EQ(gen->nv, cur->nv);
  ASSERT_EQ(gen->nq, cur->nq);
  ASSERT_EQ(gen->nu, cur->nu);
  DataPtr dg(mj_makeData(gen.get())), dc(mj_makeData(cur.get()));
  // Joints by name: the curated model's dof i is the generated model's dof_of[i].
  std::vector<int> dof_of(cur->nv);
  for (int j = 0; j < cur->njnt; ++j) {
    const int g = Id(gen.get(), mjOBJ_JOINT, mj_id2name(cur.get(), mjOBJ_JOINT, j));
    ASSERT_EQ(gen->jnt_type[g], cur->jnt_type[j]);
    dof_of[cur->jnt_dofadr[j]] = gen->jnt_dofadr[g];
  }
  const std::vector<std::string> sites = {"tool_tip", "ft_sensor", "tool0", "lidar"};
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> pos(-5.0, 5.0), ang(-M_PI, M_PI), foam(-0.03, 0.01);
  std::vector<double> jp_g(3 * gen->nv), jr_g(3 * gen->nv), jp_c(3 * cur->nv), jr_c(3 * cur->nv);
  double worst_pose = 0.0, worst_jac = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    for (int j = 0; j < cur->njnt; ++j) {
      const std::string name = mj_id2name(cur.get(), mjOBJ_JOINT, j);
      const double v = name == "foam_joint"                                      ? foam(rng)
                       : name.rfind("base_", 0) == 0 && name != "base_yaw_joint" ? pos(rng)
                                                                                 : ang(rng);
      dc->qpos[cur->jnt_qposadr[j]] = v;
      dg->qpos[gen->jnt_qposadr[Id(gen.get(), mjOBJ_JOINT, name)]] = v;
    }
    mj_fwdPosition(gen.get(), dg.get());
    mj_fwdPosition(cur.get(), dc.get());
    for (const std::string& s : sites) {
      const int sg = Id(gen.get(), mjOBJ_SITE, s), sc = Id(cur.get(), mjOBJ_SITE, s);
      for (int k = 0; k < 3; ++k)
        worst_pose =
            std::max(worst_pose, std::abs(dg->site_xpos[3 * sg + k] - dc->site_xpos[3 * sc + k]));
      for (int k = 0; k < 9; ++k)
        worst_pose =
            std::max(worst_pose, std::abs(dg->site_xmat[9 * sg + k] - dc->site_xmat[9 * sc + k]));
      mj_jacSite(gen.get(), dg.get(), jp_g.data(), jr_g.data(), sg);
      mj_jacSite(cur.get(), dc.get(), jp_c.data(), jr_c.data(), sc);
      for (int r = 0; r < 3; ++r) {
        for (int i = 0; i < cur->nv; ++i) {
          const int gi = r * gen->nv + dof_of[i], ci = r * cur->nv + i;
          worst_jac =
              std::max({worst_jac, std::abs(jp_g[gi] - jp_c[ci]), std::abs(jr_g[gi] - jr_c[ci])});
        }
      }
    }
  }
  EXPECT_LE(worst_pose, 1e-12);
  EXPECT_LE(worst_jac, 1e-12);
  std::printf("worst site pose difference %.3g, worst Jacobian entry difference %.3g\n", worst_pose,
              worst_jac);
}

TEST(RobotMjcf, Ur10KeepsTheCuratedMassesLimitsAndActuators) {
  const RobotFile robot = LoadRobot("ur10_ridgeback");
  ModelPtr gen = Compile(GeneratedMjcf(robot));
  ModelPtr cur = CompileFile(robot.spec.curated_mjcf);
  ASSERT_TRUE(gen && cur);
  for (int b = 1; b < cur->nbody; ++b) {
    const char* name = mj_id2name(cur.get(), mjOBJ_BODY, b);
    if (std::string(name) == "laser") continue;  // the generator puts a site on the chassis
    // The curated model names the FT body after its geom; the generator after the URDF link.
    const std::string urdf_name = std::string(name) == "ft300" ? "ft300_link" : name;
    const int g = Id(gen.get(), mjOBJ_BODY, urdf_name);
    EXPECT_NEAR(gen->body_mass[g], cur->body_mass[b], 1e-12) << name;
  }
  for (int a = 0; a < cur->nu; ++a) {
    const int g = Id(gen.get(), mjOBJ_ACTUATOR, mj_id2name(cur.get(), mjOBJ_ACTUATOR, a));
    EXPECT_EQ(gen->actuator_ctrlrange[2 * g + 1], cur->actuator_ctrlrange[2 * a + 1]);
  }
  for (int j = 0; j < cur->njnt; ++j) {
    const int g = Id(gen.get(), mjOBJ_JOINT, mj_id2name(cur.get(), mjOBJ_JOINT, j));
    EXPECT_EQ(gen->jnt_limited[g], cur->jnt_limited[j]);
    EXPECT_EQ(gen->jnt_range[2 * g + 1], cur->jnt_range[2 * j + 1]);
  }
  const int ng = mj_name2id(gen.get(), mjOBJ_NUMERIC, "mm_velocity_limit");
  const int nc = mj_name2id(cur.get(), mjOBJ_NUMERIC, "mm_velocity_limit");
  ASSERT_GE(ng, 0);
  ASSERT_EQ(gen->numeric_size[ng], cur->numeric_size[nc]);
  for (int i = 0; i < cur->numeric_size[nc]; ++i) {
    EXPECT_EQ(gen->numeric_data[gen->numeric_adr[ng] + i],
              cur->numeric_data[cur->numeric_adr[nc] + i]);
  }
  EXPECT_EQ(gen->nsensor, cur->nsensor);
}

TEST(RobotMjcf, EveryShippedRobotCompilesWithItsSizes) {
  ASSERT_THAT(RobotNames(), ::testing::IsSupersetOf({"panda_ridgeback", "ur10_ridgeback",
                                                     "ur5e_husky", "ur5e_ridgeback"}));
  for (const std::string& name : RobotNames()) {
    SCOPED_TRACE(name);
    const RobotFile robot = LoadRobot(name);
    ModelPtr m = Compile(GeneratedMjcf(robot));
    ASSERT_TRUE(m);
    // The base's joints, the arm's, and the foam slide.
    EXPECT_EQ(m->nv, robot.n_q() + (robot.spec.tool.foam_link.empty() ? 0 : 1));
    EXPECT_EQ(m->nu, sim::BaseCoordinates(robot.spec.base.type) + robot.n_arm());
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, robot.spec.tool.ee_frame.c_str()), 0);
    const int limits = mj_name2id(m.get(), mjOBJ_NUMERIC, "mm_velocity_limit");
    ASSERT_GE(limits, 0);
    EXPECT_EQ(m->numeric_size[limits], robot.n_u());
    EXPECT_EQ(m->nsensor, robot.spec.ft_sensor.frame.empty() ? 0 : 2);
  }
}

}  // namespace
}  // namespace mm::scenario
