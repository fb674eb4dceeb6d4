// MP4 encoding through an ffmpeg pipe: size and duration checked with ffprobe; errors.
#include "mm/sim/video.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace mm::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Runs a command and returns its stdout.
std::string Capture(const std::string& command) {
  std::string out;
  if (FILE* p = ::popen(command.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  return out;
}

class VideoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mm_video_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::vector<std::uint8_t> Frame(int w, int h, int k) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * w + x) * 3];
      p[0] = static_cast<std::uint8_t>(x + 4 * k);
      p[1] = static_cast<std::uint8_t>(y);
      p[2] = static_cast<std::uint8_t>(128);
    }
  }
  return rgb;
}

TEST_F(VideoTest, WritesAnMp4OfTheRightSizeAndDuration) {
  // tools/setup.sh installs ffmpeg (with ffprobe): its absence is a set-up failure.
  ASSERT_FALSE(FindExecutable("ffmpeg").empty() || FindExecutable("ffprobe").empty())
      << "ffmpeg/ffprobe not installed; run tools/setup.sh";
  VideoConfig config;
  config.path = (dir_ / "out.mp4").string();
  config.width = 320;
  config.height = 240;
  config.fps = 30;
  {
    VideoWriter video(config);
    for (int k = 0; k < 45; ++k) video.AddFrame(Frame(320, 240, k).data());
    EXPECT_FALSE(fs::exists(config.path));  // written under a temporary name until Close
    video.Close();
    EXPECT_EQ(video.frames(), 45);
  }
  ASSERT_TRUE(fs::exists(config.path));
  EXPECT_FALSE(fs::exists(config.path + ".tmp"));
  EXPECT_FALSE(fs::exists(config.path + ".ffmpeg.log"));
  const std::string info = Capture(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames,pix_fmt -show_entries format=duration "
      "-of default=noprint_wrappers=1 '" +
      config.path + "'");
  EXPECT_THAT(info, HasSubstr("codec_name=h264"));
  EXPECT_THAT(info, HasSubstr("width=320"));
  EXPECT_THAT(info, HasSubstr("height=240"));
  EXPECT_THAT(info, HasSubstr("pix_fmt=yuv420p"));
  EXPECT_THAT(info, HasSubstr("nb_read_frames=45"));
  const auto pos = info.find("duration=");
  ASSERT_NE(pos, std::string::npos) << info;
  EXPECT_NEAR(std::stod(info.substr(pos + 9)), 1.5, 1.0 / 30.0 + 1e-6);
}

TEST_F(VideoTest, AbandonedVideoLeavesNoFile) {
  ASSERT_FALSE(FindExecutable("ffmpeg").empty()) << "ffmpeg not installed; run tools/setup.sh";
  VideoConfig config;
  config.path = (dir_ / "out.mp4").string();
  config.width = 64;
  config.height = 48;
  {
    VideoWriter video(config);
    video.AddFrame(Frame(64, 48, 0).data());
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(VideoTest, MissingFfmpegIsAClearError) {
  VideoConfig config;
  config.path = (dir_ / "out.mp4").string();
  config.ffmpeg = "mm-no-such-ffmpeg";
  try {
    VideoWriter video(config);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("mm-no-such-ffmpeg not found on PATH; install it"));
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(VideoTest, AnEncoderThatStopsIsAnErrorNotACrash) {
  // `false` stands in for an ffmpeg that exits at once: writing to it must not raise SIGPIPE.
  VideoConfig config;
  config.path = (dir_ / "out.mp4").string();
  config.width = 64;
  config.height = 48;
  config.ffmpeg = "false";
  try {
    VideoWriter video(config);
    for (int k = 0; k < 2000; ++k) video.AddFrame(Frame(64, 48, k).data());
    video.Close();
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("ffmpeg"));
    EXPECT_THAT(e.what(), HasSubstr("out.mp4"));
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(VideoTest, AMissingFolderIsAClearError) {
  VideoConfig config;
  config.path = (dir_ / "no_such_dir" / "out.mp4").string();
  try {
    VideoWriter video(config);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot write " + config.path + ": no folder "));
  }
}

TEST_F(VideoTest, BadConfigsAreRejected) {
  VideoConfig config;
  config.path = (dir_ / "out.mp4").string();
  config.width = 321;
  EXPECT_THROW(VideoWriter{config}, std::invalid_argument);
  config.width = 320;
  config.fps = 0;
  EXPECT_THROW(VideoWriter{config}, std::invalid_argument);
  config.fps = 30;
  config.threads = 65;
  EXPECT_THROW(VideoWriter{config}, std::invalid_argument);
  config.threads = -1;
  EXPECT_THROW(VideoWriter{config}, std::invalid_argument);
  config.threads = 0;
  config.path = "";
  EXPECT_THROW(VideoWriter{config}, std::invalid_argument);
}

// x264 on one thread (as each of two parallel videos on two cores) makes the same kind of file.
TEST_F(VideoTest, OneEncoderThread) {
  ASSERT_FALSE(FindExecutable("ffmpeg").empty()) << "run tools/setup.sh";
  VideoConfig config;
  config.path = (dir_ / "one.mp4").string();
  config.width = 160;
  config.height = 120;
  config.threads = 1;
  {
    VideoWriter video(config);
    for (int k = 0; k < 10; ++k) video.AddFrame(Frame(160, 120, k).data());
    video.Close();
  }
  ASSERT_TRUE(fs::exists(config.path));
  EXPECT_GT(fs::file_size(config.path), 100u);
}

TEST(FindExecutableTest, SearchesPath) {
  EXPECT_FALSE(FindExecutable("sh").empty());
  EXPECT_EQ(FindExecutable("mm-no-such-program"), "");
  EXPECT_EQ(FindExecutable("/bin/sh"), "/bin/sh");
  EXPECT_EQ(FindExecutable(""), "");
}

}  // namespace
}  // namespace mm::sim
