// mmsim view under an Xvfb server the test starts itself (xvfb_server.h): scripted runs check
// the window's size, that a screenshot shows the robot, that pausing stops time, that a step
// is one control tick, that a viewed run's CSVs are `mmsim run`'s byte for byte, and that a
// paused window sleeps. Without a display the command exits 2 and writes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <Eigen/Core>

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

  // `command`'s stdout and stderr.
  std::string Shell(const std::string& command) const {
    const fs::path out = dir_ / "shell.txt";
    const int status = std::system((command + " >'" + out.string() + "' 2>&1").c_str());
    EXPECT_EQ(status, 0) << command;
    return ::mm::test::ReadFile(out.string());
  }

  static ::mm::test::XvfbServer* server_;
};

::mm::test::XvfbServer* ViewTest::server_ = nullptr;

// `mmsim study replay --view` writes the trial's scenario, then opens it in the viewer: without
// a display that is the viewer's own error.
TEST_F(ViewTest, AStudyTrialOpensInTheViewer) {
  const std::string study = (source_ / "scenarios/studies/fig11_shove_ensemble.yaml").string();
  const auto r = Mmsim("study replay '" + study + "' --trial 3 --out rp --view",
                       "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, AllOf(HasSubstr("DISPLAY"), HasSubstr("xvfb-run")));
  EXPECT_TRUE(fs::exists(dir_ / "rp/fig11_shove_ensemble_00003.yaml"));
}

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

namespace overlays {

using Pixel = const std::uint8_t*;
using Predicate = bool (*)(Pixel);

// The pixels that differ between `with` and `without` (an overlay on and off, the same state
// and camera) and have the overlay's colour in `with`: their count and centroid.
struct Found {
  int count = 0;
  double x = 0.0, y = 0.0;  ///< centroid, as a fraction of the width and height
};

Found Changed(const ::mm::test::RgbImage& with, const ::mm::test::RgbImage& without,
              Predicate colour) {
  Found f;
  for (int y = 0; y < with.height; ++y) {
    for (int x = 0; x < with.width; ++x) {
      const Pixel p = with.at(x, y), q = without.at(x, y);
      const int diff = std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]);
      if (diff < 60 || !colour(p)) continue;
      ++f.count;
      f.x += x;
      f.y += y;
    }
  }
  if (f.count > 0) {
    f.x /= f.count * static_cast<double>(with.width);
    f.y /= f.count * static_cast<double>(with.height);
  }
  return f;
}

// The colours of src/view/scene_layers.cc and src/sim/renderer.cc as llvmpipe shades them.
bool Violet(Pixel p) { return p[2] >= 200 && p[0] >= 100 && p[0] <= 190 && p[1] <= 130; }
bool Yellow(Pixel p) { return p[0] >= 200 && p[1] >= 190 && p[2] <= 60; }
bool Lime(Pixel p) { return p[1] >= 200 && p[0] >= 70 && p[0] <= 170 && p[2] <= 60; }
bool Teal(Pixel p) { return p[0] <= 40 && p[1] >= 100 && p[2] >= 80 && p[1] >= p[2]; }
bool Orange(Pixel p) { return p[0] >= 200 && p[1] >= 100 && p[1] <= 180 && p[2] <= 80; }
bool Red(Pixel p) { return p[0] >= 120 && p[1] <= 70 && p[2] <= 70; }
bool Magenta(Pixel p) { return p[0] >= 180 && p[1] <= 80 && p[2] >= 150; }
bool Cyan(Pixel p) { return p[0] <= 60 && p[1] >= 170 && p[2] >= 190; }
bool PlotBlue(Pixel p) { return p[0] <= 80 && p[1] >= 80 && p[1] <= 150 && p[2] >= 200; }

}  // namespace overlays

// Each overlay, toggled by its script name (as by its key) at one paused moment, adds its own
// colour where it belongs; switching it off again takes it away.
TEST_F(ViewTest, EachOverlayShowsItsColourWhereExpected) {
  using namespace overlays;
  const auto r = View(
      "4 pause\n4 screenshot base.png\n"
      "4 overlay footprint\n4 screenshot footprint.png\n4 overlay footprint\n"
      "4 overlay manipulability\n4 screenshot manip.png\n4 overlay manipulability\n"
      "4 overlay paths\n4 screenshot nopaths.png\n4 overlay paths\n"
      "4 overlay lidar\n4 screenshot nolidar.png\n4 overlay lidar\n"
      "4 overlay plots\n4 screenshot plots.png\n4 overlay plots\n"
      "4 screenshot again.png\n4 quit\n",
      "--size 960x540 --speed max");
  ASSERT_EQ(r.code, 0) << r.err;
  auto read = [&](const char* name) {
    auto image = ::mm::test::ReadPng((dir_ / name).string());
    EXPECT_EQ(image.error, "") << name;
    return image;
  };
  const auto base = read("base.png");
  ASSERT_EQ(base.width, 960);
  // The footprint's d_i ring (violet, 1.5 m across) and d_s ring (yellow) around the base,
  // which the follow camera has below the image's centre.
  const auto footprint = read("footprint.png");
  const Found violet = Changed(footprint, base, Violet);
  EXPECT_GT(violet.count, 1000);
  EXPECT_GT(violet.y, 0.5);
  EXPECT_GT(Changed(footprint, base, Yellow).count, 200);
  // The manipulability bar (teal) above the EE: in the upper half, right of the centre.
  const Found teal = Changed(read("manip.png"), base, Teal);
  EXPECT_GT(teal.count, 100);
  EXPECT_LT(teal.y, 0.6);
  EXPECT_GT(teal.x, 0.5);
  // The desired path (orange) and the lidar returns (red) go when switched off.
  EXPECT_GT(Changed(base, read("nopaths.png"), Orange).count, 300);
  const Found red = Changed(base, read("nolidar.png"), Red);
  EXPECT_GT(red.count, 50);
  EXPECT_GT(red.y, 0.5);
  // The plots in the right-hand quarter, with the EE error's blue line.
  const auto plots = read("plots.png");
  const Found plot_line = Changed(plots, base, PlotBlue);
  EXPECT_GT(plot_line.count, 100);
  EXPECT_GT(plot_line.x, 0.75);
  EXPECT_LT(plot_line.y, 0.25);
  // Off again: the picture it started from.
  EXPECT_EQ(read("again.png").rgb, base.rgb);
}

// From above, at the first gate: the damper rows (lime) between the footprint and the posts.
TEST_F(ViewTest, DamperOverlayShowsTheActiveRows) {
  using namespace overlays;
  const auto r = View("4 pause\n4 screenshot base.png\n4 overlay dampers\n4 screenshot d.png\n"
                      "4 quit\n",
                      "--size 960x540 --speed max --camera top");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto base = ::mm::test::ReadPng((dir_ / "base.png").string());
  const auto dampers = ::mm::test::ReadPng((dir_ / "d.png").string());
  ASSERT_EQ(dampers.error, "");
  EXPECT_GT(Changed(dampers, base, Lime).count, 20);
}

// Pushing the barrel: the measured force's arrow (magenta) is drawn where the camera sees it,
// not inside the tool or the barrel.
TEST_F(ViewTest, ForceArrowIsVisibleWhilePushing) {
  using namespace overlays;
  const std::string script =
      Write("script.txt", "6 pause\n6 screenshot f.png\n6 overlay forces\n6 screenshot n.png\n6 quit\n");
  const auto r = Mmsim("view '" + (source_ / "scenarios/paper/fig11_pushing.yaml").string() +
                           "' --script '" + script + "' --exit-after 120 --size 960x540 --speed max",
                       server_->shell_env());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto with = ::mm::test::ReadPng((dir_ / "f.png").string());
  const auto without = ::mm::test::ReadPng((dir_ / "n.png").string());
  ASSERT_EQ(with.error, "");
  const Found magenta = Changed(with, without, Magenta);
  EXPECT_GT(magenta.count, 100);
  EXPECT_GT(magenta.x, 0.5);  // at the EE, right of the base
}

// A post crossing in front of the robot: its tracked velocity (cyan) is drawn.
TEST_F(ViewTest, MemoryOverlayShowsTrackedVelocities) {
  using namespace overlays;
  const std::string script =
      Write("script.txt", "8 pause\n8 screenshot m.png\n8 overlay memory\n8 screenshot n.png\n8 quit\n");
  const auto r = Mmsim("view '" + (source_ / "scenarios/moving/crossing.yaml").string() +
                           "' --script '" + script +
                           "' --exit-after 120 --size 960x540 --speed max --camera top",
                       server_->shell_env());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto with = ::mm::test::ReadPng((dir_ / "m.png").string());
  const auto without = ::mm::test::ReadPng((dir_ / "n.png").string());
  ASSERT_EQ(with.error, "");
  EXPECT_GT(Changed(with, without, Cyan).count, 20);
}

// A scripted drag of the EE target: the run follows the dragged point through the
// pose-tracking law (dampers and limits acting) until its error to it is below 5 mm; the EE
// has moved there from where it was; the dragged run is not saved.
TEST_F(ViewTest, DraggingTheTargetMovesTheEeThere) {
  const auto r = View("1 report\n1 drag -0.9 0.3 0.9 over 1\n8 report\nend quit\n",
                      "--speed max --out out");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::regex re("ee=(-?[0-9.]+),(-?[0-9.]+),(-?[0-9.]+) target_err_mm=(-?[0-9.]+)");
  std::vector<Eigen::Vector3d> ee;
  std::vector<double> err;
  for (std::sregex_iterator it(r.out.begin(), r.out.end(), re), end; it != end; ++it) {
    ee.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]));
    err.push_back(std::stod((*it)[4]));
  }
  ASSERT_EQ(ee.size(), 2u) << r.out;
  EXPECT_LT(err[0], 0.0);  // before the drag: no target
  EXPECT_GE(err[1], 0.0);
  EXPECT_LT(err[1], 5.0) << r.out;
  EXPECT_LT((ee[1] - Eigen::Vector3d(-0.9, 0.3, 0.9)).norm(), 0.005);
  EXPECT_GT((ee[1] - ee[0]).norm(), 0.3);
  EXPECT_THAT(r.out, HasSubstr("teleoperated"));
  // It ran to its end, and its folder was not committed.
  EXPECT_FALSE(fs::exists(dir_ / "out" / "fig8_slalom" / "metrics.csv"));
}

// --record: the window's pictures on the wall clock, 30 frames a second, at the window's
// size; a paused second is a second of still frames.
TEST_F(ViewTest, RecordWritesWhatTheWindowShows) {
  ASSERT_TRUE(Have("ffmpeg") && Have("ffprobe")) << "needs ffmpeg (tools/setup.sh installs it)";
  const auto r = View("0 wait 1\n0 screenshot a.png\n0 quit\n",
                      "--paused --size 640x360 --record rec.mp4");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("view: recorded"));
  ASSERT_TRUE(fs::exists(dir_ / "rec.mp4"));
  const auto probe = Shell("ffprobe -v error -count_frames -show_entries "
                           "stream=width,height,nb_read_frames -of csv '" +
                           (dir_ / "rec.mp4").string() + "'");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(probe, m, std::regex("stream,640,360,([0-9]+)"))) << probe;
  EXPECT_GE(std::stoi(m[1]), 25);  // at least the paused second
  EXPECT_LE(std::stoi(m[1]), 30 * 60);
  // The first frame (decoded) looks like the screenshot: x264 is lossy, so on average.
  const std::string raw = (dir_ / "frame.rgb").string();
  Shell("ffmpeg -v error -i '" + (dir_ / "rec.mp4").string() +
        "' -frames:v 1 -f rawvideo -pix_fmt rgb24 '" + raw + "'");
  const std::string frame = ::mm::test::ReadFile(raw);
  const auto shot = ::mm::test::ReadPng((dir_ / "a.png").string());
  ASSERT_EQ(frame.size(), shot.rgb.size());
  double diff = 0.0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    diff += std::abs(static_cast<int>(static_cast<std::uint8_t>(frame[i])) - shot.rgb[i]);
  }
  EXPECT_LT(diff / frame.size(), 6.0);
}

// outputs.states: true writes states.bin with the run; --replay plays it without simulating:
// seeking to t shows the picture the live run showed at t, pixel for pixel, at the same camera
// (the trails, which the live window grows once a frame, switched off in both).
TEST_F(ViewTest, ReplaySeeksToTheLiveRunsPictureAtT) {
  const auto live = View("3 pause\n3 overlay paths\n3 screenshot live.png\n3 overlay paths\n"
                         "3 speed max\n3 resume\nend quit\n",
                         "--size 640x360 --out out --set outputs.states=true");
  ASSERT_EQ(live.code, 0) << live.err;
  const fs::path run = dir_ / "out" / "fig8_slalom";
  ASSERT_TRUE(fs::exists(run / "states.bin")) << live.out;
  const std::string script =
      Write("replay.txt", "0 pause\n0 seek 3\n0 overlay paths\n0 screenshot replay.png\n"
                          "0 seek 1\n0 screenshot early.png\n0 quit\n");
  const auto replay = Mmsim("view --replay '" + run.string() + "' --script '" + script +
                                "' --size 640x360 --exit-after 60",
                            server_->shell_env());
  ASSERT_EQ(replay.code, 0) << replay.err;
  const auto a = ::mm::test::ReadPng((dir_ / "live.png").string());
  const auto b = ::mm::test::ReadPng((dir_ / "replay.png").string());
  const auto early = ::mm::test::ReadPng((dir_ / "early.png").string());
  ASSERT_EQ(a.error, "");
  ASSERT_EQ(b.error, "");
  ASSERT_EQ(early.error, "");
  long differ = 0;
  for (std::size_t i = 0; i < a.rgb.size() && i < b.rgb.size(); ++i) differ += a.rgb[i] != b.rgb[i];
  EXPECT_EQ(differ, 0) << "of " << a.rgb.size() << " bytes";
  EXPECT_EQ(a.rgb.size(), b.rgb.size());
  EXPECT_NE(early.rgb, b.rgb);  // seeking moves: t = 1 is another picture
}

TEST_F(ViewTest, ReplayWithoutAStateRecordExits2NamingIt) {
  const auto run = View("end quit\n", "--speed max --out out --set duration_s=0.5");
  ASSERT_EQ(run.code, 0) << run.err;
  const auto r = Mmsim("view --replay '" + (dir_ / "out" / "fig8_slalom").string() + "'",
                       server_->shell_env());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, AllOf(HasSubstr("states.bin"), HasSubstr("outputs.states: true")));
}

}  // namespace
