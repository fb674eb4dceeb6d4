// `--set` parsing (internal, src/scenario/schema/scenario_overrides.h): key paths with list indices and
// YAML values; malformed overrides are ScenarioErrors that quote the override.
#include "scenario/schema/scenario_overrides.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mm/scenario/scenario.h"

namespace mm::scenario::detail {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text) {
  try {
    ParseOverrides({text}, "test.yaml");
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "test.yaml");
    return e.what();
  }
  return "<no error>";
}

TEST(OverrideParsing, KeysIndicesAndValue) {
  const std::vector<Override> o =
      ParseOverrides({"environment.obstacles[1].position_m[0] = 2.5", "seed=3"}, "test.yaml");
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].path, "environment.obstacles[1].position_m[0]");
  ASSERT_EQ(o[0].steps.size(), 5u);
  EXPECT_EQ(o[0].steps[0].key, "environment");
  EXPECT_EQ(o[0].steps[1].key, "obstacles");
  EXPECT_EQ(o[0].steps[2].index, 1);
  EXPECT_EQ(o[0].steps[3].key, "position_m");
  EXPECT_EQ(o[0].steps[4].index, 0);
  for (int k : {0, 1, 3}) EXPECT_EQ(o[0].steps[k].index, -1);
  EXPECT_EQ(o[0].value.as<double>(), 2.5);
  EXPECT_EQ(o[1].path, "seed");
  EXPECT_EQ(o[1].value.as<int>(), 3);
}

TEST(OverrideParsing, ValuesAreYaml) {
  const std::vector<Override> o =
      ParseOverrides({"controller.Q=[1, 2]", "controller.obstacles={xi: 0.5}", "a.b="}, "f");
  EXPECT_TRUE(o[0].value.IsSequence());
  EXPECT_TRUE(o[1].value.IsMap());
  EXPECT_TRUE(o[2].value.IsNull());
}

TEST(OverrideParsing, MalformedOverridesQuoteThemselves) {
  EXPECT_THAT(ErrorOf("seed"), HasSubstr("--set seed: expected key.path=value, found no '='"));
  EXPECT_THAT(ErrorOf(" =1"), HasSubstr("found an empty key path"));
  for (const char* bad : {"a..b=1", "a.=1", ".a=1", "a[0=1", "a[-1]=1", "a[0]b=1", "[0]=1", "a b=1",
                          "a.b[0]]=1", "é=1"}) {
    EXPECT_THAT(ErrorOf(bad),
                HasSubstr("--set " + std::string(bad) + ": expected key.path=value with keys"));
  }
  EXPECT_THAT(ErrorOf("a=[1, 2"), HasSubstr("--set a=[1, 2: the value is not valid YAML"));
}

}  // namespace
}  // namespace mm::scenario::detail
