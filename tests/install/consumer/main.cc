// Loads the installed default URDF and prints where it came from and the EE pose at q = 0; exits
// non-zero with the reason on an error.
#include <cstdio>
#include <exception>

#include "mm/control/data_dir.h"
#include "mm/control/kinematics.h"
#include "mm/control/robot_model.h"

int main() {
  using mm::control::RobotModel;
  try {
    std::printf("package data: %s\n", CONSUMER_DATA_DIR);
    std::printf("data dir: %s\n", mm::control::DataDir().c_str());
    const std::string urdf = RobotModel::DefaultUrdfPath();
    std::printf("urdf: %s\n", urdf.c_str());
    const RobotModel model = RobotModel::FromUrdfFile(urdf, RobotModel::kDefaultEeFrame);
    mm::control::KinematicsData data;
    ComputeKinematics(model, mm::control::Vector9d::Zero(), &data);
    const mm::control::Vector3d& p = data.X_WE.p;
    std::printf("ee position: %.6f %.6f %.6f\n", p.x(), p.y(), p.z());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: error: %s\n", e.what());
    return 1;
  }
}
