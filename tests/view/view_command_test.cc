// mmsim view under an Xvfb server the test starts itself (xvfb_server.h): scripted runs check
// the window's size, that a screenshot shows the robot, that pausing stops time, that a step
// is one control tick, that a viewed run's CSVs are `mmsim run`'s byte for byte, and that a
// paused window sleeps. Without a display the command exits 2 and writes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "common/files.h"
#include "common/mmsim_process.h"
#include "view/png_reader.h"
#include "view/xvfb_server.h"

namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

class ViewTest : public ::mm::test::MmsimProcessTest {
 protected:
  static void SetUpTestSuite() { server_ = new ::mm::test::XvfbServer(); }
  static void TearDownTestSuite() {
    delete server_;  // stops Xvfb by its pid, whatever the tests did
    server_ = nullptr;
  }
  void SetUp() override {
    MmsimProcessTest::SetUp();
    ASSERT_TRUE(server_->running()) << server_->error();
  }

  std::string Slalom() const { return (source_ / "scenarios/paper/fig8_slalom.yaml").string(); }

  // `mmsim view` of the slalom with `script` (and more flags), on the test's display.
  ::mm::test::ProcessResult View(const std::string& script, const std::string& flags = "") {
    const std::string path = Write("script.txt", script);
    return Mmsim("view '" + Slalom() + "' --script '" + path + "' --exit-after 120 " + flags,
                 server_->shell_env());
  }

  // The "view: t=... tick=N ..." lines' tick numbers, in order.
  static std::vector<long> Ticks(const std::string& out) {
    std::vector<long> ticks;
    const std::regex re("view: t=[0-9.]+ tick=([0-9]+) ");
    for (std::sregex_iterator it(out.begin(), out.end(), re), end; it != end; ++it) {
      ticks.push_back(std::stol((*it)[1]));
    }
    return ticks;
  }

  static ::mm::test::XvfbServer* server_;
};

::mm::test::XvfbServer* ViewTest::server_ = nullptr;

TEST_F(ViewTest, NoDisplayExits2NamingDisplayAndWritingNothing) {
  const auto r = Mmsim("view '" + Slalom() + "' --out out", "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, AllOf(HasSubstr("DISPLAY"), HasSubstr("mmsim run"), HasSubstr("--video"),
                           HasSubstr("xvfb-run")));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(ViewTest, WindowOpensAtTheAskedSize) {
  const auto r = View("0 report\n0 screenshot a.png\n0 quit\n", "--size 640x360");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("window=640x360"));
  const auto image = ::mm::test::ReadPng((dir_ / "a.png").string());
  ASSERT_EQ(image.error, "");
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 360);
}

// The follow camera looks at the base from behind and above, so the Ridgeback's yellow body
// is below the image's centre; the floor at the image's bottom corners is grey. A window that
// showed nothing, or only the floor, has no yellow there.
TEST_F(ViewTest, ScreenshotShowsTheRobot) {
  const auto r = View("0.1 screenshot a.png\n0.1 quit\n", "--size 960x540");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto image = ::mm::test::ReadPng((dir_ / "a.png").string());
  ASSERT_EQ(image.error, "");
  auto yellow_share = [&](int x0, int y0, int x1, int y1) {
    int yellow = 0, all = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x, ++all) {
        const std::uint8_t* p = image.at(x, y);
        if (p[0] > 120 && p[1] > 90 && p[2] < 70 && p[1] > 0.65 * p[0]) ++yellow;
      }
    }
    return static_cast<double>(yellow) / all;
  };
  const int w = image.width, h = image.height;
  EXPECT_GT(yellow_share(w * 2 / 5, h * 3 / 5, w * 3 / 5, h * 3 / 4), 0.3)
      << "no robot base below the image centre";
  EXPECT_LT(yellow_share(0, h * 9 / 10, w / 10, h), 0.01) << "the floor is not grey";
  EXPECT_LT(yellow_share(w * 9 / 10, h * 9 / 10, w, h), 0.01) << "the floor is not grey";
}

TEST_F(ViewTest, PausingStopsTime) {
  const auto r = View("0.5 pause\n0.5 report\n0.5 wait 0.5\n0.5 report\n0.5 quit\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto ticks = Ticks(r.out);
  ASSERT_EQ(ticks.size(), 2u) << r.out;
  EXPECT_EQ(ticks[0], 63) << "the first tick at or past t = 0.5 s (8 ms ticks)";
  EXPECT_EQ(ticks[1], ticks[0]) << r.out;
  EXPECT_THAT(r.out, HasSubstr("paused"));
}

TEST_F(ViewTest, AStepIsOneControlTick) {
  const auto r =
      View("0.5 pause\n0.5 report\n0.5 step 1\n0.5 report\n0.5 step 3\n0.5 report\n0.5 quit\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto ticks = Ticks(r.out);
  ASSERT_EQ(ticks.size(), 3u) << r.out;
  EXPECT_EQ(ticks[1], ticks[0] + 1);
  EXPECT_EQ(ticks[2], ticks[0] + 4);
}

TEST_F(ViewTest, RealTimeByDefault) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = View("1 report\n1 quit\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(Ticks(r.out), std::vector<long>{125});
  EXPECT_GE(wall, 0.95) << "1 s simulated at x1 took less than 1 s of wall time";
}

TEST_F(ViewTest, ViewedRunWritesWhatRunWrites) {
  const std::string set = " --set duration_s=4";
  const auto viewed = View("end quit\n", "--speed max --out viewed" + set);
  ASSERT_EQ(viewed.code, 0) << viewed.err;
  EXPECT_THAT(viewed.out, HasSubstr("outputs: viewed/fig8_slalom/"));
  const auto run = Mmsim("run '" + Slalom() + "' --no-progress --out ran" + set);
  ASSERT_EQ(run.code, 0) << run.err;
  for (const char* file : {"metrics.csv", "timeseries.csv", "scenario.yaml"}) {
    const std::string a = ::mm::test::ReadFile(dir_ / "viewed/fig8_slalom" / file);
    const std::string b = ::mm::test::ReadFile(dir_ / "ran/fig8_slalom" / file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == b) << file << " differs between mmsim view and mmsim run";
  }
}

TEST_F(ViewTest, ClosedBeforeTheEndWritesNothing) {
  const auto r = View("0.2 quit\n", "--out out");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("nothing written"));
  EXPECT_FALSE(fs::exists(dir_ / "out/fig8_slalom"));
}

TEST_F(ViewTest, BadScriptExits2NamingTheLine) {
  const auto r = View("0 pause\n1 jump\n");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, AllOf(HasSubstr("script.txt:2:"), HasSubstr("'jump'")));
}

// F5 (a script's reload) reads the file again: an edit restarts the run with it; a broken
// edit keeps the old run going and shows the error.
TEST_F(ViewTest, ReloadPicksUpAnEditAndABrokenEditKeepsTheOldRun) {
  const std::string original = ::mm::test::ReadFile(Slalom());
  ASSERT_NE(original.find("duration_s: 17\n"), std::string::npos);
  auto edited = [&](const std::string& line) {
    std::string text = original;
    text.replace(text.find("duration_s: 17\n"), 15, line + "\n");
    return text;
  };
  const std::string file = Write("slalom.yaml", original);
  const std::string script = Write("script.txt",
                                   "0.2 pause\n0.2 report\n0.2 wait 3\n0.2 reload\n0.2 report\n"
                                   "0.2 wait 3\n0.2 reload\n0.2 report\n0.2 quit\n");
  auto child = Start({"view", file, "--script", script, "--exit-after", "60"}, server_->env());
  ASSERT_TRUE(child->started());
  auto reports = [&] { return Ticks(child->Out()).size(); };
  ASSERT_TRUE(::mm::test::WaitFor([&] { return reports() >= 1 || child->Exited(); }, 60.0));
  Write("slalom.yaml", edited("duration_s: 7"));
  ASSERT_TRUE(::mm::test::WaitFor([&] { return reports() >= 2 || child->Exited(); }, 60.0));
  Write("slalom.yaml", edited("duration_s: [7"));
  ASSERT_TRUE(child->Wait(60.0));
  EXPECT_EQ(child->code(), 0) << child->Err();
  const std::vector<std::string> lines = ::mm::test::SplitLines(child->Out());
  ASSERT_EQ(Ticks(child->Out()).size(), 3u) << child->Out();
  EXPECT_THAT(lines[0], AllOf(HasSubstr("tick=25 "), HasSubstr("duration=17 ")));
  EXPECT_THAT(lines[1], AllOf(HasSubstr("tick=0 "), HasSubstr("duration=7 "), HasSubstr("reloaded")));
  EXPECT_THAT(lines[2], AllOf(HasSubstr("tick=0 "), HasSubstr("duration=7 "),
                              HasSubstr("reload failed"), HasSubstr("slalom.yaml")));
  EXPECT_THAT(child->Err(), HasSubstr("the old run goes on"));
}

// CPU time of a process (user + system, s) from /proc/PID/stat.
double CpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  if (close == std::string::npos) return -1.0;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  double utime = 0, stime = 0;
  for (int i = 3; fields >> field; ++i) {  // field 3 is the state
    if (i == 14) utime = std::stod(field);
    if (i == 15) {
      stime = std::stod(field);
      break;
    }
  }
  return (utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

TEST_F(ViewTest, APausedWindowSleeps) {
  // The report comes once the first frame is up: the start-up's CPU is not counted.
  const std::string script = Write("script.txt", "0 report\n");
  auto child = Start({"view", Slalom(), "--paused", "--script", script, "--exit-after", "8"},
                     server_->env());
  ASSERT_TRUE(child->started());
  ASSERT_TRUE(::mm::test::WaitFor([&] { return child->Out().find("view: t=") != std::string::npos ||
                                               child->Exited(); }, 60.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double cpu0 = CpuSeconds(child->pid());
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(3000));
  const double cpu1 = CpuSeconds(child->pid());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_FALSE(child->Exited()) << "exit " << child->code() << " signal " << child->term_signal()
                                << ": " << child->Err() << child->Out();
  ASSERT_GE(cpu0, 0.0);
  EXPECT_LT((cpu1 - cpu0) / wall, 0.05) << "a paused window used " << (cpu1 - cpu0) << " s of CPU in "
                                        << wall << " s";
  ASSERT_TRUE(child->Wait(30.0));
  EXPECT_EQ(child->code(), 0) << child->Err();
}

}  // namespace
