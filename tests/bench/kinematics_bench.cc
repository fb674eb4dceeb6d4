// Kinematics costs per call: pose + Jacobian, and the manipulability gradient (dJ/dq + trace
// formula), from the full dJ/dq and from the arm block only. Configurations cycle through 1024
// seeded random ones so branch prediction and caches see varied inputs, as in a moving robot.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "common/default_robot.h"
#include "common/random_config.h"
#include "mm/control/kinematics.h"
#include "mm/control/manipulability.h"

namespace mm::control {
namespace {

const RobotModel& Model() { return ::mm::test::DefaultRobot(); }

std::vector<Vector9d> Configurations() {
  std::mt19937_64 rng(42);
  std::vector<Vector9d> qs(1024);
  for (auto& q : qs) q = testing::RandomConfiguration(rng);
  return qs;
}

void BM_PoseAndJacobian(benchmark::State& state) {
  const auto qs = Configurations();
  KinematicsData data;
  size_t k = 0;
  for (auto _ : state) {
    ComputeKinematics(Model(), qs[k++ & 1023], &data);
    benchmark::DoNotOptimize(data.J_WE.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PoseAndJacobian);

void BM_ManipulabilityGradient(benchmark::State& state) {
  const auto qs = Configurations();
  std::vector<KinematicsData> data(qs.size());
  for (size_t i = 0; i < qs.size(); ++i) ComputeKinematics(Model(), qs[i], &data[i]);
  std::array<Matrix6Nd, kMaxDofs> dJ;
  VectorNd grad;
  size_t k = 0;
  for (auto _ : state) {
    const KinematicsData& d = data[k++ & 1023];
    ComputeJacobianDerivatives(Model(), d, &dJ);
    benchmark::DoNotOptimize(ManipulabilityGradient(d.J_WE, 6, dJ, &grad));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ManipulabilityGradient);

// The controller's path: only the arm block's 36 derivative columns.
void BM_ManipulabilityGradientArmBlock(benchmark::State& state) {
  const auto qs = Configurations();
  std::vector<KinematicsData> data(qs.size());
  for (size_t i = 0; i < qs.size(); ++i) ComputeKinematics(Model(), qs[i], &data[i]);
  std::array<Matrix6Nd, kMaxDofs> dJa;
  VectorNd grad;
  size_t k = 0;
  for (auto _ : state) {
    const KinematicsData& d = data[k++ & 1023];
    ComputeArmJacobianDerivatives(Model(), d, &dJa);
    benchmark::DoNotOptimize(ArmManipulabilityGradient(d.J_WE, 6, dJa, &grad));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ManipulabilityGradientArmBlock);

}  // namespace
}  // namespace mm::control
