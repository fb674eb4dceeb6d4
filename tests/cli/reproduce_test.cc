// mmsim reproduce on a shortened suite, and mmsim run --video: the report's tables are filled
// from the runs' metrics.csv files, figure sections follow the scenarios that exist, and a
// video changes nothing in the CSVs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/mmsim_process.h"

namespace {

namespace fs = std::filesystem;
using ::mm::test::ReadFile;
using ::testing::HasSubstr;
using ::testing::Not;

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, sep);) out.push_back(item);
  return out;
}

std::string Trim(std::string s) {
  while (!s.empty() && s.front() == ' ') s.erase(s.begin());
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

// metrics.csv: a header row and one value row.
std::map<std::string, double> ReadMetrics(const fs::path& path) {
  const std::vector<std::string> lines = Split(ReadFile(path), '\n');
  std::map<std::string, double> out;
  if (lines.size() < 2) return out;
  const auto names = Split(lines[0], ','), values = Split(lines[1], ',');
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
    out[names[i]] = std::stod(values[i]);
  }
  return out;
}

// The cells of the markdown table row that starts with "| <first> |".
std::vector<std::string> Row(const std::string& text, const std::string& section,
                             const std::string& first) {
  const auto start = text.find(section);
  if (start == std::string::npos) return {};
  for (const std::string& line : Split(text.substr(start), '\n')) {
    if (line.rfind("| " + first + " |", 0) == 0) {
      std::vector<std::string> cells;
      for (const std::string& c : Split(line.substr(1), '|')) cells.push_back(Trim(c));
      return cells;
    }
  }
  return {};
}

using Result = ::mm::test::ProcessResult;
using CliTest = ::mm::test::MmsimProcessTest;

TEST_F(CliTest, ReproduceFillsTheReportFromTheRuns) {
  // The paper's Table scenarios, and one stand-in figure scenario (Fig. 8) of our own.
  const fs::path scen = dir_ / "scenarios";
  fs::create_directories(scen);
  fs::copy(source_ / "scenarios/paper/table1", scen / "table1", fs::copy_options::recursive);
  fs::copy(source_ / "scenarios/paper/table2", scen / "table2", fs::copy_options::recursive);
  fs::copy(source_ / "scenarios/paper/reproduce.yaml", scen / "reproduce.yaml");  // the plan
  std::ofstream(scen / "fig8_test_line.yaml")
      << "name: fig8_test_line\ntask: {mode: pose, trajectory: {type: line}}\n";

  const Result r = Mmsim(
      "reproduce --scenarios scenarios --out out --seeds 1,2 --jobs 2 --set duration_s=0.5 "
      "--no-progress");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("Report: out/report.md"));
  const fs::path out = dir_ / "out";
  ASSERT_TRUE(fs::exists(out / "runs.csv"));
  const std::string report = ReadFile(out / "report.md");
  ASSERT_FALSE(report.empty());

  // Table I: every cell of ours is the mean of the seeds' metrics.csv, as printed.
  auto mean = [&](const std::string& name, const std::string& key) {
    return 0.5 * (ReadMetrics(out / "seed1" / name / "metrics.csv").at(key) +
                  ReadMetrics(out / "seed2" / name / "metrics.csv").at(key));
  };
  auto expect_cell = [](const std::string& cell, double value, int digits) {
    ASSERT_FALSE(cell.empty());
    EXPECT_NEAR(std::stod(cell), value, 0.5 * std::pow(10.0, -digits) + 1e-12) << cell;
  };
  for (const std::string t : {"line", "sine", "figure8", "square", "ellipse", "spiral"}) {
    SCOPED_TRACE(t);
    const auto row = Row(report, "## Table I", t);
    ASSERT_EQ(row.size(), 9u);
    expect_cell(row[1], mean(t + "_position", "rms_pos_err_mm"), 2);
    expect_cell(row[3], mean(t + "_position", "rms_ori_err_rad"), 3);
    expect_cell(row[5], mean(t + "_pose", "rms_pos_err_mm"), 2);
    expect_cell(row[7], mean(t + "_pose", "rms_ori_err_rad"), 5);
  }
  EXPECT_EQ(Row(report, "## Table I", "line")[2], "1.91");  // the paper's number beside ours
  const auto t2 = Row(report, "## Table II", "ellipse");
  ASSERT_EQ(t2.size(), 7u);
  expect_cell(t2[1], mean("ellipse_position", "mean_effort"), 3);
  expect_cell(t2[3], mean("ellipse_arm_only", "mean_effort"), 3);
  expect_cell(t2[5], mean("ellipse_base_only", "mean_effort"), 3);
  EXPECT_EQ(t2[2], "0.039");

  // Figure sections: present when a fig<N> scenario exists, a note when not.
  EXPECT_THAT(report, HasSubstr("### Fig. 8:"));
  EXPECT_THAT(report, HasSubstr("`fig8_test_line`"));
  const auto fig8 = Row(report, "### Fig. 8:", "rms_pos_err_mm");
  ASSERT_EQ(fig8.size(), 2u);
  const double fig8_err =
      ReadMetrics(out / "figures" / "fig8_test_line" / "metrics.csv").at("rms_pos_err_mm");
  EXPECT_NEAR(std::stod(fig8[1]), fig8_err, 5e-4 * std::abs(fig8_err) + 1e-9);
  for (const std::string n : {"6", "7", "9", "10", "11"}) {
    EXPECT_THAT(report, HasSubstr("Not reproduced yet: no `fig" + n + "*` scenario"));
  }
  EXPECT_THAT(report, HasSubstr("run time"));
  EXPECT_THAT(report, HasSubstr("Machine:"));
  if (std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") == 0) {
    EXPECT_TRUE(fs::exists(out / "plots" / "fig5_paths.png"));
    EXPECT_TRUE(fs::exists(out / "plots" / "fig8_slalom.png"));
  }
}

// The fault runs: each file of the fault folder (here the default, "faults" beside the
// scenarios folder, with the real plan) as it is and with faults=[], in runs.csv as group
// faults, and one row per file in the report's Faults section; --no-faults leaves them out.
TEST_F(CliTest, ReproduceRunsEachFaultFileAndItsFaultFreeTwin) {
  const fs::path scen = dir_ / "scenarios", faults = dir_ / "faults";
  fs::create_directories(scen);
  fs::create_directories(faults);
  fs::copy(source_ / "scenarios/paper/reproduce.yaml", scen / "reproduce.yaml");
  fs::copy(source_ / "scenarios/faults/reproduce.yaml", faults / "reproduce.yaml");
  std::ofstream(scen / "fig8_test_line.yaml")
      << "name: fig8_test_line\ntask: {mode: pose, trajectory: {type: line}}\n";
  std::ofstream(faults / "drop.yaml")
      << "name: drop\ntask: {trajectory: {type: line}}\n"
         "faults:\n  - {type: command_drop, t_s: 0.2, duration_s: 0.2, probability: 0.5}\n";
  std::ofstream(faults / "jitter.yaml")
      << "task: {trajectory: {type: line}}\n"
         "faults:\n  - {type: latency_jitter, t_s: 0.1, duration_s: 0.3, max_ticks: 4}\n"
         "  - {type: encoder_freeze, t_s: 0.3, duration_s: 0.1, joint: 2}\n";

  const Result r = Mmsim(
      "reproduce --scenarios scenarios --out out --jobs 2 --set duration_s=2.6 --no-progress");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("5 runs: 5 ok"));
  const fs::path out = dir_ / "out";
  std::map<std::string, std::string> fault_rows;  // name -> the row
  for (const std::string& line : Split(ReadFile(out / "runs.csv"), '\n')) {
    if (line.find(",faults,") != std::string::npos) {
      std::string name = Split(line, ',')[0];  // quoted
      fault_rows[name.substr(1, name.size() - 2)] = line;
    }
  }
  ASSERT_EQ(fault_rows.size(), 4u);
  for (const std::string name : {"drop", "drop_fault_free", "jitter", "jitter_fault_free"}) {
    SCOPED_TRACE(name);
    ASSERT_EQ(fault_rows.count(name), 1u);
    EXPECT_THAT(fault_rows[name], HasSubstr(",\"faults/" + name + "\",ok,"));
  }
  // The twin is the same file without its faults: no fault metrics.
  EXPECT_EQ(ReadMetrics(out / "faults/drop/metrics.csv").count("fault_detect_s"), 1u);
  EXPECT_EQ(ReadMetrics(out / "faults/drop_fault_free/metrics.csv").count("fault_detect_s"), 0u);

  const std::string report = ReadFile(out / "report.md");
  ASSERT_THAT(report, HasSubstr("## Faults"));
  EXPECT_LT(report.find("## Figures"), report.find("## Faults"));
  for (const std::string stem : {"drop", "jitter"}) {
    SCOPED_TRACE(stem);
    const auto row = Row(report, "## Faults", "`" + stem + "`");
    ASSERT_EQ(row.size(), 12u);
    // RMS pos.: the fault run's and the twin's metrics.csv, as printed (4 significant digits).
    const auto rms = Split(row[9], '/');
    ASSERT_EQ(rms.size(), 2u);
    for (int k = 0; k < 2; ++k) {
      const std::string run = stem + (k == 0 ? "" : "_fault_free");
      const double v = ReadMetrics(out / "faults" / run / "metrics.csv").at("rms_pos_err_mm");
      EXPECT_NEAR(std::stod(Trim(rms[k])), v, 5e-4 * std::abs(v) + 1e-9) << run;
    }
    // Post-fault RMS (from 2 s after the last fault's end, 0.4 s): the fault run's metric,
    // and the twin's over the same window, from its timeseries.
    const auto post = Split(row[11], '/');
    ASSERT_EQ(post.size(), 2u);
    const double v = ReadMetrics(out / "faults" / stem / "metrics.csv").at("post_fault_pos_rms_mm");
    EXPECT_NEAR(std::stod(Trim(post[0])), v, 5e-4 * std::abs(v) + 1e-9);
    EXPECT_GT(std::stod(Trim(post[1])), 0.0) << row[11];
  }
  EXPECT_THAT(Row(report, "## Faults", "`jitter`")[1], "latency_jitter, encoder_freeze");
  std::string section = report.substr(report.find("## Faults"));
  section = section.substr(0, section.find("\n## "));
  int rows = 0;
  for (const std::string& line : Split(section, '\n')) rows += line.rfind("| `", 0) == 0;
  EXPECT_EQ(rows, 2) << section;

  const Result none = Mmsim(
      "reproduce --scenarios scenarios --out none --no-faults --set duration_s=0.2 --no-progress");
  ASSERT_EQ(none.code, 0) << none.out << none.err;
  EXPECT_THAT(ReadFile(dir_ / "none/runs.csv"), Not(HasSubstr(",faults,")));
  EXPECT_THAT(ReadFile(dir_ / "none/report.md"), Not(HasSubstr("## Faults")));
}

TEST_F(CliTest, VideoDoesNotChangeTheCsvs) {
  ASSERT_TRUE(Have("ffmpeg") && Have("ffprobe"))
      << "ffmpeg/ffprobe not installed; run tools/setup.sh";
  const std::string scenario = (source_ / "scenarios/paper/table1/figure8_pose.yaml").string();
  Result r = Mmsim("run '" + scenario + "' --out plain --set duration_s=1 --no-progress");
  ASSERT_EQ(r.code, 0) << r.err;
  r = Mmsim("run '" + scenario +
            "' --out video --set duration_s=1 --no-progress --video v.mp4 --fps 20 --size 320x240 "
            "--camera fixed");
  ASSERT_EQ(r.code, 0) << r.err << "\nOUT:" << r.out;
  EXPECT_THAT(r.out, HasSubstr("Video: v.mp4 (20 frames at 20 fps, 320x240, high: shadows, 4x "
                               "anti-aliasing, camera fixed"));
  for (const char* file : {"timeseries.csv", "metrics.csv"}) {
    const std::string a = ReadFile(dir_ / "plain" / "figure8_pose" / file);
    const std::string b = ReadFile(dir_ / "video" / "figure8_pose" / file);
    EXPECT_FALSE(a.empty());
    EXPECT_TRUE(a == b) << file << " differs with --video";
  }
  // ffprobe: H.264, the size asked for, 1 s.
  const fs::path probe = dir_ / "probe.txt";
  std::system(("ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,width,height "
               "-show_entries format=duration -of default=nw=1 '" +
               (dir_ / "v.mp4").string() + "' > '" + probe.string() + "'")
                  .c_str());
  const std::string info = ReadFile(probe);
  EXPECT_THAT(info, HasSubstr("codec_name=h264"));
  EXPECT_THAT(info, HasSubstr("width=320"));
  EXPECT_THAT(info, HasSubstr("height=240"));
  const auto pos = info.find("duration=");
  ASSERT_NE(pos, std::string::npos) << info;
  EXPECT_NEAR(std::stod(info.substr(pos + 9)), 1.0, 0.05 + 1e-9);
}

TEST_F(CliTest, VideoErrors) {
  const std::string scenario = (source_ / "scenarios/paper/table1/line_pose.yaml").string();
  // No ffmpeg: a clear message before anything runs.
  Result r = Mmsim("run '" + scenario + "' --out o --set duration_s=0.1 --video v.mp4",
                   "PATH=/nonexistent");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("ffmpeg not found on PATH"));
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
  r = Mmsim("run '" + scenario + "' --video v.mp4 --size 1280by720");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--size 1280by720: expected WIDTHxHEIGHT"));
  r = Mmsim("run '" + scenario + "' --video v.mp4 --size 641x480");
  EXPECT_EQ(r.code, 2);
  // An unknown camera is a command-line mistake: exit 2 before the output folder is made.
  ASSERT_TRUE(Have("ffmpeg")) << "tools/setup.sh installs ffmpeg";
  r = Mmsim("run '" + scenario + "' --out o --set duration_s=0.1 --video v.mp4 --camera nope");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err,
              HasSubstr("--camera: camera 'nope' not found; available: [fixed, follow, top"));
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
  const fs::path suite = dir_ / "suite";
  fs::create_directories(suite);
  fs::copy(scenario, suite / "line_pose.yaml");
  r = Mmsim("suite suite --out s --set duration_s=0.1 --video --camera nope --no-progress");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--camera: camera 'nope' not found"));
  EXPECT_FALSE(fs::exists(dir_ / "s" / "line_pose" / "timeseries.csv"));
}

// --quality sets the renderer's look and the video's size; --size overrides the size only.
TEST_F(CliTest, VideoQualityLevels) {
  ASSERT_TRUE(Have("ffmpeg") && Have("ffprobe")) << "run tools/setup.sh";
  const std::string scenario = (source_ / "scenarios/paper/table1/line_pose.yaml").string();
  const std::string base =
      "run '" + scenario + "' --out o --set duration_s=0.4 --fps 5 --no-progress --camera fixed";
  struct Case {
    std::string flags, line, width;
  };
  const Case cases[] = {
      {"--quality draft", "640x480, draft: no shadows, no anti-aliasing", "640"},
      {"--quality standard", "960x540, standard: no shadows, no anti-aliasing", "960"},
      {"--quality high", "1280x720, high: shadows, 4x anti-aliasing", "1280"},
      {"", "1280x720, high: shadows, 4x anti-aliasing", "1280"},  // run's default
      {"--quality draft --size 320x240", "320x240, draft: no shadows, no anti-aliasing", "320"},
      {"--size 320x240 --quality high", "320x240, high: shadows, 4x anti-aliasing", "320"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string video = "q" + std::to_string(k++) + ".mp4";
    const Result r = Mmsim(base + " --video " + video + " " + c.flags);
    ASSERT_EQ(r.code, 0) << c.flags << ": " << r.err;
    EXPECT_THAT(r.out, HasSubstr("Video: " + video + " (2 frames at 5 fps, " + c.line))
        << c.flags;
    const fs::path probe = dir_ / "probe.txt";
    std::system(("ffprobe -v error -select_streams v:0 -show_entries stream=width -of "
                 "default=nw=1 '" +
                 (dir_ / video).string() + "' > '" + probe.string() + "'")
                    .c_str());
    EXPECT_THAT(ReadFile(probe), HasSubstr("width=" + c.width)) << c.flags;
  }
}

// suite (and reproduce, through the same pool) default to standard, and share the cores out:
// LP_NUM_THREADS and x264's threads per parallel video are on the first line.
TEST_F(CliTest, SuiteVideosDefaultToStandardAndShareTheCores) {
  ASSERT_TRUE(Have("ffmpeg")) << "run tools/setup.sh";
  const fs::path suite = dir_ / "suite";
  fs::create_directories(suite);
  fs::copy(source_ / "scenarios/paper/table1/line_pose.yaml", suite / "line_pose.yaml");
  fs::copy(source_ / "scenarios/paper/table1/line_position.yaml", suite / "line_position.yaml");
  const Result r =
      Mmsim("suite suite --out s --set duration_s=0.2 --fps 5 --video --jobs 2 --no-progress");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("on 2 threads into s/; videos 960x540, standard: no shadows, no "
                               "anti-aliasing; LP_NUM_THREADS="));
  EXPECT_THAT(r.out, HasSubstr("x264 thread"));
  EXPECT_TRUE(fs::exists(dir_ / "s/line_pose/video.mp4"));
  EXPECT_TRUE(fs::exists(dir_ / "s/line_position/video.mp4"));
}

TEST_F(CliTest, BadQualityNamesTheFlagAndTheChoices) {
  const std::string scenario = (source_ / "scenarios/paper/table1/line_pose.yaml").string();
  const fs::path suite = dir_ / "suite";
  fs::create_directories(suite);
  fs::copy(scenario, suite / "line_pose.yaml");
  for (const std::string& command :
       {"run '" + scenario + "' --out o --video v.mp4 --quality ultra",
        std::string("suite suite --out s --video --quality ultra --no-progress"),
        std::string("reproduce --out r --video --quality ultra --no-progress")}) {
    const Result r = Mmsim(command);
    EXPECT_EQ(r.code, 2) << command;
    EXPECT_THAT(r.err, HasSubstr("--quality ultra: expected one of draft, standard, high"))
        << command;
  }
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  EXPECT_FALSE(fs::exists(dir_ / "s"));
  EXPECT_FALSE(fs::exists(dir_ / "r"));
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
}

TEST_F(CliTest, ReproduceHelp) {
  const Result r = Mmsim("reproduce --help");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("--out"));
  EXPECT_THAT(r.out, HasSubstr("--video"));
  EXPECT_THAT(r.out, HasSubstr("--quality"));
  EXPECT_THAT(r.out, HasSubstr("--seeds"));
  EXPECT_THAT(r.out, HasSubstr("--scenarios"));
}

}  // namespace
