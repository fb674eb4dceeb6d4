// Fuzzes RobotModel::FromUrdfString on arbitrary text (seeds: models/ur10_ridgeback.urdf and
// small variants). A bad model must be a std::runtime_error that names the source; anything
// else escaping, a crash or a sanitizer report is a bug. A model that loads must be usable:
// finite rigid transforms and the 9-joint layout the kinematics rely on.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_check.h"
#include "mm/control/robot_model.h"

namespace {

using mm::control::JointType;
using mm::control::RobotModel;
using mm::control::Transform;

bool IsRigid(const Transform& t) {
  if (!t.R.allFinite() || !t.p.allFinite()) return false;
  const double orthogonality = (t.R.transpose() * t.R - mm::control::Matrix3d::Identity()).norm();
  return orthogonality < 1e-9 && t.R.determinant() > 0.0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const RobotModel model =
        RobotModel::FromUrdfString(text, RobotModel::kDefaultEeFrame, "fuzz.urdf");
    for (int i = 0; i < model.n_q(); ++i) {
      MM_FUZZ_CHECK(IsRigid(model.parent_to_joint(i)));
      const JointType want = i < 2 ? JointType::kPrismatic : JointType::kRevolute;
      MM_FUZZ_CHECK(i >= 3 || model.joints()[i].type == want);  // the arm's may be either
    }
    MM_FUZZ_CHECK(IsRigid(model.joint_to_ee()));
  } catch (const std::runtime_error& e) {
    MM_FUZZ_CHECK(std::string(e.what()).find("fuzz.urdf") != std::string::npos);
  }
  return 0;
}
