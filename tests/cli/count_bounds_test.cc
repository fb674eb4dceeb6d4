// Every number on the command line that becomes a count (video frames, grid points, seeds,
// worker threads, pixels) has a stated upper bound, refused with exit 2 and a message naming
// the flag and the bound; the bound itself is accepted.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/files.h"
#include "common/mmsim_process.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

using CountBoundsTest = ::mm::test::MmsimProcessTest;

// "1,2,...,n" (from `first`).
std::string List(int n, int first = 1) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? "," : "") + std::to_string(first + i);
  return s;
}

TEST_F(CountBoundsTest, VideoFramesPerRun) {
  ASSERT_TRUE(Have("ffmpeg")) << "ffmpeg not installed; run tools/setup.sh";
  Write("long.yaml", "name: long\nduration_s: 10000\n");
  // 240 fps x 10000 s = 2.4 M frames > 1 M.
  auto r = Mmsim("run long.yaml --out out --no-progress --video v.mp4 --fps 240");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("long: --fps 240 x duration_s 10000 s = 2.4e+06 video frames; "
                               "expected at most 1000000 (lower --fps or duration_s, or leave out "
                               "--video)"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // A suite's runs each.
  Write("suite/long.yaml", "name: long\nduration_s: 40000\n");
  r = Mmsim("suite suite --out out --no-progress --video --fps 30");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("long: --fps 30 x duration_s 40000 s = 1.2e+06 video frames"));
  // 100 fps x 10000 s = 1 M frames: at the bound, accepted (then refused for its space).
  r = Mmsim("run long.yaml --out out --no-progress --video v.mp4 --fps 100",
            "MMSIM_TEST_FREE_BYTES=1000");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, Not(HasSubstr("video frames")));
  EXPECT_THAT(r.err, HasSubstr("are free in 'out'"));
}

TEST_F(CountBoundsTest, FramesPerSecond) {
  Write("s.yaml", "name: s\nduration_s: 0.1\n");
  for (const char* fps : {"241", "0.5"}) {
    const auto r = Mmsim(std::string("run s.yaml --video v.mp4 --fps ") + fps);
    EXPECT_EQ(r.code, 2) << fps;
    EXPECT_THAT(r.err, HasSubstr("--fps: Value " + std::string(fps) +
                                 " not in range 1.000000 to 240.000000"));
  }
}

TEST_F(CountBoundsTest, VideoSize) {
  Write("s.yaml", "name: s\nduration_s: 0.1\n");
  for (const char* size : {"4098x480", "640x4098", "14x14", "99999x480"}) {
    const auto r = Mmsim(std::string("run s.yaml --video v.mp4 --size ") + size);
    EXPECT_EQ(r.code, 2) << size;
    EXPECT_THAT(r.err, HasSubstr("--size " + std::string(size) + ": expected"));
  }
  const auto r = Mmsim("suite . --video --size 4098x480");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--size 4098x480: expected an even width and height in 16..4096"));
}

TEST_F(CountBoundsTest, WorkerThreads) {
  Write("s.yaml", "name: s\nduration_s: 0.1\n");
  for (const std::string cmd : {"suite .", "sweep s.yaml --param seed=1,2", "reproduce"}) {
    const auto r = Mmsim(cmd + " --jobs 1025");
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_THAT(r.err, HasSubstr("--jobs: Value 1025 not in range 1 to 1024")) << cmd;
  }
}

TEST_F(CountBoundsTest, SweepGridPoints) {
  Write("s.yaml", "name: s\nduration_s: 0.1\n");
  auto r = Mmsim("sweep s.yaml --param seed=" + List(101) + " --param duration_s=" + List(100) +
                 " --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--param: the grid has 101 x 100 = 1.01e+04 points; expected at "
                               "most 10000 (one run each)"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // Twenty parameters of ten values: 1e20 points, refused at once (not built first).
  std::string many;
  for (int i = 0; i < 20; ++i) many += " --param seed=" + List(10, 10 * i);
  r = Mmsim("sweep s.yaml" + many + " --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("= 1e+20 points; expected at most 10000"));
  // 100 x 100 is at the bound: the grid is accepted, and the unknown key is what is refused.
  r = Mmsim("sweep s.yaml --param seed=" + List(100) + " --param controller.Qx=" + List(100) +
            " --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, Not(HasSubstr("points; expected")));
  EXPECT_THAT(r.err, HasSubstr("controller.Qx"));
}

TEST_F(CountBoundsTest, ReproduceSeeds) {
  fs::create_directories(dir_ / "empty");
  auto r = Mmsim("reproduce --scenarios empty --out out --seeds " + List(101));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--seeds: 101 seeds; expected at most 100"));
  r = Mmsim("reproduce --scenarios empty --out out --seeds 1,2,1");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--seeds: the seed 1 is given twice"));
  // 100 seeds pass; the empty folder is what is refused.
  r = Mmsim("reproduce --scenarios empty --out out --seeds " + List(100));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("empty: no *.yaml scenario files"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
