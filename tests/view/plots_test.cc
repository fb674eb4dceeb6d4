// The live plots: a fixed ring of the last seconds, thinned into MuJoCo's figures.
#include "view/plots.h"

#include <gtest/gtest.h>

#include <limits>

namespace {

TEST(Plots, KeepTheLastWindowAndScrollTheAxis) {
  mm::view::Plots plots;
  for (int i = 0; i < 3000; ++i) {
    mm::view::PlotSample s;
    s.t_s = i * 0.008;
    s.ee_error_mm = i;
    s.base_clearance_m = std::numeric_limits<double>::infinity();  // no obstacle: left out
    plots.Record(s);
  }
  EXPECT_EQ(plots.size(), mm::view::Plots::kCapacity);
  mm::sim::SceneOverlay overlay;
  plots.AddTo(960, 540, &overlay);
  ASSERT_EQ(overlay.figures.size(), 3u);
  const mjvFigure* error = overlay.figures[0].figure;
  ASSERT_GT(error->linepnt[0], 500);
  ASSERT_LE(error->linepnt[0], mjMAXLINEPNT);
  // Oldest first, and the oldest is the first sample of the window.
  EXPECT_FLOAT_EQ(error->linedata[0][1], 3000 - mm::view::Plots::kCapacity);
  EXPECT_FLOAT_EQ(error->range[0][1], 2999 * 0.008f);
  EXPECT_NEAR(error->range[0][1] - error->range[0][0], mm::view::Plots::kWindowS, 1e-4);
  EXPECT_EQ(overlay.figures[2].figure->linepnt[0], 0);
  // The column at the right, one figure above the other.
  EXPECT_EQ(overlay.figures[0].left, 960 - 240);
  EXPECT_EQ(overlay.figures[0].bottom, 540 - 135);
  EXPECT_EQ(overlay.figures[2].bottom, 540 - 3 * 135);
  plots.Clear();
  EXPECT_EQ(plots.size(), 0);
}

}  // namespace
