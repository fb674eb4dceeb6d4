#include "job_pool.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "commands.h"
#include "interrupt.h"
#include "mm/scenario/csv.h"
#include "output_space.h"
#include "progress.h"
#include "run_dir.h"

namespace mm::cli {

namespace fs = std::filesystem;
using scenario::CsvQuoted;
using scenario::RunSummary;
using scenario::Scenario;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// "412x real time"; sim/wall are both seconds.
std::string RealTimeFactor(double sim_s, double wall_s) {
  return wall_s > 0.0 && sim_s > 0.0 ? Format("%.0fx", sim_s / wall_s) : "-";
}

void PrintSummary(const RunSummary& r) {
  std::printf("%s: %.1f s simulated in %.2f s wall (%s real time), %ld ticks, %ld QP failures\n",
              r.name.c_str(), r.sim_time_s, r.wall_time_s,
              RealTimeFactor(r.sim_time_s, r.wall_time_s).c_str(), r.ticks, r.qp_failures);
  if (!r.metrics.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [name, value] : r.metrics) rows.push_back({name, FormatValue(value)});
    std::printf("\n%s\n", Table({"metric", "value"}, rows, "  ").c_str());
  }
  if (!r.out_dir.empty()) std::printf("Outputs: %s/\n", r.out_dir.c_str());
}

std::vector<std::string> FindScenarioFiles(const std::string& dir, bool recursive) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw scenario::ScenarioError(dir + ": expected a folder of *.yaml scenario files", dir, 0, 0,
                                  "");
  }
  std::vector<std::string> files;
  // A *.yaml entry whose status cannot be read (a symlink loop, no permission) is kept: its
  // load then fails with a message of its own, and the other scenarios still run.
  auto add = [&](const fs::directory_entry& e) {
    if (e.path().extension() != ".yaml") return;
    std::error_code status_ec;
    if (e.is_regular_file(status_ec) || status_ec) files.push_back(e.path().string());
  };
  if (recursive) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) add(e);
  } else {
    for (const auto& e : fs::directory_iterator(dir)) add(e);
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    throw scenario::ScenarioError(
        dir + ": no *.yaml scenario files" + (recursive ? "" : " (try --recursive)"), dir, 0, 0,
        "");
  }
  return files;
}

// The metrics shown in the suite table: the paper's headline numbers when present.
std::vector<std::string> KeyMetrics(const std::vector<std::unique_ptr<Job>>& jobs) {
  const std::vector<std::string> preferred = {"rms_pos_err_mm", "rms_ori_err_rad", "mean_effort",
                                              "qp_failures"};
  std::vector<std::string> available;
  for (const auto& job : jobs) {
    if (job->state != JobState::kOk) continue;
    for (const auto& m : job->summary.metrics) {
      if (std::find(available.begin(), available.end(), m.first) == available.end()) {
        available.push_back(m.first);
      }
    }
  }
  std::vector<std::string> out;
  for (const std::string& name : preferred) {
    if (std::find(available.begin(), available.end(), name) != available.end()) {
      out.push_back(name);
    }
  }
  for (std::size_t i = 0; out.empty() && i < available.size() && i < 4; ++i) {
    out.push_back(available[i]);
  }
  return out;
}

std::optional<double> FindMetric(const scenario::Metrics& metrics, const std::string& name) {
  for (const auto& m : metrics) {
    if (m.first == name) return m.second;
  }
  return std::nullopt;
}

const char* StateName(JobState s) {
  switch (s) {
    case JobState::kPending:
      return "not started";
    case JobState::kRunning:
      return "running";
    case JobState::kOk:
      return "ok";
    case JobState::kBadFile:
      return "bad file";
    case JobState::kFailed:
      return "FAILED";
    case JobState::kInterrupted:
      return "interrupted";
  }
  return "?";
}

JobCounts CountJobs(const std::vector<std::unique_ptr<Job>>& jobs) {
  JobCounts c;
  for (const auto& job : jobs) {
    c.ok += job->state == JobState::kOk;
    c.failed += job->state == JobState::kFailed;
    c.bad_files += job->state == JobState::kBadFile;
    c.interrupted += job->state == JobState::kInterrupted;
    c.not_started += job->state == JobState::kPending;
  }
  return c;
}

int ExitCode(const JobCounts& counts) {
  if (Interrupted()) return InterruptExitCode();
  if (counts.failed > 0) return kExitRunFailed;
  if (counts.bad_files > 0) return kExitUsage;
  return kExitOk;
}

std::string InterruptedNote(const JobCounts& counts) {
  if (!Interrupted()) return "";
  return Format("; interrupted by %s: %d stopped, %d not started", StopSignalName(),
                counts.interrupted, counts.not_started);
}

bool Finished(const Job& job) {
  return job.state != JobState::kInterrupted && job.state != JobState::kPending &&
         job.state != JobState::kRunning;
}

void ReportInterruptedBatch(const std::vector<std::unique_ptr<Job>>& jobs) {
  const JobCounts c = CountJobs(jobs);
  std::string stopped;
  for (const auto& job : jobs) {
    if (job->state != JobState::kInterrupted) continue;
    stopped += Format("%s%s at t = %.3f s of %g s", stopped.empty() ? "" : ", ",
                      job->Label().c_str(), job->stopped_at_s, job->scenario->duration_s);
  }
  const int finished = c.ok + c.failed;
  std::fprintf(stderr,
               "mmsim: interrupted by %s: %d run%s finished, %d stopped%s, %d not started; "
               "nothing written for those\n",
               StopSignalName(), finished, finished == 1 ? "" : "s", c.interrupted,
               stopped.empty() ? "" : (" (" + stopped + ")").c_str(), c.not_started);
}

void CheckBatchSpace(const std::string& what, const std::vector<std::unique_ptr<Job>>& jobs,
                     const VideoOptions& video_options, const std::string& out_dir) {
  std::uint64_t need = 0;
  int runs = 0;
  for (const auto& job : jobs) {
    if (!job->scenario) continue;
    need += RunBytesBound(*job->scenario, job->video ? &video_options : nullptr);
    ++runs;
  }
  if (runs > 0) CheckOutputSpace(Format("%s (%d runs)", what.c_str(), runs), need, out_dir);
}

// suite_summary.csv: one row per finished scenario, every metric any run produced (blank if
// absent).
void WriteSuiteCsv(const std::string& path, const std::vector<std::unique_ptr<Job>>& jobs) {
  std::vector<std::string> names;
  for (const auto& job : jobs) {
    for (const auto& m : job->summary.metrics) {
      if (std::find(names.begin(), names.end(), m.first) == names.end()) names.push_back(m.first);
    }
  }
  std::string text = "name,file,status,wall_time_s,sim_time_s";
  for (const std::string& n : names) text += "," + n;
  text += "\n";
  char buf[scenario::kMaxNumberChars];
  auto number = [&](double v) { return std::string(buf, scenario::FormatCsvNumber(v, buf)); };
  for (const auto& job : jobs) {
    if (!Finished(*job)) continue;
    const std::string name = job->scenario ? job->scenario->name : "";
    text += CsvQuoted(name) + "," + CsvQuoted(job->file) + "," + StateName(job->state) + ",";
    const bool ran = job->state == JobState::kOk;
    text += (ran ? number(job->summary.wall_time_s) : "") + "," +
            (ran ? number(job->summary.sim_time_s) : "");
    for (const std::string& n : names) {
      const auto v = FindMetric(job->summary.metrics, n);
      text += "," + (v ? number(*v) : "");
    }
    text += "\n";
  }
  scenario::WriteFileAtomically(path, text);
}

// Loads `file` into a new job (a bad file is reported at once and marked kBadFile). Names must
// be unique within one out_root (each run needs its own folder).
std::unique_ptr<Job> LoadJob(const std::string& file, const std::vector<std::string>& overrides,
                             const std::string& out_root,
                             std::map<std::string, std::string>* name_to_file) {
  auto job = std::make_unique<Job>();
  job->file = file;
  job->out_root = out_root;
  try {
    job->scenario = scenario::LoadScenarioFile(file, overrides);
    const auto [it, inserted] = name_to_file->emplace(out_root + "/" + job->scenario->name, file);
    if (!inserted) {
      throw scenario::ScenarioError(file + ": name: '" + job->scenario->name +
                                        "' is also the name of " + it->second +
                                        " (each run needs its own output folder)",
                                    file, 0, 0, "name");
    }
  } catch (const scenario::ScenarioError& e) {
    job->error = e.what();
    job->state = JobState::kBadFile;
    std::fprintf(stderr, "%s\n", e.what());
  }
  return job;
}

// Runs the loaded jobs on `jobs` threads (0: the hardware's). The main thread prints one line
// per finished run and redraws the status line; workers share nothing but their Job.
namespace {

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

}  // namespace

void RunPool(const std::vector<std::unique_ptr<Job>>& jobs, int jobs_wanted, bool progress,
             const VideoOptions& video_options, const std::string& out_dir) {
  std::vector<Job*> runnable;
  for (auto& job : jobs) {
    if (job->state == JobState::kPending) runnable.push_back(job.get());
  }
  int jobs_n =
      jobs_wanted > 0 ? jobs_wanted : static_cast<int>(std::thread::hardware_concurrency());
  jobs_n = std::max(1, std::min<int>(jobs_n, static_cast<int>(runnable.size())));

  const auto suite_start = Clock::now();
  std::atomic<std::size_t> next{0};
  std::atomic<int> workers_done{0};
  auto worker = [&] {
    // After SIGINT/SIGTERM no new run starts.
    for (std::size_t i = next++; i < runnable.size() && !Interrupted(); i = next++) {
      Job& job = *runnable[i];
      job.state = JobState::kRunning;
      // Each run owns its World and controller, so runs share nothing but this Job slot.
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
        // The renderer's GL context lives in this worker thread, as the run does.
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
    ++workers_done;
  };
  std::vector<std::thread> threads;
  if (!runnable.empty()) {
    std::printf("Running %zu scenarios on %d threads into %s/\n", runnable.size(), jobs_n,
                out_dir.c_str());
    std::fflush(stdout);
  }
  for (int i = 0; i < jobs_n && !runnable.empty(); ++i) threads.emplace_back(worker);

  // The main thread owns the terminal: it prints each result once and redraws the status.
  ProgressLine line(progress && IsTerminal(stderr));
  std::size_t finished = 0;
  const std::size_t total = runnable.size();
  auto report_finished = [&] {
    for (Job* job : runnable) {
      const JobState st = job->state;
      if (job->reported || (st != JobState::kOk && st != JobState::kFailed)) continue;
      job->reported = true;
      ++finished;
      line.Clear();
      if (st == JobState::kOk) {
        std::printf("[%zu/%zu] ok      %s  (%.1f s wall%s)\n", finished, total,
                    job->Label().c_str(), job->summary.wall_time_s,
                    job->video ? Format(", video %ld frames", job->video_frames).c_str() : "");
        std::fflush(stdout);
      } else {
        std::fprintf(stderr, "[%zu/%zu] FAILED  %s: %s\n", finished, total, job->Label().c_str(),
                     job->error.c_str());
      }
    }
  };
  while (workers_done < static_cast<int>(threads.size())) {
    report_finished();
    if (line.enabled() && finished < total) {
      std::string status =
          Format("suite  %zu/%zu done  %.0f s", finished, total, SecondsSince(suite_start));
      int shown = 0;
      for (Job* job : runnable) {
        if (job->state != JobState::kRunning) continue;
        if (++shown > 4) {
          status += "  ...";
          break;
        }
        status += Format("  | %s %.0f%%", job->Label().c_str(), 100.0 * job->progress);
      }
      line.Update(status, true);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (std::thread& t : threads) t.join();
  report_finished();  // (the interrupted runs are summarised by ReportInterruptedBatch)
  line.Clear();
}

void CheckCameraOrThrowUsage(const std::string& camera, const Scenario& s) {
  try {
    CheckCamera(camera, s);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--camera: ") + e.what());
  }
}

// Every run shares the robot's MJCF, whose cameras are the choices; the scene adds none.
void CheckCameraOfFirstScenario(const std::string& camera,
                                const std::vector<std::unique_ptr<Job>>& jobs) {
  for (const auto& job : jobs) {
    if (job->scenario) return CheckCameraOrThrowUsage(camera, *job->scenario);
  }
}

}  // namespace mm::cli
