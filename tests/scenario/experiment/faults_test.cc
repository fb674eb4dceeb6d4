// The `faults:` section of the scenario schema (faults.h, scenario_fields.h): names, defaults,
// the round trip, and the messages for bad entries (file:line:col, key path).
#include "mm/scenario/experiment/faults.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "common/metrics_lookup.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

Scenario Load(const std::string& yaml) { return LoadScenarioString(yaml, "test.yaml"); }

std::string Error(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    LoadScenarioString(yaml, "test.yaml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ScenarioError for:\n" << yaml;
  return "";
}

TEST(FaultType, NamesAreTheFileNames) {
  const char* names[] = {"lidar_blackout", "lidar_ghosts",  "lidar_occlusion", "ft_spike",
                         "ft_freeze",      "ft_bias_drift", "mocap_dropout",   "mocap_jump",
                         "encoder_freeze", "command_drop",  "latency_jitter"};
  for (int i = 0; i < kNumFaultTypes; ++i) {
    EXPECT_EQ(ToString(static_cast<FaultType>(i)), names[i]);
  }
}

TEST(FaultSpec, ActiveOnItsHalfOpenInterval) {
  FaultSpec f;
  f.t_s = 1.0;
  f.duration_s = 0.5;
  EXPECT_FALSE(f.ActiveAt(0.992));
  EXPECT_TRUE(f.ActiveAt(1.0));
  EXPECT_TRUE(f.ActiveAt(1.496));
  EXPECT_FALSE(f.ActiveAt(1.5));
}

TEST(FaultsSchema, NoFaultsByDefault) { EXPECT_TRUE(Load("duration_s: 1\n").faults.empty()); }

TEST(FaultsSchema, ReadsEveryParameterAndKeepsDefaults) {
  const Scenario s = Load(
      "faults:\n"
      "  - {type: lidar_occlusion, t_s: 2, duration_s: 3, sector_rad: [-0.2, 0.4]}\n"
      "  - {type: ft_spike, t_s: 1, duration_s: 1, force_N: [1, 2, 3], spike_every_s: 0.1}\n"
      "  - {type: encoder_freeze, t_s: 0, duration_s: 0.5, joint: 6}\n"
      "  - {type: latency_jitter, t_s: 4, duration_s: 1, max_ticks: 16}\n"
      "  - {type: ft_spike, recovery_s: 3}\n");
  ASSERT_EQ(s.faults.size(), 5u);
  EXPECT_EQ(s.faults[0].type(), FaultType::kLidarOcclusion);
  EXPECT_EQ(s.faults[0].t_s, 2.0);
  EXPECT_EQ(s.faults[0].duration_s, 3.0);
  ASSERT_NE(s.faults[0].If<LidarOcclusionParams>(), nullptr);
  EXPECT_EQ(s.faults[0].If<LidarOcclusionParams>()->sector_rad, Eigen::Vector2d(-0.2, 0.4));
  ASSERT_NE(s.faults[1].If<FtSpikeParams>(), nullptr);
  EXPECT_EQ(s.faults[1].If<FtSpikeParams>()->force_N, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.faults[1].If<FtSpikeParams>()->spike_every_s, 0.1);
  ASSERT_NE(s.faults[2].If<EncoderFreezeParams>(), nullptr);
  EXPECT_EQ(s.faults[2].If<EncoderFreezeParams>()->joint, 6);
  ASSERT_NE(s.faults[3].If<LatencyJitterParams>(), nullptr);
  EXPECT_EQ(s.faults[3].If<LatencyJitterParams>()->max_ticks, 16);
  // Left out: the type's defaults.
  EXPECT_TRUE(s.faults[4].params == FaultParams(FtSpikeParams{}));
  EXPECT_EQ(s.faults[4].t_s, FaultSpec{}.t_s);
  EXPECT_EQ(s.faults[4].duration_s, FaultSpec{}.duration_s);
  EXPECT_EQ(s.faults[4].recovery_s, 3.0);
}

// Every type in a file, written and read back: the writer gives each fault its own keys.
TEST(FaultsSchema, RoundTrip) {
  const Scenario a = Load(
      "faults:\n"
      "  - {type: mocap_jump, t_s: 2, duration_s: 1, offset: [0.1, -0.2, 0.05]}\n"
      "  - {type: command_drop, t_s: 3, duration_s: 2, probability: 0.25}\n"
      "  - {type: lidar_blackout}\n  - {type: lidar_ghosts, count: 2}\n"
      "  - {type: lidar_occlusion, sector_rad: [0, 1]}\n  - {type: ft_spike, force_N: [1, 2, 3]}\n"
      "  - {type: ft_freeze}\n  - {type: ft_bias_drift, drift_N_per_s: [3, 2, 1]}\n"
      "  - {type: mocap_dropout}\n  - {type: encoder_freeze, joint: 4}\n"
      "  - {type: latency_jitter, max_ticks: 3}\n");
  const std::string written = ToYaml(a);
  EXPECT_THAT(written, HasSubstr("{type: command_drop, t_s: 3, duration_s: 2, probability: 0.25, "
                                 "recovery_s: 2}"));
  EXPECT_THAT(written, HasSubstr("{type: ft_freeze, t_s: 0, duration_s: 1, recovery_s: 2}"));
  const Scenario b = LoadScenarioString(written, "test.yaml");
  ASSERT_EQ(b.faults.size(), 11u);
  for (std::size_t i = 0; i < b.faults.size(); ++i) {
    EXPECT_TRUE(b.faults[i].params == a.faults[i].params) << i;
  }
  EXPECT_EQ(b.faults[0].type(), FaultType::kMocapJump);
  EXPECT_EQ(b.faults[1].If<CommandDropParams>()->probability, 0.25);
  EXPECT_EQ(ToYaml(b), written);
}

// A fault takes its own type's parameters only, and its type comes first: a key of another
// type is refused, naming whose it is, not ignored.
TEST(FaultsSchema, AnotherTypesParameterIsAnError) {
  EXPECT_THAT(Error("faults:\n  - {type: ft_freeze, t_s: 1, count: 3}\n"),
              AllOf(HasSubstr("test.yaml:2:38: faults[0].count: expected no count in a ft_freeze "
                              "fault (count is a parameter of lidar_ghosts), found 3")));
  EXPECT_THAT(
      Error("faults:\n  - {count: 3, type: lidar_ghosts}\n"),
      HasSubstr("test.yaml:2:13: faults[0].count: expected type before count (the type decides "
                "the parameters), found 3"));
  EXPECT_THAT(Error("faults:\n  - {type: mocap_jump, sector_rad: [0, 1]}\n"),
              HasSubstr("faults[0].sector_rad: expected no sector_rad in a mocap_jump fault "
                        "(sector_rad is a parameter of lidar_occlusion), found a list"));
  // --set that changes the type leaves the old type's parameter behind: refused too.
  EXPECT_THAT(Error("faults:\n  - {type: lidar_ghosts, count: 3}\n", {"faults[0].type=ft_freeze"}),
              HasSubstr("faults[0].count: expected no count in a ft_freeze fault"));
}

TEST(FaultsSchema, BadTypeSuggestsTheNearestName) {
  EXPECT_THAT(
      Error("duration_s: 10\nfaults:\n  - {type: lidar_blakout, t_s: 1, duration_s: 1}\n"),
      AllOf(HasSubstr("test.yaml:3:"), HasSubstr("faults[0].type: expected a fault type"),
            HasSubstr("did you mean 'lidar_blackout'?"), HasSubstr("[valid: lidar_blackout")));
}

TEST(FaultsSchema, EveryFaultNamesItsType) {
  EXPECT_THAT(
      Error("duration_s: 10\nfaults:\n  - {t_s: 1, duration_s: 1}\n"),
      AllOf(HasSubstr("test.yaml:3:"), HasSubstr("faults[0]: expected type, found no type")));
}

TEST(FaultsSchema, UnknownKeyIsAnError) {
  EXPECT_THAT(Error("faults:\n  - {type: ft_freeze, t_s: 1, duration: 1}\n"),
              AllOf(HasSubstr("test.yaml:2:"), HasSubstr("faults[0].duration: unknown key"),
                    HasSubstr("did you mean 'duration_s'?")));
}

TEST(FaultsSchema, OutOfRangeParameters) {
  const struct {
    const char* entry;
    const char* message;
  } cases[] = {
      {"{type: ft_freeze, t_s: -1}", "faults[0].t_s: expected"},
      {"{type: ft_freeze, duration_s: 0}", "faults[0].duration_s: expected a finite number > 0"},
      {"{type: command_drop, probability: 1.5}", "faults[0].probability: expected"},
      {"{type: lidar_ghosts, count: 0}", "faults[0].count: expected"},
      {"{type: latency_jitter, max_ticks: 0}", "faults[0].max_ticks: expected"},
      {"{type: latency_jitter, max_ticks: 17}", "faults[0].max_ticks: expected"},
      {"{type: encoder_freeze, joint: 0}", "faults[0].joint: expected"},
      {"{type: encoder_freeze, joint: 7}", "faults[0].joint: expected"},
      {"{type: ft_spike, spike_every_s: -0.1}", "faults[0].spike_every_s: expected"},
      {"{type: lidar_occlusion, sector_rad: [-4, 0]}", "faults[0].sector_rad[0]: expected"},
  };
  for (const auto& c : cases) {
    const std::string yaml = "faults:\n  - " + std::string(c.entry) + "\n";
    EXPECT_THAT(Error(yaml), AllOf(HasSubstr("test.yaml:2:"), HasSubstr(c.message))) << yaml;
  }
}

TEST(FaultsSchema, SectorMustIncrease) {
  for (const char* sector : {"[0.5, 0.5]", "[0.5, -0.5]"}) {
    const std::string yaml =
        "duration_s: 10\nfaults:\n  - {type: lidar_occlusion, sector_rad: " + std::string(sector) +
        "}\n";
    EXPECT_THAT(Error(yaml), AllOf(HasSubstr("test.yaml:3:"),
                                   HasSubstr("faults[0].sector_rad[1]: expected sector_rad[1] > "
                                             "sector_rad[0] = 0.5")))
        << yaml;
  }
}

TEST(FaultsSchema, AtMost32Faults) {
  std::string yaml = "faults:\n";
  for (int i = 0; i <= kMaxFaults; ++i) yaml += "  - {type: ft_freeze}\n";
  EXPECT_THAT(Error(yaml), AllOf(HasSubstr("faults"), HasSubstr("at most 32 faults")));
}

// scenarios/faults/<type>.yaml for every type: it loads, injects that type, and runs through
// its faults (cut 0.5 s after the last ends) with finite commands and the fault metrics.
TEST(FaultScenarioFiles, OnePerTypeAndEachRunsThroughItsFaults) {
  for (int i = 0; i < kNumFaultTypes; ++i) {
    const std::string type(ToString(static_cast<FaultType>(i)));
    const std::string path = ::mm::test::SourceDir() + "/scenarios/faults/" + type + ".yaml";
    SCOPED_TRACE(path);
    ASSERT_TRUE(std::filesystem::exists(path));
    const Scenario file = LoadScenarioFile(path);
    ASSERT_FALSE(file.faults.empty());
    double t1 = 0.0;
    for (const FaultSpec& f : file.faults) {
      EXPECT_EQ(ToString(f.type()), type);
      EXPECT_GT(f.t_s, 0.0) << "a fault in the middle of the run";
      t1 = std::max(t1, f.t_end_s());
    }
    EXPECT_LT(t1, file.duration_s);
    const double cut = std::min(file.duration_s, t1 + 0.5);
    const Scenario run =
        LoadScenarioFile(path, {"duration_s=" + std::to_string(cut), "outputs.timeseries=false"});
    const Metrics m = RunScenario(run, {}).metrics;
    EXPECT_EQ(::mm::test::Get(m, "fault_nan_ticks"), 0.0);
    EXPECT_EQ(::mm::test::Get(m, "non_finite_ticks"), 0.0);
    EXPECT_TRUE(::mm::test::Has(m, "post_fault_pos_rms_mm"));
  }
}

}  // namespace
}  // namespace mm::scenario
