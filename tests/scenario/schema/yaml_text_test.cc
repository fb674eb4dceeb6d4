// The scenario reader's text helpers (internal, src/scenario/schema/yaml_text.h): what error messages
// print and which near-miss names they suggest.
#include "scenario/schema/yaml_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace mm::scenario::detail {
namespace {

TEST(YamlText, NumbersRoundTripInTheShortestSpelling) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(100.0), "100");
  EXPECT_EQ(FormatNumber(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-.inf");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::quiet_NaN()), ".nan");
  const double third = 1.0 / 3.0;
  double back = 0.0;
  ASSERT_TRUE(ParseDouble(FormatNumber(third), &back));
  EXPECT_EQ(back, third);
  EXPECT_EQ(FormatList(Eigen::Vector3d(1, 0.5, -2)), "[1, 0.5, -2]");
}

TEST(YamlText, ParseDoubleTakesYamlFloatsOnly) {
  double v = 0.0;
  EXPECT_TRUE(ParseDouble("1e3", &v));
  EXPECT_EQ(v, 1000.0);
  EXPECT_TRUE(ParseDouble("-.5", &v));
  EXPECT_EQ(v, -0.5);
  EXPECT_TRUE(ParseDouble(".inf", &v));
  EXPECT_TRUE(std::isinf(v));
  EXPECT_TRUE(ParseDouble(".NaN", &v));
  EXPECT_TRUE(std::isnan(v));
  for (const char* bad : {"", "abc", "1.0x", "0x10", "1,5", " 1", "true", "1e"}) {
    EXPECT_FALSE(ParseDouble(bad, &v)) << bad;
  }
}

TEST(YamlText, EditDistanceCountsCaseChangesHalf) {
  EXPECT_EQ(EditDistance("Q", "Q"), 0);
  EXPECT_EQ(EditDistance("q", "Q"), 1);
  EXPECT_EQ(EditDistance("Qx", "Q"), 2);
  EXPECT_EQ(EditDistance("duraton_s", "duration_s"), 2);
  EXPECT_EQ(EditDistance("", "abc"), 6);  // insertions at the start cost as much as anywhere
  EXPECT_EQ(EditDistance("xQ", "Q"), 2);
  EXPECT_EQ(EditDistance("Kp", "kp"), 1);
}

TEST(YamlText, SuggestsOnlyPlausibleTypos) {
  const Keys valid = {"controller", "duration_s", "seed", "Q", "R"};
  EXPECT_EQ(Suggest("controler", valid), "controller");
  EXPECT_EQ(Suggest("duraton_s", valid), "duration_s");
  EXPECT_EQ(Suggest("q", valid), "Q");
  EXPECT_EQ(Suggest("banana", valid), "");
  EXPECT_EQ(Suggest("x", valid), "");  // one letter: any one-letter key is one edit away
}

TEST(YamlText, PathsQuotesListsAndDescriptions) {
  EXPECT_EQ(ChildPath("", "controller"), "controller");
  EXPECT_EQ(ChildPath("controller", "Q"), "controller.Q");
  EXPECT_EQ(IndexPath("controller.Q", 2), "controller.Q[2]");
  EXPECT_EQ(Quote("a\"b"), "\"a\\\"b\"");
  EXPECT_EQ(Join(std::vector<std::string>{"a", "b"}), "a, b");
  EXPECT_EQ(Join(Keys{"x", "y", "z"}), "x, y, z");
  EXPECT_EQ(Describe(YAML::Load("[1, 2, 3]")), "a list of 3");
  EXPECT_EQ(Describe(YAML::Load("{a: 1}")), "a map");
  EXPECT_EQ(Describe(YAML::Load("~")), "nothing (null)");
  EXPECT_EQ(Describe(YAML::Load("2.5")), "2.5");
  EXPECT_EQ(Describe(YAML::Load("fast")), "'fast'");
  EXPECT_EQ(Describe(YAML::Load("\"5\"")), "the string \"5\"");
  EXPECT_TRUE(IsQuoted(YAML::Load("\"5\"")));
  const std::string long_word(5000, 'x');
  EXPECT_EQ(Describe(YAML::Load(long_word)), "'" + std::string(60, 'x') + "... (5000 characters)'");
  EXPECT_EQ(Abbreviate("short"), "short");
  EXPECT_FALSE(IsQuoted(YAML::Load("5")));
}

}  // namespace
}  // namespace mm::scenario::detail
