// A number beyond a scenario limit is a bad scenario (exit 2, one message naming the key
// and the limit), not a run of 0 ticks with all-zero metrics and exit 0.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "common/mmsim_process.h"

namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

using Result = ::mm::test::ProcessResult;
using BoundsCliTest = ::mm::test::MmsimProcessTest;

TEST_F(BoundsCliTest, AHugeDurationExits2AndWritesNothing) {
  const std::string file = (source_ / "scenarios/paper/fig8_slalom.yaml").string();
  const Result r = Mmsim("run '" + file + "' --set duration_s=1e300 --out out --no-progress");
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_THAT(r.err,
              AllOf(HasSubstr("--set duration_s=1e300: "),
                    HasSubstr("expected a value in [0.008, 1e+06] s"), HasSubstr("found 1e300")));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // the message alone
  EXPECT_THAT(r.out, Not(HasSubstr("simulated")));
  // Nothing but the fixture's captured streams in the working folder: no run folder.
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "stdout.txt" || name == "stderr.txt") << "wrote " << name;
  }
}

}  // namespace
