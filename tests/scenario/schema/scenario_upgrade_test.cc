// UpgradeScenarioText (mm/scenario/upgrade.h): old keys renamed in the text, comments and
// layout kept; moves into sub-maps merged per map; what it cannot rewrite exactly is refused
// at the key's file:line:col; the result loads to the Scenario its new-key twin loads to.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "mm/scenario/scenario.h"
#include "mm/scenario/schema/upgrade.h"

namespace mm::scenario {
namespace {

using ::testing::HasSubstr;

std::string Upgraded(const std::string& yaml) { return UpgradeScenarioText(yaml, "old.yaml").text; }

std::string Error(const std::string& yaml) {
  try {
    UpgradeScenarioText(yaml, "old.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "<no ScenarioError>";
}

TEST(UpgradeScenarioText, UpToDateTextIsReturnedAsItIs) {
  const std::string yaml =
      "# a comment\nduration_s: 2   # s\ncontroller: {obstacles: {xi_mps: 1}}\n";
  const UpgradedText up = UpgradeScenarioText(yaml, "new.yaml");
  EXPECT_EQ(up.text, yaml);
  EXPECT_TRUE(up.changes.empty());
  EXPECT_TRUE(UpgradeScenarioText("", "empty.yaml").changes.empty());
}

TEST(UpgradeScenarioText, RenamesTheKeyTokenInFlowAndBlockMaps) {
  const UpgradedText up = UpgradeScenarioText(
      "controller:\n"
      "  obstacles: {enabled: true, xi: 1, base_radius_m: 0.5}  # the paper's\n"
      "  joint_limits:\n"
      "    xi: 0.25     # rad/s\n"
      "  arm_avoidance: {\"xi\": 0.5}\n",
      "old.yaml");
  EXPECT_EQ(up.text,
            "controller:\n"
            "  obstacles: {enabled: true, xi_mps: 1, base_radius_m: 0.5}  # the paper's\n"
            "  joint_limits:\n"
            "    xi_radps: 0.25     # rad/s\n"
            "  arm_avoidance: {\"xi_mps\": 0.5}\n");
  ASSERT_EQ(up.changes.size(), 3u);
  EXPECT_EQ(up.changes[0].line, 2);
  EXPECT_EQ(up.changes[0].column, 30);
  EXPECT_EQ(up.changes[0].old_path, "controller.obstacles.xi");
  EXPECT_EQ(up.changes[0].new_path, "controller.obstacles.xi_mps");
  EXPECT_EQ(up.changes[1].new_path, "controller.joint_limits.xi_radps");
  EXPECT_EQ(up.changes[2].new_path, "controller.arm_avoidance.xi_mps");
}

TEST(UpgradeScenarioText, MovesIntoOneSubMapPerMapKeepingComments) {
  EXPECT_EQ(Upgraded("task:\n"
                     "  trajectory:\n"
                     "    type: line\n"
                     "    line_offset_m: [1, 0, 0]   # far end\n"
                     "    duration_s: 10\n"
                     "    line_segments: 3           # there, back, there\n"
                     "    sine_cycles: 2\n"),
            "task:\n"
            "  trajectory:\n"
            "    type: line\n"
            "    line: {offset_m: [1, 0, 0], segments: 3}   # far end\n"
            "    duration_s: 10\n"
            "    # there, back, there\n"
            "    sine: {cycles: 2}\n");
  EXPECT_EQ(Upgraded("task: {trajectory: {type: line, line_offset_m: [0, 0.5, 0], duration_s: 4, "
                     "line_segments: 3}}\n"),
            "task: {trajectory: {type: line, line: {offset_m: [0, 0.5, 0], segments: 3}, "
            "duration_s: 4}}\n");
  EXPECT_EQ(Upgraded("task: {trajectory: {rotate_angle1_rad: 0.5, type: rotate,\n"
                     "    rotate_axis1: [0, 0,\n      1]}}\n"),
            "task: {trajectory: {rotate: {angle1_rad: 0.5, axis1: [0, 0,\n      1]}, type: "
            "rotate}}\n");
}

// Marks count bytes: UTF-8 text before a key on its line does not shift the edit.
TEST(UpgradeScenarioText, Utf8BeforeTheKey) {
  EXPECT_EQ(Upgraded("description: \"caf\xc3\xa9\"  # d\xc3\xa9j\xc3\xa0\n"
                     "controller: {joint_limits: {q_min_rad: \"\xc3\xa9\xc3\xa9\", xi: 1}}\n"),
            "description: \"caf\xc3\xa9\"  # d\xc3\xa9j\xc3\xa0\n"
            "controller: {joint_limits: {q_min_rad: \"\xc3\xa9\xc3\xa9\", xi_radps: 1}}\n");
}

// The upgraded old file and the same file written with today's keys load the same.
TEST(UpgradeScenarioText, LoadsAsItsNewKeyTwin) {
  const std::string old_file =
      "duration_s: 1\n"
      "controller:\n"
      "  obstacles: {enabled: true, influence_m: 1, safety_m: 0.1, xi: 0.7}\n"
      "  joint_limits: {xi: 0.2}\n"
      "task:\n"
      "  trajectory: {type: sine, duration_s: 5, sine_length_m: 0.8, sine_amplitude_m: 0.2,\n"
      "               sine_cycles: 3}\n";
  const std::string new_file =
      "duration_s: 1\n"
      "controller:\n"
      "  obstacles: {enabled: true, influence_m: 1, safety_m: 0.1, xi_mps: 0.7}\n"
      "  joint_limits: {xi_radps: 0.2}\n"
      "task:\n"
      "  trajectory: {type: sine, duration_s: 5, sine: {length_m: 0.8, amplitude_m: 0.2, "
      "cycles: 3}}\n";
  EXPECT_THAT(
      [&] {
        try {
          LoadScenarioString(old_file, "old.yaml");
        } catch (const ScenarioError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("renamed since 0.1.0"));
  const Scenario upgraded = LoadScenarioString(Upgraded(old_file), "same.yaml");
  const Scenario twin = LoadScenarioString(new_file, "same.yaml");
  EXPECT_EQ(ToYaml(upgraded), ToYaml(twin));
  EXPECT_EQ(upgraded.controller.obstacles.gains.xi, 0.7);
  EXPECT_EQ(upgraded.task.trajectory.sine.cycles, 3.0);
  EXPECT_TRUE(UpgradeScenarioText(Upgraded(old_file), "old.yaml").changes.empty());
}

TEST(UpgradeScenarioText, RefusesWhatItCannotRewriteExactly) {
  EXPECT_THAT(Error("controller:\n  obstacles: {xi: 1, xi_mps: 2}\n"),
              HasSubstr("old.yaml:2:15: controller.obstacles.xi: given beside its new name "
                        "'xi_mps' (line 2): keep one of them"));
  EXPECT_THAT(
      Error("task:\n  trajectory:\n    line: {segments: 3}\n    line_offset_m: [1, 0, 0]\n"),
      HasSubstr("old.yaml:4:5: task.trajectory.line_offset_m: 'line' is given too (line "
                "3): move it into that map as task.trajectory.line.offset_m by hand"));
  EXPECT_THAT(Error("task:\n  trajectory:\n    line_offset_m:\n      - 1\n      - 0\n      - 0\n"),
              HasSubstr("old.yaml:3:5: task.trajectory.line_offset_m: its value is not on the "
                        "key's line"));
  EXPECT_THAT(Error("task: {trajectory: {line_offset_m: }}\n"),
              HasSubstr("task.trajectory.line_offset_m: no value to move"));
  EXPECT_THAT(Error("task: {trajectory: [1\n"), HasSubstr("old.yaml:2:1: YAML syntax error"));
}

}  // namespace
}  // namespace mm::scenario
