// One full controller tick (kinematics, reference, QP1, and with the Constraint form the
// manipulability gradient and QP2), closed around the paper's kinematic model
// q += dt B(q) u while the EE tracks the Figure 8 trajectory, so the warm starts and active
// sets are those of a real run. The obstacle variants add 8 posts on a ring 1.4 m about the
// start, all within the dampers' influence, with each base footprint.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "common/test_robots.h"
#include "mm/control/controller.h"
#include "mm/control/trajectory.h"

namespace mm::control {
namespace {

// `panda`: the 7-joint arm of tests/common/test_robots.h on the omni base (10 inputs), at the
// Panda's ready pose; else the default UR10 at the standard home.
void RunTicks(benchmark::State& state, ManipulabilityMode mode,
              FootprintShape footprint = FootprintShape::kCircle, int num_obstacles = 0,
              bool panda = false) {
  const RobotModel model =
      panda ? RobotModel::FromDescription(test::PandaDescription(BaseType::kOmni, false))
            : RobotModel::FromUrdfFile(RobotModel::DefaultUrdfPath(), RobotModel::kDefaultEeFrame);
  ControllerConfig config = ControllerConfigFor(model);
  config.manipulability = mode;
  config.manipulability_weight = mode == ManipulabilityMode::kOff ? 0.0 : 10.0;
  config.obstacles.footprint.shape = footprint;
  config.obstacles.footprint.circles = RidgebackCoverCircles();
  std::vector<CircleObstacle> obstacles(num_obstacles);
  for (int i = 0; i < num_obstacles; ++i) {
    const double angle = 2.0 * M_PI * i / num_obstacles;
    obstacles[i].p_W = 1.4 * Vector2d(std::cos(angle), std::sin(angle));
    obstacles[i].r = 0.1;
  }
  VectorNd q0(model.n_q());
  if (panda) {
    q0 << 0.0, 0.0, 0.0, 0.0, -M_PI / 4, 0.0, -3 * M_PI / 4, 0.0, M_PI / 2, M_PI / 4;
  } else {
    q0 << 0.0, 0.0, 0.0, 0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  }
  KinematicsData kin;
  ComputeKinematics(model, q0, &kin);
  TrajectoryConfig traj_config;
  traj_config.type = TrajectoryType::kFigure8;
  const Trajectory trajectory(traj_config, kin.X_WE);
  constexpr int kTicks = 30 * 125;

  WholeBodyController controller(model, config);
  ControllerInput in;
  in.q = q0;
  in.obstacles = obstacles.data();
  in.num_obstacles = num_obstacles;
  int tick = 0;
  long failures = 0, rows = 0, ticks = 0;
  for (auto _ : state) {
    if (tick == kTicks) {  // start the lap again
      tick = 0;
      in.q = q0;
      controller.Reset();
    }
    const TrajectorySample ref = trajectory.Evaluate(tick * config.dt);
    in.desired = ref.pose;
    in.V_d = ref.twist;
    const ControllerOutput& out = controller.Update(in);
    failures += out.qp1_status != QpStatus::kOptimal;
    rows += out.num_obstacle_rows;
    ++ticks;
    in.q += config.dt * InputMap(model, in.q[2]) * out.u;
    ++tick;
    benchmark::DoNotOptimize(in.q.data());
  }
  state.counters["qp_failures"] = static_cast<double>(failures);
  state.counters["obstacle_rows"] = ticks > 0 ? static_cast<double>(rows) / ticks : 0.0;
}

void BM_ControllerTick(benchmark::State& state) { RunTicks(state, ManipulabilityMode::kOff); }
void BM_ControllerTickConstraintQp2(benchmark::State& state) {
  RunTicks(state, ManipulabilityMode::kConstraint);
}
void BM_ControllerTickObjective(benchmark::State& state) {
  RunTicks(state, ManipulabilityMode::kObjective);
}
void BM_ControllerTickCircle8Obstacles(benchmark::State& state) {
  RunTicks(state, ManipulabilityMode::kOff, FootprintShape::kCircle, 8);
}
void BM_ControllerTickBox8Obstacles(benchmark::State& state) {
  RunTicks(state, ManipulabilityMode::kOff, FootprintShape::kBox, 8);
}
void BM_ControllerTickCircles8Obstacles(benchmark::State& state) {
  RunTicks(state, ManipulabilityMode::kOff, FootprintShape::kCircles, 8);
}
void BM_ControllerTickPanda(benchmark::State& state) {
  RunTicks(state, ManipulabilityMode::kOff, FootprintShape::kCircle, 0, true);
}
void BM_ControllerTickPandaConstraintQp2(benchmark::State& state) {
  RunTicks(state, ManipulabilityMode::kConstraint, FootprintShape::kCircle, 0, true);
}
BENCHMARK(BM_ControllerTick);
BENCHMARK(BM_ControllerTickCircle8Obstacles);
BENCHMARK(BM_ControllerTickBox8Obstacles);
BENCHMARK(BM_ControllerTickCircles8Obstacles);
BENCHMARK(BM_ControllerTickObjective);
BENCHMARK(BM_ControllerTickConstraintQp2);
BENCHMARK(BM_ControllerTickPanda);
BENCHMARK(BM_ControllerTickPandaConstraintQp2);

}  // namespace
}  // namespace mm::control
