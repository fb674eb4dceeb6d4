// What the window takes from each tick: the viewer adds nothing to the 125 Hz loop's
// allocations, and a replay's Restore gives the panel and the overlays what OnTick gave them.
#include "view/tick_state.h"

#include <gtest/gtest.h>

#include "common/allocation_counter.h"
#include "mm/scenario/experiment/experiment.h"

namespace {

mm::scenario::Scenario Slalom() {
  mm::scenario::Scenario s = mm::scenario::LoadScenarioFile(std::string(MMSIM_SOURCE_DIR) +
                                                            "/scenarios/paper/fig8_slalom.yaml");
  s.duration_s = 3.0;
  return s;
}

TEST(TickState, ObservingATickAllocatesNothing) {
  mm::scenario::Experiment e(Slalom(), "");
  mm::view::TickState state;
  state.Start(e);
  for (int i = 0; i < 50; ++i) e.Tick(&state);  // the lidar's first scans: capacity reached
  const long before = mm::test::AllocationCount();
  for (int i = 0; i < 200; ++i) e.Tick(&state);
  EXPECT_EQ(mm::test::AllocationCount() - before, 0);
  EXPECT_TRUE(state.have_tick());
  EXPECT_EQ(state.plots().size(), 250);
}

// A recorded tick restored is the tick observed: the same panel values and clearance.
class Recorder : public mm::scenario::RunObserver {
 public:
  void OnTick(const mm::scenario::TickView& view) override {
    mm::scenario::CollectTickOverlay(view, &last.overlay);
    last.output = *view.output;
    last.base_used = view.input->q.head<3>();
    last.desired_force = view.input->w_d.head<3>();
    last.t = view.t;
    observed.OnTick(view);
  }
  mm::scenario::StateTick last;
  mm::view::TickState observed;
};

TEST(TickState, RestoreGivesWhatOnTickGave) {
  mm::scenario::Experiment e(Slalom(), "");
  Recorder r;
  r.observed.Start(e);
  for (int i = 0; i < 300; ++i) e.Tick(&r);
  mm::view::TickState restored;
  restored.Start(e);
  restored.Restore(r.last, 0.1);
  EXPECT_EQ(restored.base_clearance_m(), r.observed.base_clearance_m());
  EXPECT_TRUE(std::isfinite(restored.base_clearance_m()));  // posts in range by t = 2.4 s
  EXPECT_EQ(restored.force(), r.observed.force());
  EXPECT_EQ(restored.output().pose_error, r.observed.output().pose_error);
}

}  // namespace
