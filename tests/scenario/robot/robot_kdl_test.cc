// Every shipped robot's URDF chain (world to the EE frame, the planar base joints included) as
// an Orocos KDL chain: its forward kinematics and geometric Jacobian at 1000 random
// configurations against the generated MJCF (MuJoCo's site pose and mj_jacSite) and, for the
// UR10, against mm::control's RobotModel, all to 1e-12. KDL is an independent implementation:
// the test links it, the library never does.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstring>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "mm/control/kinematics.h"
#include "mm/control/robot_model.h"
#include "mm/scenario/robot/robot_file.h"

namespace mm::scenario {
namespace {

KDL::Frame ToKdl(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

// The URDF's joints from its root to `ee` as KDL segments: a joint at its origin in the parent
// frame, its axis turned into the parent frame, the child frame at the origin.
KDL::Chain ChainTo(const sim::UrdfTree& t, const std::string& ee, std::vector<std::string>* names) {
  KDL::Chain chain;
  for (int k : t.Path(t.links[t.root].name, ee)) {
    const sim::UrdfJoint& j = t.joints[k];
    const KDL::Frame F = ToKdl(j.origin);
    const KDL::Vector axis = F.M * KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z());
    KDL::Joint joint(j.name, KDL::Joint::None);
    if (j.type == sim::UrdfJoint::kPrismatic)
      joint = KDL::Joint(j.name, F.p, axis, KDL::Joint::TransAxis);
    if (j.type == sim::UrdfJoint::kRevolute || j.type == sim::UrdfJoint::kContinuous) {
      joint = KDL::Joint(j.name, F.p, axis, KDL::Joint::RotAxis);
    }
    if (j.movable()) names->push_back(j.name);
    chain.addSegment(KDL::Segment(j.child, joint, F));
  }
  return chain;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

std::unique_ptr<mjModel, ModelDeleter> Compile(const std::string& text) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), "robot.xml", static_cast<int>(text.size())), 0);
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "robot.xml")], text.data(), text.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML("robot.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  EXPECT_NE(m, nullptr) << error;
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

// The largest difference between KDL's [v; w] Jacobian and pose and another's.
struct Worst {
  double pose = 0.0, jac = 0.0;
  void Pose(const KDL::Frame& F, const double* p, const double* R_rowmajor) {
    for (int r = 0; r < 3; ++r) {
      pose = std::max(pose, std::abs(F.p(r) - p[r]));
      for (int c = 0; c < 3; ++c)
        pose = std::max(pose, std::abs(F.M(r, c) - R_rowmajor[3 * r + c]));
    }
  }
};

TEST(RobotKdl, EveryRobotsUrdfChainMatchesTheGeneratedMjcf) {
  for (const std::string& name : RobotNames()) {
    SCOPED_TRACE(name);
    const RobotFile robot = LoadRobot(name);
    std::vector<std::string> joints;
    const KDL::Chain chain = ChainTo(robot.urdf, robot.spec.tool.ee_frame, &joints);
    ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), robot.n_q());
    auto m = Compile(GeneratedMjcf(robot));
    ASSERT_TRUE(m);
    std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
    std::vector<int> qadr, dof;
    for (const std::string& j : joints) {
      const int id = mj_name2id(m.get(), mjOBJ_JOINT, j.c_str());
      ASSERT_GE(id, 0) << j;
      qadr.push_back(m->jnt_qposadr[id]);
      dof.push_back(m->jnt_dofadr[id]);
    }
    const int site = mj_name2id(m.get(), mjOBJ_SITE, robot.spec.tool.ee_frame.c_str());
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainJntToJacSolver jac(chain);
    KDL::JntArray q(chain.getNrOfJoints());
    KDL::Jacobian J(chain.getNrOfJoints());
    std::vector<double> jp(3 * m->nv), jr(3 * m->nv);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> pos(-5.0, 5.0), ang(-M_PI, M_PI);
    Worst worst;
    for (int trial = 0; trial < 1000; ++trial) {
      for (unsigned i = 0; i < q.rows(); ++i) {
        // The base's x, y anywhere in a 10 m square; every angle (and yaw) in [-pi, pi].
        const bool base_xy = i < 2 && robot.n_q() > robot.n_arm();
        q(i) = base_xy ? pos(rng) : ang(rng);
        d->qpos[qadr[i]] = q(i);
      }
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(q, F), 0);
      ASSERT_GE(jac.JntToJac(q, J), 0);
      mj_fwdPosition(m.get(), d.get());
      worst.Pose(F, d->site_xpos + 3 * site, d->site_xmat + 9 * site);
      mj_jacSite(m.get(), d.get(), jp.data(), jr.data(), site);
      for (unsigned i = 0; i < q.rows(); ++i) {
        for (int r = 0; r < 3; ++r) {
          worst.jac = std::max({worst.jac, std::abs(J(r, i) - jp[r * m->nv + dof[i]]),
                                std::abs(J(r + 3, i) - jr[r * m->nv + dof[i]])});
        }
      }
    }
    EXPECT_LE(worst.pose, 1e-12);
    EXPECT_LE(worst.jac, 1e-12);
    std::printf("%s: KDL vs MuJoCo worst pose %.3g, Jacobian %.3g\n", name.c_str(), worst.pose,
                worst.jac);
  }
}

// RobotModel takes 9-joint chains on this branch: the UR10 and both UR5e robots.
TEST(RobotKdl, NineJointUrdfChainsMatchRobotModel) {
  int checked = 0;
  for (const std::string& name : RobotNames()) {
    const RobotFile robot = LoadRobot(name);
    if (robot.n_q() != control::kNumJoints) continue;
    SCOPED_TRACE(name);
    ++checked;
    std::vector<std::string> joints;
    const KDL::Chain chain = ChainTo(robot.urdf, robot.spec.tool.ee_frame, &joints);
    ASSERT_EQ(chain.getNrOfJoints(), static_cast<unsigned>(control::kNumJoints));
    const control::RobotModel model =
        control::RobotModel::FromUrdfFile(robot.spec.arm.urdf, robot.spec.tool.ee_frame);
    for (int i = 0; i < control::kNumJoints; ++i) ASSERT_EQ(model.joints()[i].name, joints[i]);
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainJntToJacSolver jac(chain);
    KDL::JntArray q(control::kNumJoints);
    KDL::Jacobian J(control::kNumJoints);
    control::KinematicsData data;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> pos(-5.0, 5.0), ang(-M_PI, M_PI);
    Worst worst;
    for (int trial = 0; trial < 1000; ++trial) {
      control::Vector9d qv;
      for (int i = 0; i < control::kNumJoints; ++i) q(i) = qv[i] = i < 2 ? pos(rng) : ang(rng);
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(q, F), 0);
      ASSERT_GE(jac.JntToJac(q, J), 0);
      control::ComputeKinematics(model, qv, &data);
      const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R = data.X_WE.q.toRotationMatrix();
      worst.Pose(F, data.X_WE.p.data(), R.data());
      for (int r = 0; r < 6; ++r) {
        for (int i = 0; i < control::kNumJoints; ++i) {
          worst.jac = std::max(worst.jac, std::abs(J(r, i) - data.J_WE(r, i)));
        }
      }
    }
    EXPECT_LE(worst.pose, 1e-12);
    EXPECT_LE(worst.jac, 1e-12);
    std::printf("%s: KDL vs RobotModel worst pose %.3g, Jacobian %.3g\n", name.c_str(), worst.pose,
                worst.jac);
  }
  EXPECT_EQ(checked, 3);  // ur10_ridgeback, ur5e_ridgeback, ur5e_husky
}

}  // namespace
}  // namespace mm::scenario
