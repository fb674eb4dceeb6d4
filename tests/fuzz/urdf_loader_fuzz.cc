// Fuzzes the URDF readers and, in builds with the scenario layer, the robot file reader.
//
// An input without the separator line kRobotSeparator is a URDF: RobotModel::FromUrdfString
// (seeds: models/ur10_ridgeback.urdf and small variants). A bad model must be a
// std::runtime_error that names the source; anything else escaping, a crash or a sanitizer
// report is a bug. A model that loads must be usable: finite rigid transforms and the planar
// base's joint layout the kinematics rely on.
//
// An input with it is a robot.yaml, the separator, then the URDF its arm.urdf names (written to
// fuzz.urdf in a scratch folder of the process, so that the seeds' `urdf: fuzz.urdf` reads it;
// tests/fuzz/make_robot_seeds.py makes them from models/robots/). A bad robot file must be a
// ScenarioError naming robot.yaml. One that loads has passed the checks `mmsim robots` makes,
// so the controller's model of it must build with the robot file's sizes: a robot file the
// checks accept and the controller then refuses is a bug of the checks.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "mm/control/robot_model.h"
#ifdef MMSIM_FUZZ_ROBOT_FILE
#include "mm/scenario/robot/robot_file.h"
#include "mm/scenario/scenario.h"
#endif

namespace {

using mm::control::JointType;
using mm::control::RobotModel;
using mm::control::Transform;

constexpr std::string_view kRobotSeparator = "\n%%urdf%%\n";

bool IsRigid(const Transform& t) {
  if (!t.R.allFinite() || !t.p.allFinite()) return false;
  const double orthogonality = (t.R.transpose() * t.R - mm::control::Matrix3d::Identity()).norm();
  return orthogonality < 1e-9 && t.R.determinant() > 0.0;
}

void CheckUsable(const RobotModel& model) {
  for (int i = 0; i < model.n_q(); ++i) {
    MM_FUZZ_CHECK(IsRigid(model.parent_to_joint(i)));
    if (model.n_q_base() == 3 && i < 3) {  // the planar base: x, y prismatic, then the yaw
      const JointType want = i < 2 ? JointType::kPrismatic : JointType::kRevolute;
      MM_FUZZ_CHECK(model.joints()[i].type == want);
    }
  }
  MM_FUZZ_CHECK(IsRigid(model.joint_to_ee()));
}

void FuzzUrdf(const std::string& text) {
  try {
    CheckUsable(RobotModel::FromUrdfString(text, RobotModel::kDefaultEeFrame, "fuzz.urdf"));
  } catch (const std::runtime_error& e) {
    MM_FUZZ_CHECK(std::string(e.what()).find("fuzz.urdf") != std::string::npos);
  }
}

#ifdef MMSIM_FUZZ_ROBOT_FILE

const std::filesystem::path& ScratchDir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                    ("mm_robot_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

void FuzzRobotFile(const std::string& yaml, const std::string& urdf) {
  const std::filesystem::path dir = ScratchDir();
  std::ofstream(dir / "fuzz.urdf", std::ios::binary | std::ios::trunc) << urdf;
  mm::scenario::RobotFile robot;
  try {
    robot = mm::scenario::LoadRobotString(yaml, "robot.yaml", dir.string());
  } catch (const mm::scenario::ScenarioError& e) {
    MM_FUZZ_CHECK(std::string(e.what()).find("robot.yaml") != std::string::npos);
    return;
  }
  MM_FUZZ_CHECK(robot.n_arm() >= 6);
  for (const mm::sim::ArmHome& home : robot.spec.homes) {
    MM_FUZZ_CHECK(static_cast<int>(home.q.size()) == robot.n_arm());
  }
  try {
    const RobotModel model =
        RobotModel::FromDescription(mm::scenario::ControllerDescription(robot));
    CheckUsable(model);
    MM_FUZZ_CHECK(model.n_q() == robot.n_q());
    MM_FUZZ_CHECK(model.n_u() == robot.n_u());
    for (int i = 0; i < robot.n_arm(); ++i) {
      const std::string& name = robot.urdf.joints[robot.arm_joints[i]].name;
      MM_FUZZ_CHECK(model.joints()[model.n_q_base() + i].name == name);
    }
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "a robot file the checks accept, the controller's model refuses: %s\n",
                 e.what());
    MM_FUZZ_CHECK(false);
  }
}

#endif  // MMSIM_FUZZ_ROBOT_FILE

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t split = text.find(kRobotSeparator);
  if (split == std::string::npos) {
    FuzzUrdf(text);
    return 0;
  }
#ifdef MMSIM_FUZZ_ROBOT_FILE
  FuzzRobotFile(text.substr(0, split), text.substr(split + kRobotSeparator.size()));
#endif
  return 0;
}
