// mmsim run: one scenario, an optional video, a summary on stdout.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "common_flags.h"
#include "exit_codes.h"
#include "interrupt.h"
#include "output_space.h"
#include "progress.h"
#include "run_dir.h"
#include "video_flags.h"
#include "video_observer.h"
#include "wall_clock.h"

namespace mm::cli {

namespace fs = std::filesystem;
using scenario::RunSummary;
using scenario::Scenario;

namespace {

struct RunArgs {
  std::string file;
  std::string out_dir = "results";
  std::vector<std::string> overrides;  // --set key.path=value
  bool quiet = false;                  // no progress line (it is drawn on a terminal only)
  std::string video_path;              // non-empty: record an MP4 (--video)
  VideoFlags video_flags;
};

// The one-line summary and the metrics table of a finished run, on stdout.
void PrintSummary(const RunSummary& r) {
  std::printf(
      "%s: %.1f s simulated in %.2f s wall (%s real time), %ld ticks, status %s (%ld QP "
      "failures, %ld watchdog stops)\n",
      r.name.c_str(), r.sim_time_s, r.wall_time_s,
      RealTimeFactor(r.sim_time_s, r.wall_time_s).c_str(), r.ticks, r.status.c_str(), r.qp_failures,
      r.watchdog_stops);
  if (!r.metrics.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [name, value] : r.metrics) rows.push_back({name, FormatValue(value)});
    std::printf("\n%s\n", Table({"metric", "value"}, rows, "  ").c_str());
  }
  if (!r.out_dir.empty()) std::printf("Outputs: %s/\n", r.out_dir.c_str());
}

// The one line an interrupted run prints (stderr), e.g. "mmsim: interrupted by SIGTERM at
// t = 12.344 s of 100000 s in fig8_slalom; nothing written to results/fig8_slalom".
int ReportInterrupted(const Scenario& s, double t_s, const RunDir& dir) {
  std::fprintf(stderr,
               "mmsim: interrupted by %s at t = %.3f s of %g s in %s; nothing written to %s%s\n",
               StopSignalName(), t_s, s.duration_s, s.name.c_str(), dir.final_dir().c_str(),
               dir.had_previous() ? " (it still holds the earlier run)" : "");
  return InterruptExitCode();
}

// A video asked for inside the run's own folder (--video OUT/<name>/video.mp4) is written into
// the hidden folder being built, so that it moves into place with the run instead of being
// removed with the earlier run's folder.
VideoOptions VideoInRunDir(VideoOptions video, const RunDir& dir) {
  const fs::path rel = fs::absolute(video.path)
                           .lexically_normal()
                           .lexically_relative(fs::absolute(dir.final_dir()).lexically_normal());
  if (!rel.empty() && *rel.begin() != "..") video.path = (fs::path(dir.temp_dir()) / rel).string();
  return video;
}

int RunCommand(const RunArgs& args, const VideoOptions& video_options) {
  const Scenario s = scenario::LoadScenarioFile(args.file, args.overrides);
  const bool video_on = !video_options.path.empty();
  if (video_on) {
    CheckVideoSupport();
    CheckCameraOrThrowUsage(video_options.camera, s);
  }
  // The video file is outside the run folder but on some disk too: counted with the run
  // (an upper bound when it is on another file system).
  CheckOutputSpace(s.name, RunBytesBound(s, video_on ? &video_options : nullptr), args.out_dir);
  RunDir dir(args.out_dir, s);
  scenario::RunOptions options;
  options.out_dir = dir.temp_dir();
  options.stop = StopFlag();

  ProgressLine line(!args.quiet && IsTerminal(stderr));
  const auto start = Clock::now();
  double t_reached = 0.0;  // for the message when a run is interrupted by other means
  options.progress = [&](double t, double duration) {
    t_reached = t;
    if (!line.enabled()) return;
    const double wall = SecondsSince(start);
    line.Update(Format("%s  %.1f/%.1f s  [%.0f%%]  %s real time", s.name.c_str(), t, duration,
                       duration > 0 ? 100.0 * t / duration : 100.0,
                       RealTimeFactor(t, wall).c_str()));
  };
  std::unique_ptr<VideoObserver> video;
  if (video_on) {
    video = std::make_unique<VideoObserver>(VideoInRunDir(video_options, dir));
    options.observer = video.get();
  }
  RunSummary summary;
  try {
    summary = scenario::RunScenario(s, options);
  } catch (const scenario::RunInterrupted& e) {
    video.reset();  // ~VideoWriter stops ffmpeg and removes its temporary file
    line.Clear();
    return ReportInterrupted(s, e.t_s(), dir);  // ~RunDir removes the hidden folder
  } catch (const std::exception& e) {
    video.reset();
    line.Clear();
    // The signal reaches ffmpeg too (one process group), which then fails the video.
    if (Interrupted()) return ReportInterrupted(s, t_reached, dir);
    dir.CommitFailed(e.what());
    throw;
  }
  dir.Commit();
  summary.out_dir = dir.final_dir();
  line.Clear();
  PrintSummary(summary);
  if (video) {
    const double fps = video->render_seconds() > 0 ? video->frames() / video->render_seconds() : 0;
    std::printf(
        "Video: %s (%ld frames at %g fps, %dx%d, %s, camera %s; rendering %.1f frames/s)\n",
        video_options.path.c_str(), video->frames(), video_options.fps, video_options.width,
        video_options.height, DescribeLook(video_options).c_str(), video_options.camera.c_str(),
        fps);
  }
  return kExitOk;
}

}  // namespace

Subcommand RegisterRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Run one scenario file into OUT/<name>/");
  run->add_option("FILE", args->file, "Scenario YAML file")->required();
  run->add_option("--out,-o", args->out_dir, "Output folder; the run goes to OUT/<name>/")
      ->capture_default_str();
  AddSetOption(run, &args->overrides, "");
  AddNoProgressFlag(run, &args->quiet);
  run->add_option("--video", args->video_path,
                  "Also render the run off-screen (OSMesa) into this H.264 MP4 (needs ffmpeg); "
                  "the CSVs are the same with and without it");
  args->video_flags.Register(run, sim::RenderQuality::kHigh);
  return {run, [args] {
            VideoOptions video = args->video_flags.Options();  // checked even without --video
            video.path = args->video_path;
            return RunCommand(*args, video);
          }};
}

}  // namespace mm::cli
