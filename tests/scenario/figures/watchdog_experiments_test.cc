// The watchdog on the paper's own experiments: with every sensor healthy it must never fire.
// A false alarm would stop the robot (a safe stop) or throw away a real force sample, and the
// paper's results would no longer be the paper's controller.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "common/files.h"
#include "common/metrics_lookup.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

class FaultCounter : public RunObserver {
 public:
  void OnTick(const TickView& view) override {
    const control::ControllerOutput& out = *view.output;
    if (out.input_faults != 0 && first_t_ < 0.0) first_t_ = view.t;
    faults_ |= out.input_faults;
    ticks_ += out.input_faults != 0;
    stops_ += out.fallback == control::Fallback::kSafeStop ||
              out.fallback == control::Fallback::kBackAway;
  }
  unsigned faults_ = 0;
  long ticks_ = 0, stops_ = 0;
  double first_t_ = -1.0;
};

TEST(WatchdogOnThePaper, NoInputFaultInAnyFaultFreePaperRun) {
  const auto files = ::mm::test::ScenarioFilesUnder(::mm::test::SourceDir() + "/scenarios/paper");
  ASSERT_GT(files.size(), 10u);
  for (const auto& file : files) {
    for (std::uint64_t seed : {1, 2}) {
      const Scenario s = LoadScenarioFile(file.string(), {"seed=" + std::to_string(seed)});
      FaultCounter counter;
      RunOptions options;
      options.observer = &counter;
      RunScenario(s, options);
      std::printf("[watchdog] %s seed %d: %ld ticks with input faults (bits 0x%x), %ld stops\n",
                  file.filename().c_str(), static_cast<int>(seed), counter.ticks_, counter.faults_,
                  counter.stops_);
      EXPECT_EQ(counter.ticks_, 0)
          << file << " seed " << seed << ": bits 0x" << std::hex << counter.faults_ << std::dec
          << " first at t = " << counter.first_t_;
      EXPECT_EQ(counter.stops_, 0) << file;
    }
  }
}

}  // namespace
}  // namespace mm::scenario
