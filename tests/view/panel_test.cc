// The text panel: the run's state and the controller's values, and the keys on F1.
#include "view/panel.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(Panel, ShowsTimeSpeedAndStateBeforeTheFirstTick) {
  mm::view::PanelStatus status;
  status.name = "fig8_slalom";
  status.t_s = 1.504;
  status.duration_s = 17;
  status.speed = "x1/2";
  status.paused = true;
  mm::view::TickState state;  // no tick yet: no controller values
  mm::sim::SceneOverlay overlay;
  mm::view::FillPanel(status, state, &overlay);
  EXPECT_THAT(overlay.caption, AllOf(HasSubstr("fig8_slalom"), HasSubstr("speed"),
                                     Not(HasSubstr("QP"))));
  EXPECT_THAT(overlay.caption_values,
              AllOf(HasSubstr("paused"), HasSubstr("1.504 / 17.0 s"), HasSubstr("x1/2")));
  // The two columns line up: as many lines on each side.
  EXPECT_EQ(std::count(overlay.caption.begin(), overlay.caption.end(), '\n'),
            std::count(overlay.caption_values.begin(), overlay.caption_values.end(), '\n'));
}

TEST(Panel, MessageAndFaultsAndHelp) {
  mm::view::PanelStatus status;
  status.active_faults = 0b101;
  status.message = "reload failed: x.yaml:3:1: ...";
  mm::view::TickState state;
  mm::sim::SceneOverlay overlay;
  mm::view::FillPanel(status, state, &overlay);
  EXPECT_THAT(overlay.caption, HasSubstr("reload failed: x.yaml:3:1"));
  EXPECT_THAT(overlay.caption_values, HasSubstr("2 active"));
  EXPECT_EQ(std::count(overlay.caption.begin(), overlay.caption.end(), '\n'),
            std::count(overlay.caption_values.begin(), overlay.caption_values.end(), '\n'));
  status.help = true;
  mm::view::FillPanel(status, state, &overlay);
  EXPECT_THAT(overlay.caption, AllOf(HasSubstr("space"), HasSubstr("F5"), HasSubstr("backspace")));
  EXPECT_THAT(overlay.caption_values, AllOf(HasSubstr("pause / run"), HasSubstr("one control tick")));
  // Every overlay with its key and whether it is on, and the plots.
  EXPECT_THAT(overlay.caption_values,
              AllOf(HasSubstr("footprint, d_s and d_i rings (off)"), HasSubstr("lidar returns (on)"),
                    HasSubstr("manipulability bar (off)"), HasSubstr("plots: EE error")));
  EXPECT_THAT(overlay.caption, AllOf(HasSubstr("\n4"), HasSubstr("\ng")));
  status.layers.Toggle(mm::view::Layer::kFootprint);
  mm::view::FillPanel(status, state, &overlay);
  EXPECT_THAT(overlay.caption_values, HasSubstr("footprint, d_s and d_i rings (on)"));
  EXPECT_EQ(std::count(overlay.caption.begin(), overlay.caption.end(), '\n'),
            std::count(overlay.caption_values.begin(), overlay.caption_values.end(), '\n'));
}

TEST(Panel, NamesTheActiveFaults) {
  mm::view::PanelStatus status;
  status.active_faults = 0b1;
  status.fault_names = "lidar_blackout";
  mm::view::TickState state;
  mm::sim::SceneOverlay overlay;
  mm::view::FillPanel(status, state, &overlay);
  EXPECT_THAT(overlay.caption_values, HasSubstr("1 active: lidar_blackout"));
}

}  // namespace
