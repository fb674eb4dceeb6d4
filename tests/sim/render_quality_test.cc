// The --quality levels as renderer settings, their names and errors, and how the cores are
// shared out among parallel renders.
#include "mm/sim/render_quality.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

namespace mm::sim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(RenderQualityTest, NamesRoundTrip) {
  EXPECT_THAT(RenderQualityNames(), ElementsAre("draft", "standard", "high"));
  for (const RenderQuality q :
       {RenderQuality::kDraft, RenderQuality::kStandard, RenderQuality::kHigh}) {
    EXPECT_EQ(ParseRenderQuality(RenderQualityName(q)), q);
  }
}

TEST(RenderQualityTest, UnknownNameListsTheChoices) {
  try {
    ParseRenderQuality("ultra");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("quality 'ultra' not known; available: [draft, standard, high]"));
  }
  EXPECT_THROW(ParseRenderQuality("Draft"), std::invalid_argument);  // names are exact
  EXPECT_THROW(ParseRenderQuality(""), std::invalid_argument);
}

TEST(RenderQualityTest, DraftIsSmallWithoutShadowsOrAntiAliasing) {
  const RendererConfig c = RendererConfigFor(RenderQuality::kDraft);
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  EXPECT_EQ(c.samples, 0);
  EXPECT_FALSE(c.shadows);
  EXPECT_FALSE(c.reflections);
}

TEST(RenderQualityTest, StandardIsLargerThanDraftAtNoShadowCost) {
  const RendererConfig c = RendererConfigFor(RenderQuality::kStandard);
  EXPECT_EQ(c.width, 960);
  EXPECT_EQ(c.height, 540);
  EXPECT_EQ(c.samples, 0);
  EXPECT_FALSE(c.shadows);
  EXPECT_FALSE(c.reflections);
}

TEST(RenderQualityTest, HighIsTheLookOfRun) {
  const RendererConfig c = RendererConfigFor(RenderQuality::kHigh);
  EXPECT_EQ(c.width, 1280);
  EXPECT_EQ(c.height, 720);
  EXPECT_EQ(c.samples, 4);
  EXPECT_TRUE(c.shadows);
  EXPECT_EQ(c.shadow_size, RendererConfig{}.shadow_size);
  EXPECT_FALSE(c.reflections);
}

TEST(RenderQualityTest, ThreadsPerRenderShareTheCores) {
  EXPECT_EQ(ThreadsPerRender(1, 2), 2);  // mmsim run on 2 cores
  EXPECT_EQ(ThreadsPerRender(2, 2), 1);  // reproduce --video, 2 jobs on 2 cores
  EXPECT_EQ(ThreadsPerRender(4, 2), 1);  // more jobs than cores: never 0
  EXPECT_EQ(ThreadsPerRender(2, 8), 4);
  EXPECT_EQ(ThreadsPerRender(3, 8), 2);  // jobs x threads <= cores
  EXPECT_EQ(ThreadsPerRender(0, 0), 1);
}

// One test for the environment, as it is process-wide: an LP_NUM_THREADS the user set wins.
TEST(RenderQualityTest, UseRendererThreadsKeepsTheUsersSetting) {
  unsetenv("LP_NUM_THREADS");
  EXPECT_EQ(UseRendererThreads(1), "0");  // one thread a render: rasterise in it
  unsetenv("LP_NUM_THREADS");
  EXPECT_EQ(UseRendererThreads(4), "4");
  EXPECT_EQ(UseRendererThreads(2), "4");  // already set: kept
  unsetenv("LP_NUM_THREADS");
}

}  // namespace
}  // namespace mm::sim
