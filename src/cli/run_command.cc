// mmsim run: one scenario, an optional video, a summary on stdout.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "interrupt.h"
#include "job_pool.h"
#include "output_space.h"
#include "progress.h"
#include "run_dir.h"

namespace mm::cli {

namespace fs = std::filesystem;
using scenario::RunSummary;
using scenario::Scenario;

namespace {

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

}  // namespace

int RunCommand(const RunArgs& args) {
  const Scenario s = scenario::LoadScenarioFile(args.file, args.overrides);
  const bool video_on = !args.video.path.empty();
  if (video_on) {
    CheckVideoSupport();
    CheckCameraOrThrowUsage(args.video.camera, s);
  }
  // The video file is outside the run folder but on some disk too: counted with the run
  // (an upper bound when it is on another file system).
  CheckOutputSpace(s.name, RunBytesBound(s, video_on ? &args.video : nullptr), args.out_dir);
  RunDir dir(args.out_dir, s);
  scenario::RunOptions options;
  options.out_dir = dir.temp_dir();
  options.stop = StopFlag();

  ProgressLine line(args.progress && IsTerminal(stderr));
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
    video = std::make_unique<VideoObserver>(VideoInRunDir(args.video, dir));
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
    std::printf("Video: %s (%ld frames at %g fps, %dx%d, camera %s; rendering %.1f frames/s)\n",
                args.video.path.c_str(), video->frames(), args.video.fps, args.video.width,
                args.video.height, args.video.camera.c_str(), fps);
  }
  return kExitOk;
}

}  // namespace mm::cli
