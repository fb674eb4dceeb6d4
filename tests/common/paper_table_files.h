// The 19 scenario files of Tables I and II (under scenarios/paper/), shared by the tests that
// run each of them, and the test-name suffix gtest gives each ("table1/line_pose" ->
// "line_pose").
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace mm::test {

inline auto PaperTableFiles() {
  return ::testing::Values(
      "table1/line_position", "table1/line_pose", "table1/sine_position", "table1/sine_pose",
      "table1/figure8_position", "table1/figure8_pose", "table1/square_position",
      "table1/square_pose", "table1/ellipse_position", "table1/ellipse_pose",
      "table1/spiral_position", "table1/spiral_pose", "table1/rotate_pose",
      "table2/figure8_arm_only", "table2/ellipse_arm_only", "table2/line_base_only",
      "table2/sine_base_only", "table2/square_base_only", "table2/ellipse_base_only");
}

inline std::string PaperTableTestName(const ::testing::TestParamInfo<std::string>& info) {
  return info.param.substr(info.param.find('/') + 1);
}

}  // namespace mm::test
