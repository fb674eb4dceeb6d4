// mmsim run: one scenario, an optional video, a summary on stdout.
#include "commands.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "job_pool.h"
#include "progress.h"

namespace mm::cli {

namespace fs = std::filesystem;
using scenario::RunSummary;
using scenario::Scenario;

int RunCommand(const RunArgs& args) {
  const Scenario s = scenario::LoadScenarioFile(args.file, args.overrides);
  if (!args.video.path.empty()) {
    CheckVideoSupport();
    CheckCameraOrThrowUsage(args.video.camera, s);
  }
  scenario::RunOptions options;
  options.out_dir = PrepareRunDir(args.out_dir, s);

  ProgressLine line(args.progress && IsTerminal(stderr));
  const auto start = Clock::now();
  if (line.enabled()) {
    options.progress = [&](double t, double duration) {
      const double wall = SecondsSince(start);
      line.Update(Format("%s  %.1f/%.1f s  [%.0f%%]  %s real time", s.name.c_str(), t, duration,
                         duration > 0 ? 100.0 * t / duration : 100.0,
                         RealTimeFactor(t, wall).c_str()));
    };
  }
  std::unique_ptr<VideoObserver> video;
  if (!args.video.path.empty()) {
    video = std::make_unique<VideoObserver>(args.video);
    options.observer = video.get();
  }
  const RunSummary summary = scenario::RunScenario(s, options);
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
