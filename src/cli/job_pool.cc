#include "job_pool.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "interrupt.h"
#include "mm/sim/render_quality.h"
#include "progress.h"
#include "run_dir.h"
#include "wall_clock.h"

namespace mm::cli {

namespace {

namespace fs = std::filesystem;

// A run that threw: failed, with its scenario.yaml and error.txt put in place, unless a signal
// came first. A signal also reaches ffmpeg (same process group) and ends the video with an
// error: that is the interrupt, not a failure.
void Fail(std::string error, std::optional<RunDir>& dir, Job* job) {
  if (Interrupted()) {
    job->state = JobState::kInterrupted;  // ~RunDir removes its folder
    return;
  }
  job->error = std::move(error);
  try {
    if (dir) dir->CommitFailed(job->error);
  } catch (const std::exception& commit_error) {
    job->error += std::string(" (and ") + commit_error.what() + ")";
  }
  job->state = JobState::kFailed;
}

// One job, in a worker thread. Each run owns its World and controller (and the renderer's GL
// context lives in this thread, as the run does), so runs share nothing but their Job slot.
void RunJob(Job& job, const VideoOptions& video_options) {
  job.state = JobState::kRunning;
  std::optional<RunDir> dir;
  try {
    dir.emplace(job.out_root, *job.scenario);
    scenario::RunOptions options;
    options.out_dir = dir->temp_dir();
    options.stop = StopFlag();
    options.progress = [&job](double t, double duration) {
      job.progress = duration > 0 ? t / duration : 1.0;
      job.stopped_at_s = t;
    };
    std::unique_ptr<VideoObserver> video;
    if (job.video) {
      VideoOptions v = video_options;
      v.path = (fs::path(options.out_dir) / "video.mp4").string();
      video = std::make_unique<VideoObserver>(v);
      options.observer = video.get();
    }
    job.summary = scenario::RunScenario(*job.scenario, options);
    if (video) {
      job.video_frames = video->frames();
      job.video_render_s = video->render_seconds();
    }
    if (job.before_commit) job.before_commit(job, dir->temp_dir());
    dir->Commit();
    job.summary.out_dir = dir->final_dir();
    job.state = JobState::kOk;
  } catch (const scenario::RunInterrupted& e) {
    job.stopped_at_s = e.t_s();
    job.state = JobState::kInterrupted;  // ~RunDir removes its folder
  } catch (const std::exception& e) {
    Fail(e.what(), dir, &job);
  } catch (...) {
    Fail("unknown exception", dir, &job);
  }
}

// The main thread's view of the pool: it prints each result once and redraws the status line.
class PoolReporter {
 public:
  PoolReporter(const std::vector<Job*>& runnable, bool progress)
      : runnable_(runnable), line_(progress && IsTerminal(stderr)) {}

  // One line per run that finished since the last call (the interrupted runs are summarised by
  // ReportInterruptedBatch).
  void ReportFinished() {
    for (Job* job : runnable_) {
      const JobState st = job->state;
      if (job->reported || (st != JobState::kOk && st != JobState::kFailed)) continue;
      job->reported = true;
      ++finished_;
      line_.Clear();
      if (st == JobState::kOk) {
        std::printf("[%zu/%zu] ok      %s  (%.1f s wall%s)\n", finished_, runnable_.size(),
                    job->Label().c_str(), job->summary.wall_time_s,
                    job->video ? Format(", video %ld frames", job->video_frames).c_str() : "");
        std::fflush(stdout);
      } else {
        std::fprintf(stderr, "[%zu/%zu] FAILED  %s: %s\n", finished_, runnable_.size(),
                     job->Label().c_str(), job->error.c_str());
      }
    }
  }

  // "suite  3/10 done  12 s  | a 40%  | b 7%": at most four running jobs named.
  void DrawStatus() {
    if (!line_.enabled() || finished_ >= runnable_.size()) return;
    std::string status =
        Format("suite  %zu/%zu done  %.0f s", finished_, runnable_.size(), SecondsSince(start_));
    int shown = 0;
    for (Job* job : runnable_) {
      if (job->state != JobState::kRunning) continue;
      if (++shown > 4) {
        status += "  ...";
        break;
      }
      status += Format("  | %s %.0f%%", job->Label().c_str(), 100.0 * job->progress);
    }
    line_.Update(status, true);
  }

  void Clear() { line_.Clear(); }

 private:
  const std::vector<Job*>& runnable_;
  ProgressLine line_;
  std::size_t finished_ = 0;
  const Clock::time_point start_ = Clock::now();
};

}  // namespace

void RunPool(const Jobs& jobs, int jobs_wanted, bool progress, const VideoOptions& video_options,
             const std::string& out_dir) {
  std::vector<Job*> runnable;
  for (auto& job : jobs) {
    if (job->state == JobState::kPending) runnable.push_back(job.get());
  }
  if (runnable.empty()) return;
  int threads_n =
      jobs_wanted > 0 ? jobs_wanted : static_cast<int>(std::thread::hardware_concurrency());
  threads_n = std::max(1, std::min<int>(threads_n, static_cast<int>(runnable.size())));

  // With videos the renders are the work (a frame costs as much as 3-10 s of simulation): the
  // runs with a video go first, longest first, so that no long video starts last on one core
  // while the others idle. Each of the threads_n parallel renders gets an equal share of the
  // cores for llvmpipe's rasteriser and for x264, instead of each taking every core.
  VideoOptions video = video_options;
  const bool any_video =
      std::any_of(runnable.begin(), runnable.end(), [](const Job* j) { return j->video; });
  std::string video_note;
  if (any_video) {
    std::stable_sort(runnable.begin(), runnable.end(), [](const Job* a, const Job* b) {
      if (a->video != b->video) return a->video;
      return a->scenario->duration_s > b->scenario->duration_s;
    });
    const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const int share = sim::ThreadsPerRender(threads_n, cores);
    const std::string lp = sim::UseRendererThreads(share);  // before any GL context exists
    if (video.encoder_threads == 0) video.encoder_threads = share;
    video_note = Format("; videos %dx%d, %s; LP_NUM_THREADS=%s, %d x264 thread%s each",
                        video.width, video.height, DescribeLook(video).c_str(), lp.c_str(),
                        video.encoder_threads, video.encoder_threads == 1 ? "" : "s");
  }

  PoolReporter reporter(runnable, progress);
  std::atomic<std::size_t> next{0};
  std::atomic<int> workers_done{0};
  auto worker = [&] {
    // After SIGINT/SIGTERM no new run starts.
    for (std::size_t i = next++; i < runnable.size() && !Interrupted(); i = next++) {
      RunJob(*runnable[i], video);
    }
    ++workers_done;
  };
  std::printf("Running %zu scenarios on %d threads into %s/%s\n", runnable.size(), threads_n,
              out_dir.c_str(), video_note.c_str());
  std::fflush(stdout);
  std::vector<std::thread> threads;
  for (int i = 0; i < threads_n; ++i) threads.emplace_back(worker);
  while (workers_done < threads_n) {
    reporter.ReportFinished();
    reporter.DrawStatus();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (std::thread& t : threads) t.join();
  reporter.ReportFinished();
  reporter.Clear();
}

}  // namespace mm::cli
