// outputs.states: states.bin holds every tick's state after its step and what the overlays
// draw; writing it changes nothing else a run writes, and its writer allocates nothing per
// tick once it has seen the largest tick.
#include "mm/scenario/output/state_record.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/allocation_counter.h"
#include "common/files.h"
#include "mm/scenario/experiment/experiment.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;

fs::path Temp(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("mm_state_record_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

Scenario Slalom(double duration_s) {
  Scenario s = LoadScenarioFile(std::string(MMSIM_SOURCE_DIR) + "/scenarios/paper/fig8_slalom.yaml");
  s.duration_s = duration_s;
  return s;
}

TEST(StateRecord, HoldsEveryTicksStateAfterItsStep) {
  Scenario s = Slalom(1.0);
  s.outputs.states = true;
  const fs::path dir = Temp("every");
  Experiment e(s, dir.string());
  while (!e.done()) e.Tick();
  const Eigen::VectorXd q_end = Eigen::Map<const Eigen::VectorXd>(e.world().data()->qpos,
                                                                  e.world().model()->nq);
  const Eigen::Vector3d ee_end = e.world().TrueEePose().p;
  EXPECT_FALSE(fs::exists(dir / "states.bin"));  // under its temporary name until Finish
  e.Finish();
  const std::vector<StateTick> ticks = ReadStateRecord((dir / "states.bin").string());
  ASSERT_EQ(static_cast<long>(ticks.size()), e.num_ticks());
  EXPECT_DOUBLE_EQ(ticks[1].t, e.dt());
  const StateTick& last = ticks.back();
  ASSERT_EQ(static_cast<int>(last.qpos.size()), e.world().model()->nq);
  for (int i = 0; i < e.world().model()->nq; ++i) EXPECT_EQ(last.qpos[i], q_end[i]) << i;
  EXPECT_EQ(last.ee, ee_end);
  EXPECT_EQ(last.overlay.obstacles.size(), last.overlay.obstacle_velocities.size());
  EXPECT_GT(last.overlay.scan_points.size(), 10u);  // the slalom's lidar sees the posts
  EXPECT_GT(last.output.manipulability, 0.0);
  fs::remove_all(dir);
}

TEST(StateRecord, ChangesNothingElseARunWrites) {
  const fs::path with = Temp("with"), without = Temp("without");
  for (const bool states : {true, false}) {
    Scenario s = Slalom(1.5);
    s.outputs.states = states;
    Experiment e(s, (states ? with : without).string());
    while (!e.done()) e.Tick();
    e.Finish();
  }
  EXPECT_EQ(mm::test::ReadFile(with / "timeseries.csv"), mm::test::ReadFile(without / "timeseries.csv"));
  EXPECT_EQ(mm::test::ReadFile(with / "metrics.csv"), mm::test::ReadFile(without / "metrics.csv"));
  EXPECT_FALSE(fs::exists(without / "states.bin"));
  fs::remove_all(with);
  fs::remove_all(without);
}

TEST(StateRecord, AnythingElseIsAnErrorNamingTheFile) {
  const fs::path dir = Temp("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "states.bin") << "not a record";
  try {
    ReadStateRecord((dir / "states.bin").string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::AllOf(::testing::HasSubstr("states.bin"),
                                           ::testing::HasSubstr("MMSTATE1")));
  }
  try {
    ReadStateRecord((dir / "none.bin").string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("outputs.states: true"));
  }
  fs::remove_all(dir);
}

TEST(StateRecord, TheWriterAllocatesNothingPerTick) {
  Scenario s = Slalom(2.0);
  s.outputs.states = true;
  s.outputs.timeseries = false;  // the record alone
  const fs::path dir = Temp("alloc");
  Experiment e(s, dir.string());
  for (int i = 0; i < 50; ++i) e.Tick();  // warm: the largest scans seen
  const long before = mm::test::AllocationCount();
  for (int i = 0; i < 100; ++i) e.Tick();
  EXPECT_EQ(mm::test::AllocationCount() - before, 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mm::scenario
