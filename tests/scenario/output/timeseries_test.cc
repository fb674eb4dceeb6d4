#include "mm/scenario/output/timeseries.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/allocation_counter.h"
#include "common/files.h"
#include "mm/scenario/experiment/runner.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;

RunParts AllParts() {
  RunParts p;
  p.table = p.barrel = p.posts = p.human = p.faults = p.lidar = true;
  return p;
}
const RunParts kAll = AllParts();

std::vector<std::string> Names(const std::vector<TimeseriesColumn>& columns) {
  std::vector<std::string> names;
  for (const TimeseriesColumn& c : columns) names.push_back(c.name);
  return names;
}

// The value of the column `name` for `tick`.
double Value(const std::vector<TimeseriesColumn>& columns, const std::string& name,
             const TickRecord& tick) {
  for (const TimeseriesColumn& c : columns) {
    if (c.name == name) return c.get(tick, c.i);
  }
  ADD_FAILURE() << "no column " << name;
  return std::nan("");
}

TEST(TimeseriesColumns, TheBaseColumnsComeFirstAndEachGroupAddsItsOwn) {
  const std::vector<std::string> base = Names(TimeseriesColumns({}));
  ASSERT_EQ(base.size(), 46u);
  EXPECT_EQ(base.front(), "t_s");
  EXPECT_EQ(base[1], "q_base_x_m");
  EXPECT_EQ(base[10], "u_base_vx_mps");
  EXPECT_EQ(base[19], "ee_des_x_m");
  EXPECT_EQ(base[26], "ee_x_m");
  EXPECT_EQ(base.back(), "fallback");
  const std::vector<std::string> all = Names(TimeseriesColumns(kAll));
  EXPECT_EQ(std::vector<std::string>(all.begin(), all.begin() + 46), base);
  const std::vector<std::string> groups(all.begin() + 46, all.end());
  EXPECT_EQ(groups, (std::vector<std::string>{
                        "fd_press_N",     "f_table_true_N",  "barrel_x_m",   "barrel_y_m",
                        "barrel_yaw_rad", "f_barrel_true_N", "push_contact", "n_push_x",
                        "n_push_y",       "perturbation_on", "clearance_m",  "obstacles_seen",
                        "human_fx_N",     "human_fy_N",      "human_fz_N",   "leader_x_m",
                        "leader_y_m",     "leader_z_m",      "fault_active", "input_faults"}));
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), all.size()) << "unique names";
}

TEST(TimeseriesColumns, TheRunnersNamesAreTheRegistrys) {
  const Scenario s = LoadScenarioString("task:\n  trajectory: {type: figure8}\n", "b.yaml",
                                        {"environment.barrel.enabled=true"});
  EXPECT_EQ(TimeseriesColumnNames(s), Names(TimeseriesColumns(PartsOf(s))));
  EXPECT_TRUE(PartsOf(s).barrel);
  EXPECT_FALSE(PartsOf(s).table);
}

// fault_active and input_faults are there exactly when the scenario has faults.
TEST(TimeseriesColumns, FaultColumnsOnlyWithFaults) {
  const Scenario plain = LoadScenarioString("duration_s: 1\n", "a.yaml");
  const Scenario faulty = LoadScenarioString(
      "duration_s: 1\nfaults:\n  - {type: ft_freeze, t_s: 0.5, duration_s: 0.1}\n", "b.yaml");
  EXPECT_FALSE(PartsOf(plain).faults);
  EXPECT_TRUE(PartsOf(faulty).faults);
  const std::vector<std::string> a = TimeseriesColumnNames(plain);
  const std::vector<std::string> b = TimeseriesColumnNames(faulty);
  EXPECT_EQ(std::count(a.begin(), a.end(), "fault_active"), 0);
  EXPECT_EQ(std::count(a.begin(), a.end(), "input_faults"), 0);
  ASSERT_EQ(b.size(), a.size() + 2);
  EXPECT_EQ(std::vector<std::string>(b.begin(), b.begin() + a.size()), a);
  EXPECT_EQ(b[a.size()], "fault_active");
  EXPECT_EQ(b[a.size() + 1], "input_faults");
}

TEST(TimeseriesColumns, EachGetterReadsItsFieldOfTheRecord) {
  control::ControllerOutput out;
  out.u << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  out.qp1_status = control::QpStatus::kOptimal;
  out.qp1_iterations = 7;
  out.qp2_solved = false;
  out.num_obstacle_rows = 3;
  out.solve_time_s = 2e-6;
  TickRecord tick;
  tick.t = 1.5;
  tick.output = &out;
  tick.q << 10, 11, 12, 13, 14, 15, 16, 17, 18;
  tick.ee.p << 0.1, 0.2, 0.3;
  tick.ee.q = control::Quaterniond(0.5, 0.5, -0.5, 0.5);
  tick.w_measured << -1, -2, -3, 0, 0, 0;
  tick.barrel.p << 2.5, -0.25, 0.0;
  tick.push_contact = true;
  tick.obstacles_seen = 4;
  tick.leader_m << 0.0, 0.0, 7.0;
  tick.fault_active = 5;
  out.input_faults = control::kBaseStale | control::kWrenchSpike;
  const std::vector<TimeseriesColumn> c = TimeseriesColumns(kAll);
  EXPECT_EQ(Value(c, "t_s", tick), 1.5);
  EXPECT_EQ(Value(c, "q_base_yaw_rad", tick), 12.0);
  EXPECT_EQ(Value(c, "q_wrist3_rad", tick), 18.0);
  EXPECT_EQ(Value(c, "u_base_vx_mps", tick), 1.0);
  EXPECT_EQ(Value(c, "u_wrist3_radps", tick), 9.0);
  EXPECT_EQ(Value(c, "ee_z_m", tick), 0.3);
  EXPECT_EQ(Value(c, "ee_qw", tick), 0.5);
  EXPECT_EQ(Value(c, "ee_qy", tick), -0.5);
  EXPECT_EQ(Value(c, "ee_des_qw", tick), 1.0);  // identity by default
  EXPECT_EQ(Value(c, "fz_N", tick), -3.0);
  EXPECT_EQ(Value(c, "qp1_status", tick), 0.0);
  EXPECT_EQ(Value(c, "qp1_iterations", tick), 7.0);
  EXPECT_EQ(Value(c, "qp2_status", tick), -1.0);  // QP2 did not run
  EXPECT_EQ(Value(c, "obstacle_rows", tick), 3.0);
  EXPECT_EQ(Value(c, "barrel_y_m", tick), -0.25);
  EXPECT_EQ(Value(c, "push_contact", tick), 1.0);
  EXPECT_EQ(Value(c, "perturbation_on", tick), 0.0);
  EXPECT_EQ(Value(c, "obstacles_seen", tick), 4.0);
  EXPECT_EQ(Value(c, "leader_z_m", tick), 7.0);
  EXPECT_EQ(Value(c, "fault_active", tick), 5.0);
  EXPECT_EQ(Value(c, "input_faults", tick), 33.0);
  EXPECT_NEAR(Value(TimingColumns(), "solve_time_us", tick), 2.0, 1e-12);
}

TEST(TimeseriesColumns, CodesCountsAndFlagsAreIntegerColumns) {
  std::set<std::string> integers;
  for (const TimeseriesColumn& c : TimeseriesColumns(kAll)) {
    if (c.kind == ColumnKind::kInteger) integers.insert(c.name);
    EXPECT_EQ(c.kind == ColumnKind::kTime, c.name == "t_s") << c.name;
  }
  EXPECT_EQ(integers, (std::set<std::string>{
                          "qp1_status", "qp1_iterations", "qp2_status", "qp2_iterations",
                          "active_constraints", "obstacle_rows", "fallback", "push_contact",
                          "perturbation_on", "obstacles_seen", "fault_active", "input_faults"}));
}

TEST(Timeseries, WritesTheHeaderAndOneRowPerAppendWithoutAllocating) {
  const fs::path dir = ::mm::test::CleanTempPath("mmsim_timeseries_test_", "rows");
  fs::create_directories(dir);
  const std::string path = (dir / "ts.csv").string();
  control::ControllerOutput out;
  TickRecord tick;
  tick.output = &out;
  {
    Timeseries ts(path, TimeseriesColumns({}));
    const long before = ::mm::test::AllocationCount();
    for (int k = 0; k < 1000; ++k) {
      tick.t = 0.008 * k;
      ts.Append(tick);
    }
    EXPECT_EQ(::mm::test::AllocationCount(), before);
    EXPECT_EQ(ts.num_rows(), 1000);
    ts.Commit();
  }
  std::istringstream csv(::mm::test::ReadFile(path));
  std::string header, row;
  std::getline(csv, header);
  std::string expected;
  for (const std::string& name : TimeseriesColumnNames(
           LoadScenarioString("task:\n  trajectory: {type: figure8}\n", "e.yaml"))) {
    expected += (expected.empty() ? "" : ",") + name;
  }
  EXPECT_EQ(header, expected);
  std::getline(csv, row);
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), 45);
  EXPECT_EQ(row.rfind("0,", 0), 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mm::scenario
