// The disk-space check before a run: refused with exit 2 and both numbers when the outputs will
// not fit, for one run and for the sum of a suite's. The free space comes from
// MMSIM_TEST_FREE_BYTES (read only by the CLI), so no disk has to be filled.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/files.h"
#include "common/mmsim_process.h"
#include "mm/scenario/output/output_estimate.h"
#include "mm/scenario/scenario.h"

namespace {

namespace fs = std::filesystem;
using ::mm::scenario::EstimateOutputBytes;
using ::mm::scenario::FormatBytes;
using ::testing::HasSubstr;

using OutputSpaceTest = ::mm::test::MmsimProcessTest;

TEST_F(OutputSpaceTest, ARunThatWillNotFitIsRefused) {
  const std::string file = Write("long.yaml", "name: long\nduration_s: 50000\n");
  const std::uint64_t need = EstimateOutputBytes(mm::scenario::LoadScenarioFile(file)).Total();
  ASSERT_GT(need, 4e9);  // 6.25 M rows of the default scenario's 45 columns: 4.5 GB
  const auto r = Mmsim("run long.yaml --out out --no-progress", "MMSIM_TEST_FREE_BYTES=3.2e9");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "mmsim: error: long: the outputs need about " + FormatBytes(need) +
                       " but only 3.20 GB are free in 'out'; lower duration_s, raise "
                       "outputs.timeseries_every or set outputs.timeseries=false\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));  // refused before anything is written
}

TEST_F(OutputSpaceTest, TheSuiteNeedsTheSumOfItsRuns) {
  const std::string a = Write("suite/a.yaml", "name: a\nduration_s: 5000\n");
  Write("suite/b.yaml", "name: b\nduration_s: 5000\n");
  const std::uint64_t one = EstimateOutputBytes(mm::scenario::LoadScenarioFile(a)).Total();
  // Room for one run, not for both.
  const std::string free = std::to_string(one + one / 2);
  const auto r = Mmsim("suite suite --out out --no-progress", "MMSIM_TEST_FREE_BYTES=" + free);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("suite (2 runs): the outputs need about " + FormatBytes(2 * one) +
                               " but only " + FormatBytes(one + one / 2) + " are free in 'out'"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(OutputSpaceTest, TheVideoCountsToo) {
  ASSERT_TRUE(Have("ffmpeg")) << "ffmpeg not installed; run tools/setup.sh";
  const std::string file = Write("s.yaml", "name: s\nduration_s: 100\n");
  const std::uint64_t csvs = EstimateOutputBytes(mm::scenario::LoadScenarioFile(file)).Total();
  // Room for the CSVs, not for 3000 frames of 640x360 video.
  const auto r = Mmsim("run s.yaml --out out --no-progress --video v.mp4 --size 640x360 --fps 30",
                       "MMSIM_TEST_FREE_BYTES=" + std::to_string(csvs + 1000));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("s: the outputs need about "));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
}

TEST_F(OutputSpaceTest, SmallRunsSayNothingAboutSpace) {
  Write("s.yaml", "name: s\nduration_s: 0.1\n");
  const auto r = Mmsim("run s.yaml --out out --no-progress");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST_F(OutputSpaceTest, ABadTestFreeSpaceIsAnError) {
  Write("s.yaml", "name: s\nduration_s: 0.1\n");
  const auto r = Mmsim("run s.yaml --out out --no-progress", "MMSIM_TEST_FREE_BYTES=lots");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("MMSIM_TEST_FREE_BYTES=lots: expected a number of bytes >= 0"));
}

}  // namespace
